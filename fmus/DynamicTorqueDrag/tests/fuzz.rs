//! A fixed-seed mutation fuzzer over everything a user hands the model as text: the
//! scenario TOML, the survey CSV, the string-table CSV (each read through the library and,
//! when accepted, built and stepped), and the FMU's string parameters with the files they
//! name (through the `fmi2` crate's entry points, which the FMU's exported C functions
//! call one to one, with a C logger).
//!
//! Each target mutates seed files (the shipped ones) with stacked random edits: bytes,
//! number tokens replaced by hostile values (0, negative, 1e308, NaN, 4e21, ...), lines
//! deleted, duplicated, swapped, spliced from other seeds, grown into thousands of rows.
//! Case `k` of a target is generated from the seed, the target and `k` alone, so a finding
//! is replayed with `DTD_FUZZ_CASE=target:k`. A target runs for `DTD_FUZZ_SECONDS`
//! (default 15; four targets make the minute of `scripts/test.sh`) and asserts:
//! - no panic (in the FMU: no `internal error` in the log, every status OK, warning or error);
//! - no allocation beyond [`ALLOCATION_BOUND_BYTES`] (the global allocator below refuses it,
//!   which aborts the run after naming the case) and a process peak below [`PEAK_BOUND_BYTES`];
//! - no hang: a watchdog aborts, naming the case, when one runs longer than [`CASE_TIME_LIMIT`];
//! - a refusal by a reader is an `Error::File` naming that file.
//!
//! A case that the model accepts is stepped only when its work (steps × nodes) is small:
//! how long a legal simulation runs is not a property of the readers.

#[path = "../../../tests/common/mod.rs"]
mod common;
#[path = "common/fmu.rs"]
mod fmu;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::{CString, c_char};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use dynamic_torque_drag::drillstring::DrillString;
use dynamic_torque_drag::scenario::ScenarioFile;
use dynamic_torque_drag::well::{Well, WellConfig};
use dynamic_torque_drag::{Error, ModelConfig, StepInput, StringConfig};
use dynamic_torque_drag_fmu::instance::Instance;
use dynamic_torque_drag_fmu::model_description::DESCRIPTION;
use fmi2::entry;

/// Seed of the whole campaign.
const SEED: u64 = 0x0D7D_2026_0014;
/// Largest single allocation a case may ask for [bytes]: the 16 MiB input-file bound with
/// room for the parsers' copies.
const ALLOCATION_BOUND_BYTES: usize = 64 << 20;
/// Largest memory in use at once over the whole run, all targets together [bytes].
const PEAK_BOUND_BYTES: usize = 1 << 30;
/// A case running longer than this is a hang (cases take milliseconds).
const CASE_TIME_LIMIT: Duration = Duration::from_secs(60);
/// Work (internal steps × nodes) up to which an accepted case is also stepped.
const STEP_WORK_BUDGET: f64 = 2e7;

// ---------------------------------------------------------------------------------------
// Allocation bound

struct BoundedAllocator;

static LIVE_BYTES: AtomicUsize = AtomicUsize::new(0);
static PEAK_BYTES: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// (target index, case) running on this thread, for the allocator's message.
    static CURRENT: Cell<(usize, u64)> = const { Cell::new((usize::MAX, 0)) };
}

fn too_large(size: usize) {
    let (target, case) = CURRENT.with(Cell::get);
    let name = TARGETS.get(target).map_or("(outside a case)", |t| t.0);
    // A stack buffer: no allocation while reporting one.
    let mut buffer = [0u8; 200];
    let mut cursor = std::io::Cursor::new(&mut buffer[..]);
    let _ = writeln!(
        cursor,
        "fuzz: {name}:{case} asks for {size} bytes, beyond the bound of {ALLOCATION_BOUND_BYTES}"
    );
    let end = cursor.position() as usize;
    let _ = std::io::stderr().write_all(&buffer[..end]);
}

fn account(size: usize) {
    let live = LIVE_BYTES.fetch_add(size, Ordering::Relaxed) + size;
    PEAK_BYTES.fetch_max(live, Ordering::Relaxed);
}

// SAFETY: forwards to the system allocator; refusing (NULL) is allowed by GlobalAlloc.
unsafe impl GlobalAlloc for BoundedAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if layout.size() > ALLOCATION_BOUND_BYTES {
            too_large(layout.size());
            return std::ptr::null_mut();
        }
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            account(layout.size());
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if layout.size() > ALLOCATION_BOUND_BYTES {
            too_large(layout.size());
            return std::ptr::null_mut();
        }
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            account(layout.size());
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE_BYTES.fetch_sub(layout.size(), Ordering::Relaxed);
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if new_size > ALLOCATION_BOUND_BYTES {
            too_large(new_size);
            return std::ptr::null_mut();
        }
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            LIVE_BYTES.fetch_sub(layout.size(), Ordering::Relaxed);
            account(new_size);
        }
        p
    }
}

#[global_allocator]
static ALLOCATOR: BoundedAllocator = BoundedAllocator;

// ---------------------------------------------------------------------------------------
// Mutations

/// Values that break naive readers.
const HOSTILE: &[&str] = &[
    "0",
    "-0",
    "-1",
    "1",
    "1e9",
    "1e308",
    "1e309",
    "-1e308",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "3999999999999999999990",
    "1e-300",
    "5e-324",
    "18446744073709551616",
    "9223372036854775807",
    "0.0001",
    "20000",
    "20000.0001",
    "100000",
    "179.999",
    "180.0001",
    "360",
    "0.1",
    "\"\"",
    "true",
    "[]",
    "{}",
    "\"/dev/zero\"",
    "\"survey.csv\"",
    "\"string.csv\"",
    ",",
    "\"",
    "#",
    "[[",
    "=",
];

const PUNCTUATION: &[u8] = b"[]{}=\",#.\n\r\t -+e0123456789";

fn is_number_byte(b: u8) -> bool {
    b.is_ascii_digit() || matches!(b, b'.' | b'e' | b'E' | b'+' | b'-')
}

/// Byte ranges of the number-like tokens of `text`.
fn number_tokens(text: &[u8]) -> Vec<(usize, usize)> {
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < text.len() {
        if text[i].is_ascii_digit() {
            let start = (0..i).rev().take_while(|&j| is_number_byte(text[j])).last();
            let start = start.unwrap_or(i);
            let mut end = i;
            while end < text.len() && is_number_byte(text[end]) {
                end += 1;
            }
            tokens.push((start, end));
            i = end;
        } else {
            i += 1;
        }
    }
    tokens
}

fn random_number(rng: &mut fastrand::Rng) -> String {
    let magnitude = 10f64.powf(rng.f64() * 40.0 - 20.0);
    let sign = if rng.bool() { -1.0 } else { 1.0 };
    format!("{}", sign * magnitude * rng.f64())
}

fn lines(text: &[u8]) -> Vec<Vec<u8>> {
    text.split(|b| *b == b'\n').map(<[u8]>::to_vec).collect()
}

fn join(lines: &[Vec<u8>]) -> Vec<u8> {
    lines.join(&b'\n')
}

/// One random edit of `text`; `others` are seeds to splice from.
fn mutate(rng: &mut fastrand::Rng, text: &mut Vec<u8>, others: &[Vec<u8>]) {
    let at = |rng: &mut fastrand::Rng, text: &Vec<u8>| rng.usize(0..=text.len());
    match rng.u8(0..11) {
        0 if !text.is_empty() => {
            let i = rng.usize(0..text.len());
            text[i] = rng.u8(..);
        }
        1 => {
            let i = at(rng, text);
            let token = HOSTILE[rng.usize(0..HOSTILE.len())].as_bytes();
            text.splice(i..i, token.iter().copied());
        }
        2 | 3 => {
            let tokens = number_tokens(text);
            if !tokens.is_empty() {
                let (start, end) = tokens[rng.usize(0..tokens.len())];
                let value = if rng.bool() {
                    HOSTILE[rng.usize(0..HOSTILE.len())].to_string()
                } else {
                    random_number(rng)
                };
                text.splice(start..end, value.into_bytes());
            }
        }
        4 if !text.is_empty() => {
            let start = rng.usize(0..text.len());
            let end = (start + rng.usize(1..64)).min(text.len());
            text.drain(start..end);
        }
        5 => {
            let mut l = lines(text);
            let line = l[rng.usize(0..l.len())].clone();
            for _ in 0..rng.usize(1..8) {
                let i = rng.usize(0..=l.len());
                l.insert(i, line.clone());
            }
            *text = join(&l);
        }
        6 => {
            // A row grown into many, its numbers increasing from copy to copy: long
            // surveys and strings, past the station and section bounds.
            let mut l = lines(text);
            let i = rng.usize(0..l.len());
            let line = l[i].clone();
            let tokens = number_tokens(&line);
            let most = if rng.u8(0..8) == 0 { 25_000 } else { 500 };
            let copies = rng.usize(1..most).min(2_000_000 / (line.len() + 1)).max(1);
            let step = 10f64.powf(rng.f64() * 6.0 - 3.0);
            let mut grown = Vec::with_capacity(copies);
            for k in 1..=copies {
                let mut copy = line.clone();
                for &(start, end) in tokens.iter().rev() {
                    let x: f64 = std::str::from_utf8(&line[start..end])
                        .ok()
                        .and_then(|t| t.parse().ok())
                        .unwrap_or(0.0);
                    copy.splice(start..end, format!("{}", x + k as f64 * step).into_bytes());
                }
                grown.push(copy);
            }
            l.splice(i + 1..i + 1, grown);
            *text = join(&l);
        }
        7 => {
            let mut l = lines(text);
            let (a, b) = (rng.usize(0..l.len()), rng.usize(0..l.len()));
            l.swap(a, b);
            *text = join(&l);
        }
        8 => {
            let i = at(rng, text);
            text.truncate(i);
        }
        9 if !others.is_empty() => {
            let other = lines(&others[rng.usize(0..others.len())]);
            let mut l = lines(text);
            let i = rng.usize(0..l.len());
            l[i] = other[rng.usize(0..other.len())].clone();
            *text = join(&l);
        }
        _ => {
            let i = at(rng, text);
            for _ in 0..rng.usize(1..4) {
                text.insert(i, PUNCTUATION[rng.usize(0..PUNCTUATION.len())]);
            }
        }
    }
}

/// A seed with 1 to 6 stacked edits, fewer more often.
fn mutated(rng: &mut fastrand::Rng, seeds: &[Vec<u8>]) -> Vec<u8> {
    let mut text = seeds[rng.usize(0..seeds.len())].to_vec();
    let most = rng.usize(1..=6);
    for _ in 0..rng.usize(1..=most) {
        mutate(rng, &mut text, seeds);
    }
    text
}

// ---------------------------------------------------------------------------------------
// Seeds

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn read_seed(relative: &str) -> Vec<u8> {
    std::fs::read(root().join(relative)).unwrap_or_else(|e| panic!("{relative}: {e}"))
}

/// A 3-D survey: build, turn and drop, and azimuths across north.
const SURVEY_3D: &str = "md,inc,az\n0,0,0\n600,0,350\n900,15,355\n1200,35,10\n1500,55,40\n2000,70,60\n2500,60,80\n3000,60,80\n";

/// A scenario that reads both files.
const SCENARIO_WITH_FILES: &str = "name = \"files\"\nduration = 1.0\noutput_step = 0.01\n[model.well]\nsurvey_file = \"survey.csv\"\n[model.string]\nstring_file = \"string.csv\"\n[model.numerics]\nsegment_length = 9.0\nmax_time_step = 1e-4\n[hook]\nprofile = \"trapezoidal\"\ndistance = -1.0\nstart = 0.0\nduration = 0.5\nramp_time = 0.1\n[wob]\nmean = 1000.0\n";

fn survey_seeds() -> Vec<Vec<u8>> {
    vec![
        read_seed("resources/example_survey.csv"),
        SURVEY_3D.as_bytes().to_vec(),
    ]
}

fn string_seeds() -> Vec<Vec<u8>> {
    vec![read_seed("resources/example_string.csv")]
}

fn scenario_seeds() -> Vec<Vec<u8>> {
    let mut seeds = vec![SCENARIO_WITH_FILES.as_bytes().to_vec()];
    for name in [
        "trip_out_trapezoidal.toml",
        "trip_in_parabolic_fluid.toml",
        "drilling_wob100_50sin.toml",
    ] {
        seeds.push(read_seed(&format!("scenarios/{name}")));
    }
    seeds
}

// ---------------------------------------------------------------------------------------
// Targets

/// What one case ended in.
enum Outcome {
    /// Accepted (and stepped when cheap).
    Accepted,
    /// Refused with a message.
    Refused,
}

/// A case's failure: what is wrong and the input that did it.
type Finding = String;

/// A fuzz target: name and the function that runs case `k` in a scratch folder.
type Target = (
    &'static str,
    fn(&mut fastrand::Rng, &Path) -> Result<Outcome, Finding>,
);

const TARGETS: &[Target] = &[
    ("scenario", scenario_case),
    ("survey", survey_case),
    ("string", string_case),
    ("fmu_strings", fmu_case),
];

fn write(path: &Path, bytes: &[u8]) {
    std::fs::write(path, bytes).unwrap();
}

fn show(bytes: &[u8]) -> String {
    let text = String::from_utf8_lossy(bytes);
    if text.len() > 2000 {
        format!(
            "{}... ({} bytes)",
            &text[..text.floor_char_boundary(2000)],
            bytes.len()
        )
    } else {
        text.into_owned()
    }
}

/// A reader's refusal must be a file error naming `path`.
fn check_file_error(e: &Error, path: &Path, input: &[u8]) -> Result<Outcome, Finding> {
    match e {
        Error::File {
            path: p, message, ..
        } if p == path && !message.is_empty() => Ok(Outcome::Refused),
        other => Err(format!(
            "refusal does not name {}: {other}\ninput:\n{}",
            path.display(),
            show(input)
        )),
    }
}

/// Builds `config` in `dir` and, when cheap, steps it 0.05 s; any refusal is fine.
fn build_and_step(config: &ModelConfig, dir: &Path) -> Outcome {
    let Ok(mut sim) = config.build(dir, 0.0) else {
        return Outcome::Refused;
    };
    let work = 0.05 / sim.time_step() * sim.mesh().segments() as f64;
    if work <= STEP_WORK_BUDGET {
        for k in 0..5 {
            let input = StepInput::ramp_to(-0.01 * k as f64, 0.0);
            if sim.advance(0.01, &input).is_err() {
                return Outcome::Refused;
            }
        }
    }
    Outcome::Accepted
}

fn scenario_case(rng: &mut fastrand::Rng, dir: &Path) -> Result<Outcome, Finding> {
    let input = mutated(rng, &scenario_seeds());
    let path = dir.join("case.toml");
    write(&path, &input);
    write(&dir.join("survey.csv"), &survey_seeds()[0]);
    write(&dir.join("string.csv"), &string_seeds()[0]);
    match ScenarioFile::load(&path) {
        Err(Error::File { message, .. }) if !message.is_empty() => Ok(Outcome::Refused),
        Err(other) => Err(format!(
            "refusal is not a file error: {other}\ninput:\n{}",
            show(&input)
        )),
        Ok(mut file) => {
            let s = &mut file.scenario;
            s.duration = s.duration.min(0.05);
            s.output_step = s.output_step.max(s.duration / 100.0);
            let sim = s.model.build(&file.base, 0.0).expect("validated by load");
            let work = s.duration / sim.time_step() * sim.mesh().segments() as f64;
            if work <= STEP_WORK_BUDGET {
                let _ = file.run(|_| {});
            }
            Ok(Outcome::Accepted)
        }
    }
}

/// A mutated seed written to `dir/file` and read by `read`, whose refusal must name the
/// file; when accepted, `config` of the file is built and stepped.
fn reader_case(
    rng: &mut fastrand::Rng,
    dir: &Path,
    (seeds, file): (Vec<Vec<u8>>, &str),
    read: impl Fn(&Path) -> dynamic_torque_drag::Result<()>,
    config: impl Fn(PathBuf) -> ModelConfig,
) -> Result<Outcome, Finding> {
    let input = mutated(rng, &seeds);
    let path = dir.join(file);
    write(&path, &input);
    if let Err(e) = read(&path) {
        return check_file_error(&e, &path, &input);
    }
    Ok(build_and_step(&config(path), dir))
}

fn survey_case(rng: &mut fastrand::Rng, dir: &Path) -> Result<Outcome, Finding> {
    reader_case(
        rng,
        dir,
        (survey_seeds(), "survey.csv"),
        |path| Well::from_survey_csv(path).map(drop),
        |path| ModelConfig {
            well: WellConfig {
                survey_file: Some(path),
                ..WellConfig::default()
            },
            ..ModelConfig::default()
        },
    )
}

fn string_case(rng: &mut fastrand::Rng, dir: &Path) -> Result<Outcome, Finding> {
    reader_case(
        rng,
        dir,
        (string_seeds(), "string.csv"),
        |path| DrillString::from_csv(path, 2700.0).map(drop),
        |path| ModelConfig {
            string: StringConfig {
                string_file: Some(path),
                ..StringConfig::default()
            },
            ..ModelConfig::default()
        },
    )
}

// The FMU target talks to the exported C functions with the `fmi` crate's C logger
// ([`fmu::c_logger`]), whose messages are collected per thread.

/// A file name for a string parameter: the resource files, other files, devices,
/// folders, enormous and mangled names.
fn hostile_name(rng: &mut fastrand::Rng, dir: &Path, own: &str) -> Vec<u8> {
    let mut name = match rng.u8(0..10) {
        0 => Vec::new(),
        1 => dir.join(own).to_string_lossy().into_owned().into_bytes(),
        2 => b"/dev/zero".to_vec(),
        3 => b"/dev/stdin".to_vec(),
        4 => b"/".to_vec(),
        5 => b"../../../../../../etc/hostname".to_vec(),
        6 => "x".repeat(rng.usize(200..70_000)).into_bytes(),
        7 => b"missing.csv".to_vec(),
        8 => (if own == "survey.csv" {
            "string.csv"
        } else {
            "survey.csv"
        })
        .into(),
        _ => own.as_bytes().to_vec(),
    };
    if rng.u8(0..4) == 0 {
        name = mutated(rng, std::slice::from_ref(&name));
    }
    name.retain(|b| *b != 0);
    name
}

fn fmu_case(rng: &mut fastrand::Rng, dir: &Path) -> Result<Outcome, Finding> {
    let (surveys, strings) = (survey_seeds(), string_seeds());
    let survey = if rng.bool() {
        mutated(rng, &surveys)
    } else {
        surveys[0].clone()
    };
    let string = if rng.bool() {
        mutated(rng, &strings)
    } else {
        strings[0].clone()
    };
    write(&dir.join("survey.csv"), &survey);
    write(&dir.join("string.csv"), &string);
    let names = [
        hostile_name(rng, dir, "survey.csv"),
        hostile_name(rng, dir, "string.csv"),
    ];
    let describe = || {
        format!(
            "survey_file = {:?}, string_file = {:?}\nsurvey.csv:\n{}\nstring.csv:\n{}",
            show(&names[0]),
            show(&names[1]),
            show(&survey),
            show(&string)
        )
    };
    fmu::take_log();
    let functions = &fmu::FUNCTIONS.0;
    // The scratch folder's name needs no percent-encoding.
    let uri = CString::new(format!("file://{}", dir.display())).unwrap();
    let guid = CString::new(DESCRIPTION.guid()).unwrap();
    let values: Vec<CString> = names
        .iter()
        .map(|n| CString::new(n.clone()).unwrap())
        .collect();
    let pointers: Vec<*const c_char> = values.iter().map(|v| v.as_ptr()).collect();
    let mut statuses = Vec::new();
    let mut accepted = false;
    // SAFETY: the calls an importer makes, with valid pointers that outlive them.
    unsafe {
        let c = entry::fmi2Instantiate::<Instance>(
            c"fuzz".as_ptr(),
            1,
            guid.as_ptr(),
            uri.as_ptr(),
            functions,
            0,
            0,
        );
        if c.is_null() {
            return Err(format!("fmi2Instantiate failed\n{}", describe()));
        }
        statuses.push(entry::fmi2SetupExperiment::<Instance>(
            c, 0, 0.0, 0.0, 0, 0.0,
        ));
        statuses.push(entry::fmi2SetString::<Instance>(
            c,
            [400, 401].as_ptr(),
            2,
            pointers.as_ptr(),
        ));
        statuses.push(entry::fmi2EnterInitializationMode::<Instance>(c));
        let mut load = [0.0];
        statuses.push(entry::fmi2GetReal::<Instance>(
            c,
            [10].as_ptr(),
            1,
            load.as_mut_ptr(),
        ));
        let exit = entry::fmi2ExitInitializationMode::<Instance>(c);
        statuses.push(exit);
        if exit == 0 {
            accepted = true;
            for k in 0..3 {
                let hook = [-0.001 * k as f64];
                statuses.push(entry::fmi2SetReal::<Instance>(
                    c,
                    [1].as_ptr(),
                    1,
                    hook.as_ptr(),
                ));
                statuses.push(entry::fmi2DoStep::<Instance>(c, 0.01 * k as f64, 0.01, 1));
            }
            let mut text = [std::ptr::null()];
            statuses.push(entry::fmi2GetString::<Instance>(
                c,
                [410].as_ptr(),
                1,
                text.as_mut_ptr(),
            ));
            statuses.push(entry::fmi2Terminate::<Instance>(c));
        }
        entry::fmi2FreeInstance::<Instance>(c);
    }
    let log = fmu::take_log().join("\n");
    if log.contains("internal error") {
        return Err(format!("panic inside the FMU: {log}\n{}", describe()));
    }
    if let Some(s) = statuses.iter().find(|s| ![0, 1, 3].contains(*s)) {
        return Err(format!("status {s}: {log}\n{}", describe()));
    }
    if statuses.contains(&3) && log.is_empty() {
        return Err(format!("an error without a message\n{}", describe()));
    }
    Ok(if accepted {
        Outcome::Accepted
    } else {
        Outcome::Refused
    })
}

// ---------------------------------------------------------------------------------------
// The loop

fn case_rng(target: usize, case: u64) -> fastrand::Rng {
    fastrand::Rng::with_seed(
        SEED ^ ((target as u64) << 56) ^ case.wrapping_mul(0x9E37_79B9_7F4A_7C15),
    )
}

fn budget() -> Duration {
    let seconds = std::env::var("DTD_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .unwrap_or(15.0);
    Duration::from_secs_f64(seconds)
}

/// `DTD_FUZZ_CASE=target:k`: the one case to replay.
fn replay() -> Option<(String, u64)> {
    let spec = std::env::var("DTD_FUZZ_CASE").ok()?;
    let (name, case) = spec.split_once(':')?;
    Some((name.to_string(), case.parse().ok()?))
}

fn scratch(name: &str) -> PathBuf {
    common::scratch_dir(&format!("fuzz-{name}"))
}

fn fuzz(target: usize) {
    let (name, run) = TARGETS[target];
    let dir = scratch(name);
    let cases: Box<dyn Iterator<Item = u64>> = match replay() {
        Some((n, case)) if n == name => Box::new(std::iter::once(case)),
        Some(_) => Box::new(std::iter::empty()),
        None => Box::new(0..),
    };
    let started = Instant::now();
    let deadline = budget();
    let case_started_ms = AtomicU64::new(u64::MAX);
    let current_case = AtomicU64::new(0);
    let done = AtomicBool::new(false);
    let (mut runs, mut accepted, mut refused, mut findings) = (0u64, 0u64, 0u64, Vec::new());
    std::thread::scope(|scope| {
        // Watchdog: a case that runs too long is a hang.
        scope.spawn(|| {
            while !done.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(200));
                let since = case_started_ms.load(Ordering::Relaxed);
                let now = started.elapsed().as_millis() as u64;
                if since != u64::MAX && now.saturating_sub(since) > CASE_TIME_LIMIT.as_millis() as u64
                {
                    eprintln!(
                        "fuzz: {name}:{} runs longer than {CASE_TIME_LIMIT:?}: a hang (replay with DTD_FUZZ_CASE={name}:{})",
                        current_case.load(Ordering::Relaxed),
                        current_case.load(Ordering::Relaxed)
                    );
                    std::process::abort();
                }
            }
        });
        for case in cases {
            if started.elapsed() > deadline && replay().is_none() {
                break;
            }
            current_case.store(case, Ordering::Relaxed);
            case_started_ms.store(started.elapsed().as_millis() as u64, Ordering::Relaxed);
            CURRENT.with(|c| c.set((target, case)));
            let mut rng = case_rng(target, case);
            let result =
                std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run(&mut rng, &dir)));
            CURRENT.with(|c| c.set((usize::MAX, 0)));
            case_started_ms.store(u64::MAX, Ordering::Relaxed);
            runs += 1;
            match result {
                Ok(Ok(Outcome::Accepted)) => accepted += 1,
                Ok(Ok(Outcome::Refused)) => refused += 1,
                Ok(Err(finding)) => findings.push(format!("{name}:{case}: {finding}")),
                Err(panic) => {
                    let message = panic
                        .downcast_ref::<String>()
                        .cloned()
                        .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                        .unwrap_or_default();
                    findings.push(format!("{name}:{case}: panic: {message}"));
                }
            }
        }
        done.store(true, Ordering::Relaxed);
    });
    let _ = std::fs::remove_dir_all(&dir);
    eprintln!(
        "fuzz {name}: {runs} runs in {:.0} s ({accepted} accepted, {refused} refused), {} findings, peak memory {:.1} MB",
        started.elapsed().as_secs_f64(),
        findings.len(),
        PEAK_BYTES.load(Ordering::Relaxed) as f64 / 1e6
    );
    assert!(
        findings.is_empty(),
        "{} findings (replay one with DTD_FUZZ_CASE=target:case):\n{}",
        findings.len(),
        findings.join("\n\n")
    );
    assert!(
        PEAK_BYTES.load(Ordering::Relaxed) <= PEAK_BOUND_BYTES,
        "peak memory {} bytes",
        PEAK_BYTES.load(Ordering::Relaxed)
    );
}

#[test]
fn fuzz_scenario_toml_reader() {
    fuzz(0);
}

#[test]
fn fuzz_survey_csv_reader() {
    fuzz(1);
}

#[test]
fn fuzz_string_csv_reader() {
    fuzz(2);
}

#[test]
fn fuzz_fmu_string_parameters_and_their_files() {
    fuzz(3);
}
