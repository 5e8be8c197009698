//! The drill string: pipe sections listed from the bit up (collars, HWDP, drill pipe),
//! each with its diameters, linear mass, elastic constants and length.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, require_positive};

/// Steel Young's modulus used by default [Pa].
pub const STEEL_YOUNG_MODULUS_PA: f64 = 2.07e11;
/// Steel Poisson ratio used by default [1].
pub const STEEL_POISSON_RATIO: f64 = 0.3;
/// One inch [m].
pub const INCH_M: f64 = 0.0254;

/// One pipe section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Section {
    /// Label (e.g. "drill pipe").
    #[serde(default)]
    pub name: String,
    /// Outer diameter [m].
    pub od: f64,
    /// Inner diameter [m].
    pub id: f64,
    /// Mass per length in air, tool joints included [kg/m].
    pub linear_mass: f64,
    /// Young's modulus [Pa].
    pub young_modulus: f64,
    /// Poisson ratio [1].
    pub poisson_ratio: f64,
    /// Length [m]; `None` (only for the topmost section) = whatever reaches the surface.
    pub length: Option<f64>,
}

impl Section {
    /// The paper's 5-inch drill pipe (29.05 kg/m; ID 4.276 in of 19.5 lb/ft pipe).
    pub fn paper_drill_pipe() -> Self {
        Section {
            name: "5 in drill pipe".into(),
            od: 5.0 * INCH_M,
            id: 4.276 * INCH_M,
            linear_mass: 29.05,
            young_modulus: STEEL_YOUNG_MODULUS_PA,
            poisson_ratio: STEEL_POISSON_RATIO,
            length: None,
        }
    }

    /// Steel cross-section area A_s [m²].
    pub fn steel_area(&self) -> f64 {
        std::f64::consts::FRAC_PI_4 * (self.od * self.od - self.id * self.id)
    }

    /// Checks the section's numbers; `what` names it in messages.
    fn validate(&self, what: &str) -> Result<()> {
        require_positive(&format!("{what}.od"), self.od)?;
        if !(self.id.is_finite() && self.id >= 0.0 && self.id < self.od) {
            return Err(Error::param(
                &format!("{what}.id"),
                self.id,
                &format!("must be >= 0 and below the OD {}", self.od),
            ));
        }
        require_positive(&format!("{what}.linear_mass"), self.linear_mass)?;
        require_positive(&format!("{what}.young_modulus"), self.young_modulus)?;
        if !(self.poisson_ratio.is_finite() && (0.0..0.5).contains(&self.poisson_ratio)) {
            return Err(Error::param(
                &format!("{what}.poisson_ratio"),
                self.poisson_ratio,
                "must be in [0, 0.5)",
            ));
        }
        if let Some(length) = self.length {
            require_positive(&format!("{what}.length"), length)?;
        }
        Ok(())
    }
}

/// A drill string: sections from the bit up, lengths resolved to reach the surface.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DrillString {
    sections: Vec<Section>,
}

impl DrillString {
    /// Builds a string of `sections` (bit first) whose total length is `bit_depth`.
    ///
    /// The topmost section may leave its length open; it then takes what remains.
    pub fn new(sections: Vec<Section>, bit_depth: f64) -> Result<Self> {
        if sections.is_empty() {
            return Err(Error::param(
                "string",
                "no sections",
                "needs at least one section",
            ));
        }
        let last = sections.len() - 1;
        for (i, s) in sections.iter().enumerate() {
            s.validate(&format!("section {} ({})", i + 1, s.name))?;
            if s.length.is_none() && i != last {
                return Err(Error::param(
                    &format!("section {} ({}).length", i + 1, s.name),
                    "empty",
                    "only the topmost section may leave its length open",
                ));
            }
        }
        let fixed: f64 = sections.iter().filter_map(|s| s.length).sum();
        let mut sections = sections;
        match sections[last].length {
            None if fixed < bit_depth => sections[last].length = Some(bit_depth - fixed),
            None => {
                return Err(Error::param(
                    "string length",
                    fixed,
                    &format!(
                        "the sections below the top one already exceed the bit depth {bit_depth} m"
                    ),
                ));
            }
            Some(_) if (fixed - bit_depth).abs() > 1e-3 => {
                return Err(Error::param(
                    "string length",
                    fixed,
                    &format!(
                        "must equal the bit depth {bit_depth} m (or leave the top section's length empty)"
                    ),
                ));
            }
            Some(_) => {}
        }
        Ok(DrillString { sections })
    }

    /// Reads a string table CSV with header
    /// `name,od,id,linear_mass,young_modulus,poisson_ratio,length` (SI units, bit first).
    pub fn from_csv(path: &Path, bit_depth: f64) -> Result<Self> {
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_path(path)
            .map_err(|e| Error::file(path, None, format!("cannot open string table: {e}")))?;
        let mut sections = Vec::new();
        for record in reader.deserialize::<Section>() {
            let section = record.map_err(|e| {
                let line = e.position().map(|p| p.line());
                let message = match e.kind() {
                    csv::ErrorKind::Deserialize { err, .. } => format!(
                        "field `{}`: {} (columns: name,od,id,linear_mass,young_modulus,poisson_ratio,length in SI units)",
                        err.field()
                            .and_then(|f| reader_header(path, f as usize))
                            .unwrap_or_else(|| "?".into()),
                        err.kind()
                    ),
                    _ => e.to_string(),
                };
                Error::file(path, line, message)
            })?;
            sections.push(section);
        }
        DrillString::new(sections, bit_depth).map_err(|e| Error::file(path, None, e.to_string()))
    }

    /// The sections, bit first.
    pub fn sections(&self) -> &[Section] {
        &self.sections
    }
}

fn reader_header(path: &Path, index: usize) -> Option<String> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_path(path)
        .ok()?;
    reader.headers().ok()?.get(index).map(str::to_string)
}
