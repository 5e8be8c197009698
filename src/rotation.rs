//! Rotation (SPEC §6): the top drive that turns the top of the torsional field, and the
//! torsional parameters that are not properties of a pipe section (those, G and r_c, live
//! in [`crate::drillstring::Section`]). The torsional field itself is stepped beside the
//! axial one by the `solver`, which uses this module.
//!
//! Sign convention: angles, rotary speeds and torques are positive in the drilling
//! direction (clockwise seen from above); the surface torque is positive when the top
//! drive drives the string.
//!
//! The speed-controlled top drive is the classic stiff PI speed loop of a drilling top
//! drive (Kyllingstad & Nessjøen, "A new stick-slip prevention system", SPE 119660,
//! 2009; Aarsnes & Shor 2018): motor torque `T_m = P (ω_set − ω) + I ∫(ω_set − ω) dt`,
//! clipped at ± the torque limit, with the gains in impedance units: P in N·m·s/rad (the
//! same unit as the string's characteristic torsional impedance ζ = G J / c_t, about
//! 300 N·m·s/rad for 5-in pipe; P ≫ ζ is a stiff drive that reflects torsional waves) and
//! I in N·m/rad (a torsional spring to the set-point angle).

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

model_kit::enumeration! {
    /// How the top of the string turns.
    #[derive(Default)]
    pub enum TopDriveModel {
        /// The top node turns at the top-drive speed input, whatever the torque.
        #[default]
        Kinematic = (
            "kinematic",
            "The top of the string turns at top_drive_speed, whatever the torque"
        ),
        /// Top-drive inertia driven by a PI speed loop with a torque limit; the input is the
        /// speed set point.
        SpeedControlled = (
            "speed_controlled",
            "Top-drive inertia with a PI speed loop towards top_drive_speed and a torque limit"
        ),
    }
}

/// Top drive and torsional damping.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RotationConfig {
    /// Top-drive model.
    pub top_drive_model: TopDriveModel,
    /// Rotating inertia of the top drive (motor and gearbox seen at the quill) [kg·m²].
    pub top_drive_inertia: f64,
    /// Proportional gain of the speed loop [N·m·s/rad].
    pub speed_loop_p_gain: f64,
    /// Integral gain of the speed loop [N·m/rad].
    pub speed_loop_i_gain: f64,
    /// Largest motor torque, either direction [N·m].
    pub top_drive_torque_limit: f64,
    /// Viscous moment of the mud on the turning pipe, m_d = −c ω per length
    /// [N·m·s/rad per m]; 0 (the default) adds no damping.
    pub torsional_damping: f64,
    /// Viscous damping of the rotation in proportion to the pipe's own inertia: the
    /// moment −k_t ρ J ω per length (Aarsnes & Shor 2018, Eq. 3: their k_t, a rate)
    /// [1/s]; 0 (the default) = none.
    pub torsional_damping_rate: f64,
    /// Retardation time η of the pipe's torsional strain rate (Kelvin-Voigt): the torque
    /// is T = G J (θ_s + η ω_s) [s]. It damps a torsional wave of angular frequency Ω by
    /// the ratio η Ω / 2.
    pub internal_damping: f64,
    /// Time constant of the first-order filter the speed loop's set point passes through
    /// (Aarsnes & Shor 2018: 1 s) [s]; 0 (the default) = no filter.
    pub set_point_filter_time: f64,
    /// Length of the moving window of the stick-slip severity and the bit's stick
    /// fraction [s].
    pub severity_window: f64,
}

impl Default for RotationConfig {
    /// Kinematic top; for the speed-controlled model a stiff drive of 2000 kg·m² with
    /// P = 30 kN·m·s/rad (about 100 ζ of 5-in pipe), I = 30 kN·m/rad and a 60 kN·m limit,
    /// values typical of a large electric top drive (Kyllingstad & Nessjøen 2009).
    fn default() -> Self {
        RotationConfig {
            top_drive_model: TopDriveModel::Kinematic,
            top_drive_inertia: 2000.0,
            speed_loop_p_gain: 3.0e4,
            speed_loop_i_gain: 3.0e4,
            top_drive_torque_limit: 6.0e4,
            torsional_damping: 0.0,
            torsional_damping_rate: 0.0,
            internal_damping: 0.0,
            set_point_filter_time: 0.0,
            severity_window: 10.0,
        }
    }
}

/// State of the top drive.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct TopDriveState {
    /// Speed set point (speed-controlled) or imposed speed (kinematic) [rad/s].
    pub set_point: f64,
    /// The set point after the set-point filter, which the speed loop follows [rad/s].
    #[serde(default)]
    pub filtered_set_point: f64,
    /// Rotary speed of the quill = the top node [rad/s].
    pub speed: f64,
    /// Angular acceleration of the quill over the last internal step [rad/s²].
    pub acceleration: f64,
    /// Integral of the speed error ω_set − ω [rad] (speed loop).
    pub error_integral: f64,
    /// Motor torque (speed-controlled; kinematic: the torque needed) [N·m].
    pub motor_torque: f64,
}

/// One internal step of the speed-controlled top drive: the quill (top-drive inertia plus
/// the top node's own `node_inertia`) loaded by the string's net moment `load` [N·m]
/// (everything on the top node but the motor) and the motor's PI torque. The P part is
/// taken implicitly (ω at the step end), so any gain is stable with the explicit scheme;
/// at the torque limit the integral stops (anti-windup). With a set-point filter the loop
/// follows the set point through it (exact over the step for a set point held over it).
/// Returns the new state.
pub fn top_drive_step(
    config: &RotationConfig,
    state: &TopDriveState,
    set_point: f64,
    node_inertia: f64,
    load: f64,
    dt: f64,
) -> TopDriveState {
    let inertia = config.top_drive_inertia + node_inertia;
    let limit = config.top_drive_torque_limit;
    let raw = set_point;
    let set_point = if config.set_point_filter_time > 0.0 {
        let keep = (-dt / config.set_point_filter_time).exp();
        set_point + (state.filtered_set_point - set_point) * keep
    } else {
        set_point
    };
    let integral = state.error_integral + (set_point - state.speed) * dt;
    let (p, i) = (config.speed_loop_p_gain, config.speed_loop_i_gain);
    // (J + P dt) ω' = J ω + dt (P ω_set + I x + load)
    let speed =
        (inertia * state.speed + dt * (p * set_point + i * integral + load)) / (inertia + p * dt);
    let torque = p * (set_point - speed) + i * integral;
    let (speed, torque, integral) = if torque.abs() <= limit {
        (speed, torque, integral)
    } else {
        let torque = limit.copysign(torque);
        let speed = state.speed + dt * (torque + load) / inertia;
        (speed, torque, state.error_integral)
    };
    TopDriveState {
        set_point: raw,
        filtered_set_point: set_point,
        speed,
        acceleration: (speed - state.speed) / dt,
        error_integral: integral,
        motor_torque: torque,
    }
}

/// Bins a [`BitSpeedWindow`] cuts its window into: the extremes are exact over whole
/// bins, the window's start is resolved to a thousandth of its length.
const WINDOW_BINS: f64 = 1000.0;

/// The bit's rotary speed over one stretch of time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct SpeedBin {
    /// Time covered [s].
    duration: f64,
    /// ∫ ω dt [rad].
    angle: f64,
    /// Time the bit stood still [s].
    still: f64,
    /// Smallest and largest speed [rad/s]; an empty bin's ±∞ are `null` in a serialized
    /// state (JSON has no infinity) and read back as them.
    #[serde(deserialize_with = "null_as_infinity")]
    min: f64,
    #[serde(deserialize_with = "null_as_negative_infinity")]
    max: f64,
}

/// +∞ where a serialized state has `null`.
fn null_as_infinity<'de, D: serde::Deserializer<'de>>(d: D) -> std::result::Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::INFINITY))
}

/// −∞ where a serialized state has `null`.
fn null_as_negative_infinity<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> std::result::Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NEG_INFINITY))
}

impl SpeedBin {
    const EMPTY: SpeedBin = SpeedBin {
        duration: 0.0,
        angle: 0.0,
        still: 0.0,
        min: f64::INFINITY,
        max: f64::NEG_INFINITY,
    };
}

/// The bit's rotary speed over the last `severity_window` seconds, for the stick-slip
/// severity drilling logs report: (ω_max − ω_min) / (2 ω_mean) of the bit over the
/// window (above 1: full stick-slip), and the share of the window the bit stood still.
/// Fed every internal step, so it does not depend on the communication step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BitSpeedWindow {
    bins: VecDeque<SpeedBin>,
    current: SpeedBin,
}

impl Default for BitSpeedWindow {
    fn default() -> Self {
        BitSpeedWindow {
            bins: VecDeque::new(),
            current: SpeedBin::EMPTY,
        }
    }
}

impl BitSpeedWindow {
    /// Takes the bit speed `speed` [rad/s] held over `dt` [s], `still` when the bit stood
    /// still over it, in a window of `window` [s].
    pub fn add(&mut self, speed: f64, still: bool, dt: f64, window: f64) {
        let c = &mut self.current;
        c.duration += dt;
        c.angle += speed * dt;
        if still {
            c.still += dt;
        }
        c.min = c.min.min(speed);
        c.max = c.max.max(speed);
        if c.duration >= window / WINDOW_BINS {
            self.bins.push_back(std::mem::replace(c, SpeedBin::EMPTY));
            let mut total: f64 = self.bins.iter().map(|b| b.duration).sum();
            while let Some(front) = self.bins.front() {
                if total - front.duration < window {
                    break;
                }
                total -= front.duration;
                self.bins.pop_front();
            }
        }
    }

    /// (stick-slip severity (ω_max − ω_min) / (2 |ω_mean|), share of the time the bit
    /// stood still) over the window seen so far; (0, 0) before any time passed, a
    /// severity of 0 when the bit did not turn on average.
    pub fn severity(&self) -> (f64, f64) {
        let all = self.bins.iter().chain([&self.current]);
        let b = all.fold(SpeedBin::EMPTY, |a, b| SpeedBin {
            duration: a.duration + b.duration,
            angle: a.angle + b.angle,
            still: a.still + b.still,
            min: a.min.min(b.min),
            max: a.max.max(b.max),
        });
        if b.duration <= 0.0 {
            return (0.0, 0.0);
        }
        let mean = (b.angle / b.duration).abs();
        let severity = if mean > 0.0 {
            (b.max - b.min) / (2.0 * mean)
        } else {
            0.0
        };
        (severity, b.still / b.duration)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Compared with: the closed-loop steady state of a PI loop, zero speed error under a
    // constant load, and the torque limit holding the motor torque.
    #[test]
    fn speed_loop_reaches_set_point_under_load_and_respects_limit() {
        let config = RotationConfig::default();
        let mut state = TopDriveState::default();
        for _ in 0..200_000 {
            state = top_drive_step(&config, &state, 6.0, 10.0, -1.0e4, 1e-3);
        }
        assert!((state.speed - 6.0).abs() < 1e-6, "speed {}", state.speed);
        assert!((state.motor_torque - 1.0e4).abs() < 1e-3);
        let mut stalled = TopDriveState::default();
        for _ in 0..10_000 {
            stalled = top_drive_step(&config, &stalled, 6.0, 10.0, -1.0e5, 1e-3);
            assert!(stalled.motor_torque.abs() <= config.top_drive_torque_limit);
        }
        assert!(
            stalled.speed < 0.0,
            "the load beyond the limit turns it back"
        );
    }

    // Compared with: the exact discrete first-order filter, x_k = x_∞ + (x_0 − x_∞) e^(−t/T).
    #[test]
    fn set_point_filter_is_first_order() {
        let config = RotationConfig {
            set_point_filter_time: 1.0,
            top_drive_model: TopDriveModel::SpeedControlled,
            ..RotationConfig::default()
        };
        let mut state = TopDriveState::default();
        for _ in 0..1000 {
            state = top_drive_step(&config, &state, 4.0, 10.0, 0.0, 1e-3);
        }
        let expected = 4.0 * (1.0 - (-1.0f64).exp());
        assert!((state.filtered_set_point - expected).abs() < 1e-12);
        assert_eq!(state.set_point, 4.0);
    }

    // Compared with: a hand count. A bit turning at 0 for 4 s and at 10 rad/s for 6 s in a
    // 10 s window: mean 6, severity (10 − 0) / 12, still 40 % (to the window's resolution,
    // a thousandth of it); after 10 s more at 10 rad/s the window holds only that:
    // severity 0, never still.
    #[test]
    fn severity_window_counts_extremes_mean_and_stick_time() {
        let mut w = BitSpeedWindow::default();
        let dt = 1e-3;
        for k in 0..10_000 {
            let speed = if k < 4000 { 0.0 } else { 10.0 };
            w.add(speed, speed == 0.0, dt, 10.0);
        }
        let (severity, still) = w.severity();
        assert!((severity - 10.0 / 12.0).abs() < 2e-3, "{severity}");
        assert!((still - 0.4).abs() < 2e-3, "{still}");
        for _ in 0..10_000 {
            w.add(10.0, false, dt, 10.0);
        }
        assert_eq!(w.severity(), (0.0, 0.0));
    }
}
