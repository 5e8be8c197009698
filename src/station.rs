//! Survey stations and the minimum-curvature arc between two (axes: x north, y east,
//! z down): the tangent at a station, the dogleg of an interval, the positions of the
//! stations; what the well and the survey file readers (the modules `well` and `survey`,
//! both above this one) share.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// Dogleg below which sin(x d)/sin(d) is taken from its Taylor series [rad] (the error of
/// the series, O(d⁴), is below rounding there).
pub(crate) const SMALL_DOGLEG_RAD: f64 = 1e-4;

/// One survey station.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Station {
    /// Measured depth [m].
    pub md: f64,
    /// Inclination from vertical [rad].
    pub inclination: f64,
    /// Azimuth from north [rad].
    pub azimuth: f64,
}

/// Unit tangent (north, east, down) at `inclination` and `azimuth` [rad].
pub(crate) fn tangent(inclination: f64, azimuth: f64) -> Vector3<f64> {
    Vector3::new(
        inclination.sin() * azimuth.cos(),
        inclination.sin() * azimuth.sin(),
        inclination.cos(),
    )
}

/// Angle between two unit tangents [rad], as atan2(|t₁ × t₂|, t₁ · t₂).
pub(crate) fn dogleg(t1: &Vector3<f64>, t2: &Vector3<f64>) -> f64 {
    t1.cross(t2).norm().atan2(t1.dot(t2))
}

/// Checks that `stations` make a well: at least two, the first at MD 0, MD strictly
/// increasing.
pub fn check_stations(stations: &[Station]) -> Result<()> {
    if stations.len() < 2 {
        return Err(Error::param(
            "survey",
            format!("{} stations", stations.len()),
            "needs at least 2 stations",
        ));
    }
    if stations[0].md != 0.0 {
        return Err(Error::param(
            "survey md",
            stations[0].md,
            "the first station must be at MD 0 (surface)",
        ));
    }
    for pair in stations.windows(2) {
        if pair[1].md.partial_cmp(&pair[0].md) != Some(std::cmp::Ordering::Greater) {
            return Err(Error::param(
                "survey md",
                pair[1].md,
                "measured depths must increase strictly",
            ));
        }
    }
    Ok(())
}

/// Position of every station by the minimum-curvature method [m]: north, east and TVD
/// from the first station (each interval an arc: the mean of its end tangents times
/// ΔMD and the ratio factor tan(d/2) / (d/2), 1 + d²/12 for small doglegs d).
pub fn positions(stations: &[Station]) -> Vec<Vector3<f64>> {
    let mut position = Vector3::zeros();
    let mut out = vec![position];
    for w in stations.windows(2) {
        let (t1, t2) = (
            tangent(w[0].inclination, w[0].azimuth),
            tangent(w[1].inclination, w[1].azimuth),
        );
        let d = dogleg(&t1, &t2);
        let ratio = if d < SMALL_DOGLEG_RAD {
            1.0 + d * d / 12.0
        } else {
            (0.5 * d).tan() / (0.5 * d)
        };
        position += (t1 + t2) * (0.5 * (w[1].md - w[0].md) * ratio);
        out.push(position);
    }
    out
}
