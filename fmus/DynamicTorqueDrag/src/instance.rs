//! One DynamicTorqueDrag FMU instance: the variable values and the simulation they drive,
//! as an [`fmi2::Model`], and as an [`fmi3::Model`] with the string's profiles as arrays.
//! The state machine of the `fmi2` crate decides when each is called.

use std::path::PathBuf;

use fmi2::StepError;
use model_kit::Arrays;
use serde::{Deserialize, Serialize};

use crate::model_description::DESCRIPTION;
use dynamic_torque_drag::connection::set_stands_removed;
use dynamic_torque_drag::error::Error;
use dynamic_torque_drag::fluid::StandpipeWatch;
use dynamic_torque_drag::profile_arrays::PROFILES;
use dynamic_torque_drag::solver::{Profile, Simulation, State, StepInput};
use dynamic_torque_drag::variables::{
    FRICTION_STATES, HOOK_VELOCITY_VR, ON_DEMAND_OUTPUTS, PUMP_RATE_VR, TOP_DRIVE_SPEED_VR,
    TORQUE_ON_BIT_VR, Values,
};

/// Value reference of FMI 3.0's independent variable `time` (of the FMI-3.0-only block
/// 2000-2099, with `node_count` and the arrays of [`PROFILES`]).
pub const TIME_VR: u32 = 2001;

/// What an instance can store and restore besides the time (fmi2GetFMUstate).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    hook_offset: f64,
    /// The stands input; the state's `top_removed` is what the string has taken off.
    #[serde(default)]
    stands_removed: i32,
    /// Segment lengths of the top section, which connections change [m].
    #[serde(default)]
    top_segments: Vec<f64>,
    /// Reference displacement of each node [m].
    #[serde(default)]
    initial_displacement: Vec<f64>,
    hook_displacement: f64,
    hook_velocity: f64,
    wob: f64,
    top_drive_speed: f64,
    torque_on_bit: f64,
    state: State,
}

/// One FMU instance.
pub struct Instance {
    resources: Option<PathBuf>,
    values: Values,
    sim: Option<Simulation>,
    hook_rate: Option<f64>,
    hook_acceleration: Option<f64>,
    wob_rate: f64,
    speed_rate: Option<f64>,
    torque_on_bit_rate: f64,
    /// Whether `values` holds the on-demand outputs (string limits, surge) of the current
    /// state.
    on_demand_current: bool,
    /// Whether `values` holds the friction states of the current state.
    states_current: bool,
    /// The profile along the string of the current state, once read (FMI 3.0 arrays).
    profile: Option<Profile>,
    /// Standpipe pressures beyond any rig's rating.
    standpipe: StandpipeWatch,
    /// Warnings of the last initialization or step, for the logger.
    warnings: Vec<String>,
}

impl Instance {
    /// Builds the model at static equilibrium, in the slips if `in_slips` is set: the
    /// initial outputs a master reads in initialization mode are then those of a string in
    /// the slips (`hook_load` 0, `slips_load` the string), so that a drawworks initialized
    /// from them carries its block alone, as the string's weight is on the slips.
    fn build(&mut self) -> Result<(), Error> {
        let base = self.resources.clone().unwrap_or_else(|| PathBuf::from("."));
        let mut sim = self.values.config.build(&base, self.values.wob)?;
        sim.set_slips(self.values.in_slips);
        self.sim = Some(sim);
        self.publish();
        Ok(())
    }

    /// Copies the simulation's outputs into the values importers read, except those that
    /// cost a pass over the string: the string-limit and surge outputs and the friction
    /// states follow when a getter asks for them ([`fmi2::Model::calculate_value`]).
    fn publish(&mut self) {
        let sim = self.sim.as_ref().expect("published after a build");
        self.values.outputs = *sim.outputs_without_on_demand();
        self.values.friction_states.clear();
        self.on_demand_current = false;
        self.states_current = false;
        self.profile = None;
    }

    /// Notes a standpipe pressure beyond the rating in the outputs just published.
    fn watch_standpipe(&mut self) {
        let o = &self.values.outputs;
        self.warnings
            .extend(self.standpipe.observe(o.time, o.standpipe_pressure));
    }

    /// Applies the slips and stands inputs before a step: the slips first (pulled, the
    /// hook takes the string's top where the hook is now), then the stands, refused with
    /// nothing changed outside the slips or beyond the string or the well (the input is
    /// then put back to the stands the string has).
    fn connect(&mut self) -> Result<(), String> {
        let base = self.resources.clone().unwrap_or_else(|| PathBuf::from("."));
        let sim = self.sim.as_mut().expect("built in StepComplete");
        let v = &mut self.values;
        let length = v.config.string.stand_length;
        let wanted = f64::from(v.stands_removed) * length;
        let had = (sim.top_removed() / length).round() as i32;
        if wanted != sim.top_removed() && !v.in_slips {
            v.stands_removed = had;
            return Err(format!(
                "stands_removed: may change only while in_slips is true; it stays {had}"
            ));
        }
        let changed = v.in_slips != sim.in_slips() || wanted != sim.top_removed();
        if v.in_slips != sim.in_slips() {
            if !v.in_slips {
                v.hook_offset =
                    v.hook_displacement - sim.outputs_without_on_demand().hook_displacement;
            }
            sim.set_slips(v.in_slips);
        }
        let connected = if wanted != sim.top_removed() {
            set_stands_removed(&v.config, &base, sim, v.stands_removed, length).map_err(|e| {
                v.stands_removed = had;
                e.to_string()
            })
        } else {
            Ok(())
        };
        if changed {
            self.publish();
        }
        connected
    }

    /// Input derivatives hold for one step only.
    fn clear_input_derivatives(&mut self) {
        self.hook_rate = None;
        self.hook_acceleration = None;
        self.wob_rate = 0.0;
        self.speed_rate = None;
        self.torque_on_bit_rate = 0.0;
    }
}

impl fmi2::Model for Instance {
    fmi2::model_head!(Values, Snapshot, DESCRIPTION, values);

    /// A new instance with the default (paper) parameters.
    fn new(resources: Option<PathBuf>) -> Self {
        Instance {
            resources,
            values: Values::default(),
            sim: None,
            hook_rate: None,
            hook_acceleration: None,
            wob_rate: 0.0,
            speed_rate: None,
            torque_on_bit_rate: 0.0,
            on_demand_current: false,
            states_current: false,
            profile: None,
            standpipe: StandpipeWatch::default(),
            warnings: Vec::new(),
        }
    }

    /// The outputs of the initial equilibrium with the parameters set so far.
    fn update_initial_outputs(&mut self) -> Result<(), String> {
        self.build().map_err(|e| e.to_string())
    }

    /// Builds the model at static equilibrium.
    fn initialize(&mut self) -> Result<(), String> {
        self.build().map_err(|e| e.to_string())?;
        self.values.hook_offset = self.values.hook_displacement;
        self.values.stands_removed = 0;
        self.standpipe = StandpipeWatch::default();
        self.watch_standpipe();
        Ok(())
    }

    /// Slope (order 1) or curvature (order 2) of an input over the next step; the fmi2
    /// crate has refused orders below 1 and non-finite values.
    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), String> {
        let mut staged = (
            self.hook_rate,
            self.hook_acceleration,
            self.wob_rate,
            self.speed_rate,
            self.torque_on_bit_rate,
        );
        for ((vr, order), value) in vrs.iter().zip(orders).zip(values) {
            match (*vr, *order) {
                (1, 1) => staged.0 = Some(*value),
                (1, 2) => staged.1 = Some(*value),
                (2, 1) => staged.2 = *value,
                (TOP_DRIVE_SPEED_VR, 1) => staged.3 = Some(*value),
                (TORQUE_ON_BIT_VR, 1) => staged.4 = *value,
                // The pump rate is held over a step (fluid terms are recomputed only
                // between steps): its derivatives are accepted and not used, as are
                // second derivatives of the linear inputs.
                (2 | TOP_DRIVE_SPEED_VR | TORQUE_ON_BIT_VR | PUMP_RATE_VR, 2)
                | (PUMP_RATE_VR, 1) => {}
                // The hook extrapolates with the velocity's value; its rate adds nothing.
                (HOOK_VELOCITY_VR, 1 | 2) => {}
                (
                    1 | 2 | HOOK_VELOCITY_VR | TOP_DRIVE_SPEED_VR | TORQUE_ON_BIT_VR | PUMP_RATE_VR,
                    o,
                ) => {
                    return Err(format!("derivative order {o}: only 1 and 2 are supported"));
                }
                (vr, _) => {
                    return Err(format!(
                        "value reference {vr} is not a continuous input (1, 2, {HOOK_VELOCITY_VR}, {TOP_DRIVE_SPEED_VR}, {TORQUE_ON_BIT_VR}, {PUMP_RATE_VR})"
                    ));
                }
            }
        }
        (
            self.hook_rate,
            self.hook_acceleration,
            self.wob_rate,
            self.speed_rate,
            self.torque_on_bit_rate,
        ) = staged;
        Ok(())
    }

    fn on_demand(name: &str) -> bool {
        ON_DEMAND_OUTPUTS.contains(&name) || name == FRICTION_STATES
    }

    /// The on-demand outputs (string limits, surge) and the friction states of the
    /// published state, the first time one of them is read after a step.
    fn calculate_value(&mut self, name: &str) {
        let Some(sim) = self.sim.as_ref() else {
            return;
        };
        if !self.on_demand_current && ON_DEMAND_OUTPUTS.contains(&name) {
            self.values.outputs = *sim.outputs();
            self.on_demand_current = true;
        } else if !self.states_current && name == FRICTION_STATES {
            let states = sim.state().node_friction.iter().map(|f| f.letter());
            self.values.friction_states.extend(states);
            self.states_current = true;
        }
    }

    fn do_step(&mut self, h: f64) -> Result<(), StepError> {
        self.connect().map_err(StepError::Refused)?;
        let v = &self.values;
        let hook = v.hook_displacement - v.hook_offset;
        // A master that passes the hook velocity as a value gets a hook that ramps from
        // where it is to the position extrapolated to the step end: no lag of one step
        // (the value set is that of the step start) and no jump (the ramp starts where the
        // hook is). Input derivatives, where the master sets them, take precedence.
        let hook_displacement = if v.use_hook_velocity && self.hook_rate.is_none() {
            hook + v.hook_velocity * h
        } else {
            hook
        };
        let input = StepInput {
            hook_displacement,
            hook_velocity: self.hook_rate,
            hook_acceleration: self.hook_acceleration,
            wob: self.values.wob,
            wob_rate: self.wob_rate,
            top_drive_speed: self.values.top_drive_speed,
            top_drive_acceleration: self.speed_rate,
            torque_on_bit: self.values.torque_on_bit,
            torque_on_bit_rate: self.torque_on_bit_rate,
        };
        let sim = self.sim.as_mut().expect("built in StepComplete");
        let stepped = sim
            .set_pump_rate(self.values.config.fluid.pump_rate)
            .and_then(|()| sim.advance(h, &input));
        // Also after an error (a refused step has changed nothing, a failed one has reached
        // a non-finite state): the values read later on demand belong to the same state.
        self.publish();
        if let Err(e) = stepped {
            return Err(
                if matches!(e, Error::NonFinite { .. } | Error::OutOfBounds { .. }) {
                    StepError::Failed(e.to_string())
                } else {
                    StepError::Refused(e.to_string())
                },
            );
        }
        self.clear_input_derivatives();
        self.watch_standpipe();
        Ok(())
    }

    /// The standpipe pressure's warnings (one each time it rises above the rating).
    fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    fn snapshot(&self) -> Snapshot {
        let sim = self.sim.as_ref().expect("built in StepComplete");
        Snapshot {
            hook_offset: self.values.hook_offset,
            stands_removed: self.values.stands_removed,
            top_segments: sim.top_segments().to_vec(),
            initial_displacement: sim.initial_displacement().to_vec(),
            hook_displacement: self.values.hook_displacement,
            hook_velocity: self.values.hook_velocity,
            wob: self.values.wob,
            top_drive_speed: self.values.top_drive_speed,
            torque_on_bit: self.values.torque_on_bit,
            state: sim.state().clone(),
        }
    }

    /// The simulation state ([`State::validate`]) and the inputs within their ranges.
    fn validate(snapshot: &Snapshot) -> Result<(), String> {
        use fmi2::Bounded;

        use dynamic_torque_drag::limits::{
            MAX_HOOK_SPEED_M_S, MAX_MEASURED_DEPTH_M, MAX_TOP_DRIVE_RPM, MAX_TORQUE_ON_BIT_N_M,
            MAX_WOB_N,
        };
        let s = snapshot;
        let inputs = [
            ("hook_offset", s.hook_offset, MAX_MEASURED_DEPTH_M),
            (
                "hook_displacement",
                s.hook_displacement,
                MAX_MEASURED_DEPTH_M,
            ),
            ("hook_velocity", s.hook_velocity, MAX_HOOK_SPEED_M_S),
            ("wob", s.wob, MAX_WOB_N),
            (
                "top_drive_speed",
                s.top_drive_speed,
                MAX_TOP_DRIVE_RPM * std::f64::consts::PI / 30.0,
            ),
            ("torque_on_bit", s.torque_on_bit, MAX_TORQUE_ON_BIT_N_M),
        ];
        for (name, x, bound) in inputs {
            if x.is_nan() || x.abs() > bound {
                return Err(format!("{name} = {}: beyond ±{}", x.show(), bound.show()));
            }
        }
        s.state.validate()
    }

    fn restore(&mut self, snapshot: &Snapshot) -> Result<(), String> {
        let sim = self.sim.as_mut().ok_or("the model was never built")?;
        let same_mesh = snapshot.top_segments.is_empty()
            || (snapshot.top_segments == sim.top_segments()
                && snapshot.state.top_removed == sim.top_removed());
        if same_mesh {
            sim.set_state(snapshot.state.clone())
                .map_err(|e| e.to_string())?;
        } else {
            // A state from before or after a connection: its mesh first.
            let base = self.resources.clone().unwrap_or_else(|| PathBuf::from("."));
            let mesh = self
                .values
                .config
                .mesh_with_top(
                    &base,
                    snapshot.state.top_removed,
                    Some(&snapshot.top_segments),
                )
                .map_err(|e| format!("the stored state's string: {e}"))?;
            sim.restore_with_mesh(
                mesh,
                snapshot.initial_displacement.clone(),
                snapshot.state.clone(),
            )
            .map_err(|e| e.to_string())?;
        }
        self.publish();
        self.values.hook_offset = snapshot.hook_offset;
        self.values.stands_removed = snapshot.stands_removed;
        self.values.in_slips = snapshot.state.in_slips;
        self.values.hook_displacement = snapshot.hook_displacement;
        self.values.hook_velocity = snapshot.hook_velocity;
        self.values.wob = snapshot.wob;
        self.values.config.fluid.pump_rate = snapshot.state.pump_rate;
        self.values.top_drive_speed = snapshot.top_drive_speed;
        self.values.torque_on_bit = snapshot.torque_on_bit;
        self.clear_input_derivatives();
        // The restored pressure is where the watch stands; warnings are for rises.
        let o = &self.values.outputs;
        let _ = self.standpipe.observe(o.time, o.standpipe_pressure);
        Ok(())
    }
}

/// The FMI 3.0 FMU adds the string's profiles as arrays (`node_count` values each).
impl fmi3::Model for Instance {
    type Profile = Profile;

    const TIME_VR: u32 = TIME_VR;

    fn arrays() -> Option<&'static Arrays<Profile>> {
        Some(&PROFILES)
    }

    /// The profile of the published state, computed on the first read after a step.
    fn profile(&mut self) -> Option<&Profile> {
        let sim = self.sim.as_ref()?;
        Some(self.profile.get_or_insert_with(|| sim.profile()))
    }
}
