//! What the heave tests share: the off-bottom load and coupling step, the complex
//! arithmetic of the closed forms, the first harmonic of a sampled run, and a heave
//! brought in over two periods, the inputs of a drawworks over a spring string.

use drawworks::{HeaveProfile, Outputs, StepInputs};

/// Off-bottom string load on the hook [N].
pub const STRING_LOAD_N: f64 = 400e3;
/// Communication step of the tests' coupling [s].
pub const STEP_S: f64 = 1e-3;

/// Complex number (re, im).
pub type C = (f64, f64);

/// Product of two complex numbers.
pub fn mul(a: C, b: C) -> C {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

/// Quotient of two complex numbers.
pub fn div(a: C, b: C) -> C {
    let d = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}

/// Modulus of a complex number.
pub fn abs(a: C) -> f64 {
    a.0.hypot(a.1)
}

/// The first harmonic of `x` at ω over the samples (t, x) (whole periods, uniform): a e^{iωt}.
pub fn harmonic(samples: &[(f64, f64)], w: f64) -> C {
    let n = samples.len() as f64;
    let (mut re, mut im) = (0.0, 0.0);
    for &(t, x) in samples {
        re += x * (w * t).cos();
        im -= x * (w * t).sin();
    }
    (2.0 * re / n, 2.0 * im / n)
}

/// A heave of `amplitude` m at `period` s brought in over two periods.
pub fn heave(period: f64, amplitude: f64) -> HeaveProfile {
    HeaveProfile {
        amplitude,
        period,
        start: 0.0,
        ramp: 2.0 * period,
    }
}

/// The inputs of a drawworks whose hook carries the off-bottom load on a string that is a
/// spring `k_s` to the ground, the floor heaving at `heave` (position, velocity).
pub fn spring_string_inputs(o: &Outputs, k_s: f64, brake: bool, heave: (f64, f64)) -> StepInputs {
    StepInputs {
        hook_load: STRING_LOAD_N - k_s * o.hook_displacement,
        hook_load_rate: -k_s * o.hook_velocity,
        brake_engaged: brake,
        rig_heave: heave.0,
        rig_heave_velocity: heave.1,
        ..StepInputs::default()
    }
}

/// Asserts the active residual and the hook's own motion at `period` within 10 % of the
/// loop's closed form.
pub fn assert_within_the_loop(period: f64, residual: f64, hook: f64, closed: f64) {
    assert!(
        (residual / closed - 1.0).abs() < 0.10,
        "T = {period}: {residual} vs {closed}"
    );
    assert!(
        (hook / closed - 1.0).abs() < 0.10,
        "T = {period}: {hook} vs {closed}"
    );
}
