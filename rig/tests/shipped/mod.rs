//! The rig scenarios shipped in `scenarios/rig/`, for the rig's tests.

use std::path::Path;

use rig::RigFile;

/// A rig scenario shipped in `scenarios/rig/`.
pub fn rig_scenario(name: &str) -> RigFile {
    let path = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios/rig")).join(name);
    RigFile::load(&path).expect("valid scenario")
}
