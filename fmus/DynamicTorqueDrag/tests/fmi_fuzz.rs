//! Random FMI 2.0 call sequences on both FMUs (DynamicTorqueDrag and Drawworks, through
//! the `fmi2` crate's entry points, which their exported C functions call one to one),
//! each batch in a child process so that a crash or a hang is a finding, not the end of
//! the run. The oracle is the FMI 2.0 Co-Simulation state table (§4.2.4), written out
//! below from the standard, not taken from the crate:
//! - a call the table forbids in every state the instance may be in returns fmi2Error;
//! - every status is OK, Warning, Error or (for the status queries) Discard, every Error
//!   comes with a logged message, and no panic reaches the logger (`internal error`);
//! - a set of an unknown value reference, an output, a value outside the declared range or
//!   a NaN returns fmi2Error;
//! - after every fmi2DoStep that returns OK or Warning, every Real output reads finite;
//! - a state taken and restored replays the step after it bit for bit.
//!
//! The instance's possible states are tracked as a set: after fmi2Error it may have
//! stayed where it was or entered the error state (FMI 2.0 leaves that to the FMU), and a
//! later OK narrows the set to the states that call is allowed in.
//!
//! Sequence `k` is generated from the seed and `k` alone: a finding names it, and
//! `DTD_FMI_FUZZ_CASE=k` replays it (printing each call). `DTD_FMI_FUZZ_SECONDS` sets
//! the budget (default 20 s, whole batches).

#[path = "common/fmu.rs"]
mod fmu;

use std::io::Write;
use std::process::Command;
use std::time::{Duration, Instant};

use fmi2::Model;
use fmi2::types::fmi2FMUstate;
use fmu::{DISCARD, ERROR, Fmu, OK, WARNING, take_log};

type Dtd = dynamic_torque_drag_fmu::instance::Instance;
type Dw = drawworks_fmu::instance::Instance;

/// Seed of the whole campaign.
const SEED: u64 = 0x0D7D_2026_0025;
/// Sequences per child process.
const BATCH: u64 = 40;
/// Calls per sequence, at most.
const CALLS: usize = 60;
/// A call running longer than this is a hang.
const CALL_TIME_LIMIT: Duration = Duration::from_secs(20);

// ---------------------------------------------------------------------------------------
// The FMI 2.0 Co-Simulation state table (§4.2.4), for the states a synchronous slave
// reaches.

const I: u8 = 1;
const INIT: u8 = 2;
const STEP: u8 = 4;
const TERM: u8 = 8;
const ERR: u8 = 16;
const ALL: u8 = I | INIT | STEP | TERM | ERR;

/// The calls a sequence makes.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    /// A set of parameters (fixed: before the end of initialization).
    SetParameter,
    /// A set of inputs, or of no variable.
    SetInput,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    GetDirectionalDerivative,
    /// fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate, (de)serialization.
    FmuState,
    DoStep,
    CancelStep,
    GetStatus,
}

/// States in which the standard allows `call`.
fn allowed(call: Call) -> u8 {
    match call {
        Call::SetDebugLogging | Call::Reset | Call::FmuState => ALL,
        Call::SetupExperiment | Call::EnterInitializationMode => I,
        Call::ExitInitializationMode => INIT,
        Call::Terminate | Call::DoStep => STEP,
        Call::Get | Call::GetDirectionalDerivative => INIT | STEP | TERM | ERR,
        Call::SetParameter => I | INIT,
        Call::SetInput | Call::SetRealInputDerivatives => I | INIT | STEP,
        Call::GetRealOutputDerivatives => STEP | TERM | ERR,
        Call::CancelStep => 0, // only while a step is in progress: never here
        Call::GetStatus => STEP | TERM,
    }
}

/// The state after `call` returned OK or Warning in `state`.
fn after(call: Call, state: u8) -> u8 {
    match call {
        Call::EnterInitializationMode => INIT,
        Call::ExitInitializationMode => STEP,
        Call::Terminate => TERM,
        Call::Reset => I,
        _ => state,
    }
}

/// What the instance may be in, and the checks of each call's status against it.
struct Oracle {
    possible: u8,
    findings: Vec<String>,
}

impl Oracle {
    fn new() -> Self {
        Oracle {
            possible: I,
            findings: Vec::new(),
        }
    }

    /// Checks `status` of `call` (described by `what`) and moves the possible states.
    /// `must_fail`: the call is wrong whatever the state (an unknown value reference,
    /// a value out of range, ...).
    fn observe(&mut self, call: Call, what: &str, status: i32, must_fail: bool) {
        let log = take_log();
        let log_text = log.join(" | ");
        if log_text.contains("internal error") {
            self.finding(format!("{what}: a panic: {log_text}"));
        }
        let legal = self.possible & allowed(call);
        match status {
            OK | WARNING => {
                if legal == 0 {
                    self.finding(format!(
                        "{what} returned {status} in states {:#07b}, where FMI 2.0 forbids it",
                        self.possible
                    ));
                } else if must_fail {
                    self.finding(format!("{what} returned {status}: must be refused"));
                }
                let mut next = 0;
                for s in [I, INIT, STEP, TERM, ERR] {
                    if legal & s != 0 {
                        next |= after(call, s);
                    }
                }
                self.possible = if next == 0 { self.possible } else { next };
            }
            DISCARD if call == Call::GetStatus => {}
            ERROR => {
                if log.is_empty() {
                    self.finding(format!("{what}: fmi2Error without a message"));
                }
                self.possible |= ERR;
            }
            other => self.finding(format!("{what}: status {other} ({log_text})")),
        }
    }

    fn finding(&mut self, f: String) {
        self.findings.push(f);
    }
}

// ---------------------------------------------------------------------------------------
// Random values

/// Step sizes: slivers, the usual, long, and illegal ones.
const STEPS: &[f64] = &[
    1e-300,
    1e-12,
    1e-9,
    1e-6,
    1e-4,
    1e-3,
    0.005,
    0.01,
    0.01,
    0.01,
    0.02,
    0.05,
    0.1,
    0.3,
    0.0,
    -0.01,
    f64::NAN,
    f64::INFINITY,
];

/// Hostile reals.
const EDGES: &[f64] = &[
    0.0,
    -0.0,
    1.0,
    -1.0,
    1e-300,
    -1e-300,
    1e300,
    -1e300,
    f64::MAX,
    f64::MIN_POSITIVE,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
];

/// A Real for a variable with `range`: inside most often, its edges, just outside, or hostile.
fn real_for(rng: &mut fastrand::Rng, range: Option<(f64, f64)>) -> f64 {
    let (lo, hi) = range.unwrap_or((-1e3, 1e3));
    let (lo_f, hi_f) = (lo.max(-1e6), hi.min(1e6));
    match rng.u8(0..10) {
        0..=4 => lo_f + (hi_f - lo_f) * rng.f64(),
        5 => lo,
        6 => hi,
        7 => hi + hi.abs().max(1.0) * 1e-3,
        8 => lo - lo.abs().max(1.0) * 1e-3,
        _ => EDGES[rng.usize(0..EDGES.len())],
    }
}

/// Parameters whose extreme values make a model too expensive for a short test (millions
/// of nodes or sub-steps): left at their start values.
const COSTLY: &[&str] = &[
    "segment_length",
    "max_time_step",
    "automatic_time_step",
    "max_substep",
    "total_depth",
    "bit_depth",
    "kop_depth",
    "survey_file",
    "string_file",
];

// ---------------------------------------------------------------------------------------
// One sequence

/// A state handed out, with what the oracle knows of it.
struct Held {
    state: fmi2FMUstate,
    /// The communication time and the states the instance may have been in, when taken.
    time: f64,
    phase: u8,
}

/// Runs sequence `k` on model `M`; `foreign` is a live state of the other model to hand in.
fn sequence<M: Model>(
    rng: &mut fastrand::Rng,
    foreign: fmi2FMUstate,
    verbose: bool,
) -> Vec<String> {
    let d = M::description();
    let fmu = Fmu::<M>::new(None);
    let mut oracle = Oracle::new();
    let mut time = 0.0;
    let mut held: Vec<Held> = Vec::new();
    let mut freed: Vec<fmi2FMUstate> = Vec::new();
    let cheap = |name: &str| !COSTLY.contains(&name);
    let calls = rng.usize(5..=CALLS);
    for _ in 0..calls {
        // A call that moves the instance along is the likeliest.
        let choice = rng.u8(0..100);
        let mut what: String;
        macro_rules! observe {
            ($call:expr, $status:expr, $must_fail:expr) => {{
                let status = $status;
                if verbose {
                    println!("{what} -> {status}");
                }
                oracle.observe($call, &what, status, $must_fail);
                status
            }};
        }
        match choice {
            0..=4 => {
                let start = if rng.u8(0..6) == 0 {
                    EDGES[rng.usize(0..EDGES.len())]
                } else {
                    rng.f64() * 10.0
                };
                let stop = match rng.u8(0..4) {
                    0 => None,
                    1 => Some(start - 1.0),
                    2 => Some(f64::NAN),
                    _ => Some(start + 100.0),
                };
                what = format!("fmi2SetupExperiment(start {start}, stop {stop:?})");
                let bad = !start.is_finite() || stop.is_some_and(|s| s.is_nan() || s < start);
                let s = observe!(Call::SetupExperiment, fmu.setup(start, stop), bad);
                if s == OK {
                    time = start;
                }
            }
            5..=9 => {
                what = "fmi2EnterInitializationMode".into();
                observe!(Call::EnterInitializationMode, fmu.enter(), false);
            }
            10..=14 => {
                what = "fmi2ExitInitializationMode".into();
                observe!(Call::ExitInitializationMode, fmu.exit(), false);
            }
            15..=16 => {
                what = "fmi2Terminate".into();
                observe!(Call::Terminate, fmu.terminate(), false);
            }
            17 => {
                what = "fmi2Reset".into();
                if observe!(Call::Reset, fmu.reset(), false) == OK {
                    time = 0.0;
                }
            }
            18..=29 => {
                // Set Reals: parameters (cheap ones), inputs, an output, an unknown reference.
                let n = rng.usize(0..=3);
                let mut vrs = Vec::new();
                let mut values = Vec::new();
                let mut call = Call::SetInput;
                let mut bad = false;
                for _ in 0..n {
                    if rng.u8(0..20) == 0 {
                        vrs.push(rng.u32(60_000..70_000));
                        values.push(1.0);
                        bad = true;
                        continue;
                    }
                    let v = &d.reals[rng.usize(0..d.reals.len())];
                    if !cheap(v.name) {
                        continue;
                    }
                    let range = v.range.as_ref().map(|r| (r.min, r.max));
                    let x = real_for(rng, range);
                    match v.causality {
                        fmi2::Causality::Output => bad = true,
                        fmi2::Causality::Parameter => call = Call::SetParameter,
                        fmi2::Causality::Input => {}
                    }
                    if let Some((lo, hi)) = range
                        && !(lo <= x && x <= hi)
                    {
                        bad = true;
                    }
                    vrs.push(v.vr);
                    values.push(x);
                }
                what = format!("fmi2SetReal({vrs:?}, {values:?})");
                observe!(call, fmu.set_real(&vrs, &values), bad);
            }
            30..=33 => {
                // Integers: the enumerations and their twins, in range or not.
                let mut call = Call::SetInput;
                let (vrs, values, bad) = if d.integers.is_empty() || rng.u8(0..8) == 0 {
                    (vec![], vec![], false)
                } else {
                    let v = &d.integers[rng.usize(0..d.integers.len())];
                    let (lo, hi) = v.range.as_ref().map_or((0, 0), |r| (r.min, r.max));
                    let x = if rng.u8(0..4) == 0 {
                        [i32::MIN, -1, 0, hi + 1, i32::MAX][rng.usize(0..5)]
                    } else {
                        rng.i32(lo..=hi)
                    };
                    if v.causality == fmi2::Causality::Parameter {
                        call = Call::SetParameter;
                    }
                    let bad = v.causality == fmi2::Causality::Output || !(lo <= x && x <= hi);
                    (vec![v.vr], vec![x], bad)
                };
                what = format!("fmi2SetInteger({vrs:?}, {values:?})");
                observe!(call, fmu.set_integer(&vrs, &values), bad);
            }
            34..=37 => {
                let mut call = Call::SetInput;
                let (vrs, values, bad) = if d.booleans.is_empty() || rng.u8(0..8) == 0 {
                    (vec![], vec![], false)
                } else {
                    let v = &d.booleans[rng.usize(0..d.booleans.len())];
                    if !cheap(v.name) {
                        continue;
                    }
                    if v.causality == fmi2::Causality::Parameter {
                        call = Call::SetParameter;
                    }
                    let bad = v.causality == fmi2::Causality::Output;
                    (vec![v.vr], vec![rng.i32(0..=2)], bad)
                };
                what = format!("fmi2SetBoolean({vrs:?}, {values:?})");
                observe!(call, fmu.set_boolean(&vrs, &values), bad);
            }
            38 => {
                what = "fmi2SetString([], [])".into();
                observe!(Call::SetInput, fmu.set_string(&[], &[]), false);
            }
            39..=44 => {
                // Gets of every type, some with an unknown reference.
                let unknown = rng.u8(0..10) == 0;
                let pick = |rng: &mut fastrand::Rng, n: usize, vr: &dyn Fn(usize) -> u32| {
                    let mut vrs: Vec<u32> =
                        (0..rng.usize(0..=4)).map(|_| vr(rng.usize(0..n))).collect();
                    if unknown {
                        vrs.push(99_999);
                    }
                    vrs
                };
                match rng.u8(0..4) {
                    0 => {
                        let vrs = pick(rng, d.reals.len(), &|i| d.reals[i].vr);
                        what = format!("fmi2GetReal({vrs:?})");
                        observe!(Call::Get, fmu.get_real(&vrs).0, unknown);
                    }
                    1 if !d.integers.is_empty() => {
                        let vrs = pick(rng, d.integers.len(), &|i| d.integers[i].vr);
                        what = format!("fmi2GetInteger({vrs:?})");
                        observe!(Call::Get, fmu.get_integer(&vrs).0, unknown);
                    }
                    2 if !d.booleans.is_empty() => {
                        let vrs = pick(rng, d.booleans.len(), &|i| d.booleans[i].vr);
                        what = format!("fmi2GetBoolean({vrs:?})");
                        observe!(Call::Get, fmu.get_boolean(&vrs).0, unknown);
                    }
                    _ if !d.strings.is_empty() => {
                        let vrs = pick(rng, d.strings.len(), &|i| d.strings[i].vr);
                        what = format!("fmi2GetString({vrs:?})");
                        observe!(Call::Get, fmu.get_string(&vrs), unknown);
                    }
                    _ => {}
                }
            }
            45..=49 => {
                let inputs: Vec<u32> = d
                    .reals
                    .iter()
                    .filter(|v| v.causality == fmi2::Causality::Input)
                    .map(|v| v.vr)
                    .collect();
                let vr = inputs[rng.usize(0..inputs.len())];
                let order = rng.i32(-1..=3);
                let value = if rng.u8(0..5) == 0 {
                    EDGES[rng.usize(0..EDGES.len())]
                } else {
                    rng.f64() * 2.0 - 1.0
                };
                what = format!("fmi2SetRealInputDerivatives([{vr}], [{order}], [{value}])");
                let bad = order < 1 || !value.is_finite();
                observe!(
                    Call::SetRealInputDerivatives,
                    fmu.set_derivatives(&[vr], &[order], &[value]),
                    bad
                );
            }
            50..=74 => {
                let h = STEPS[rng.usize(0..STEPS.len())];
                let current = if rng.u8(0..15) == 0 { time + 1.0 } else { time };
                what = format!("fmi2DoStep({current}, {h})");
                let bad = !(h.is_finite() && h > 0.0);
                let step_started = Instant::now();
                let s = observe!(Call::DoStep, fmu.step(current, h), bad);
                if step_started.elapsed() > CALL_TIME_LIMIT {
                    oracle.finding(format!("{what} took {:?}", step_started.elapsed()));
                }
                if s == OK || s == WARNING {
                    time = current + h;
                    check_outputs(&fmu, &mut oracle, &what);
                }
            }
            75..=80 => {
                // Take a state, new or into a held one.
                let mut state = if !held.is_empty() && rng.bool() {
                    held.swap_remove(rng.usize(0..held.len())).state
                } else {
                    std::ptr::null_mut()
                };
                what = format!("fmi2GetFMUstate({state:?})");
                let s = observe!(Call::FmuState, fmu.get_state(&mut state), false);
                if !state.is_null() {
                    let phase = if s == OK {
                        oracle.possible
                    } else {
                        STEP | TERM
                    };
                    // The allocator may hand a freed state's address out again.
                    freed.retain(|f| *f != state);
                    held.push(Held { state, time, phase });
                }
            }
            81..=85 => {
                // Restore a held, a freed or the other FMU's state.
                let (state, own) = match rng.u8(0..8) {
                    0 if !freed.is_empty() => (freed[rng.usize(0..freed.len())], None),
                    1 => (foreign, None),
                    _ if !held.is_empty() => {
                        let i = rng.usize(0..held.len());
                        (held[i].state, Some(i))
                    }
                    _ => continue,
                };
                what = format!("fmi2SetFMUstate(held {own:?}, {state:?})");
                let s = fmu.set_state(state);
                if verbose {
                    println!("{what} -> {s}");
                }
                oracle.observe(Call::FmuState, &what, s, own.is_none());
                if let (OK, Some(i)) = (s, own) {
                    // The instance is where it was when the state was taken.
                    time = held[i].time;
                    oracle.possible = held[i].phase;
                }
            }
            86..=88 if !held.is_empty() => {
                let i = rng.usize(0..held.len());
                let mut state = held[i].state;
                what = format!("fmi2FreeFMUstate({state:?})");
                if observe!(Call::FmuState, fmu.free_state(&mut state), false) == OK {
                    freed.push(held.swap_remove(i).state);
                }
            }
            89..=92 if !held.is_empty() => {
                // Serialize, maybe damage, deserialize.
                let i = rng.usize(0..held.len());
                let (s, mut bytes) = fmu.serialize(held[i].state);
                what = "fmi2SerializeFMUstate".into();
                if verbose {
                    println!("{what} -> {s}");
                }
                oracle.observe(Call::FmuState, &what, s, false);
                if s != OK {
                    continue;
                }
                let damaged = rng.u8(0..3) == 0 && !bytes.is_empty();
                if damaged {
                    match rng.u8(0..3) {
                        0 => bytes.truncate(rng.usize(0..bytes.len())),
                        1 => {
                            let j = rng.usize(0..bytes.len());
                            bytes[j] = rng.u8(..);
                        }
                        _ => {
                            let text = String::from_utf8_lossy(&bytes).replace(
                                ['0', '1'][rng.usize(0..2)],
                                ["9e307", "-", "null", "1e400"][rng.usize(0..4)],
                            );
                            bytes = text.into_bytes();
                        }
                    }
                }
                what = format!("fmi2DeSerializeFMUstate(damaged {damaged})");
                let (s, state) = fmu.deserialize(&bytes);
                if verbose {
                    println!("{what} -> {s}");
                }
                oracle.observe(Call::FmuState, &what, s, false);
                if s == OK {
                    let (time, phase) = (held[i].time, held[i].phase);
                    freed.retain(|f| *f != state);
                    held.push(Held { state, time, phase });
                }
            }
            93..=95 => {
                replay(&fmu, &mut oracle, time, rng);
            }
            96 => {
                what = "fmi2GetRealStatus(fmi2LastSuccessfulTime)".into();
                observe!(Call::GetStatus, fmu.last_successful_time().0, false);
            }
            97 => {
                what = "fmi2CancelStep".into();
                let s = unsafe { fmi2::entry::fmi2CancelStep::<M>(fmu.component()) };
                observe!(Call::CancelStep, s, false);
            }
            98 => {
                what = "fmi2SetDebugLogging".into();
                let s = unsafe {
                    fmi2::entry::fmi2SetDebugLogging::<M>(
                        fmu.component(),
                        rng.i32(0..=1),
                        0,
                        std::ptr::null(),
                    )
                };
                observe!(Call::SetDebugLogging, s, false);
            }
            _ if rng.bool() => {
                let vr = d.reals[rng.usize(0..d.reals.len())].vr;
                let order = rng.i32(-1..=2);
                what = format!("fmi2GetRealOutputDerivatives([{vr}], [{order}])");
                let mut out = [0.0];
                let s = unsafe {
                    fmi2::entry::fmi2GetRealOutputDerivatives::<M>(
                        fmu.component(),
                        &vr,
                        1,
                        &order,
                        out.as_mut_ptr(),
                    )
                };
                observe!(Call::GetRealOutputDerivatives, s, order < 1);
            }
            _ => {
                what = "fmi2GetDirectionalDerivative".into();
                let s = unsafe {
                    fmi2::entry::fmi2GetDirectionalDerivative::<M>(
                        fmu.component(),
                        std::ptr::null(),
                        0,
                        std::ptr::null(),
                        0,
                        std::ptr::null(),
                        std::ptr::null_mut(),
                    )
                };
                observe!(Call::GetDirectionalDerivative, s, false);
            }
        }
        if !oracle.findings.is_empty() {
            break;
        }
    }
    for mut h in held {
        let _ = fmu.free_state(&mut h.state);
    }
    take_log();
    oracle.findings
}

/// Every Real output reads OK and finite.
fn check_outputs<M: Model>(fmu: &Fmu<M>, oracle: &mut Oracle, what: &str) {
    let vrs: Vec<u32> = M::description()
        .reals
        .iter()
        .filter(|v| v.causality == fmi2::Causality::Output)
        .map(|v| v.vr)
        .collect();
    let (status, values) = fmu.get_real(&vrs);
    let log = take_log().join(" | ");
    if status > WARNING {
        oracle.finding(format!(
            "after {what} returned OK, fmi2GetReal: {status} {log}"
        ));
    }
    for (vr, x) in vrs.iter().zip(values) {
        if !x.is_finite() {
            oracle.finding(format!("after {what} returned OK, output {vr} = {x}"));
        }
    }
}

/// Where the instance is stepping: take a state, step, restore, step the same: the
/// outputs must be identical.
fn replay<M: Model>(fmu: &Fmu<M>, oracle: &mut Oracle, time: f64, rng: &mut fastrand::Rng) {
    if oracle.possible != STEP {
        return;
    }
    let h = [1e-3, 0.01, 0.05][rng.usize(0..3)];
    let vrs: Vec<u32> = M::description()
        .reals
        .iter()
        .filter(|v| v.causality == fmi2::Causality::Output)
        .map(|v| v.vr)
        .collect();
    let mut state = std::ptr::null_mut();
    if fmu.get_state(&mut state) != OK {
        take_log();
        return;
    }
    let run = || {
        let restored = fmu.set_state(state);
        let stepped = fmu.step(time, h);
        let (got, values) = fmu.get_real(&vrs);
        ((restored, stepped, got), values)
    };
    let (first, a) = run();
    let (second, b) = run();
    let log = take_log().join(" | ");
    if first != second || a.iter().zip(&b).any(|(x, y)| x.to_bits() != y.to_bits()) {
        oracle.finding(format!(
            "replay of {h} s from a state: {first:?} {a:?} then {second:?} {b:?} ({log})"
        ));
    }
    // Back where the sequence was.
    if fmu.set_state(state) != OK {
        oracle.finding("a state taken in this sequence no longer restores".into());
    }
    let _ = fmu.free_state(&mut state);
    take_log();
}

fn sequence_rng(k: u64) -> fastrand::Rng {
    fastrand::Rng::with_seed(SEED ^ k.wrapping_mul(0x9E37_79B9_7F4A_7C15))
}

/// Runs sequence `k` (even: DynamicTorqueDrag, odd: Drawworks) with a live state of the
/// other FMU to hand in.
fn run_sequence(k: u64, verbose: bool) -> Vec<String> {
    let mut rng = sequence_rng(k);
    if k.is_multiple_of(2) {
        let other = Fmu::<Dw>::initialized(None, 0.0, &[]);
        let mut foreign = std::ptr::null_mut();
        assert_eq!(other.get_state(&mut foreign), OK);
        sequence::<Dtd>(&mut rng, foreign, verbose)
    } else {
        let other = Fmu::<Dtd>::initialized(None, 0.0, &[]);
        let mut foreign = std::ptr::null_mut();
        assert_eq!(other.get_state(&mut foreign), OK);
        sequence::<Dw>(&mut rng, foreign, verbose)
    }
}

// ---------------------------------------------------------------------------------------
// Parent and child

#[test]
#[ignore = "run in a child process by fmi_call_sequences_keep_to_the_fmi2_state_table"]
fn fmi_sequences_child() {
    let range = std::env::var("DTD_FMI_FUZZ_RANGE").expect("set by the parent");
    let (first, count) = range.split_once('+').expect("first+count");
    let (first, count): (u64, u64) = (first.parse().unwrap(), count.parse().unwrap());
    let verbose = count == 1;
    // Watchdog: a call that runs too long is a hang (the parent reports the sequence).
    std::thread::spawn(|| {
        std::thread::sleep(CALL_TIME_LIMIT * CALLS as u32);
        println!("hang");
        std::process::exit(3);
    });
    for k in first..first + count {
        println!("sequence {k}");
        std::io::stdout().flush().unwrap();
        let findings = run_sequence(k, verbose);
        assert!(findings.is_empty(), "sequence {k}: {}", findings.join("\n"));
    }
}

fn budget() -> Duration {
    let seconds = std::env::var("DTD_FMI_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .unwrap_or(20.0);
    Duration::from_secs_f64(seconds)
}

#[test]
fn fmi_call_sequences_keep_to_the_fmi2_state_table() {
    let replay: Option<u64> = std::env::var("DTD_FMI_FUZZ_CASE")
        .ok()
        .and_then(|s| s.parse().ok());
    let started = Instant::now();
    let mut first = replay.unwrap_or(0);
    let count = if replay.is_some() { 1 } else { BATCH };
    let mut findings = Vec::new();
    let mut run = 0;
    loop {
        let out = Command::new(std::env::current_exe().unwrap())
            .args([
                "--ignored",
                "--exact",
                "fmi_sequences_child",
                "--nocapture",
                "--test-threads=1",
            ])
            .env("DTD_FMI_FUZZ_RANGE", format!("{first}+{count}"))
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        if replay.is_some() {
            println!("{stdout}");
        }
        run += count;
        if !(out.status.success() && stdout.contains("1 passed")) {
            let last = stdout
                .lines()
                .rev()
                .find_map(|l| l.rsplit_once("sequence ").map(|(_, k)| k))
                .unwrap_or("?")
                .to_string();
            let stderr = String::from_utf8_lossy(&out.stderr);
            let tail: String = stderr.lines().rev().take(30).collect::<Vec<_>>().join("\n");
            findings.push(format!(
                "child for sequences {first}..{} ended with {} in sequence {last} (replay: DTD_FMI_FUZZ_CASE={last}):\n{tail}",
                first + count,
                out.status
            ));
        }
        first += count;
        if replay.is_some() || started.elapsed() > budget() || !findings.is_empty() {
            break;
        }
    }
    eprintln!(
        "fmi fuzz: {run} sequences in {:.1} s, {} findings",
        started.elapsed().as_secs_f64(),
        findings.len()
    );
    assert!(findings.is_empty(), "{}", findings.join("\n\n"));
}
