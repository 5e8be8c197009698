//! The input profiles of a scenario over time: the hook motion ([`HookProfile`]), the
//! WOB ([`WobProfile`]), the pump rate ([`PumpProfile`]) and the top-drive speed and
//! torque on bit ([`RotationProfile`]), with their bounds and validation. Their TOML
//! forms are described in the `scenario` module, which re-exports them.

use model_kit::Bounded;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, require_within};
use crate::limits::{
    MAX_HOOK_SPEED_M_S, MAX_MEASURED_DEPTH_M, MAX_PUMP_RATE_M3_S, MAX_TOP_DRIVE_RPM,
    MAX_TORQUE_ON_BIT_N_M, MAX_WOB_N,
};
use model_kit::units::RAD_S_PER_RPM;

/// Hook travel [m]: at most the deepest well.
const HOOK_DISTANCE: (f64, f64) = (-MAX_MEASURED_DEPTH_M, MAX_MEASURED_DEPTH_M);
/// Start of the hook motion, times of a pump profile [s].
const HOOK_START: (f64, f64) = (0.0, 86400.0);
/// Duration of the hook motion, and its ramps [s].
const HOOK_DURATION: (f64, f64) = (1e-3, 86400.0);
/// Hook speed of `constant_rop` [m/s].
const HOOK_ROP: (f64, f64) = (-MAX_HOOK_SPEED_M_S, MAX_HOOK_SPEED_M_S);
/// WOB mean and amplitude [N].
const WOB: (f64, f64) = (0.0, MAX_WOB_N);
/// Top-drive speed of a rotation profile [rpm].
pub const TOP_DRIVE_RPM: (f64, f64) = (-MAX_TOP_DRIVE_RPM, MAX_TOP_DRIVE_RPM);
/// Torque on bit of a rotation profile [N·m].
const TORQUE_ON_BIT: (f64, f64) = (-MAX_TORQUE_ON_BIT_N_M, MAX_TORQUE_ON_BIT_N_M);
/// WOB frequency [Hz].
const WOB_FREQUENCY: (f64, f64) = (0.0, 100.0);

/// Hook motion over time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "profile", rename_all = "snake_case", deny_unknown_fields)]
pub enum HookProfile {
    /// No motion.
    Still,
    /// Accelerate, cruise, decelerate.
    Trapezoidal {
        /// Total travel [m, + down].
        distance: f64,
        /// Start time [s].
        start: f64,
        /// Duration of the motion [s].
        duration: f64,
        /// Time spent accelerating (and decelerating) [s].
        ramp_time: f64,
    },
    /// Parabolic velocity.
    Parabolic {
        /// Total travel [m, + down].
        distance: f64,
        /// Start time [s].
        start: f64,
        /// Duration of the motion [s].
        duration: f64,
    },
    /// Constant rate of penetration.
    ConstantRop {
        /// Hook speed [m/s, + down].
        rop: f64,
        /// Start time [s].
        #[serde(default)]
        start: f64,
    },
}

impl HookProfile {
    /// Checks the numbers.
    pub fn validate(&self) -> Result<()> {
        match *self {
            HookProfile::Still => Ok(()),
            HookProfile::Trapezoidal {
                distance,
                start,
                duration,
                ramp_time,
            } => {
                require_within("hook.distance", distance, HOOK_DISTANCE, "m")?;
                require_within("hook.start", start, HOOK_START, "s")?;
                require_within("hook.duration", duration, HOOK_DURATION, "s")?;
                require_within("hook.ramp_time", ramp_time, HOOK_DURATION, "s")?;
                if 2.0 * ramp_time > duration {
                    return Err(Error::param(
                        "hook.ramp_time",
                        ramp_time,
                        "must be at most half of hook.duration",
                    ));
                }
                Ok(())
            }
            HookProfile::Parabolic {
                distance,
                start,
                duration,
            } => {
                require_within("hook.distance", distance, HOOK_DISTANCE, "m")?;
                require_within("hook.start", start, HOOK_START, "s")?;
                require_within("hook.duration", duration, HOOK_DURATION, "s")
            }
            HookProfile::ConstantRop { rop, start } => {
                require_within("hook.rop", rop, HOOK_ROP, "m/s")?;
                require_within("hook.start", start, HOOK_START, "s")
            }
        }
    }

    /// Displacement, velocity and acceleration at time `t`.
    pub fn kinematics(&self, t: f64) -> (f64, f64, f64) {
        match *self {
            HookProfile::Still => (0.0, 0.0, 0.0),
            HookProfile::Trapezoidal {
                distance,
                start,
                duration,
                ramp_time,
            } => {
                let tau = (t - start).clamp(0.0, duration);
                let v_max = distance / (duration - ramp_time);
                let a = v_max / ramp_time;
                let inside = t > start && t < start + duration;
                if tau < ramp_time {
                    (0.5 * a * tau * tau, a * tau, if inside { a } else { 0.0 })
                } else if tau <= duration - ramp_time {
                    (
                        0.5 * a * ramp_time * ramp_time + v_max * (tau - ramp_time),
                        v_max,
                        0.0,
                    )
                } else {
                    let left = duration - tau;
                    (
                        distance - 0.5 * a * left * left,
                        a * left,
                        if inside { -a } else { 0.0 },
                    )
                }
            }
            HookProfile::Parabolic {
                distance,
                start,
                duration,
            } => {
                let x = ((t - start) / duration).clamp(0.0, 1.0);
                let inside = x > 0.0 && x < 1.0;
                (
                    distance * x * x * (3.0 - 2.0 * x),
                    6.0 * distance / duration * x * (1.0 - x),
                    if inside {
                        6.0 * distance / (duration * duration) * (1.0 - 2.0 * x)
                    } else {
                        0.0
                    },
                )
            }
            HookProfile::ConstantRop { rop, start } => {
                let tau = (t - start).max(0.0);
                (rop * tau, if t >= start { rop } else { 0.0 }, 0.0)
            }
        }
    }
}

/// Weight on bit over time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct WobProfile {
    /// Mean WOB [N].
    pub mean: f64,
    /// Amplitude of the oscillation [N].
    pub amplitude: f64,
    /// Frequency of the oscillation [Hz].
    pub frequency: f64,
}

impl WobProfile {
    /// WOB at time `t` [N].
    pub fn at(&self, t: f64) -> f64 {
        (self.mean + self.amplitude * (2.0 * std::f64::consts::PI * self.frequency * t).sin())
            .max(0.0)
    }

    /// Checks the numbers.
    pub fn validate(&self) -> Result<()> {
        require_within("wob.mean", self.mean, WOB, "N")?;
        require_within("wob.amplitude", self.amplitude, WOB, "N")?;
        require_within("wob.frequency", self.frequency, WOB_FREQUENCY, "Hz")
    }
}

/// Pump rate over time: piecewise linear through (time, rate) points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PumpProfile {
    /// Times of the points [s], increasing.
    pub time: Vec<f64>,
    /// Pump rates at those times [m³/s].
    pub rate: Vec<f64>,
}

impl PumpProfile {
    /// Checks the points.
    pub fn validate(&self) -> Result<()> {
        if self.time.is_empty() || self.time.len() != self.rate.len() {
            return Err(Error::param(
                "pump.time",
                format!("{} times, {} rates", self.time.len(), self.rate.len()),
                "needs at least one point and as many rates as times",
            ));
        }
        for (t, q) in self.time.iter().zip(&self.rate) {
            require_within("pump.time", *t, HOOK_START, "s")?;
            require_within("pump.rate", *q, (0.0, MAX_PUMP_RATE_M3_S), "m3/s")?;
        }
        require_increasing("pump.time", &self.time)
    }

    /// Pump rate at time `t` [m³/s].
    pub fn at(&self, t: f64) -> f64 {
        piecewise_linear(&self.time, &self.rate, t)
    }
}

/// Refuses times `times` of the profile field `field` that do not strictly increase,
/// naming the first that does not and the one it follows.
fn require_increasing(field: &str, times: &[f64]) -> Result<()> {
    match times.windows(2).find(|w| w[1] <= w[0]) {
        Some(w) => Err(Error::param(
            field,
            w[1],
            &format!("must increase (follows {})", w[0].show()),
        )),
        None => Ok(()),
    }
}

/// The value at `t` of the function through the points (`time`, `values`), linear
/// between them and held before the first and after the last.
fn piecewise_linear(time: &[f64], values: &[f64], t: f64) -> f64 {
    let j = time.partition_point(|&x| x <= t);
    match j {
        0 => values[0],
        _ if j == time.len() => values[j - 1],
        _ => {
            let x = (t - time[j - 1]) / (time[j] - time[j - 1]);
            values[j - 1] + x * (values[j] - values[j - 1])
        }
    }
}

/// Top-drive speed and torque on bit over time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotationProfile {
    /// Times of the points [s], increasing.
    pub time: Vec<f64>,
    /// Top-drive speed (or speed set point) at those times [rpm].
    pub top_drive_rpm: Vec<f64>,
    /// Torque on bit at those times [N·m]; empty: 0.
    #[serde(default)]
    pub torque_on_bit: Vec<f64>,
}

impl RotationProfile {
    /// Checks the points.
    pub fn validate(&self) -> Result<()> {
        let n = self.time.len();
        if n == 0
            || self.top_drive_rpm.len() != n
            || !(self.torque_on_bit.is_empty() || self.torque_on_bit.len() == n)
        {
            return Err(Error::param(
                "rotation.time",
                format!(
                    "{n} times, {} speeds, {} torques",
                    self.top_drive_rpm.len(),
                    self.torque_on_bit.len()
                ),
                "needs at least one point, as many speeds as times and no or as many torques",
            ));
        }
        for t in &self.time {
            require_within("rotation.time", *t, HOOK_START, "s")?;
        }
        for (name, values, range, unit) in [
            (
                "rotation.top_drive_rpm",
                &self.top_drive_rpm,
                TOP_DRIVE_RPM,
                "rpm",
            ),
            (
                "rotation.torque_on_bit",
                &self.torque_on_bit,
                TORQUE_ON_BIT,
                "N.m",
            ),
        ] {
            for x in values {
                require_within(name, *x, range, unit)?;
            }
        }
        require_increasing("rotation.time", &self.time)
    }

    /// Top-drive speed at time `t` [rad/s].
    pub fn speed(&self, t: f64) -> f64 {
        piecewise_linear(&self.time, &self.top_drive_rpm, t) * RAD_S_PER_RPM
    }

    /// Torque on bit at time `t` [N·m].
    pub fn torque_on_bit(&self, t: f64) -> f64 {
        if self.torque_on_bit.is_empty() {
            0.0
        } else {
            piecewise_linear(&self.time, &self.torque_on_bit, t)
        }
    }
}
