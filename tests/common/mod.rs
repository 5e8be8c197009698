//! Helpers shared by the integration tests: model configurations, driving a simulation,
//! the independent results several tests compare with, and scratch folders.
// Every test crate compiles its own copy of this module and uses a part of it.
#![allow(dead_code, clippy::field_reassign_with_default)]

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use dynamic_torque_drag::drillstring::Section;
use dynamic_torque_drag::models::{StaticMode, static_hook_load};
use dynamic_torque_drag::well::WellConfig;
use dynamic_torque_drag::{FrictionModel, InitialFriction, ModelConfig, Simulation, StepInput};
use model_kit::units::GRAVITY_M_S2;

/// The paper's string in a vertical hole `length` [m] deep, otherwise the defaults.
pub fn vertical(length: f64) -> ModelConfig {
    let mut c = ModelConfig::default();
    c.well = WellConfig {
        kop_depth: length,
        final_inclination: 0.0,
        total_depth: length,
        ..WellConfig::default()
    };
    c
}

/// `c` without wall friction, nothing mobilised at rest.
pub fn frictionless(mut c: ModelConfig) -> ModelConfig {
    c.friction.mu_static = 0.0;
    c.friction.mu_dynamic = 0.0;
    c.friction.initial = InitialFriction::None;
    c
}

/// The simulation of `c` (files relative to the working folder) with the bit force `wob`.
pub fn build(c: &ModelConfig, wob: f64) -> Simulation {
    c.build(Path::new("."), wob).expect("valid model")
}

/// Hook load at rest of each [`STATIC_MODES`] in the static soft string of `c` with the bit
/// force `wob`.
pub fn static_loads(c: &ModelConfig, wob: f64) -> [f64; 3] {
    let mesh = c.mesh(Path::new(".")).expect("valid model");
    STATIC_MODES.map(|mode| static_hook_load(&mesh, mode, wob))
}

/// The static soft string's modes: pick-up, slack-off, rotating.
pub const STATIC_MODES: [StaticMode; 3] = [
    StaticMode::PickUp,
    StaticMode::SlackOff,
    StaticMode::Rotating,
];

/// Runs `sim` for `duration` in steps `h` with the hook at `hook(t)` (linear within a step,
/// velocity given), the top drive still and the WOB held at `wob`, calling `sample` after
/// every step.
pub fn run(
    sim: &mut Simulation,
    duration: f64,
    h: f64,
    wob: f64,
    hook: impl Fn(f64) -> f64,
    sample: impl FnMut(&Simulation),
) {
    drive(sim, duration, h, wob, hook, |_| 0.0, sample);
}

/// Runs `sim` for `duration` in steps `h` with the hook at `hook(t)` and the top drive at
/// `speed(t)` (both linear within a step, rates given), calling `sample` after every step.
pub fn run_turning(
    sim: &mut Simulation,
    duration: f64,
    h: f64,
    hook: impl Fn(f64) -> f64,
    speed: impl Fn(f64) -> f64,
    sample: impl FnMut(&Simulation),
) {
    drive(sim, duration, h, 0.0, hook, speed, sample);
}

fn drive(
    sim: &mut Simulation,
    duration: f64,
    h: f64,
    wob: f64,
    hook: impl Fn(f64) -> f64,
    speed: impl Fn(f64) -> f64,
    mut sample: impl FnMut(&Simulation),
) {
    let start = sim.outputs().time;
    let steps = (duration / h).round() as usize;
    for k in 0..steps {
        let t = start + k as f64 * h;
        let (u0, u1) = (hook(t), hook(t + h));
        let (w0, w1) = (speed(t), speed(t + h));
        let input = StepInput {
            hook_displacement: u0,
            hook_velocity: Some((u1 - u0) / h),
            wob,
            top_drive_speed: w0,
            top_drive_acceleration: Some((w1 - w0) / h),
            ..Default::default()
        };
        sim.advance(h, &input).expect("step");
        sample(sim);
    }
}

/// Smooth start: the hook displacement whose velocity rises as a half-cosine to `v` over `ramp` seconds.
pub fn smooth_motion(v: f64, ramp: f64) -> impl Fn(f64) -> f64 {
    move |t: f64| {
        if t < ramp {
            v * (t / 2.0 - ramp / (2.0 * PI) * (PI * t / ramp).sin())
        } else {
            v * (ramp / 2.0 + (t - ramp))
        }
    }
}

/// Buoyed weight per length q g of a section in the model's mud [N/m] (SPEC §9: the
/// displaced volume is the mass over the steel density).
pub fn buoyed_weight(c: &ModelConfig, s: &Section) -> f64 {
    let rho = if c.fluid.enabled {
        c.fluid.mud_density
    } else {
        0.0
    };
    s.linear_mass * (1.0 - rho / c.string.steel_density) * GRAVITY_M_S2
}

/// Axial wave speed c = sqrt(EA/ρA) of a section [m/s].
pub fn wave_speed(s: &Section) -> f64 {
    (s.young_modulus * s.steel_area() / s.linear_mass).sqrt()
}

/// The period of an oscillation about zero, from its upward zero crossings after `from`
/// seconds, each interpolated linearly within the sampling step `h`.
pub struct Period {
    from: f64,
    h: f64,
    previous: f64,
    crossings: Vec<f64>,
}

impl Period {
    /// No samples yet; crossings count after `from` [s], samples every `h` [s].
    pub fn new(from: f64, h: f64) -> Self {
        Period {
            from,
            h,
            previous: 0.0,
            crossings: Vec::new(),
        }
    }

    /// Takes the signal `x` at `time`.
    pub fn sample(&mut self, time: f64, x: f64) {
        if time > self.from && self.previous < 0.0 && x >= 0.0 {
            self.crossings.push(time - self.h * x / (x - self.previous));
        }
        self.previous = x;
    }

    /// The mean period over the crossings seen, at least five of them [s].
    pub fn measured(&self) -> f64 {
        let c = &self.crossings;
        assert!(c.len() >= 5, "only {} crossings", c.len());
        (c[c.len() - 1] - c[0]) / (c.len() - 1) as f64
    }
}

/// The mean of a signal over the samples taken after a time.
pub struct Mean {
    from: f64,
    sum: f64,
    count: usize,
}

impl Mean {
    /// No samples yet; samples count after `from` [s].
    pub fn after(from: f64) -> Self {
        Mean {
            from,
            sum: 0.0,
            count: 0,
        }
    }

    /// Takes the signal `x` at `time`.
    pub fn sample(&mut self, time: f64, x: f64) {
        if time > self.from {
            self.sum += x;
            self.count += 1;
        }
    }

    /// The mean of the samples taken after the time.
    pub fn value(&self) -> f64 {
        self.sum / self.count as f64
    }
}

/// The folder `dtd-<name>-<process id>` in the system's temporary folder, created if missing.
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("dtd-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The number that follows the first `prefix` in `text` (up to the next space), as
/// messages print it.
pub fn number_after(text: &str, prefix: &str) -> f64 {
    let rest = &text[text
        .find(prefix)
        .unwrap_or_else(|| panic!("no {prefix:?} in {text}"))
        + prefix.len()..];
    rest.split(' ')
        .next()
        .and_then(|x| x.parse().ok())
        .unwrap_or_else(|| panic!("no number after {prefix:?} in {text}"))
}

/// The Volve field data: the copy checked in at `data/volve`, or `$DTD_FIELD_DATA`.
pub fn volve() -> PathBuf {
    if let Some(dir) = std::env::var_os("DTD_FIELD_DATA") {
        return PathBuf::from(dir);
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    root.ancestors()
        .map(|a| a.join("data/volve"))
        .find(|d| d.is_dir())
        .expect("the Volve field data: data/volve in the checkout, or set DTD_FIELD_DATA")
}

/// The exact laminar Newtonian gradient Γ [Pa/m] of a concentric annulus (pipe radius
/// `rp`, hole `rh`, viscosity `mu`) whose pipe moves down at `v` carrying the upward flux
/// `q`: the ODE (1/r)(r u')' = −Γ/μ, u(rp) = −v, u(rh) = 0, solved by central differences
/// on 20 000 cells (Thomas algorithm) for Γ = 1 with still walls and for Γ = 0 with the
/// moving wall; the flux ∫ 2π r u dr (trapezoid) is linear in both, so Γ follows.
pub fn exact_annulus_gradient(rp: f64, rh: f64, mu: f64, v: f64, q: f64) -> f64 {
    let cells = 20_000;
    let dr = (rh - rp) / cells as f64;
    let r = |k: usize| rp + k as f64 * dr;
    // Interior unknowns k = 1..cells-1: (r_{k+½}(u_{k+1} − u_k) − r_{k−½}(u_k − u_{k−1})) / (r_k dr²) = rhs.
    let solve = |rhs: f64, wall: f64| -> Vec<f64> {
        let m = cells - 1;
        let (mut a, mut b, mut c, mut d) = (vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m]);
        for j in 0..m {
            let k = j + 1;
            let (up, down) = (r(k) + 0.5 * dr, r(k) - 0.5 * dr);
            a[j] = down;
            b[j] = -(up + down);
            c[j] = up;
            d[j] = rhs * r(k) * dr * dr;
        }
        d[0] -= a[0] * wall;
        for j in 1..m {
            let w = a[j] / b[j - 1];
            b[j] -= w * c[j - 1];
            d[j] -= w * d[j - 1];
        }
        let mut u = vec![0.0; cells + 1];
        u[0] = wall;
        u[m] = d[m - 1] / b[m - 1];
        for j in (0..m - 1).rev() {
            u[j + 1] = (d[j] - c[j] * u[j + 2]) / b[j];
        }
        u
    };
    let flux = |u: &[f64]| {
        (0..cells)
            .map(|k| PI * (r(k) * u[k] + r(k + 1) * u[k + 1]) * dr)
            .sum::<f64>()
    };
    let unit_gradient = flux(&solve(-1.0 / mu, 0.0));
    let wall = flux(&solve(0.0, -v));
    (q - wall) / unit_gradient
}

/// A rigid, frictionless string of `sections` in a vertical hole `depth` m deep of
/// diameter `hole` [m], Newtonian or Bingham mud (density 1000 kg/m³).
pub fn rigid_vertical(
    sections: Vec<Section>,
    depth: f64,
    hole: f64,
    pv: f64,
    yp: f64,
) -> ModelConfig {
    let mut c = frictionless(vertical(depth));
    c.friction.model = FrictionModel::Rigid;
    c.string.sections = sections;
    c.fluid.hole_diameter = hole;
    c.fluid.mud_density = 1000.0;
    c.fluid.plastic_viscosity = pv;
    c.fluid.yield_point = yp;
    c
}

/// One step of 10 ms with the hook moving down at `v` [m/s]; the surge at the bit [Pa].
pub fn surge_at_speed(sim: &mut Simulation, v: f64) -> f64 {
    let input = StepInput {
        hook_displacement: sim.outputs().hook_displacement,
        hook_velocity: Some(v),
        ..Default::default()
    };
    sim.advance(0.01, &input).expect("step");
    sim.outputs().surge_pressure
}
