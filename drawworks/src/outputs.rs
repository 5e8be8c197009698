//! What the drawworks reports, below both the model that computes it and the declaration
//! that publishes it (the modules `model` and `variables`, which use this one).

use serde::{Deserialize, Serialize};

/// Results at the current time (functions of the state only).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Outputs {
    /// Time [s].
    pub time: f64,
    /// Hook displacement [m, + down, 0 at start].
    pub hook_displacement: f64,
    /// Hook velocity [m/s, + down].
    pub hook_velocity: f64,
    /// Fast-line tension [N].
    pub fast_line_tension: f64,
    /// Dead-line tension [N].
    pub dead_line_tension: f64,
    /// What the weight indicator shows: `lines × dead_line_tension`, travelling equipment
    /// included [N].
    pub measured_hook_load: f64,
    /// Drum speed [rad/s, + hoisting].
    pub drum_speed: f64,
    /// Motor torque at the motor shaft, all motors [N·m, + hoisting].
    pub motor_torque: f64,
    /// Motor power `τ_m ω_m` at the motor speed the drive set its torque with (the last
    /// sub-step's start), so never above `motor_power_limit` [W, + motoring, − regenerating].
    pub motor_power: f64,
    /// Pull of all lines on the travelling block [N].
    pub line_force: f64,
    /// Brake torque on the drum [N·m, + hoisting].
    pub brake_torque: f64,
    /// Effective drum radius [m].
    pub drum_radius: f64,
    /// Sheave friction state σ [1]: +1 hoisting, −1 lowering.
    pub sheave_friction: f64,
    /// WOB inferred at surface: the tare minus the filtered weight-indicator reading [N].
    pub surface_wob: f64,
    /// Whether the autodriller has seen the bit tag bottom.
    pub tagged: bool,
    /// Hook speed the drive follows: the lever, or the autodriller's command [m/s, + down].
    pub hook_speed_command: f64,
    /// Heave the compensator takes up [m]: passive, the stroke from mid-stroke (+
    /// extended, the hook lower under the block); active, the hook lowered against the
    /// rig floor by the drum beyond the driller's path; none, 0.
    pub compensator_stroke: f64,
    /// The heave the compensator left to the hook [m, + up]: the floor's heave since the
    /// start minus `compensator_stroke`.
    pub hook_heave_residual: f64,
}
