//! The `dtd` command line: runs a scenario into CSV and PNG, and refuses bad files with a
//! message naming the file, line and field.

#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn dtd() -> Command {
    Command::new(env!("CARGO_BIN_EXE_dtd"))
}

fn temp_dir(name: &str) -> PathBuf {
    common::scratch_dir(&format!("cli-{name}"))
}

/// Runs `dtd <command> <scenario> --out <out>`: whether it succeeded, and its stderr.
fn dtd_out(command: &str, scenario: &Path, out: &Path) -> (bool, String) {
    let result = dtd()
        .arg(command)
        .arg(scenario)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr).to_string();
    (result.status.success(), stderr)
}

/// The shipped scenario `scenarios/<name>`.
fn shipped(name: &str) -> PathBuf {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
        .join("scenarios")
        .join(name)
}

/// The `.toml` files in `dir`.
fn toml_files(dir: &Path) -> Vec<PathBuf> {
    let entries = std::fs::read_dir(dir).unwrap();
    let paths = entries.map(|entry| entry.unwrap().path());
    paths
        .filter(|path| path.extension().is_some_and(|e| e == "toml"))
        .collect()
}

/// Runs `dtd run` on `scenario` into a scratch folder `name` and checks it succeeds: the
/// folder, its timeseries.csv and the command's stderr.
fn run_ok(name: &str, scenario: &Path) -> (PathBuf, String, String) {
    let out = temp_dir(name);
    let (ok, stderr) = dtd_out("run", scenario, &out);
    assert!(ok, "{stderr}");
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    (out, csv, stderr)
}

/// Checks that `path` holds a PNG image.
fn assert_png(path: &Path) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[1..4], b"PNG", "{} is a PNG", path.display());
}

#[test]
fn run_writes_timeseries_profile_and_plots() {
    let (out, csv, stderr) = run_ok("run", &shipped("trip_out_parabolic.toml"));
    let header = csv.lines().next().unwrap();
    assert!(header.starts_with(
        "time,hook_displacement,wob,hook_load,bit_displacement,bit_velocity,stick_fraction"
    ));
    assert_eq!(
        csv.lines().count(),
        1 + 6001,
        "t = 0 and 6000 steps of 0.01 s"
    );
    let profile = std::fs::read_to_string(out.join("profile.csv")).unwrap();
    assert_eq!(
        profile.lines().count(),
        1 + 301,
        "301 nodes of 9 m over 2700 m"
    );
    for png in ["hook_load.png", "profile.png"] {
        assert_png(&out.join(png));
    }
    assert!(stderr.contains("50%"), "progress on stderr: {stderr}");
}

fn refused(scenario_text: &str, name: &str) -> String {
    refused_by("run", scenario_text, name)
}

/// Runs `dtd <command>` on `scenario_text`, expects a refusal naming the file, returns it.
fn refused_by(command: &str, scenario_text: &str, name: &str) -> String {
    let dir = temp_dir(name);
    let path = dir.join("bad.toml");
    std::fs::write(&path, scenario_text).unwrap();
    let (ok, stderr) = dtd_out(command, &path, &dir.join("out"));
    assert!(!ok, "a bad scenario must fail");
    assert!(
        stderr.contains(path.to_str().unwrap()),
        "names the file: {stderr}"
    );
    stderr
}

const GOOD_HEAD: &str = "name = \"x\"\nduration = 1.0\n";

/// A scenario in the well of the survey `survey.csv` beside it.
const SURVEY_SCENARIO: &str = "name = \"x\"\nduration = 1.0\n[model.well]\nsurvey_file = \"survey.csv\"\n[hook]\nprofile = \"still\"\n";

#[test]
fn bad_type_names_file_line_and_field() {
    let text = format!(
        "{GOOD_HEAD}[model.friction]\nmu_dynamic = \"high\"\n[hook]\nprofile = \"still\"\n"
    );
    let err = refused(&text, "type");
    assert!(err.contains(":4"), "line 4: {err}");
    assert!(err.contains("mu_dynamic"), "field: {err}");
}

#[test]
fn out_of_range_value_names_line_and_allowed_range() {
    let text = format!(
        "{GOOD_HEAD}[model.friction]\nmu_static = 0.1\nmu_dynamic = 0.2\n[hook]\nprofile = \"still\"\n"
    );
    let err = refused(&text, "range");
    assert!(
        err.contains(":4") && err.contains("mu_static") && err.contains(">= mu_dynamic"),
        "{err}"
    );
}

#[test]
fn unknown_field_is_refused() {
    let text =
        format!("{GOOD_HEAD}[model.fluid]\nmud_densty = 1200\n[hook]\nprofile = \"still\"\n");
    let err = refused(&text, "unknown");
    assert!(err.contains(":4") && err.contains("mud_densty"), "{err}");
}

#[test]
fn bad_survey_row_names_survey_line_and_column() {
    let dir = temp_dir("survey");
    std::fs::write(dir.join("survey.csv"), "md,inc,azi\n0,0,0\n500,abc,0\n").unwrap();
    let path = dir.join("s.toml");
    std::fs::write(&path, SURVEY_SCENARIO).unwrap();
    let (ok, err) = dtd_out("run", &path, &dir.join("out"));
    assert!(!ok);
    assert!(
        err.contains("survey.csv:3") && err.contains("`inc`"),
        "{err}"
    );
}

#[test]
fn every_shipped_scenario_loads() {
    let mut files = toml_files(&shipped(""));
    files.extend(toml_files(&shipped("calibrated")));
    files.extend(toml_files(&shipped("rotation")));
    assert!(
        files.len() >= 13 + 15 + 4,
        "paper, calibrated and rotation scenarios: {}",
        files.len()
    );
    for path in files {
        let out = dtd().arg("static").arg(&path).output().unwrap();
        assert!(
            out.status.success(),
            "{}: {}",
            path.display(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// Runs `dtd static` on a scenario with `files` (name, content) beside it; the error text.
fn refused_with_files(name: &str, scenario_text: &str, files: &[(&str, &str)]) -> String {
    let dir = temp_dir(name);
    for (file, content) in files {
        std::fs::write(dir.join(file), content).unwrap();
    }
    let path = dir.join("s.toml");
    std::fs::write(&path, scenario_text).unwrap();
    let result = dtd().arg("static").arg(&path).output().unwrap();
    assert!(!result.status.success(), "must be refused");
    let err = String::from_utf8_lossy(&result.stderr).to_string();
    assert!(!err.contains("panicked"), "no panic: {err}");
    err
}

/// Runs `dtd static` on [`SURVEY_SCENARIO`] with `survey` as its survey; the error text.
fn survey_scenario(survey: &str, name: &str) -> String {
    refused_with_files(name, SURVEY_SCENARIO, &[("survey.csv", survey)])
}

#[test]
fn absurd_survey_depths_are_refused_before_meshing() {
    // The fuzzer's capacity overflow in Mesh::new, and a depth that would ask for 1e8 nodes.
    for (md, name, shown) in [
        ("3999999999999999999990", "md-overflow", "4e21 m"),
        ("1e9", "md-1e9", "1e9 m"),
        ("1e300", "md-1e300", "1e300 m"),
    ] {
        let err = survey_scenario(&format!("md,inc,az\n0,0,0\n1000,0,0\n{md},80,200\n"), name);
        assert!(
            err.contains("survey.csv:4") && err.contains("`md`") && err.contains("0..=20000 m"),
            "{err}"
        );
        // Numbers are shown readably, never as a run of 300 digits.
        assert!(err.contains(&format!(": {shown} is outside")), "{err}");
    }
}

#[test]
fn survey_angles_and_bends_beyond_any_drill_pipe_are_refused() {
    let err = survey_scenario("md,inc,az\n0,0,0\n500,0,7200\n", "az");
    assert!(
        err.contains("survey.csv:3") && err.contains("`az`"),
        "{err}"
    );
    // 30 deg over 1 mm: a bend radius of 2 mm.
    let err = survey_scenario("md,inc,az\n0,0,0\n1000,0,0\n1000.001,30,0\n", "bend");
    assert!(
        err.contains("survey.csv:4") && err.contains("bend radius 10 m"),
        "{err}"
    );
}

#[test]
fn string_table_values_out_of_bounds_name_line_and_column() {
    let header = "name,od,id,linear_mass,young_modulus,poisson_ratio,length\n";
    let text = format!(
        "{GOOD_HEAD}[model.string]\nstring_file = \"string.csv\"\n[hook]\nprofile = \"still\"\n"
    );
    for (row, field, name) in [
        ("dp,5,4.276,29.05,2.07e11,0.3,", "od", "od-inches"),
        (
            "dp,0.127,0.1269,29.05,2.07e11,0.3,",
            "linear_mass",
            "thin-wall",
        ),
        (
            "dp,0.127,0.108,29.05,2.07e20,0.3,",
            "young_modulus",
            "modulus",
        ),
        ("dp,0.127,0.108,1e9,2.07e11,0.3,", "linear_mass", "mass"),
    ] {
        let string = format!("{header}dc,0.1651,0.0714,136.0,2.07e11,0.3,90\n{row}\n");
        let err = refused_with_files(name, &text, &[("string.csv", &string)]);
        assert!(
            err.contains("string.csv:3") && err.contains(&format!("section 2 (dp).{field}")),
            "{name}: {err}"
        );
    }
}

// The FMU refuses `segment_length = 1e300` with "segment_length = 1e300 m: outside the
// valid range [0.1, 100] m" (tests/python/test_fmu.py); the command line uses the same words.
#[test]
fn parameter_out_of_range_reads_as_in_the_fmu_with_file_and_line() {
    for (section, field, value, words) in [
        (
            "model.numerics",
            "segment_length",
            "1e300",
            "segment_length = 1e300 m: outside the valid range [0.1, 100] m",
        ),
        (
            "model.numerics",
            "max_time_step",
            "1e-300",
            "max_time_step = 1e-300 s: outside the valid range [1e-6, 0.1] s",
        ),
        (
            "model.well",
            "build_radius",
            "1e-300",
            "build_radius = 1e-300 m: outside the valid range [10, 100000] m",
        ),
        (
            "model.well",
            "final_inclination_deg",
            "200",
            "final_inclination = 3.490658503988659 rad: outside the valid range [0, 3.141592653589793] rad",
        ),
        (
            "hook",
            "rop",
            "-50",
            "hook.rop = -50 m/s: outside the valid range [-10, 10] m/s",
        ),
    ] {
        let hook = if section == "hook" {
            ""
        } else {
            "[hook]\nprofile = \"constant_rop\"\nrop = 0.01\n"
        };
        let extra = if section == "hook" {
            "profile = \"constant_rop\"\n"
        } else {
            ""
        };
        let text = format!("{GOOD_HEAD}{hook}[{section}]\n{extra}{field} = {value}\n");
        let err = refused(&text, field);
        let line = text.lines().position(|l| l.starts_with(field)).unwrap() + 1;
        assert!(err.contains(&format!("bad.toml:{line}: {words}")), "{err}");
    }
}

#[test]
fn a_mesh_beyond_the_node_bound_is_refused() {
    // Inside every parameter's range (20 km, 0.1 m), beyond the mesh bound together.
    let text = format!(
        "{GOOD_HEAD}[model.well]\ntotal_depth = 20000.0\n[model.numerics]\nsegment_length = 0.1\nmax_time_step = 1e-6\n[hook]\nprofile = \"still\"\n"
    );
    let err = refused_with_files("nodes", &text, &[]);
    assert!(
        err.contains("s.toml:6")
            && err.contains("segment_length")
            && err.contains("200000 segments, more than the 100000 allowed"),
        "{err}"
    );
}

#[test]
fn mesh_that_does_not_resolve_the_build_is_refused() {
    let text =
        format!("{GOOD_HEAD}[model.well]\nbuild_radius = 50.0\n[hook]\nprofile = \"still\"\n");
    let err = refused(&text, "mesh");
    assert!(
        err.contains("segment_length")
            && err.contains("must be at most 5.0000 m, a tenth of the well's smallest radius of curvature, 50.0000 m at 1000.0 m MD"),
        "{err}"
    );
}

#[test]
fn output_samples_beyond_the_bound_are_refused() {
    let text = "name = \"x\"\nduration = 86400\noutput_step = 1e-5\n[hook]\nprofile = \"still\"\n";
    let err = refused_with_files("samples", text, &[]);
    assert!(
        err.contains("s.toml:3")
            && err.contains("output_step")
            && err.contains("8.64e9 output samples"),
        "{err}"
    );
}

#[test]
fn devices_and_oversized_files_are_not_read() {
    let text = format!(
        "{GOOD_HEAD}[model.well]\nsurvey_file = \"/dev/zero\"\n[hook]\nprofile = \"still\"\n"
    );
    let err = refused_with_files("dev", &text, &[]);
    assert!(
        err.contains("/dev/zero") && err.contains("not a regular file"),
        "{err}"
    );
    let big = format!("md,inc,az\n{}", "# padding\n".repeat(2 << 20));
    let err = survey_scenario(&big, "big");
    assert!(
        err.contains("survey.csv") && err.contains("more than the 16777216"),
        "{err}"
    );
}

#[test]
fn rig_writes_timeseries_and_plot() {
    // A short pick-up off the slips: the coupled run writes its CSV and PNG.
    let out = temp_dir("rig");
    let text = std::fs::read_to_string(shipped("rig/pick_up_off_slips.toml"))
        .unwrap()
        .replace("duration = 15.0", "duration = 2.0");
    let scenario = out.join("short.toml");
    std::fs::write(&scenario, text).unwrap();
    let (ok, stderr) = dtd_out("rig", &scenario, &out);
    assert!(ok, "{stderr}");
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(header.starts_with(
        "time,hook_load,measured_hook_load,fast_line_tension,dead_line_tension,hook_displacement"
    ));
    // The surge beside the slips' columns (issue 21), sampled at the output interval.
    assert!(
        header.contains(",stands_removed,bit_depth,surge_pressure,ecd_bit,"),
        "{header}"
    );
    assert_eq!(csv.lines().count(), 1 + 401, "t = 0 and 400 steps of 5 ms");
    assert_png(&out.join("rig.png"));
}

#[test]
fn bad_rig_scenario_names_file_line_and_field() {
    // The Drawworks FMU refuses these values with the same words (drawworks/tests/fmu_description.rs).
    for (section, field, value, words) in [
        (
            "drawworks",
            "lines",
            "0",
            "lines = 0: outside the valid range [1, 24]",
        ),
        (
            "drawworks",
            "sheave_efficiency",
            "1.2",
            "sheave_efficiency = 1.2: outside the valid range [0.5, 1]",
        ),
        (
            "drawworks",
            "brake_holding_torque",
            "1e300",
            "brake_holding_torque = 1e300 N.m: outside the valid range [1000, 1e7] N.m",
        ),
        (
            "drawworks",
            "max_substep",
            "1e-300",
            "max_substep = 1e-300 s: outside the valid range [1e-6, 0.1] s",
        ),
        (
            "driller",
            "speed",
            "[[0.0, 0.0], [1.0, -20.0]]",
            "speed = -20 m/s: outside the valid range [-10, 10] m/s (point 2)",
        ),
        (
            "driller",
            "wob_setpoint",
            "[[0.0, -1e300]]",
            "wob_setpoint = -1e300 N: outside the valid range [0, 5e6] N (point 1)",
        ),
    ] {
        let text = format!("name = \"x\"\nduration = 1.0\n[{section}]\n{field} = {value}\n");
        let err = refused_by("rig", &text, &format!("rig-{field}"));
        assert!(err.contains(&format!("bad.toml:4: {words}")), "{err}");
    }
    let text = "name = \"x\"\nduration = 1.0\n[driller]\nspeed = [[1.0, 0.0], [0.5, 1.0]]\n";
    let err = refused_by("rig", text, "rig-speed");
    assert!(
        err.contains(":4") && err.contains("times must increase"),
        "{err}"
    );
}

#[test]
fn suspicious_rig_values_run_with_a_warning_naming_file_and_line() {
    let (path, stderr) = warned(
        "rig",
        "name = \"x\"\nduration = 0.02\n[drawworks]\nsheave_efficiency = 0.85\nlines = 20\n",
        "rig-warning",
    );
    for (line, words) in [
        (4, "sheave_efficiency = 0.85: legal but below 0.9"),
        (5, "lines = 20: legal but above 16"),
    ] {
        assert!(
            stderr.contains(&format!("dtd: warning: {}:{line}: {words}", path.display())),
            "{stderr}"
        );
    }
}

/// Runs `dtd <command>` on `scenario_text`, expects success, returns the file and stderr.
fn warned(command: &str, scenario_text: &str, name: &str) -> (PathBuf, String) {
    let dir = temp_dir(name);
    let path = dir.join("odd.toml");
    std::fs::write(&path, scenario_text).unwrap();
    let (ok, stderr) = dtd_out(command, &path, &dir.join("out"));
    assert!(ok, "{stderr}");
    (path, stderr)
}

#[test]
fn every_shipped_rig_scenario_loads() {
    let files = toml_files(&shipped("rig"));
    for path in &files {
        rig::RigFile::load(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
    let mut names: Vec<_> = files
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "autodriller_sliding",
            "emergency_brake_lowering",
            "heave_drilling_active",
            "heave_drilling_none",
            "heave_drilling_passive",
            "pick_up_off_slips",
            "pull_stand",
            "run_stand_in",
            "tag_bottom",
            "trip_in_stands",
            "trip_out_stands",
            "vibrating_wob",
        ]
    );
}

#[test]
fn a_refused_line_is_quoted_short() {
    // toml refuses deep nesting itself; the message quotes the start of the line only.
    let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    let text = format!("{GOOD_HEAD}[hook]\nprofile = \"still\"\n[wob]\nmean = {deep}\n");
    let err = refused(&text, "deep");
    assert!(
        err.contains(":6") && err.len() < 1000,
        "{} bytes: {}",
        err.len(),
        &err[..200]
    );
}

#[test]
fn turning_scenario_writes_torque_columns_and_plot() {
    let scenario = shipped("rotation/trip_out_rotating.toml");
    let (out, csv, _) = run_ok("turning", &scenario);
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let last: Vec<f64> = csv
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    let column = |name: &str| last[header.iter().position(|h| *h == name).unwrap()];
    assert!(column("surface_torque") > 1e3, "turning against friction");
    assert!((column("top_drive_speed") - 2.0 * std::f64::consts::PI).abs() < 1e-9);
    let profile = std::fs::read_to_string(out.join("profile.csv")).unwrap();
    assert!(
        profile
            .lines()
            .next()
            .unwrap()
            .contains(",torque,rotary_speed,friction_moment,")
    );
    assert_png(&out.join("torque.png"));
    let text = dtd().arg("static").arg(&scenario).output().unwrap();
    assert!(String::from_utf8_lossy(&text.stdout).contains("rotating surface torque"));
}

#[test]
fn suspicious_values_run_with_a_warning_naming_file_and_line() {
    let (path, stderr) = warned(
        "run",
        "name = \"x\"\nduration = 0.1\n[model.friction]\nmu_static = 1.3\nmu_dynamic = 1.2\n[hook]\nprofile = \"still\"\n",
        "warning",
    );
    for (line, name) in [(4, "mu_static = 1.3"), (5, "mu_dynamic = 1.2")] {
        assert!(
            stderr.contains(&format!(
                "dtd: warning: {}:{line}: {name}: legal but above 1",
                path.display()
            )),
            "{stderr}"
        );
    }
}

#[test]
fn a_standpipe_pressure_beyond_any_rig_rating_runs_with_a_warning() {
    // 0.03 m3/s through 1e-4 m2 of nozzles: the bit alone drops ρ q²/(2 C_d² A²) = 54.8 MPa
    // (Bourgoyne et al., ch. 4), beyond the 7500 psi (51.7 MPa) of the largest rig mud
    // systems; through 1e-3 m2 it drops 0.55 MPa and nothing is said.
    let scenario = |area: f64| {
        format!(
            "name = \"x\"\nduration = 0.02\n[model.friction]\nfriction_model = \"static\"\n[model.fluid]\npump_rate = 0.03\nbit_nozzle_area = {area}\n[hook]\nprofile = \"still\"\n"
        )
    };
    let bit_drop = 1100.0 * 0.03f64.powi(2) / (2.0 * 0.95f64.powi(2) * 1e-8);
    let (path, stderr) = warned("run", &scenario(1e-4), "standpipe");
    let prefix = format!("dtd: warning: {}: standpipe_pressure = ", path.display());
    let line = stderr
        .lines()
        .find(|l| l.starts_with(&prefix))
        .unwrap_or_else(|| panic!("{stderr}"));
    assert!(
        line.contains("above the 5.171e7 Pa (7500 psi) rating"),
        "{line}"
    );
    let shown = common::number_after(line, &prefix);
    assert!(
        shown > bit_drop,
        "{shown} Pa includes the bit's {bit_drop} Pa"
    );
    let (_, stderr) = warned("run", &scenario(1e-3), "standpipe-quiet");
    assert!(!stderr.contains("standpipe_pressure"), "{stderr}");
}

// Compared with: the list of what `dtd bench` reports (issue 10): every case with
// every kernel this processor runs, a real-time factor, node-updates per second and the
// speed-up over the reference, the limit estimate (an upper bound: no fast kernel above
// 100 % of it), and the answer on threads. Nothing here depends on the machine's speed.
#[test]
fn bench_prints_every_case_with_every_kernel_and_the_limit() {
    let result = dtd().args(["bench", "--duration", "0.1"]).output().unwrap();
    assert!(result.status.success(), "{result:?}");
    let out = String::from_utf8_lossy(&result.stdout);
    for case in ["axial", "60 rpm", "10 km"] {
        let rows: Vec<&str> = (out.lines())
            .filter(|l| l.starts_with("  ") && l.contains(case))
            .collect();
        assert!(
            rows.len() >= 2 && rows.iter().any(|r| r.contains("reference")),
            "{case}: {out}"
        );
        // The reference row carries the estimate [M/s], the fast rows their share of it,
        // which an upper bound keeps at or below 100 % however slow the machine.
        for row in &rows[1..] {
            let share = row.trim_end().strip_suffix('%');
            let share: f64 = (share.and_then(|r| r.split_whitespace().last()))
                .and_then(|p| p.parse().ok())
                .unwrap_or_else(|| panic!("no share of the limit: {row}"));
            assert!(share <= 100.0, "a kernel beats its limit: {row}\n{out}");
        }
        assert!(rows.iter().all(|r| r.contains("x (")), "{out}");
    }
    assert!(out.contains("threads, 10 km string"), "{out}");
}

#[test]
fn dtd_survey_checks_a_trajectory_and_refuses_what_is_not_one() {
    let run = |path: &Path| dtd().arg("survey").arg(path).output().unwrap();
    let out = run(&common::volve().join("F-9/trajectory.xml"));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    assert!(
        text.contains("25 stations to 1206 m MD")
            && text.contains("against the file's positions at 25 stations"),
        "{text}"
    );
    let csv = temp_dir("survey-csv").join("trajectory.xml");
    std::fs::write(&csv, "md,inc,az\n0,0,0\n100,1,0\n").unwrap();
    let out = run(&csv);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{err}");
    assert!(
        err.contains("trajectory.xml") && err.contains("not well-formed XML"),
        "{err}"
    );
}
