//! How a model splits one communication step into equal internal sub-steps.
//!
//! A master's step size is not exact: libcosim converts integer-nanosecond time points
//! to seconds and hands over their difference, a master that accumulates `t += h` or
//! computes `(k + 1) h − k h` does the same, so the `h` a model receives differs from the
//! nominal one by about an ulp of the *time* (1.8e-15 s from 8 s on), i.e. by 1e-12 of a
//! 1 ms step and more later. Where `h` is a whole number of maximal sub-steps (1 ms in
//! 2e-4 s sub-steps, the usual case), a plain `ceil(h / dt_max)` then takes one extra,
//! shorter sub-step at irregular steps; an explicit scheme whose sub-step count flips
//! between neighbouring communication steps is a periodically modulated map, and that
//! modulation (every 3-4 steps at 1 ms, i.e. at 2 × 156 Hz) pumped the coupled rig's
//! 156 Hz mode parametrically until it blew up (docs/rig.md §9). [`substeps`] gives every
//! step within [`STEP_JITTER`] of `n · dt_max` the same `n` sub-steps.

/// Relative excess of a step over a whole number of maximal sub-steps that is taken as
/// jitter of the master's clock, not as a longer step: 1e-6, a thousand times the ulp of a
/// time of 1e4 s relative to a 0.1 ms step (2e-9), and physically nothing (sub-steps are
/// chosen with a 10 % margin to any stability limit).
pub const STEP_JITTER: f64 = 1e-6;

/// Number of equal sub-steps of at most `dt_max` (up to [`STEP_JITTER`]) that a step of
/// `h` takes (at least 1): the same for `h` and `h` ± a few ulps. Both must be finite and
/// positive.
pub fn substeps(h: f64, dt_max: f64) -> f64 {
    (h / dt_max * (1.0 - STEP_JITTER)).ceil().max(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Next representable f64 above / below a positive `x`.
    fn up(x: f64) -> f64 {
        f64::from_bits(x.to_bits() + 1)
    }
    fn down(x: f64) -> f64 {
        f64::from_bits(x.to_bits() - 1)
    }

    #[test]
    fn a_step_of_h_plus_or_minus_an_ulp_has_the_same_substeps() {
        for (h, dt_max, n) in [
            (1e-3, 2e-4, 5.0),
            (2e-3, 2e-4, 10.0),
            (5e-3, 2e-4, 25.0),
            (1e-2, 2e-4, 50.0),
            (1e-3, 1e-3, 1.0),
            (2e-2, 1e-3, 20.0),
            (1e-4, 2e-4, 1.0),
        ] {
            let mut lo = h;
            let mut hi = h;
            for _ in 0..1000 {
                assert_eq!(substeps(hi, dt_max), n, "h = {hi:e}, dt_max = {dt_max:e}");
                assert_eq!(substeps(lo, dt_max), n, "h = {lo:e}, dt_max = {dt_max:e}");
                hi = up(hi);
                lo = down(lo);
            }
        }
    }

    #[test]
    fn the_step_sizes_of_a_floating_point_clock_have_the_same_substeps() {
        // (k + 1) h − k h, the step a master computing time points in floating point
        // hands over; from 8 s on it exceeds 1 ms by 1.8e-12 relative, which a plain
        // ceil(h / dt_max) took for a sixth sub-step.
        let (h, dt_max) = (1e-3, 2e-4);
        let mut worst: f64 = 0.0;
        for k in 0..10_000_000u64 {
            let step = (k + 1) as f64 * h - k as f64 * h;
            worst = worst.max((step / h - 1.0).abs());
            assert_eq!(substeps(step, dt_max), 5.0, "step {k}: {step:e}");
        }
        assert!(worst > 1e-12, "the clock does jitter: {worst:e}");
        assert_eq!(((1.0 + 2e-12) * h / dt_max * (1.0 - 1e-12)).ceil(), 6.0);
    }

    #[test]
    fn a_longer_step_takes_more_substeps() {
        let dt_max = 2e-4;
        assert_eq!(substeps(1e-3 * (1.0 + 1e-5), dt_max), 6.0);
        assert_eq!(substeps(1.1e-3, dt_max), 6.0);
        assert_eq!(substeps(0.9e-3, dt_max), 5.0);
        assert_eq!(substeps(1e-9, dt_max), 1.0);
        let dt = 1.1e-3 / substeps(1.1e-3, dt_max);
        assert!(dt <= dt_max);
    }
}
