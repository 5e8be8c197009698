//! The drawworks' interface, declared once: every parameter, input and output with its
//! name, value reference, causality, unit, valid range with its reason, description, and
//! where its value lives in [`Values`]. The FMU's glue (`fmus/Drawworks`) generates
//! `modelDescription.xml` and the get/set dispatch from these tables; `dtd rig` checks
//! the `[drawworks]` fields by the same ranges ([`check_parameters`]).

pub use model_kit::{Causality, Range, variables::find};

use crate::config::{ControlMode, DrawworksConfig, HeaveCompensation};
use crate::error::Error;
use crate::limits::{
    HOOK_LOAD_RANGE_N, HOOK_SPEED_COMMAND_RANGE_M_S, MIN_SUBSTEP_S, RIG_HEAVE_RANGE_M,
    RIG_HEAVE_VELOCITY_RANGE_M_S, SLIPS_LOAD_RANGE_N, WOB_SETPOINT_RANGE_N,
};
use crate::outputs::Outputs;
use model_kit::Details;

/// Everything an importer can read or write.
#[derive(Debug, Clone)]
pub struct Values {
    /// Parameters.
    pub config: DrawworksConfig,
    /// Hook load of the string [N, >= 0].
    pub hook_load: f64,
    /// Driller's lever [m/s, + down].
    pub hook_speed_command: f64,
    /// Autodriller's WOB set point [N].
    pub wob_setpoint: f64,
    /// Brake set.
    pub brake_engaged: bool,
    /// String in the slips, latched in the elevator.
    pub string_in_slips: bool,
    /// Heave of the rig floor relative to the sea floor [m, + up].
    pub rig_heave: f64,
    /// Its velocity [m/s, + up].
    pub rig_heave_velocity: f64,
    /// Load of the string on the slips [N, >= 0].
    pub slips_load: f64,
    /// Outputs at the current time.
    pub outputs: Outputs,
}

impl Default for Values {
    /// The default rig at rest, brake set, holding no string.
    fn default() -> Self {
        Values {
            config: DrawworksConfig::default(),
            hook_load: 0.0,
            hook_speed_command: 0.0,
            wob_setpoint: 0.0,
            brake_engaged: true,
            string_in_slips: false,
            rig_heave: 0.0,
            rig_heave_velocity: 0.0,
            slips_load: 0.0,
            outputs: Outputs::default(),
        }
    }
}

/// A variable of the Drawworks FMU.
pub type Variable<T> = model_kit::Variable<T, Values>;

// The rows' macros give their value its type, so that a builder (`.initial_depends_on(..)`)
// can follow them.
macro_rules! real_param {
    ($name:literal, $vr:expr, $unit:literal, $desc:literal, $range:expr, $field:ident) => {{
        let v: Variable<f64> =
            model_kit::settable_real!(Parameter, $name, $vr, $unit, $desc, $range, |v| v
                .config
                .$field);
        v
    }};
}

macro_rules! real_input {
    ($name:literal, $vr:expr, $unit:literal, $desc:literal, $range:expr, $field:ident) => {{
        let v: Variable<f64> =
            model_kit::settable_real!(Input, $name, $vr, $unit, $desc, $range, |v| v.$field);
        v
    }};
}

macro_rules! real_output {
    ($name:literal, $vr:expr, $unit:literal, $desc:literal, $field:ident) => {{
        let v: Variable<f64> =
            model_kit::real_output!($name, $vr, $unit, $desc, |v| v.outputs.$field);
        v
    }};
}

/// The model's usual display unit of each unit.
pub const DISPLAY_UNITS: &[(&str, &str)] = &[("N", "kN")];

/// At the end of initialization the drawworks rests, the brake holding: these outputs are
/// 0 (false) whatever the hook load and the parameters, so they depend on no known (the
/// other outputs depend on hook_load and the parameters: they declare none, "every
/// known"). Declaring none for these too would read as "on hook_load" and close an
/// initialization loop through the string's hook_load (OMSimulator reported one on Rig.ssp).
const AT_REST: &[&str] = &[];

/// Real variables: inputs, outputs, parameters.
pub static REALS: &[Variable<f64>] = &[
    real_input!(
        "hook_load",
        1,
        "N",
        "Hook load of the string: force of the string alone on the hook, down (the travelling equipment is the drawworks' own); negative, the string's top in compression pushes the hook up (a top drive made up on the string: the travelling equipment rests on it, the lines go slack once the push exceeds its weight); at initialization at least -1 N (a master's rounding of 0, read as 0: the drawworks starts holding the string); over a step it follows its derivative where the master sets one, else it is extrapolated from the last two values; at most 2e7 N (2000 t) either way, beyond the largest hook ratings (1250 t)",
        HOOK_LOAD_RANGE_N,
        hook_load
    ),
    real_input!(
        "slips_load",
        1100,
        "N",
        "Load of the string on the slips (the string model's slips_load): with string_in_slips the elevator is latched on the string in the slips, which holds the hook down with hook_load + slips_load; otherwise not used (the block carries only itself while the string is in the slips); down to -1 N is a master's rounding of 0, at most 2e7 N",
        SLIPS_LOAD_RANGE_N,
        slips_load
    ),
    real_input!(
        "hook_speed_command",
        2,
        "m/s",
        "The driller's lever: hook speed wanted, positive down (the speed loop turns it into drum speed); at most 10 m/s either way, beyond the fastest blocks (about 2 m/s; the motor power limit caps the speed anyway)",
        HOOK_SPEED_COMMAND_RANGE_M_S,
        hook_speed_command
    ),
    real_input!(
        "wob_setpoint",
        3,
        "N",
        "WOB the autodriller holds (control_mode = autodriller), as the surface_wob it infers; 0 to 5e6 N, as the string scenarios' WOB (the heaviest bits take about 5e5 N)",
        WOB_SETPOINT_RANGE_N,
        wob_setpoint
    ),
    real_output!(
        "hook_displacement",
        10,
        "m",
        "Hook (travelling block) displacement, positive down, 0 at the start",
        hook_displacement
    )
    .initial_depends_on(AT_REST),
    real_output!(
        "hook_velocity",
        11,
        "m/s",
        "Hook velocity, positive down",
        hook_velocity
    )
    .initial_depends_on(AT_REST),
    real_output!(
        "fast_line_tension",
        12,
        "N",
        "Tension of the fast line (drum side)",
        fast_line_tension
    ),
    real_output!(
        "dead_line_tension",
        13,
        "N",
        "Tension of the dead line (anchor side)",
        dead_line_tension
    ),
    real_output!(
        "measured_hook_load",
        14,
        "N",
        "Weight-indicator reading: lines x dead-line tension, travelling equipment included",
        measured_hook_load
    ),
    real_output!(
        "drum_speed",
        15,
        "rad/s",
        "Drum speed, positive hoisting",
        drum_speed
    )
    .initial_depends_on(AT_REST),
    real_output!(
        "motor_torque",
        16,
        "N.m",
        "Motor torque at the motor shaft, all motors, positive hoisting",
        motor_torque
    )
    .initial_depends_on(AT_REST),
    real_output!(
        "motor_power",
        17,
        "W",
        "Motor power, positive motoring, negative regenerating",
        motor_power
    )
    .initial_depends_on(AT_REST),
    real_output!(
        "line_force",
        18,
        "N",
        "Pull of all lines on the travelling block",
        line_force
    ),
    real_output!(
        "brake_torque",
        19,
        "N.m",
        "Brake torque on the drum, positive hoisting",
        brake_torque
    ),
    real_output!(
        "surface_wob",
        40,
        "N",
        "WOB inferred at surface: the off-bottom weight-indicator reading (tared before the tag) minus the filtered reading",
        surface_wob
    )
    .initial_depends_on(AT_REST),
    real_output!(
        "commanded_hook_speed",
        41,
        "m/s",
        "Hook speed the drive follows: the lever, or the autodriller's command, positive down",
        hook_speed_command
    )
    .initial_depends_on(AT_REST),
    real_input!(
        "rig_heave",
        1000,
        "m",
        "Heave of the rig floor: its vertical position relative to the sea floor, positive up (a vessel-motion model or a time series gives it); the crown moves with it, hook_displacement stays relative to the sea floor from its start; within +-30 m (design storms heave some 15 m)",
        RIG_HEAVE_RANGE_M,
        rig_heave
    ),
    real_input!(
        "rig_heave_velocity",
        1001,
        "m/s",
        "Velocity of the rig floor's heave, positive up: over a step the floor moves from rig_heave at this speed; within +-20 m/s (30 m at a 10 s period moves at 9.4 m/s)",
        RIG_HEAVE_VELOCITY_RANGE_M_S,
        rig_heave_velocity
    ),
    real_output!(
        "compensator_stroke",
        1010,
        "m",
        "Heave the compensator takes up: passive, the stroke from mid-stroke (positive extended, the hook lower under the block); active, the hook lowered against the rig floor by the drum beyond the driller's path; none, 0",
        compensator_stroke
    ),
    real_output!(
        "hook_heave_residual",
        1011,
        "m",
        "The heave the compensator left to the hook, positive up: the rig floor's heave since the start minus compensator_stroke",
        hook_heave_residual
    ),
    real_param!(
        "compensated_mass",
        1020,
        "kg",
        "Passive compensator: the part of travelling_mass below it (hook, top drive; default 25 t under a 10 t block); 10 kg to 5e5 kg, and below travelling_mass",
        Range::new(10.0, 5e5),
        compensated_mass
    ),
    real_param!(
        "compensator_stiffness",
        1021,
        "N/m",
        "Passive compensator: gas-spring stiffness at mid-stroke, k_c = n p A^2 / V (default 2e4: +-76 kN over the 7.62 m stroke); 10 N/m to 1e8 N/m; the gas column n F/k_c must be at least the stroke",
        Range::new(10.0, 1e8),
        compensator_stiffness
    ),
    real_param!(
        "compensator_stroke_length",
        1022,
        "m",
        "Passive compensator: its full stroke (default 7.62 m = 25 ft); the hook stops at either end; 0.1 m to 20 m",
        Range::new(0.1, 20.0),
        compensator_stroke_length
    ),
    real_param!(
        "compensator_damping",
        1023,
        "N.s/m",
        "Passive compensator: viscous damping (default 1e4: 22 % of critical for 25 t on 2e4 N/m); 0 to 1e7 N.s/m",
        Range::new(0.0, 1e7),
        compensator_damping
    ),
    real_param!(
        "compensator_polytropic_exponent",
        1024,
        "1",
        "Passive compensator: polytropic exponent n of the gas, p V^n constant (1 isothermal, 1.4 adiabatic nitrogen; default 1.3); 1 to 2",
        Range::new(1.0, 2.0),
        compensator_polytropic_exponent
    ),
    real_param!(
        "heave_measurement_lag",
        1025,
        "s",
        "Active compensation: lag of the heave measurement, a pure delay (motion reference unit, filtering; default 0.05 s); 0 to 2 s",
        Range::new(0.0, 2.0),
        heave_measurement_lag
    ),
    real_param!(
        "heave_compensation_bandwidth",
        1026,
        "rad/s",
        "Active compensation: bandwidth of the loop, the hook offset follows the measured heave as 1/(1 + s/bandwidth) (default 10 rad/s); 0.01 to 1000 rad/s",
        Range::new(0.01, 1000.0),
        heave_compensation_bandwidth
    ),
    real_param!(
        "sheave_efficiency",
        100,
        "1",
        "Efficiency K of one turning sheave (API RP 9B plain bearings: 0.9615; roller bearings about 0.98); 1 = frictionless; below 0.9 runs with a warning; at least 0.5 (a sheave that loses half the tension is seized)",
        Range::new(0.5, 1.0).suspicious_below(0.9, SHEAVE_BELOW_0_9),
        sheave_efficiency
    ),
    real_param!(
        "travelling_mass",
        101,
        "kg",
        "Travelling equipment: block, hook, top drive, links and elevator (workover blocks about 2 t; 350 t land rigs 35 t); 100 kg to 5e5 kg, above 1.5e5 kg runs with a warning",
        Range::new(100.0, 5e5).suspicious_above(
            1.5e5,
            "the heaviest offshore travelling equipment (1250 t block, hook and top drive) weighs about 100 t"
        ),
        travelling_mass
    ),
    real_param!(
        "drum_radius",
        102,
        "m",
        "Drum radius to the centre of the first wrap layer (drums have 0.3-0.6 m, 20-30 line diameters); 0.1-2 m",
        Range::new(0.1, 2.0),
        drum_radius
    ),
    real_param!(
        "line_diameter",
        103,
        "m",
        "Drill-line diameter (1/2 in = 12.7 mm on small rigs to 2-1/4 in = 57 mm offshore); 5-100 mm; it sets the step of the layer radius",
        Range::new(0.005, 0.1),
        line_diameter
    ),
    real_param!(
        "initial_line_on_drum",
        104,
        "m",
        "Line on the drum at the start (only with wraps_per_layer > 0); at most 1e4 m, and it must fit in half the drum's 40 layers",
        Range::new(0.0, 1e4),
        initial_line_on_drum
    ),
    real_param!(
        "drum_inertia",
        105,
        "kg.m2",
        "Inertia turning with the drum, motor rotors through the gearbox included (default 8000: drum 1000, two 15 kg.m2 rotors x 15^2); 10 to 1e6 kg.m2 (a six-motor offshore drawworks has about 1e5)",
        Range::new(10.0, 1e6),
        drum_inertia
    ),
    real_param!(
        "gear_ratio",
        106,
        "1",
        "Gearbox ratio, motor speed / drum speed (1 = direct-drive permanent-magnet drawworks; AC drives 10-40); 1-100",
        Range::new(1.0, 100.0),
        gear_ratio
    ),
    real_param!(
        "motor_torque_limit",
        107,
        "N.m",
        "Largest motor torque at the motor shaft, all motors (two 750 kW AC motors: 14 kN.m; direct-drive motors some 100 kN.m); 100 N.m to 1e6 N.m",
        Range::new(100.0, 1e6),
        motor_torque_limit
    ),
    real_param!(
        "motor_power_limit",
        108,
        "W",
        "Largest motor power, motoring or regenerating (workover rigs about 200 kW, 2000 hp land rigs 1.5 MW, the largest offshore drawworks 6000-8000 hp, 4.5-6 MW); 1e4 W to 2e7 W, above 1e7 W runs with a warning",
        Range::new(1e4, 2e7).suspicious_above(
            1e7,
            "the largest drawworks (6000-8000 hp) have 4.5-6 MW"
        ),
        motor_power_limit
    ),
    real_param!(
        "line_stiffness",
        109,
        "N/m",
        "Stiffness of the drill line seen at the hook, n^2 E_w A_w / line length (default 1e7: 10 lines of 1-3/8 in, 370 m); 1e4 N/m (one 1/2-in line, E_w A_w about 5e6 N, over 500 m) to 1e9 N/m (24 lines of 2-1/4 in, 1.2e8 N, over 100 m)",
        Range::new(1e4, 1e9),
        line_stiffness
    ),
    real_param!(
        "line_damping",
        110,
        "N.s/m",
        "Viscous damping of the drill line seen at the hook (default 2.4e4: 2 % of critical, 2 sqrt(k m), for the default block; ropes have 1-3 %); 0 to 1e7 N.s/m, 8 times critical for the defaults",
        Range::new(0.0, 1e7),
        line_damping
    ),
    real_param!(
        "speed_gain",
        111,
        "N.m.s/rad",
        "Proportional gain of the drum speed loop (drum torque per drum speed error; drum_inertia x the loop bandwidth, default 5 rad/s); 0 to 1e8 (100 rad/s on 1e6 kg.m2)",
        Range::new(0.0, 1e8),
        speed_gain
    ),
    real_param!(
        "speed_integral_gain",
        112,
        "N.m/rad",
        "Integral gain of the drum speed loop (drum torque per radian of drum angle error; speed_gain x bandwidth / 4); 0 to 1e10 (2.5e9 for the largest speed_gain at 100 rad/s)",
        Range::new(0.0, 1e10),
        speed_integral_gain
    ),
    real_param!(
        "brake_holding_torque",
        113,
        "N.m",
        "Holding torque of the brake at the drum (default 4e5: twice the drum torque of the rated 350 t on 10 lines); 1e3 N.m to 1e7 N.m, ten times the 8e5 N.m that 1250 t on 12 lines needs at a 0.8 m drum radius",
        Range::new(1e3, 1e7),
        brake_holding_torque
    ),
    real_param!(
        "sheave_friction_travel",
        114,
        "m",
        "Fast-line travel over which the sheave friction turns over when the line reverses (default 5 cm: a few degrees of sheave rotation); 0.1 mm to 10 m (two turns of a 1.5 m sheave)",
        Range::new(1e-4, 10.0),
        sheave_friction_travel
    ),
    real_param!(
        "max_substep",
        115,
        "s",
        "Largest internal time step; the model also stays below a tenth of the inverse of its fastest rate (block on line, damping, speed loop); at least 1e-6 s, and a communication step needing more than 1e8 sub-steps (a few seconds of computing) is refused, so no fmi2DoStep runs unbounded",
        Range::new(MIN_SUBSTEP_S, 0.1),
        max_substep
    ),
    real_param!(
        "rop_limit",
        120,
        "m/s",
        "Autodriller: fastest pay-out, the ROP limit (default 60 m/h); 1e-5 m/s (0.036 m/h) to 0.1 m/s (360 m/h, beyond the fastest drilling, about 150 m/h)",
        Range::new(1e-5, 0.1),
        rop_limit
    ),
    real_param!(
        "wob_p_gain",
        121,
        "m/(s.N)",
        "Autodriller: hook speed per newton of WOB error (default 2.5e-7); at most 1e-5, so that even a short stiff string (1e7 N/m) answers in 1/(k K_p) >= 10 ms, slower than the drawworks' speed loop",
        Range::new(0.0, 1e-5),
        wob_p_gain
    ),
    real_param!(
        "wob_i_gain",
        122,
        "m/(s2.N)",
        "Autodriller: integral gain, hook speed per newton-second of WOB error (default wob_p_gain / 40 s); at most 1e-5, the largest wob_p_gain with its integral corner at 1 s",
        Range::new(0.0, 1e-5),
        wob_i_gain
    ),
    real_param!(
        "tag_threshold",
        123,
        "N",
        "Drop of the filtered weight-indicator reading below the tare that counts as the tag (default 20 kN, above the ringing of the hook load); 100 N to 1e6 N (100 t)",
        Range::new(100.0, 1e6),
        tag_threshold
    ),
    real_param!(
        "hook_load_filter_time",
        124,
        "s",
        "Time constant of the filter on the weight-indicator reading (default 1 s, as a driller's WOB display); 1 ms to 100 s",
        Range::new(1e-3, 100.0),
        hook_load_filter_time
    ),
    real_param!(
        "tare_delay",
        125,
        "s",
        "Off bottom the tare is the filtered reading of tare_delay to 2 tare_delay ago (default 10 s); 0.1 s to 3600 s",
        Range::new(0.1, 3600.0),
        tare_delay
    ),
];

/// Why sheave efficiencies below 0.9 are suspicious.
const SHEAVE_BELOW_0_9: &str = "plain-bearing sheaves have 0.96, roller bearings 0.98; below 0.9 a 10-line block loses more than 40 % of the hoisting pull";

/// Integer variables; the enumerations `control_mode` and `heave_compensation` have an
/// Integer twin each for importers that ignore Enumerations (OSP libcosim 0.0.x,
/// docs/drilling.md).
pub static INTEGERS: &[Variable<i32>] = &[
    Variable {
        name: "lines",
        vr: 200,
        causality: Causality::Parameter,
        unit: "",
        description: "Lines strung between crown and travelling block (8-12 on land rigs, 12-16 offshore); 1-24, above 16 runs with a warning",
        range: Some(Range::new(1, 24).suspicious_above(16, "the largest rigs reeve 14-16 lines")),
        get: |v| i32::try_from(v.config.lines).unwrap_or(i32::MAX),
        set: Some(|v, x| {
            v.config.lines = u32::try_from(x).map_err(|_| format!("lines = {x}: must be >= 1"))?;
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: "wraps_per_layer",
        vr: 201,
        causality: Causality::Parameter,
        unit: "",
        description: "Wraps per layer on the drum (a 1.5 m drum holds 42 of 1-3/8 in line); 0 keeps the drum radius constant; at most 200 (a 2 m drum of 1/2-in line has 160)",
        range: Some(Range::new(0, 200)),
        get: |v| i32::try_from(v.config.wraps_per_layer).unwrap_or(i32::MAX),
        set: Some(|v, x| {
            v.config.wraps_per_layer =
                u32::try_from(x).map_err(|_| format!("wraps_per_layer = {x}: must be >= 0"))?;
            Ok(())
        }),
        details: Details::NONE,
    },
    CONTROL_MODE,
    CONTROL_MODE.integer_twin(
        "control_mode_index",
        210,
        "control_mode as an Integer (1 speed_command, 2 autodriller), for importers without Enumerations (OSP libcosim); one value with control_mode",
    ),
    HEAVE_COMPENSATION,
    HEAVE_COMPENSATION.integer_twin(
        "heave_compensation_index",
        1051,
        "heave_compensation as an Integer (1 none, 2 passive, 3 active), for importers without Enumerations (OSP libcosim); one value with heave_compensation",
    ),
];

const CONTROL_MODE: Variable<i32> = model_kit::enumeration_parameter!(
    "control_mode",
    202,
    ControlMode,
    "Who sets the hook speed: the lever or the autodriller",
    |v| v.config.control_mode
);

const HEAVE_COMPENSATION: Variable<i32> = model_kit::enumeration_parameter!(
    "heave_compensation",
    1050,
    HeaveCompensation,
    "Heave compensation of a floating rig: none, passive (gas spring) or active (drum)",
    |v| v.config.heave_compensation
);

/// Boolean variables.
pub static BOOLEANS: &[Variable<bool>] = &[
    Variable {
        name: "brake_engaged",
        vr: 300,
        causality: Causality::Input,
        unit: "",
        description: "Brake set (the drive is off and its integral holds the load torque)",
        range: None,
        get: |v| v.brake_engaged,
        set: Some(|v, x| {
            v.brake_engaged = x;
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: "string_in_slips",
        vr: 301,
        causality: Causality::Input,
        unit: "",
        description: "The string sits in the slips, latched in the elevator: the hook rises only once the lines lift the whole hook_load + slips_load",
        range: None,
        get: |v| v.string_in_slips,
        set: Some(|v, x| {
            v.string_in_slips = x;
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: "tagged",
        vr: 310,
        causality: Causality::Output,
        unit: "",
        description: "The WOB display has seen the bit tag bottom (the tare is held)",
        range: None,
        get: |v| v.outputs.tagged,
        set: None,
        details: Details::NONE,
    }
    .initial_depends_on(AT_REST),
];

/// String variables.
pub static STRINGS: &[Variable<String>] = &[];

impl DrawworksConfig {
    /// Checks every parameter against the valid range of its variable ([`check_parameters`],
    /// so the FMU and scenario files refuse with the same words), then that
    /// `initial_line_on_drum` fits on the drum; returns the warnings of legal but
    /// suspicious values.
    pub fn validate(&self) -> Result<Vec<String>, Error> {
        let warnings = check_parameters(self)?;
        self.check_drum_fit()?;
        self.check_compensator()?;
        Ok(warnings)
    }
}

/// Checks every parameter of `config` against the range of its FMU variable, with the words
/// the FMU's setters use (scenario files and library users go through this); returns the
/// warnings of suspicious values. Limits across parameters are [`DrawworksConfig::validate`]'s.
pub fn check_parameters(config: &DrawworksConfig) -> Result<Vec<String>, Error> {
    let values = Values {
        config: config.clone(),
        ..Values::default()
    };
    let mut warnings = Vec::new();
    let reals = REALS
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .map(|v| {
            (
                v.name,
                v.range.expect("every parameter has a range").check(
                    v.name,
                    &(v.get)(&values),
                    v.unit,
                ),
            )
        });
    let integers = INTEGERS.iter().map(|v| {
        (
            v.name,
            v.range
                .expect("every parameter has a range")
                .check(v.name, &(v.get)(&values), v.unit),
        )
    });
    for (name, checked) in reals.chain(integers) {
        warnings.extend(checked.map_err(|message| Error::OutOfRange { name, message })?);
    }
    Ok(warnings)
}
