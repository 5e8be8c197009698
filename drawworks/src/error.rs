//! Errors of the drawworks model: each says what was wrong and what is allowed.

use model_kit::Bounded;

/// Everything the drawworks refuses.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// A parameter is outside its allowed range.
    #[error("invalid drawworks parameter `{name}` = {value}: {allowed}")]
    InvalidParameter {
        /// Parameter name, as in the configuration (`DrawworksConfig`) and the FMU.
        name: &'static str,
        /// The refused value, formatted.
        value: String,
        /// What would have been accepted.
        allowed: String,
    },
    /// A parameter or input is outside the valid range of its FMU variable (the message says
    /// which, the value and the range, in the words of [`model_kit::Range`]).
    #[error("{message}")]
    OutOfRange {
        /// Variable name, as in the FMU.
        name: &'static str,
        /// The complete message.
        message: String,
    },
    /// A step input is not usable.
    #[error("invalid drawworks input `{name}` = {}: {allowed}", .value.show())]
    InvalidInput {
        /// Input name.
        name: &'static str,
        /// The refused value.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
    /// The brake cannot hold the load it is asked to start with.
    #[error(
        "the brake cannot hold the initial load: it needs {} N·m at the drum, brake_holding_torque is {} N·m", .needed.show(), .available.show()
    )]
    BrakeCannotHold {
        /// Drum torque of the load at rest [N·m].
        needed: f64,
        /// Holding torque of the brake [N·m].
        available: f64,
    },
    /// A restored state does not fit the model.
    #[error("invalid drawworks state: {0}")]
    InvalidState(String),
}

/// Result alias of the drawworks crate.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Shorthand for [`Error::InvalidParameter`].
    /// The value is shown as [`model_kit::Bounded::show`] does (`1e300`, not 300 digits).
    pub fn param(name: &'static str, value: impl Bounded, allowed: &str) -> Self {
        Error::InvalidParameter {
            name,
            value: value.show(),
            allowed: allowed.to_string(),
        }
    }
}
