//! The slips and stands inputs through the FMI entry points (SPEC §11, docs/rig.md): a
//! stand broken out in the slips, refusals outside them and beyond the string, an FMU
//! state taken before a connection restored after it.

#[path = "common/fmu.rs"]
mod fmu;

use dynamic_torque_drag_fmu::instance::Instance as Dtd;
use fmu::{ERROR, Fmu, OK, take_log};

const HOOK_DISPLACEMENT: u32 = 1;
const HOOK_LOAD: u32 = 10;
const IN_SLIPS: u32 = 1100;
const STANDS_REMOVED: u32 = 1101;
const SLIPS_LOAD: u32 = 1103;
const BIT_DEPTH: u32 = 1104; // bit_measured_depth
const TOP_DISPLACEMENT: u32 = 1105;

fn real(fmu: &Fmu<Dtd>, vr: u32) -> f64 {
    let (status, values) = fmu.get_real(&[vr]);
    assert_eq!(status, OK, "{:?}", take_log());
    values[0]
}

/// Pulls the hook up `distance` m in steps of `h` from time `t`; returns the time after.
fn pull(fmu: &Fmu<Dtd>, mut t: f64, distance: f64, h: f64) -> f64 {
    let start = real(fmu, TOP_DISPLACEMENT);
    let steps = (distance / (0.5 * h)).round() as usize;
    for k in 1..=steps {
        let x = start - distance * k as f64 / steps as f64;
        assert_eq!(fmu.set_real(&[HOOK_DISPLACEMENT], &[x]), OK);
        assert_eq!(fmu.step(t, h), OK, "{:?}", take_log());
        t += h;
    }
    t
}

#[test]
fn a_stand_comes_out_in_the_slips_and_a_stored_state_goes_back_across_the_connection() {
    let fmu = Fmu::<Dtd>::initialized(None, 0.0, &[]);
    let h = 0.01;
    let weight = real(&fmu, HOOK_LOAD);
    assert_eq!(real(&fmu, BIT_DEPTH), 2700.0);
    // Outside the slips: refused, nothing changes.
    take_log();
    assert_eq!(fmu.set_integer(&[STANDS_REMOVED], &[1]), ERROR);
    assert!(take_log().join("\n").contains("only while in_slips"));
    assert_eq!(fmu.get_integer(&[STANDS_REMOVED]).1, [0]);
    // Pull a stand, stop, set the slips.
    let mut t = pull(&fmu, 0.0, 28.0, h);
    for _ in 0..100 {
        assert_eq!(fmu.step(t, h), OK);
        t += h;
    }
    assert_eq!(fmu.set_boolean(&[IN_SLIPS], &[1]), OK);
    assert_eq!(fmu.step(t, h), OK);
    t += h;
    assert_eq!(real(&fmu, HOOK_LOAD), 0.0);
    let held = real(&fmu, SLIPS_LOAD);
    assert!(
        held > 0.5 * weight,
        "{held} N in the slips, {weight} N at the start"
    );
    let mut before = std::ptr::null_mut();
    assert_eq!(fmu.get_state(&mut before), OK);
    let stored_at = t;
    let bit = real(&fmu, BIT_DEPTH);
    // Break the stand out.
    assert_eq!(fmu.set_integer(&[STANDS_REMOVED], &[1]), OK);
    assert_eq!(fmu.step(t, h), OK, "{:?}", take_log());
    t += h;
    let top = real(&fmu, TOP_DISPLACEMENT);
    println!(
        "after the break-out: top {top:.4} m, bit {bit:.4} -> {:.4} m, slips load {held:.0} -> {:.0} N",
        real(&fmu, BIT_DEPTH),
        real(&fmu, SLIPS_LOAD)
    );
    assert!(top.abs() < 0.1, "the new top at {top} m, by the table");
    assert!((real(&fmu, BIT_DEPTH) - bit).abs() < 0.01);
    assert!(real(&fmu, SLIPS_LOAD) < held);
    // Too many stands: refused, nothing changes.
    take_log();
    assert_eq!(fmu.set_integer(&[STANDS_REMOVED], &[200]), OK);
    assert_eq!(fmu.step(t, h), ERROR);
    assert!(take_log().join("\n").contains("would be left"));
    assert_eq!(fmu.get_integer(&[STANDS_REMOVED]).1, [1]);
    assert!((real(&fmu, TOP_DISPLACEMENT) - top).abs() < 1e-12);
    // The hook meets the new top; the slips come out; the string follows the hook.
    assert_eq!(fmu.set_real(&[HOOK_DISPLACEMENT], &[top]), OK);
    assert_eq!(fmu.set_boolean(&[IN_SLIPS], &[0]), OK);
    assert_eq!(fmu.step(t, h), OK, "{:?}", take_log());
    t += h;
    assert!(
        (real(&fmu, TOP_DISPLACEMENT) - top).abs() < 1e-9,
        "the top stays where the hook took it"
    );
    assert!(real(&fmu, HOOK_LOAD) > 0.9 * held);
    pull(&fmu, t, 1.0, h);
    // A state from before the connection: the longer string comes back.
    assert_eq!(fmu.set_state(before), OK, "{:?}", take_log());
    assert_eq!(real(&fmu, SLIPS_LOAD), held);
    assert_eq!(real(&fmu, BIT_DEPTH), bit);
    assert_eq!(fmu.get_integer(&[STANDS_REMOVED]).1, [0]);
    assert_eq!(fmu.get_boolean(&[IN_SLIPS]).1, [1]);
    let (status, bytes) = fmu.serialize(before);
    assert_eq!(status, OK);
    assert_eq!(fmu.set_integer(&[STANDS_REMOVED], &[1]), OK);
    assert_eq!(fmu.step(stored_at, h), OK, "{:?}", take_log());
    let (status, again) = fmu.deserialize(&bytes);
    assert_eq!(status, OK);
    assert_eq!(fmu.set_state(again), OK, "{:?}", take_log());
    assert_eq!(real(&fmu, SLIPS_LOAD), held);
}

#[test]
fn a_negative_stand_length_is_refused() {
    let fmu = Fmu::<Dtd>::new(None);
    assert_eq!(fmu.setup(0.0, None), OK);
    take_log();
    assert_eq!(fmu.set_real(&[1102], &[-28.0]), ERROR);
    assert!(take_log().join("\n").contains("stand_length"));
}

#[test]
fn a_string_set_in_the_slips_before_initialization_shows_it_in_initialization_mode() {
    // A master (libcosim) reads the initial outputs in initialization mode and hands the
    // hook load to the drawworks, which starts in equilibrium with it: in the slips that
    // must be 0, the string's weight on the slips (it was the whole string before).
    let fmu = Fmu::<Dtd>::new(None);
    assert_eq!(fmu.setup(0.0, None), OK);
    assert_eq!(fmu.set_boolean(&[IN_SLIPS], &[1]), OK);
    assert_eq!(fmu.enter(), OK);
    let hook = real(&fmu, HOOK_LOAD);
    let held = real(&fmu, SLIPS_LOAD);
    assert_eq!(hook, 0.0, "the hook load in initialization mode");
    assert_eq!(fmu.exit(), OK);
    assert_eq!(real(&fmu, HOOK_LOAD), 0.0);
    assert_eq!(
        real(&fmu, SLIPS_LOAD),
        held,
        "the same load on the slips after it"
    );
    let free = Fmu::<Dtd>::initialized(None, 0.0, &[]);
    assert_eq!(
        held,
        real(&free, HOOK_LOAD),
        "the slips carry what the hook would"
    );
}
