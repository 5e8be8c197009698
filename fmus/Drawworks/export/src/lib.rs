//! `binaries/linux64/Drawworks.so`: the FMI 2.0 Co-Simulation functions of the Drawworks
//! model (`drawworks_fmu`), a crate of its own for the reason `DynamicTorqueDrag`'s is.

fmi2::export_fmi2!(drawworks_fmu::instance::Instance);
