//! FMI call sequences that random sequences found wrong (issue 25), through the `fmi2`
//! crate's entry points of both FMUs: tiny steps after a hook move (the string), a sliver
//! of a step before a hook-load change (the drawworks), FMU states of the other FMU,
//! damaged or never handed out.

#[path = "common/fmu.rs"]
mod fmu;

use drawworks_fmu::instance::Instance as Dw;
use dynamic_torque_drag_fmu::instance::Instance as Dtd;
use fmu::{ERROR, Fmu, OK, take_log};

/// DynamicTorqueDrag's value references.
const HOOK_DISPLACEMENT: u32 = 1;

/// Drawworks' value references.
const DW_HOOK_LOAD: u32 = 1;
const DW_HOOK_DISPLACEMENT: u32 = 10;
const DW_LINE_FORCE: u32 = 18;
const DW_BRAKE_ENGAGED: u32 = 300;

/// Every Real output of `M`, read: asserts the call is OK and every value finite.
fn outputs_finite<M: fmi2::Model>(fmu: &Fmu<M>, when: &str) -> Vec<f64> {
    let vrs: Vec<u32> = M::description()
        .reals
        .iter()
        .filter(|v| v.causality == fmi2::Causality::Output)
        .map(|v| v.vr)
        .collect();
    let (status, values) = fmu.get_real(&vrs);
    assert!(status <= fmu::WARNING, "{when}: {:?}", take_log());
    for (vr, x) in vrs.iter().zip(&values) {
        assert!(x.is_finite(), "{when}: output {vr} = {x}");
    }
    values
}

#[test]
fn a_hook_move_faster_than_its_input_range_within_a_step_is_refused_and_changes_nothing() {
    // Found: move the hook 1 cm, then step h: the hook load went as dx/h² with fmi2OK
    // (-1.3e12 N at 1e-6 s, -inf at 1e-300 s).
    let fmu = Fmu::<Dtd>::initialized(None, 0.0, &[]);
    assert_eq!(fmu.step(0.0, 0.01), OK);
    let before = outputs_finite(&fmu, "after the first step");
    assert_eq!(fmu.set_real(&[HOOK_DISPLACEMENT], &[-0.01]), OK);
    for h in [1e-3 * 0.999, 1e-6, 1e-12, 1e-300] {
        take_log();
        assert_eq!(fmu.step(0.01, h), ERROR, "h = {h}");
        let log = take_log().join("\n");
        assert!(
            log.contains("beyond the 10 m/s of hook_velocity's range"),
            "h = {h}: {log}"
        );
        assert_eq!(outputs_finite(&fmu, "after a refusal"), before, "unchanged");
    }
    // 1 cm in 1 ms is 10 m/s, the range's edge: taken.
    assert_eq!(fmu.step(0.01, 1e-3), OK, "{:?}", take_log());
    outputs_finite(&fmu, "after the move");
}

#[test]
fn a_master_accumulating_its_time_gets_a_refusal_for_the_last_sliver_not_an_absurd_load() {
    // OMSimulator's way: t += h, then a last step of stop - t, a sliver of rounding. The
    // hook, set each step from a drawworks' position at the step start, moves at 0.5 m/s.
    let fmu = Fmu::<Dtd>::initialized(None, 0.0, &[]);
    let (h, stop): (f64, f64) = (0.1, 1.0);
    let mut t = 0.0;
    let mut loads = Vec::new();
    let mut refused = 0;
    while stop - t > 0.0 {
        let step = h.min(stop - t);
        assert_eq!(fmu.set_real(&[HOOK_DISPLACEMENT], &[-0.5 * t]), OK);
        let status = fmu.step(t, step);
        let values = outputs_finite(&fmu, &format!("t = {t}"));
        if status == OK {
            loads.push(values[0]);
            t += step;
        } else {
            assert_eq!(status, ERROR);
            assert!(step < 1e-12, "only the sliver is refused: {step} s");
            let log = take_log().join("\n");
            assert!(log.contains("m/s"), "{log}");
            refused += 1;
            break;
        }
    }
    assert_eq!(refused, 1, "t = {t:e} after 10 steps of 0.1");
    let (lo, hi) = loads
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
    assert!(hi - lo < 0.5 * hi, "hook loads {lo}..{hi} N");
    // The instance goes on: the master may still step to its stop time.
    assert_eq!(fmu.set_real(&[HOOK_DISPLACEMENT], &[-0.5 * stop]), OK);
    assert_eq!(fmu.step(t, 0.01), OK, "{:?}", take_log());
}

/// The drawworks holding `load` with the brake off, the lever at rest.
fn drawworks(load: f64) -> Fmu<Dw> {
    let fmu = Fmu::<Dw>::initialized(None, 0.0, &[(DW_HOOK_LOAD, load)]);
    assert_eq!(fmu.set_boolean(&[DW_BRAKE_ENGAGED], &[0]), OK);
    fmu
}

#[test]
fn the_drawworks_hook_load_slope_does_not_divide_by_a_sliver_of_a_step() {
    // Found: after one 1e-12 s step, a 10 kN change of hook_load moved the hook 54.8 km
    // in 0.01 s (after 1e-6 s, the line force was 2.2 times its value). With a sliver
    // before the change, the drawworks now does what it does without one.
    let (load, h) = (4e5, 0.01);
    let run = |sliver: Option<f64>| {
        let fmu = drawworks(load);
        let mut t = 0.0;
        for _ in 0..10 {
            assert_eq!(fmu.step(t, h), OK);
            t += h;
        }
        if let Some(s) = sliver {
            assert_eq!(fmu.step(t, s), OK);
            t += s;
        }
        assert_eq!(fmu.set_real(&[DW_HOOK_LOAD], &[load + 1e4]), OK);
        assert_eq!(fmu.step(t, h), OK);
        let (status, v) = fmu.get_real(&[DW_HOOK_DISPLACEMENT, DW_LINE_FORCE]);
        assert_eq!(status, OK);
        v
    };
    let plain = run(None);
    for sliver in [1e-12, 1e-6] {
        let v = run(Some(sliver));
        assert!(
            (v[0] - plain[0]).abs() < 1e-3 * plain[0].abs() + 1e-6,
            "sliver {sliver}: hook at {} m, without {} m",
            v[0],
            plain[0]
        );
        assert!(
            (v[1] - plain[1]).abs() < 1e-3 * plain[1],
            "sliver {sliver}: line force {} N, without {} N",
            v[1],
            plain[1]
        );
    }
}

#[test]
fn a_state_of_the_other_fmu_is_refused_by_both() {
    // Found: DynamicTorqueDrag segfaulted on a Drawworks state; Drawworks read garbage
    // of a DynamicTorqueDrag state and answered fmi2OK.
    let string = Fmu::<Dtd>::initialized(None, 0.0, &[]);
    let rig = drawworks(4e5);
    assert_eq!(string.step(0.0, 0.01), OK);
    assert_eq!(rig.step(0.0, 0.01), OK);
    let (mut s, mut r) = (std::ptr::null_mut(), std::ptr::null_mut());
    assert_eq!(string.get_state(&mut s), OK);
    assert_eq!(rig.get_state(&mut r), OK);
    let rig_before = outputs_finite(&rig, "before");
    take_log();
    assert_eq!(rig.set_state(s), ERROR);
    assert_eq!(string.set_state(r), ERROR);
    let log = take_log().join("\n");
    assert!(log.contains("an FMUstate of another FMU"), "{log}");
    // Serialized, each names the other.
    let (status, bytes) = string.serialize(s);
    assert_eq!(status, OK);
    let (status, state) = rig.deserialize(&bytes);
    assert_eq!((status, state), (ERROR, std::ptr::null_mut()));
    let log = take_log().join("\n");
    assert!(
        log.contains("a state of FMU `DynamicTorqueDrag`")
            && log.contains("not of this FMU `Drawworks`"),
        "{log}"
    );
    // Neither is freed by the other, nor serialized.
    assert_eq!(rig.free_state(&mut s), ERROR);
    assert_eq!(rig.serialize(s).0, ERROR);
    assert!(!s.is_null());
    assert_eq!(outputs_finite(&rig, "after"), rig_before, "unchanged");
    assert_eq!(rig.step(0.01, 0.01), OK);
    assert_eq!(string.free_state(&mut s), OK);
    assert_eq!(rig.free_state(&mut r), OK);
    assert!(s.is_null() && r.is_null());
}

#[test]
fn a_pointer_that_is_no_state_of_this_fmu_is_refused_unread() {
    let fmu = Fmu::<Dtd>::initialized(None, 0.0, &[]);
    let mut garbage = [0xA5u8; 64];
    let pointer = garbage.as_mut_ptr().cast();
    take_log();
    assert_eq!(fmu.set_state(pointer), ERROR);
    let mut slot = pointer;
    assert_eq!(fmu.get_state(&mut slot), ERROR, "not overwritten in place");
    assert_eq!(fmu.free_state(&mut slot), ERROR);
    assert_eq!(garbage, [0xA5u8; 64]);
    // A freed state is no state either.
    let mut state = std::ptr::null_mut();
    assert_eq!(fmu.get_state(&mut state), OK);
    let freed = state;
    assert_eq!(fmu.free_state(&mut state), OK);
    assert_eq!(fmu.set_state(freed), ERROR);
    let log = take_log().join("\n");
    assert!(log.contains("not an FMUstate of this FMU"), "{log}");
}

#[test]
fn a_damaged_serialized_state_is_refused_with_a_message() {
    // Found: a deserialized state with out-of-range or non-finite values was accepted and
    // the next step returned NaN or inf with fmi2OK.
    let fmu = Fmu::<Dtd>::initialized(None, 0.0, &[]);
    assert_eq!(fmu.set_real(&[HOOK_DISPLACEMENT], &[-0.005]), OK);
    assert_eq!(fmu.step(0.0, 0.01), OK);
    let mut state = std::ptr::null_mut();
    assert_eq!(fmu.get_state(&mut state), OK);
    let (status, bytes) = fmu.serialize(state);
    assert_eq!(status, OK);
    let text = String::from_utf8(bytes).unwrap();
    let (status, good) = fmu.deserialize(text.as_bytes());
    assert_eq!(status, OK, "{:?}", take_log());
    assert_eq!(fmu.set_state(good), OK);
    // The first value of a named array replaced.
    let edit = |field: &str, value: &str| {
        let key = format!("\"{field}\":[");
        let start = text.find(&key).unwrap_or_else(|| panic!("{field}: {text}")) + key.len();
        let end = start + text[start..].find([',', ']']).unwrap();
        format!("{}{value}{}", &text[..start], &text[end..])
    };
    let before = outputs_finite(&fmu, "before");
    for (damaged, what) in [
        (edit("velocity", "1e300"), "velocity[0]"),
        (edit("displacement", "null"), "a damaged state"),
        (edit("rotary_speed", "-5e4"), "rotary_speed[0]"),
        (text.replace("\"format\":1", "\"format\":2"), "format 2"),
        (
            text[..text.len() / 2].to_string(),
            "not a serialized FMU state",
        ),
    ] {
        take_log();
        let (status, state) = fmu.deserialize(damaged.as_bytes());
        assert_eq!((status, state), (ERROR, std::ptr::null_mut()), "{what}");
        let log = take_log().join("\n");
        assert!(log.contains(what), "{what}: {log}");
    }
    assert_eq!(outputs_finite(&fmu, "after"), before, "unchanged");
    assert_eq!(fmu.step(0.01, 0.01), OK);
}

#[test]
fn set_calls_with_no_variables_after_terminate_are_refused() {
    let fmu = Fmu::<Dw>::initialized(None, 0.0, &[]);
    assert_eq!(fmu.set_real(&[], &[]), OK);
    assert_eq!(fmu.terminate(), OK);
    for status in [
        fmu.set_real(&[], &[]),
        fmu.set_integer(&[], &[]),
        fmu.set_boolean(&[], &[]),
        fmu.set_string(&[], &[]),
    ] {
        assert_eq!(status, ERROR);
    }
}

#[test]
fn input_derivatives_of_orders_the_fmu_cannot_use_are_refused() {
    // Found: order 0, -1 and NaN values were taken (Drawworks: any order of the lever).
    let string = Fmu::<Dtd>::initialized(None, 0.0, &[]);
    let rig = drawworks(4e5);
    for (vr, order, value) in [(1, 0, 1.0), (1, -1, 1.0), (1, 1, f64::NAN), (5, 0, 1.0)] {
        assert_eq!(string.set_derivatives(&[vr], &[order], &[value]), ERROR);
    }
    for (vr, order, value) in [
        (1, 0, 1.0),
        (2, -1, 1.0),
        (2, 2, 1.0),
        (2, 7, 1.0),
        (1, 1, f64::INFINITY),
    ] {
        assert_eq!(
            rig.set_derivatives(&[vr], &[order], &[value]),
            ERROR,
            "{vr} {order}"
        );
    }
    assert_eq!(string.set_derivatives(&[1], &[1], &[0.1]), OK);
    assert_eq!(rig.set_derivatives(&[1, 2], &[1, 1], &[1e3, 0.0]), OK);
    assert_eq!(string.setup(0.0, None), ERROR, "after initialization");
    let fresh = Fmu::<Dw>::new(None);
    assert_eq!(fresh.setup(2.0, Some(1.0)), ERROR);
    assert_eq!(fresh.setup(2.0, Some(f64::NAN)), ERROR);
    assert_eq!(fresh.setup(2.0, Some(3.0)), OK);
}
