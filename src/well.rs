//! Well trajectory: the paper's profile or a survey table, interpolated by the
//! minimum-curvature method, giving per measured depth the unit tangent t, the curvature
//! vector κ = dt/ds and the inclination φ.
//!
//! Axes: x north, y east, z **down**. Between two survey stations the minimum-curvature
//! method puts the well on a circular arc, so the tangent is the spherical interpolation
//! of the two station tangents and |κ| = dogleg / ΔMD.
//!
//! Only quantities that stay well defined as the dogleg goes to zero leave this module:
//! t and κ (κ → 0 continuously in straight hole). A Frenet normal κ/|κ| does not, and is
//! never formed: the dogleg is taken as atan2(|t₁ × t₂|, t₁ · t₂), accurate down to the
//! rounding of the tangents, where acos(t₁ · t₂) of two equal tangents at an azimuth other
//! than 0 returns ~1e-8 rad and turned straight hole into a garbage "arc" (issue 13).

use std::path::{Path, PathBuf};

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, require_non_negative, require_positive};
use crate::limits::{MAX_SURVEY_STATIONS, read_input_file};
use crate::station::{SMALL_DOGLEG_RAD, Station, check_stations, dogleg, positions, tangent};
use crate::survey::{self, Field};

/// Which well: the paper's profile (vertical to the kick-off, constant-radius build, hold
/// to TD) or, when `survey_file` is given, a survey table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WellConfig {
    /// Kick-off depth [m MD].
    pub kop_depth: f64,
    /// Radius of the build section [m].
    pub build_radius: f64,
    /// Inclination at the end of the build [rad]; degrees in files.
    #[serde(rename = "final_inclination_deg", with = "degrees")]
    pub final_inclination: f64,
    /// Azimuth of the build and hold [rad]; degrees in files.
    #[serde(rename = "azimuth_deg", with = "degrees")]
    pub azimuth: f64,
    /// Total (measured) depth of the hole [m]; it may end inside the build. The bit hangs
    /// at the string's `bit_depth` (by default here).
    pub total_depth: f64,
    /// Survey file (CSV of MD, inclination, azimuth, or WITSML trajectory XML); replaces
    /// the profile when given.
    pub survey_file: Option<PathBuf>,
}

/// Serde helper: an angle stored in radians, written in degrees.
mod degrees {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(rad: &f64, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_f64(rad.to_degrees())
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        f64::deserialize(d).map(f64::to_radians)
    }
}

impl Default for WellConfig {
    /// The paper's well: KOP 1000 m, R = 300 m, 90°, TD 2700 m MD.
    fn default() -> Self {
        WellConfig {
            kop_depth: 1000.0,
            build_radius: 300.0,
            final_inclination: std::f64::consts::FRAC_PI_2,
            azimuth: 0.0,
            total_depth: 2700.0,
            survey_file: None,
        }
    }
}

/// Local geometry of the well at one measured depth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Inclination φ [rad].
    pub inclination: f64,
    /// Unit tangent t, pointing down the hole (x north, y east, z down).
    pub tangent: Vector3<f64>,
    /// Curvature vector κ = dt/ds [1/m]: |κ| is the curvature k, zero in straight hole.
    pub curvature_vector: Vector3<f64>,
}

impl Frame {
    /// Curvature k = |κ| [1/m].
    pub fn curvature(&self) -> f64 {
        self.curvature_vector.norm()
    }
}

/// A well trajectory as survey stations joined by minimum-curvature arcs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Well {
    stations: Vec<Station>,
}

/// sin(x d) / sin(d) for x in [0, 1], continuous down to d = 0 (where it is x).
fn arc_weight(x: f64, dogleg: f64) -> f64 {
    if dogleg < SMALL_DOGLEG_RAD {
        x * (1.0 + (dogleg * dogleg) * (1.0 - x * x) / 6.0)
    } else {
        (x * dogleg).sin() / dogleg.sin()
    }
}

impl Well {
    /// Builds a well from stations (MD strictly increasing from 0).
    pub fn from_stations(stations: Vec<Station>) -> Result<Self> {
        check_stations(&stations)?;
        Ok(Well { stations })
    }

    /// The survey file of `config` (relative to `base`) if it names one, else its profile.
    pub fn from_config(config: &WellConfig, base: &Path) -> Result<Self> {
        match &config.survey_file {
            Some(file) => Well::from_survey_file(&base.join(file)),
            None => Well::from_profile(config),
        }
    }

    /// The paper's profile as up to four stations: surface, kick-off, end of build, TD
    /// (a TD inside the build ends the hole there).
    pub fn from_profile(p: &WellConfig) -> Result<Self> {
        require_non_negative("kop_depth", p.kop_depth)?;
        require_positive("build_radius", p.build_radius)?;
        require_positive("total_depth", p.total_depth)?;
        if !(p.final_inclination.is_finite()
            && p.final_inclination >= 0.0
            && p.final_inclination <= std::f64::consts::PI)
        {
            return Err(Error::param(
                "final_inclination",
                p.final_inclination,
                "must be in [0, pi] rad",
            ));
        }
        if !p.azimuth.is_finite() {
            return Err(Error::param("azimuth", p.azimuth, "must be finite"));
        }
        // A total depth above the end of the build ends the hole inside the build (or,
        // above the kick-off, in the vertical), at the inclination reached there.
        let end_of_build = p.kop_depth + p.build_radius * p.final_inclination;
        let inclination_at =
            |md: f64| ((md - p.kop_depth) / p.build_radius).clamp(0.0, p.final_inclination);
        let mut stations = vec![Station {
            md: 0.0,
            inclination: 0.0,
            azimuth: p.azimuth,
        }];
        for md in [p.kop_depth, end_of_build, p.total_depth] {
            let md = md.min(p.total_depth);
            if md > stations.last().expect("one station").md {
                stations.push(Station {
                    md,
                    inclination: inclination_at(md),
                    azimuth: p.azimuth,
                });
            }
        }
        Well::from_stations(stations)
    }

    /// Reads a survey file: WITSML `trajectory` XML when its first non-blank character is
    /// `<` ([`survey::read_witsml`]), else a CSV table ([`Well::from_survey_csv`]).
    pub fn from_survey_file(path: &Path) -> Result<Self> {
        let bytes = read_input_file(path, "survey")?;
        if survey::is_xml(&bytes) {
            let trajectory = survey::read_witsml(path, &bytes)?;
            Well::from_stations(trajectory.stations)
                .map_err(|e| Error::file(path, None, e.to_string()))
        } else {
            Well::survey_csv(path, &bytes)
        }
    }

    /// Reads a survey CSV: a header, then MD [m], inclination [deg], azimuth [deg].
    ///
    /// Every row is checked against the bounds of [`crate::limits`] as it is read (MD,
    /// angles, the curvature of the interval it closes, the number of stations), so a
    /// refusal names the line and the column.
    pub fn from_survey_csv(path: &Path) -> Result<Self> {
        Well::survey_csv(path, &read_input_file(path, "survey")?)
    }

    /// The survey CSV `bytes` read from `path` (see [`Well::from_survey_csv`]).
    fn survey_csv(path: &Path, bytes: &[u8]) -> Result<Self> {
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_reader(bytes);
        let headers = reader
            .headers()
            .map_err(|e| Error::file(path, Some(1), format!("cannot read header: {e}")))?
            .clone();
        let expected = ["md", "inc", "az"];
        if headers.len() < 3
            || !headers
                .iter()
                .zip(expected)
                .all(|(h, e)| h.to_ascii_lowercase().starts_with(e))
        {
            return Err(Error::file(
                path,
                Some(1),
                format!(
                    "header must name the columns md, inclination, azimuth (MD in m, angles in deg); found `{}`",
                    headers.iter().collect::<Vec<_>>().join(",")
                ),
            ));
        }
        let mut stations: Vec<Station> = Vec::new();
        for record in reader.records() {
            let record = record.map_err(|e| {
                let line = e.position().map(|p| p.line());
                Error::file(path, line, format!("malformed row: {e}"))
            })?;
            let line = record.position().map(|p| p.line());
            let refuse = |column: usize, message: String| {
                Error::file(
                    path,
                    line,
                    format!("field `{}`: {message}", &headers[column]),
                )
            };
            if stations.len() == MAX_SURVEY_STATIONS {
                return Err(Error::file(
                    path,
                    line,
                    format!("more than {MAX_SURVEY_STATIONS} stations"),
                ));
            }
            let field = |i: usize| -> Result<f64> {
                let text = record.get(i).unwrap_or("");
                text.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| refuse(i, format!("`{text}` is not a number")))
            };
            let station = Station {
                md: field(0)?,
                inclination: field(1)?.to_radians(),
                azimuth: field(2)?.to_radians(),
            };
            survey::check_station(stations.last(), &station).map_err(|(f, message)| {
                let column = match f {
                    Field::Md => 0,
                    Field::Inclination => 1,
                    Field::Azimuth => 2,
                };
                refuse(column, message)
            })?;
            stations.push(station);
        }
        Well::from_stations(stations).map_err(|e| Error::file(path, None, e.to_string()))
    }

    /// The survey stations, from MD 0.
    pub fn stations(&self) -> &[Station] {
        &self.stations
    }

    /// Position of every station by the minimum-curvature method [m]: north, east and TVD
    /// from the first station ([`positions`]).
    pub fn station_positions(&self) -> Vec<Vector3<f64>> {
        positions(&self.stations)
    }

    /// Measured depth of the last station [m].
    pub fn total_depth(&self) -> f64 {
        self.stations.last().expect("validated: >= 2 stations").md
    }

    /// Largest curvature between two stations [1/m] (dogleg / ΔMD) and the MD where that
    /// interval starts [m]; (0, 0) for a straight well.
    pub fn max_curvature(&self) -> (f64, f64) {
        self.stations
            .windows(2)
            .map(|w| {
                let (a, b) = (
                    tangent(w[0].inclination, w[0].azimuth),
                    tangent(w[1].inclination, w[1].azimuth),
                );
                (
                    a.dot(&b).clamp(-1.0, 1.0).acos() / (w[1].md - w[0].md),
                    w[0].md,
                )
            })
            .fold((0.0, 0.0), |best, k| if k.0 > best.0 { k } else { best })
    }

    /// Angle the well turns through between measured depths `from` ≤ `to` [rad]: ∫ |κ| ds,
    /// each minimum-curvature arc's dogleg times the share of the arc in [`from`, `to`].
    pub fn turning_between(&self, from: f64, to: f64) -> f64 {
        self.stations
            .windows(2)
            .filter(|w| to > w[0].md && from < w[1].md)
            .map(|w| {
                let inside = to.min(w[1].md) - from.max(w[0].md);
                let (a, b) = (
                    tangent(w[0].inclination, w[0].azimuth),
                    tangent(w[1].inclination, w[1].azimuth),
                );
                dogleg(&a, &b) * (inside / (w[1].md - w[0].md))
            })
            .sum()
    }

    /// Minimum-curvature geometry at measured depth `md` (clamped to the well).
    pub fn frame_at(&self, md: f64) -> Frame {
        let md = md.clamp(0.0, self.total_depth());
        let j = self
            .stations
            .windows(2)
            .position(|w| md <= w[1].md)
            .unwrap_or(self.stations.len() - 2);
        let (a, b) = (self.stations[j], self.stations[j + 1]);
        let (t1, t2) = (
            tangent(a.inclination, a.azimuth),
            tangent(b.inclination, b.azimuth),
        );
        let dogleg = dogleg(&t1, &t2);
        let length = b.md - a.md;
        let x = (md - a.md) / length;
        // Arc: t(x) = (t₁ sin((1−x)d) + t₂ sin(x d)) / sin d, and its derivative
        // dt/ds = (d/ΔMD) (t₂ cos(x d) − t₁ cos((1−x)d)) / sin d; d / sin d → 1 as d → 0.
        let t = t1 * arc_weight(1.0 - x, dogleg) + t2 * arc_weight(x, dogleg);
        let t = t / t.norm();
        let d_over_sin = if dogleg < SMALL_DOGLEG_RAD {
            1.0 + dogleg * dogleg / 6.0
        } else {
            dogleg / dogleg.sin()
        };
        let curvature_vector =
            (t2 * (x * dogleg).cos() - t1 * ((1.0 - x) * dogleg).cos()) * (d_over_sin / length);
        // Keep κ exactly normal to t (it is, up to rounding, on the arc).
        let curvature_vector = curvature_vector - t * t.dot(&curvature_vector);
        Frame {
            inclination: t.z.clamp(-1.0, 1.0).acos(),
            tangent: t,
            curvature_vector,
        }
    }
}
