//! The drawworks parameters, with the defaults of a typical 2000 hp (1.5 MW) land rig rated
//! about 350 t on 10 lines, and their validation.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// Most wrap layers a drum holds; `initial_line_on_drum` must fit in half of them.
pub const MAX_LAYERS: u32 = 40;

model_kit::enumeration! {
    /// Who sets the hook speed.
    #[derive(Default)]
    pub enum ControlMode {
        /// The driller's lever: the `hook_speed_command` input.
        #[default]
        SpeedCommand = ("speed_command", "The driller's lever: hook_speed_command"),
        /// The autodriller (the `model`'s): pays out line to hold the `wob_setpoint` input
        /// with the WOB it infers at surface, never faster than `rop_limit`.
        Autodriller = (
            "autodriller",
            "The autodriller pays out line to hold wob_setpoint, at most rop_limit"
        ),
    }
}

model_kit::enumeration! {
    /// How the hook is kept still against the heave of a floating rig's floor (SPEC §12).
    #[derive(Default)]
    pub enum HeaveCompensation {
        /// None: the crown moves with the floor and the hook with it.
        #[default]
        None = ("none", "None: the hook moves with the rig floor"),
        /// A gas spring (passive compensator) between the travelling block and the hook
        /// (the `model`'s): the hook hangs on it, the block follows the floor.
        Passive = (
            "passive",
            "A gas spring between travelling block and hook (compensator_*)"
        ),
        /// The drum pays out and spools in against the measured heave through a loop with a
        /// measurement lag and a bandwidth, within the motor's limits (the `model`'s).
        Active = (
            "active",
            "The drum against the measured heave (heave_measurement_lag, heave_compensation_bandwidth), within the motor's limits"
        ),
    }
}

/// Parameters of the hoisting system: drawworks (drum, motor, gearbox, brake, speed loop),
/// drill line, crown and travelling block.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DrawworksConfig {
    /// Lines strung between crown and travelling block, n [1]. 10 lines is the usual
    /// reeving of a 350 t land rig (8-12 on land, 12-14 offshore).
    pub lines: u32,
    /// Efficiency K of one turning sheave [1]. 0.9615 is the plain-bearing value of API RP
    /// 9B used by Bourgoyne et al., Applied Drilling Engineering (1986), Table 1.2; roller
    /// bearings give about 0.98.
    pub sheave_efficiency: f64,
    /// Travelling equipment: block, hook, top drive, elevator links and elevator [kg].
    /// 35 t: a 350 t block and hook weigh 8-12 t, a top drive of that rating 15-25 t.
    pub travelling_mass: f64,
    /// Drum radius to the centre of the first wrap layer [m]. 0.42 m: a 32 in drum core
    /// with 1-3/8 in line, about 24 line diameters.
    pub drum_radius: f64,
    /// Drill-line diameter [m]. 1-3/8 in (34.9 mm), the usual line of a 350 t rig.
    pub line_diameter: f64,
    /// Wraps per layer on the drum [1]; 0 keeps the drum radius constant. With layers, the
    /// radius steps by `line_diameter · √3/2` per layer (line nested in the grooves of the
    /// layer below, as on a Lebus-grooved drum). 42: a 1.5 m long drum.
    pub wraps_per_layer: u32,
    /// Line already on the drum at the start [m] (only with `wraps_per_layer` > 0).
    pub initial_line_on_drum: f64,
    /// Inertia turning with the drum, on the drum shaft [kg·m²]: the drum (about 1000
    /// kg·m²) and the motor rotors seen through the gearbox, `gear_ratio² · J_motor`
    /// (2 × 15 kg·m² × 15² ≈ 6800 kg·m²).
    pub drum_inertia: f64,
    /// Gearbox ratio, motor speed / drum speed [1]. 15: 3000 rpm motors turn the drum at
    /// 200 rpm, 0.88 m/s of block speed on 10 lines at the 0.42 m radius.
    pub gear_ratio: f64,
    /// Largest motor torque, all motors together, at the motor shaft [N·m]. Two 750 kW AC
    /// motors of about 7 kN·m each (750 kW at 1000 rpm base speed).
    pub motor_torque_limit: f64,
    /// Largest motor power, motoring or regenerating [W]: 2 × 750 kW (about 2000 hp).
    pub motor_power_limit: f64,
    /// Stiffness of the drill line seen at the hook [N/m], `n² E_w A_w / L` with L the
    /// whole line between drum and anchor: n·ℓ in the reeving plus fast and dead line. For
    /// 1-3/8 in 6×19 IWRC line (metallic area ≈ 0.4 d² = 4.9e-4 m², rope modulus ≈ 76 GPa,
    /// E_w A_w ≈ 3.7e7 N) and 370 m of line (block 30 m below the crown, 35 m fast and
    /// dead lines): 1.0e7 N/m, the value SPEC §7 measured with.
    pub line_stiffness: f64,
    /// Viscous damping of the drill line seen at the hook [N·s/m]. 2.4e4: 2 % of critical
    /// for the 35 t block on 1e7 N/m, the order of the internal (strand friction) damping
    /// measured on steel wire ropes (1-3 %); SPEC §7 found 2e4 enough to keep 5 ms
    /// co-simulation steps stable.
    pub line_damping: f64,
    /// Proportional gain of the drum speed loop: drum torque per drum speed error
    /// [N·m/(rad/s)]. `drum_inertia × 5 rad/s`: a 5 rad/s loop bandwidth, below the 17
    /// rad/s of the block on its line.
    pub speed_gain: f64,
    /// Integral gain of the drum speed loop: drum torque per radian of accumulated drum
    /// angle error [N·m/rad]. `speed_gain × 5 rad/s / 4`: the integral corner at a quarter
    /// of the bandwidth, two octaves below it (little overshoot).
    pub speed_integral_gain: f64,
    /// Holding torque of the brake at the drum [N·m]. 4e5: about twice the drum torque of
    /// the rated 350 t on 10 lines at the 0.42 m radius (the brake must hold the rated load
    /// with margin: disc brakes of such rigs are sized 1.5-2×). Named as the FMU variable
    /// (the FMU's `brake_torque` is the output); scenario files may still spell it
    /// `brake_torque`.
    #[serde(alias = "brake_torque")]
    pub brake_holding_torque: f64,
    /// Fast-line travel over which the sheave friction turns over when the line reverses
    /// [m] (Dahl's model, see [`crate::tackle`]): e^{-1} of the way after this travel.
    /// 0.05 m of fast line (5 mm at the hook on 10 lines): the bearings of the sheaves
    /// slide within a few degrees of sheave rotation.
    pub sheave_friction_travel: f64,
    /// Largest internal time step [s]. The model also stays below a tenth of the inverse
    /// of its fastest rate (block on line, line damping, speed loop); see the model's
    /// `Drawworks::internal_step`.
    pub max_substep: f64,
    /// Who sets the hook speed.
    pub control_mode: ControlMode,
    /// Autodriller: fastest pay-out, the ROP limit [m/s]. 60 m/h (0.0167 m/s).
    pub rop_limit: f64,
    /// Autodriller: proportional gain, hook speed per newton of WOB error [m/s per N].
    /// 2.5e-7: 40 kN of error pays out 36 m/h; with the ≈ 2e5 N/m axial stiffness of a
    /// 4 km string the WOB answers in about 1/(k K_p) ≈ 20 s.
    pub wob_p_gain: f64,
    /// Autodriller: integral gain [m/s per N·s]. `wob_p_gain / 40 s`: the integral corner
    /// a factor two below the loop's answer, so that the set point is held without overshoot.
    pub wob_i_gain: f64,
    /// Autodriller: drop of the filtered weight-indicator reading below the tare that
    /// counts as tagging bottom [N]. 20 kN: above the ringing of the hook load when the
    /// block starts to move (±10 kN in the paper's well).
    pub tag_threshold: f64,
    /// Autodriller: time constant of the low-pass filter on the weight-indicator reading
    /// [s]. 1 s, as the WOB display of a driller's console.
    pub hook_load_filter_time: f64,
    /// Autodriller: age of the off-bottom reading kept as the tare [s]: while off bottom the
    /// tare is the filtered reading of `tare_delay` to 2 × `tare_delay` ago, so that the
    /// tare taken when the tag is detected is still the off-bottom load (the WOB needs
    /// several seconds to build the threshold). 10 s.
    pub tare_delay: f64,
    /// Heave compensation of a floating rig: none, passive (gas spring between block and
    /// hook) or active (the drum against the measured heave).
    pub heave_compensation: HeaveCompensation,
    /// Passive: the part of `travelling_mass` hanging below the compensator (hook, top
    /// drive, links) [kg]; the block above it carries the rest. 25 t: a top drive of 20 t
    /// and a 5 t hook under a 10 t block and compensator frame.
    pub compensated_mass: f64,
    /// Passive: stiffness of the gas spring at mid-stroke, `k_c = n p A² / V` [N/m]
    /// (polytropic exponent n, pressure p, piston area A, gas volume V). 2e4 N/m: a full
    /// 7.6 m stroke changes the load it carries by ±76 kN, a few percent of the ratings
    /// (2-4 MN) of drill-string compensators with large air-pressure vessels.
    pub compensator_stiffness: f64,
    /// Passive: full stroke of the compensator [m]; the hook stops at either end. 7.62 m
    /// (25 ft), the usual stroke of drill-string and crown-mounted compensators.
    pub compensator_stroke_length: f64,
    /// Passive: viscous damping of the compensator [N·s/m] (the oil through its ports).
    /// 1e4 N·s/m: 22 % of critical for the 25 t hook on the 2e4 N/m gas spring.
    pub compensator_damping: f64,
    /// Passive: polytropic exponent n of the gas, `p V^n` constant [1]. 1.3: nitrogen
    /// between adiabatic (1.4) and isothermal (1) over a 10 s wave period.
    pub compensator_polytropic_exponent: f64,
    /// Active: lag of the heave measurement (motion reference unit, filtering, the
    /// drive's reaction) [s], a pure delay τ. 0.05 s.
    pub heave_measurement_lag: f64,
    /// Active: bandwidth ω_b of the compensation loop [rad/s]: the hook offset follows
    /// the measured heave as `1/(1 + s/ω_b)`; the drum follows it with its speed loop, an
    /// inertia feed-forward and the measured fast-line tension's torque fed forward. 10 rad/s: a loop well above the wave frequencies (0.4-0.8
    /// rad/s).
    pub heave_compensation_bandwidth: f64,
}

impl Default for DrawworksConfig {
    fn default() -> Self {
        let drum_inertia = 8000.0;
        let bandwidth = 5.0;
        let speed_gain = drum_inertia * bandwidth;
        DrawworksConfig {
            lines: 10,
            sheave_efficiency: 0.9615,
            travelling_mass: 35_000.0,
            drum_radius: 0.42,
            line_diameter: 0.034_925,
            wraps_per_layer: 0,
            initial_line_on_drum: 0.0,
            drum_inertia,
            gear_ratio: 15.0,
            motor_torque_limit: 14_000.0,
            motor_power_limit: 1.5e6,
            line_stiffness: 1.0e7,
            line_damping: 2.4e4,
            speed_gain,
            speed_integral_gain: speed_gain * bandwidth / 4.0,
            brake_holding_torque: 4.0e5,
            sheave_friction_travel: 0.05,
            max_substep: 1e-3,
            control_mode: ControlMode::SpeedCommand,
            rop_limit: 60.0 / 3600.0,
            wob_p_gain: 2.5e-7,
            wob_i_gain: 2.5e-7 / 40.0,
            tag_threshold: 20e3,
            hook_load_filter_time: 1.0,
            tare_delay: 10.0,
            heave_compensation: HeaveCompensation::None,
            compensated_mass: 25_000.0,
            compensator_stiffness: 2e4,
            compensator_stroke_length: 7.62,
            compensator_damping: 1e4,
            compensator_polytropic_exponent: 1.3,
            heave_measurement_lag: 0.05,
            heave_compensation_bandwidth: 10.0,
        }
    }
}

impl DrawworksConfig {
    /// Checks that `initial_line_on_drum` fits on the drum, the one rule across parameters
    /// ([`Self::validate`] checks the declared ranges first).
    pub(crate) fn check_drum_fit(&self) -> Result<()> {
        if self.wraps_per_layer > 0 {
            let half = self.wraps_per_layer as f64
                * std::f64::consts::TAU
                * (0..MAX_LAYERS / 2)
                    .map(|j| self.drum_radius + f64::from(j) * self.line_diameter * 0.75f64.sqrt())
                    .sum::<f64>();
            if self.initial_line_on_drum > half {
                return Err(Error::param(
                    "initial_line_on_drum",
                    self.initial_line_on_drum,
                    &format!("must fit in {} layers: at most {half:.0} m", MAX_LAYERS / 2),
                ));
            }
        }
        Ok(())
    }

    /// Checks that a passive compensator's hook is lighter than the travelling equipment
    /// it belongs to, the other rule across parameters.
    pub(crate) fn check_compensator(&self) -> Result<()> {
        if self.heave_compensation == HeaveCompensation::Passive
            && self.compensated_mass >= self.travelling_mass
        {
            return Err(Error::param(
                "compensated_mass",
                self.compensated_mass,
                &format!(
                    "must be below travelling_mass ({} kg): the block above the compensator has a mass too",
                    self.travelling_mass
                ),
            ));
        }
        Ok(())
    }

    /// Effective drum radius with `line_on_drum` [m] of line spooled on it [m].
    pub fn drum_radius_at(&self, line_on_drum: f64) -> f64 {
        if self.wraps_per_layer == 0 {
            return self.drum_radius;
        }
        let step = self.line_diameter * 0.75f64.sqrt();
        let wraps = f64::from(self.wraps_per_layer) * std::f64::consts::TAU;
        let mut radius = self.drum_radius;
        let mut left = line_on_drum.max(0.0);
        // Each full layer holds `wraps_per_layer` turns at its radius.
        for _ in 0..MAX_LAYERS {
            if left < wraps * radius {
                break;
            }
            left -= wraps * radius;
            radius += step;
        }
        radius
    }
}
