//! The model description a user edits: well, string, fluid, friction, rotation, bit and numerics, with
//! the paper's case as the default (SPEC §4). Scenario files and the FMU's parameters
//! both fill this one structure.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::bit::BitConfig;
use crate::drillstring::{DrillString, G105_YIELD_STRENGTH_PA, STEEL_DENSITY_KG_M3, Section};
use crate::error::{Error, Result, require_non_negative};
use crate::fluid::Fluid;
use crate::friction::FrictionConfig;
use crate::integrity::validate_clearance;
use crate::mesh::Mesh;
use crate::rotation::RotationConfig;
use crate::well::{Well, WellConfig};

/// Length of a stand by default: three range-2 joints of about 9.3 m [m].
pub const DEFAULT_STAND_LENGTH_M: f64 = 28.0;

/// The string: inline sections (bit first) or a string-table CSV.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StringConfig {
    /// Sections from the bit up; the top one may leave its length open.
    pub sections: Vec<Section>,
    /// String-table CSV; replaces `sections` when given.
    pub string_file: Option<PathBuf>,
    /// Bit depth [m MD along the well path]; the string hangs from the surface to here.
    /// 0 = at the well's total depth.
    pub bit_depth: f64,
    /// Steel density [kg/m³]: the string displaces linear_mass / steel_density of mud per
    /// length, tool joints included (SPEC §9).
    pub steel_density: f64,
    /// Minimum yield strength of the pipe grade [Pa] (von Mises utilisation).
    pub yield_strength: f64,
    /// Length of one stand [m]: what a connection (the `connection` module) takes off or
    /// adds at the top.
    pub stand_length: f64,
}

impl Default for StringConfig {
    /// One section of the paper's 5-inch drill pipe from the surface to the well's total
    /// depth, steel of 7850 kg/m³, grade G-105.
    fn default() -> Self {
        StringConfig {
            sections: vec![Section::paper_drill_pipe()],
            string_file: None,
            bit_depth: 0.0,
            steel_density: STEEL_DENSITY_KG_M3,
            yield_strength: G105_YIELD_STRENGTH_PA,
            stand_length: DEFAULT_STAND_LENGTH_M,
        }
    }
}

impl StringConfig {
    /// The bit depth in `well` [m MD]: `bit_depth`, or the total depth when it is 0.
    pub fn bit_depth_in(&self, well: &Well) -> Result<f64> {
        require_non_negative("bit_depth", self.bit_depth)?;
        let total = well.total_depth();
        if self.bit_depth == 0.0 {
            Ok(total)
        } else if self.bit_depth <= total {
            Ok(self.bit_depth)
        } else {
            Err(Error::param(
                "bit_depth",
                self.bit_depth,
                &format!(
                    "must not exceed the well's total depth {total} m MD (0 = at total depth)"
                ),
            ))
        }
    }
}

/// Discretisation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Numerics {
    /// Largest segment length Δs [m].
    pub segment_length: f64,
    /// Largest internal time step Δt [s]; must not exceed the CFL limit Δs/c.
    pub max_time_step: f64,
    /// Let the model choose Δt ([`crate::solver::automatic_time_step`]) in place of
    /// `max_time_step`.
    pub automatic_time_step: bool,
}

impl Default for Numerics {
    /// The paper's Δs = 9 m and Δt = 2e-4 s.
    fn default() -> Self {
        Numerics {
            segment_length: 9.0,
            max_time_step: 2e-4,
            automatic_time_step: false,
        }
    }
}

/// Everything that defines a simulation except its inputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct ModelConfig {
    /// Friction law and factors.
    pub friction: FrictionConfig,
    /// Trajectory.
    pub well: WellConfig,
    /// Pipe sections.
    pub string: StringConfig,
    /// Mud.
    pub fluid: Fluid,
    /// Δs and Δt.
    pub numerics: Numerics,
    /// Top drive and torsional damping.
    pub rotation: RotationConfig,
    /// Bit model, rock and mud motor.
    pub bit: BitConfig,
}

/// Fields of the `[model]` tables renamed to their FMU variable's name: (table, old name,
/// name). Scenario files still read the old names, with a warning naming the new one.
pub const RENAMED_FIELDS: [(&str, &str, &str); 3] = [
    ("friction", "model", "friction_model"),
    ("friction", "initial", "initial_friction"),
    ("fluid", "enabled", "fluid_enabled"),
];

/// The warnings for the old names of [`RENAMED_FIELDS`] in the `[model]` table `model` of
/// a scenario file, each starting with the field's dotted name.
pub fn renamed_field_warnings(model: Option<&toml::Table>) -> Vec<String> {
    let mut warnings = Vec::new();
    for (table, old, new) in RENAMED_FIELDS {
        let used = model
            .and_then(|m| m.get(table))
            .and_then(toml::Value::as_table)
            .is_some_and(|t| t.contains_key(old));
        if used {
            warnings.push(format!(
                "{table}.{old} is an old name: write [model.{table}] {new}, the FMU's name (the old one is still read)"
            ));
        }
    }
    warnings
}

/// Segments per smallest radius of curvature and per string length, at least: a segment
/// turns by at most 0.1 rad (its chord is then within θ²/24 < 0.05 % of the arc, and the
/// contact-force fixed point of the static model contracts by μ k Δs / 2 <= 0.1 for μ <= 2),
/// and the string has at least 10 segments (the fundamental axial period of the discrete
/// string is then within 0.1 % of 4L/c).
pub const SEGMENTS_PER_LENGTH_SCALE: f64 = 10.0;

impl ModelConfig {
    /// Discretises the well and string; relative file names resolve against `base`.
    /// Refuses a mesh that does not resolve the well: see [`SEGMENTS_PER_LENGTH_SCALE`].
    pub fn mesh(&self, base: &Path) -> Result<Mesh> {
        self.mesh_with_top(base, 0.0, None)
    }

    /// [`Self::mesh`] of the string with `removed` m of pipe taken off its top since the
    /// start (negative: added), its top section cut into the segments `top` (lengths top
    /// down) if given (a connection's re-meshing, the `connection` module).
    pub fn mesh_with_top(&self, base: &Path, removed: f64, top: Option<&[f64]>) -> Result<Mesh> {
        self.friction.validate()?;
        let well = Well::from_config(&self.well, base)?;
        let bit_depth = self.string.bit_depth_in(&well)? - removed;
        let string = match &self.string.string_file {
            Some(file) => DrillString::from_csv(&base.join(file), bit_depth)?,
            None => DrillString::new(self.string.sections.clone(), bit_depth)?,
        }
        .with_material(self.string.steel_density, self.string.yield_strength)?;
        // Also without mud: the hole bounds the buckled string.
        validate_clearance(string.sections(), self.fluid.hole_diameter)?;
        let ds = self.numerics.segment_length;
        let (curvature, at) = well.max_curvature();
        let longest = (bit_depth / SEGMENTS_PER_LENGTH_SCALE).min(if curvature > 0.0 {
            1.0 / (SEGMENTS_PER_LENGTH_SCALE * curvature)
        } else {
            f64::INFINITY
        });
        if ds > longest {
            let why = if curvature > 0.0 && 1.0 / curvature < bit_depth {
                format!(
                    "the well's smallest radius of curvature, {:.4} m at {at:.1} m MD",
                    1.0 / curvature
                )
            } else {
                format!("the string length, {bit_depth} m")
            };
            return Err(Error::param(
                "segment_length",
                ds,
                &format!(
                    "must be at most {longest:.4} m, a tenth of {why}, so that the mesh resolves the well"
                ),
            ));
        }
        Mesh::with_top_segments(&well, &string, &self.fluid, &self.friction, ds, top)
    }
}
