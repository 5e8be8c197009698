//! The `dtd` command line: runs a scenario into CSV and PNG, and refuses bad files with a
//! message naming the file, line and field.

use std::path::PathBuf;
use std::process::Command;

fn dtd() -> Command {
    Command::new(env!("CARGO_BIN_EXE_dtd"))
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("dtd-cli-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn run_writes_timeseries_profile_and_plots() {
    let out = temp_dir("run");
    let scenario = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/trip_out_parabolic.toml"
    );
    let result = dtd()
        .args(["run", scenario, "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        result.status.success(),
        "{}",
        String::from_utf8_lossy(&result.stderr)
    );
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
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
        let bytes = std::fs::read(out.join(png)).unwrap();
        assert_eq!(&bytes[1..4], b"PNG", "{png} is a PNG");
    }
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(stderr.contains("50%"), "progress on stderr: {stderr}");
}

fn refused(scenario_text: &str, name: &str) -> String {
    let dir = temp_dir(name);
    let path = dir.join("bad.toml");
    std::fs::write(&path, scenario_text).unwrap();
    let result = dtd()
        .args(["run"])
        .arg(&path)
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .unwrap();
    assert!(!result.status.success(), "a bad scenario must fail");
    let stderr = String::from_utf8_lossy(&result.stderr).to_string();
    assert!(
        stderr.contains(path.to_str().unwrap()),
        "names the file: {stderr}"
    );
    stderr
}

const GOOD_HEAD: &str = "name = \"x\"\nduration = 1.0\n";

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
    let text = format!(
        "{GOOD_HEAD}[model.well]\nsurvey_file = \"survey.csv\"\n[hook]\nprofile = \"still\"\n"
    );
    let path = dir.join("s.toml");
    std::fs::write(&path, text).unwrap();
    let result = dtd()
        .arg("run")
        .arg(&path)
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .unwrap();
    assert!(!result.status.success());
    let err = String::from_utf8_lossy(&result.stderr);
    assert!(
        err.contains("survey.csv:3") && err.contains("`inc`"),
        "{err}"
    );
}

#[test]
fn every_shipped_scenario_loads() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios");
    let mut files = Vec::new();
    for dir in [root.to_string(), format!("{root}/calibrated")] {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") {
                files.push(path);
            }
        }
    }
    assert!(
        files.len() >= 13 + 15,
        "paper and calibrated scenarios: {}",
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
