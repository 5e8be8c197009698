//! Discretisation (Fig. 4): nodes from the hook (node 0) to the bit (node n), segments
//! between them. Everything constant in time is computed here, once, as plain arrays:
//! per segment the stiffness, distributed load f, the pressure term of Eq. 5, geometry and
//! weight for the contact force, torsional stiffness and contact radius; per node the
//! lumped mass and polar inertia of Eq. 20 and its load share. The fluid terms (pressures, f, the bit's hydraulics) depend on the pump rate and are
//! recomputed by [`Mesh::set_pump_rate`] when it changes, outside the time loop.
//!
//! Force balance with circulation (SPEC §2). F is the *effective* force of the pipe and
//! the mud inside it, F = F_a − P_i A_i + P_o A_o (Eq. 2). The inner wall shear π D_i τ_wi
//! is internal to that body: it cancels exactly against the inner mud's frictional
//! pressure gradient (A_i G_i = π D_i τ_wi in steady flow). The annular flow acts twice:
//! by its shear on the outer wall and by its frictional pressure gradient G_o on the
//! displaced area, so the distributed load is f = q_e g cos φ − π D_o τ_wo − A_o G_o.
//! At the bit the effective force is −WOB minus the jet reaction ρ q (v_n − v_i) of the
//! nozzles (a momentum balance of the mud in the bit); the bit's pressure drop raises the
//! inner pressure, so it reaches the hook through Eq. 2 as the pump-open force. A free
//! body of the steel alone (weight, pressure on its bottom face, shear of both flows, the
//! bit's pressure and jet) gives the same real force (`tests/hydraulics.rs`). Changes of
//! the mud's momentum flux at ID changes (ρ q Δv, a few hundred N) and local losses there
//! are neglected.
//!
//! Each pipe section is cut into equal segments no longer than the requested Δs, so a
//! section change always falls on a node (the lumped-mass node of Eq. 20; used at every
//! node, it also covers uniform strings).
//!
//! Each segment's geometry comes from the well between its two end nodes: it turns by the
//! angle the well turns through along it (∫ |κ| ds) and its curvature vector lies along the
//! chord of its end tangents: on one minimum-curvature arc that is the arc's curvature at
//! the segment's middle; a segment straddling a station (the kick-off, the end of a build)
//! turns by the part of the bend it holds, so the mesh turns the survey's exact angle at
//! any Δs and the loads move smoothly (O(Δs²)) as the nodes shift against the stations.
//! Sampling the curvature at the midpoint instead made such a segment turn by all or none
//! of Δs/R, a hook-load step of about μ T Δs/R (issue 21). The inclination and tangent stay
//! the middle's: φ(s) is continuous, so they are a second-order quadrature that moves
//! smoothly with the nodes, and the weight-only normal force, which sees no curvature, is
//! untouched by the rule.
//!
//! Buoyancy (SPEC §9): the weight per length in mud is m g (1 − ρ_mud / ρ_steel), the
//! displaced volume being the mass over the steel density, tool joints included, as T&D
//! programs do. The pipe body's areas A_i, A_o still carry the pressures (Eqs. 2, 5).
//! Friction factors (cased above the shoe, open hole below) are per segment.

use crate::drillstring::{DrillString, Section};
use crate::error::{Error, Result, require_positive};
use crate::fluid::Fluid;
use crate::friction::{FrictionConfig, NormalForce};
use crate::integrity::{NodeLimits, SegmentLimits, node_limits};
use crate::limits::MAX_SEGMENTS;
use crate::surge::{Surge, SurgeSegment, annulus_flow_constants};
use crate::well::Well;
use model_kit::units::GRAVITY_M_S2;
use nalgebra::Vector3;

/// Per-segment and per-node constants of a discretised string in its well.
#[derive(Debug, Clone)]
pub struct Mesh {
    /// Measured depth of each node [m].
    pub node_md: Vec<f64>,
    /// Lumped node mass (Eq. 20) [kg].
    pub node_mass: Vec<f64>,
    /// Node share of the distributed load f, (f_{i−1}Δs_{i−1} + f_iΔs_i)/2 [N].
    pub node_load: Vec<f64>,
    /// Mud drag of the node, (coefficient + Couette drag) × (Δs_{i−1} + Δs_i)/2 [N·s/m].
    pub node_drag: Vec<f64>,
    /// Couette mud drag on the turning node, per-length coefficient × (Δs_{i−1} + Δs_i)/2
    /// [N·m·s/rad] ([`Fluid::couette_damping`]).
    pub node_mud_torsional_drag: Vec<f64>,
    /// Inner pressure at each node [Pa].
    pub inner_pressure: Vec<f64>,
    /// Annular pressure at each node [Pa].
    pub annular_pressure: Vec<f64>,
    /// Segment length Δs [m].
    pub seg_length: Vec<f64>,
    /// Axial stiffness EA/Δs [N/m].
    pub seg_stiffness: Vec<f64>,
    /// Pressure term of Eq. 5, (1 − 2ν)(P_i A_i − P_o A_o) at the segment middle [N].
    pub seg_pressure_term: Vec<f64>,
    /// Distributed load f = q_e g cos φ − π D_o τ_wo − A_o G_o [N/m] (Eq. 14, SPEC §2).
    pub seg_load: Vec<f64>,
    /// Curvature k = |κ| the contact force sees [1/m]: the angle the well turns through
    /// along the segment over its length (0 with a weight-only normal force).
    pub seg_curvature: Vec<f64>,
    /// q_e g κ_z: buoyed weight per length times the vertical component of the curvature
    /// vector κ = dt/ds [N/m²] (q_e g k n_z in the paper's Frenet terms; 0 with a
    /// weight-only normal force); κ of length k along the chord of the end tangents.
    pub seg_weight_curvature: Vec<f64>,
    /// (q_e g)² (1 − t_z²) = (q_e g sin φ)²: the squared weight component normal to the
    /// pipe [N²/m²]: (q_e g)² (n_z² + b_z²) in the paper's terms.
    pub seg_weight_normal_sq: Vec<f64>,
    /// Steel mass per length ρ_s A_s [kg/m] (centripetal term of Eq. 4).
    pub seg_linear_mass: Vec<f64>,
    /// Inclination at the segment middle [rad].
    pub seg_inclination: Vec<f64>,
    /// Maximum sticking friction factor μ_s of the segment's stretch of hole [1].
    pub seg_mu_static: Vec<f64>,
    /// Sliding friction factor μ_d of the segment's stretch of hole [1].
    pub seg_mu_dynamic: Vec<f64>,
    /// Critical buckling loads and the pipe body's stress constants per segment.
    pub seg_limits: Vec<SegmentLimits>,
    /// Minimum yield strength of the pipe grade [Pa].
    pub yield_strength: f64,
    /// Inner area A_i of the top segment [m²] (real force at the hook).
    pub top_inner_area: f64,
    /// Outer area A_o of the top segment [m²].
    pub top_outer_area: f64,
    /// Smallest Δs / c over the segments: the CFL limit of the explicit scheme [s]
    /// (axial waves; torsional ones, slower in steel, are included).
    pub cfl_limit: f64,
    /// Torsional stiffness G J / Δs of each segment [N·m/rad] (SPEC §6).
    pub seg_torsional_stiffness: Vec<f64>,
    /// Contact radius r_c of each segment [m].
    pub seg_contact_radius: Vec<f64>,
    /// Lumped polar inertia of each node, (ρJΔs)_{i−1}/2 + (ρJΔs)_i/2 (Eq. 20 for
    /// rotation) [kg·m²].
    pub node_inertia: Vec<f64>,
    /// 1 / polar inertia of each node [1/(kg·m²)] (the sweep multiplies by it).
    pub node_inverse_inertia: Vec<f64>,
    /// r_c² / polar inertia of each node [1/kg]: turns a tangential force at the contact
    /// into the change of its slip speed r_c ω.
    pub node_tangential_mobility: Vec<f64>,
    /// 1 / r_c of each node [1/m].
    pub node_inverse_contact_radius: Vec<f64>,
    /// Contact radius r_c of each node [m]: the larger of its segments' (where a collar
    /// meets pipe, the collar touches the wall).
    pub node_contact_radius: Vec<f64>,
    /// Karnopp band of each node while the string turns [m/s]
    /// ([`FrictionConfig::turning_band`] of its contact radius).
    pub node_turning_band: Vec<f64>,
    /// Pressures and bit forces of the circulation at the current pump rate.
    pub hydraulics: Hydraulics,
    /// Segments of the top section (the first ones): the pipe a connection adds or takes
    /// away.
    pub top_section_segments: usize,
    /// Surge and swab of the moving pipe (SPEC §11).
    pub surge: Surge,
    /// The mud and its circulation the fluid terms were computed for.
    fluid: Fluid,
    /// Pipe OD, ID and Poisson ratio per segment (for the fluid terms).
    seg_pipe: Vec<(f64, f64, f64)>,
    /// Buoyed weight per length q_e g [N/m].
    seg_buoyed_weight: Vec<f64>,
}

/// The circulation's pressures and the forces the bit's hydraulics put on the string.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Hydraulics {
    /// Pump rate [m³/s].
    pub pump_rate: f64,
    /// Gauge pressure inside the pipe at the top of the string [Pa] (surface lines, hose
    /// and top drive not included).
    pub standpipe_pressure: f64,
    /// Gauge pressure in the annulus at the bit [Pa].
    pub bottom_hole_pressure: f64,
    /// Pressure drop across the bit nozzles [Pa].
    pub bit_pressure_drop: f64,
    /// Jet reaction ρ q (v_n − v_i) of the nozzles on the bit [N, + up].
    pub jet_reaction: f64,
    /// Net downward force of the bit's hydraulics on the string, ΔP_bit A_i − ρ q (v_n − v_i)
    /// [N]: off bottom, the hook load rises by it.
    pub pump_open_force: f64,
}

/// Contact force per length between string and wellbore (Eq. 4 with the SPEC §2 fix) [N/m].
///
/// Eq. 4 is the length of the normal force vector F κ + q_e g (ẑ − t_z t) − ρ_s A_s v² κ
/// (κ = dt/ds the curvature vector, ẑ down); with a = F − ρ_s A_s v² and κ ⟂ t its square
/// is a² k² + 2 a q_e g κ_z + (q_e g)² (1 − t_z²). That is the paper's
/// (F k + q_e g n_z − ρ_s A_s v² k)² + (q_e g b_z)² written without the Frenet normal, so
/// it stays well defined and continuous as the curvature goes to zero (issue 13): in
/// straight hole it is the weight component normal to the pipe, q_e g sin φ.
#[inline(always)]
pub fn contact_force(
    force: f64,
    curvature: f64,
    weight_curvature: f64,
    weight_normal_sq: f64,
    linear_mass: f64,
    velocity: f64,
) -> f64 {
    let a = force - linear_mass * velocity * velocity;
    let ak = a * curvature;
    // ≥ 0 in exact arithmetic (|κ_z| ≤ k sin φ); clamp the rounding.
    (ak * ak + 2.0 * a * weight_curvature + weight_normal_sq)
        .max(0.0)
        .sqrt()
}

/// True vertical depth of `well` at measured depth `md` [m]: ∫ cos φ ds by the midpoint
/// rule in steps of at most 1 m.
fn vertical_depth(well: &Well, md: f64) -> f64 {
    let steps = md.ceil().max(1.0);
    let ds = md / steps;
    (0..steps as usize)
        .map(|k| well.frame_at((k as f64 + 0.5) * ds).inclination.cos() * ds)
        .sum()
}

/// A segment's geometry: its turning from the well between its end nodes, not the
/// curvature at one point of it, so that a segment straddling a survey station (the
/// kick-off, the end of a build) turns by the well's angle over it and the mesh turns the
/// survey's total angle at any Δs (issue 21); its tangent, which the weight terms need to
/// second order only (φ(s) is continuous), at its middle.
struct SegmentGeometry {
    /// Unit tangent at the segment's middle.
    tangent: Vector3<f64>,
    /// Inclination at the segment's middle [rad].
    inclination: f64,
    /// Mean curvature k: the well's turning between the end nodes over the length [1/m].
    curvature: f64,
    /// Vertical component of the curvature vector of length k along t₂ − t₁, the chord of
    /// the end tangents (the curvature vector at the middle of a segment on one arc) [1/m].
    curvature_z: f64,
}

impl SegmentGeometry {
    /// The geometry of the segment of `well` from measured depth `top` to `bottom` [m].
    fn new(well: &Well, top: f64, bottom: f64) -> Self {
        let middle = well.frame_at(0.5 * (top + bottom));
        let chord = well.frame_at(bottom).tangent - well.frame_at(top).tangent;
        let chord_length = chord.norm();
        let curvature = well.turning_between(top, bottom) / (bottom - top);
        SegmentGeometry {
            tangent: middle.tangent,
            inclination: middle.inclination,
            curvature,
            curvature_z: if chord_length > 0.0 {
                curvature * chord.z / chord_length
            } else {
                0.0
            },
        }
    }
}

impl Mesh {
    /// Cuts `string` in `well` into segments of at most `segment_length`, in `fluid`, with
    /// the friction factors of `friction` along the hole; refuses more than
    /// [`MAX_SEGMENTS`] segments before allocating any.
    pub fn new(
        well: &Well,
        string: &DrillString,
        fluid: &Fluid,
        friction: &FrictionConfig,
        segment_length: f64,
    ) -> Result<Self> {
        Self::with_top_segments(well, string, fluid, friction, segment_length, None)
    }

    /// [`Self::new`] with the top section cut into the segments `top` (lengths top down,
    /// summing to that section's length) instead of equal ones: the mesh of a string whose
    /// top changed at a connection, the nodes below kept (the `connection` module).
    pub fn with_top_segments(
        well: &Well,
        string: &DrillString,
        fluid: &Fluid,
        friction: &FrictionConfig,
        segment_length: f64,
        top: Option<&[f64]>,
    ) -> Result<Self> {
        require_positive("segment_length", segment_length)?;
        fluid.validate()?;
        let rho_mud = fluid.effective_density();
        // Segments per section (top down), counted in f64 and bounded before allocating.
        let length = |s: &Section| s.length.expect("resolved by DrillString::new");
        let counts: Vec<f64> = string
            .sections()
            .iter()
            .rev()
            .map(|s| (length(s) / segment_length - 1e-9).ceil().max(1.0))
            .collect();
        let total: f64 = counts.iter().sum();
        if total > MAX_SEGMENTS as f64 {
            let string_length: f64 = string.sections().iter().map(length).sum();
            return Err(Error::param(
                "segment_length",
                segment_length,
                &format!(
                    "cuts the {string_length} m string into {} segments, more than the {MAX_SEGMENTS} allowed",
                    crate::error::number(total)
                ),
            ));
        }
        let top_count = counts[0] as usize;
        // Top down: (section, segment length) per segment.
        let mut segs = Vec::with_capacity(total as usize);
        for (k, (section, count)) in string.sections().iter().rev().zip(counts).enumerate() {
            match top {
                Some(top) if k == 0 => {
                    let sum: f64 = top.iter().sum();
                    let bad = top.iter().any(|d| !(d.is_finite() && *d > 0.0));
                    if bad || (sum - length(section)).abs() > 1e-6 * length(section).max(1.0) {
                        return Err(Error::param(
                            "top segments",
                            format!("{} segments summing to {sum} m", top.len()),
                            &format!(
                                "must be positive and sum to the top section's {} m",
                                length(section)
                            ),
                        ));
                    }
                    segs.extend(top.iter().map(|&d| (section, d)));
                }
                _ => {
                    let count = count as usize;
                    segs.extend(std::iter::repeat_n(
                        (section, length(section) / count as f64),
                        count,
                    ));
                }
            }
        }
        if segs.len() > MAX_SEGMENTS {
            return Err(Error::param(
                "top segments",
                segs.len() as f64,
                &format!("more than the {MAX_SEGMENTS} segments allowed"),
            ));
        }
        let top_section_segments = match top {
            Some(top) => top.len(),
            None => top_count,
        };
        let n_seg = segs.len();
        let mut node_md = vec![0.0; n_seg + 1];
        for (i, (_, ds)) in segs.iter().enumerate() {
            node_md[i + 1] = node_md[i] + ds;
        }
        let mut mesh = Mesh {
            node_md,
            node_mass: vec![0.0; n_seg + 1],
            node_load: vec![0.0; n_seg + 1],
            node_drag: vec![0.0; n_seg + 1],
            node_mud_torsional_drag: vec![0.0; n_seg + 1],
            inner_pressure: vec![0.0; n_seg + 1],
            annular_pressure: vec![0.0; n_seg + 1],
            seg_length: Vec::with_capacity(n_seg),
            seg_stiffness: Vec::with_capacity(n_seg),
            seg_pressure_term: Vec::with_capacity(n_seg),
            seg_load: Vec::with_capacity(n_seg),
            seg_curvature: Vec::with_capacity(n_seg),
            seg_weight_curvature: Vec::with_capacity(n_seg),
            seg_weight_normal_sq: Vec::with_capacity(n_seg),
            seg_linear_mass: Vec::with_capacity(n_seg),
            seg_inclination: Vec::with_capacity(n_seg),
            seg_mu_static: Vec::with_capacity(n_seg),
            seg_mu_dynamic: Vec::with_capacity(n_seg),
            seg_limits: Vec::with_capacity(n_seg),
            yield_strength: string.yield_strength(),
            top_inner_area: 0.0,
            top_outer_area: 0.0,
            cfl_limit: f64::INFINITY,
            seg_torsional_stiffness: Vec::with_capacity(n_seg),
            seg_contact_radius: Vec::with_capacity(n_seg),
            node_inertia: vec![0.0; n_seg + 1],
            node_contact_radius: vec![0.0; n_seg + 1],
            node_inverse_inertia: Vec::new(),
            node_tangential_mobility: Vec::new(),
            node_inverse_contact_radius: Vec::new(),
            node_turning_band: Vec::new(),
            hydraulics: Hydraulics::default(),
            top_section_segments,
            surge: Surge::default(),
            fluid: fluid.clone(),
            seg_pipe: Vec::with_capacity(n_seg),
            seg_buoyed_weight: Vec::with_capacity(n_seg),
        };
        let geometry: Vec<_> = (0..n_seg)
            .map(|i| SegmentGeometry::new(well, mesh.node_md[i], mesh.node_md[i + 1]))
            .collect();
        for (i, ((section, ds), geometry)) in segs.iter().zip(&geometry).enumerate() {
            let steel = section.steel_area();
            // Eq. 3 with the SPEC fixes: a mass per length (times g in the force balance),
            // the displaced volume from the mass and the steel density (§9).
            let displaced = section.displaced_area(string.steel_density());
            let buoyed_weight = (section.linear_mass - rho_mud * displaced) * GRAVITY_M_S2;
            let ea = section.young_modulus * steel;
            mesh.seg_length.push(*ds);
            mesh.seg_stiffness.push(ea / ds);
            let t = geometry.tangent;
            // Weight-only normal force (Aarsnes & Shor): the contact force sees no curvature.
            let seen = match friction.normal_force {
                NormalForce::SoftString => 1.0,
                NormalForce::WeightOnly => 0.0,
            };
            mesh.seg_curvature.push(seen * geometry.curvature);
            mesh.seg_weight_curvature
                .push(seen * buoyed_weight * geometry.curvature_z);
            mesh.seg_weight_normal_sq
                .push(buoyed_weight * buoyed_weight * (t.x * t.x + t.y * t.y));
            mesh.seg_linear_mass.push(section.linear_mass);
            mesh.seg_inclination.push(geometry.inclination);
            mesh.seg_pipe
                .push((section.od, section.id, section.poisson_ratio));
            mesh.seg_buoyed_weight.push(buoyed_weight);
            let mu = friction.factors_between(mesh.node_md[i], mesh.node_md[i + 1]);
            mesh.seg_mu_static.push(mu.stick);
            mesh.seg_mu_dynamic.push(mu.slide);
            let (k, kz, normal_sq) = (
                geometry.curvature,
                buoyed_weight * geometry.curvature_z,
                buoyed_weight * buoyed_weight * (t.x * t.x + t.y * t.y),
            );
            mesh.seg_limits.push(SegmentLimits::new(
                section,
                fluid.hole_diameter,
                k,
                buoyed_weight,
                |force| contact_force(force, k, kz, normal_sq, section.linear_mass, 0.0),
            ));
            let wave_speed = (section.young_modulus * steel / section.linear_mass).sqrt();
            mesh.cfl_limit = mesh.cfl_limit.min(ds / wave_speed);
            let (couette_axial, couette_torsional) = fluid.couette_damping(section.od);
            for node in [i, i + 1] {
                mesh.node_mass[node] += 0.5 * section.linear_mass * ds;
                mesh.node_drag[node] += 0.5 * (fluid.effective_drag() + couette_axial) * ds;
                mesh.node_mud_torsional_drag[node] += 0.5 * couette_torsional * ds;
            }
            let gj = section.shear_modulus() * section.torsional_polar_moment();
            mesh.seg_torsional_stiffness.push(gj / ds);
            mesh.seg_contact_radius.push(section.contact_radius());
            let torsional_speed = (gj / section.polar_inertia_per_length()).sqrt();
            mesh.cfl_limit = mesh.cfl_limit.min(ds / torsional_speed);
            for node in [i, i + 1] {
                mesh.node_inertia[node] += 0.5 * section.polar_inertia_per_length() * ds;
                mesh.node_contact_radius[node] =
                    mesh.node_contact_radius[node].max(section.contact_radius());
            }
            if i == 0 {
                mesh.top_inner_area = std::f64::consts::FRAC_PI_4 * section.id * section.id;
                mesh.top_outer_area = std::f64::consts::FRAC_PI_4 * section.od * section.od;
            }
        }
        mesh.node_inverse_inertia = mesh.node_inertia.iter().map(|i| 1.0 / i).collect();
        mesh.node_tangential_mobility = (mesh.node_contact_radius.iter())
            .zip(&mesh.node_inertia)
            .map(|(r, i)| r * r / i)
            .collect();
        mesh.node_inverse_contact_radius =
            mesh.node_contact_radius.iter().map(|r| 1.0 / r).collect();
        mesh.node_turning_band = (mesh.node_contact_radius.iter())
            .map(|&r| friction.turning_band(r))
            .collect();
        mesh.seg_pressure_term = vec![0.0; n_seg];
        mesh.seg_load = vec![0.0; n_seg];
        mesh.apply_fluid();
        let (rh, hole_area) = (
            0.5 * fluid.hole_diameter,
            std::f64::consts::FRAC_PI_4 * fluid.hole_diameter.powi(2),
        );
        let surge_segments = (mesh.seg_pipe.iter().zip(&mesh.seg_length))
            .map(|(&(od, id, _), &length)| {
                let outer_area = std::f64::consts::FRAC_PI_4 * od * od;
                SurgeSegment {
                    length,
                    outer_area,
                    bore_area: std::f64::consts::FRAC_PI_4 * id * id,
                    bore_diameter: id,
                    annulus_area: hole_area - outer_area,
                    annulus_diameter: fluid.hole_diameter - od,
                    clinging: annulus_flow_constants(0.5 * od, rh).1,
                }
            })
            .collect();
        let shoe = (friction.shoe_depth > 0.0).then(|| {
            let md = friction.shoe_depth.min(well.total_depth());
            (friction.shoe_depth, vertical_depth(well, md))
        });
        mesh.surge = Surge::new(surge_segments, &mesh.seg_inclination, fluid, shoe)?;
        Ok(mesh)
    }

    /// The mud and its circulation the fluid terms are computed for.
    pub fn fluid(&self) -> &Fluid {
        &self.fluid
    }

    /// Recomputes the fluid terms for pump rate `pump_rate` [m³/s]: pressures, the
    /// distributed load f and its node shares, the pressure term of Eq. 5 and the bit's
    /// hydraulics. The flow is taken as steady at the new rate at once (incompressible
    /// mud, no pressure waves or flow start-up): call it as the rate changes.
    pub fn set_pump_rate(&mut self, pump_rate: f64) -> Result<()> {
        crate::error::require_non_negative("pump_rate", pump_rate)?;
        if pump_rate != self.fluid.pump_rate {
            self.fluid.pump_rate = pump_rate;
            self.apply_fluid();
        }
        Ok(())
    }

    /// Fluid terms at the fluid's pump rate (see the module comment for the balance).
    fn apply_fluid(&mut self) {
        use std::f64::consts::{FRAC_PI_4, PI};
        let fluid = &self.fluid;
        let n = self.segments();
        let rho_mud = fluid.effective_density();
        // Per segment: (hydrostatic gradient, inner friction gradient, annular flow).
        let flows: Vec<_> = (0..n)
            .map(|i| {
                let (od, id, _) = self.seg_pipe[i];
                (
                    rho_mud * GRAVITY_M_S2 * self.seg_inclination[i].cos(),
                    fluid.pipe_flow(id).pressure_gradient,
                    fluid.annular_flow(od),
                )
            })
            .collect();
        // Annulus top down from the back pressure (Eq. 22), inside bottom up from the
        // annular pressure at the bit plus the bit's pressure drop (Eq. 21).
        self.annular_pressure[0] = if fluid.enabled {
            fluid.annulus_back_pressure
        } else {
            0.0
        };
        for (i, (hydrostatic, _, annulus)) in flows.iter().enumerate() {
            self.annular_pressure[i + 1] = self.annular_pressure[i]
                + self.seg_length[i] * (hydrostatic + annulus.pressure_gradient);
        }
        let bit = fluid.bit_flow();
        self.inner_pressure[n] = self.annular_pressure[n] + bit.pressure_drop;
        for (i, (hydrostatic, inner, _)) in flows.iter().enumerate().rev() {
            self.inner_pressure[i] =
                self.inner_pressure[i + 1] - self.seg_length[i] * (hydrostatic - inner);
        }
        self.node_load.iter_mut().for_each(|l| *l = 0.0);
        for (i, (_, _, annulus)) in flows.iter().enumerate() {
            let (od, id, poisson) = self.seg_pipe[i];
            let (area_in, area_out) = (FRAC_PI_4 * id * id, FRAC_PI_4 * od * od);
            let load = self.seg_buoyed_weight[i] * self.seg_inclination[i].cos()
                - PI * od * annulus.wall_shear
                - area_out * annulus.pressure_gradient;
            let p_in = 0.5 * (self.inner_pressure[i] + self.inner_pressure[i + 1]);
            let p_out = 0.5 * (self.annular_pressure[i] + self.annular_pressure[i + 1]);
            self.seg_pressure_term[i] = (1.0 - 2.0 * poisson) * (p_in * area_in - p_out * area_out);
            self.seg_load[i] = load;
            self.node_load[i] += 0.5 * load * self.seg_length[i];
            self.node_load[i + 1] += 0.5 * load * self.seg_length[i];
        }
        let bit_bore = FRAC_PI_4 * self.seg_pipe[n - 1].1.powi(2);
        let jet_reaction = if bit.jet_velocity > 0.0 {
            rho_mud * fluid.pump_rate * (bit.jet_velocity - fluid.pump_rate / bit_bore)
        } else {
            0.0
        };
        self.hydraulics = Hydraulics {
            pump_rate: fluid.pump_rate,
            standpipe_pressure: self.inner_pressure[0],
            bottom_hole_pressure: self.annular_pressure[n],
            bit_pressure_drop: bit.pressure_drop,
            jet_reaction,
            pump_open_force: bit.pressure_drop * bit_bore - jet_reaction,
        };
    }

    /// Effective force at the bit for weight on bit `wob` (Eq. 19 with the nozzles' jet
    /// reaction) [N].
    pub fn bit_force(&self, wob: f64) -> f64 {
        -wob - self.hydraulics.jet_reaction
    }

    /// Number of segments (the bit is node `segments()`).
    pub fn segments(&self) -> usize {
        self.seg_length.len()
    }

    /// Buckling and strength at node `i` ([`node_limits`] of the segments either side of
    /// it) with effective force `force` [N]; `torque(seg)` is the torque carried by segment
    /// `seg` [N·m].
    pub fn node_limits(&self, i: usize, force: f64, torque: impl Fn(usize) -> f64) -> NodeLimits {
        let adjacent = [i.checked_sub(1), (i < self.segments()).then_some(i)]
            .map(|seg| seg.map(|seg| (&self.seg_limits[seg], torque(seg))));
        node_limits(
            adjacent,
            force,
            (self.inner_pressure[i], self.annular_pressure[i]),
            self.yield_strength,
        )
    }

    /// Contact force per length on segment `i` for effective force `force` and velocity `v`.
    #[inline(always)]
    pub fn segment_contact(&self, i: usize, force: f64, v: f64) -> f64 {
        contact_force(
            force,
            self.seg_curvature[i],
            self.seg_weight_curvature[i],
            self.seg_weight_normal_sq[i],
            self.seg_linear_mass[i],
            v,
        )
    }

    /// Half the contact force of segment `i` at effective force `force` and velocity `v`:
    /// its share on either of its nodes [N].
    #[inline(always)]
    pub fn half_contact(&self, i: usize, force: f64, v: f64) -> f64 {
        self.segment_contact(i, force, v) * 0.5 * self.seg_length[i]
    }

    /// [`Self::half_contact`] of every segment `i` < `out.len()` at `forces[i]` and
    /// `velocity[i]`, into `out[i]` (one pass that vectorises).
    pub fn half_contacts(&self, forces: &[f64], velocity: &[f64], out: &mut [f64]) {
        let n = out.len();
        let inputs = forces[..n].iter().zip(&velocity[..n]);
        let curvature = self.seg_curvature[..n]
            .iter()
            .zip(&self.seg_weight_curvature[..n]);
        let weight = self.seg_weight_normal_sq[..n]
            .iter()
            .zip(&self.seg_linear_mass[..n]);
        let segments = (out.iter_mut().zip(inputs))
            .zip(curvature.zip(weight))
            .zip(&self.seg_length[..n]);
        for (((out, (&f, &v)), ((&k, &wk), (&wn, &q))), &length) in segments {
            *out = contact_force(f, k, wk, wn, q, v) * 0.5 * length;
        }
    }

    /// Effective force of segment `i` from the node displacements (Eq. 5 solved for F).
    #[inline(always)]
    pub fn segment_force(&self, i: usize, u_top: f64, u_bottom: f64) -> f64 {
        self.seg_stiffness[i] * (u_bottom - u_top) - self.seg_pressure_term[i]
    }

    /// Real axial force at the hook from the effective one (Eq. 2: F_a = F + P_i A_i − P_o A_o).
    pub fn real_top_force(&self, effective: f64) -> f64 {
        effective + self.inner_pressure[0] * self.top_inner_area
            - self.annular_pressure[0] * self.top_outer_area
    }
}
