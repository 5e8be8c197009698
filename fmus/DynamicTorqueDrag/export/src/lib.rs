//! `binaries/linux64/DynamicTorqueDrag.so`: the FMI 2.0 Co-Simulation functions of the
//! DynamicTorqueDrag model (`dynamic_torque_drag_fmu`). A crate of its own, since two
//! libraries that each export `fmi2DoStep` cannot be linked into one program (`fmu_build`
//! and the tests link the glue of both FMUs).

fmi2::export_fmi2!(dynamic_torque_drag_fmu::instance::Instance);
