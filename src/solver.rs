//! Time stepping of the four models on one mesh: the explicit central-difference scheme
//! (Eqs. 15, 18-20) for the elastic models, the rigid-string balance for the others, the
//! initial static equilibrium, and the co-simulation stepping API with its outputs.
//!
//! The central difference (U^{j+1} − 2U^j + U^{j−1})/Δt² = a^j is written in its
//! equivalent leapfrog form: the state holds U^j and the velocity V^{j−1/2}; a step sets
//! V^{j+1/2} = V^{j−1/2} + a^j Δt and U^{j+1} = U^j + V^{j+1/2} Δt.
//!
//! Rotation (SPEC §6) is the second field of the same sweep: angle θ and rotary speed ω
//! per node, torque T = G J (θ_i − θ_{i+1}) / Δs per segment, stepped the same way, the
//! two fields coupled by the combined friction of [`combined_karnopp`]. Until anything
//! turns (top-drive speed and torque on bit both zero since the start) the sweep runs
//! without the torsional field at all: the first-stage results are reproduced bit for bit
//! and cost nothing more.

use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use crate::bit::{BitConfig, BitModel};
use crate::error::{Error, Result};
use crate::friction::{
    Breakaway, FrictionConfig, FrictionModel, NodeFriction, combined_karnopp, in_contact,
    karnopp_friction,
};
use crate::integrity::{Buckling, NodeLimits, node_limits};
use crate::kernel::{self, Kernel, Scratch};
use crate::limits::{MAX_HOOK_SPEED_M_S, MAX_TOP_DRIVE_RPM, MAX_TORQUE_ON_BIT_N_M, MAX_WOB_N};
use crate::mesh::Mesh;
use crate::models::{rigid_string_forces, rigid_string_forces_with, rigid_string_torques};
use crate::rotation::{
    BitSpeedWindow, RotationConfig, TopDriveModel, TopDriveState, top_drive_step,
};

/// Fraction of the CFL limit the internal time step never exceeds.
pub const CFL_SAFETY: f64 = 0.9;
/// The automatic internal time step [s]: [`CFL_SAFETY`] times the CFL limit of `mesh`;
/// with the bit on bottom no more than the bit contact's own limit
/// ([`BitConfig::stable_time_step`]), and no more than the viscous drag allows (c Δt below
/// the node mass), both with the same safety. The Karnopp stick test needs nothing
/// smaller: its reversal test catches a node crossing zero velocity at any step (SPEC §2).
pub fn automatic_time_step(mesh: &Mesh, bit: &BitConfig) -> f64 {
    let n = mesh.segments();
    let contact = match bit.bit_model {
        BitModel::OnBottom => {
            bit.stable_time_step(mesh.node_mass[n], mesh.seg_stiffness[n - 1], CFL_SAFETY)
        }
        BitModel::Prescribed => f64::INFINITY,
    };
    let drag = (mesh.node_mass.iter().zip(&mesh.node_drag))
        .map(|(m, c)| CFL_SAFETY * m / c)
        .fold(f64::INFINITY, f64::min);
    (CFL_SAFETY * mesh.cfl_limit).min(contact).min(drag)
}

/// Node updates one [`Simulation::advance`] may take (about 7 s at the 150 million node
/// updates per second `dtd bench` measures): a longer call is refused before it starts, so
/// no communication step runs unbounded.
pub const MAX_NODE_UPDATES_PER_CALL: f64 = 1e9;
/// Hook motion below which the hook counts as at rest [m per step].
const HOOK_AT_REST_M: f64 = 1e-12;

/// Inputs over one communication step: values at its start and their rates.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct StepInput {
    /// Hook displacement [m, + down]: at the step start when `hook_velocity` is given,
    /// otherwise the position the hook reaches at the step end.
    pub hook_displacement: f64,
    /// Hook velocity over the step (first derivative) [m/s]. `None`: the hook moves
    /// linearly from where it is to `hook_displacement` over the step, so that a master
    /// that only sets values never makes the hook jump (a jump of the top node is an
    /// infinite velocity, which shakes the string and falsifies the friction).
    pub hook_velocity: Option<f64>,
    /// Hook acceleration (second derivative), when the caller knows it [m/s²]; otherwise it
    /// is estimated from the change of `hook_velocity` between steps.
    pub hook_acceleration: Option<f64>,
    /// Weight on bit at the step start [N, + the rock pushes the bit up; negative: the bit
    /// is pulled, tension at a stuck bit].
    pub wob: f64,
    /// Rate of the WOB over the step [N/s].
    pub wob_rate: f64,
    /// Top-drive speed [rad/s, + drilling direction]: the speed of the top (kinematic top
    /// drive) or the speed set point (speed-controlled). At the step start when
    /// `top_drive_acceleration` is given, otherwise the value reached at the step end
    /// (ramping from the current one, as the hook does).
    pub top_drive_speed: f64,
    /// Rate of the top-drive speed over the step [rad/s²].
    pub top_drive_acceleration: Option<f64>,
    /// Torque on bit at the step start [N·m, + resisting the drilling rotation].
    pub torque_on_bit: f64,
    /// Rate of the torque on bit over the step [N·m/s].
    pub torque_on_bit_rate: f64,
}

impl StepInput {
    /// Hook ramping to `hook_displacement` over the step, WOB held.
    pub fn ramp_to(hook_displacement: f64, wob: f64) -> Self {
        StepInput {
            hook_displacement,
            wob,
            ..Default::default()
        }
    }
}

/// Hook kinematics and the friction direction it implies.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HookState {
    /// Displacement [m, + down].
    pub displacement: f64,
    /// Velocity [m/s].
    pub velocity: f64,
    /// Acceleration [m/s²].
    pub acceleration: f64,
    /// Friction direction opposing the last hook motion: +1 down (moving up), −1 up.
    pub friction_direction: f64,
}

/// Everything that evolves in time: copy it to roll back, serialize it to store it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// Simulation time [s].
    pub time: f64,
    /// Node displacements U^j [m, + down], absolute (unstretched reference).
    pub displacement: Vec<f64>,
    /// Node velocities V^{j−1/2} [m/s].
    pub velocity: Vec<f64>,
    /// Friction state per node after the last step.
    pub node_friction: Vec<NodeFriction>,
    /// Friction force per node in the last step [N, + down].
    pub friction_force: Vec<f64>,
    /// Hook kinematics.
    pub hook: HookState,
    /// WOB at the current time [N].
    pub wob: f64,
    /// Pump rate the fluid terms are computed for [m³/s].
    pub pump_rate: f64,
    /// Whether the torsional field runs: set once anything turns, then kept.
    pub rotating: bool,
    /// Node angles θ^j [rad, + drilling direction].
    pub angle: Vec<f64>,
    /// Node rotary speeds ω^{j−1/2} [rad/s].
    pub rotary_speed: Vec<f64>,
    /// Friction moment per node in the last step [N·m, + drilling direction].
    pub friction_moment: Vec<f64>,
    /// Top drive.
    pub top_drive: TopDriveState,
    /// Torque on bit at the current time [N·m].
    pub torque_on_bit: f64,
    /// Hole bottom in the bit's displacement coordinate [m, + down] (`on_bottom`).
    pub hole_bottom: f64,
    /// Rate of penetration of the drilling law [m/s] (`on_bottom`).
    pub rop: f64,
    /// The bit's rotary speed over the last `severity_window` seconds.
    #[serde(default)]
    pub bit_window: BitSpeedWindow,
}

impl State {
    /// Refuses a state no simulation reaches: arrays of different lengths or fewer than two
    /// nodes, a non-finite value, a displacement, velocity, rotary speed or pump rate
    /// beyond [`crate::limits`] (a stored state read back, fmi2DeSerializeFMUstate; a step
    /// that reaches one fails).
    pub fn validate(&self) -> std::result::Result<(), String> {
        use model_kit::Bounded;

        use crate::limits::{
            MAX_PUMP_RATE_M3_S, MAX_STATE_DISPLACEMENT_M, MAX_STATE_NODE_SPEED_M_S,
            MAX_STATE_ROTARY_SPEED_RAD_S,
        };
        let nodes = self.displacement.len();
        let lengths = [
            self.velocity.len(),
            self.node_friction.len(),
            self.friction_force.len(),
            self.angle.len(),
            self.rotary_speed.len(),
            self.friction_moment.len(),
        ];
        if nodes < 2 || lengths.iter().any(|&l| l != nodes) {
            return Err(format!(
                "node arrays of {nodes} and {lengths:?} values: need equal lengths of 2 or more"
            ));
        }
        let within = |name: &str, values: &[f64], bound: f64| match values
            .iter()
            .position(|x| x.is_nan() || x.abs() > bound)
        {
            Some(i) => Err(format!(
                "{name}[{i}] = {}: beyond ±{}",
                values[i].show(),
                bound.show()
            )),
            None => Ok(()),
        };
        let (h, t) = (&self.hook, &self.top_drive);
        let scalars = [
            ("time", self.time),
            ("hook acceleration", h.acceleration),
            ("friction_direction", h.friction_direction),
            ("wob", self.wob),
            ("top drive set point", t.set_point),
            ("top drive acceleration", t.acceleration),
            ("top drive error integral", t.error_integral),
            ("top drive motor torque", t.motor_torque),
            ("torque_on_bit", self.torque_on_bit),
            ("rop", self.rop),
        ];
        for (name, x) in scalars {
            within(name, &[x], f64::MAX)?;
        }
        within("friction_force", &self.friction_force, f64::MAX)?;
        within("friction_moment", &self.friction_moment, f64::MAX)?;
        within("angle", &self.angle, f64::MAX)?;
        within("displacement", &self.displacement, MAX_STATE_DISPLACEMENT_M)?;
        within(
            "hook and hole bottom displacement",
            &[h.displacement, self.hole_bottom],
            MAX_STATE_DISPLACEMENT_M,
        )?;
        within("velocity", &self.velocity, MAX_STATE_NODE_SPEED_M_S)?;
        within("hook velocity", &[h.velocity], MAX_STATE_NODE_SPEED_M_S)?;
        within(
            "rotary_speed",
            &self.rotary_speed,
            MAX_STATE_ROTARY_SPEED_RAD_S,
        )?;
        within("top drive speed", &[t.speed], MAX_STATE_ROTARY_SPEED_RAD_S)?;
        if !(0.0..=MAX_PUMP_RATE_M3_S).contains(&self.pump_rate) {
            return Err(format!(
                "pump_rate = {}: outside [0, {MAX_PUMP_RATE_M3_S}]",
                self.pump_rate
            ));
        }
        Ok(())
    }
}

/// Scalar results at the current time.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Outputs {
    /// Time [s].
    pub time: f64,
    /// Hook displacement [m, + down].
    pub hook_displacement: f64,
    /// Weight on bit [N].
    pub wob: f64,
    /// Hook load: the real axial force the hook exerts on the string, upward positive [N].
    pub hook_load: f64,
    /// Bit displacement since the start [m, + down].
    pub bit_displacement: f64,
    /// Bit velocity [m/s, + down].
    pub bit_velocity: f64,
    /// Fraction of the nodes in wall contact (hook node excluded) that stick; 0 when no
    /// node touches the wall [1].
    pub stick_fraction: f64,
    /// Change of the string's length since the start (bit minus hook displacement) [m].
    pub string_stretch: f64,
    /// Smallest effective axial force along the string [N] (negative = compression).
    pub min_effective_force: f64,
    /// Largest effective axial force along the string [N].
    pub max_effective_force: f64,
    /// Pump rate [m³/s].
    pub pump_rate: f64,
    /// Gauge pressure inside the pipe at the top of the string [Pa].
    pub standpipe_pressure: f64,
    /// Gauge pressure in the annulus at the bit [Pa].
    pub bottom_hole_pressure: f64,
    /// Pressure drop across the bit nozzles [Pa].
    pub bit_pressure_drop: f64,
    /// Net downward force of the bit's hydraulics on the string [N].
    pub pump_open_force: f64,
    /// Surface torque: the torque the top drive exerts on the string [N·m].
    pub surface_torque: f64,
    /// Rotary speed of the top (quill) [rad/s].
    pub top_drive_speed: f64,
    /// Motor torque of the top drive [N·m] (kinematic: equal to the surface torque).
    pub top_drive_torque: f64,
    /// Rotary speed of the bit [rad/s].
    pub bit_rotary_speed: f64,
    /// Twist of the string: top angle minus bit angle [rad].
    pub string_twist: f64,
    /// Torque on bit [N·m].
    pub torque_on_bit: f64,
    /// Largest torque along the string [N·m].
    pub max_torque: f64,
    /// Stick-slip severity of the bit over the last `severity_window` seconds,
    /// (ω_max − ω_min) / (2 ω_mean) (above 1: full stick-slip; 0 when it does not turn) [1].
    pub stick_slip_severity: f64,
    /// Share of the last `severity_window` seconds the bit stood still [1].
    pub bit_stick_fraction: f64,
    /// WOB at the bit [N]: the input (`prescribed`) or the contact law's (`on_bottom`).
    pub wob_downhole: f64,
    /// Rate of penetration [m/s] (0 with a prescribed WOB).
    pub rop: f64,
    /// Depth of the hole bottom [m MD] (`prescribed`: the bit's starting depth).
    pub hole_depth: f64,
    /// Torque on bit [N·m]: the bit-torque law (`on_bottom`) or the input (`prescribed`).
    pub bit_torque: f64,
    /// The bit is on bottom (pushes on the rock, or a prescribed WOB > 0): 1, off: 0.
    pub on_bottom: u8,
    /// Smallest buckling margin along the string, F_s + F: sinusoidal critical load minus
    /// compression [N]; negative where the string is buckled (see [`crate::integrity`]).
    pub buckling_margin_min: f64,
    /// Measured depth of the smallest buckling margin: where the string buckles first [m].
    pub buckling_margin_md: f64,
    /// Any node helically buckled (soft-string results are not trustworthy there): 1, else
    /// 0 (a number, so that every column of the time series is numeric).
    pub helically_buckled: u8,
    /// Largest von Mises stress over the yield strength along the string [1].
    pub max_utilisation: f64,
    /// Measured depth of the largest utilisation [m].
    pub max_utilisation_md: f64,
}

/// Values along the string at the current time, one entry per node.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Profile {
    /// Measured depth [m].
    pub md: Vec<f64>,
    /// Displacement since the start [m, + down].
    pub displacement: Vec<f64>,
    /// Velocity [m/s].
    pub velocity: Vec<f64>,
    /// Effective axial force at the node (mean of the adjacent segments) [N].
    pub effective_force: Vec<f64>,
    /// Contact force per length (mean of the adjacent segments) [N/m].
    pub contact_force: Vec<f64>,
    /// Friction state.
    pub friction: Vec<NodeFriction>,
    /// Friction force [N, + down].
    pub friction_force: Vec<f64>,
    /// Torque at the node (mean of the adjacent segments) [N·m].
    pub torque: Vec<f64>,
    /// Rotary speed [rad/s].
    pub rotary_speed: Vec<f64>,
    /// Friction moment [N·m, + drilling direction].
    pub friction_moment: Vec<f64>,
    /// Buckling and strength per node (see [`crate::integrity`]).
    pub limits: Vec<NodeLimits>,
}

/// A running simulation: the mesh, the friction law, the state and its outputs.
#[derive(Debug, Clone)]
pub struct Simulation {
    mesh: Mesh,
    friction: FrictionConfig,
    rotation: RotationConfig,
    bit: BitConfig,
    /// Torsional damping of each node: c × its length share, k_t × its inertia and the
    /// mud's Couette drag [N·m·s/rad].
    node_torsional_drag: Vec<f64>,
    dt_max: f64,
    initial_displacement: Vec<f64>,
    state: State,
    forces: Vec<f64>,
    /// Torque of each segment at the current time [N·m].
    torques: Vec<f64>,
    /// Work array of the free-node test: the contact share of each segment on the node
    /// below it, at that node's velocity [N].
    contact_above: Vec<f64>,
    hook_effective: f64,
    surface_torque: f64,
    /// Outputs at the current time, the string-limit ones not yet computed (NaN, 0).
    outputs: Outputs,
    /// All outputs: `outputs` completed by the string-limit pass when first read.
    complete: OnceLock<Outputs>,
    /// Which Karnopp sweeps run (reference or fast).
    kernel: Kernel,
    /// Work arrays of the fast kernel.
    scratch: Scratch,
}

impl Simulation {
    /// Starts at static equilibrium (Eq. 1 with zero right side) with the configured
    /// initial friction state, hook at 0 and WOB `initial_wob`.
    pub fn new(
        mesh: Mesh,
        friction: FrictionConfig,
        rotation: RotationConfig,
        bit: BitConfig,
        max_time_step: f64,
        initial_wob: f64,
    ) -> Result<Self> {
        check_wob(initial_wob)?;
        let dt_max = max_time_step.min(CFL_SAFETY * mesh.cfl_limit);
        let on_bottom = bit.bit_model == BitModel::OnBottom;
        if on_bottom {
            if !matches!(
                friction.model,
                FrictionModel::ElasticConstant | FrictionModel::ElasticKarnopp
            ) {
                return Err(Error::param(
                    "bit_model",
                    "on_bottom",
                    "needs an elastic string (friction model elastic_constant or elastic_karnopp)",
                ));
            }
            let n = mesh.segments();
            bit.check_stable(
                mesh.node_mass[n],
                mesh.seg_stiffness[n - 1],
                dt_max,
                CFL_SAFETY,
            )?;
        }
        // On bottom the string starts hanging free with the bottom `bottom_offset` below.
        let initial_wob = if on_bottom { 0.0 } else { initial_wob };
        let n = mesh.segments();
        let direction = friction.initial.direction();
        let mut forces = vec![0.0; n];
        rigid_string_forces(
            &mesh,
            direction,
            0.0,
            0.0,
            mesh.bit_force(initial_wob),
            &mut forces,
        );
        let mut displacement = vec![0.0; n + 1];
        integrate_displacement(&mesh, &forces, 0.0, &mut displacement);
        let node_torsional_drag = (0..=n)
            .map(|i| {
                let above = if i > 0 { mesh.seg_length[i - 1] } else { 0.0 };
                let below = if i < n { mesh.seg_length[i] } else { 0.0 };
                0.5 * rotation.torsional_damping * (above + below)
                    + rotation.torsional_damping_rate * mesh.node_inertia[i]
                    + mesh.node_mud_torsional_drag[i]
            })
            .collect();
        let hole_bottom = displacement[n] + bit.bottom_offset;
        let mut sim = Simulation {
            dt_max,
            initial_displacement: displacement.clone(),
            state: State {
                time: 0.0,
                displacement,
                velocity: vec![0.0; n + 1],
                node_friction: vec![NodeFriction::Stick; n + 1],
                friction_force: vec![0.0; n + 1],
                hook: HookState {
                    displacement: 0.0,
                    velocity: 0.0,
                    acceleration: 0.0,
                    friction_direction: direction,
                },
                wob: initial_wob,
                pump_rate: mesh.hydraulics.pump_rate,
                rotating: false,
                angle: vec![0.0; n + 1],
                rotary_speed: vec![0.0; n + 1],
                friction_moment: vec![0.0; n + 1],
                top_drive: TopDriveState::default(),
                torque_on_bit: 0.0,
                hole_bottom,
                rop: 0.0,
                bit_window: BitSpeedWindow::default(),
            },
            forces,
            torques: vec![0.0; n],
            contact_above: vec![0.0; n],
            surface_torque: 0.0,
            rotation,
            bit,
            node_torsional_drag,
            hook_effective: 0.0,
            outputs: Outputs::default(),
            complete: OnceLock::new(),
            kernel: Kernel::default(),
            scratch: Scratch::new(&mesh),
            mesh,
            friction,
        };
        for i in 0..=n {
            sim.state.friction_force[i] = direction * sliding_friction(&sim, i, 0.0);
            let (m, forces) = (&sim.mesh, &sim.forces);
            if !touches_wall(m, forces, i, 0.0, share_above(m, forces, i, 0.0)) {
                sim.state.node_friction[i] = NodeFriction::Free;
            }
        }
        sim.refresh();
        Ok(sim)
    }

    /// The mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// Internal time step actually used at most [s].
    pub fn time_step(&self) -> f64 {
        self.dt_max
    }

    /// Largest torsional mud drag × time step / polar inertia over the nodes: above 1, one
    /// step of the drag alone would reverse a rotation (the drag is explicit).
    pub fn torsional_drag_ratio(&self) -> f64 {
        self.node_torsional_drag
            .iter()
            .zip(&self.mesh.node_inverse_inertia)
            .map(|(c, inverse)| c * self.dt_max * inverse)
            .fold(0.0, f64::max)
    }

    /// Selects the implementation of the Karnopp sweeps, axial and turning (the fast one by
    /// default; all give the same results).
    pub fn set_kernel(&mut self, kernel: Kernel) {
        self.kernel = kernel;
    }

    /// The current state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Restores a state taken from this simulation (or one with the same mesh).
    pub fn set_state(&mut self, state: State) -> Result<()> {
        let nodes = self.mesh.segments() + 1;
        let lengths = [
            state.displacement.len(),
            state.velocity.len(),
            state.node_friction.len(),
            state.friction_force.len(),
            state.angle.len(),
            state.rotary_speed.len(),
            state.friction_moment.len(),
        ];
        if lengths.iter().any(|&l| l != nodes) {
            return Err(Error::param(
                "state",
                format!("{lengths:?} values"),
                &format!("must hold {nodes} nodes, as this model's mesh"),
            ));
        }
        self.mesh.set_pump_rate(state.pump_rate)?;
        self.state = state;
        self.refresh();
        Ok(())
    }

    /// Changes the pump rate [m³/s] from now on: recomputes the mesh's fluid terms (a
    /// steady flow at the new rate at once) and the outputs. The elastic string then
    /// responds to the changed loads; the static and rigid models jump to the new balance.
    pub fn set_pump_rate(&mut self, pump_rate: f64) -> Result<()> {
        if pump_rate != self.state.pump_rate {
            self.mesh.set_pump_rate(pump_rate)?;
            self.state.pump_rate = pump_rate;
            self.refresh();
        }
        Ok(())
    }

    /// Effective axial force of each segment at the current time [N].
    pub fn segment_forces(&self) -> &[f64] {
        &self.forces
    }

    /// Torque of each segment at the current time [N·m].
    pub fn segment_torques(&self) -> &[f64] {
        &self.torques
    }

    /// Scalar outputs at the current time. The string-limit ones (buckling margin, helical
    /// buckling, utilisation: a [`node_limits`] pass over every node, which costs more than a
    /// few time steps) are computed on the first call after the state changed and kept.
    pub fn outputs(&self) -> &Outputs {
        self.complete.get_or_init(|| {
            let mut outputs = self.outputs;
            self.add_limit_outputs(&mut outputs);
            outputs
        })
    }

    /// [`Self::outputs`] without the string-limit pass, for a caller that reads those
    /// outputs only when asked for them (the FMU): `buckling_margin_min`,
    /// `buckling_margin_md`, `max_utilisation` and `max_utilisation_md` are NaN and
    /// `helically_buckled` is 0 here; every other field is the same.
    pub fn outputs_without_limits(&self) -> &Outputs {
        &self.outputs
    }

    /// Advances from t to t + h with the inputs of `input`, sub-stepping internally.
    pub fn advance(&mut self, h: f64, input: &StepInput) -> Result<()> {
        if !(h.is_finite() && h > 0.0) {
            return Err(Error::InvalidInput {
                name: "step size",
                value: h,
                allowed: "must be finite and > 0",
            });
        }
        check_finite("hook_displacement", input.hook_displacement)?;
        check_finite("hook_velocity", input.hook_velocity.unwrap_or(0.0))?;
        check_finite("hook_acceleration", input.hook_acceleration.unwrap_or(0.0))?;
        check_wob(input.wob)?;
        check_finite("wob_rate", input.wob_rate)?;
        check_finite("top_drive_speed", input.top_drive_speed)?;
        check_finite(
            "top_drive_acceleration",
            input.top_drive_acceleration.unwrap_or(0.0),
        )?;
        check_finite("torque_on_bit", input.torque_on_bit)?;
        check_finite("torque_on_bit_rate", input.torque_on_bit_rate)?;

        let steps = model_kit::substeps(h, self.dt_max);
        let nodes = self.mesh.segments() + 1;
        let elastic = matches!(
            self.friction.model,
            FrictionModel::ElasticConstant | FrictionModel::ElasticKarnopp
        );
        if elastic && steps * nodes as f64 > MAX_NODE_UPDATES_PER_CALL {
            return Err(Error::TooMuchWork {
                step: h,
                substeps: steps,
                dt: self.dt_max,
                nodes,
                updates: steps * nodes as f64,
                bound: MAX_NODE_UPDATES_PER_CALL,
                largest: MAX_NODE_UPDATES_PER_CALL / nodes as f64 * self.dt_max,
            });
        }
        let dt = h / steps;
        let start = self.state.hook.displacement;
        let (origin, slope) = match input.hook_velocity {
            Some(v) => (input.hook_displacement, v),
            None => (start, (input.hook_displacement - start) / h),
        };
        let curvature = input.hook_acceleration.unwrap_or(0.0);
        let hook_at = |tau: f64| origin + slope * tau + 0.5 * curvature * tau * tau;
        // A hook motion faster than any drawworks within the step (a master's sliver of a
        // last step after a whole step's move, say) is refused, not turned into a jerk.
        let fastest = [(hook_at(h) - start) / h, slope, slope + curvature * h]
            .into_iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        // A given acceleration that changes the speed by more than its whole range within
        // one internal step is no hook's either.
        let jerk = curvature.abs() * h.max(self.dt_max);
        if jerk > 2.0 * MAX_HOOK_SPEED_M_S {
            return Err(Error::InputLeavesRange {
                name: "hook speed change over one internal step (hook_acceleration)",
                value: jerk,
                step: h,
                bound: 2.0 * MAX_HOOK_SPEED_M_S,
            });
        }
        if fastest > MAX_HOOK_SPEED_M_S * (1.0 + 1e-9) {
            return Err(Error::HookTooFast {
                distance: hook_at(h) - start,
                step: h,
                speed: fastest,
                bound: MAX_HOOK_SPEED_M_S,
            });
        }
        let wob_at = |tau: f64| input.wob + input.wob_rate * tau;
        let speed_start = self.state.top_drive.set_point;
        let (speed_origin, speed_slope) = match input.top_drive_acceleration {
            Some(a) => (input.top_drive_speed, a),
            None => (speed_start, (input.top_drive_speed - speed_start) / h),
        };
        let speed_at = |tau: f64| speed_origin + speed_slope * tau;
        let tob_at = |tau: f64| input.torque_on_bit + input.torque_on_bit_rate * tau;
        // An input whose rate takes it beyond its range within the step is refused, as
        // the value itself would be.
        for (name, at_end, bound) in [
            ("wob", wob_at(h), MAX_WOB_N),
            (
                "top_drive_speed",
                speed_at(h),
                MAX_TOP_DRIVE_RPM * std::f64::consts::PI / 30.0,
            ),
            ("torque_on_bit", tob_at(h), MAX_TORQUE_ON_BIT_N_M),
            (
                "top-drive speed change over one internal step (top_drive_acceleration)",
                input
                    .top_drive_acceleration
                    .map_or(0.0, |a| a * h.max(self.dt_max)),
                2.0 * MAX_TOP_DRIVE_RPM * std::f64::consts::PI / 30.0,
            ),
        ] {
            if at_end.is_nan() || at_end.abs() > bound * (1.0 + 1e-9) {
                return Err(Error::InputLeavesRange {
                    name,
                    value: at_end,
                    step: h,
                    bound,
                });
            }
        }
        self.state.rotating |= [speed_at(0.0), speed_at(h), tob_at(0.0), tob_at(h)]
            .iter()
            .any(|x| *x != 0.0);

        let end = hook_at(h);
        let velocity = slope + curvature * h;
        // The hook's acceleration from its velocities is resolved over no less than one
        // internal step: a master's sliver of a step after a change of the hook's speed
        // (1e-300 s) made it Δv / h, and the hook load -m Δv / h (-1e302 N) (issue 25).
        let acceleration = input
            .hook_acceleration
            .unwrap_or((velocity - self.state.hook.velocity) / h.max(self.dt_max));
        if (end - start).abs() > HOOK_AT_REST_M {
            self.state.hook.friction_direction = -(end - start).signum();
        }
        self.state.hook = HookState {
            displacement: end,
            velocity,
            acceleration,
            ..self.state.hook
        };
        let kinematic_top = match self.friction.model {
            FrictionModel::Static | FrictionModel::Rigid => true,
            _ => self.rotation.top_drive_model == TopDriveModel::Kinematic,
        };
        match self.friction.model {
            FrictionModel::Static | FrictionModel::Rigid => {
                self.state.wob = wob_at(h);
                let speed = 0.5 * (speed_at(0.0) + speed_at(h));
                self.state.angle[0] += speed * h;
                let window = self.rotation.severity_window;
                self.state.bit_window.add(speed, speed == 0.0, h, window);
            }
            FrictionModel::ElasticConstant | FrictionModel::ElasticKarnopp => {
                let karnopp = self.friction.model == FrictionModel::ElasticKarnopp;
                let on_bottom = self.bit.bit_model == BitModel::OnBottom;
                for k in 1..=steps as usize {
                    let tau = k as f64 * dt;
                    let (wob, torque_on_bit, bit_speed) = if on_bottom {
                        self.bit_contact()
                    } else {
                        (wob_at(tau), tob_at(tau), 0.0)
                    };
                    self.state.rotating |= torque_on_bit != 0.0;
                    let bit_force = if on_bottom {
                        // The oscillating force pushes the string's bottom over the step.
                        let t = self.state.time + tau - 0.5 * dt;
                        self.mesh.bit_force(wob) + self.bit.oscillator(t)
                    } else {
                        self.mesh.bit_force(wob)
                    };
                    let hook = hook_at(tau);
                    if self.state.rotating {
                        // Kinematic: the top's speed over the step (its middle); speed
                        // loop: the set point at the step end.
                        let top = if kinematic_top {
                            speed_at(tau - 0.5 * dt)
                        } else {
                            speed_at(tau)
                        };
                        let turn = Turn { top, torque_on_bit };
                        if karnopp && self.kernel != Kernel::Reference {
                            self.fast_sweep(dt, hook, bit_force, Some(turn));
                        } else if karnopp {
                            self.sweep::<true, true>(dt, hook, bit_force, turn);
                        } else {
                            self.sweep::<false, true>(dt, hook, bit_force, turn);
                        }
                    } else if karnopp {
                        if self.kernel == Kernel::Reference {
                            self.sweep::<true, false>(dt, hook, bit_force, Turn::default());
                        } else {
                            self.fast_sweep(dt, hook, bit_force, None);
                        }
                    } else {
                        self.sweep::<false, false>(dt, hook, bit_force, Turn::default());
                    }
                    let bit_speed_now = self.state.rotary_speed[self.mesh.segments()];
                    let window = self.rotation.severity_window;
                    (self.state.bit_window).add(bit_speed_now, bit_speed_now == 0.0, dt, window);
                    if on_bottom {
                        // The bottom deepens at the drilling law's ROP (explicit, as the
                        // contact force).
                        let rop = self.bit.rop(wob, bit_speed);
                        let s = &mut self.state;
                        (s.wob, s.torque_on_bit, s.rop) = (wob, torque_on_bit, rop);
                        s.hole_bottom += rop * dt;
                    }
                }
                if !on_bottom {
                    self.state.wob = wob_at(h);
                    self.state.torque_on_bit = tob_at(h);
                }
            }
        }
        // As the hook's: an acceleration from values over no less than one internal step.
        let top_acceleration = match input.top_drive_acceleration {
            Some(a) => a,
            None => (speed_at(h) - speed_start) / h.max(self.dt_max),
        };
        let top_drive = &mut self.state.top_drive;
        top_drive.set_point = speed_at(h);
        if kinematic_top {
            top_drive.speed = speed_at(h);
            top_drive.acceleration = top_acceleration;
        }
        if matches!(
            self.friction.model,
            FrictionModel::Static | FrictionModel::Rigid
        ) {
            self.state.torque_on_bit = tob_at(h);
        }
        self.state.time += h;
        self.refresh();
        // A branch-free scan first (it vectorises), the position only when one is found.
        let non_finite = |x: &Vec<f64>| {
            let any = x.iter().fold(false, |any, u| any | !u.is_finite());
            any.then(|| x.iter().position(|u| !u.is_finite())).flatten()
        };
        if let Some(node) =
            non_finite(&self.state.displacement).or_else(|| non_finite(&self.state.angle))
        {
            return Err(Error::NonFinite {
                time: self.state.time,
                node,
            });
        }
        self.state
            .validate()
            .map_err(|message| Error::OutOfBounds {
                time: self.state.time,
                message,
            })?;
        Ok(())
    }

    /// The bit on bottom now (SPEC §8): (contact WOB [N], bit torque [N·m], bit speed
    /// [rad/s]) from the penetration past the hole bottom and its rate, the bit turning
    /// with the string at the bit plus the mud motor.
    fn bit_contact(&self) -> (f64, f64, f64) {
        let s = &self.state;
        let n = self.mesh.segments();
        let penetration = s.displacement[n] - s.hole_bottom;
        let wob = self.bit.contact_wob(penetration, s.velocity[n] - s.rop);
        let string_speed = if s.rotating { s.rotary_speed[n] } else { 0.0 };
        let bit_speed = string_speed + self.bit.motor_speed;
        (wob, self.bit.torque(wob, bit_speed), bit_speed)
    }

    /// [`kernel::karnopp_step`] on this simulation's state: the same step as
    /// `sweep::<true, false>`, or turning (`turn`) as `sweep::<true, true>` with the top node.
    fn fast_sweep(&mut self, dt: f64, hook: f64, bit_force: f64, turn: Option<Turn>) {
        let s = &mut self.state;
        let nodes = kernel::Nodes {
            displacement: &mut s.displacement,
            velocity: &mut s.velocity,
            friction_force: &mut s.friction_force,
            node_friction: &mut s.node_friction,
            forces: &mut self.forces,
        };
        let torsion = turn.map(|turn| kernel::Torsion {
            angle: &mut s.angle,
            rotary_speed: &mut s.rotary_speed,
            friction_moment: &mut s.friction_moment,
            torques: &mut self.torques,
            damping: &self.node_torsional_drag,
            retardation: self.rotation.internal_damping,
            torque_on_bit: turn.torque_on_bit,
        });
        let step = kernel::Step {
            dt,
            hook,
            bit_force,
            band: self.friction.karnopp_velocity,
            static_in_band: self.friction.breakaway == Breakaway::StaticInBand,
        };
        kernel::karnopp_step(
            self.kernel,
            &self.mesh,
            &mut self.scratch,
            nodes,
            torsion,
            step,
        );
        if let Some(turn) = turn {
            self.turn_top(self.scratch.top_sliding(), turn.top, dt);
        }
    }

    /// One explicit time step of the elastic string (Eq. 15 at every node, Eq. 18 at the
    /// hook, Eq. 19 at the bit). `KARNOPP` selects Eq. 7, else μ = −sign(trip) μ_d.
    /// `ROTATION` adds the torsional field (SPEC §6) on the same nodes: the top turns at
    /// `turn.top` (kinematic) or by the speed loop towards it, the bit carries
    /// `turn.torque_on_bit`, and friction acts against the contact's slip (v, r_c ω).
    fn sweep<const KARNOPP: bool, const ROTATION: bool>(
        &mut self,
        dt: f64,
        hook: f64,
        bit_force: f64,
        turn: Turn,
    ) {
        let m = &self.mesh;
        let s = &mut self.state;
        let n = m.segments();
        let direction = s.hook.friction_direction;
        let band = self.friction.karnopp_velocity;
        let static_in_band = self.friction.breakaway == Breakaway::StaticInBand;
        let eta = self.rotation.internal_damping;
        let u = &mut s.displacement;
        let v = &mut s.velocity;
        let (theta, omega) = (&mut s.angle, &mut s.rotary_speed);
        let drag = &self.node_torsional_drag;
        // Contact share (N/m × Δs/2) of segment i, times its factors: (μ_s N, μ_d N).
        let limits = |i: usize, contact_per_length: f64| {
            let c = contact_per_length * 0.5 * m.seg_length[i];
            (m.seg_mu_static[i] * c, m.seg_mu_dynamic[i] * c)
        };
        // Segment above the current node: force and its friction limits.
        let mut f_up = m.segment_force(0, u[0], u[1]);
        let mut n_up = limits(0, m.segment_contact(0, f_up, 0.5 * (v[0] + v[1])));
        self.forces[0] = f_up;
        v[0] = (hook - u[0]) / dt;
        u[0] = hook;
        // Torque of the segment above the current node.
        let mut t_up = 0.0;
        if ROTATION {
            t_up = m.seg_torsional_stiffness[0]
                * ((theta[0] - theta[1]) + eta * (omega[0] - omega[1]));
            self.torques[0] = t_up;
        }
        // The top node turns after the others: it needs nothing of theirs.
        let top_sliding = n_up.1;
        for i in 1..=n {
            let (f_down, n_down) = if i < n {
                let f = m.segment_force(i, u[i], u[i + 1]);
                self.forces[i] = f;
                (
                    f,
                    limits(i, m.segment_contact(i, f, 0.5 * (v[i] + v[i + 1]))),
                )
            } else {
                (bit_force, (0.0, 0.0))
            };
            let (breakaway, sliding) = (n_up.0 + n_down.0, n_up.1 + n_down.1);
            let r = f_down - f_up + m.node_load[i] - m.node_drag[i] * v[i];
            let dt_over_mass = dt / m.node_mass[i];
            if ROTATION {
                let t_down = if i < n {
                    // Node i is not updated yet: old angles and speeds, as the kernel.
                    let t = m.seg_torsional_stiffness[i]
                        * ((theta[i] - theta[i + 1]) + eta * (omega[i] - omega[i + 1]));
                    self.torques[i] = t;
                    t
                } else {
                    turn.torque_on_bit
                };
                let moment = t_up - t_down - drag[i] * omega[i];
                let rc = m.node_contact_radius[i];
                let dt_over_inertia = dt * m.node_inverse_inertia[i];
                let (axial, tangential, state) = if KARNOPP {
                    let out = combined_karnopp(
                        (v[i], rc * omega[i]),
                        (r, moment * m.node_inverse_contact_radius[i]),
                        (dt_over_mass, dt * m.node_tangential_mobility[i]),
                        breakaway,
                        sliding,
                        m.node_turning_band[i],
                        static_in_band,
                    );
                    (out.axial, out.tangential, out.state)
                } else {
                    let (a, t) = surface_slide(direction, sliding, s.hook.velocity, rc * turn.top);
                    (a, t, NodeFriction::Turning)
                };
                s.friction_force[i] = axial;
                s.friction_moment[i] = rc * tangential;
                if state == NodeFriction::Stick {
                    v[i] = 0.0;
                    omega[i] = 0.0;
                } else {
                    v[i] += (r + axial) * dt_over_mass;
                    omega[i] += (moment + rc * tangential) * dt_over_inertia;
                }
                s.node_friction[i] = if KARNOPP { state } else { sliding_state(v[i]) };
                theta[i] += omega[i] * dt;
                t_up = t_down;
            } else if KARNOPP {
                let out = karnopp_friction(v[i], r, dt_over_mass, breakaway, sliding, band);
                s.node_friction[i] = out.state;
                s.friction_force[i] = out.force;
                v[i] = if out.state == NodeFriction::Stick {
                    0.0
                } else {
                    v[i] + (r + out.force) * dt_over_mass
                };
            } else {
                let force = direction * sliding;
                s.friction_force[i] = force;
                v[i] += (r + force) * dt_over_mass;
                // No sticking in this model: a node within the Karnopp band is at rest.
                s.node_friction[i] = if v[i].abs() < band {
                    NodeFriction::Stick
                } else {
                    sliding_state(v[i])
                };
            }
            u[i] += v[i] * dt;
            f_up = f_down;
            n_up = n_down;
        }
        if ROTATION {
            self.turn_top(top_sliding, turn.top, dt);
        }
    }

    /// The top node of the torsional field over one step Δt = `dt`: the friction moment
    /// of its half segment (μ_d N = `sliding`) against its slip, then its speed from the
    /// top drive (`top`: kinematic speed or the speed loop's set point) and its angle.
    /// Needs the top segment's torque in `self.torques[0]` and the hook node's new velocity.
    fn turn_top(&mut self, sliding: f64, top: f64, dt: f64) {
        let m = &self.mesh;
        let s = &mut self.state;
        let omega = s.rotary_speed[0];
        let rc = m.node_contact_radius[0];
        let slip = rc * omega;
        let moment = rc * surface_slide(s.hook.friction_direction, sliding, s.velocity[0], slip).1;
        s.friction_moment[0] = moment;
        s.rotary_speed[0] = match self.rotation.top_drive_model {
            TopDriveModel::Kinematic => top,
            TopDriveModel::SpeedControlled => {
                let load = moment - self.torques[0] - self.node_torsional_drag[0] * omega;
                s.top_drive = top_drive_step(
                    &self.rotation,
                    &s.top_drive,
                    top,
                    m.node_inertia[0],
                    load,
                    dt,
                );
                s.top_drive.speed
            }
        };
        s.angle[0] += s.rotary_speed[0] * dt;
    }

    /// Recomputes segment forces and torques (rigid models: the whole state) and the
    /// outputs.
    fn refresh(&mut self) {
        let n = self.mesh.segments();
        let hook = self.state.hook;
        let bit_force = self.mesh.bit_force(self.state.wob);
        let top = self.state.top_drive;
        let rotating = self.state.rotating;
        let hook_effective = match self.friction.model {
            FrictionModel::Static | FrictionModel::Rigid => {
                let rigid = self.friction.model == FrictionModel::Rigid;
                let (a, v) = if rigid {
                    (hook.acceleration, hook.velocity)
                } else {
                    (0.0, 0.0)
                };
                let (alpha, omega) = if rigid {
                    (top.acceleration, top.speed)
                } else {
                    (0.0, 0.0)
                };
                // Direction of the sliding friction of each segment, against the surface
                // motion (the hook's remembered direction when nothing turns).
                let m = &self.mesh;
                let slide = |seg: usize| {
                    let rc = m.seg_contact_radius[seg];
                    surface_slide(hook.friction_direction, 1.0, hook.velocity, rc * top.speed)
                };
                let h = rigid_string_forces_with(
                    m,
                    |seg| slide(seg).0,
                    a,
                    v,
                    bit_force,
                    &mut self.forces,
                );
                integrate_displacement(
                    m,
                    &self.forces,
                    hook.displacement,
                    &mut self.state.displacement,
                );
                if rotating {
                    self.surface_torque = rigid_string_torques(
                        m,
                        &self.forces,
                        v,
                        |seg| m.seg_contact_radius[seg] * slide(seg).1,
                        alpha,
                        omega,
                        &self.node_torsional_drag,
                        self.state.torque_on_bit,
                        &mut self.torques,
                    );
                    let theta = &mut self.state.angle;
                    for i in 0..n {
                        theta[i + 1] = theta[i] - self.torques[i] / m.seg_torsional_stiffness[i];
                    }
                }
                let moving = hook.velocity.abs() > 0.0;
                for i in 0..=n {
                    let axial = node_sliding_friction(self, i, v, |seg| slide(seg).0);
                    let (m, f) = (&self.mesh, &self.forces);
                    let state = if !touches_wall(m, f, i, v, share_above(m, f, i, v)) {
                        NodeFriction::Free
                    } else if rotating && top.speed != 0.0 {
                        NodeFriction::Turning
                    } else if moving {
                        sliding_state(hook.velocity)
                    } else {
                        NodeFriction::Stick
                    };
                    self.state.velocity[i] = v;
                    self.state.node_friction[i] = state;
                    self.state.friction_force[i] = axial;
                    if rotating {
                        let moment = node_sliding_friction(self, i, v, |seg| {
                            self.mesh.seg_contact_radius[seg] * slide(seg).1
                        });
                        self.state.rotary_speed[i] = omega;
                        self.state.friction_moment[i] = moment;
                    }
                }
                h
            }
            FrictionModel::ElasticConstant | FrictionModel::ElasticKarnopp => {
                let u = &self.state.displacement;
                for i in 0..n {
                    self.forces[i] = self.mesh.segment_force(i, u[i], u[i + 1]);
                }
                // A node without wall contact is neither stuck nor sliding: the sweeps (and
                // the fast kernel) leave its state to round-off, so classify it here, once
                // per communication step.
                // The half segment above every node first, in a pass that vectorises.
                let (m, forces, s) = (&self.mesh, &self.forces, &mut self.state);
                m.half_contacts(forces, &s.velocity[1..], &mut self.contact_above);
                let nodes = (s.node_friction[1..].iter_mut())
                    .zip(&s.velocity[1..])
                    .zip(&self.contact_above);
                for (i, ((state, &v), &above)) in (1..).zip(nodes) {
                    if !touches_wall(m, forces, i, v, above) {
                        *state = NodeFriction::Free;
                    }
                }
                let (m, s) = (&self.mesh, &self.state);
                let v = &s.velocity;
                let top_friction = surface_slide(
                    hook.friction_direction,
                    sliding_friction(self, 0, v[0]),
                    hook.velocity,
                    m.node_contact_radius[0] * s.rotary_speed[0],
                )
                .0;
                if rotating {
                    let (theta, omega) = (&s.angle, &s.rotary_speed);
                    let eta = self.rotation.internal_damping;
                    for i in 0..n {
                        self.torques[i] = m.seg_torsional_stiffness[i]
                            * ((theta[i] - theta[i + 1]) + eta * (omega[i] - omega[i + 1]));
                    }
                    self.surface_torque = match self.rotation.top_drive_model {
                        TopDriveModel::Kinematic => {
                            self.torques[0] + m.node_inertia[0] * top.acceleration
                                - s.friction_moment[0]
                                + self.node_torsional_drag[0] * s.rotary_speed[0]
                        }
                        TopDriveModel::SpeedControlled => {
                            top.motor_torque - self.rotation.top_drive_inertia * top.acceleration
                        }
                    };
                }
                self.state.friction_force[0] = top_friction;
                self.forces[0] + self.mesh.node_load[0] + top_friction
                    - self.mesh.node_mass[0] * hook.acceleration
                    - self.mesh.node_drag[0] * hook.velocity
            }
        };
        self.hook_effective = hook_effective;
        let s = &self.state;
        let (sticking, touching) =
            s.node_friction[1..]
                .iter()
                .fold((0usize, 0usize), |(stick, touch), f| match f {
                    NodeFriction::Free => (stick, touch),
                    NodeFriction::Stick => (stick + 1, touch + 1),
                    _ => (stick, touch + 1),
                });
        let (min, max) = self
            .forces
            .iter()
            .chain([&bit_force])
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &f| {
                (lo.min(f), hi.max(f))
            });
        let bit_displacement = s.displacement[n] - self.initial_displacement[n];
        let severity = s.bit_window.severity();
        let hydraulics = self.mesh.hydraulics;
        let kinematic = self.rotation.top_drive_model == TopDriveModel::Kinematic
            || matches!(
                self.friction.model,
                FrictionModel::Static | FrictionModel::Rigid
            );
        self.outputs = Outputs {
            time: s.time,
            hook_load: self.mesh.real_top_force(hook_effective),
            hook_displacement: hook.displacement,
            wob: s.wob,
            bit_displacement,
            bit_velocity: s.velocity[n],
            string_stretch: bit_displacement - (s.displacement[0] - self.initial_displacement[0]),
            stick_fraction: if touching == 0 {
                0.0
            } else {
                sticking as f64 / touching as f64
            },
            min_effective_force: min.min(hook_effective),
            max_effective_force: max.max(hook_effective),
            pump_rate: hydraulics.pump_rate,
            standpipe_pressure: hydraulics.standpipe_pressure,
            bottom_hole_pressure: hydraulics.bottom_hole_pressure,
            bit_pressure_drop: hydraulics.bit_pressure_drop,
            pump_open_force: hydraulics.pump_open_force,
            surface_torque: self.surface_torque,
            top_drive_speed: top.speed,
            top_drive_torque: if kinematic {
                self.surface_torque
            } else {
                top.motor_torque
            },
            bit_rotary_speed: s.rotary_speed[n],
            string_twist: s.angle[0] - s.angle[n],
            torque_on_bit: s.torque_on_bit,
            max_torque: self
                .torques
                .iter()
                .fold(self.surface_torque.max(s.torque_on_bit), |a, &b| a.max(b)),
            stick_slip_severity: severity.0,
            bit_stick_fraction: severity.1,
            wob_downhole: s.wob,
            rop: s.rop,
            hole_depth: match self.bit.bit_model {
                BitModel::Prescribed => self.mesh.node_md[n],
                BitModel::OnBottom => {
                    self.mesh.node_md[n] + s.hole_bottom - self.initial_displacement[n]
                }
            },
            bit_torque: s.torque_on_bit,
            on_bottom: (s.wob > 0.0).into(),
            buckling_margin_min: f64::NAN,
            buckling_margin_md: f64::NAN,
            helically_buckled: 0,
            max_utilisation: f64::NAN,
            max_utilisation_md: f64::NAN,
        };
        self.complete = OnceLock::new();
    }

    /// Fills the string-limit fields of `outputs` from a [`node_limits`] pass over every
    /// node: the smallest buckling margin, any helical buckling, the largest utilisation.
    fn add_limit_outputs(&self, outputs: &mut Outputs) {
        let n = self.mesh.segments();
        let mut worst = (f64::INFINITY, 0.0, false, f64::NEG_INFINITY, 0.0);
        for i in 0..=n {
            let l = self.node_limits(i);
            let md = self.mesh.node_md[i];
            if l.margin < worst.0 {
                (worst.0, worst.1) = (l.margin, md);
            }
            worst.2 |= l.buckling == Buckling::Helical;
            if l.utilisation > worst.3 {
                (worst.3, worst.4) = (l.utilisation, md);
            }
        }
        outputs.buckling_margin_min = worst.0;
        outputs.buckling_margin_md = worst.1;
        outputs.helically_buckled = worst.2.into();
        outputs.max_utilisation = worst.3;
        outputs.max_utilisation_md = worst.4;
    }

    /// Effective force at node `i` [N]: the boundary forces at the ends; inside, the
    /// segment forces (at segment middles) carried half a segment's load f·Δs/2 to the
    /// node from both sides and averaged (exact at static equilibrium).
    fn node_force(&self, i: usize) -> f64 {
        let m = &self.mesh;
        match i {
            0 => self.hook_effective,
            _ if i == m.segments() => m.bit_force(self.state.wob),
            _ => {
                let from_above = self.forces[i - 1] - 0.5 * m.seg_load[i - 1] * m.seg_length[i - 1];
                let from_below = self.forces[i] + 0.5 * m.seg_load[i] * m.seg_length[i];
                0.5 * (from_above + from_below)
            }
        }
    }

    /// Buckling and strength at node `i` at the current time.
    fn node_limits(&self, i: usize) -> NodeLimits {
        node_limits(&self.mesh, i, self.node_force(i), |seg| self.torques[seg])
    }

    /// Values along the string at the current time.
    pub fn profile(&self) -> Profile {
        let n = self.mesh.segments();
        let s = &self.state;
        let v = &s.velocity;
        let seg_contact: Vec<f64> = (0..n)
            .map(|i| {
                self.mesh
                    .segment_contact(i, self.forces[i], 0.5 * (v[i] + v[i + 1]))
            })
            .collect();
        // Node values: ends take their one segment (or the boundary), inner nodes the mean.
        let node_mean = |values: &[f64], top: f64, bottom: f64, i: usize| match i {
            0 => top,
            _ if i == n => bottom,
            _ => 0.5 * (values[i - 1] + values[i]),
        };
        Profile {
            md: self.mesh.node_md.clone(),
            displacement: s
                .displacement
                .iter()
                .zip(&self.initial_displacement)
                .map(|(u, u0)| u - u0)
                .collect(),
            velocity: v.clone(),
            effective_force: (0..=n).map(|i| self.node_force(i)).collect(),
            contact_force: (0..=n)
                .map(|i| node_mean(&seg_contact, seg_contact[0], seg_contact[n - 1], i))
                .collect(),
            friction: s.node_friction.clone(),
            friction_force: s.friction_force.clone(),
            torque: (0..=n)
                .map(|i| node_mean(&self.torques, self.surface_torque, s.torque_on_bit, i))
                .collect(),
            rotary_speed: s.rotary_speed.clone(),
            friction_moment: s.friction_moment.clone(),
            limits: (0..=n).map(|i| self.node_limits(i)).collect(),
        }
    }
}

/// Sliding friction μ_d N of node `i` (its adjacent half segments, each with its own
/// factor) at velocity `v` [N].
fn sliding_friction(sim: &Simulation, i: usize, v: f64) -> f64 {
    node_sliding_friction(sim, i, v, |_| 1.0)
}

/// [`sliding_friction`] with each half segment's share weighted by `weight(seg)` (a
/// signed direction, or a moment arm times one).
fn node_sliding_friction(sim: &Simulation, i: usize, v: f64, weight: impl Fn(usize) -> f64) -> f64 {
    let m = &sim.mesh;
    let half = |seg: usize| {
        weight(seg)
            * m.seg_mu_dynamic[seg]
            * m.segment_contact(seg, sim.forces[seg], v)
            * 0.5
            * m.seg_length[seg]
    };
    let above = if i > 0 { half(i - 1) } else { 0.0 };
    let below = if i < m.segments() { half(i) } else { 0.0 };
    above + below
}

/// Inputs of the torsional field over one internal step.
#[derive(Debug, Clone, Copy, Default)]
struct Turn {
    /// Speed of the top (kinematic) or speed set point (speed loop) [rad/s].
    top: f64,
    /// Torque on bit [N·m].
    torque_on_bit: f64,
}

/// Sliding friction (axial, tangential) [N] of a contact whose sliding friction is
/// `sliding` = μ_d N [N], slipping with (`v`, `slip` = r_c ω) [m/s]: μ_d N against the
/// slip vector (SPEC §6). Without slip (`slip` = 0) it is the first stage's `direction`
/// μ_d N (+1 down, −1 up), so that the comparison models keep their remembered trip
/// direction when nothing turns.
///
/// The slip's length is √(v² + slip²) where the squares are normal numbers; below
/// [`SQUARES_UNDERFLOW`] it is `hypot`'s, which does not underflow: a string held at rest
/// by a speed loop has subnormal speeds at its top (the explicit scheme's precursor of an
/// approaching torsional front, some 1e-317 rad/s), whose squares are 0, and v/0 made the
/// friction infinite and, times a zero μ_d N, NaN (issue 25).
fn surface_slide(direction: f64, sliding: f64, v: f64, slip: f64) -> (f64, f64) {
    if slip == 0.0 {
        (direction * sliding, 0.0)
    } else {
        let norm = if v.abs().max(slip.abs()) >= SQUARES_UNDERFLOW {
            (v * v + slip * slip).sqrt()
        } else {
            v.hypot(slip)
        };
        (-(v / norm) * sliding, -(slip / norm) * sliding)
    }
}

/// Smallest magnitude whose square is a normal f64 (√f64::MIN_POSITIVE = 1.49e-154).
const SQUARES_UNDERFLOW: f64 = 1.5e-154;

/// [`Mesh::half_contact`] of the segment above node `i` (0 at the hook) [N].
fn share_above(m: &Mesh, forces: &[f64], i: usize, v: f64) -> f64 {
    if i > 0 {
        m.half_contact(i - 1, forces[i - 1], v)
    } else {
        0.0
    }
}

/// Whether node `i` at velocity `v` touches the wall: [`in_contact`] of its contact force
/// N, the sum of its adjacent half segments' [N], with `above` the one above
/// ([`share_above`] at `v`). That one decides alone when it already exceeds the
/// threshold (a sum of non-negative shares is no smaller than either of them, also
/// rounded), so most nodes take one square root, not two.
fn touches_wall(m: &Mesh, forces: &[f64], i: usize, v: f64, above: f64) -> bool {
    let mass = m.node_mass[i];
    in_contact(above, mass)
        || (i < m.segments() && in_contact(above + m.half_contact(i, forces[i], v), mass))
}

/// Node displacements from segment forces (Eq. 5 integrated from the hook down).
fn integrate_displacement(mesh: &Mesh, forces: &[f64], hook: f64, u: &mut [f64]) {
    u[0] = hook;
    for i in 0..forces.len() {
        u[i + 1] = u[i] + (forces[i] + mesh.seg_pressure_term[i]) / mesh.seg_stiffness[i];
    }
}

fn sliding_state(v: f64) -> NodeFriction {
    if v < 0.0 {
        NodeFriction::SlideUp
    } else {
        NodeFriction::SlideDown
    }
}

fn check_finite(name: &'static str, value: f64) -> Result<()> {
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

/// A prescribed WOB may be negative: a pull on a stuck bit (SPEC §8).
fn check_wob(wob: f64) -> Result<()> {
    check_finite("wob", wob)
}
