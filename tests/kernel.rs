//! The fast Karnopp kernels against the scalar reference sweeps (issue 10): on the
//! paper's cases (trip out and in, drilling, with and without mud flow), on turning cases
//! (trip out, rotary drilling, torsional stick-slip under a speed-controlled top drive,
//! drilling on bottom) the fast and the reference sweeps give the same results, with
//! every instruction set this processor runs.
#![allow(clippy::field_reassign_with_default)]

use std::path::Path;

use dynamic_torque_drag::bit::{BitConfig, BitModel};
use dynamic_torque_drag::friction::{NodeFriction, combined_karnopp, karnopp_friction};
use dynamic_torque_drag::kernel::{
    Kernel, Nodes, Scratch, Step, Torsion, combined_update, karnopp_step, karnopp_update,
};
use dynamic_torque_drag::mesh::Mesh;
use dynamic_torque_drag::scenario::ScenarioFile;
use dynamic_torque_drag::{ModelConfig, Simulation, StepInput};

/// The paper's cases (SPEC §4) and turning ones (the rotating trip starts at rest, so it
/// runs both passes of the turning kernel: the whole law while the nodes stick, the
/// sliding pass once they turn; the stick-slip case switches between them).
const CASES: &[&str] = &[
    "trip_out_trapezoidal",
    "trip_in_parabolic",
    "trip_out_parabolic_fluid",
    "trip_in_trapezoidal_fluid",
    "trip_out_pumps",
    "drilling_wob100_50sin_2hz",
    "drilling_wob50",
    "rotation/trip_out_rotating",
    "rotation/drilling_wob100_60rpm",
    "rotation/aarsnes_shor_well_b",
];

// Compared with: the scalar reference sweep, node by node, which the fast kernel must
// reproduce. It performs the same floating-point operations in the same order, so the
// results agree bit for bit (the issue asks for "to rounding"; equality is stronger).
#[test]
fn fast_kernel_gives_the_reference_results_on_the_paper_cases() {
    for name in CASES {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("scenarios/{name}.toml"));
        let mut file = ScenarioFile::load(&path).expect("scenario loads");
        // 30 s hold the start from rest and (stick-slip) several sticking phases.
        file.scenario.duration = file.scenario.duration.min(30.0);
        let (reference, ref_sim) = file.run_with(Kernel::Reference, |_| {}).unwrap();
        // Every instruction set this processor runs (the baseline at least).
        for kernel in Kernel::available().into_iter().skip(1) {
            let (fast, fast_sim) = file.run_with(kernel, |_| {}).unwrap();
            assert_eq!(reference.len(), fast.len());
            for (r, f) in reference.iter().zip(&fast) {
                assert_eq!(r, f, "{name} {kernel:?} at t = {} s", r.time);
            }
            assert_eq!(ref_sim.state(), fast_sim.state(), "{name} {kernel:?}");
            assert_eq!(ref_sim.segment_forces(), fast_sim.segment_forces());
        }
    }
}

// Compared with: the branching Karnopp law of Eq. 7 (friction.rs), over random
// velocities across and inside the band, loads across the breakaway limit, and the
// exact edge cases (v = 0, ±δ, R = ±μ_s N, R = 0).
#[test]
fn branch_free_update_equals_the_karnopp_law() {
    let mut rng = fastrand::Rng::with_seed(10);
    let band = 1e-4;
    let check = |v: f64, r: f64, dtm: f64, n: f64| {
        let law = karnopp_friction(v, r, dtm, 0.25 * n, 0.2 * n, band);
        let (force, state, v_new) = karnopp_update(v, r, dtm, 0.25 * n, 0.2 * n, band);
        assert_eq!(law.force.to_bits(), force.to_bits(), "v {v} r {r}");
        assert_eq!(law.state, state, "v {v} r {r}");
        let expected = if law.state == NodeFriction::Stick {
            0.0
        } else {
            v + (r + law.force) * dtm
        };
        assert_eq!(expected.to_bits(), v_new.to_bits(), "v {v} r {r}");
    };
    for _ in 0..200_000 {
        let v = (rng.f64() * 2.0 - 1.0) * 10f64.powf(rng.f64() * 5.0 - 5.0);
        let r = (rng.f64() * 2.0 - 1.0) * 10f64.powf(rng.f64() * 5.0);
        let n = rng.f64() * 1e4;
        let dtm = rng.f64() * 1e-5;
        check(v, r, dtm, n);
    }
    for v in [0.0, -0.0, band, -band, 0.5 * band, 1.0] {
        for r in [0.0, -0.0, 250.0, -250.0, 251.0, -251.0, 1e4] {
            check(v, r, 1e-6, 1000.0);
        }
    }
}

// Compared with: the branching two-dimensional law of SPEC §6 (friction.rs), over random
// slips and loads (axial, tangential, both), inside and outside the band and across the
// breakaway limit, and the edge cases (w = 0, one component 0, |R| = μ_s N exactly).
#[test]
fn branch_free_combined_update_equals_the_combined_law() {
    let mut rng = fastrand::Rng::with_seed(6);
    let band = 1e-4;
    let check = |w: (f64, f64), r: (f64, f64), mobility: (f64, f64), n: f64| {
        for static_in_band in [false, true] {
            let (stick, slide) = (0.25 * n, 0.2 * n);
            let law = combined_karnopp(w, r, mobility, stick, slide, band, static_in_band);
            let (_, axial, tangential, state) =
                combined_update(w, r, mobility, stick, slide, band, static_in_band);
            assert_eq!(law.axial.to_bits(), axial.to_bits(), "w {w:?} r {r:?}");
            assert_eq!(
                law.tangential.to_bits(),
                tangential.to_bits(),
                "w {w:?} r {r:?}"
            );
            assert_eq!(law.state, state, "w {w:?} r {r:?}");
        }
    };
    let mut signed = |scale: f64| (rng.f64() * 2.0 - 1.0) * 10f64.powf(rng.f64() * scale - scale);
    for k in 0..300_000 {
        let mut v = signed(5.0);
        let mut slip = signed(5.0);
        let mut r = (signed(5.0) * 1e5, signed(5.0) * 1e5);
        // A third with one component exactly zero, as at a node that does not turn.
        match k % 6 {
            0 => slip = 0.0,
            1 => r.1 = 0.0,
            2 => v = 0.0,
            3 => (slip, r.1) = (0.0, 0.0),
            _ => {}
        }
        let n = signed(4.0).abs() * 1e4;
        let mobility = (signed(5.0).abs() * 1e-5, signed(5.0).abs() * 1e-5);
        check((v, slip), r, mobility, n);
    }
    for w in [
        (0.0, 0.0),
        (-0.0, 0.0),
        (band, 0.0),
        (0.0, -band),
        (0.6 * band, 0.8 * band),
    ] {
        for r in [
            (0.0, 0.0),
            (150.0, 200.0),
            (-150.0, -200.0),
            (250.0, 0.0),
            (0.0, -251.0),
        ] {
            check(w, r, (1e-6, 1e-6), 1000.0);
        }
    }
}

// Compared with: the reference sweep, on the bit drilling on bottom while the string turns
// (SPEC §8: the contact law sets the WOB and the bit torque each step, the motor turns the
// bit), with mud, torsional damping and a speed-controlled top drive.
#[test]
fn fast_kernel_gives_the_reference_results_drilling_on_bottom_turning() {
    let mut c = ModelConfig::default();
    c.bit = BitConfig {
        bit_model: BitModel::OnBottom,
        bottom_offset: 0.05,
        ..BitConfig::default()
    };
    c.rotation.torsional_damping = 0.1;
    c.rotation.top_drive_model = dynamic_torque_drag::rotation::TopDriveModel::SpeedControlled;
    let run = |kernel: Kernel| {
        let mut sim: Simulation = c.build(Path::new("."), 0.0).expect("valid model");
        sim.set_kernel(kernel);
        let (h, rop) = (0.01, 0.1);
        let mut series = Vec::new();
        for k in 0..1500 {
            let t = k as f64 * h;
            let input = StepInput {
                hook_displacement: rop * t,
                hook_velocity: Some(rop),
                top_drive_speed: std::f64::consts::TAU * (t / 5.0).min(1.0),
                ..Default::default()
            };
            sim.advance(h, &input).expect("step");
            series.push(*sim.outputs());
        }
        (series, sim)
    };
    let (reference, ref_sim) = run(Kernel::Reference);
    let last = reference.last().unwrap();
    assert_eq!(last.on_bottom, 1, "the bit drills");
    assert!(last.bit_rotary_speed > 0.0 && last.rop > 0.0);
    for kernel in Kernel::available().into_iter().skip(1) {
        let (fast, fast_sim) = run(kernel);
        for (r, f) in reference.iter().zip(&fast) {
            assert_eq!(r, f, "{kernel:?} at t = {} s", r.time);
        }
        assert_eq!(ref_sim.state(), fast_sim.state(), "{kernel:?}");
        assert_eq!(ref_sim.segment_torques(), fast_sim.segment_torques());
    }
}

/// The arrays one turning step writes, from a state of `nodes` nodes.
#[derive(Debug, Clone, PartialEq)]
struct TurningState {
    u: Vec<f64>,
    v: Vec<f64>,
    friction_force: Vec<f64>,
    node_friction: Vec<NodeFriction>,
    forces: Vec<f64>,
    theta: Vec<f64>,
    omega: Vec<f64>,
    friction_moment: Vec<f64>,
    torques: Vec<f64>,
}

impl TurningState {
    /// At rest but for `turning(i)` [rad/s] and a small axial velocity where it turns.
    fn new(mesh: &Mesh, turning: impl Fn(usize) -> f64) -> Self {
        let nodes = mesh.segments() + 1;
        let omega: Vec<f64> = (0..nodes).map(turning).collect();
        TurningState {
            u: (0..nodes).map(|i| 1e-6 * i as f64).collect(),
            v: omega.iter().map(|w| -1e-3 * w).collect(),
            friction_force: vec![0.0; nodes],
            node_friction: vec![NodeFriction::Stick; nodes],
            forces: vec![0.0; nodes - 1],
            theta: (0..nodes).map(|i| -1e-3 * i as f64).collect(),
            omega,
            friction_moment: vec![0.0; nodes],
            torques: vec![0.0; nodes - 1],
        }
    }

    /// One turning step with `kernel` and `scratch`.
    fn step(&mut self, kernel: Kernel, mesh: &Mesh, scratch: &mut Scratch) {
        let damping = vec![0.0; self.u.len()];
        let nodes = Nodes {
            displacement: &mut self.u,
            velocity: &mut self.v,
            friction_force: &mut self.friction_force,
            node_friction: &mut self.node_friction,
            forces: &mut self.forces,
        };
        let torsion = Torsion {
            angle: &mut self.theta,
            rotary_speed: &mut self.omega,
            friction_moment: &mut self.friction_moment,
            torques: &mut self.torques,
            damping: &damping,
            retardation: 0.0,
            torque_on_bit: 500.0,
        };
        let step = Step {
            dt: 2e-4,
            hook: 0.0,
            bit_force: -1e4,
            band: 1e-4,
            static_in_band: false,
        };
        karnopp_step(kernel, mesh, scratch, nodes, Some(torsion), step);
    }
}

// Compared with: the turning kernel's own one-pass form. The two-pass form (the sliding
// half of the law everywhere, then the whole law where the stick test runs) must give the
// same bits as the whole law at every node, also where many nodes run the stick test: a
// fresh scratch runs the one-pass form; after a step on a string turning everywhere
// (no stick test anywhere) the same scratch runs the two-pass form.
#[test]
fn both_passes_of_the_turning_kernel_give_the_same_bits() {
    let mesh = ModelConfig::default().mesh(Path::new(".")).unwrap();
    let mixed = TurningState::new(&mesh, |i| if i % 3 == 0 { 0.0 } else { 6.0 });
    for kernel in Kernel::available().into_iter().skip(1) {
        let mut one_pass = mixed.clone();
        one_pass.step(kernel, &mesh, &mut Scratch::new(&mesh));
        let mut primed = Scratch::new(&mesh);
        TurningState::new(&mesh, |_| 6.0).step(kernel, &mesh, &mut primed);
        let mut two_pass = mixed.clone();
        two_pass.step(kernel, &mesh, &mut primed);
        assert_eq!(one_pass, two_pass, "{kernel:?}");
        let sticking = (one_pass.node_friction.iter())
            .filter(|f| **f == NodeFriction::Stick)
            .count();
        assert!(
            sticking * 8 > mesh.segments(),
            "{sticking} nodes stick: the second pass has work"
        );
    }
}
