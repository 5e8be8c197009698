//! Helpers the workspace's tests share across crates: a checked-in file that code
//! generates (a model description, a README table) must be what the code generates now.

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
