//! The pass after each step: segment forces and torques (the whole state for the rigid
//! models), the scalar outputs, the on-demand outputs (string limits, surge) computed on
//! first read, the node forces and limits, and the [`Profile`] along the string.

use std::sync::OnceLock;

use super::sweep::{
    node_sliding_friction, share_above, sliding_friction, sliding_state, surface_slide,
    touches_wall,
};
use super::{Outputs, Profile, Simulation, integrate_displacement};
use crate::bit::BitModel;
use crate::friction::{FrictionModel, NodeFriction};
use crate::integrity::{Buckling, NodeLimits};
use crate::models::{rigid_string_forces_with, rigid_string_torques};
use crate::rotation::TopDriveModel;
use crate::surge::SurgeOutputs;

impl Simulation {
    /// Recomputes segment forces and torques (rigid models: the whole state) and the
    /// outputs.
    pub(super) fn refresh(&mut self) {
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
        let top_load = self.mesh.real_top_force(hook_effective);
        let hydraulics = self.mesh.hydraulics;
        let kinematic = self.rotation.top_drive_model == TopDriveModel::Kinematic
            || matches!(
                self.friction.model,
                FrictionModel::Static | FrictionModel::Rigid
            );
        self.outputs = Outputs {
            time: s.time,
            hook_load: if s.in_slips { 0.0 } else { top_load },
            slips_load: if s.in_slips { top_load } else { 0.0 },
            bit_depth: self.mesh.node_md[n] + s.top_removed + bit_displacement,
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
            bottom_hole_pressure: f64::NAN,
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
            surge_pressure: f64::NAN,
            ecd_bit: f64::NAN,
            ecd_shoe: f64::NAN,
        };
        self.complete = OnceLock::new();
    }

    /// Fills the on-demand fields of `outputs`: the surge's (a pass over every segment,
    /// [`Self::surge_profile`]) and the string limits' from a
    /// [`crate::mesh::Mesh::node_limits`] pass over every node: the smallest buckling
    /// margin, any helical buckling, the largest utilisation.
    pub(super) fn add_on_demand_outputs(&self, outputs: &mut Outputs) {
        let (_, surge) = self.surge_profile();
        outputs.bottom_hole_pressure =
            self.mesh.hydraulics.bottom_hole_pressure + surge.bottom_hole;
        outputs.surge_pressure = surge.bottom_hole;
        outputs.ecd_bit = surge.ecd_bit;
        outputs.ecd_shoe = surge.ecd_shoe;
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

    /// The surge's scalar outputs at the current time ([`crate::surge`]; `surge_pressure`
    /// is their `bottom_hole`) without the string limits' pass of [`Self::outputs`]: for a
    /// caller that samples them at its own output interval (`dtd rig`).
    pub fn surge_outputs(&self) -> SurgeOutputs {
        self.surge_profile().1
    }

    /// Surge pressure at each node at the current time [Pa] and the surge's scalar
    /// outputs ([`crate::surge`]).
    fn surge_profile(&self) -> (Vec<f64>, SurgeOutputs) {
        let mut surge = vec![0.0; self.mesh.segments() + 1];
        let outputs = self.mesh.surge.compute(
            &self.state.velocity,
            self.mesh.hydraulics.pump_rate,
            &self.mesh.annular_pressure,
            &mut surge,
        );
        (surge, outputs)
    }

    /// Buckling and strength at node `i` at the current time.
    fn node_limits(&self, i: usize) -> NodeLimits {
        self.mesh
            .node_limits(i, self.node_force(i), |seg| self.torques[seg])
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
            surge_pressure: self.surge_profile().0,
        }
    }
}
