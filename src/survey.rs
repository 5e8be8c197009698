//! Survey files read into stations: the bounds every station is checked against (shared
//! by the CSV table of the `well` module and the WITSML reader), and WITSML `trajectory`
//! XML (1.4.1, and 2.0's PascalCase spelling of the same elements) with the `uom` of every
//! value, the tie-in station, and the survey company's own positions (`tvd`, `dispNs`,
//! `dispEw`) kept to check our minimum curvature against.

use std::path::Path;

use nalgebra::Vector3;
use roxmltree::{Document, Node};

use model_kit::Bounded;

use crate::error::{Error, Result};
use crate::limits::{
    MAX_ABS_AZIMUTH_DEG, MAX_CURVATURE_PER_M, MAX_MEASURED_DEPTH_M, MAX_SURVEY_STATIONS,
};
use crate::station::{Station, check_stations, dogleg, positions, tangent};

/// Largest distance [m] between a tie-in station below the surface and the point straight
/// below the wellhead at TVD = MD for the hole above it to be taken as vertical.
const VERTICAL_TIE_IN_TOLERANCE_M: f64 = 0.1;

/// Length units of WITSML `uom` attributes and their size in metres.
const LENGTH_UNITS: &[(&str, f64)] = &[
    ("m", 1.0),
    ("cm", 0.01),
    ("mm", 0.001),
    ("km", 1000.0),
    ("ft", 0.3048),
    ("ftUS", 1200.0 / 3937.0),
    ("in", 0.0254),
];

/// Plane-angle units of WITSML `uom` attributes and their size in radians.
const ANGLE_UNITS: &[(&str, f64)] = &[
    ("rad", 1.0),
    ("mrad", 0.001),
    ("dega", std::f64::consts::PI / 180.0),
    ("gon", std::f64::consts::PI / 200.0),
];

/// The value of a station a refusal concerns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    /// Measured depth.
    Md,
    /// Inclination.
    Inclination,
    /// Azimuth.
    Azimuth,
}

/// Checks `station`, read after `previous` (None: the first), against the bounds of
/// [`crate::limits`]: MD in range, from 0 and strictly increasing, the angles in range,
/// and the bend of the interval it closes; a refusal names the field and says why.
pub fn check_station(
    previous: Option<&Station>,
    station: &Station,
) -> std::result::Result<(), (Field, String)> {
    let (md, inc, az) = (
        station.md,
        station.inclination.to_degrees(),
        station.azimuth.to_degrees(),
    );
    if !(0.0..=MAX_MEASURED_DEPTH_M).contains(&md) {
        return Err((
            Field::Md,
            format!("{} m is outside 0..={MAX_MEASURED_DEPTH_M} m", md.show()),
        ));
    }
    if !(0.0..=180.0).contains(&inc) {
        return Err((
            Field::Inclination,
            format!("{} is outside 0..=180 deg", inc.show()),
        ));
    }
    if az.abs() > MAX_ABS_AZIMUTH_DEG {
        return Err((
            Field::Azimuth,
            format!(
                "{} is outside -{MAX_ABS_AZIMUTH_DEG}..={MAX_ABS_AZIMUTH_DEG} deg",
                az.show()
            ),
        ));
    }
    match previous {
        Some(prev) if md <= prev.md => Err((
            Field::Md,
            format!("{md} m does not increase (previous {} m)", prev.md),
        )),
        Some(prev) => {
            let curvature = dogleg(
                &tangent(prev.inclination, prev.azimuth),
                &tangent(station.inclination, station.azimuth),
            ) / (md - prev.md);
            if curvature > MAX_CURVATURE_PER_M {
                return Err((
                    Field::Md,
                    format!(
                        "the interval from {} m bends {:.3} deg/m, more than the {:.3} deg/m (bend radius {} m) any drill pipe can follow",
                        prev.md,
                        curvature.to_degrees(),
                        MAX_CURVATURE_PER_M.to_degrees(),
                        1.0 / MAX_CURVATURE_PER_M
                    ),
                ));
            }
            Ok(())
        }
        None if md != 0.0 => Err((
            Field::Md,
            format!("the first station must be at MD 0, found {md}"),
        )),
        None => Ok(()),
    }
}

/// Whether the bytes of a survey file are XML (their first non-blank character is `<`).
pub fn is_xml(bytes: &[u8]) -> bool {
    bytes
        .iter()
        .find(|b| !b.is_ascii_whitespace())
        .is_some_and(|&b| b == b'<')
}

/// A WITSML trajectory: its stations from the surface and, per station, the survey
/// company's position (north, east, TVD [m]) where the file gives all three.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// The trajectory's `name`, or empty.
    pub name: String,
    /// Stations from MD 0: the file's, after a surface station when the tie-in lies
    /// straight below the wellhead (the hole above it vertical).
    pub stations: Vec<Station>,
    /// The file's `dispNs`, `dispEw`, `tvd` per station of `stations`.
    pub positions: Vec<Option<Vector3<f64>>>,
}

/// Local name of `node` is `name`, ignoring case (1.4.1 `md`, 2.0 `Md`).
fn named(node: &Node, name: &str) -> bool {
    node.is_element() && node.tag_name().name().eq_ignore_ascii_case(name)
}

/// Reads a WITSML 1.4.1 or 2.0 trajectory (the whole file in `bytes`, read from `path`).
///
/// Every station needs `md`, `incl` and `azi` with a known `uom`; MD must increase from
/// the first station (the tie-in), which must be at the surface or straight below it in
/// vertical hole. A refusal names the file, the line, the station and the field.
pub fn read_witsml(path: &Path, bytes: &[u8]) -> Result<Trajectory> {
    let text = std::str::from_utf8(bytes)
        .map_err(|e| Error::file(path, None, format!("not UTF-8 text: {e}")))?;
    let doc = Document::parse(text).map_err(|e| {
        Error::file(
            path,
            Some(u64::from(e.pos().row)),
            format!("not well-formed XML: {e}"),
        )
    })?;
    let line = |node: &Node| Some(u64::from(doc.text_pos_at(node.range().start).row));
    let trajectories: Vec<Node> = doc
        .descendants()
        .filter(|n| named(n, "trajectory"))
        .collect();
    let trajectory = match trajectories.as_slice() {
        [one] => *one,
        [] => {
            return Err(Error::file(
                path,
                None,
                "no WITSML `trajectory` element (a survey file in XML must be a WITSML 1.4.1 or 2.0 trajectory)",
            ));
        }
        [_, second, ..] => {
            return Err(Error::file(
                path,
                line(second),
                format!(
                    "{} trajectories in one file; give the one to use alone",
                    trajectories.len()
                ),
            ));
        }
    };
    let name = trajectory
        .children()
        .find(|n| named(n, "name"))
        .and_then(|n| n.text())
        .unwrap_or("")
        .trim()
        .to_string();
    let mut stations: Vec<Station> = Vec::new();
    let mut positions = Vec::new();
    let nodes: Vec<Node> = trajectory
        .children()
        .filter(|n| named(n, "trajectoryStation"))
        .collect();
    if nodes.len() > MAX_SURVEY_STATIONS {
        return Err(Error::file(
            path,
            line(&nodes[MAX_SURVEY_STATIONS]),
            format!("more than {MAX_SURVEY_STATIONS} stations"),
        ));
    }
    for (k, node) in nodes.iter().enumerate() {
        let uid = node.attribute("uid").unwrap_or("");
        let station_name = format!("station {} (uid `{uid}`)", k + 1);
        let refuse = |at: &Node, field: &str, message: String| {
            Error::file(
                path,
                line(at),
                format!("{station_name}, `{field}`: {message}"),
            )
        };
        let element = |field: &str| node.children().find(|n| named(n, field)).unwrap_or(*node);
        let value = |field: &str, units: &[(&str, f64)]| -> Result<Option<f64>> {
            let Some(element) = node.children().find(|n| named(n, field)) else {
                return Ok(None);
            };
            let text = element.text().unwrap_or("").trim();
            let number = text
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| refuse(&element, field, format!("`{text}` is not a number")))?;
            let uom = element
                .attribute("uom")
                .ok_or_else(|| refuse(&element, field, "no `uom` attribute".to_string()))?;
            let scale = units
                .iter()
                .find(|(u, _)| *u == uom)
                .map(|(_, s)| *s)
                .ok_or_else(|| {
                    let known: Vec<&str> = units.iter().map(|(u, _)| *u).collect();
                    refuse(
                        &element,
                        field,
                        format!("unknown unit `{uom}` (known: {})", known.join(", ")),
                    )
                })?;
            Ok(Some(number * scale))
        };
        let required = |field: &str, units: &[(&str, f64)]| -> Result<f64> {
            value(field, units)?.ok_or_else(|| refuse(node, field, "missing".to_string()))
        };
        let station = Station {
            md: required("md", LENGTH_UNITS)?,
            inclination: required("incl", ANGLE_UNITS)?,
            azimuth: required("azi", ANGLE_UNITS)?,
        };
        let position = match (
            value("dispNs", LENGTH_UNITS)?,
            value("dispEw", LENGTH_UNITS)?,
            value("tvd", LENGTH_UNITS)?,
        ) {
            (Some(n), Some(e), Some(z)) => Some(Vector3::new(n, e, z)),
            _ => None,
        };
        if stations.is_empty() && station.md > 0.0 {
            // The tie-in below the surface: the model needs the well from the wellhead.
            let below_wellhead = position.is_none_or(|p| {
                (p - Vector3::new(0.0, 0.0, station.md)).norm() <= VERTICAL_TIE_IN_TOLERANCE_M
            });
            if station.inclination != 0.0 || !below_wellhead {
                return Err(refuse(
                    &element("md"),
                    "md",
                    format!(
                        "the trajectory starts at MD {} m (its tie-in), not at the surface, in hole that is not vertical above it; give the stations from the wellhead (the parent wellbore's survey) in the same file",
                        station.md
                    ),
                ));
            }
            stations.push(Station { md: 0.0, ..station });
            positions.push(Some(Vector3::zeros()));
        }
        check_station(stations.last(), &station).map_err(|(field, message)| {
            let field = match field {
                Field::Md => "md",
                Field::Inclination => "incl",
                Field::Azimuth => "azi",
            };
            refuse(&element(field), field, message)
        })?;
        stations.push(station);
        positions.push(position);
    }
    if stations.len() < 2 {
        return Err(Error::file(
            path,
            line(&trajectory),
            format!(
                "{} trajectory station(s); a survey needs at least 2",
                stations.len()
            ),
        ));
    }
    Ok(Trajectory {
        name,
        stations,
        positions,
    })
}

/// Our minimum curvature against the survey company's positions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PositionCheck {
    /// Stations with a position in the file (compared).
    pub stations: usize,
    /// Largest |ours − file's| over those stations: north, east, TVD [m].
    pub largest: Vector3<f64>,
    /// MD of the station with the largest miss on any axis [m].
    pub worst_md: f64,
}

impl Trajectory {
    /// Our minimum-curvature positions of the stations (from the first) against the
    /// file's `dispNs`, `dispEw`, `tvd` at every station that gives all three.
    pub fn position_check(&self) -> Result<PositionCheck> {
        check_stations(&self.stations)?;
        let ours = positions(&self.stations);
        let mut check = PositionCheck {
            stations: 0,
            largest: Vector3::zeros(),
            worst_md: 0.0,
        };
        let mut worst = 0.0;
        for ((station, theirs), mine) in self.stations.iter().zip(&self.positions).zip(&ours) {
            let Some(theirs) = theirs else { continue };
            let miss = (mine - theirs).abs();
            check.stations += 1;
            check.largest = check.largest.sup(&miss);
            if miss.max() > worst {
                worst = miss.max();
                check.worst_md = station.md;
            }
        }
        Ok(check)
    }
}
