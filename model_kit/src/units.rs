//! Physical constants and unit conversions, once for every model of the workspace (SI
//! inside, SPEC §1): the string and the drawworks weigh with the same g.

/// Gravitational acceleration [m/s²].
pub const GRAVITY_M_S2: f64 = 9.81;

/// One inch [m].
pub const INCH_M: f64 = 0.0254;

/// Pascals per psi.
pub const PA_PER_PSI: f64 = 6894.757;

/// One revolution per minute [rad/s].
pub const RAD_S_PER_RPM: f64 = std::f64::consts::PI / 30.0;
