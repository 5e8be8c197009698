//! WITSML trajectories as surveys (issue 22): on the three definitive Volve surveys our
//! minimum curvature reproduces the survey company's own TVD, north and east displacement
//! at every station (an independent check); units and the 2.0 spelling read the same
//! well; bad files are refused naming the file, the line, the station and the field.

mod common;

use std::path::{Path, PathBuf};

use common::{scratch_dir, volve};

use dynamic_torque_drag::ModelConfig;
use dynamic_torque_drag::survey::read_witsml;
use dynamic_torque_drag::well::{Well, WellConfig};

/// Largest distance between our station positions and the file's [m] (issue 22).
const POSITION_TOLERANCE_M: f64 = 0.1;

fn read(path: &Path) -> dynamic_torque_drag::survey::Trajectory {
    read_witsml(path, &std::fs::read(path).unwrap()).unwrap()
}

#[test]
fn minimum_curvature_reproduces_the_survey_companys_positions_at_every_station() {
    for well in ["F-4", "F-7", "F-9"] {
        let path = volve().join(well).join("trajectory.xml");
        let trajectory = read(&path);
        let check = trajectory.position_check().unwrap();
        eprintln!(
            "{well}: {} stations to {:.0} m MD, largest miss north {:.1e} m, east {:.1e} m, TVD {:.1e} m (worst at {:.0} m)",
            check.stations,
            trajectory.stations.last().unwrap().md,
            check.largest.x,
            check.largest.y,
            check.largest.z,
            check.worst_md
        );
        // Every station of these files has its tvd, dispNs and dispEw.
        assert_eq!(check.stations, trajectory.stations.len(), "{well}");
        assert!(check.stations >= 25, "{well}: {} stations", check.stations);
        assert!(
            check.largest.max() < POSITION_TOLERANCE_M,
            "{well}: {:?} m (worst at {} m MD)",
            check.largest,
            check.worst_md
        );
    }
}

#[test]
fn a_witsml_survey_file_is_a_scenario_survey() {
    // The F-4 survey through `survey_file`, as the scenario and the FMU parameter give it.
    let path = volve().join("F-4/trajectory.xml");
    let c = ModelConfig {
        well: WellConfig {
            survey_file: Some(path.clone()),
            ..WellConfig::default()
        },
        ..ModelConfig::default()
    };
    c.mesh(Path::new("."))
        .expect("the F-4 survey builds a mesh");
    let well = Well::from_config(&c.well, Path::new(".")).unwrap();
    assert_eq!(well.total_depth(), 3510.0);
    assert_eq!(well.stations().len(), read(&path).stations.len());
}

/// A WITSML 1.4.1 trajectory of `stations` (uid, md, incl, azi, tvd, ns, ew as text with
/// their `uom`s), the elements named by `names` (1.4.1 or 2.0 spelling).
fn trajectory_xml(stations: &[[(&str, &str); 4]], names: [&str; 6]) -> String {
    let [traj, station, md, incl, azi, tvd] = names;
    let mut text = format!("<?xml version=\"1.0\"?>\n<{traj}s>\n<{traj} uid=\"t\">\n");
    for (k, [m, i, a, t]) in stations.iter().enumerate() {
        text += &format!("<{station} uid=\"s{k}\">\n");
        for (name, (value, uom)) in [(md, m), (incl, i), (azi, a), (tvd, t)] {
            if !uom.is_empty() {
                text += &format!("  <{name} uom=\"{uom}\">{value}</{name}>\n");
            } else if !value.is_empty() {
                text += &format!("  <{name}>{value}</{name}>\n");
            }
        }
        text += &format!("</{station}>\n");
    }
    text + &format!("</{traj}>\n</{traj}s>\n")
}

const V141: [&str; 6] = [
    "trajectory",
    "trajectoryStation",
    "md",
    "incl",
    "azi",
    "tvd",
];
const V20: [&str; 6] = [
    "Trajectory",
    "TrajectoryStation",
    "Md",
    "Incl",
    "Azi",
    "Tvd",
];

fn write(name: &str, text: &str) -> PathBuf {
    let path = scratch_dir(&format!("witsml-{name}")).join("trajectory.xml");
    std::fs::write(&path, text).unwrap();
    path
}

fn refused(name: &str, text: &str) -> String {
    let path = write(name, text);
    let c = ModelConfig {
        well: WellConfig {
            survey_file: Some(path),
            ..WellConfig::default()
        },
        ..ModelConfig::default()
    };
    c.mesh(Path::new("."))
        .expect_err("must be refused")
        .to_string()
}

#[test]
fn units_and_the_2_0_spelling_give_the_same_stations() {
    let si = [
        [("0", "m"), ("0", "rad"), ("0", "rad"), ("0", "m")],
        [("304.8", "m"), ("0.1", "rad"), ("1", "rad"), ("", "")],
        [("609.6", "m"), ("0.3", "rad"), ("1.2", "rad"), ("", "")],
    ];
    let field_units = [
        [("0", "ft"), ("0", "dega"), ("0", "dega"), ("0", "ft")],
        [
            ("1000", "ft"),
            ("5.729577951308232", "dega"),
            ("57.29577951308232", "dega"),
            ("", ""),
        ],
        [
            ("24000", "in"),
            ("300", "mrad"),
            ("76.39437268410977", "gon"),
            ("", ""),
        ],
    ];
    let reference = read(&write("si", &trajectory_xml(&si, V141))).stations;
    for (name, text) in [
        ("field-units", trajectory_xml(&field_units, V141)),
        ("v20", trajectory_xml(&si, V20)),
    ] {
        let stations = read(&write(name, &text)).stations;
        assert_eq!(stations.len(), 3);
        for (a, b) in stations.iter().zip(&reference) {
            assert!((a.md - b.md).abs() < 1e-9, "{name}: {a:?} vs {b:?}");
            assert!((a.inclination - b.inclination).abs() < 1e-12, "{name}");
            assert!((a.azimuth - b.azimuth).abs() < 1e-12, "{name}");
        }
    }
}

#[test]
fn a_vertical_tie_in_below_the_wellhead_is_joined_to_the_surface() {
    let stations = [
        [("100", "m"), ("0", "rad"), ("0", "rad"), ("100", "m")],
        [("400", "m"), ("0.2", "rad"), ("0.5", "rad"), ("", "")],
    ];
    let t = read(&write("tie-in", &trajectory_xml(&stations, V141)));
    assert_eq!(t.stations.len(), 3);
    assert_eq!((t.stations[0].md, t.stations[1].md), (0.0, 100.0));
    // Inclined at the tie-in: the hole above it is unknown.
    let inclined = [
        [("100", "m"), ("0.1", "rad"), ("0", "rad"), ("99", "m")],
        [("400", "m"), ("0.2", "rad"), ("0.5", "rad"), ("", "")],
    ];
    let err = refused("tie-in-inclined", &trajectory_xml(&inclined, V141));
    assert!(
        err.contains("trajectory.xml:5") && err.contains("station 1 (uid `s0`), `md`"),
        "{err}"
    );
    assert!(err.contains("starts at MD 100 m"), "{err}");
}

#[test]
fn bad_trajectories_are_refused_naming_file_line_station_and_field() {
    let good = [("0", "m"), ("0", "rad"), ("0", "rad"), ("", "")];
    for (name, second, words) in [
        (
            "missing-incl",
            [("100", "m"), ("", ""), ("0", "rad"), ("", "")],
            "station 2 (uid `s1`), `incl`: missing",
        ),
        (
            "unknown-unit",
            [("100", "furlong"), ("0", "rad"), ("0", "rad"), ("", "")],
            "station 2 (uid `s1`), `md`: unknown unit `furlong` (known: m, cm, mm, km, ft, ftUS, in)",
        ),
        (
            "no-uom",
            [("100", "m"), ("0.1", ""), ("0", "rad"), ("", "")],
            "station 2 (uid `s1`), `incl`: no `uom` attribute",
        ),
        (
            "not-a-number",
            [("1OO", "m"), ("0", "rad"), ("0", "rad"), ("", "")],
            "station 2 (uid `s1`), `md`: `1OO` is not a number",
        ),
        (
            "inclination",
            [("100", "m"), ("200", "dega"), ("0", "rad"), ("", "")],
            "station 2 (uid `s1`), `incl`: 200 is outside 0..=180 deg",
        ),
    ] {
        let err = refused(name, &trajectory_xml(&[good, second], V141));
        assert!(
            err.contains("trajectory.xml:") && err.contains(words),
            "{name}: {err}"
        );
    }
    // MD going back: the third station.
    let back = [
        good,
        [("500", "m"), ("0", "rad"), ("0", "rad"), ("", "")],
        [("400", "m"), ("0", "rad"), ("0", "rad"), ("", "")],
    ];
    let err = refused("non-monotonic", &trajectory_xml(&back, V141));
    assert!(
        err.contains("trajectory.xml:15")
            && err.contains("station 3 (uid `s2`), `md`: 400 m does not increase (previous 500 m)"),
        "{err}"
    );
    for (name, text, words) in [
        (
            "not-xml",
            "<trajectorys><trajectory>",
            "not well-formed XML",
        ),
        (
            "no-trajectory",
            "<wells/>",
            "no WITSML `trajectory` element",
        ),
        (
            "two",
            "<trajectorys><trajectory/><trajectory/></trajectorys>",
            "2 trajectories in one file",
        ),
        (
            "one-station",
            &trajectory_xml(&[good], V141),
            "1 trajectory station(s); a survey needs at least 2",
        ),
    ] {
        let err = refused(name, text);
        assert!(
            err.contains("trajectory.xml") && err.contains(words),
            "{name}: {err}"
        );
    }
}
