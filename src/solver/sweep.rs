//! The internal time step of the elastic string: the reference sweep (Eqs. 15, 18-20,
//! with or without the torsional field), the fast kernel's sweep on the same state, the
//! top node of the torsional field, and the friction helpers they share with the
//! equilibrium and the output pass.

use super::Simulation;
use crate::friction::{Breakaway, NodeFriction, combined_karnopp, in_contact, karnopp_friction};
use crate::kernel;
use crate::mesh::Mesh;
use crate::rotation::{TopDriveModel, top_drive_step};

impl Simulation {
    /// [`kernel::karnopp_step`] on this simulation's state: the same step as
    /// `sweep::<true, false>`, or turning (`turn`) as `sweep::<true, true>` with the top node.
    pub(super) fn fast_sweep(&mut self, dt: f64, hook: f64, bit_force: f64, turn: Option<Turn>) {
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
    pub(super) fn sweep<const KARNOPP: bool, const ROTATION: bool>(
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
}

/// Sliding friction μ_d N of node `i` (its adjacent half segments, each with its own
/// factor) at velocity `v` [N].
pub(super) fn sliding_friction(sim: &Simulation, i: usize, v: f64) -> f64 {
    node_sliding_friction(sim, i, v, |_| 1.0)
}

/// [`sliding_friction`] with each half segment's share weighted by `weight(seg)` (a
/// signed direction, or a moment arm times one).
pub(super) fn node_sliding_friction(
    sim: &Simulation,
    i: usize,
    v: f64,
    weight: impl Fn(usize) -> f64,
) -> f64 {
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
pub(super) struct Turn {
    /// Speed of the top (kinematic) or speed set point (speed loop) [rad/s].
    pub(super) top: f64,
    /// Torque on bit [N·m].
    pub(super) torque_on_bit: f64,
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
pub(super) fn surface_slide(direction: f64, sliding: f64, v: f64, slip: f64) -> (f64, f64) {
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
pub(super) fn share_above(m: &Mesh, forces: &[f64], i: usize, v: f64) -> f64 {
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
pub(super) fn touches_wall(m: &Mesh, forces: &[f64], i: usize, v: f64, above: f64) -> bool {
    let mass = m.node_mass[i];
    in_contact(above, mass)
        || (i < m.segments() && in_contact(above + m.half_contact(i, forces[i], v), mass))
}

pub(super) fn sliding_state(v: f64) -> NodeFriction {
    if v < 0.0 {
        NodeFriction::SlideUp
    } else {
        NodeFriction::SlideDown
    }
}
