//! The paper's cases keep their first-stage results (SPEC second stage, issue 8): with the
//! top drive at rest and no torque on bit, every scenario in `scenarios/` gives the numbers
//! `main` gave before rotation was added (recorded with `dtd run` built from `main` at 01b0ac7, before rotation was added).
//!
//! A change that is meant to move these numbers (a physics fix) updates the table: the
//! failure message prints the current values in its format.

use std::path::Path;

use dynamic_torque_drag::scenario::ScenarioFile;

/// Per scenario: initial, largest, smallest and final hook load [N], final bit
/// displacement [m], final stick fraction [1] (since issue 12 over the nodes in wall
/// contact: 190 of the 300 free nodes of the 9 m mesh, so the recorded fractions were
/// multiplied by 300/190; the hook loads and displacements did not move). Re-recorded in
/// issue 20 when the mud's laminar Couette drag on the moving pipe came on by default with
/// the fluid: the cases in mud moved by at most 0.55 % (trip in, trapezoidal: peak and final
/// hook load), those in air not at all (docs/rotation.md, mud damping).
const RECORDED: &[(&str, [f64; 6])] = &[
    (
        "drilling_wob100",
        [
            90829.9914747478,
            93192.63194996583,
            88867.36759004337,
            91271.51683481774,
            0.601942822263426,
            0.0,
        ],
    ),
    (
        "drilling_wob100_25sin",
        [
            90829.9914747478,
            163435.732335809,
            87912.38530314833,
            123297.54188544395,
            0.7052968019458209,
            0.25263157894736843,
        ],
    ),
    (
        "drilling_wob100_50sin",
        [
            90829.9914747478,
            237087.08299688896,
            86113.65390128428,
            199585.56479599525,
            0.9168713230975252,
            0.22631578947368422,
        ],
    ),
    (
        "drilling_wob100_50sin_2hz",
        [
            90829.9914747478,
            247891.58407261068,
            85932.53691473512,
            211760.76432509135,
            0.913446863067212,
            0.32105263157894737,
        ],
    ),
    (
        "drilling_wob50",
        [
            159137.79006263157,
            161494.1878469194,
            157178.42754305052,
            159690.9258231644,
            0.6020597796725804,
            0.0,
        ],
    ),
    (
        "trip_in_parabolic",
        [
            264510.7956898612,
            289833.01116908726,
            237886.0765025011,
            279965.9930781867,
            10.038211735043937,
            1.0,
        ],
    ),
    (
        "trip_in_parabolic_fluid",
        [
            227445.58865051848,
            251681.16491643604,
            200856.83946317658,
            242472.64512094585,
            10.036630793375293,
            1.0,
        ],
    ),
    (
        "trip_in_trapezoidal",
        [
            264510.7956898612,
            322756.8577211743,
            212939.89726970316,
            305754.498274853,
            10.101890476946968,
            1.0,
        ],
    ),
    (
        "trip_in_trapezoidal_fluid",
        [
            227445.58865051848,
            283923.6508739377,
            175829.1460844737,
            266905.74292165384,
            10.097709539478656,
            1.0,
        ],
    ),
    (
        "trip_out_parabolic",
        [
            458587.9896021443,
            483617.3374061808,
            437476.0823853178,
            447062.7136717723,
            -10.029656194898402,
            1.0,
        ],
    ),
    (
        "trip_out_parabolic_fluid",
        [
            394327.25220566633,
            419470.1997552855,
            373988.83206881076,
            383418.6568328552,
            -10.027875391109289,
            1.0,
        ],
    ),
    (
        "trip_out_trapezoidal",
        [
            458587.9896021443,
            508291.57910140406,
            397835.1041781321,
            443007.48556326074,
            -10.033613284868764,
            1.0,
        ],
    ),
    (
        "trip_out_trapezoidal_fluid",
        [
            394327.25220566633,
            444298.20214403124,
            334948.0984710466,
            379029.81382136454,
            -10.033827588038134,
            1.0,
        ],
    ),
];

// Compared with: the recorded first-stage results of the same scenarios.
#[test]
fn paper_cases_keep_their_first_stage_results_without_rotation() {
    let mut report = Vec::new();
    let mut failed = false;
    for (name, expected) in RECORDED {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("scenarios/{name}.toml"));
        let file = ScenarioFile::load(&path).expect("scenario loads");
        let (series, _) = file.run(|_| {}).expect("scenario runs");
        let loads = series.iter().map(|o| o.hook_load);
        let last = series.last().expect("samples");
        let got = [
            series[0].hook_load,
            loads.clone().fold(f64::NEG_INFINITY, f64::max),
            loads.fold(f64::INFINITY, f64::min),
            last.hook_load,
            last.bit_displacement,
            last.stick_fraction,
        ];
        assert!(series.iter().all(|o| o.surface_torque == 0.0));
        // Same code path, same floating-point operations: equal up to rounding noise.
        let same = got
            .iter()
            .zip(expected)
            .all(|(g, e)| (g - e).abs() <= 1e-9 * e.abs().max(1.0));
        failed |= !same;
        report.push(format!("    (\"{name}\", {got:?}),"));
    }
    assert!(
        !failed,
        "first-stage results changed; current values:\n{}",
        report.join("\n")
    );
}
