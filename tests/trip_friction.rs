//! A trip out stand by stand (issue 21) in a deviated well with wall friction, not only the
//! vertical frictionless hole of `tests/connections.rs`: at a slow steady pull the hook load
//! of each stand, and its fall from one stand to the next, are those of the soft-string
//! balance of the string as it then is (Johancsik's static pick-up load, with the mud's
//! drag at the trip's speed: the rigid dynamic model of `models.rs`, which at rest is the
//! static one), on the string the connections left and on a string meshed afresh.
#![allow(clippy::field_reassign_with_default)]

mod common;

use std::f64::consts::PI;
use std::path::Path;

use common::build;
use dynamic_torque_drag::connection::set_stands_removed;
use dynamic_torque_drag::mesh::Mesh;
use dynamic_torque_drag::models::{StaticMode, rigid_string_forces, static_hook_load};
use dynamic_torque_drag::{FrictionModel, InitialFriction, ModelConfig, Simulation, StepInput};

const STAND_M: f64 = 28.0;
/// Communication step [s].
const H_S: f64 = 0.01;
/// Pull speed [m/s, up], its half-cosine ramps [s], the rest before the slips are set [s].
const SPEED_M_S: f64 = 0.3;
const RAMP_S: f64 = 5.0;
const SETTLE_S: f64 = 10.0;
/// Stands pulled.
const STANDS: i32 = 10;
/// The mud's drag on the moving pipe [N·s/m²] (the Couette term off, so the drag is this).
const DRAG: f64 = 50.0;

/// The paper's well (vertical to 1000 m, 300 m radius to horizontal, TD 2700 m), string,
/// friction (μ_s 0.25, μ_d 0.2) and mud, the bit 103 m off TD (2597 m: 289 segments of the
/// default 9 m).
fn deviated_well() -> ModelConfig {
    let mut c = ModelConfig::default();
    c.friction.model = FrictionModel::ElasticKarnopp;
    c.friction.initial = InitialFriction::PickUp;
    c.fluid.mud_damping_scale = 0.0;
    c.fluid.pipe_drag_coefficient = DRAG;
    c.string.bit_depth = 2597.0;
    c
}

/// One step with the hook (string frame, + down) going from `from` to `to`.
fn step(sim: &mut Simulation, from: f64, to: f64) {
    let input = StepInput {
        hook_displacement: from,
        hook_velocity: Some((to - from) / H_S),
        ..Default::default()
    };
    sim.advance(H_S, &input).expect("step");
}

/// The hook load of the soft-string balance of `mesh` moving at `velocity` [m/s, + down],
/// as a rigid body at steady speed (sliding friction against the motion, the drag c v on
/// every node); at 0 (with `mode`'s friction direction) Johancsik's static load.
fn soft_string(mesh: &Mesh, mode: StaticMode, velocity: f64) -> f64 {
    let mut forces = vec![0.0; mesh.segments()];
    let top = rigid_string_forces(
        mesh,
        mode.direction(),
        0.0,
        velocity,
        mesh.bit_force(0.0),
        &mut forces,
    );
    mesh.real_top_force(top)
}

/// Moves one stand out of (`down` false) or into the hole from the slips at
/// [`SPEED_M_S`] and sets the slips again; the mean hook load over the middle fifth of the
/// move (its steady part).
fn move_stand(sim: &mut Simulation, down: bool) -> f64 {
    let sign = if down { -1.0 } else { 1.0 };
    sim.set_slips(false);
    let top = sim.outputs().hook_displacement;
    let cruise = STAND_M / SPEED_M_S;
    let duration = cruise + RAMP_S;
    let ramp_distance =
        |tau: f64| SPEED_M_S * (tau / 2.0 - RAMP_S / (2.0 * PI) * (PI * tau / RAMP_S).sin());
    let x = |t: f64| -> f64 {
        if t <= 0.0 {
            0.0
        } else if t < RAMP_S {
            ramp_distance(t)
        } else if t < cruise {
            ramp_distance(RAMP_S) + SPEED_M_S * (t - RAMP_S)
        } else if t < duration {
            STAND_M - ramp_distance(duration - t)
        } else {
            STAND_M
        }
    };
    let steps = (duration / H_S).round() as usize;
    let (mut sum, mut count) = (0.0, 0);
    for k in 0..steps {
        let t = k as f64 * H_S;
        step(sim, top - sign * x(t), top - sign * x(t + H_S));
        if (0.4 * duration..0.6 * duration).contains(&(t + H_S)) {
            sum += sim.outputs().hook_load;
            count += 1;
        }
    }
    for _ in 0..(SETTLE_S / H_S).round() as usize {
        let top = sim.outputs().hook_displacement;
        step(sim, top, top);
    }
    sim.set_slips(true);
    sum / count as f64
}

// Independent result: at a steady pull every node slides up at the hook's speed, so the
// string's node balance is the rigid string's at that speed (Eq. 15 with a = 0): the
// soft-string pick-up load with the drag, from the bit up (Johancsik's static pick-up load
// at v = 0). Of the string the connections left: what is compared is the wave solver's
// steady state and the state carried over the connections. And of the string meshed afresh
// with the bit 28 m higher per stand, which tests the connection's re-meshing too.
//
// At the default Δs = 9 m a stand is not a whole number of segments: the nodes the
// connections keep shift by 1 m against the well per stand, and the fresh mesh's nodes are
// elsewhere again. Each segment turns by the angle the well turns along it (src/mesh.rs), so
// where the nodes fall against the kick-off and the end of the build moves the load by the
// scheme's O(Δs²) only (tests/well_geometry.rs), not by μ T Δs/R ≈ 1.8 kN as the
// curvature sampled at each segment's midpoint did, which made the per-stand fall jump by
// up to ±60 % (1384, 2212, 1367 N) and this test use Δs = 7 m, where the two meshes share
// their nodes.
//
// Tolerances, set before the runs. The mid-pull is 45 s after the ramp; the drag damps the
// axial waves at c/(2 m) = 0.86 1/s and the sliding friction does not excite them, so the
// dynamic load is the balance's to the ringing left (e^-39: none) and the Karnopp band
// (1e-4 m/s against 0.3 m/s): each stand's load within 1e-3 of the balance's, each stand's
// fall (about 2 kN: in the vertical section the string's length does not change, the
// horizontal loses 28 m of friction, μ q g 28 m through the build's capstan e^{μπ/2}) within
// 2 % of the balance's on its mesh and on the fresh mesh.
/// Trips ten stands out of the deviated well from 2597 m (`down` false) or into it from
/// 2317 m (true) and checks each move's steady hook load and each stand's change against the
/// soft-string balance (the tolerances above).
fn trip(down: bool) {
    let (mode, velocity, per_stand) = if down {
        (StaticMode::SlackOff, SPEED_M_S, -1)
    } else {
        (StaticMode::PickUp, -SPEED_M_S, 1)
    };
    let mut c = deviated_well();
    if down {
        c.string.bit_depth -= f64::from(STANDS) * STAND_M;
    }
    let start = c.string.bit_depth;
    let mut sim = build(&c, 0.0);
    sim.set_slips(true);
    let (mut ours, mut balance, mut fresh, mut johancsik) = (vec![], vec![], vec![], vec![]);
    for stand in 0..STANDS {
        let mesh = sim.mesh().clone();
        balance.push(soft_string(&mesh, mode, velocity));
        let mut afresh = c.clone();
        afresh.string.bit_depth = start - f64::from(per_stand * stand) * STAND_M;
        let fresh_mesh = afresh.mesh(Path::new(".")).unwrap();
        fresh.push(soft_string(&fresh_mesh, mode, velocity));
        johancsik.push(static_hook_load(&fresh_mesh, mode, 0.0));
        ours.push(move_stand(&mut sim, down));
        set_stands_removed(
            &c,
            Path::new("."),
            &mut sim,
            per_stand * (stand + 1),
            STAND_M,
        )
        .expect("stand broken out or made up");
    }
    let direction = if down { "in" } else { "out" };
    for k in 0..STANDS as usize {
        println!(
            "{direction}, stand {}: hook load {:.1} kN, balance on its mesh {:.1} ({:+.4} %), meshed afresh {:.1}, static {:.1} kN",
            k + 1,
            ours[k] / 1e3,
            balance[k] / 1e3,
            100.0 * (ours[k] / balance[k] - 1.0),
            fresh[k] / 1e3,
            johancsik[k] / 1e3
        );
        assert!(
            (ours[k] / balance[k] - 1.0).abs() < 1e-3,
            "stand {}: {} vs {}",
            k + 1,
            ours[k],
            balance[k]
        );
    }
    let change = |x: &[f64], k: usize| x[k] - x[k + 1];
    for k in 0..STANDS as usize - 1 {
        let (a, b, f, j) = (
            change(&ours, k),
            change(&balance, k),
            change(&fresh, k),
            change(&johancsik, k),
        );
        println!(
            "{direction}, stand {} -> {}: falls by {a:.1} N; balance {b:.1} N ({:+.3} %), meshed afresh {f:.1} N, static {j:.1} N (drag c v 28 m = {:.1} N)",
            k + 1,
            k + 2,
            100.0 * (a / b - 1.0),
            DRAG * SPEED_M_S * STAND_M
        );
        assert!(
            b > 0.0 && (a / b - 1.0).abs() < 0.02,
            "stand {}: {a} vs {b}",
            k + 1
        );
        assert!((a / f - 1.0).abs() < 0.02, "stand {}: {a} vs {f}", k + 1);
    }
    let last = STANDS as usize - 1;
    println!(
        "{direction}, nine stands: hook load falls by {:.1} N, meshed afresh {:.1} N, static {:.1} N",
        ours[0] - ours[last],
        fresh[0] - fresh[last],
        johancsik[0] - johancsik[last]
    );
}

#[test]
fn each_stand_out_of_a_deviated_well_drops_the_hook_load_as_the_soft_string_balance() {
    trip(false);
}

// The same for a trip in, the stands made up at the top (`connect`'s other branch: the new
// stand hung in static balance above the old top): sliding friction up, the hook load
// falling per stand by the friction of the horizontal's 28 m more (Johancsik's slack-off).
#[test]
fn each_stand_into_a_deviated_well_drops_the_hook_load_as_the_soft_string_balance() {
    trip(true);
}
