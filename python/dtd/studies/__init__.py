"""Torque-and-drag studies with the DynamicTorqueDrag FMU on Dask: broomstick charts,
friction calibration and trip envelopes (`dtd-studies --help`)."""
