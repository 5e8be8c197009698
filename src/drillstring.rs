//! The drill string: pipe sections listed from the bit up (collars, HWDP, drill pipe),
//! each with its diameters, linear mass, elastic constants and length.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, require_positive, require_within};
use crate::limits::{
    APPARENT_DENSITY_KG_M3, MAX_LINEAR_MASS_KG_M, MAX_MEASURED_DEPTH_M, MAX_PIPE_OD_M,
    MAX_SECTIONS, MIN_LINEAR_MASS_KG_M, MIN_PIPE_OD_M, MIN_SECTION_LENGTH_M, SHEAR_MODULUS_PA,
    YOUNG_MODULUS_PA, read_input_file,
};
use model_kit::units::INCH_M;

/// Steel Young's modulus used by default [Pa].
pub const STEEL_YOUNG_MODULUS_PA: f64 = 2.07e11;
/// Steel Poisson ratio used by default [1].
pub const STEEL_POISSON_RATIO: f64 = 0.3;
/// Density of steel used by default [kg/m³] (carbon and low-alloy steel, as T&D programs
/// buoy the string with it).
pub const STEEL_DENSITY_KG_M3: f64 = 7850.0;
/// Minimum yield strength of API grade G-105 drill pipe, 105 000 psi [Pa] (API Spec 5DP,
/// Table C.4), the default grade (the paper names none).
pub const G105_YIELD_STRENGTH_PA: f64 = 105_000.0 * model_kit::units::PA_PER_PSI;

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
    /// Shear modulus G [Pa]; `None`: G = E / (2 (1 + ν)) (SPEC §6).
    #[serde(default)]
    pub shear_modulus: Option<f64>,
    /// Contact radius r_c where the section touches the wall [m]: the tool-joint OD / 2
    /// where joints touch; `None`: the pipe OD / 2 (SPEC §6).
    #[serde(default)]
    pub contact_radius: Option<f64>,
    /// Polar moment J of the torsional field [m⁴] where it is not the pipe body's (an
    /// equivalent section standing for a BHA of several components); `None`: the body's
    /// π (OD⁴ − ID⁴) / 32. Stresses always take the body's.
    #[serde(default)]
    pub polar_moment: Option<f64>,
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
            shear_modulus: None,
            contact_radius: None,
            polar_moment: None,
        }
    }

    /// Shear modulus G [Pa]: as given, else E / (2 (1 + ν)).
    pub fn shear_modulus(&self) -> f64 {
        self.shear_modulus
            .unwrap_or(self.young_modulus / (2.0 * (1.0 + self.poisson_ratio)))
    }

    /// Contact radius r_c [m]: as given, else OD / 2.
    pub fn contact_radius(&self) -> f64 {
        self.contact_radius.unwrap_or(0.5 * self.od)
    }

    /// Polar mass moment of inertia per length ρ_s J [kg·m]. The steel density is the one
    /// the axial field uses (linear mass / A_s, tool joints included), so the torsional
    /// wave speed is sqrt(G A_s / linear mass).
    pub fn polar_inertia_per_length(&self) -> f64 {
        self.linear_mass * self.torsional_polar_moment() / self.steel_area()
    }

    /// Polar moment J of the torsional field [m⁴]: as given, else the body's.
    pub fn torsional_polar_moment(&self) -> f64 {
        self.polar_moment.unwrap_or_else(|| self.polar_moment())
    }

    /// Steel cross-section area A_s of the pipe body [m²].
    pub fn steel_area(&self) -> f64 {
        std::f64::consts::FRAC_PI_4 * (self.od * self.od - self.id * self.id)
    }

    /// Volume of mud the pipe displaces per length, tool joints included [m²]: its mass
    /// per length over the steel density (SPEC §9; the body area A_s misses the joints).
    pub fn displaced_area(&self, steel_density: f64) -> f64 {
        self.linear_mass / steel_density
    }

    /// Second moment of area of the pipe body I = π (OD⁴ − ID⁴) / 64 [m⁴].
    pub fn moment_of_inertia(&self) -> f64 {
        std::f64::consts::PI * (self.od.powi(4) - self.id.powi(4)) / 64.0
    }

    /// Polar moment of area of the pipe body J = π (OD⁴ − ID⁴) / 32 [m⁴].
    pub fn polar_moment(&self) -> f64 {
        2.0 * self.moment_of_inertia()
    }

    /// Checks the section's numbers against the bounds of [`crate::limits`]; `what`
    /// names it in messages.
    fn validate(&self, what: &str) -> Result<()> {
        let name = |field: &str| format!("{what}.{field}");
        require_within(&name("od"), self.od, (MIN_PIPE_OD_M, MAX_PIPE_OD_M), "m")?;
        if !(self.id.is_finite() && self.id >= 0.0 && self.id < self.od) {
            return Err(Error::param(
                &name("id"),
                self.id,
                &format!("must be >= 0 and below the OD {} m", self.od),
            ));
        }
        require_within(
            &name("linear_mass"),
            self.linear_mass,
            (MIN_LINEAR_MASS_KG_M, MAX_LINEAR_MASS_KG_M),
            "kg/m",
        )?;
        let density = self.linear_mass / self.steel_area();
        let (low, high) = APPARENT_DENSITY_KG_M3;
        if !(low..=high).contains(&density) {
            return Err(Error::param(
                &name("linear_mass"),
                self.linear_mass,
                &format!(
                    "over the steel area of OD {} m and ID {} m it gives {} kg/m3, outside {low}..={high} kg/m3 (steel pipe with tool joints: 7850-9500): is a diameter or the mass in another unit?",
                    self.od,
                    self.id,
                    crate::error::number(density)
                ),
            ));
        }
        require_within(
            &name("young_modulus"),
            self.young_modulus,
            YOUNG_MODULUS_PA,
            "Pa",
        )?;
        if !(self.poisson_ratio.is_finite() && (0.0..0.5).contains(&self.poisson_ratio)) {
            return Err(Error::param(
                &name("poisson_ratio"),
                self.poisson_ratio,
                "must be in [0, 0.5)",
            ));
        }
        if let Some(length) = self.length {
            require_within(
                &name("length"),
                length,
                (MIN_SECTION_LENGTH_M, MAX_MEASURED_DEPTH_M),
                "m",
            )?;
        }
        if let Some(g) = self.shear_modulus {
            require_within(&name("shear_modulus"), g, SHEAR_MODULUS_PA, "Pa")?;
        }
        if let Some(j) = self.polar_moment {
            // From a pencil (a 1 cm rod) to a 1.5 m solid shaft, beyond any string.
            require_within(&name("polar_moment"), j, (1e-9, 0.5), "m4")?;
        }
        if let Some(r) = self.contact_radius {
            require_within(
                &name("contact_radius"),
                r,
                (0.5 * MIN_PIPE_OD_M, MAX_PIPE_OD_M),
                "m",
            )?;
        }
        Ok(())
    }
}

/// A drill string: sections from the bit up, lengths resolved to reach the surface.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DrillString {
    sections: Vec<Section>,
    steel_density: f64,
    yield_strength: f64,
}

impl DrillString {
    /// Builds a string of `sections` (bit first) whose total length is `bit_depth`.
    ///
    /// The topmost section may leave its length open; it then takes what remains (at
    /// least [`MIN_SECTION_LENGTH_M`]).
    pub fn new(sections: Vec<Section>, bit_depth: f64) -> Result<Self> {
        if sections.is_empty() || sections.len() > MAX_SECTIONS {
            return Err(Error::param(
                "string",
                format!("{} sections", sections.len()),
                &format!("needs 1..={MAX_SECTIONS} sections"),
            ));
        }
        require_within(
            "string length (bit depth)",
            bit_depth,
            (MIN_SECTION_LENGTH_M, MAX_MEASURED_DEPTH_M),
            "m",
        )?;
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
            None if fixed + MIN_SECTION_LENGTH_M <= bit_depth => {
                sections[last].length = Some(bit_depth - fixed)
            }
            None => {
                return Err(Error::param(
                    "string length",
                    fixed,
                    &format!(
                        "the sections below the top one leave less than {MIN_SECTION_LENGTH_M} m of the bit depth {bit_depth} m to the top one"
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
        Ok(DrillString {
            sections,
            steel_density: STEEL_DENSITY_KG_M3,
            yield_strength: G105_YIELD_STRENGTH_PA,
        })
    }

    /// The same string of steel of density `steel_density` [kg/m³] (default 7850) and
    /// minimum yield strength `yield_strength` [Pa] (default grade G-105).
    pub fn with_material(mut self, steel_density: f64, yield_strength: f64) -> Result<Self> {
        require_positive("steel_density", steel_density)?;
        require_positive("yield_strength", yield_strength)?;
        self.steel_density = steel_density;
        self.yield_strength = yield_strength;
        Ok(self)
    }

    /// Minimum yield strength of the pipe grade [Pa].
    pub fn yield_strength(&self) -> f64 {
        self.yield_strength
    }

    /// Steel density that sets the displaced volume [kg/m³].
    pub fn steel_density(&self) -> f64 {
        self.steel_density
    }

    /// Reads a string table CSV with header
    /// `name,od,id,linear_mass,young_modulus,poisson_ratio,length` (SI units, bit first).
    ///
    /// Every row is checked against the bounds of [`crate::limits`] as it is read, so a
    /// refusal names the line and the column.
    pub fn from_csv(path: &Path, bit_depth: f64) -> Result<Self> {
        let bytes = read_input_file(path, "string table")?;
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_reader(bytes.as_slice());
        let headers = reader
            .headers()
            .map_err(|e| Error::file(path, Some(1), format!("cannot read header: {e}")))?
            .clone();
        let mut sections = Vec::new();
        for record in reader.records() {
            let record = record.map_err(|e| {
                let line = e.position().map(|p| p.line());
                Error::file(path, line, format!("malformed row: {e}"))
            })?;
            let line = record.position().map(|p| p.line());
            if sections.len() == MAX_SECTIONS {
                return Err(Error::file(
                    path,
                    line,
                    format!("more than {MAX_SECTIONS} sections"),
                ));
            }
            let section: Section = record.deserialize(Some(&headers)).map_err(|e| {
                let message = match e.kind() {
                    csv::ErrorKind::Deserialize { err, .. } => format!(
                        "field `{}`: {} (columns: name,od,id,linear_mass,young_modulus,poisson_ratio,length and optionally shear_modulus,contact_radius,polar_moment, in SI units)",
                        err.field()
                            .and_then(|f| headers.get(f as usize))
                            .unwrap_or("?"),
                        err.kind()
                    ),
                    _ => e.to_string(),
                };
                Error::file(path, line, message)
            })?;
            section
                .validate(&format!(
                    "section {} ({})",
                    sections.len() + 1,
                    section.name
                ))
                .map_err(|e| Error::file(path, line, e.to_string()))?;
            sections.push(section);
        }
        DrillString::new(sections, bit_depth).map_err(|e| Error::file(path, None, e.to_string()))
    }

    /// The sections, bit first.
    pub fn sections(&self) -> &[Section] {
        &self.sections
    }
}
