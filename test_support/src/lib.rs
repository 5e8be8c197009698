//! Helpers the workspace's tests share across crates: a checked-in file that code
//! generates (a model description, a README table) must be what the code generates now.

pub mod c_header;

use std::path::Path;

/// Checks that the checked-in file `path` reads `generated`, failing with `drift` (what
/// drifted from what, and the command that blesses it) when it does not; with the
/// environment variable `DTD_BLESS` set, writes `generated` to `path` instead.
pub fn check_or_bless(path: &Path, generated: &str, drift: &str) {
    if std::env::var_os("DTD_BLESS").is_some() {
        std::fs::write(path, generated)
            .unwrap_or_else(|e| panic!("{}: cannot bless: {e}", path.display()));
    } else {
        let checked_in = std::fs::read_to_string(path).unwrap_or_default();
        assert!(checked_in == generated, "{drift}");
    }
}

/// Checks that the part of the checked-in file `path` between the line `begin` and the
/// next line `end` reads `generated` (a generated table in a README), failing with
/// `drift` when it does not; with `DTD_BLESS` set, writes `generated` there instead.
pub fn check_or_bless_between(path: &Path, begin: &str, end: &str, generated: &str, drift: &str) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let start = text
        .find(begin)
        .unwrap_or_else(|| panic!("{} has the line {begin:?}", path.display()))
        + begin.len();
    let stop = start
        + text[start..]
            .find(end)
            .unwrap_or_else(|| panic!("{} has the line {end:?} after {begin:?}", path.display()));
    let replaced = format!("{}{generated}{}", &text[..start], &text[stop..]);
    check_or_bless(path, &replaced, drift);
}

/// The files of one FMU (`fmus/<Model>/`) that its declaration generates and that are
/// checked in: its FMI 2.0 and FMI 3.0 `modelDescription.xml` and its table in the
/// README. Each FMU's `tests/fmu_description.rs` checks them through this, so every FMU
/// checks them alike and a failure names the same bless command.
pub struct FmuFiles<'a> {
    /// The FMU's folder (its glue crate's `CARGO_MANIFEST_DIR`).
    pub dir: &'a str,
    /// That folder as the messages name it (`fmus/Drawworks`).
    pub name: &'a str,
    /// The declaration the files come from (`drawworks/src/variables.rs`).
    pub declaration: &'a str,
    /// The glue crate, whose `fmu_description` test blesses the files (`drawworks_fmu`).
    pub package: &'a str,
}

impl FmuFiles<'_> {
    /// The failure message: `what` drifted from the declaration, and how to bless it.
    fn drifted(&self, what: &str) -> String {
        format!(
            "{what} drifted from {}: run `DTD_BLESS=1 cargo test --release -p {} --test fmu_description` and review the diff",
            self.declaration, self.package
        )
    }

    /// Checks (or blesses) the FMU's `modelDescription.xml` against `generated`.
    pub fn check_model_description(&self, generated: &str) {
        self.check_file("modelDescription.xml", generated);
    }

    /// Checks (or blesses) the FMU's FMI 3.0 `fmi3/modelDescription.xml` against `generated`.
    pub fn check_fmi3_model_description(&self, generated: &str) {
        self.check_file("fmi3/modelDescription.xml", generated);
    }

    fn check_file(&self, file: &str, generated: &str) {
        check_or_bless(
            &Path::new(self.dir).join(file),
            generated,
            &self.drifted(&format!("{}/{file}", self.name)),
        );
    }

    /// Checks (or blesses) the README's table of the FMU's variables, `table` (what the
    /// message calls it: `variables table`), against `generated`: the lines between
    /// `<!-- variables table: generated from <declaration> -->` and
    /// `<!-- end of the variables table -->`.
    pub fn check_readme_table(&self, table: &str, generated: &str) {
        check_or_bless_between(
            &Path::new(self.dir).join("../../README.md"),
            &format!(
                "<!-- variables table: generated from {} -->\n",
                self.declaration
            ),
            "<!-- end of the variables table -->\n",
            generated,
            &self.drifted(&format!("README.md's {table}")),
        );
    }
}
