//! DynamicTorqueDrag as an FMU: the glue from the string model's declaration
//! ([`dynamic_torque_drag::variables`]) to the FMI crate. [`model_description`] says what
//! the model description adds to the declared variables (identifier, units and types,
//! dependencies, documentation); [`instance`] drives a [`dynamic_torque_drag::Simulation`]
//! as an [`fmi2::Model`]. The FMI 2.0 machinery itself (entry points, state machine,
//! logging, state serialization) is the `fmi2` crate; `export/` exports it.

pub mod instance;
pub mod model_description;
