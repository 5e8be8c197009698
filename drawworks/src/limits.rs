//! The bounds of the drawworks' inputs and of its sub-step, below both the model that
//! enforces them and the declaration that publishes them (the modules `model` and
//! `variables`, which use this one).

use model_kit::Range;

/// A load this far below zero [N] is taken as a master's rounding of 0 where only a pull
/// is possible (the slips load; the hook load at initialization, the string hanging).
pub const HOOK_LOAD_ROUNDING_N: f64 = 1.0;
/// Valid hook loads [N]: 2000 t either way, beyond the largest hook ratings (1250 t).
/// Negative, the string's top in compression pushes the hook up (a top drive made up on
/// the string): the travelling equipment rests on the string, the lines going slack once
/// the push exceeds its weight.
pub const HOOK_LOAD_RANGE_N: Range<f64> = Range::new(-2e7, 2e7);
/// Valid slips loads [N]: from the rounding of 0 to 2000 t (the slips only carry).
pub const SLIPS_LOAD_RANGE_N: Range<f64> = Range::new(-HOOK_LOAD_ROUNDING_N, 2e7);
/// Valid hook speed commands [m/s, + down]: beyond the fastest blocks (about 2 m/s).
pub const HOOK_SPEED_COMMAND_RANGE_M_S: Range<f64> = Range::new(-10.0, 10.0);
/// Valid WOB set points [N]: the string scenarios' WOB range.
pub const WOB_SETPOINT_RANGE_N: Range<f64> = Range::new(0.0, 5e6);
/// Valid rig heaves [m, + up]: beyond the largest heave a floater drills or hangs off in
/// (design storms give some 15 m).
pub const RIG_HEAVE_RANGE_M: Range<f64> = Range::new(-30.0, 30.0);
/// Valid rig heave velocities [m/s, + up]: a 30 m heave at a 10 s period moves at 9.4 m/s.
pub const RIG_HEAVE_VELOCITY_RANGE_M_S: Range<f64> = Range::new(-20.0, 20.0);
/// Smallest `max_substep` [s].
pub const MIN_SUBSTEP_S: f64 = 1e-6;
