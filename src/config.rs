//! The model description a user edits: well, string, fluid, friction and numerics, with
//! the paper's case as the default (SPEC §4). Scenario files and the FMU's parameters
//! both fill this one structure.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::drillstring::{DrillString, Section};
use crate::error::{Error, Result, require_positive};
use crate::fluid::Fluid;
use crate::friction::FrictionConfig;
use crate::mesh::Mesh;
use crate::solver::Simulation;
use crate::well::{Well, WellConfig};

/// The string: inline sections (bit first) or a string-table CSV.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StringConfig {
    /// Sections from the bit up; the top one may leave its length open.
    pub sections: Vec<Section>,
    /// String-table CSV; replaces `sections` when given.
    pub string_file: Option<PathBuf>,
}

impl Default for StringConfig {
    /// One section of the paper's 5-inch drill pipe from bit to surface.
    fn default() -> Self {
        StringConfig {
            sections: vec![Section::paper_drill_pipe()],
            string_file: None,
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
}

impl Default for Numerics {
    /// The paper's Δs = 9 m and Δt = 2e-4 s.
    fn default() -> Self {
        Numerics {
            segment_length: 9.0,
            max_time_step: 2e-4,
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
}

impl ModelConfig {
    /// Discretises the well and string; relative file names resolve against `base`.
    pub fn mesh(&self, base: &Path) -> Result<Mesh> {
        let well = Well::from_config(&self.well, base)?;
        let bit_depth = well.total_depth();
        let string = match &self.string.string_file {
            Some(file) => DrillString::from_csv(&base.join(file), bit_depth)?,
            None => DrillString::new(self.string.sections.clone(), bit_depth)?,
        };
        if self.fluid.enabled {
            for s in string.sections() {
                if s.od >= self.fluid.hole_diameter {
                    return Err(Error::param(
                        "hole_diameter",
                        self.fluid.hole_diameter,
                        &format!("must exceed the pipe OD {} m of `{}`", s.od, s.name),
                    ));
                }
            }
        }
        Mesh::new(&well, &string, &self.fluid, self.numerics.segment_length)
    }

    /// Validates everything and builds the simulation at its initial static equilibrium.
    pub fn build(&self, base: &Path, initial_wob: f64) -> Result<Simulation> {
        self.friction.validate()?;
        require_positive("max_time_step", self.numerics.max_time_step)?;
        let mesh = self.mesh(base)?;
        if self.numerics.max_time_step > mesh.cfl_limit {
            return Err(Error::TimeStepAboveCfl {
                requested: self.numerics.max_time_step,
                limit: mesh.cfl_limit,
            });
        }
        Simulation::new(
            mesh,
            self.friction.clone(),
            self.numerics.max_time_step,
            initial_wob,
        )
    }
}
