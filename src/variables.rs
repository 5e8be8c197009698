//! The string model's interface, declared once: every parameter, input and output with its
//! name (the same in a scenario file, the FMU and the CSV), value reference, causality,
//! unit, valid range with its reason, description, and where its value lives in
//! [`Values`]. The FMU's glue (`fmus/DynamicTorqueDrag`) generates `modelDescription.xml`
//! and the get/set dispatch from these tables, and [`check_parameters`] checks scenario
//! files and library users by the same ranges, so nothing can drift.

use std::path::PathBuf;

pub use model_kit::{Causality, Range, variables::find};

use crate::bit::BitModel;
use crate::config::ModelConfig;
use crate::error::Error;
use crate::friction::{Breakaway, FrictionModel, InitialFriction, NormalForce};
use crate::limits::{
    APPARENT_DENSITY_KG_M3, MAX_ABS_AZIMUTH_DEG, MAX_CURVATURE_PER_M, MAX_HOOK_SPEED_M_S,
    MAX_LINEAR_MASS_KG_M, MAX_MEASURED_DEPTH_M, MAX_NOZZLE_AREA_M2, MAX_PIPE_OD_M,
    MAX_PUMP_RATE_M3_S, MAX_TOP_DRIVE_RPM, MAX_TORQUE_ON_BIT_N_M, MAX_WOB_N, MIN_LINEAR_MASS_KG_M,
    MIN_PIPE_OD_M, SHEAR_MODULUS_PA, YOUNG_MODULUS_PA,
};
use crate::rotation::TopDriveModel;
use crate::solver::Outputs;
use model_kit::Details;
use model_kit::enumeration_parameter;
use model_kit::units::RAD_S_PER_RPM;

/// Everything an importer can read or write.
#[derive(Debug, Clone, Default)]
pub struct Values {
    /// Parameters (the model).
    pub config: ModelConfig,
    /// Hook displacement input [m].
    pub hook_displacement: f64,
    /// WOB input [N].
    pub wob: f64,
    /// Top-drive speed input (speed or set point) [rad/s].
    pub top_drive_speed: f64,
    /// Torque on bit input [N·m].
    pub torque_on_bit: f64,
    /// Hook velocity input [m/s], used when `use_hook_velocity` is set.
    pub hook_velocity: f64,
    /// Whether the hook extrapolates with the `hook_velocity` input over a step.
    pub use_hook_velocity: bool,
    /// The slips input: the string's top held at rest.
    pub in_slips: bool,
    /// Stands taken off the top since the start input (negative: added).
    pub stands_removed: i32,
    /// Hook displacement input at the string's top [m]: the input minus it is the top's
    /// position in the string's own frame (set at initialization and when the slips are
    /// pulled).
    pub hook_offset: f64,
    /// Outputs at the current time.
    pub outputs: Outputs,
    /// Friction state per node, hook to bit: `S` stick, `U` sliding up, `D` sliding down,
    /// `R` sliding while turning, `F` free (no wall contact).
    pub friction_states: String,
}

/// The outputs of the on-demand passes, string limits and surge
/// ([`crate::solver::Simulation::outputs`]): the FMU computes them only when a getter asks
/// for one of them.
pub const ON_DEMAND_OUTPUTS: [&str; 9] = [
    "buckling_margin_min",
    "buckling_margin_md",
    "max_utilisation",
    "max_utilisation_md",
    "helically_buckled",
    "surge_pressure",
    "ecd_bit",
    "ecd_shoe",
    "bottom_hole_pressure",
];

/// The output listing every node's friction state: built only when read.
pub const FRICTION_STATES: &str = "friction_states";

/// A variable of DynamicTorqueDrag.
pub type Variable<T> = model_kit::Variable<T, Values>;

// The rows' macros give their value its type, so that a builder (`.depends_on(..)`,
// `.display_unit(..)`) can follow them.
macro_rules! real_param {
    ($($args:tt)*) => {{
        let v: Variable<f64> = model_kit::settable_real!(Parameter, $($args)*);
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

/// Value reference of the `top_drive_speed` input.
pub const TOP_DRIVE_SPEED_VR: u32 = 3;
/// Value reference of the `torque_on_bit` input.
pub const TORQUE_ON_BIT_VR: u32 = 4;
/// Value reference of the `pump_rate` input.
pub const PUMP_RATE_VR: u32 = 134;
/// Value reference of the `hook_velocity` input.
pub const HOOK_VELOCITY_VR: u32 = 5;

/// Why a Karnopp band wider than the slowest real motion is suspicious.
const WIDE_KARNOPP_BAND: &str =
    "a band above 0.01 m/s (ROP 36 m/h) counts slow sliding as sticking";
/// Why friction factors above 1 are suspicious.
const FRICTION_ABOVE_1: &str = "steel on casing or rock gives 0.1-0.5; above 1 the string grips the wall harder than it presses on it";

/// The model's usual display unit of each unit (a row may name another, as `rop` does).
pub const DISPLAY_UNITS: &[(&str, &str)] = &[
    ("N", "kN"),
    ("rad", "deg"),
    ("Pa", "bar"),
    ("rad/s", "rpm"),
    ("N.m", "kN.m"),
];

/// Over times shorter than 2L/c the top of the string is a dashpot: the hook load and the
/// stretch answer the hook's motion within the step (SPEC §7), their direct feedthrough.
const TOP_OF_STRING: &[&str] = &["hook_displacement", "hook_velocity"];

/// Real variables: inputs, outputs (hook_load first), parameters.
pub static REALS: &[Variable<f64>] = &[
    Variable {
        name: "hook_displacement",
        vr: 1,
        causality: Causality::Input,
        unit: "m",
        description: "Hook displacement, positive down (into the hole), 0 at the start; within 20 000 m either way, the deepest supported well",
        range: Some(Range::new(-MAX_MEASURED_DEPTH_M, MAX_MEASURED_DEPTH_M)),
        get: |v| v.hook_displacement,
        set: Some(|v, x| {
            v.hook_displacement = x;
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: "wob",
        vr: 2,
        causality: Causality::Input,
        unit: "N",
        description: "Weight on bit (0 = off bottom, negative = pull on a stuck bit); the bit force is -wob; within 5 MN either way, beyond the weight of any string and the pull that parts 5-in S-135 pipe (3.1 MN)",
        range: Some(Range::new(-MAX_WOB_N, MAX_WOB_N)),
        get: |v| v.wob,
        set: Some(|v, x| {
            v.wob = x;
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: "top_drive_speed",
        range: Some(Range::new(
            -MAX_TOP_DRIVE_RPM * RAD_S_PER_RPM,
            MAX_TOP_DRIVE_RPM * RAD_S_PER_RPM,
        )),
        vr: TOP_DRIVE_SPEED_VR,
        causality: Causality::Input,
        unit: "rad/s",
        description: "Top-drive speed, positive clockwise seen from above: the speed of the top of the string (top_drive_model = kinematic) or the speed set point (speed_controlled); within 104.7 rad/s (1000 rpm) either way, four times the fastest top drives",
        get: |v| v.top_drive_speed,
        set: Some(|v, x| {
            v.top_drive_speed = x;
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: "torque_on_bit",
        range: Some(Range::new(-MAX_TORQUE_ON_BIT_N_M, MAX_TORQUE_ON_BIT_N_M)),
        vr: TORQUE_ON_BIT_VR,
        causality: Causality::Input,
        unit: "N.m",
        description: "Torque on bit, positive when it resists the drilling rotation (0 = off bottom); within 1e6 N.m either way, twenty times what bits take (some 50 kN.m)",
        get: |v| v.torque_on_bit,
        set: Some(|v, x| {
            v.torque_on_bit = x;
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: "hook_velocity",
        vr: HOOK_VELOCITY_VR,
        causality: Causality::Input,
        unit: "m/s",
        description: "Hook velocity, positive down, as the drawworks computes it (used when use_hook_velocity is set); within 10 m/s either way, beyond any drawworks (the fastest blocks travel about 2 m/s)",
        range: Some(Range::new(-MAX_HOOK_SPEED_M_S, MAX_HOOK_SPEED_M_S)),
        get: |v| v.hook_velocity,
        set: Some(|v, x| {
            v.hook_velocity = x;
            Ok(())
        }),
        details: Details::NONE,
    },
    real_output!(
        "hook_load",
        10,
        "N",
        "Hook load: real axial force the hook exerts on the string, upward positive",
        hook_load
    )
    .depends_on(TOP_OF_STRING),
    real_output!(
        "bit_displacement",
        11,
        "m",
        "Bit displacement since the start, positive down",
        bit_displacement
    ),
    real_output!(
        "bit_velocity",
        12,
        "m/s",
        "Bit velocity, positive down",
        bit_velocity
    ),
    real_output!(
        "stick_fraction",
        13,
        "1",
        "Fraction of the nodes in wall contact (the hook node and contact-free nodes left out) that stick; 0 when no node touches the wall",
        stick_fraction
    ),
    real_output!(
        "min_effective_force",
        14,
        "N",
        "Smallest effective axial force along the string (negative = compression)",
        min_effective_force
    ),
    real_output!(
        "max_effective_force",
        15,
        "N",
        "Largest effective axial force along the string",
        max_effective_force
    ),
    real_output!(
        "string_stretch",
        16,
        "m",
        "Change of the string's length since the start (bit minus hook displacement)",
        string_stretch
    )
    .depends_on(TOP_OF_STRING),
    real_output!(
        "standpipe_pressure",
        17,
        "Pa",
        "Gauge pressure inside the pipe at the top of the string (surface lines not included)",
        standpipe_pressure
    ),
    real_output!(
        "bottom_hole_pressure",
        18,
        "Pa",
        "Gauge pressure in the annulus at the bit",
        bottom_hole_pressure
    ),
    real_output!(
        "bit_pressure_drop",
        19,
        "Pa",
        "Pressure drop across the bit nozzles",
        bit_pressure_drop
    ),
    real_output!(
        "pump_open_force",
        20,
        "N",
        "Net downward force of the bit's pressure drop and jet on the string",
        pump_open_force
    ),
    real_output!(
        "surge_pressure",
        1000,
        "Pa",
        "Surge pressure at the bit: the bottom-hole pressure change the pipe's motion makes (+ surge running in, - swab pulling out), from each segment's displaced flow and the mud's clinging (docs/surge.md); included in bottom_hole_pressure",
        surge_pressure
    ),
    real_output!(
        "ecd_bit",
        1001,
        "kg/m3",
        "Equivalent circulating density at the bit: annular pressure (back pressure, hydrostatic, friction, surge) over g TVD; 0 without mud",
        ecd_bit
    ),
    real_output!(
        "ecd_shoe",
        1002,
        "kg/m3",
        "Equivalent circulating density at the casing shoe (shoe_depth); 0 without a shoe or without mud",
        ecd_shoe
    ),
    real_output!(
        "surface_torque",
        30,
        "N.m",
        "Surface torque: the torque the top drive exerts on the string",
        surface_torque
    ),
    real_output!(
        "bit_rotary_speed",
        31,
        "rad/s",
        "Rotary speed of the bit",
        bit_rotary_speed
    ),
    real_output!(
        "string_twist",
        32,
        "rad",
        "Twist of the string: top angle minus bit angle",
        string_twist
    ),
    real_output!(
        "surface_rotary_speed",
        33,
        "rad/s",
        "Rotary speed of the top drive's quill (the top of the string)",
        top_drive_speed
    ),
    real_output!(
        "top_drive_torque",
        34,
        "N.m",
        "Motor torque of the top drive (kinematic: equal to surface_torque)",
        top_drive_torque
    ),
    real_output!(
        "max_torque",
        35,
        "N.m",
        "Largest torque along the string",
        max_torque
    ),
    real_output!(
        "stick_slip_severity",
        36,
        "1",
        "Stick-slip severity of the bit over the last severity_window seconds, (max - min) / (2 mean) of bit_rotary_speed as drilling logs report it: above 1 the bit stops (full stick-slip); 0 while it does not turn",
        stick_slip_severity
    ),
    real_output!(
        "bit_stick_fraction",
        37,
        "1",
        "Share of the last severity_window seconds the bit stood still",
        bit_stick_fraction
    ),
    real_output!(
        "buckling_margin_min",
        40,
        "N",
        "Smallest buckling margin along the string: sinusoidal critical load minus compressive effective force (negative = buckled there)",
        buckling_margin_min
    ),
    real_output!(
        "buckling_margin_md",
        41,
        "m",
        "Measured depth of the smallest buckling margin: where the string buckles first",
        buckling_margin_md
    ),
    real_output!(
        "max_utilisation",
        42,
        "1",
        "Largest von Mises stress (tension, bending in curved hole, torque, pressures) over yield_strength along the string",
        max_utilisation
    ),
    real_output!(
        "max_utilisation_md",
        43,
        "m",
        "Measured depth of max_utilisation",
        max_utilisation_md
    ),
    real_output!(
        "wob_downhole",
        50,
        "N",
        "Weight on bit at the bit: the contact law's (bit_model = on_bottom) or the wob input (prescribed)",
        wob_downhole
    ),
    real_output!(
        "rop",
        51,
        "m/s",
        "Rate of penetration: how fast the hole bottom deepens, from the drilling law (on_bottom); 0 with a prescribed WOB",
        rop
    )
    .display_unit("m/h"),
    real_output!(
        "hole_depth",
        52,
        "m",
        "Depth (MD) of the hole bottom (on_bottom); prescribed: the bit's starting depth",
        hole_depth
    ),
    real_output!(
        "bit_torque",
        53,
        "N.m",
        "Torque on bit: the bit-torque law mu_b WOB D_bit / 3 while the bit turns on bottom (on_bottom), else the torque_on_bit input (prescribed)",
        bit_torque
    ),
    real_param!(
        "mu_static",
        100,
        "1",
        "Maximum sticking friction factor (Karnopp), at least mu_dynamic; above 1 runs with a warning",
        Range::new(0.0, 2.0).suspicious_above(1.0, FRICTION_ABOVE_1),
        |v| v.config.friction.mu_static
    ),
    real_param!(
        "mu_dynamic",
        101,
        "1",
        "Sliding friction factor; above 1 runs with a warning (at 2 a 90 deg build already multiplies the tension by exp(2 pi/2) = 23)",
        Range::new(0.0, 2.0).suspicious_above(1.0, FRICTION_ABOVE_1),
        |v| v.config.friction.mu_dynamic
    ),
    real_param!(
        "karnopp_velocity",
        102,
        "m/s",
        "Karnopp velocity band: |v| below it counts as at rest; above 0.01 m/s, the slowest real motion (ROP 36 m/h), runs with a warning (slow sliding then counts as sticking, as in the wide stick bands of torsional stick-slip studies); at most 1 m/s, a trip's speed",
        Range::new(1e-8, 1.0).suspicious_above(1e-2, WIDE_KARNOPP_BAND),
        |v| v.config.friction.karnopp_velocity
    ),
    real_param!(
        "karnopp_angular_velocity",
        108,
        "rad/s",
        "Band on the angular speed while the string turns (Aarsnes & Shor's omega_c, 1.5 rad/s in their cases): a node counts as at rest when its slip speed is below this times its contact radius; 0 (default) = karnopp_velocity; at most 10 rad/s (95 rpm)",
        Range::new(0.0, 10.0),
        |v| v.config.friction.karnopp_angular_velocity
    ),
    real_param!(
        "shoe_depth",
        103,
        "m",
        "Casing shoe (MD): cased-hole friction factors above, open-hole below; 0 = no casing, mu_static and mu_dynamic everywhere",
        Range::new(0.0, MAX_MEASURED_DEPTH_M),
        |v| v.config.friction.shoe_depth
    ),
    real_param!(
        "mu_cased",
        104,
        "1",
        "Sliding friction factor in cased hole (above shoe_depth)",
        Range::new(0.0, 2.0).suspicious_above(1.0, FRICTION_ABOVE_1),
        |v| v.config.friction.mu_cased
    ),
    real_param!(
        "mu_open",
        105,
        "1",
        "Sliding friction factor in open hole (below shoe_depth)",
        Range::new(0.0, 2.0).suspicious_above(1.0, FRICTION_ABOVE_1),
        |v| v.config.friction.mu_open
    ),
    real_param!(
        "mu_cased_static",
        106,
        "1",
        "Maximum sticking friction factor in cased hole (above shoe_depth)",
        Range::new(0.0, 2.0).suspicious_above(1.0, FRICTION_ABOVE_1),
        |v| v.config.friction.mu_cased_static
    ),
    real_param!(
        "mu_open_static",
        107,
        "1",
        "Maximum sticking friction factor in open hole (below shoe_depth)",
        Range::new(0.0, 2.0).suspicious_above(1.0, FRICTION_ABOVE_1),
        |v| v.config.friction.mu_open_static
    ),
    real_param!(
        "kop_depth",
        110,
        "m",
        "Kick-off depth (MD) of the built-in profile; the build must end above total_depth",
        Range::new(0.0, MAX_MEASURED_DEPTH_M),
        |v| v.config.well.kop_depth
    ),
    real_param!(
        "build_radius",
        111,
        "m",
        "Radius of the build section of the built-in profile (10 m: the tightest short-radius wells); at least 10 segment lengths, see segment_length",
        Range::new(1.0 / MAX_CURVATURE_PER_M, 1e5),
        |v| v.config.well.build_radius
    ),
    real_param!(
        "final_inclination",
        112,
        "rad",
        "Inclination after the build of the built-in profile",
        Range::new(0.0, std::f64::consts::PI),
        |v| v.config.well.final_inclination
    ),
    real_param!(
        "azimuth",
        113,
        "rad",
        "Azimuth of the built-in profile",
        Range::new(
            -MAX_ABS_AZIMUTH_DEG.to_radians(),
            MAX_ABS_AZIMUTH_DEG.to_radians()
        ),
        |v| v.config.well.azimuth
    ),
    real_param!(
        "total_depth",
        114,
        "m",
        "Total depth (MD) of the hole of the built-in profile (it may end inside the build; 20 km: beyond the longest wells, about 15 km MD)",
        Range::new(10.0, MAX_MEASURED_DEPTH_M),
        |v| v.config.well.total_depth
    ),
    real_param!(
        "bit_depth",
        115,
        "m",
        "Bit depth (MD along the well path): the string hangs from the surface to here; 0 = at the well's total depth",
        Range::new(0.0, MAX_MEASURED_DEPTH_M),
        |v| v.config.string.bit_depth
    ),
    real_param!(
        "pipe_od",
        120,
        "m",
        "Pipe outer diameter (one-section string); below hole_diameter",
        Range::new(MIN_PIPE_OD_M, MAX_PIPE_OD_M),
        |v| v.config.string.sections[0].od
    ),
    real_param!(
        "pipe_id",
        121,
        "m",
        "Pipe inner diameter (one-section string); below pipe_od",
        Range::new(0.0, MAX_PIPE_OD_M),
        |v| v.config.string.sections[0].id
    ),
    real_param!(
        "pipe_linear_mass",
        122,
        "kg/m",
        "Pipe mass per length in air, tool joints included (3/4-inch coiled tubing about 0.5, 11-inch collars about 450); over the steel area it must give 1000-20000 kg/m3",
        Range::new(MIN_LINEAR_MASS_KG_M, MAX_LINEAR_MASS_KG_M),
        |v| v.config.string.sections[0].linear_mass
    ),
    real_param!(
        "young_modulus",
        123,
        "Pa",
        "Young's modulus of the pipe (composite about 2e10, steel 2.07e11)",
        Range::new(YOUNG_MODULUS_PA.0, YOUNG_MODULUS_PA.1),
        |v| v.config.string.sections[0].young_modulus
    ),
    real_param!(
        "poisson_ratio",
        124,
        "1",
        "Poisson ratio of the pipe (below 0.5, the incompressible limit)",
        Range::new(0.0, 0.49),
        |v| v.config.string.sections[0].poisson_ratio
    ),
    real_param!(
        "yield_strength",
        126,
        "Pa",
        "Minimum yield strength of the pipe grade (default G-105, 724 MPa; API grades E-75 to V-150 span 517-1034 MPa); from 1e8 Pa, a third of aluminium drill pipe's 300 MPa, the weakest pipe made, to 2e9 Pa, the strongest (maraging) steels",
        Range::new(1e8, 2e9),
        |v| v.config.string.yield_strength
    ),
    real_param!(
        "stand_length",
        1102,
        "m",
        "Length of one stand: what a change of stands_removed takes off or adds at the top of the string; from a single range-1 joint (about 5.5 m) to three range-3 joints (about 45 m)",
        Range::new(
            crate::connection::STAND_LENGTH_RANGE_M.0,
            crate::connection::STAND_LENGTH_RANGE_M.1
        ),
        |v| v.config.string.stand_length
    ),
    real_output!(
        "slips_load",
        1103,
        "N",
        "Load of the string on the slips while in_slips: the real axial force at its top, which the hook carries otherwise (hook_load is 0 in the slips); 0 on the hook",
        slips_load
    )
    .depends_on(TOP_OF_STRING),
    real_output!(
        "bit_measured_depth",
        1104,
        "m",
        "Measured depth of the bit now: where it started (the parameter bit_depth, or the well's total depth) plus its displacement since then; a connection does not move it",
        bit_depth
    ),
    {
        let v: Variable<f64> = model_kit::real_output!(
            "top_displacement",
            1105,
            "m",
            "Position of the string's top in the hook's frame (+ down, 0 where hook_displacement started): in the slips where they hold it; the hook meets the string's top there before in_slips turns false",
            |v| v.outputs.hook_displacement + v.hook_offset
        );
        v
    }
    .depends_on(TOP_OF_STRING),
    real_param!(
        "steel_density",
        125,
        "kg/m3",
        "Steel density: the string displaces pipe_linear_mass / steel_density of mud per length, tool joints included (buoyancy)",
        Range::new(APPARENT_DENSITY_KG_M3.0, APPARENT_DENSITY_KG_M3.1),
        |v| v.config.string.steel_density
    ),
    Variable {
        name: "shear_modulus",
        vr: 127,
        causality: Causality::Parameter,
        unit: "Pa",
        description: "Shear modulus of the pipe; 0 = young_modulus / (2 (1 + poisson_ratio)) (steel 7.96e10); otherwise 1e9 to 2e11 Pa: isotropic pipe has E/3 to E/2, so 3.3e9 for the softest young_modulus to 2e11 for the stiffest, composite pipe down to about E/10",
        range: Some(Range::new(0.0, SHEAR_MODULUS_PA.1)),
        get: |v| v.config.string.sections[0].shear_modulus.unwrap_or(0.0),
        set: Some(|v, x| {
            v.config.string.sections[0].shear_modulus = (x > 0.0).then_some(x);
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: "contact_radius",
        vr: 128,
        causality: Causality::Parameter,
        unit: "m",
        description: "Radius at which the pipe touches the wall (tool-joint OD / 2 where joints touch, 0.084 m for 5-in pipe's 6-5/8-in joints); 0 = pipe_od / 2; at most 0.5 m, half the largest pipe_od",
        range: Some(Range::new(0.0, 0.5 * MAX_PIPE_OD_M)),
        get: |v| v.config.string.sections[0].contact_radius.unwrap_or(0.0),
        set: Some(|v, x| {
            v.config.string.sections[0].contact_radius = (x > 0.0).then_some(x);
            Ok(())
        }),
        details: Details::NONE,
    },
    real_param!(
        "hole_diameter",
        130,
        "m",
        "Hole diameter (annulus; also the clearance of the buckling check, with or without mud); above every pipe OD",
        Range::new(0.05, 2.0),
        |v| v.config.fluid.hole_diameter
    ),
    real_param!(
        "mud_density",
        131,
        "kg/m3",
        "Mud density; above steel (7850 kg/m3) runs with a warning",
        Range::new(1.0, 2e4).suspicious_above(
            7850.0,
            "a mud heavier than steel floats the string; drilling muds weigh 800-2600 kg/m3"
        ),
        |v| v.config.fluid.mud_density
    ),
    real_param!(
        "plastic_viscosity",
        132,
        "Pa.s",
        "Bingham plastic viscosity PV (water 1e-3)",
        Range::new(1e-4, 1.0),
        |v| v.config.fluid.plastic_viscosity
    ),
    real_param!(
        "yield_point",
        133,
        "Pa",
        "Bingham yield point YP (drilling muds up to about 25 Pa)",
        Range::new(0.0, 100.0),
        |v| v.config.fluid.yield_point
    ),
    Variable {
        name: "pump_rate",
        vr: PUMP_RATE_VR,
        causality: Causality::Input,
        unit: "m3/s",
        description: "Pump rate (down the pipe, up the annulus); held over each step, the flow steady at once; 0.2 m3/s = 3200 gal/min, beyond the largest rig pumps",
        range: Some(Range::new(0.0, MAX_PUMP_RATE_M3_S)),
        get: |v| v.config.fluid.pump_rate,
        set: Some(|v, x| {
            v.config.fluid.pump_rate = x;
            Ok(())
        }),
        details: Details::NONE,
    },
    real_param!(
        "annulus_back_pressure",
        135,
        "Pa",
        "Annular pressure at surface (gauge): not below vacuum (-1 atm), at most 1000 bar (a 15 000 psi BOP)",
        Range::new(-101325.0, 1e8),
        |v| v.config.fluid.annulus_back_pressure
    ),
    real_param!(
        "pipe_drag_coefficient",
        136,
        "N.s/m2",
        "Viscous mud drag on the moving pipe per length and velocity (0 = paper's model; about 1e3 damps the paper's vertical section critically); drag x max_time_step must stay below the linear mass, or one step would reverse a velocity",
        Range::new(0.0, 1e4),
        |v| v.config.fluid.pipe_drag_coefficient
    ),
    real_param!(
        "mud_damping_scale",
        138,
        "1",
        "Scale of the laminar Couette drag of the mud (plastic viscosity) on the moving and turning pipe, on with the fluid: 1 = the formula (2 pi PV / ln(r_h/r_p) axially, 4 pi PV r_p2 r_h2 / (r_h2 - r_p2) in rotation; 0.24 N.s/m2 and 1.6e-3 N.m.s/rad per m for 5-in pipe in an 8.5-in hole at 20 cP), 0 = none; at most 1000",
        Range::new(0.0, 1000.0),
        |v| v.config.fluid.mud_damping_scale
    ),
    real_param!(
        "bit_nozzle_area",
        137,
        "m2",
        "Total flow area of the bit nozzles (0 = no bit pressure drop; bits have 2e-4 to 1.5e-3 m2, 0.3-2.3 in2); otherwise at least 2e-5 m2 (one 7/32-in nozzle, the smallest made) and at most 5e-3 m2 (six 1-1/4-in nozzles, beyond the largest bits)",
        Range::new(0.0, MAX_NOZZLE_AREA_M2),
        |v| v.config.fluid.bit_nozzle_area
    ),
    real_param!(
        "fann_600",
        1003,
        "1",
        "Fann 35 dial reading at 600 rpm of the mud report; > 0: the mud (the pumps' friction losses and the surge) is the API RP 13D Herschel-Bulkley fluid of fann_600, fann_300, fann_6, fann_3 (power law with fann_6 = fann_3 = 0); 0 = the Bingham plastic of plastic_viscosity and yield_point; the dial reads 0-300",
        Range::new(0.0, 300.0),
        |v| v.config.fluid.fann_600
    ),
    real_param!(
        "fann_300",
        1004,
        "1",
        "Fann 35 dial reading at 300 rpm (below fann_600; used when fann_600 > 0)",
        Range::new(0.0, 300.0),
        |v| v.config.fluid.fann_300
    ),
    real_param!(
        "fann_6",
        1005,
        "1",
        "Fann 35 dial reading at 6 rpm (between fann_3 and 2 fann_3: the yield stress 2 fann_3 - fann_6 is not negative)",
        Range::new(0.0, 300.0),
        |v| v.config.fluid.fann_6
    ),
    real_param!(
        "fann_3",
        1006,
        "1",
        "Fann 35 dial reading at 3 rpm",
        Range::new(0.0, 300.0),
        |v| v.config.fluid.fann_3
    ),
    real_param!(
        "top_drive_inertia",
        150,
        "kg.m2",
        "Rotating inertia of the top drive at the quill (speed_controlled): motor rotors of 10-30 kg.m2 through gearboxes of 8-10 give 500-3000 kg.m2; at most 1e4, three times the largest; 0 = the top node alone",
        Range::new(0.0, 1e4),
        |v| v.config.rotation.top_drive_inertia
    ),
    real_param!(
        "speed_loop_p_gain",
        151,
        "N.m.s/rad",
        "Proportional gain of the top drive's speed loop, in impedance units: the pipe's torsional impedance J_p sqrt(G rho) is about 300 N.m.s/rad for 5-in pipe, 700 for 6-5/8-in; soft-torque drives match it, stiff drives use 30-100 times it (default 3e4); at most 1e6, over 1000 times the largest pipe's, where a drive is kinematic (the P term is implicit, so any gain is stable)",
        Range::new(0.0, 1e6),
        |v| v.config.rotation.speed_loop_p_gain
    ),
    real_param!(
        "speed_loop_i_gain",
        152,
        "N.m/rad",
        "Integral gain of the top drive's speed loop: speed_loop_p_gain times the integral corner frequency, 0.5-2 rad/s in drives (default 1 rad/s); at most 1e7, a 10 rad/s corner on the largest proportional gain",
        Range::new(0.0, 1e7),
        |v| v.config.rotation.speed_loop_i_gain
    ),
    real_param!(
        "top_drive_torque_limit",
        153,
        "N.m",
        "Largest motor torque of the top drive (speed_controlled): top drives deliver 30-150 kN.m (250 kN.m to make up joints); 100 N.m (turns no string) to 1e6 N.m (no limit in practice)",
        Range::new(100.0, 1e6),
        |v| v.config.rotation.top_drive_torque_limit
    ),
    real_param!(
        "torsional_damping",
        154,
        "N.s/rad",
        "Viscous moment of the mud on the turning pipe per metre of string and rad/s (0 = none): laminar Couette flow of a 20 cP mud between 5-in pipe and an 8.5-in hole gives 1.6e-3; at most 100, and torsional_damping x max_time_step must stay below the pipe's polar inertia per length (0.093 kg.m2/m for 5-in pipe), or one step would reverse a rotation",
        Range::new(0.0, 100.0),
        |v| v.config.rotation.torsional_damping
    ),
    real_param!(
        "torsional_damping_rate",
        157,
        "1/s",
        "Viscous damping of the rotation in proportion to the pipe's polar inertia: moment -k_t rho J omega per length (Aarsnes & Shor's k_t as a rate; their code's well B applies 0.083/s); 0 = none; at most 100/s, and its product with max_time_step must stay below 1",
        Range::new(0.0, 100.0),
        |v| v.config.rotation.torsional_damping_rate
    ),
    real_param!(
        "severity_window",
        158,
        "s",
        "Moving window of stick_slip_severity and bit_stick_fraction (drilling logs use 5-30 s, a few stick-slip periods); from 0.01 s to 600 s",
        Range::new(0.01, 600.0),
        |v| v.config.rotation.severity_window
    ),
    real_param!(
        "internal_damping",
        155,
        "s",
        "Retardation time eta of the torsional strain rate (Kelvin-Voigt): torque G J (dtheta/ds + eta domega/ds); it damps a torsional wave of angular frequency W by the ratio eta W / 2, so the mesh's shortest waves most (see docs/rotation.md); 0 = none; at most 1e-2 s",
        Range::new(0.0, 1e-2),
        |v| v.config.rotation.internal_damping
    ),
    real_param!(
        "set_point_filter_time",
        156,
        "s",
        "Time constant of a first-order filter on the speed loop's set point (speed_controlled; Aarsnes & Shor 2018 use 1 s); 0 = none; at most 100 s",
        Range::new(0.0, 100.0),
        |v| v.config.rotation.set_point_filter_time
    ),
    real_param!(
        "bottom_offset",
        160,
        "m",
        "Hole bottom below the bit at the start (bit_model = on_bottom; 0 = on bottom); at most 100 m, three stands: a bit further off bottom is tripping, not drilling",
        Range::new(0.0, 100.0),
        |v| v.config.bit.bottom_offset
    ),
    real_param!(
        "bit_diameter",
        161,
        "m",
        "Bit diameter D_bit of the drilling and torque laws (8.5 in default); from slim-hole bits (3 7/8 in, 0.098 m) to 36-in spud bits (0.91 m)",
        Range::new(0.05, 1.0),
        |v| v.config.bit.bit_diameter
    ),
    real_param!(
        "contact_stiffness",
        162,
        "N/m",
        "Stiffness k of the rock under the bit (one-sided penalty contact, WOB = k penetration + c rate); 1e8 = 1 mm per 100 kN; from 1e5 (1 m per 100 kN, softer than any formation) to 1e11 (four times the bit body's own EA/L, about 2.5e10); the explicit scheme may refuse less, naming the largest stable k",
        Range::new(1e5, 1e11),
        |v| v.config.bit.contact_stiffness
    ),
    real_param!(
        "contact_damping",
        163,
        "N.s/m",
        "Damping c of the bit-rock contact, on the rate of penetration (1e5: close to the pipe's impedance 1.4e5, so a tag hardly reflects); at most 1e7, 70 times that impedance, beyond which the damper glues the bit to the rock",
        Range::new(0.0, 1e7),
        |v| v.config.bit.contact_damping
    ),
    real_param!(
        "specific_energy",
        164,
        "Pa",
        "Intrinsic specific energy eps of the rock (Detournay, Richard & Shepherd 2008 drilling law: depth of cut per revolution (WOB - wob_threshold) / (cutting_ratio eps D_bit/2)); 175 MPa = soft formation, 35.7 m/h at 100 kN and 150 rpm; hard formation 400 MPa; from 1 MPa (clay) to 2 GPa (three times the strongest rock's compressive strength)",
        Range::new(1e6, 2e9),
        |v| v.config.bit.specific_energy
    ),
    real_param!(
        "wob_threshold",
        165,
        "N",
        "WOB W* that saturates the contact of the cutters' wear flats; below it the bit does not cut (soft formation 40 kN, hard 60 kN); at most 1000 kN, above any bit's rated WOB (a 26-in bit takes about 450 kN)",
        Range::new(0.0, 1e6),
        |v| v.config.bit.wob_threshold
    ),
    real_param!(
        "cutting_ratio",
        166,
        "1",
        "Cutter force-inclination ratio zeta = tan(back rake + interface friction angle) of the drilling law (0.5-1 measured); 0.1-5 spans angles of 6-79 deg",
        Range::new(0.1, 5.0),
        |v| v.config.bit.cutting_ratio
    ),
    real_param!(
        "bit_friction",
        167,
        "1",
        "Bit-specific coefficient of sliding friction mu_b of the torque law TOB = mu_b WOB D_bit / 3 (Pessier & Fear, SPE 24584, 1992: roller cones about 0.2, PDC bits 0.5-1.5)",
        Range::new(0.0, 2.0),
        |v| v.config.bit.bit_friction
    ),
    real_param!(
        "motor_speed",
        168,
        "rad/s",
        "Speed of the downhole mud motor relative to the string, added to the string's speed at the bit (150 rpm: a positive-displacement motor at its drilling flow; 0 = no motor); at most 150 rad/s (1430 rpm), beyond turbodrills' 500-1000 rpm",
        Range::new(0.0, 150.0),
        |v| v.config.bit.motor_speed
    ),
    real_param!(
        "oscillator_force",
        169,
        "N",
        "Amplitude of an oscillating axial force at the bit (an agitator's pressure pulses on the pump-open area; no shock tool), pushing the string's bottom down by oscillator_force sin(2 pi oscillator_frequency t), on bottom only (0 = none); pulses of 2-5 MPa on 0.01-0.02 m2 give 20-100 kN; at most 1000 kN, as wob_threshold",
        Range::new(0.0, 1e6),
        |v| v.config.bit.oscillator_force
    ),
    real_param!(
        "oscillator_frequency",
        170,
        "Hz",
        "Frequency of the oscillating force at the bit (agitators 5-25 Hz at drilling flow; the paper's vibrating WOB 1-2 Hz); 0.01-100 Hz: above, the 9 m grid (highest axial mode about 180 Hz) no longer resolves it",
        Range::new(0.01, 100.0),
        |v| v.config.bit.oscillator_frequency
    ),
    real_param!(
        "segment_length",
        140,
        "m",
        "Largest segment length ds, at most a tenth of the well's smallest radius of curvature (a segment turns <= 0.1 rad: its chord is within 0.05 % of the arc) and of the string length (>= 10 segments: the fundamental axial period within 0.1 %)",
        Range::new(0.1, 100.0),
        |v| v.config.numerics.segment_length
    ),
    real_param!(
        "max_time_step",
        141,
        "s",
        "Largest internal time step, at most the CFL limit segment_length / wave speed; at least 1e-6 s (200 times finer than the paper's 2e-4 s), and a communication step needing more than 1e9 node updates (several seconds of computing) is refused, so no fmi2DoStep runs unbounded",
        Range::new(1e-6, 0.1),
        |v| v.config.numerics.max_time_step
    ),
];

const FRICTION_MODEL: Variable<i32> = enumeration_parameter!(
    "friction_model",
    200,
    FrictionModel,
    "Which model runs",
    |v| v.config.friction.model
);
const INITIAL_FRICTION: Variable<i32> = enumeration_parameter!(
    "initial_friction",
    201,
    InitialFriction,
    "Friction state of the string at rest at the start",
    |v| v.config.friction.initial
);
const TOP_DRIVE_MODEL: Variable<i32> = enumeration_parameter!(
    "top_drive_model",
    202,
    TopDriveModel,
    "How the top of the string turns",
    |v| v.config.rotation.top_drive_model
);
const BIT_MODEL: Variable<i32> = enumeration_parameter!(
    "bit_model",
    203,
    BitModel,
    "How the WOB arises: the wob input, or the bit on the hole bottom (contact, drilling and bit-torque laws; needs an elastic friction_model)",
    |v| v.config.bit.bit_model
);
const BREAKAWAY: Variable<i32> = enumeration_parameter!(
    "breakaway",
    204,
    Breakaway,
    "Friction of a node breaking free inside the Karnopp band",
    |v| v.config.friction.breakaway
);
const NORMAL_FORCE: Variable<i32> = enumeration_parameter!(
    "normal_force",
    205,
    NormalForce,
    "Normal force of the wall friction",
    |v| v.config.friction.normal_force
);

/// Integer variables: the enumerations (`unit` holds the enumeration type name), then
/// their Integer twins (`<name>_index`, the same value) for importers that ignore
/// Enumerations: OSP libcosim 0.0.x (docs/drilling.md).
pub static INTEGERS: &[Variable<i32>] = &[
    FRICTION_MODEL,
    INITIAL_FRICTION,
    TOP_DRIVE_MODEL,
    BIT_MODEL,
    BREAKAWAY,
    NORMAL_FORCE,
    FRICTION_MODEL.integer_twin(
        "friction_model_index",
        210,
        "friction_model as an Integer (1 static, 2 rigid, 3 elastic_constant, 4 elastic_karnopp), for importers without Enumerations (OSP libcosim); one value with friction_model",
    ),
    INITIAL_FRICTION.integer_twin(
        "initial_friction_index",
        211,
        "initial_friction as an Integer (1 none, 2 pick_up, 3 slack_off), for importers without Enumerations (OSP libcosim); one value with initial_friction",
    ),
    TOP_DRIVE_MODEL.integer_twin(
        "top_drive_model_index",
        212,
        "top_drive_model as an Integer (1 kinematic, 2 speed_controlled), for importers without Enumerations (OSP libcosim); one value with top_drive_model",
    ),
    BIT_MODEL.integer_twin(
        "bit_model_index",
        213,
        "bit_model as an Integer (1 prescribed, 2 on_bottom), for importers without Enumerations (OSP libcosim); one value with bit_model",
    ),
    BREAKAWAY.integer_twin(
        "breakaway_index",
        214,
        "breakaway as an Integer (1 karnopp, 2 static_in_band), for importers without Enumerations (OSP libcosim); one value with breakaway",
    ),
    NORMAL_FORCE.integer_twin(
        "normal_force_index",
        215,
        "normal_force as an Integer (1 soft_string, 2 weight_only), for importers without Enumerations (OSP libcosim); one value with normal_force",
    ),
    Variable {
        name: "stands_removed",
        vr: 1101,
        causality: Causality::Input,
        unit: "",
        description: "Stands of stand_length taken off the top of the string since the start (negative: added); may change only while in_slips; the string loses or gains the pipe at its top at the next step, its state carried over (docs/rig.md)",
        range: Some(Range::new(-crate::connection::MAX_STANDS, crate::connection::MAX_STANDS)),
        get: |v| v.stands_removed,
        set: Some(|v, x| {
            if x != v.stands_removed && !v.in_slips {
                return Err(format!(
                    "stands_removed = {x}: may change only while in_slips is true (a stand is broken out or made up in the slips); it stays {}",
                    v.stands_removed
                ));
            }
            v.stands_removed = x;
            Ok(())
        }),
        details: Details::NONE,
    },
];

/// Boolean variables.
pub static BOOLEANS: &[Variable<bool>] = &[
    Variable {
        name: "fluid_enabled",
        vr: 300,
        causality: Causality::Parameter,
        unit: "",
        description: "String in mud (buoyancy, pressures); false = in air",
        range: None,
        get: |v| v.config.fluid.enabled,
        set: Some(|v, x| {
            v.config.fluid.enabled = x;
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: "float_valve",
        vr: 1007,
        causality: Causality::Parameter,
        unit: "",
        description: "A float valve closes the string's lower end: the moving pipe sends all the mud it displaces up the annulus; false = open end, the displaced mud splits between bore and annulus with equal pressure drops while the pumps are off",
        range: None,
        get: |v| v.config.fluid.float_valve,
        set: Some(|v, x| {
            v.config.fluid.float_valve = x;
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: "helically_buckled",
        vr: 310,
        causality: Causality::Output,
        unit: "",
        description: "Whether any node is helically buckled: soft-string results are not trustworthy beyond helical buckling",
        range: None,
        get: |v| v.outputs.helically_buckled != 0,
        set: None,
        details: Details::NONE,
    },
    Variable {
        name: "on_bottom",
        vr: 311,
        causality: Causality::Output,
        unit: "",
        description: "Whether the bit is on bottom: pushes on the rock (on_bottom), or a prescribed WOB above 0; false while the bit hangs free (the tag is its change to true)",
        range: None,
        get: |v| v.outputs.on_bottom != 0,
        set: None,
        details: Details::NONE,
    },
    Variable {
        name: "in_slips",
        vr: 1100,
        causality: Causality::Input,
        unit: "",
        description: "The slips hold the string's top at rest where it is: hook_load is 0 and slips_load carries the string, the hook inputs are not followed; turning false, the hook takes the string's top where the hook is then (docs/rig.md)",
        range: None,
        get: |v| v.in_slips,
        set: Some(|v, x| {
            v.in_slips = x;
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: "use_hook_velocity",
        vr: 301,
        causality: Causality::Parameter,
        unit: "",
        description: "The master passes hook_velocity: over a step the hook moves from where it is to hook_displacement + hook_velocity x step (no lag, no jump); false = it moves to hook_displacement",
        range: None,
        get: |v| v.use_hook_velocity,
        set: Some(|v, x| {
            v.use_hook_velocity = x;
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: "automatic_time_step",
        vr: 302,
        causality: Causality::Parameter,
        unit: "",
        description: "The model chooses the internal time step in place of max_time_step: 0.9 x the CFL limit, and on bottom no more than the bit contact's stability limit (8x fewer steps than 2e-4 s in the paper's case; stable hook loads within 0.15 %, see docs/speed.md); false = max_time_step",
        range: None,
        get: |v| v.config.numerics.automatic_time_step,
        set: Some(|v, x| {
            v.config.numerics.automatic_time_step = x;
            Ok(())
        }),
        details: Details::NONE,
    },
];

fn optional_path(p: &Option<PathBuf>) -> String {
    p.as_ref()
        .map(|p| p.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// Longest file name accepted [bytes]: Linux's PATH_MAX; no file has a longer name.
const MAX_FILE_NAME_BYTES: usize = 4096;

fn to_path(name: &str, s: String) -> Result<Option<PathBuf>, String> {
    if s.len() > MAX_FILE_NAME_BYTES {
        let head: String = s.chars().take(40).collect();
        return Err(format!(
            "{name} = \"{head}...\" ({} bytes): longer than {MAX_FILE_NAME_BYTES} bytes (PATH_MAX), no file has such a name",
            s.len()
        ));
    }
    Ok((!s.is_empty()).then(|| PathBuf::from(s)))
}

/// String variables.
pub static STRINGS: &[Variable<String>] = &[
    Variable {
        name: "survey_file",
        vr: 400,
        causality: Causality::Parameter,
        unit: "",
        description: "Survey: CSV (md, inclination, azimuth in m, deg, deg) or WITSML 1.4.1/2.0 trajectory XML (values in their uom); empty = the built-in profile; relative names resolve in resources/",
        range: None,
        get: |v| optional_path(&v.config.well.survey_file),
        set: Some(|v, x| {
            v.config.well.survey_file = to_path("survey_file", x)?;
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: "string_file",
        vr: 401,
        causality: Causality::Parameter,
        unit: "",
        description: "String-table CSV (sections bit first, SI units); empty = one section of the pipe_* parameters",
        range: None,
        get: |v| optional_path(&v.config.string.string_file),
        set: Some(|v, x| {
            v.config.string.string_file = to_path("string_file", x)?;
            Ok(())
        }),
        details: Details::NONE,
    },
    Variable {
        name: FRICTION_STATES,
        vr: 410,
        causality: Causality::Output,
        unit: "",
        description: "Friction state of every node from the hook to the bit: S stick (elastic_constant: at rest within karnopp_velocity), U sliding up, D sliding down, R sliding while turning, F free: no wall contact (N = 0), so no friction acts (nodes are equally spaced within each pipe section)",
        range: None,
        get: |v| v.friction_states.clone(),
        set: None,
        details: Details::NONE,
    },
];

/// The one-section `pipe_*` parameters: they stand for fields of the string's sections,
/// which [`crate::drillstring::Section`]'s own check covers with the same bounds ([`crate::limits`]).
const SECTION_VARIABLES: [&str; 5] = [
    "pipe_od",
    "pipe_id",
    "pipe_linear_mass",
    "young_modulus",
    "poisson_ratio",
];

/// Checks every parameter (and ranged input) of `config` against the range of its FMU variable, with the
/// words the FMU's setters use (scenario files and library users go through this), except
/// the `pipe_*` ones: the sections they stand for check themselves when the string is
/// built. Returns the warnings of suspicious values.
pub fn check_parameters(config: &ModelConfig) -> Result<Vec<String>, Error> {
    let values = Values {
        config: config.clone(),
        ..Values::default()
    };
    let mut warnings = Vec::new();
    for v in REALS
        .iter()
        .filter(|v| v.causality == Causality::Parameter && !SECTION_VARIABLES.contains(&v.name))
    {
        let range = v.range.as_ref().expect("every Real parameter has a range");
        let warning = range
            .check(v.name, &(v.get)(&values), v.unit)
            .map_err(|message| Error::OutOfRange {
                name: v.name.to_string(),
                message,
            })?;
        warnings.extend(warning);
    }
    Ok(warnings)
}
