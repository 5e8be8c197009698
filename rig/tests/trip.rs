//! A trip stand by stand through the rig crate (issue 21, SPEC §11): the shipped
//! `trip_out_stands.toml` and `trip_in_stands.toml`, the driller's sequence of
//! `rig/src/trip.rs` coupled with the drawworks at the string's time step, in a vertical
//! frictionless hole of the paper's depth in the scenarios' mud, checked stand by stand
//! against hand calculations: the hook load at the trip speed, the bit depth, the trip
//! sheet, and the energy and mass at each connection.

mod shipped;

use dynamic_torque_drag::InitialFriction;
use dynamic_torque_drag::well::WellConfig;
use model_kit::units::GRAVITY_M_S2;
use rig::{Rig, RigFile, RigSample, StandRecord, TripDirection, TripDriller};

/// Depth of the vertical hole [m]: the paper's well's.
const DEPTH_M: f64 = 2700.0;
/// The mud's drag on the moving pipe [N·s/m per metre of pipe], exactly (no Couette
/// term), as in `tests/connections.rs`: it damps the string's ringing.
const DRAG: f64 = 50.0;

/// The shipped trip `name` in a vertical frictionless hole of [`DEPTH_M`].
fn vertical_trip(name: &str) -> RigFile {
    let mut file = shipped::rig_scenario(name);
    let c = &mut file.scenario.model;
    c.well = WellConfig {
        kop_depth: DEPTH_M,
        final_inclination: 0.0,
        total_depth: DEPTH_M,
        ..WellConfig::default()
    };
    c.friction.mu_static = 0.0;
    c.friction.mu_dynamic = 0.0;
    c.friction.initial = InitialFriction::None;
    c.fluid.mud_damping_scale = 0.0;
    c.fluid.pipe_drag_coefficient = DRAG;
    file
}

/// The string at a connection: kinetic energy [J], mass [kg], just before and after.
#[derive(Debug, Clone, Copy)]
struct Connection {
    time: f64,
    kinetic: (f64, f64),
    mass: (f64, f64),
}

/// A trip run as `dtd rig` runs it (`RigFile::run_trip`'s loop), with each connection's
/// string seen on both sides.
struct Run {
    series: Vec<RigSample>,
    driller: TripDriller,
    connections: Vec<Connection>,
}

/// Kinetic energy and mass of the string.
fn energy_and_mass(rig: &Rig) -> (f64, f64) {
    let (m, v) = (&rig.string.mesh().node_mass, &rig.string.state().velocity);
    let kinetic = m.iter().zip(v).map(|(m, v)| 0.5 * m * v * v).sum();
    (kinetic, m.iter().sum())
}

fn run(file: &RigFile) -> Run {
    let s = &file.scenario;
    let mut rig = file.build().expect("valid scenario");
    let mut driller =
        TripDriller::new(s.trip.as_ref().expect("a trip"), &s.model, &mut rig).expect("trip");
    let outputs = (s.duration / s.output_step).round() as usize;
    let h = s.duration / outputs as f64;
    let per_output = model_kit::substeps(h, rig.string.time_step()) as usize;
    let dt = h / per_output as f64;
    let (mut series, mut connections) = (Vec::new(), Vec::new());
    for k in 0..outputs * per_output {
        let t = k as f64 * dt;
        let (stands, before) = (rig.stands_removed, energy_and_mass(&rig));
        let inputs = driller.act(t, &mut rig, &s.model, &file.base).expect("act");
        if rig.stands_removed != stands {
            let after = energy_and_mass(&rig);
            connections.push(Connection {
                time: t,
                kinetic: (before.0, after.0),
                mass: (before.1, after.1),
            });
        }
        rig.step(dt, &inputs).expect("step");
        if (k + 1) % per_output == 0 {
            series.push(rig.sample(&inputs));
        }
        if driller.done() {
            break;
        }
    }
    assert!(driller.done(), "the trip was not over at {} s", s.duration);
    Run {
        series,
        driller,
        connections,
    }
}

/// The string and mud of a trip, for the hand calculations.
struct Hand {
    /// Buoyed weight per length q (1 − ρ_mud/ρ_steel) g [N/m] (SPEC §9).
    w: f64,
    /// Linear mass [kg/m].
    q: f64,
    /// E A_s [N].
    ea: f64,
    /// The Poisson term's gradient (1 − 2ν) ρ_mud g A_s [N/m]: the pressure term of Eq. 5
    /// at depth z is −that × z with the mud at rest inside and out.
    poisson: f64,
    /// Stand length [m].
    stand: f64,
    /// Outer diameter [m], from the section's 5 in.
    od: f64,
    /// Steel density [kg/m³].
    steel: f64,
}

impl Hand {
    fn of(file: &RigFile) -> Self {
        let c = &file.scenario.model;
        let s = &c.string.sections[0];
        let rho = c.fluid.mud_density;
        let area = std::f64::consts::FRAC_PI_4 * (s.od * s.od - s.id * s.id);
        Hand {
            w: s.linear_mass * (1.0 - rho / c.string.steel_density) * GRAVITY_M_S2,
            q: s.linear_mass,
            ea: s.young_modulus * area,
            poisson: (1.0 - 2.0 * s.poisson_ratio) * rho * GRAVITY_M_S2 * area,
            stand: c.string.stand_length,
            od: 5.0 * 0.0254,
            steel: c.string.steel_density,
        }
    }

    /// Stretch of the pipe from depth `a` to `b` [m] of a string of `length` hanging at rest
    /// from its top at the table: the integral of (w (length − z) − poisson z) / EA.
    fn stretch(&self, length: f64, a: f64, b: f64) -> f64 {
        let moment = |z: f64| self.w * (length * z - z * z / 2.0) - self.poisson * z * z / 2.0;
        (moment(b) - moment(a)) / self.ea
    }

    /// Lengthening of `length` m of string whose pipe rose a stand [m] (negative: went
    /// down): its pressure term falls by poisson × stand all along it (tests/connections.rs).
    fn poisson_lengthening(&self, length: f64) -> f64 {
        self.poisson * self.stand * length / self.ea
    }
}

/// Mean hook load of each stand over 20 s at the trip speed (from 15 s after the travel
/// starts, the accelerations and their ringing over) [N].
fn hook_load_at_speed(run: &Run, file: &RigFile) -> Vec<f64> {
    let trip = file.scenario.trip.as_ref().unwrap();
    run.driller
        .sheet
        .iter()
        .map(|r| {
            let from = r.lift_off_time + trip.pick_up_time + 15.0;
            let window: Vec<&RigSample> = run
                .series
                .iter()
                .filter(|s| s.time >= from && s.time < from + 20.0)
                .collect();
            for s in &window {
                assert!(
                    (s.hook_velocity.abs() - trip.trip_speed).abs() < 2e-3,
                    "stand {}: hook at {} m/s at {} s",
                    r.stand,
                    s.hook_velocity,
                    s.time
                );
            }
            window.iter().map(|s| s.hook_load).sum::<f64>() / window.len() as f64
        })
        .collect()
}

/// Block position at time `t` between the output samples [m].
fn block_at(series: &[RigSample], t: f64) -> f64 {
    let i = series
        .partition_point(|s| s.time <= t)
        .clamp(1, series.len() - 1);
    let (a, b) = (&series[i - 1], &series[i]);
    a.hook_displacement
        + (b.hook_displacement - a.hook_displacement) * (t - a.time) / (b.time - a.time)
}

/// Asserts a stand's bit depth within 1 cm of the hand calculation `expected`, printing
/// its parts: the stands' `stretch` and the Poisson change (`poisson`: its sense, metres).
fn check_bit_depth(r: &StandRecord, expected: f64, stand: f64, stretch: f64, poisson: (&str, f64)) {
    let (sense, poisson) = poisson;
    println!(
        "stand {}: bit {:.4} m, hand {expected:.4} m ({:+.4} m): {} stands {:.1} m, their stretch {stretch:.4} m, Poisson {sense} {poisson:.4} m",
        r.stand,
        r.bit_depth,
        r.bit_depth - expected,
        r.stand,
        f64::from(r.stand) * stand
    );
    assert!(
        (r.bit_depth - expected).abs() < 0.01,
        "stand {}: bit {} m, hand {expected} m",
        r.stand,
        r.bit_depth
    );
}

/// The checks of a trip's stands that read the same both ways; `way` +1 out, −1 in;
/// `length(k)` the string's length while stand k travels.
fn check_stands(run: &Run, file: &RigFile, hand: &Hand, length: impl Fn(u32) -> f64) {
    let trip = file.scenario.trip.as_ref().unwrap();
    let out = trip.direction == TripDirection::Out;
    let (way, v) = (if out { 1.0 } else { -1.0 }, trip.trip_speed);
    let sheet: &[StandRecord] = &run.driller.sheet;
    assert_eq!(sheet.len(), trip.stands as usize);

    // Independent result: a vertical frictionless string hanging from the hook at a steady
    // speed v carries its buoyed weight plus the mud's drag, (w ± c v) per metre (+ pulling
    // out); a stand more or less changes the load by (w ± c v) × the stand length.
    let loads = hook_load_at_speed(run, file);
    let per_metre = hand.w + way * DRAG * v;
    for (k, load) in loads.iter().enumerate() {
        let expected = per_metre * length(k as u32 + 1);
        println!(
            "stand {}: hook load at {v} m/s {load:.1} N, hand {expected:.1} N ({:+.2e})",
            k + 1,
            load / expected - 1.0
        );
        assert!(
            (load / expected - 1.0).abs() < 1e-3,
            "stand {}: {load} N",
            k + 1
        );
    }
    let step = per_metre * hand.stand;
    for (k, pair) in loads.windows(2).enumerate() {
        let change = way * (pair[0] - pair[1]);
        println!(
            "stand {}: the hook load {} by {change:.3} N, hand (w {} c v) L = {step:.3} N ({:+.2e})",
            k + 2,
            if out { "falls" } else { "rises" },
            if out { "+" } else { "-" },
            change / step - 1.0
        );
        assert!(
            (change / step - 1.0).abs() < 1e-3,
            "stand {}: {change} N, expected {step} N",
            k + 2
        );
    }

    // Trip sheet: a stand's displacement is its outer cylinder closed-ended, its steel
    // (mass over steel density, SPEC §9) open-ended; the trip tank fills the hole with the
    // steel taken out (dry pipe), or takes back the steel run in; with a float valve the
    // whole cylinder (pulled wet, run in empty).
    let closed = std::f64::consts::FRAC_PI_4 * hand.od * hand.od * hand.stand;
    let open = hand.q / hand.steel * hand.stand;
    let tank = if file.scenario.model.fluid.float_valve {
        closed
    } else {
        open
    };
    for r in sheet {
        let k = f64::from(r.stand);
        for (name, ours, theirs) in [
            ("closed-end displacement", r.closed_end_displacement, closed),
            ("open-end displacement", r.open_end_displacement, open),
            ("trip tank", r.trip_tank_fill, way * k * tank),
        ] {
            assert!(
                (ours - theirs).abs() < 1e-9,
                "stand {}: {name} {ours} m³, hand {theirs} m³",
                r.stand
            );
        }
        // Mean hook load from lift-off to the stop: the time mean of w L + c L v + M a, the
        // string at rest at both ends: w L + c L (distance / time), the distance the block's.
        let time = r.stop_time - r.lift_off_time;
        let distance =
            (block_at(&run.series, r.stop_time) - block_at(&run.series, r.lift_off_time)).abs();
        let l = length(r.stand);
        let mean = hand.w * l + way * DRAG * l * distance / time;
        // Peak: at least the load at the trip speed pulling out, the weight at rest running
        // in (the load comes on at lift-off); at most the larger of the two plus twice the
        // string's mass times the lever's acceleration (a ramp of the top's speed shorter
        // than the wave's round trip meets the impedance, longer the mass, never more than
        // twice it).
        let cruise = per_metre * l;
        let floor = cruise.max(hand.w * l);
        let acceleration = (v - trip.creep_speed) / trip.acceleration_time;
        let ceiling = floor + 2.0 * hand.q * l * acceleration;
        println!(
            "stand {}: bit {:.4} m; {distance:.4} m in {time:.2} s; mean hook load {:.1} N, hand {mean:.1} N ({:+.2e}); peak {:.1} N, hand within [{:.1}, {ceiling:.1}] N",
            r.stand,
            r.bit_depth,
            r.mean_hook_load,
            r.mean_hook_load / mean - 1.0,
            r.peak_hook_load,
            floor,
        );
        assert!(
            (r.mean_hook_load / mean - 1.0).abs() < 1e-4,
            "stand {}: mean {} N, hand {mean} N",
            r.stand,
            r.mean_hook_load
        );
        assert!(
            r.peak_hook_load >= floor * (1.0 - 1e-3) && r.peak_hook_load <= ceiling,
            "stand {}: peak {} N",
            r.stand,
            r.peak_hook_load
        );
    }

    // Independent result: a connection neither makes kinetic energy (the pipe taken off
    // takes its own, pipe added hangs at rest) nor mass (exactly the pipe's, q × L).
    assert_eq!(run.connections.len(), trip.stands as usize);
    for c in &run.connections {
        let pipe = hand.q * hand.stand;
        println!(
            "connection at {:.2} s: kinetic energy {:.3e} -> {:.3e} J, mass {:.3} -> {:.3} kg",
            c.time, c.kinetic.0, c.kinetic.1, c.mass.0, c.mass.1
        );
        assert!(c.kinetic.1 <= c.kinetic.0 + 1e-12, "{c:?}");
        assert!(
            (way * (c.mass.0 - c.mass.1) - pipe).abs() < 1e-9 * c.mass.0,
            "{c:?}"
        );
    }
}

// Independent results: tripping out, the driller stops each stand with the next tool joint
// (the pipe a stand below the top) at the rotary table. Ten stands out, the eleventh joint
// has come from where it hung at the start to the table: the bit rises by the ten stands
// and their stretch as they hung, 280 m + ∫ (w (L − z) − poisson z)/EA over the top 280 m,
// less the Poisson lengthening of what is left below each connection (tests/connections.rs).
#[test]
fn ten_stands_out_of_a_vertical_hole_by_hand() {
    let file = vertical_trip("trip_out_stands.toml");
    let hand = Hand::of(&file);
    let run = run(&file);
    check_stands(&run, &file, &hand, |k| {
        DEPTH_M - f64::from(k - 1) * hand.stand
    });
    let mut poisson = 0.0;
    for r in &run.driller.sheet {
        let k = f64::from(r.stand);
        poisson += hand.poisson_lengthening(DEPTH_M - k * hand.stand);
        let stretch = hand.stretch(DEPTH_M, 0.0, k * hand.stand);
        let expected = DEPTH_M - k * hand.stand - stretch + poisson;
        check_bit_depth(r, expected, hand.stand, stretch, ("lengthening", poisson));
    }
}

// Independent results: tripping in, each stand is made up hanging in static balance above
// the string in the slips, stretched by the string below it and its own weight,
// ∫ (w (L_k − s) − poisson s)/EA over its 28 m (L_k the string with it), and lowered until
// its top is at the table: the bit goes down by the stand and that stretch, less the
// Poisson shortening of the string below it, which went a stand deeper.
#[test]
fn ten_stands_into_a_vertical_hole_by_hand() {
    // Run in with a float valve: the hole gives back each stand's closed-end cylinder (the
    // valve changes only the surge, an output, so the loads and depths read as open-ended).
    let mut file = vertical_trip("trip_in_stands.toml");
    file.scenario.model.fluid.float_valve = true;
    let hand = Hand::of(&file);
    let start = file.scenario.model.string.bit_depth;
    let run = run(&file);
    check_stands(&run, &file, &hand, |k| start + f64::from(k) * hand.stand);
    let (mut stretch, mut poisson) = (0.0, 0.0);
    for r in &run.driller.sheet {
        let k = f64::from(r.stand);
        let length = start + k * hand.stand;
        stretch += hand.stretch(length, 0.0, hand.stand);
        poisson += hand.poisson_lengthening(length - hand.stand);
        let expected = start + k * hand.stand + stretch - poisson;
        check_bit_depth(r, expected, hand.stand, stretch, ("shortening", poisson));
    }
}
