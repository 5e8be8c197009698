//! Error types of the library: every refusal says what was wrong, where, and what is allowed.

use std::path::PathBuf;

use model_kit::Bounded;

/// Everything that can go wrong when building or running a simulation.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A parameter is outside its allowed range.
    #[error("invalid parameter `{name}` = {value}: {allowed}")]
    InvalidParameter {
        /// Parameter name as the user spells it (scenario field or FMU variable).
        name: String,
        /// The refused value, formatted.
        value: String,
        /// What would have been accepted.
        allowed: String,
    },
    /// A value is outside the valid range of its variable or field (the message says
    /// which, the value and the range, in the words of [`model_kit::Range`]).
    #[error("{message}")]
    OutOfRange {
        /// Name of the variable or field (its last component: what a file spells).
        name: String,
        /// The complete message.
        message: String,
    },
    /// One call would need more internal steps than a call may take.
    #[error(
        "a step of {} s needs {} internal steps of {dt:e} s on {nodes} nodes ({updates:e} node updates), more than the {bound:e} one call may take (several seconds of computing); use steps of at most {largest:e} s", .step.show(), .substeps.show()
    )]
    TooMuchWork {
        /// Requested step [s].
        step: f64,
        /// Internal steps it needs.
        substeps: f64,
        /// Internal time step [s].
        dt: f64,
        /// Nodes of the mesh.
        nodes: usize,
        /// substeps × nodes.
        updates: f64,
        /// The bound on node updates per call.
        bound: f64,
        /// The largest step within the bound [s].
        largest: f64,
    },
    /// The internal time step would violate the explicit scheme's stability limit.
    #[error(
        "max_time_step = {requested:e} s exceeds the CFL stability limit {limit:e} s (= segment length / wave speed); use at most {limit:e} s"
    )]
    TimeStepAboveCfl {
        /// Requested time step [s].
        requested: f64,
        /// Stability limit min(Δs/c) [s].
        limit: f64,
    },
    /// A data file (survey, string table, scenario) could not be read or parsed.
    #[error("{}{}: {message}", path.display(), line.map(|l| format!(":{l}")).unwrap_or_default())]
    File {
        /// The file concerned.
        path: PathBuf,
        /// 1-based line, where known.
        line: Option<u64>,
        /// What was wrong, naming the field.
        message: String,
    },
    /// A step input (hook displacement, WOB, step size) is not usable.
    #[error("invalid input `{name}` = {}: {allowed}", .value.show())]
    InvalidInput {
        /// Input name.
        name: &'static str,
        /// The refused value.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
    /// Another model of a rig (the drawworks) refused an input or a state.
    #[error("{model}: {message}")]
    Coupled {
        /// Which model.
        model: &'static str,
        /// Its message.
        message: String,
    },
    /// The hook would move faster than any drawworks within one step.
    #[error(
        "the hook moves {} m in a step of {} s ({} m/s), beyond the {bound} m/s of hook_velocity's range: a master's sliver of a step after a whole step's move, or a jump of hook_displacement; give the move a longer step",
        .distance.show(), .step.show(), .speed.show()
    )]
    HookTooFast {
        /// The hook's move over the step [m].
        distance: f64,
        /// The step [s].
        step: f64,
        /// The fastest hook speed over the step [m/s].
        speed: f64,
        /// The fastest hook speed allowed, hook_velocity's bound [m/s].
        bound: f64,
    },
    /// The solution left the bounds of any string that has not parted (the solver's
    /// check of its state).
    #[error("the solution left its bounds at t = {time} s: {message}")]
    OutOfBounds {
        /// Simulation time [s].
        time: f64,
        /// Which value, where.
        message: String,
    },
    /// An input's rate over the step takes it beyond its range.
    #[error(
        "`{name}` reaches {} at the end of the step of {} s (its derivative over the step), beyond ±{}",
        .value.show(), .step.show(), .bound.show()
    )]
    InputLeavesRange {
        /// Input name.
        name: &'static str,
        /// Its value at the step's end.
        value: f64,
        /// The step [s].
        step: f64,
        /// The range's bound (either way).
        bound: f64,
    },
    /// The solution became non-finite (should not happen inside the stability limit).
    #[error("the solution became non-finite at t = {time} s (node {node})")]
    NonFinite {
        /// Simulation time [s].
        time: f64,
        /// Node index (0 = hook).
        node: usize,
    },
}

/// Result alias of the library.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Shorthand for [`Error::InvalidParameter`]; the value is shown as
    /// [`model_kit::Bounded::show`] does (`1e300`, not 300 digits).
    pub fn param(name: &str, value: impl Bounded, allowed: &str) -> Self {
        Error::InvalidParameter {
            name: name.to_string(),
            value: value.show(),
            allowed: allowed.to_string(),
        }
    }

    /// Shorthand for [`Error::File`].
    pub fn file(path: impl Into<PathBuf>, line: Option<u64>, message: impl Into<String>) -> Self {
        Error::File {
            path: path.into(),
            line,
            message: message.into(),
        }
    }
}

/// Checks that `value` is finite and strictly positive.
pub fn require_positive(name: &str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Error::param(name, value, "must be a finite number > 0"))
    }
}

/// Checks that `value` is finite and >= 0.
pub fn require_non_negative(name: &str, value: f64) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(Error::param(name, value, "must be a finite number >= 0"))
    }
}

/// Checks that `value` is within `[min, max]` (NaN never is), in the words of the FMU's
/// range checks ([`model_kit::Range`]); `unit` as written in messages.
pub fn require_within(name: &str, value: f64, (min, max): (f64, f64), unit: &str) -> Result<()> {
    model_kit::Range::new(min, max)
        .check(name, &value, unit)
        .map(|_| ())
        .map_err(|message| Error::OutOfRange {
            name: name.to_string(),
            message,
        })
}

/// A number as people write it in messages, to four significant digits: plain when
/// moderate, `2.07e11` when not.
pub fn number(x: f64) -> String {
    let rounded: f64 = format!("{x:.3e}").parse().unwrap_or(x);
    if rounded == 0.0 || (1e-3..1e6).contains(&rounded.abs()) {
        format!("{rounded}")
    } else {
        format!("{rounded:e}")
    }
}
