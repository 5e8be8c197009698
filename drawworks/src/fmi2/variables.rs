//! The Drawworks FMU's variables, declared once: name, value reference, causality, unit,
//! description, and how to read and write each. `modelDescription.xml` and the get/set
//! dispatch are both generated from these tables (by the `fmi2` crate).

use fmi2::variables::finite;
pub use fmi2::{Causality, Range, variables::find};

use crate::config::{ControlMode, DrawworksConfig};
use crate::error::Error;
use crate::model::Outputs;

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
            outputs: Outputs::default(),
        }
    }
}

/// A variable of the Drawworks FMU.
pub type Variable<T> = fmi2::Variable<T, Values>;

/// Refuses `value` of parameter `name` when the drawworks' own validation of the staged
/// parameters names it (one source for the allowed ranges: [`DrawworksConfig::validate`]);
/// a conflict between parameters is left to fmi2ExitInitializationMode.
fn validated(name: &str, config: &DrawworksConfig) -> Result<(), String> {
    match config.validate() {
        Err(e @ Error::InvalidParameter { name: n, .. }) if n == name => Err(e.to_string()),
        _ => Ok(()),
    }
}

macro_rules! real_param {
    ($name:literal, $vr:expr, $unit:literal, $desc:literal, $field:ident) => {
        Variable {
            name: $name,
            vr: $vr,
            causality: Causality::Parameter,
            unit: $unit,
            description: $desc,
            range: None,
            get: |v: &Values| v.config.$field,
            set: Some(|v: &mut Values, x: f64| {
                v.config.$field = x;
                validated($name, &v.config)
            }),
        }
    };
}

macro_rules! real_output {
    ($name:literal, $vr:expr, $unit:literal, $desc:literal, $field:ident) => {
        Variable {
            name: $name,
            vr: $vr,
            causality: Causality::Output,
            unit: $unit,
            description: $desc,
            range: None,
            get: |v: &Values| v.outputs.$field,
            set: None,
        }
    };
}

/// Real variables: inputs, outputs, parameters.
pub static REALS: &[Variable<f64>] = &[
    Variable {
        name: "hook_load",
        vr: 1,
        causality: Causality::Input,
        unit: "N",
        description: "Hook load of the string: force of the string alone on the hook, down (the travelling equipment is the drawworks' own)",
        range: None,
        get: |v| v.hook_load,
        set: Some(|v, x| {
            v.hook_load = finite("hook_load", x)?;
            Ok(())
        }),
    },
    Variable {
        name: "hook_speed_command",
        vr: 2,
        causality: Causality::Input,
        unit: "m/s",
        description: "The driller's lever: hook speed wanted, positive down (the speed loop turns it into drum speed)",
        range: None,
        get: |v| v.hook_speed_command,
        set: Some(|v, x| {
            v.hook_speed_command = finite("hook_speed_command", x)?;
            Ok(())
        }),
    },
    Variable {
        name: "wob_setpoint",
        vr: 3,
        causality: Causality::Input,
        unit: "N",
        description: "WOB the autodriller holds (control_mode = autodriller), as the surface_wob it infers",
        range: None,
        get: |v| v.wob_setpoint,
        set: Some(|v, x| {
            v.wob_setpoint = finite("wob_setpoint", x)?;
            Ok(())
        }),
    },
    real_output!(
        "hook_displacement",
        10,
        "m",
        "Hook (travelling block) displacement, positive down, 0 at the start",
        hook_displacement
    ),
    real_output!(
        "hook_velocity",
        11,
        "m/s",
        "Hook velocity, positive down",
        hook_velocity
    ),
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
    ),
    real_output!(
        "motor_torque",
        16,
        "N.m",
        "Motor torque at the motor shaft, all motors, positive hoisting",
        motor_torque
    ),
    real_output!(
        "motor_power",
        17,
        "W",
        "Motor power, positive motoring, negative regenerating",
        motor_power
    ),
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
    ),
    real_output!(
        "commanded_hook_speed",
        41,
        "m/s",
        "Hook speed the drive follows: the lever, or the autodriller's command, positive down",
        hook_speed_command
    ),
    real_param!(
        "sheave_efficiency",
        100,
        "1",
        "Efficiency K of one turning sheave (API RP 9B plain bearings: 0.9615; roller bearings about 0.98)",
        sheave_efficiency
    ),
    real_param!(
        "travelling_mass",
        101,
        "kg",
        "Travelling equipment: block, hook, top drive, links and elevator",
        travelling_mass
    ),
    real_param!(
        "drum_radius",
        102,
        "m",
        "Drum radius to the centre of the first wrap layer",
        drum_radius
    ),
    real_param!(
        "line_diameter",
        103,
        "m",
        "Drill-line diameter",
        line_diameter
    ),
    real_param!(
        "initial_line_on_drum",
        104,
        "m",
        "Line on the drum at the start (only with wraps_per_layer > 0)",
        initial_line_on_drum
    ),
    real_param!(
        "drum_inertia",
        105,
        "kg.m2",
        "Inertia turning with the drum, motor rotors through the gearbox included",
        drum_inertia
    ),
    real_param!(
        "gear_ratio",
        106,
        "1",
        "Gearbox ratio, motor speed / drum speed",
        gear_ratio
    ),
    real_param!(
        "motor_torque_limit",
        107,
        "N.m",
        "Largest motor torque at the motor shaft, all motors",
        motor_torque_limit
    ),
    real_param!(
        "motor_power_limit",
        108,
        "W",
        "Largest motor power, motoring or regenerating",
        motor_power_limit
    ),
    real_param!(
        "line_stiffness",
        109,
        "N/m",
        "Stiffness of the drill line seen at the hook (n^2 E_w A_w / line length)",
        line_stiffness
    ),
    real_param!(
        "line_damping",
        110,
        "N.s/m",
        "Viscous damping of the drill line seen at the hook",
        line_damping
    ),
    real_param!(
        "speed_gain",
        111,
        "N.m.s/rad",
        "Proportional gain of the drum speed loop (drum torque per drum speed error)",
        speed_gain
    ),
    real_param!(
        "speed_integral_gain",
        112,
        "N.m/rad",
        "Integral gain of the drum speed loop (drum torque per radian of drum angle error)",
        speed_integral_gain
    ),
    real_param!(
        "brake_holding_torque",
        113,
        "N.m",
        "Holding torque of the brake at the drum",
        brake_torque
    ),
    real_param!(
        "sheave_friction_travel",
        114,
        "m",
        "Fast-line travel over which the sheave friction turns over when the line reverses",
        sheave_friction_travel
    ),
    real_param!(
        "max_substep",
        115,
        "s",
        "Largest internal time step",
        max_substep
    ),
    real_param!(
        "rop_limit",
        120,
        "m/s",
        "Autodriller: fastest pay-out (the ROP limit)",
        rop_limit
    ),
    real_param!(
        "wob_p_gain",
        121,
        "m/(s.N)",
        "Autodriller: hook speed per newton of WOB error",
        wob_p_gain
    ),
    real_param!(
        "wob_i_gain",
        122,
        "m/(s2.N)",
        "Autodriller: integral gain, hook speed per newton-second of WOB error",
        wob_i_gain
    ),
    real_param!(
        "tag_threshold",
        123,
        "N",
        "Drop of the filtered weight-indicator reading below the tare that counts as the tag",
        tag_threshold
    ),
    real_param!(
        "hook_load_filter_time",
        124,
        "s",
        "Time constant of the filter on the weight-indicator reading",
        hook_load_filter_time
    ),
    real_param!(
        "tare_delay",
        125,
        "s",
        "Off bottom the tare is the filtered reading of tare_delay to 2 tare_delay ago",
        tare_delay
    ),
];

/// Enumeration type of `control_mode`.
pub const CONTROL_MODE_ITEMS: &[(&str, &str)] = &[
    ("speed_command", "The driller's lever: hook_speed_command"),
    (
        "autodriller",
        "The autodriller pays out line to hold wob_setpoint, at most rop_limit",
    ),
];
const CONTROL_MODES: [ControlMode; 2] = [ControlMode::SpeedCommand, ControlMode::Autodriller];

/// Integer variables; the enumeration `control_mode` has an Integer twin for importers
/// that ignore Enumerations (OSP libcosim 0.0.x, docs/drilling.md).
pub static INTEGERS: &[Variable<i32>] = &[
    Variable {
        name: "lines",
        vr: 200,
        causality: Causality::Parameter,
        unit: "",
        description: "Lines strung between crown and travelling block (8-12 on land rigs)",
        range: None,
        get: |v| v.config.lines as i32,
        set: Some(|v, x| {
            v.config.lines = u32::try_from(x).map_err(|_| format!("lines = {x}: must be >= 1"))?;
            validated("lines", &v.config)
        }),
    },
    Variable {
        name: "wraps_per_layer",
        vr: 201,
        causality: Causality::Parameter,
        unit: "",
        description: "Wraps per layer on the drum; 0 keeps the drum radius constant",
        range: None,
        get: |v| v.config.wraps_per_layer as i32,
        set: Some(|v, x| {
            v.config.wraps_per_layer =
                u32::try_from(x).map_err(|_| format!("wraps_per_layer = {x}: must be >= 0"))?;
            validated("wraps_per_layer", &v.config)
        }),
    },
    CONTROL_MODE,
    CONTROL_MODE.integer_twin(
        "control_mode_index",
        210,
        "control_mode as an Integer (1 speed_command, 2 autodriller), for importers without Enumerations (OSP libcosim); one value with control_mode",
    ),
];

const CONTROL_MODE: Variable<i32> = Variable {
    name: "control_mode",
    vr: 202,
    causality: Causality::Parameter,
    unit: "ControlMode",
    description: "Who sets the hook speed: the lever or the autodriller",
    range: Some(Range::new(1, CONTROL_MODES.len() as i32)),
    get: |v| {
        CONTROL_MODES
            .iter()
            .position(|m| *m == v.config.control_mode)
            .expect("listed") as i32
            + 1
    },
    set: Some(|v, x| {
        v.config.control_mode = usize::try_from(x - 1)
            .ok()
            .and_then(|i| CONTROL_MODES.get(i).copied())
            .ok_or_else(|| format!("control_mode = {x}: must be an item 1..=2"))?;
        Ok(())
    }),
};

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
    },
    Variable {
        name: "string_in_slips",
        vr: 301,
        causality: Causality::Input,
        unit: "",
        description: "The string sits in the slips, latched in the elevator: the hook rises only once the lines lift the whole hook_load",
        range: None,
        get: |v| v.string_in_slips,
        set: Some(|v, x| {
            v.string_in_slips = x;
            Ok(())
        }),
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
    },
];

/// String variables.
pub static STRINGS: &[Variable<String>] = &[];
