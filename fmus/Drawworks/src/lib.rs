//! The Drawworks as an FMU: the glue from the drawworks model's declaration
//! ([`drawworks::variables`]) to the FMI crate: [`model_description`] (identifier, units,
//! dependencies, documentation) and [`instance`], which drives a [`drawworks::Drawworks`]
//! as an [`fmi2::Model`]. The FMI 2.0 machinery is the `fmi2` crate; `export/` exports it.

pub mod instance;
pub mod model_description;
