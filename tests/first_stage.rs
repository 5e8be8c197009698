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
/// hook load), those in air not at all (docs/rotation.md, mud damping). Re-recorded in
/// issue 21 when each segment came to turn by the well's angle between its end nodes
/// instead of by the curvature at its midpoint (the 9 m mesh of the paper's well had turned
/// 1.56 rad of the build's π/2: the segment over the kick-off fully, the one over the end
/// of the build not at all): the hook loads moved by −0.62 % to +0.22 % (drilling −0.1 to
/// −0.6 %, trips −0.26 to +0.22 %), the bit displacements by at most 0.14 %, one stick
/// fraction by 3 of the 190 nodes in contact (drilling_wob100_50sin).
const RECORDED: &[(&str, [f64; 6])] = &[
    (
        "drilling_wob100",
        [
            90313.64286816742,
            92677.49339150728,
            88315.0620299856,
            90776.22832304168,
            0.6017431900774909,
            0.0,
        ],
    ),
    (
        "drilling_wob100_25sin",
        [
            90313.64286816742,
            162960.80587362553,
            87398.86854570823,
            122889.60110659536,
            0.7054740022402799,
            0.25263157894736843,
        ],
    ),
    (
        "drilling_wob100_50sin",
        [
            90313.64286816742,
            236768.00711177182,
            85600.30242363423,
            199662.4293282162,
            0.9181428699050984,
            0.21052631578947367,
        ],
    ),
    (
        "drilling_wob100_50sin_2hz",
        [
            90313.64286816742,
            247623.17915611668,
            85401.44973786874,
            211413.26335299652,
            0.9140508494353432,
            0.32105263157894737,
        ],
    ),
    (
        "drilling_wob50",
        [
            158769.0976239054,
            161131.49750310363,
            156806.01535398344,
            159128.2209745168,
            0.6020036218509102,
            0.0,
        ],
    ),
    (
        "trip_in_parabolic",
        [
            264253.7683943339,
            289511.61006722366,
            237620.9073173927,
            280107.35700194904,
            10.03889401225113,
            1.0,
        ],
    ),
    (
        "trip_in_parabolic_fluid",
        [
            227224.57791869575,
            251403.35147497282,
            200614.4319072266,
            242633.68079863398,
            10.037291637745854,
            1.0,
        ],
    ),
    (
        "trip_in_trapezoidal",
        [
            264253.7683943339,
            322013.7007292592,
            212640.61319975922,
            305659.0103656192,
            10.101721262694614,
            1.0,
        ],
    ),
    (
        "trip_in_trapezoidal_fluid",
        [
            227224.57791869575,
            283263.18511499534,
            175570.17546200275,
            266875.79123607697,
            10.097563700691673,
            1.0,
        ],
    ),
    (
        "trip_out_parabolic",
        [
            458241.3011516657,
            483214.71581368067,
            437348.84730004857,
            445951.1405696493,
            -10.031029113951405,
            1.0,
        ],
    ),
    (
        "trip_out_parabolic_fluid",
        [
            394029.1443023885,
            419114.48867890326,
            373902.26787567587,
            382424.3957450027,
            -10.029219697503082,
            1.0,
        ],
    ),
    (
        "trip_out_trapezoidal",
        [
            458241.3011516657,
            507827.3005903097,
            398026.12068597326,
            443963.3394197071,
            -10.030595349510206,
            1.0,
        ],
    ),
    (
        "trip_out_trapezoidal_fluid",
        [
            394029.1443023885,
            443894.5165330778,
            335183.9531737221,
            379772.6350303643,
            -10.030781601509986,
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
