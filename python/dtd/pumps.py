"""Pumps switched on and off during a trip (issue 15), through the built FMU with its
`pump_rate` input: the scenario scenarios/trip_out_pumps.toml, and the same trip with the
pumps off for reference. Writes docs/figures/pumps_trip_out.png and .csv."""

import tomllib

import numpy as np

from .figures import FIGURES, save  # noqa: E402 (first: matplotlib without a display)
import matplotlib.pyplot as plt  # noqa: E402
from . import ROOT, scenario  # noqa: E402
from .fmu import Description  # noqa: E402
from .hook_profiles import trapezoidal  # noqa: E402
from .paper_cases import Cases  # noqa: E402

SCENARIO = ROOT / "scenarios" / "trip_out_pumps.toml"


def load(path=SCENARIO):
    """FMU parameters (named as the model description names them), hook(t), pump(t),
    duration and name of the scenario (trapezoidal hook)."""
    s = tomllib.loads(path.read_text())
    parameters = scenario.load(path, Description().has).parameters
    hook = s["hook"]
    assert hook["profile"] == "trapezoidal"
    args = (hook["distance"], hook["start"], hook["duration"], hook["ramp_time"])
    pump = s["pump"]
    return (
        parameters,
        lambda t: trapezoidal(t, *args)[0],
        lambda t: np.interp(t, pump["time"], pump["rate"]),
        s["duration"],
        s["name"],
    )


def main():
    """Runs the trip with the pumps as scheduled and off; writes the figure and the CSV."""
    parameters, hook, pump, duration, name = load()
    fmu = Cases()
    try:
        on = fmu.run(parameters, hook, lambda t: 0 * t, duration, pump=pump)
        off = fmu.run(parameters, hook, lambda t: 0 * t, duration)
    finally:
        fmu.close()
    t = on.time
    FIGURES.mkdir(parents=True, exist_ok=True)
    np.savetxt(
        FIGURES / "pumps_trip_out.csv",
        np.column_stack(
            [t, on.hook_displacement, pump(t), on["hook_load"], off["hook_load"], on["standpipe_pressure"], on["bottom_hole_pressure"]]
        ),
        delimiter=",",
        header="time,hook_displacement,pump_rate,hook_load,hook_load_pumps_off,standpipe_pressure,bottom_hole_pressure",
        comments="",
    )
    fig, (a, b, c) = plt.subplots(3, 1, figsize=(10, 10), sharex=True, height_ratios=[2, 1, 1])
    a.plot(t, on["hook_load"] / 1e3, label="pumps as below")
    a.plot(t, off["hook_load"] / 1e3, "--", label="pumps off")
    a.set_ylabel("hook load [kN]")
    a.set_title(f"{name}: the paper's well, Karnopp, 15 m trip out at 0.54 m/s")
    b.plot(t, on["standpipe_pressure"] / 1e5, label="standpipe pressure")
    b.plot(t, (on["bottom_hole_pressure"] - off["bottom_hole_pressure"]) / 1e5, label="bottom-hole pressure − static")
    b.set_ylabel("pressure [bar]")
    c.plot(t, pump(t) * 1e3, label="pump rate")
    c.plot(t, -hook(t), label="hook travelled up [m]")
    c.set_ylabel("L/s, m")
    c.set_xlabel("time [s]")
    for ax in (a, b, c):
        ax.grid(True)
        ax.legend()
    save(fig, "pumps_trip_out.png")
    print(f"wrote {FIGURES / 'pumps_trip_out.png'} and .csv")


if __name__ == "__main__":
    main()
