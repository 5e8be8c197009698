//! Engineering bounds on everything the model reads from files (survey, string table,
//! scenario) and on the size of the discretisation, and the bounded reading of input
//! files. Each bound is checked before anything is allocated from the value, so a
//! mistyped number is refused with its file, line and field instead of exhausting the
//! host's memory. The bounds are wide: every real well and string fits well inside.

use std::io::Read;
use std::path::Path;

use crate::error::{Error, Result};

/// Largest measured depth of a well and length of a string [m]. The longest wells
/// drilled reach about 15 km MD (Sakhalin-1 Chayvo Z-42, 2017; Al Shaheen BD-04A
/// 12.3 km); 20 km leaves a third more.
pub const MAX_MEASURED_DEPTH_M: f64 = 20_000.0;

/// Most survey stations in one file: one per metre over a 20 km well. Real surveys have a
/// station every 10-30 m (a few hundred to a few thousand rows).
pub const MAX_SURVEY_STATIONS: usize = 20_000;

/// Azimuths outside ±360° are typing errors (one turn either way covers the 0..360 and
/// the −180..180 conventions) [deg].
pub const MAX_ABS_AZIMUTH_DEG: f64 = 360.0;

/// Sharpest curvature a survey interval may have (dogleg / ΔMD), a 10 m bend radius
/// (5.7°/m, 172°/30 m) [1/m]. Sharper bends stress 2 3/8-in pipe past 600 MPa and 5-in
/// pipe past 1300 MPa in bending alone (E·OD/2R): no drill pipe follows them, and the
/// soft-string model (no bending stiffness) has nothing to say there. Build rates of
/// real wells stay below about 1°/m even in short-radius wells drilled with drill pipe.
pub const MAX_CURVATURE_PER_M: f64 = 0.1;

/// Most pipe sections in a string: a BHA has a few dozen components.
pub const MAX_SECTIONS: usize = 1_000;

/// Smallest pipe outer diameter [m], below ¾-in (19 mm) coiled tubing.
pub const MIN_PIPE_OD_M: f64 = 0.01;

/// Largest pipe outer diameter [m], above a 36-in (0.914 m) conductor run on a string.
pub const MAX_PIPE_OD_M: f64 = 1.0;

/// Smallest linear mass [kg/m], below ¾-in coiled tubing (about 0.5 kg/m).
pub const MIN_LINEAR_MASS_KG_M: f64 = 0.1;

/// Largest linear mass [kg/m], above an 11-in drill collar (445 kg/m) and a 36-in
/// conductor with a 1.5-in wall (820 kg/m).
pub const MAX_LINEAR_MASS_KG_M: f64 = 1_000.0;

/// Range of the apparent density linear mass / steel area [kg/m³]: steel pipe with tool
/// joints is 7 850-9 500, aluminium or composite pipe with steel joints 2 000-4 000. A
/// value outside means an inner diameter or a mass in the wrong unit.
pub const APPARENT_DENSITY_KG_M3: (f64, f64) = (1_000.0, 20_000.0);

/// Range of Young's modulus [Pa]: composite pipe (about 2e10) to above steel (2.07e11).
pub const YOUNG_MODULUS_PA: (f64, f64) = (1e10, 4e11);

/// Range of a section's shear modulus when given [Pa]: for isotropic pipe G = E/(2(1+ν)),
/// between E/3 and E/2 for 0 <= ν < 0.5, so 3.3e9 for the softest Young's modulus (1e10)
/// to 2e11 for the stiffest (4e11); 1e9 leaves room for composite pipe wound for axial
/// stiffness (softer in shear, down to about E/10). Steel 7.96e10, aluminium 2.6e10.
pub const SHEAR_MODULUS_PA: (f64, f64) = (1e9, 2e11);

/// Smallest total flow area of bit nozzles [m²] (0 means no bit): one 7/32-in nozzle, the
/// smallest size made, has 2.4e-5 m²; with it even 0.2 m³/s of the heaviest mud drops a
/// finite 2e11 Pa, which the standpipe rating warning then reports.
pub const MIN_NOZZLE_AREA_M2: f64 = 2e-5;

/// Largest total flow area of bit nozzles [m²]: six 1-1/4-in nozzles (4.7e-3 m², 7.4 in²),
/// beyond the largest bits (26-in bits with 2-3 in² of nozzles); above it the bit drops
/// less than a bar even at the largest pump rate.
pub const MAX_NOZZLE_AREA_M2: f64 = 5e-3;

/// Shortest pipe section [m], below a float sub or a short pup joint (0.3-1 m).
pub const MIN_SECTION_LENGTH_M: f64 = 0.1;

/// Most segments of a mesh (nodes = segments + 1). Memory: about 300 bytes per node in the
/// mesh, state and outputs, so 30 MB per instance at the bound (FMU state snapshots add
/// 25 bytes per node each). Speed: the solver does about 150 million node updates per
/// second on one core, so 100 000 segments (Δs = 0.2 m over 20 km, a CFL step of 4e-5 s)
/// run some 20 times slower than real time; the paper's case has 300.
pub const MAX_SEGMENTS: usize = 100_000;

/// Largest pump rate [m³/s]: 0.2 m³/s = 3200 gal/min, beyond the largest rig pumps
/// (two or three triplex pumps give 1 000-1 500 gal/min).
pub const MAX_PUMP_RATE_M3_S: f64 = 0.2;

/// Largest hook speed [m/s] of a hook profile or the FMU's `hook_velocity`: 10 m/s is
/// beyond any drawworks (the fastest blocks travel about 2 m/s).
pub const MAX_HOOK_SPEED_M_S: f64 = 10.0;

/// Largest weight on bit either way [N]: 5 MN is beyond the weight of any string (and the
/// largest bits are rated some 450 kN) and beyond the pull a stuck bit takes before the
/// pipe parts (5-in S-135 drill pipe yields at 3.1 MN).
pub const MAX_WOB_N: f64 = 5e6;

/// Largest top-drive speed either way [rpm]: top drives turn at most about 250 rpm.
pub const MAX_TOP_DRIVE_RPM: f64 = 1000.0;

/// Largest torque on bit either way [N·m]: bits take at most some 50 kN·m.
pub const MAX_TORQUE_ON_BIT_N_M: f64 = 1e6;

/// Largest node displacement and hole-bottom position of a model state [m, either way]:
/// the hook moves within the deepest well and the string cannot stretch to twice its
/// length. A step that leaves this or the two bounds below fails (the model cannot go on)
/// and a stored state beyond them is refused, so every state a step reaches restores.
pub const MAX_STATE_DISPLACEMENT_M: f64 = 2.0 * MAX_MEASURED_DEPTH_M;

/// Largest node velocity of a model state [m/s]: a steel string at yield moves at about
/// σ_y/(ρ c) = 724 MPa / (7850 kg/m³ × 5100 m/s) = 18 m/s; 1000 m/s is no state of a
/// string that has not parted.
pub const MAX_STATE_NODE_SPEED_M_S: f64 = 1_000.0;

/// Largest node rotary speed of a model state [rad/s]: a hundred times the top drive's
/// range (1000 rpm, 105 rad/s), beyond any stick-slip's peak (about three times the top's)
/// and beyond the whirl of a free bit under the largest torque on bit (1e6 N·m over the
/// impedance of 5-in pipe, some 300 N·m·s/rad: 3300 rad/s).
pub const MAX_STATE_ROTARY_SPEED_RAD_S: f64 = 1e4;

/// Most output samples of a scenario run (duration / output_step): 80 bytes each, so
/// 80 MB of time series, e.g. 2.8 h at 0.01 s.
pub const MAX_OUTPUT_SAMPLES: usize = 1_000_000;

/// Largest input file (scenario, survey, string table) [bytes]: 16 MiB, some 500 000
/// survey rows; real files are a few kB.
pub const MAX_INPUT_FILE_BYTES: u64 = 16 << 20;

/// Reads the regular file `path` whole, refusing anything larger than
/// [`MAX_INPUT_FILE_BYTES`] (also devices and pipes, which never end or block); `what`
/// names the file in messages ("survey", "string table", "scenario").
pub fn read_input_file(path: &Path, what: &str) -> Result<Vec<u8>> {
    let refuse = |message: String| Error::file(path, None, message);
    let meta =
        std::fs::metadata(path).map_err(|e| refuse(format!("cannot open the {what}: {e}")))?;
    if !meta.is_file() {
        return Err(refuse(format!("the {what} is not a regular file")));
    }
    if meta.len() > MAX_INPUT_FILE_BYTES {
        return Err(refuse(format!(
            "the {what} has {} bytes, more than the {MAX_INPUT_FILE_BYTES} allowed",
            meta.len()
        )));
    }
    let file =
        std::fs::File::open(path).map_err(|e| refuse(format!("cannot open the {what}: {e}")))?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    // A file that grows while being read stops at the bound plus one byte.
    file.take(MAX_INPUT_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| refuse(format!("cannot read the {what}: {e}")))?;
    if bytes.len() as u64 > MAX_INPUT_FILE_BYTES {
        return Err(refuse(format!(
            "the {what} has more than the {MAX_INPUT_FILE_BYTES} bytes allowed"
        )));
    }
    Ok(bytes)
}
