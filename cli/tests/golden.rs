//! Nothing changes for a user (issue 19): every shipped scenario's `dtd run` (or, under
//! `scenarios/rig/`, `dtd rig`) writes the same CSV files, byte for byte, as when
//! `cli/tests/golden/outputs.txt` was recorded, and both FMUs' model descriptions read the
//! same but for their GUID. The record was taken before the code was restructured; a
//! change of physics on purpose re-records it (`DTD_BLESS=1 cargo test --release -p dtd --test
//! golden`) and says why in its commit.

use std::path::{Path, PathBuf};
use std::process::Command;

use sha2::{Digest, Sha256};

#[path = "../../tests/common/mod.rs"]
mod common;

/// The workspace root.
fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

/// The recorded outputs: one line per file, `<what> <bytes> <sha256>`.
fn golden_path() -> PathBuf {
    root().join("cli/tests/golden/outputs.txt")
}

/// The shipped scenarios, relative to the root, sorted: `(path, dtd command)`.
fn shipped_scenarios() -> Vec<(String, &'static str)> {
    let mut scenarios = Vec::new();
    for (folder, command) in [
        ("scenarios", "run"),
        ("scenarios/calibrated", "run"),
        ("scenarios/rotation", "run"),
        ("scenarios/rig", "rig"),
    ] {
        for entry in std::fs::read_dir(root().join(folder)).unwrap() {
            let name = entry.unwrap().file_name().to_string_lossy().into_owned();
            if name.ends_with(".toml") {
                scenarios.push((format!("{folder}/{name}"), command));
            }
        }
    }
    scenarios.sort();
    scenarios
}

/// `<what> <bytes> <sha256 hex>` of `bytes`.
fn record(what: &str, bytes: &[u8]) -> String {
    let digest = Sha256::digest(bytes);
    let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
    format!("{what} {} {hex}", bytes.len())
}

/// The model description at `path` with its `guid="..."` attribute emptied.
fn without_guid(path: &Path) -> Vec<u8> {
    let xml = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let start = xml.find("guid=\"").expect("a guid attribute") + "guid=\"".len();
    let end = start + xml[start..].find('"').unwrap();
    format!("{}{}", &xml[..start], &xml[end..]).into_bytes()
}

/// Runs `dtd <command> <scenario>` into a scratch folder and records its CSV files.
fn run_scenario(scenario: &str, command: &str) -> Vec<String> {
    let out = common::scratch_dir(&format!("golden-{}", scenario.replace('/', "-")));
    let result = Command::new(env!("CARGO_BIN_EXE_dtd"))
        .current_dir(root())
        .args([command, scenario, "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        result.status.success(),
        "dtd {command} {scenario}: {}",
        String::from_utf8_lossy(&result.stderr)
    );
    let files: &[&str] = match command {
        "run" => &["timeseries.csv", "profile.csv"],
        _ => &["timeseries.csv"],
    };
    let records = files
        .iter()
        .map(|file| {
            let bytes = std::fs::read(out.join(file)).unwrap();
            record(&format!("{scenario}:{file}"), &bytes)
        })
        .collect();
    std::fs::remove_dir_all(&out).ok();
    records
}

#[test]
fn every_shipped_scenario_and_model_description_reads_as_recorded() {
    let scenarios = shipped_scenarios();
    assert!(scenarios.len() >= 14 + 15 + 4 + 7, "{}", scenarios.len());
    // Two workers: the machine's two cores.
    let next = std::sync::atomic::AtomicUsize::new(0);
    let mut records: Vec<(usize, Vec<String>)> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..2)
            .map(|_| {
                scope.spawn(|| {
                    let mut done = Vec::new();
                    loop {
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some((scenario, command)) = scenarios.get(i) else {
                            break done;
                        };
                        done.push((i, run_scenario(scenario, command)));
                    }
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().unwrap())
            .collect()
    });
    records.sort();
    let mut lines: Vec<String> = records.into_iter().flat_map(|(_, r)| r).collect();
    for description in [
        "fmus/DynamicTorqueDrag/modelDescription.xml",
        "fmus/Drawworks/modelDescription.xml",
    ] {
        lines.push(record(
            &format!("{description} (guid left out)"),
            &without_guid(&root().join(description)),
        ));
    }
    let generated = lines.join("\n") + "\n";
    let path = golden_path();
    if std::env::var_os("DTD_BLESS").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &generated).unwrap();
        return;
    }
    let recorded = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (DTD_BLESS=1 cargo test --release -p dtd --test golden records it)",
            path.display()
        )
    });
    let changed: Vec<&str> = generated
        .lines()
        .filter(|line| !recorded.lines().any(|r| r == *line))
        .collect();
    let gone: Vec<&str> = recorded
        .lines()
        .filter(|line| !generated.lines().any(|g| g == *line))
        .collect();
    assert!(
        changed.is_empty() && gone.is_empty(),
        "outputs differ from cli/tests/golden/outputs.txt (a physics change on purpose re-records it: DTD_BLESS=1 cargo test --release -p dtd --test golden, and says why in the commit):\nnow:\n{}\nrecorded:\n{}",
        changed.join("\n"),
        gone.join("\n")
    );
}
