//! Slips and connections (SPEC §11): the string's top held at rest in the slips, and the
//! state carried over to the mesh of a string that lost or gained pipe at its top.
//!
//! How the state is carried over. The material below the connection keeps its nodes
//! (`connection::top_segments_after`, the caller's), each where it is in the hole and at its
//! velocity, with its friction state; only the reference moves: a node whose unstretched
//! depth was `md` is now at `md − change` (`change` > 0 taken off, < 0 added), so its
//! displacement grows by `change`, and the well's geometry, pressures and buoyancy are
//! those of where the node now is. Each kept segment keeps its effective force, the
//! quantity its neighbours' balances depend on: its stretch is recomputed with the pressure
//! term where it now is (the Poisson effect of the 28 m it rose: the positions below the
//! slips move by the pressure term's change times the length over EA, 1.5 mm at the bit
//! per stand of the paper's string in 1.1 sg mud). The string therefore stays in the
//! balance it was in: nothing starts to move at a connection.
//!
//! Taking pipe off: the new top is the material point `change` below the old top,
//! held at rest by the slips; its segment to the first kept node gets the force that
//! keeps that node's acceleration what it was (the lumped node lost part of its mass and
//! weight with the pipe above it). Adding pipe: the new stand hangs at rest in static
//! balance above the old top (which was held at rest), from the new top in the slips.

use super::Simulation;
use crate::error::{Error, Result};
use crate::friction::NodeFriction;
use crate::mesh::Mesh;

impl Simulation {
    /// Whether the slips hold the string.
    pub fn in_slips(&self) -> bool {
        self.state.in_slips
    }

    /// Sets or pulls the slips. Set, the top stays where it is from now on, at rest, and
    /// the string's load at its top is `slips_load` instead of `hook_load`; pulled, the top
    /// follows the hook again from where it stands.
    pub fn set_slips(&mut self, in_slips: bool) {
        if in_slips != self.state.in_slips {
            self.state.in_slips = in_slips;
            if in_slips {
                self.state.hook.velocity = 0.0;
                self.state.hook.acceleration = 0.0;
            }
            self.refresh();
        }
    }

    /// Length of pipe taken off the top since the start [m; negative: added].
    pub fn top_removed(&self) -> f64 {
        self.state.top_removed
    }

    /// Where the pipe `length` m (unstretched) below the string's top is now, in the hook's
    /// frame (the top's `hook_displacement`) [m, + down]: the tool joint a stand below the
    /// top, which a driller stops at the rotary table. Beyond the bit: the bit's.
    pub fn position_below_top(&self, length: f64) -> f64 {
        let (md, u) = (&self.mesh.node_md, &self.state.displacement);
        let n = md.len() - 1;
        let j = md.partition_point(|&m| m <= length).clamp(1, n) - 1;
        let w = ((length - md[j]) / (md[j + 1] - md[j])).clamp(0.0, 1.0);
        let along = md[j] + w * (md[j + 1] - md[j]);
        along + u[j] + w * (u[j + 1] - u[j])
    }

    /// Segment lengths of the top section, top down [m].
    pub fn top_segments(&self) -> &[f64] {
        &self.mesh.seg_length[..self.mesh.top_section_segments]
    }

    /// Moves the state onto `mesh`, the mesh of this string with `change` m of pipe taken
    /// off its top (negative: added), the nodes below kept (module doc). Only in the slips.
    pub fn connect(&mut self, mesh: Mesh, change: f64) -> Result<()> {
        if !self.state.in_slips {
            return Err(Error::param(
                "stands_removed",
                format!("a change of {change} m"),
                "may change only while the string is in the slips (in_slips = true)",
            ));
        }
        let (old, new) = (&self.mesh, &mesh);
        let (n_old, n_new) = (old.segments(), new.segments());
        // New node k is old node k − shift below the connection.
        let shift = n_new as isize - n_old as isize;
        let kept_from = if change >= 0.0 { 1 } else { shift as usize };
        let matches = (kept_from..=n_new).all(|k| {
            let i = (k as isize - shift) as usize;
            i <= n_old && (new.node_md[k] + change - old.node_md[i]).abs() < 1e-6
        });
        if !matches || (change < 0.0 && shift < 1) {
            return Err(Error::param(
                "stands_removed",
                format!("a change of {change} m"),
                "needs a mesh that keeps the nodes below the connection",
            ));
        }
        let s = &self.state;
        let u_old = &s.displacement;
        let old_force = |i: usize| old.segment_force(i, u_old[i], u_old[i + 1]);
        let mut u = vec![0.0; n_new + 1];
        let mut v = vec![0.0; n_new + 1];
        let mut friction = vec![NodeFriction::Free; n_new + 1];
        let mut friction_force = vec![0.0; n_new + 1];
        let mut angle = vec![0.0; n_new + 1];
        let mut rotary_speed = vec![0.0; n_new + 1];
        let mut friction_moment = vec![0.0; n_new + 1];
        let mut initial = vec![0.0; n_new + 1];
        for k in kept_from..=n_new {
            let i = (k as isize - shift) as usize;
            v[k] = s.velocity[i];
            friction[k] = s.node_friction[i];
            friction_force[k] = s.friction_force[i];
            angle[k] = s.angle[i];
            rotary_speed[k] = s.rotary_speed[i];
            friction_moment[k] = s.friction_moment[i];
            initial[k] = self.initial_displacement[i] + change;
        }
        // Effective force of each new segment.
        let mut force = vec![0.0; n_new];
        for (k, f) in force.iter_mut().enumerate().skip(kept_from) {
            *f = old_force((k as isize - shift) as usize);
        }
        if change >= 0.0 {
            // The new top: the material point `change` below the old top, in old segment j.
            let j = (0..n_old)
                .find(|&i| old.node_md[i + 1] >= change)
                .unwrap_or(n_old - 1);
            let w = ((change - old.node_md[j]) / old.seg_length[j]).clamp(0.0, 1.0);
            let lerp = |x: &[f64]| x[j] + w * (x[j + 1] - x[j]);
            u[0] = lerp(u_old) + change;
            initial[0] = lerp(&self.initial_displacement) + change;
            angle[0] = lerp(&s.angle);
            friction[0] = s.node_friction[0];
            // Node 1 keeps its acceleration: m' a = F_1 − F_0 + load' + friction − drag' v.
            let i = (1 - shift) as usize;
            let above = if i > 0 { old_force(i - 1) } else { 0.0 };
            let below = if i < n_old {
                old_force(i)
            } else {
                old.bit_force(s.wob)
            };
            let net = below - above + old.node_load[i] + s.friction_force[i]
                - old.node_drag[i] * s.velocity[i];
            let acceleration = net / old.node_mass[i];
            let below_new = if n_new > 1 {
                force[1]
            } else {
                new.bit_force(s.wob)
            };
            force[0] = below_new + new.node_load[1] + s.friction_force[i]
                - new.node_drag[1] * s.velocity[i]
                - new.node_mass[1] * acceleration;
        } else {
            // The added pipe at rest in static balance, from the old top down to the new top.
            let m = shift as usize;
            for k in (0..m).rev() {
                force[k] = force[k + 1] + new.node_load[k + 1];
            }
            u[m] = u_old[0] + change;
            for k in 0..m {
                friction[k] = s.node_friction[0];
                angle[k] = s.angle[0];
            }
        }
        // Positions from the forces with the pressure terms where the pipe now is: down
        // from the top for pipe taken off, both ways from the old top for pipe added.
        let anchor = if change >= 0.0 { 0 } else { shift as usize };
        for k in anchor..n_new {
            u[k + 1] = u[k] + (force[k] + new.seg_pressure_term[k]) / new.seg_stiffness[k];
        }
        for k in (0..anchor).rev() {
            u[k] = u[k + 1] - (force[k] + new.seg_pressure_term[k]) / new.seg_stiffness[k];
            initial[k] = u[k];
        }
        let s = &mut self.state;
        s.displacement = u;
        s.velocity = v;
        s.node_friction = friction;
        s.friction_force = friction_force;
        s.angle = angle;
        s.rotary_speed = rotary_speed;
        s.friction_moment = friction_moment;
        s.hook.displacement = s.displacement[0];
        s.hook.velocity = 0.0;
        s.hook.acceleration = 0.0;
        s.hole_bottom += change;
        s.top_removed += change;
        self.adopt(mesh, initial);
        self.refresh();
        Ok(())
    }

    /// The unstretched reference of each node's displacement: its displacement at the
    /// start, or when its pipe was made up [m].
    pub fn initial_displacement(&self) -> &[f64] {
        &self.initial_displacement
    }

    /// Puts back the mesh and reference displacements of an earlier time of this
    /// simulation (before or after connections; a stored FMU state), then its `state`.
    pub fn restore_with_mesh(
        &mut self,
        mesh: Mesh,
        initial_displacement: Vec<f64>,
        state: super::State,
    ) -> Result<()> {
        if initial_displacement.len() != mesh.segments() + 1 {
            return Err(Error::param(
                "state",
                format!("{} reference displacements", initial_displacement.len()),
                &format!("must hold {} nodes, as the mesh", mesh.segments() + 1),
            ));
        }
        let previous = (
            self.mesh.clone(),
            self.initial_displacement.clone(),
            self.dt_max,
        );
        self.adopt(mesh, initial_displacement);
        self.set_state(state).inspect_err(|_| {
            let (mesh, initial, dt_max) = previous;
            self.adopt(mesh, initial);
            self.dt_max = dt_max;
            self.refresh();
        })
    }

    /// Takes `mesh` and the reference displacements `initial` with everything that
    /// depends on the mesh (the time step never grows).
    fn adopt(&mut self, mesh: Mesh, initial: Vec<f64>) {
        let n = mesh.segments();
        self.initial_displacement = initial;
        self.dt_max = self.dt_max.min(super::CFL_SAFETY * mesh.cfl_limit);
        self.node_torsional_drag = super::node_torsional_drag(&mesh, &self.rotation);
        self.forces = vec![0.0; n];
        self.torques = vec![0.0; n];
        self.contact_above = vec![0.0; n];
        self.scratch = crate::kernel::Scratch::new(&mesh);
        self.mesh = mesh;
    }
}
