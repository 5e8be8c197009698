//! DynamicTorqueDrag: the dynamic soft-string torque-and-drag model of the paper
//! "Dynamic Torque and Drag Model" (see `SPEC.md`), as a library.
//!
//! Build a [`ModelConfig`] (the paper's case by default), turn it into a [`Simulation`]
//! with [`ModelConfig::build`], then [`Simulation::advance`] it step by step with the hook
//! displacement and WOB as inputs and read [`Simulation::outputs`]. Its interface (every
//! parameter, input and output) is declared once in [`variables`]; the FMU
//! (`fmus/DynamicTorqueDrag`), the rig and the command-line tool `dtd` are thin layers over
//! exactly this, and this crate knows nothing of FMI.

pub mod bit;
mod build;
pub mod config;
pub mod connection;
pub mod drillstring;
pub mod error;
pub mod fluid;
pub mod friction;
pub mod integrity;
pub mod kernel;
pub mod limits;
pub mod mesh;
pub mod models;
pub mod profile_arrays;
mod profiles;
pub mod rheology;
pub mod rotation;
pub mod scenario;
pub mod solver;
pub mod station;
pub mod surge;
pub mod survey;
pub mod variables;
pub mod well;

pub use config::{ModelConfig, Numerics, StringConfig};
pub use error::{Error, Result};
pub use friction::{FrictionModel, InitialFriction};
pub use solver::{Outputs, Profile, Simulation, State, StepInput};
