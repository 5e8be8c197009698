//! The rig: the drawworks ([`drawworks`]) and the string [`Simulation`] coupled in-process,
//! step by step, the reference the co-simulation masters are measured against.
//!
//! Coupling. Both models advance together at the string's own internal time step Δt
//! (≤ 0.9 Δs/c, 2e-4 s for the paper's string): each step hands the string's hook load at
//! t_k to the drawworks, which takes one sub-step to t_k + Δt; the string then moves its
//! hook from x_k with the block velocity v_{k+1} the drawworks just computed, which is
//! exactly the block's own (symplectic Euler) path over the step. The pair is then one
//! explicit scheme at the string's time step: there is no communication step to hold
//! values over, hence no co-simulation error beyond the schemes' own.
//!
//! A rig scenario (TOML, `scenarios/rig/`) holds the string model (`[model]`, as in the
//! string scenarios), the drawworks parameters (`[drawworks]`, see
//! [`drawworks::DrawworksConfig`]) and what the driller does (`[driller]`): the hook speed
//! lever as time-speed points, the intervals the brake is released, whether the string
//! starts in the slips, and for drilling the WOB set point of the autodriller and the
//! top-drive speed as time-value points.

use std::path::{Path, PathBuf};

use drawworks::model::{HOOK_SPEED_COMMAND_RANGE_M_S, WOB_SETPOINT_RANGE_N};
use drawworks::{Drawworks, DrawworksConfig, HeaveProfile, StepInputs};
use model_kit::Bounded;
use serde::{Deserialize, Serialize};

use dynamic_torque_drag::config::ModelConfig;
use dynamic_torque_drag::connection::set_stands_removed;
use dynamic_torque_drag::error::{Error, Result};
use dynamic_torque_drag::scenario::{TOP_DRIVE_RPM, check_timing, default_output_step, load_file};
use dynamic_torque_drag::solver::{Simulation, StepInput};

pub mod trip;
pub use trip::{Event, StandRecord, Trip, TripDirection, TripDriller};

/// What the driller does over time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Driller {
    /// Hook speed lever as `[time s, speed m/s (+ down)]` points, linear between them and
    /// held after the last; none: the lever stays at 0.
    pub speed: Vec<[f64; 2]>,
    /// Intervals `[from s, to s]` during which the brake is released; set otherwise.
    pub brake_released: Vec<[f64; 2]>,
    /// The string starts in the slips, latched in the elevator, its weight on the slips:
    /// it lifts when the lines carry it (picking up off the slips).
    pub start_in_slips: bool,
    /// WOB set point of the autodriller as `[time s, WOB N]` points (drawworks
    /// `control_mode = "autodriller"`); none: 0.
    pub wob_setpoint: Vec<[f64; 2]>,
    /// Top-drive speed as `[time s, rpm]` points; none: the string does not turn.
    pub rotary_speed_rpm: Vec<[f64; 2]>,
    /// Heave of the rig floor (`[driller.heave]`: `amplitude` m, `period` s, `start` s,
    /// `ramp` s); none: a fixed floor.
    pub heave: HeaveProfile,
}

/// The driller's inputs at one time.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DrillerInputs {
    /// Hook speed lever [m/s, + down].
    pub hook_speed: f64,
    /// Brake set.
    pub brake_engaged: bool,
    /// Autodriller's WOB set point [N].
    pub wob_setpoint: f64,
    /// Top-drive speed [rad/s].
    pub top_drive_speed: f64,
    /// Heave of the rig floor [m, + up].
    pub rig_heave: f64,
    /// Its velocity [m/s, + up].
    pub rig_heave_velocity: f64,
}

/// Piecewise-linear `[time, value]` points at time `t`, held beyond both ends; 0 if none.
fn points_at(p: &[[f64; 2]], t: f64) -> f64 {
    match p.iter().position(|q| q[0] > t) {
        None => p.last().map_or(0.0, |q| q[1]),
        Some(0) => p[0][1],
        Some(i) => {
            let ([t0, v0], [t1, v1]) = (p[i - 1], p[i]);
            v0 + (v1 - v0) * (t - t0) / (t1 - t0)
        }
    }
}

impl Driller {
    /// Hook speed command at time `t` [m/s, + down].
    pub fn speed_at(&self, t: f64) -> f64 {
        points_at(&self.speed, t)
    }

    /// Everything the driller sets at time `t`.
    pub fn at(&self, t: f64) -> DrillerInputs {
        let (rig_heave, rig_heave_velocity) = self.heave.at(t);
        DrillerInputs {
            rig_heave,
            rig_heave_velocity,
            hook_speed: self.speed_at(t),
            brake_engaged: self.brake_engaged_at(t),
            wob_setpoint: points_at(&self.wob_setpoint, t),
            top_drive_speed: points_at(&self.rotary_speed_rpm, t) * std::f64::consts::PI / 30.0,
        }
    }

    /// Whether the brake is set at time `t`.
    pub fn brake_engaged_at(&self, t: f64) -> bool {
        !self.brake_released.iter().any(|&[a, b]| t >= a && t < b)
    }

    /// Checks the points; their values against the ranges of the Drawworks FMU's inputs
    /// and the string scenarios' top-drive speed, in the same words.
    fn validate(&self) -> Result<()> {
        for (name, points, unit, range) in [
            ("speed", &self.speed, "m/s", HOOK_SPEED_COMMAND_RANGE_M_S),
            (
                "wob_setpoint",
                &self.wob_setpoint,
                "N",
                WOB_SETPOINT_RANGE_N,
            ),
            (
                "rotary_speed_rpm",
                &self.rotary_speed_rpm,
                "rpm",
                model_kit::Range::new(TOP_DRIVE_RPM.0, TOP_DRIVE_RPM.1),
            ),
        ] {
            for (i, q) in points.iter().enumerate() {
                if !(q[0].is_finite() && q[0] >= 0.0) {
                    return Err(Error::param(
                        name,
                        format!("{q:?} (point {})", i + 1),
                        "the time must be finite and >= 0 s",
                    ));
                }
                range
                    .check(name, &q[1], unit)
                    .map_err(|message| Error::OutOfRange {
                        name: name.to_string(),
                        message: format!("{message} (point {})", i + 1),
                    })?;
                if i > 0 && q[0] <= points[i - 1][0] {
                    return Err(Error::param(
                        name,
                        format!("{q:?} (point {})", i + 1),
                        "times must increase from point to point",
                    ));
                }
            }
        }
        self.heave.validate().map_err(|(name, value, allowed)| {
            Error::param(&format!("heave.{name}"), value, allowed)
        })?;
        for (i, &[a, b]) in self.brake_released.iter().enumerate() {
            if !(a.is_finite() && b.is_finite() && a >= 0.0 && b > a) {
                return Err(Error::param(
                    "brake_released",
                    format!("[{}, {}] (interval {})", a.show(), b.show(), i + 1),
                    "must be [from >= 0 s, to > from]",
                ));
            }
        }
        Ok(())
    }
}

/// A rig case: the string, the drawworks, the driller, the duration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RigScenario {
    /// Title for plots and logs.
    pub name: String,
    /// Simulated time [s].
    pub duration: f64,
    /// Output interval [s] (the coupling itself runs at the string's time step).
    #[serde(default = "default_output_step")]
    pub output_step: f64,
    /// The string (as in the string scenarios).
    #[serde(default)]
    pub model: ModelConfig,
    /// The drawworks.
    #[serde(default)]
    pub drawworks: DrawworksConfig,
    /// What the driller does.
    #[serde(default)]
    pub driller: Driller,
    /// A trip stand by stand: the driller runs its sequence ([`trip`]) in place of the
    /// `[driller]` lever and brake.
    #[serde(default)]
    pub trip: Option<Trip>,
}

/// One output row of a rig run.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RigSample {
    /// Time [s].
    pub time: f64,
    /// Hook load of the string: force of the string alone on the hook [N].
    pub hook_load: f64,
    /// Weight-indicator reading: lines × dead-line tension, travelling equipment included [N].
    pub measured_hook_load: f64,
    /// Fast-line tension [N].
    pub fast_line_tension: f64,
    /// Dead-line tension [N].
    pub dead_line_tension: f64,
    /// Hook position [m, + down, 0 at start].
    pub hook_displacement: f64,
    /// Hook velocity [m/s, + down].
    pub hook_velocity: f64,
    /// Driller's hook speed command [m/s, + down].
    pub hook_speed_command: f64,
    /// Brake set: 1, released: 0.
    pub brake_engaged: u8,
    /// The string is in the slips: 1, hanging from the hook: 0.
    pub in_slips: u8,
    /// Load of the string on the slips [N].
    pub slips_load: f64,
    /// Stands taken off the top since the start (negative: added) [1].
    pub stands_removed: i32,
    /// Measured depth of the bit [m MD].
    pub bit_depth: f64,
    /// Bottom-hole pressure change the pipe's motion makes [Pa; + surge, − swab].
    pub surge_pressure: f64,
    /// Equivalent circulating density at the bit, the surge included [kg/m³].
    pub ecd_bit: f64,
    /// Drum speed [rad/s, + hoisting].
    pub drum_speed: f64,
    /// Motor torque at the motor shaft [N·m, + hoisting].
    pub motor_torque: f64,
    /// Motor power [W, + motoring, − regenerating].
    pub motor_power: f64,
    /// Bit velocity [m/s, + down].
    pub bit_velocity: f64,
    /// Fraction of the string's nodes that stick [1].
    pub stick_fraction: f64,
    /// WOB the autodriller infers at surface [N].
    pub surface_wob: f64,
    /// Autodriller's WOB set point [N].
    pub wob_setpoint: f64,
    /// WOB at the bit [N].
    pub wob_downhole: f64,
    /// Rate of penetration [m/h].
    pub rop_m_h: f64,
    /// Hole depth [m MD].
    pub hole_depth: f64,
    /// Torque on bit [N·m].
    pub bit_torque: f64,
    /// Surface torque [N·m].
    pub surface_torque: f64,
    /// The bit is on bottom: 1, off: 0.
    pub on_bottom: u8,
    /// The autodriller has seen the tag: 1, not yet: 0.
    pub tagged: u8,
    /// Heave of the rig floor [m, + up].
    pub rig_heave: f64,
    /// Heave the compensator takes up [m] (drawworks `compensator_stroke`).
    pub compensator_stroke: f64,
    /// Heave the compensator left to the hook [m, + up].
    pub hook_heave_residual: f64,
}

/// A loaded rig scenario and the folder its relative file names resolve against.
#[derive(Debug, Clone)]
pub struct RigFile {
    /// The scenario.
    pub scenario: RigScenario,
    /// Folder of the file.
    pub base: PathBuf,
    /// Legal but suspicious values (string and drawworks), each naming the file, line and
    /// field.
    pub warnings: Vec<String>,
}

/// The coupled pair at the current time.
#[derive(Debug, Clone)]
pub struct Rig {
    /// The string.
    pub string: Simulation,
    /// The drawworks.
    pub drawworks: Drawworks,
    /// Whether the elevator is latched on a string in the slips (the drawworks'
    /// `string_in_slips`): the block rises only once the lines lift the string.
    pub in_slips: bool,
    /// Block position minus the string's top where the elevator latched [m]: the string's
    /// hook input is the block's position less it.
    pub hook_offset: f64,
    /// Stands taken off the string's top since the start (negative: added).
    pub stands_removed: i32,
    /// Whether the rig itself unlatches at lift-off (the block rising while latched on the
    /// string in the slips) and pulls the slips; a trip's driller does it in its pick-up.
    pub lift_off_pulls_slips: bool,
}

impl Rig {
    /// Builds both models at rest: the string at its static equilibrium, the drawworks
    /// holding its hook load on the brake (none when the string is in the slips), with the
    /// driller's `start` (the floor's heave, the WOB set point a passive compensator is
    /// pre-charged for).
    pub fn new(
        string: Simulation,
        drawworks: DrawworksConfig,
        in_slips: bool,
        start: &DrillerInputs,
    ) -> Result<Self> {
        let mut drawworks = Drawworks::new(drawworks).map_err(drawworks_error)?;
        let load = if in_slips {
            0.0
        } else {
            string.outputs().hook_load
        };
        drawworks
            .initialize_with(&StepInputs {
                hook_load: load,
                wob_setpoint: start.wob_setpoint,
                rig_heave: start.rig_heave,
                ..StepInputs::default()
            })
            .map_err(drawworks_error)?;
        Ok(Rig {
            string,
            drawworks,
            in_slips,
            hook_offset: 0.0,
            stands_removed: 0,
            lift_off_pulls_slips: true,
        })
    }

    /// Sets (true) or pulls (false) the slips on the string. Pulled, the elevator takes
    /// the string's top where the block is now.
    pub fn set_string_slips(&mut self, in_slips: bool) {
        if !in_slips && self.string.in_slips() {
            self.hook_offset = self.drawworks.outputs().hook_displacement
                - self.string.outputs().hook_displacement;
        }
        self.string.set_slips(in_slips);
    }

    /// Breaks out (or makes up) stands at the string's top, in the slips, to `stands`
    /// taken off since the start ([`dynamic_torque_drag::connection::set_stands_removed`]);
    /// `model` is the string's configuration, its files relative to `base`.
    pub fn set_stands_removed(
        &mut self,
        model: &ModelConfig,
        base: &Path,
        stands: i32,
    ) -> Result<()> {
        let length = model.string.stand_length;
        set_stands_removed(model, base, &mut self.string, stands, length)?;
        self.stands_removed = stands;
        Ok(())
    }

    /// The string's top [m, + down, 0 at the start], in the frame of the block's
    /// `hook_displacement`: where the elevator meets it. (The block hanging the string is
    /// `hook_offset` below it, the gap the elevator latched with.)
    pub fn string_top(&self) -> f64 {
        self.string.outputs_without_on_demand().hook_displacement
    }

    /// Advances both models by one coupling step `dt` (at most the string's time step).
    pub fn step(&mut self, dt: f64, driller: &DrillerInputs) -> Result<()> {
        let x0 = self.drawworks.outputs().hook_displacement;
        let string = self.string.outputs_without_on_demand();
        let inputs = StepInputs {
            hook_load: string.hook_load,
            hook_load_rate: 0.0,
            hook_speed_command: driller.hook_speed,
            brake_engaged: driller.brake_engaged,
            wob_setpoint: driller.wob_setpoint,
            string_in_slips: self.in_slips,
            rig_heave: driller.rig_heave,
            rig_heave_velocity: driller.rig_heave_velocity,
            slips_load: string.slips_load,
        };
        self.drawworks
            .step(dt, &inputs)
            .map_err(|e| Error::Coupled {
                model: "drawworks",
                message: format!(
                    "at t = {:.3} s: {}",
                    self.drawworks.outputs().time,
                    drawworks_error(e)
                ),
            })?;
        let block = *self.drawworks.outputs();
        if self.lift_off_pulls_slips && self.in_slips && block.hook_velocity < 0.0 {
            // Lift-off: the lines carry the string; the slips come out.
            self.in_slips = false;
            if self.string.in_slips() {
                self.hook_offset = x0 - self.string.outputs_without_on_demand().hook_displacement;
                self.string.set_slips(false);
            }
        }
        // The block's path over the step (one drawworks sub-step: x0 + v_{k+1} τ).
        self.string.advance(
            dt,
            &StepInput {
                hook_displacement: x0 - self.hook_offset,
                hook_velocity: Some((block.hook_displacement - x0) / dt),
                top_drive_speed: driller.top_drive_speed,
                ..StepInput::default()
            },
        )
    }

    /// The output row now (the surge's pass over the string's segments is made here, at
    /// the output interval, not at every coupling step).
    pub fn sample(&self, driller: &DrillerInputs) -> RigSample {
        let s = self.string.outputs_without_on_demand();
        let surge = self.string.surge_outputs();
        let d = self.drawworks.outputs();
        RigSample {
            time: d.time,
            hook_load: s.hook_load,
            measured_hook_load: d.measured_hook_load,
            fast_line_tension: d.fast_line_tension,
            dead_line_tension: d.dead_line_tension,
            hook_displacement: d.hook_displacement,
            hook_velocity: d.hook_velocity,
            hook_speed_command: d.hook_speed_command,
            brake_engaged: driller.brake_engaged.into(),
            in_slips: (self.in_slips || self.string.in_slips()).into(),
            slips_load: s.slips_load,
            stands_removed: self.stands_removed,
            bit_depth: s.bit_depth,
            surge_pressure: surge.bottom_hole,
            ecd_bit: surge.ecd_bit,
            drum_speed: d.drum_speed,
            motor_torque: d.motor_torque,
            motor_power: d.motor_power,
            bit_velocity: s.bit_velocity,
            stick_fraction: s.stick_fraction,
            surface_wob: d.surface_wob,
            wob_setpoint: driller.wob_setpoint,
            wob_downhole: s.wob_downhole,
            rop_m_h: s.rop * 3600.0,
            hole_depth: s.hole_depth,
            bit_torque: s.bit_torque,
            surface_torque: s.surface_torque,
            on_bottom: s.on_bottom,
            tagged: d.tagged.into(),
            rig_heave: driller.rig_heave,
            compensator_stroke: d.compensator_stroke,
            hook_heave_residual: d.hook_heave_residual,
        }
    }
}

/// A drawworks error as the string's: parameter errors carry the scenario's field name,
/// `drawworks.<name>`; the others read `drawworks: <what>`.
fn drawworks_error(e: drawworks::Error) -> Error {
    match e {
        drawworks::Error::InvalidParameter {
            name,
            value,
            allowed,
        } => Error::param(&format!("drawworks.{name}"), value, &allowed),
        drawworks::Error::OutOfRange { name, message } => Error::OutOfRange {
            name: format!("drawworks.{name}"),
            message,
        },
        other => Error::Coupled {
            model: "drawworks",
            message: other.to_string(),
        },
    }
}

impl RigFile {
    /// Reads and validates a rig scenario; errors name the file, line and field. At most
    /// [`dynamic_torque_drag::limits::MAX_OUTPUT_SAMPLES`] output samples.
    pub fn load(path: &Path) -> Result<Self> {
        let make = |scenario, base| RigFile {
            scenario,
            base,
            warnings: Vec::new(),
        };
        let check = |file: &RigFile| {
            file.build()?;
            let s = &file.scenario;
            let mut warnings = s.model.check_ranges()?;
            warnings.extend(s.drawworks.validate().map_err(drawworks_error)?);
            Ok(warnings)
        };
        let (mut file, warnings) = load_file(path, make, check)?;
        file.warnings = warnings;
        Ok(file)
    }

    /// Validates everything and builds the coupled pair at rest.
    pub fn build(&self) -> Result<Rig> {
        let s = &self.scenario;
        check_timing(s.duration, s.output_step)?;
        s.driller.validate()?;
        if let Some(trip) = &s.trip {
            trip.validate()?;
            let d = &s.driller;
            if !d.speed.is_empty() || !d.brake_released.is_empty() || d.start_in_slips {
                return Err(Error::param(
                    "trip",
                    "with [driller] speed, brake_released or start_in_slips",
                    "a trip's driller is its sequence: leave the lever, the brake and the slips of [driller] out",
                ));
            }
        }
        let string = s.model.build(&self.base, 0.0)?;
        // A trip starts with the string in the slips, the block carrying only itself.
        let in_slips = s.driller.start_in_slips || s.trip.is_some();
        Rig::new(string, s.drawworks.clone(), in_slips, &s.driller.at(0.0))
    }

    /// Runs the scenario, calling `progress(fraction)` now and then; returns the samples at
    /// t = 0 and every output step, and the final rig.
    pub fn run(&self, progress: impl FnMut(f64)) -> Result<(Vec<RigSample>, Rig)> {
        let (series, rig, _) = self.run_trip(progress)?;
        Ok((series, rig))
    }

    /// [`Self::run`], also returning the trip's driller (its trip sheet and events) when
    /// the scenario is a trip.
    pub fn run_trip(
        &self,
        mut progress: impl FnMut(f64),
    ) -> Result<(Vec<RigSample>, Rig, Option<TripDriller>)> {
        let s = &self.scenario;
        let mut rig = self.build()?;
        let mut trip = match &s.trip {
            Some(trip) => Some(TripDriller::new(trip, &s.model, &mut rig)?),
            None => None,
        };
        let outputs = (s.duration / s.output_step).round().max(1.0) as usize;
        let h = s.duration / outputs as f64;
        let per_output = model_kit::substeps(h, rig.string.time_step());
        let dt = h / per_output;
        let d = &s.driller;
        let mut inputs = d.at(0.0);
        if let Some(trip) = trip.as_mut() {
            inputs = trip.act(0.0, &mut rig, &s.model, &self.base)?;
        }
        let mut series = Vec::with_capacity(outputs + 1);
        series.push(rig.sample(&inputs));
        let mut k = 0usize;
        for i in 0..outputs {
            for _ in 0..per_output as usize {
                let t = k as f64 * dt;
                inputs = match trip.as_mut() {
                    Some(trip) => trip.act(t, &mut rig, &s.model, &self.base)?,
                    None => d.at(t),
                };
                rig.step(dt, &inputs)?;
                k += 1;
            }
            let t = k as f64 * dt;
            if trip.is_none() {
                inputs = d.at(t);
            }
            series.push(rig.sample(&inputs));
            if (i + 1) % (outputs / 10).max(1) == 0 {
                progress((i + 1) as f64 / outputs as f64);
            }
        }
        Ok((series, rig, trip))
    }
}
