//! The drawworks in time: states, the sub-stepped integration, inputs and outputs.
//!
//! Signs: the block (hook) displacement and velocity are positive **down**, as the string's
//! hook displacement; the drum speed, motor torque and brake torque are positive in the
//! **hoisting** direction (drum spooling line in), so the motor power `τ_m ω_m` is positive
//! when the motor drives the load up and negative when it holds a load going down
//! (regenerative braking).
//!
//! Equations (one sub-step `dt`, symplectic Euler: speeds first, then positions with the new
//! speeds; no direct feedthrough, every output is a function of the state):
//!
//! - Line stretch seen at the hook, `e = e₀ + x + s/n` (x block displacement, s line spooled
//!   in since the start, e₀ the stretch of the initial equilibrium), line pull on the block
//!   `F = k e + c ė` with `ė = v + r ω/n` (zero when the line is slack).
//! - Block and tackle ([`crate::tackle`]): `F_fast`, `T_dead` from `F` and the sheave
//!   friction state σ, which turns over with the fast-line travel `r ω dt`.
//! - Travelling block: `m dv/dt = m g + W − F` (W the hook load of the string, down;
//!   negative, the string's top in compression pushes the block up, as a top drive made
//!   up on the string: the lines only pull, `F ≥ 0`, so once the push exceeds the
//!   travelling weight the lines go slack and the block rests on the string, the drum
//!   paying out slack line until the block pulls it taut again).
//! - Drum: `J dω/dt = G τ_m − r F_fast + τ_b`, the brake torque `τ_b` Coulomb-like with
//!   sticking: it takes whatever value up to `brake_holding_torque` stops the drum.
//! - Motor: PI loop on the drum speed set by the driller's hook speed command,
//!   `ω_ref = −n v_cmd / r`; torque limited to `motor_torque_limit` and to
//!   `motor_power_limit / |ω_m|`; the integral stops while the torque saturates. With the
//!   brake engaged the drive is off (τ_m = 0) and its integral holds the load torque, so
//!   that releasing the brake hands the load to the motor without a jump (as AC drives
//!   prove torque before opening the brake).
//! - Active heave compensation: the hook offset follows the measured heave through the
//!   loop's lag and bandwidth, the drum's reference speed gets its rate and the motor its
//!   inertia feed-forward `J ω̇_ref`, and, as on the drives of active-heave-compensated
//!   drawworks, a load-torque feed-forward `r F_fast` from the measured fast-line tension:
//!   the tension of the current sheave friction state (the dead-line load cell's reading
//!   through the tackle for the direction the line runs, [`crate::tackle`]), so that its
//!   jump between the hoisting and the lowering split at each reversal of the drum is not
//!   left to the speed loop (whose integral then holds only what the feed-forwards miss).
//! - Autodriller (`control_mode = autodriller`, as the WOB-mode autodrillers of land rigs):
//!   the driller's lever is replaced by `v_cmd = clamp(K_p e + K_i ∫e dt, 0, rop_limit)`
//!   with `e = wob_setpoint − surface_wob`, the integral running only on bottom (after
//!   the tag: no wind-up on the approach) and frozen while the command saturates or the
//!   brake is set. The WOB is inferred at surface, the only place a rig
//!   can measure it, and shown in every control mode as on a driller's console:
//!   `surface_wob = tare − H_f`, `H_f` the weight-indicator reading (`n T_dead`) through
//!   a first-order filter. Off bottom the tare follows the filtered
//!   reading with a delay of `tare_delay` to 2 `tare_delay`; the bit tags bottom when the
//!   reading falls `tag_threshold` below the tare, and the tare is then held: the
//!   off-bottom load just before the tag. Before the tag the error is the whole set point
//!   and the block runs down at `rop_limit`. In a deviated well the surface WOB differs
//!   from the WOB at the bit by the change of the string's drag, and by the sheave
//!   friction, which makes the weight indicator read the lowering load heavier
//!   ([`crate::tackle`]: × 1.186 on 10 lines at K = 0.9615).

use model_kit::Range;
use model_kit::units::GRAVITY_M_S2;
use serde::{Deserialize, Serialize};

use std::collections::VecDeque;

use crate::config::{ControlMode, DrawworksConfig, HeaveCompensation};
use crate::error::{Error, Result};
use crate::tackle::{Tensions, friction_after_travel, tensions};

pub use crate::limits::{
    HOOK_LOAD_RANGE_N, HOOK_LOAD_ROUNDING_N, HOOK_SPEED_COMMAND_RANGE_M_S, MIN_SUBSTEP_S,
    RIG_HEAVE_RANGE_M, RIG_HEAVE_VELOCITY_RANGE_M_S, SLIPS_LOAD_RANGE_N, WOB_SETPOINT_RANGE_N,
};
pub use crate::outputs::Outputs;

/// Longest communication step accepted [s].
pub const MAX_STEP_S: f64 = 1.0e4;
/// Most sub-steps one call may take (a few seconds of computing at some 20 ns each): a
/// step needing more is refused before it starts, so no call runs unbounded.
pub const MAX_SUBSTEPS_PER_CALL: f64 = 1e8;
/// Fraction of the inverse fastest rate the internal step never exceeds.
const RATE_SAFETY: f64 = 0.1;

/// Inputs over one communication step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct StepInputs {
    /// Hook load of the string at the step start: force of the string alone on the hook,
    /// down [N]; negative, the string's top pushes the hook up (the travelling equipment
    /// rests on it, the lines slack once the push exceeds its weight).
    pub hook_load: f64,
    /// Rate of the hook load over the step, where the master knows it [N/s]; 0 holds it.
    pub hook_load_rate: f64,
    /// The driller's lever: hook speed wanted [m/s, + down].
    pub hook_speed_command: f64,
    /// Brake set (drive off).
    pub brake_engaged: bool,
    /// WOB the autodriller holds [N] (`autodriller` mode).
    pub wob_setpoint: f64,
    /// The string sits in the slips, latched in the elevator: the hook cannot rise until
    /// the lines lift the whole `hook_load` + `slips_load`; until then the hook carries
    /// only what the lines pull beyond the travelling weight.
    pub string_in_slips: bool,
    /// Heave of the rig floor at the step start: its vertical position relative to the sea
    /// floor [m, + up]; the crown moves with it.
    pub rig_heave: f64,
    /// Rate of the heave over the step [m/s, + up]: the floor moves from `rig_heave` at
    /// this speed.
    pub rig_heave_velocity: f64,
    /// Load of the string on the slips (the string model's `slips_load`) [N, >= 0]: with
    /// `string_in_slips` the elevator latched on it holds the hook down with it too.
    pub slips_load: f64,
}

/// One heave sample of the active compensator's measurement history: time [s], heave [m],
/// heave velocity [m/s].
pub type HeaveSample = [f64; 3];

/// Everything that evolves in time: copy it to roll back, serialize it to store it.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct State {
    /// Time [s].
    pub time: f64,
    /// Block (hook) displacement since the start [m, + down].
    pub block_displacement: f64,
    /// Block velocity [m/s, + down].
    pub block_velocity: f64,
    /// Line spooled onto the drum since the start [m, + in].
    pub line_spooled: f64,
    /// Drum speed [rad/s, + hoisting].
    pub drum_speed: f64,
    /// Line stretch seen at the hook in the initial equilibrium [m].
    pub initial_stretch: f64,
    /// Integral term of the speed loop, as drum torque [N·m] (active: beyond the load
    /// feed-forward).
    pub speed_integral: f64,
    /// Motor torque applied in the last sub-step [N·m, motor shaft].
    pub motor_torque: f64,
    /// Motor power of the last sub-step, at its start speed [W].
    pub motor_power: f64,
    /// Brake torque applied in the last sub-step [N·m, drum].
    pub brake_torque: f64,
    /// Sheave friction state σ: +1 hoisting, −1 lowering, 0 hung without running
    /// ([`crate::tackle`]).
    pub sheave_friction: f64,
    /// Weight-indicator reading through the autodriller's filter [N].
    pub filtered_hook_load: f64,
    /// Autodriller's tare: the off-bottom reading [N].
    pub tare: f64,
    /// Reading that becomes the tare after the next `tare_delay` [N].
    pub tare_candidate: f64,
    /// Time since the tare was last renewed [s].
    pub tare_clock: f64,
    /// The bit has tagged bottom (the tare is held).
    pub tagged: bool,
    /// Integral term of the autodriller [m/s].
    pub wob_integral: f64,
    /// Hook speed command of the last sub-step [m/s, + down].
    pub hook_speed_command: f64,
    /// Heave of the rig floor at the start [m, + up]: the block's displacement is measured
    /// against the sea floor from there.
    pub initial_heave: f64,
    /// Heave of the rig floor now [m, + up].
    pub heave: f64,
    /// Heave velocity over the current step [m/s, + up].
    pub heave_velocity: f64,
    /// Passive: the compensator's stroke from mid-stroke [m, + extended].
    pub stroke: f64,
    /// Passive: its rate [m/s].
    pub stroke_velocity: f64,
    /// Passive: the stroke at the start [m].
    pub initial_stroke: f64,
    /// Passive: the load the gas spring carries at mid-stroke, its pre-charge [N].
    pub compensator_load: f64,
    /// Active: the hook offset the loop asks for against the rig floor [m, + down].
    pub compensation_offset: f64,
    /// Active: the driller's (or autodriller's) hook path since the start, integrated
    /// while the brake is released [m, + down].
    pub driller_path: f64,
    /// Active: the heave samples the delayed measurement still needs (oldest first).
    pub heave_history: VecDeque<HeaveSample>,
    /// Active: the motor could not follow the heave in the last step.
    pub compensation_saturated: bool,
}

impl State {
    /// Refuses a state no drawworks reaches: a non-finite value, a negative time, a sheave
    /// friction state outside [-1, 1].
    pub fn validate(&self) -> Result<()> {
        let values = [
            self.time,
            self.block_displacement,
            self.block_velocity,
            self.line_spooled,
            self.drum_speed,
            self.initial_stretch,
            self.speed_integral,
            self.motor_torque,
            self.motor_power,
            self.brake_torque,
            self.sheave_friction,
            self.filtered_hook_load,
            self.tare,
            self.tare_candidate,
            self.tare_clock,
            self.wob_integral,
            self.hook_speed_command,
            self.initial_heave,
            self.heave,
            self.heave_velocity,
            self.stroke,
            self.stroke_velocity,
            self.initial_stroke,
            self.compensator_load,
            self.compensation_offset,
            self.driller_path,
        ];
        if values.iter().any(|v| !v.is_finite())
            || self.heave_history.iter().flatten().any(|v| !v.is_finite())
            || self.time < 0.0
            || self.sheave_friction.abs() > 1.0
        {
            return Err(Error::InvalidState(format!(
                "every value must be finite, the time >= 0 and the sheave friction in [-1, 1]: {self:?}"
            )));
        }
        Ok(())
    }
}

/// A running drawworks with its hoisting system.
#[derive(Debug, Clone)]
pub struct Drawworks {
    config: DrawworksConfig,
    dt_max: f64,
    state: State,
    outputs: Outputs,
    /// Legal but noteworthy events of the last step (the motor could not follow the heave).
    warnings: Vec<String>,
}

/// Fraction of the measurement lag between two kept heave samples: the delayed heave is
/// extrapolated from the newest sample at least the lag old with its velocity.
const HEAVE_SAMPLE_FRACTION: f64 = 0.01;

impl Drawworks {
    /// Validates `config`; the drawworks starts at rest holding no string (`initialize`
    /// sets the load).
    pub fn new(config: DrawworksConfig) -> Result<Self> {
        config.validate()?;
        let c = &config;
        let n = f64::from(c.lines);
        let r = c.drum_radius;
        // Passive: the block above the compensator is lighter, the hook rides on the gas
        // spring, which stiffens towards its closed end by at most 2^(n+1) (its gas column
        // is at least the stroke, `initialize_with`).
        let block = match c.heave_compensation {
            HeaveCompensation::Passive => c.travelling_mass - c.compensated_mass,
            _ => c.travelling_mass,
        };
        let mut fastest = (c.line_stiffness / block).sqrt()
            + c.line_damping / block
            + c.speed_gain / c.drum_inertia
            + (c.speed_integral_gain / c.drum_inertia).sqrt()
            + (c.line_stiffness * r * r / (n * n * c.drum_inertia)).sqrt();
        match c.heave_compensation {
            HeaveCompensation::None => {}
            HeaveCompensation::Passive => {
                let gas = c.compensator_stiffness
                    * 2f64.powf(c.compensator_polytropic_exponent + 1.0)
                    / c.compensated_mass;
                fastest += gas.sqrt()
                    + c.compensator_damping / c.compensated_mass
                    + c.compensator_damping / block;
            }
            HeaveCompensation::Active => fastest += c.heave_compensation_bandwidth,
        }
        let mut drawworks = Drawworks {
            dt_max: c.max_substep.min(RATE_SAFETY / fastest),
            config,
            state: State::default(),
            outputs: Outputs::default(),
            warnings: Vec::new(),
        };
        drawworks.start(&StepInputs::default(), false)?;
        Ok(drawworks)
    }

    /// The parameters.
    pub fn config(&self) -> &DrawworksConfig {
        &self.config
    }

    /// Internal time step used at most [s]: `min(max_substep, 0.1 / (√(k/m) + c/m +
    /// speed_gain/J + √(speed_integral_gain/J) + √(k r²/(n² J))))`, a tenth of the time
    /// scale of the fastest rate (with a passive compensator m is the block above it and
    /// the hook's rates on the gas spring count too; with an active one its bandwidth).
    pub fn internal_step(&self) -> f64 {
        self.dt_max
    }

    /// Resets to time 0 at rest, the brake holding, in equilibrium with the string's
    /// `hook_load` [N]: every line carries (hook load + travelling weight)/n. The floor
    /// is at rest at heave 0, no WOB set.
    pub fn initialize(&mut self, hook_load: f64) -> Result<()> {
        self.initialize_with(&StepInputs {
            hook_load,
            ..StepInputs::default()
        })
    }

    /// As [`Self::initialize`], with the hook load, the rig heave and the WOB set point of
    /// `inputs`. A passive compensator is pre-charged to carry the hook at mid-stroke: the
    /// string's hook load, less the WOB set point in `autodriller` mode (the hook load
    /// while drilling at it), plus the hook's own weight.
    pub fn initialize_with(&mut self, inputs: &StepInputs) -> Result<()> {
        self.start(inputs, true)
    }

    /// [`Self::initialize_with`]; `checked`: refuse a passive compensator whose gas column
    /// is shorter than its stroke (not for the provisional start of [`Self::new`], which
    /// knows no string yet).
    fn start(&mut self, inputs: &StepInputs, checked: bool) -> Result<()> {
        let hook_load = check_hook_load(inputs.hook_load)?;
        if hook_load < -HOOK_LOAD_ROUNDING_N {
            return Err(Error::InvalidInput {
                name: "hook_load",
                value: hook_load,
                allowed: "must be >= -1 N at initialization: the drawworks starts holding the string at rest on its brake (a string pushing the hook up can only come later)",
            });
        }
        let hook_load = hook_load.max(0.0);
        within("rig_heave", inputs.rig_heave, RIG_HEAVE_RANGE_M, "m")?;
        within(
            "wob_setpoint",
            inputs.wob_setpoint,
            WOB_SETPOINT_RANGE_N,
            "N",
        )?;
        let c = &self.config;
        let total = hook_load + c.travelling_mass * GRAVITY_M_S2;
        let needed = c.drum_radius_at(c.initial_line_on_drum) * total / f64::from(c.lines);
        if needed > c.brake_holding_torque {
            return Err(Error::BrakeCannotHold {
                needed,
                available: c.brake_holding_torque,
            });
        }
        let (compensator_load, stroke) = if c.heave_compensation == HeaveCompensation::Passive {
            let hook = c.compensated_mass * GRAVITY_M_S2;
            let drilling = match c.control_mode {
                ControlMode::Autodriller => inputs.wob_setpoint,
                ControlMode::SpeedCommand => 0.0,
            };
            let load = (hook_load - drilling).max(0.0) + hook;
            let column = gas_column(c, load);
            if checked && column < c.compensator_stroke_length {
                return Err(Error::param(
                    "compensator_stiffness",
                    c.compensator_stiffness,
                    &format!(
                        "makes the gas column V/A = n F/k_c = {column:.2} m for the {:.0} N pre-charge, shorter than the stroke ({} m): the gas would be compressed to nothing; lower the stiffness or the stroke",
                        load, c.compensator_stroke_length
                    ),
                ));
            }
            let n = c.compensator_polytropic_exponent;
            let half = c.compensator_stroke_length / 2.0;
            let equilibrium = column * (1.0 - (load / (hook_load + hook)).powf(1.0 / n));
            (load, equilibrium.clamp(-half, half))
        } else {
            (0.0, 0.0)
        };
        // Active: the load feed-forward carries the load, the integral none of it.
        let integral = match c.heave_compensation {
            HeaveCompensation::Active => 0.0,
            _ => needed,
        };
        self.state = State {
            initial_stretch: total / c.line_stiffness,
            speed_integral: integral,
            brake_torque: needed,
            filtered_hook_load: total,
            tare: total,
            tare_candidate: total,
            initial_heave: inputs.rig_heave,
            heave: inputs.rig_heave,
            stroke,
            initial_stroke: stroke,
            compensator_load,
            ..State::default()
        };
        self.warnings.clear();
        self.refresh();
        Ok(())
    }

    /// Advances from t to t + h [s] with `inputs` held (the hook load following its rate,
    /// the floor moving at its heave velocity), in equal sub-steps no longer than
    /// [`Self::internal_step`]. A refused input changes nothing.
    pub fn step(&mut self, h: f64, inputs: &StepInputs) -> Result<()> {
        if !(h.is_finite() && h > 0.0 && h <= MAX_STEP_S) {
            return Err(Error::InvalidInput {
                name: "step size",
                value: h,
                allowed: "must be finite, > 0 and at most 1e4 s",
            });
        }
        let hook_load = check_hook_load(inputs.hook_load)?;
        within("slips_load", inputs.slips_load, SLIPS_LOAD_RANGE_N, "N")?;
        finite("hook_load_rate", inputs.hook_load_rate)?;
        within(
            "hook_speed_command",
            inputs.hook_speed_command,
            HOOK_SPEED_COMMAND_RANGE_M_S,
            "m/s",
        )?;
        within(
            "wob_setpoint",
            inputs.wob_setpoint,
            WOB_SETPOINT_RANGE_N,
            "N",
        )?;
        within("rig_heave", inputs.rig_heave, RIG_HEAVE_RANGE_M, "m")?;
        within(
            "rig_heave_velocity",
            inputs.rig_heave_velocity,
            RIG_HEAVE_VELOCITY_RANGE_M_S,
            "m/s",
        )?;
        let steps = model_kit::substeps(h, self.dt_max);
        if steps > MAX_SUBSTEPS_PER_CALL {
            return Err(Error::InvalidInput {
                name: "step size",
                value: h,
                allowed: "needs more than 1e8 sub-steps (internal_step is the largest): use shorter steps",
            });
        }
        let dt = h / steps;
        let before = self.state.clone();
        self.warnings.clear();
        self.state.heave = inputs.rig_heave;
        self.state.heave_velocity = inputs.rig_heave_velocity;
        if self.config.heave_compensation == HeaveCompensation::Active {
            self.record_heave(inputs);
        }
        let mut saturated = None;
        for j in 0..steps as usize {
            // Hook load at the middle of the sub-step.
            let load = hook_load + inputs.hook_load_rate * (j as f64 + 0.5) * dt;
            let t = before.time + j as f64 * dt;
            if let Some(limit) = self.substep(dt, t, load, inputs) {
                saturated.get_or_insert((t, limit));
            }
            self.state.heave = inputs.rig_heave + inputs.rig_heave_velocity * (j + 1) as f64 * dt;
        }
        self.state.time = before.time + h;
        if let Some((t, limit)) = saturated
            && !before.compensation_saturated
        {
            self.warnings.push(format!(
                "t = {t:.3} s: the motor cannot follow the heave (its {limit} limit holds the drum), the hook heave residual grows"
            ));
        }
        self.state.compensation_saturated = saturated.is_some();
        self.refresh();
        let s = &self.state;
        let values = [
            s.block_displacement,
            s.block_velocity,
            s.line_spooled,
            s.drum_speed,
            s.speed_integral,
            s.filtered_hook_load,
            s.wob_integral,
            s.stroke,
            s.stroke_velocity,
            s.compensation_offset,
        ];
        if values.iter().any(|v| !v.is_finite()) {
            self.state = before;
            self.warnings.clear();
            self.refresh();
            return Err(Error::InvalidState(format!(
                "the solution became non-finite in the step from t = {} s",
                self.state.time
            )));
        }
        Ok(())
    }

    /// The warnings of the last step (each once per episode: the motor starting to fall
    /// behind the heave), emptied by the call.
    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// The current state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Restores a state taken from a drawworks with the same parameters.
    pub fn set_state(&mut self, state: State) -> Result<()> {
        state.validate()?;
        self.state = state;
        self.warnings.clear();
        self.refresh();
        Ok(())
    }

    /// Effective drum radius now [m].
    fn radius(&self) -> f64 {
        self.config
            .drum_radius_at(self.config.initial_line_on_drum + self.state.line_spooled)
    }

    /// Pull of the lines on the block [N] at drum radius `r`: `k e + c ė`, none when slack.
    /// The crown rises with the floor: `e = e₀ + x + (heave − heave₀) + s/n`.
    fn line_force(&self, r: f64) -> f64 {
        let c = &self.config;
        let s = &self.state;
        let n = f64::from(c.lines);
        let lift = s.heave - s.initial_heave;
        let stretch = s.initial_stretch + s.block_displacement + lift + s.line_spooled / n;
        if stretch <= 0.0 {
            return 0.0;
        }
        let rate = s.block_velocity + s.heave_velocity + r * s.drum_speed / n;
        (c.line_stiffness * stretch + c.line_damping * rate).max(0.0)
    }

    /// Passive: the pull of the compensator on the hook (and down on the block) [N]: the
    /// polytropic gas spring `F_mid (L/(L − u))^n` with `L = n F_mid/k_c` (so that its
    /// stiffness at mid-stroke is `k_c = n p A²/V`), and its damping.
    fn compensator_force(&self) -> f64 {
        let c = &self.config;
        let s = &self.state;
        gas_force(c, s.compensator_load, s.stroke) + c.compensator_damping * s.stroke_velocity
    }

    /// Line tensions at line pull `force` and the current sheave friction state.
    fn tensions(&self, force: f64) -> Tensions {
        let c = &self.config;
        tensions(
            force,
            c.lines,
            c.sheave_efficiency,
            self.state.sheave_friction,
        )
    }

    /// Active: keeps the heave samples the delayed measurement needs over the step that
    /// starts now (one every [`HEAVE_SAMPLE_FRACTION`] of the lag at most).
    fn record_heave(&mut self, inputs: &StepInputs) {
        let lag = self.config.heave_measurement_lag;
        let s = &mut self.state;
        let t = s.time;
        let sample = [t, inputs.rig_heave, inputs.rig_heave_velocity];
        match s.heave_history.back() {
            Some(last) if t - last[0] < HEAVE_SAMPLE_FRACTION * lag => {}
            _ => s.heave_history.push_back(sample),
        }
        while s.heave_history.len() >= 2 && s.heave_history[1][0] <= t - lag {
            s.heave_history.pop_front();
        }
    }

    /// Active: the measured heave and its velocity at time `t`, a lag `τ` late: from the
    /// newest sample at least `τ` old, moving at its velocity; before the first one the
    /// floor at rest at its initial heave. With no lag, the floor's own motion now.
    fn measured_heave(&self, t: f64, inputs: &StepInputs) -> (f64, f64) {
        let s = &self.state;
        let lag = self.config.heave_measurement_lag;
        if lag == 0.0 {
            let elapsed = t - s.time;
            return (
                inputs.rig_heave + inputs.rig_heave_velocity * elapsed,
                inputs.rig_heave_velocity,
            );
        }
        let at = t - lag;
        match s.heave_history.iter().rev().find(|q| q[0] <= at) {
            Some(&[t0, h, v]) => (h + v * (at - t0), v),
            None => (s.initial_heave, 0.0),
        }
    }

    /// One sub-step of `dt` from time `t` with hook load `load`; returns which motor limit
    /// held the drum if the active compensation wanted more.
    fn substep(&mut self, dt: f64, t: f64, load: f64, inputs: &StepInputs) -> Option<&'static str> {
        // Latched on a string in the slips, the string holds the hook down with what the
        // slips carry too (and never pushes it: the slips hold its top).
        let load = if inputs.string_in_slips {
            load.max(0.0) + inputs.slips_load.max(0.0)
        } else {
            load
        };
        let r = self.radius();
        let force = self.line_force(r);
        let line = self.tensions(force);
        let load_torque = r * line.fast_line;
        let passive = self.config.heave_compensation == HeaveCompensation::Passive;
        let active = self.config.heave_compensation == HeaveCompensation::Active;
        let compensator = if passive {
            self.compensator_force()
        } else {
            0.0
        };
        let measured = if active {
            self.measured_heave(t, inputs)
        } else {
            (0.0, 0.0)
        };
        let c = &self.config;
        let s = &mut self.state;
        let n = f64::from(c.lines);
        weight_on_bit_display(c, s, dt, n * line.dead_line);
        let command = match c.control_mode {
            ControlMode::SpeedCommand => inputs.hook_speed_command,
            ControlMode::Autodriller => autodriller(c, s, dt, inputs),
        };
        s.hook_speed_command = command;

        // Active: the hook offset follows the measured heave through 1/(1 + s/ω_b); the
        // drum gets its rate on top of the driller's command, its acceleration as an
        // inertia feed-forward and the measured load torque as a load feed-forward.
        let (offset_rate, feed_forward, load_feed_forward) = if active {
            let wb = c.heave_compensation_bandwidth;
            let rate = wb * (measured.0 - s.initial_heave - s.compensation_offset);
            let acceleration = wb * (measured.1 - rate);
            s.compensation_offset += rate * dt;
            (
                rate,
                -c.drum_inertia * n * acceleration / r + load_torque,
                load_torque,
            )
        } else {
            (0.0, 0.0, 0.0)
        };

        // Motor and speed loop.
        let motor_speed = s.drum_speed * c.gear_ratio;
        let mut saturated = None;
        let motor_torque = if inputs.brake_engaged {
            s.speed_integral = load_torque - load_feed_forward;
            0.0
        } else {
            if active {
                s.driller_path += command * dt;
            }
            let error = -n * (command + offset_rate) / r - s.drum_speed;
            let demand = c.speed_gain * error + s.speed_integral + feed_forward;
            let by_power = c.motor_power_limit / motor_speed.abs().max(f64::MIN_POSITIVE);
            let limit = c.motor_torque_limit.min(by_power);
            let wanted = demand / c.gear_ratio;
            if wanted.abs() <= limit || error * demand < 0.0 {
                s.speed_integral += c.speed_integral_gain * error * dt;
            }
            if active && wanted.abs() > limit {
                saturated = Some(if by_power < c.motor_torque_limit {
                    "power"
                } else {
                    "torque"
                });
            }
            wanted.clamp(-limit, limit)
        };

        // Drum with the brake: the brake takes up to brake_holding_torque to stop the drum.
        let free = s.drum_speed + (c.gear_ratio * motor_torque - load_torque) * dt / c.drum_inertia;
        let (drum_speed, brake_torque) = if inputs.brake_engaged {
            let reach = c.brake_holding_torque * dt / c.drum_inertia;
            if free.abs() <= reach {
                (0.0, -free * c.drum_inertia / dt)
            } else {
                (
                    free - reach * free.signum(),
                    -c.brake_holding_torque * free.signum(),
                )
            }
        } else {
            (free, 0.0)
        };

        if passive {
            // Block on the line and the compensator, hook on the compensator; the hook
            // stops at either end of the stroke (inelastically: block and hook then move
            // together, momentum kept).
            let hook_mass = c.compensated_mass;
            let block_mass = c.travelling_mass - hook_mass;
            let block = s.block_velocity
                + (block_mass * GRAVITY_M_S2 + compensator - force) * dt / block_mass;
            let hook = hook_velocity(
                s.block_velocity + s.stroke_velocity,
                hook_mass * GRAVITY_M_S2,
                compensator,
                load,
                dt / hook_mass,
                inputs.string_in_slips,
            );
            let half = c.compensator_stroke_length / 2.0;
            let stroke = s.stroke + (hook - block) * dt;
            if stroke.abs() > half {
                let common = (block_mass * block + hook_mass * hook) / c.travelling_mass;
                s.block_velocity = common;
                s.stroke = stroke.clamp(-half, half);
                s.stroke_velocity = 0.0;
            } else {
                s.block_velocity = block;
                s.stroke = stroke;
                s.stroke_velocity = hook - block;
            }
        } else {
            // Travelling block; in the slips the string holds the hook down with up to `load`.
            s.block_velocity = hook_velocity(
                s.block_velocity,
                c.travelling_mass * GRAVITY_M_S2,
                force,
                load,
                dt / c.travelling_mass,
                inputs.string_in_slips,
            );
        }

        s.drum_speed = drum_speed;
        s.line_spooled += r * drum_speed * dt;
        s.sheave_friction = friction_after_travel(
            s.sheave_friction,
            r * drum_speed * dt,
            c.sheave_friction_travel,
        );
        s.block_displacement += s.block_velocity * dt;
        s.motor_torque = motor_torque;
        s.motor_power = motor_torque * motor_speed;
        s.brake_torque = brake_torque;
        saturated
    }

    /// Recomputes the outputs from the state.
    fn refresh(&mut self) {
        let r = self.radius();
        let force = self.line_force(r);
        let t = self.tensions(force);
        let s = &self.state;
        let c = &self.config;
        let n = f64::from(c.lines);
        let (hook_offset, hook_rate, stroke) = match c.heave_compensation {
            HeaveCompensation::None => (0.0, 0.0, 0.0),
            HeaveCompensation::Passive => {
                (s.stroke - s.initial_stroke, s.stroke_velocity, s.stroke)
            }
            HeaveCompensation::Active => (0.0, 0.0, -s.line_spooled / n - s.driller_path),
        };
        self.outputs = Outputs {
            time: s.time,
            hook_displacement: s.block_displacement + hook_offset,
            hook_velocity: s.block_velocity + hook_rate,
            fast_line_tension: t.fast_line,
            dead_line_tension: t.dead_line,
            measured_hook_load: n * t.dead_line,
            drum_speed: s.drum_speed,
            motor_torque: s.motor_torque,
            motor_power: s.motor_power,
            line_force: force,
            brake_torque: s.brake_torque,
            drum_radius: r,
            sheave_friction: s.sheave_friction,
            surface_wob: s.tare - s.filtered_hook_load,
            tagged: s.tagged,
            hook_speed_command: s.hook_speed_command,
            compensator_stroke: stroke,
            hook_heave_residual: s.heave - s.initial_heave - stroke,
        };
    }
}

/// Passive: length of the gas column `L = V/A = n F/k_c` [m] that carries `load` [N] at
/// mid-stroke with the stiffness `compensator_stiffness` (`k_c = n p A²/V`, `p A = F`).
pub fn gas_column(c: &DrawworksConfig, load: f64) -> f64 {
    c.compensator_polytropic_exponent * load / c.compensator_stiffness
}

/// Passive: the gas spring's force [N] at `stroke` [m, + extended, compressing the gas]
/// for the pre-charge `load` at mid-stroke: `F (L/(L − u))^n`.
pub fn gas_force(c: &DrawworksConfig, load: f64, stroke: f64) -> f64 {
    let column = gas_column(c, load);
    load * (column / (column - stroke)).powf(c.compensator_polytropic_exponent)
}

/// The velocity [m/s, + down] after a sub-step of the mass carrying the hook, from `v`,
/// with its `weight` and the hook load `load` down and `pull` [N] up, at `per_newton` =
/// dt/m; in the slips the string holds the hook down with up to `load`.
fn hook_velocity(
    v: f64,
    weight: f64,
    pull: f64,
    load: f64,
    per_newton: f64,
    in_slips: bool,
) -> f64 {
    if in_slips {
        let free = v + (weight - pull) * per_newton;
        if free >= 0.0 {
            free
        } else if -free <= load * per_newton {
            0.0
        } else {
            free + load * per_newton
        }
    } else {
        v + (weight + load - pull) * per_newton
    }
}

/// One sub-step of the driller's WOB display (module doc), in every control mode, with
/// the weight indicator reading `reading` [N]: its filter, the tare and the tag.
fn weight_on_bit_display(c: &DrawworksConfig, s: &mut State, dt: f64, reading: f64) {
    s.filtered_hook_load +=
        (reading - s.filtered_hook_load) * (dt / c.hook_load_filter_time).min(1.0);
    if !s.tagged {
        s.tare_clock += dt;
        if s.tare_clock >= c.tare_delay {
            (s.tare, s.tare_candidate, s.tare_clock) =
                (s.tare_candidate, s.filtered_hook_load, 0.0);
        }
        s.tagged = s.tare - s.filtered_hook_load > c.tag_threshold;
    }
}

/// One sub-step of the autodriller's PI loop (module doc): returns the hook speed command.
fn autodriller(c: &DrawworksConfig, s: &mut State, dt: f64, inputs: &StepInputs) -> f64 {
    let error = inputs.wob_setpoint - (s.tare - s.filtered_hook_load);
    let wanted = c.wob_p_gain * error + s.wob_integral;
    let command = wanted.clamp(0.0, c.rop_limit);
    let saturated = wanted != command && (wanted - command) * error > 0.0;
    if s.tagged && !inputs.brake_engaged && !saturated {
        s.wob_integral += c.wob_i_gain * error * dt;
    }
    command
}

/// `hook_load` within [`HOOK_LOAD_RANGE_N`].
fn check_hook_load(value: f64) -> Result<f64> {
    within("hook_load", value, HOOK_LOAD_RANGE_N, "N")?;
    Ok(value)
}

/// `value` of input `name` within `range`, refused in the FMU's words.
fn within(name: &'static str, value: f64, range: Range<f64>, unit: &str) -> Result<()> {
    range
        .check(name, &value, unit)
        .map(|_| ())
        .map_err(|message| Error::OutOfRange { name, message })
}

fn finite(name: &'static str, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(Error::InvalidInput {
            name,
            value,
            allowed: "must be finite",
        })
    }
}
