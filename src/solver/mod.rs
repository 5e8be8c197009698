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
//!
//! This file owns [`Simulation`]: its construction at static equilibrium, its accessors
//! and [`Simulation::advance`]; the step's data types are in `state`, the internal time
//! step and its friction helpers in `sweep`, the output pass in `refresh`.
//!
//! [`combined_karnopp`]: crate::friction::combined_karnopp

mod connect;
mod refresh;
mod state;
mod sweep;

use std::sync::OnceLock;

use crate::bit::{BitConfig, BitModel};
use crate::error::{Error, Result};
use crate::friction::{FrictionConfig, FrictionModel, NodeFriction};
use crate::kernel::{Kernel, Scratch};
use crate::limits::{MAX_HOOK_SPEED_M_S, MAX_TOP_DRIVE_RPM, MAX_TORQUE_ON_BIT_N_M, MAX_WOB_N};
use crate::mesh::Mesh;
use crate::models::rigid_string_forces;
use crate::rotation::{BitSpeedWindow, RotationConfig, TopDriveModel, TopDriveState};

pub use state::{HookState, Outputs, Profile, State, StepInput};
use sweep::{Turn, share_above, sliding_friction, touches_wall};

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
    /// Outputs at the current time, the on-demand ones not yet computed (NaN, 0).
    outputs: Outputs,
    /// All outputs: `outputs` completed by the on-demand passes when first read.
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
        let node_torsional_drag = node_torsional_drag(&mesh, &rotation);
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
                in_slips: false,
                top_removed: 0.0,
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

    /// Scalar outputs at the current time. The on-demand ones, the string limits
    /// (buckling margin, helical buckling, utilisation: a [`node_limits`] pass over every
    /// node, which costs more than a few time steps) and the surge's (`surge_pressure`,
    /// `ecd_bit`, `ecd_shoe`, `bottom_hole_pressure`: a rheology pass over every segment),
    /// are computed on the first call after the state changed and kept.
    ///
    /// [`node_limits`]: crate::mesh::Mesh::node_limits
    pub fn outputs(&self) -> &Outputs {
        self.complete.get_or_init(|| {
            let mut outputs = self.outputs;
            self.add_on_demand_outputs(&mut outputs);
            outputs
        })
    }

    /// [`Self::outputs`] without the on-demand passes, for a caller that reads those
    /// outputs only when asked for them (the FMU, the rig, the benchmark): the string
    /// limits `buckling_margin_min`, `buckling_margin_md`, `max_utilisation`,
    /// `max_utilisation_md` and the surge's `surge_pressure`, `ecd_bit`, `ecd_shoe`,
    /// `bottom_hole_pressure` are NaN and `helically_buckled` is 0 here; every other field
    /// is the same.
    pub fn outputs_without_on_demand(&self) -> &Outputs {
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
        // In the slips the top stays where it is, whatever the hook does.
        let (origin, slope) = match input.hook_velocity {
            _ if self.state.in_slips => (start, 0.0),
            Some(v) => (input.hook_displacement, v),
            None => (start, (input.hook_displacement - start) / h),
        };
        let curvature = match self.state.in_slips {
            true => 0.0,
            false => input.hook_acceleration.unwrap_or(0.0),
        };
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
        let acceleration = match input.hook_acceleration {
            Some(a) if !self.state.in_slips => a,
            _ => (velocity - self.state.hook.velocity) / h.max(self.dt_max),
        };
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
}

/// Torsional damping of each node of `mesh`: c × its length share, k_t × its inertia and
/// the mud's Couette drag [N·m·s/rad].
fn node_torsional_drag(mesh: &Mesh, rotation: &RotationConfig) -> Vec<f64> {
    let n = mesh.segments();
    (0..=n)
        .map(|i| {
            let above = if i > 0 { mesh.seg_length[i - 1] } else { 0.0 };
            let below = if i < n { mesh.seg_length[i] } else { 0.0 };
            0.5 * rotation.torsional_damping * (above + below)
                + rotation.torsional_damping_rate * mesh.node_inertia[i]
                + mesh.node_mud_torsional_drag[i]
        })
        .collect()
}

/// Node displacements from segment forces (Eq. 5 integrated from the hook down).
fn integrate_displacement(mesh: &Mesh, forces: &[f64], hook: f64, u: &mut [f64]) {
    u[0] = hook;
    for i in 0..forces.len() {
        u[i + 1] = u[i] + (forces[i] + mesh.seg_pressure_term[i]) / mesh.seg_stiffness[i];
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
