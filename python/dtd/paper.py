"""Reproduces the paper through the built FMU (fmpy): the figures of Figs. 5-19 into
docs/figures/, the friction calibration, the delta / mu_s/mu_d / dt sensitivity, the
convergence table, calibrated scenario files, and the report docs/validation.md.

Usage: python -m dtd.paper [--quick]   (--quick: fewer sensitivity points, for a fast look)"""

import argparse
import math
import json
import time as clock

import numpy as np

from .figures import FIGURES, save  # noqa: E402 (first: matplotlib without a display)
import matplotlib.pyplot as plt  # noqa: E402
from . import ROOT  # noqa: E402
from .hook_profiles import parabolic, trapezoidal  # noqa: E402
from .paper_cases import HOOK_STOPS, RAMP, STOP, TRIP, Cases, drilling, oscillation, stable, trip  # noqa: E402
from .report import write_report  # noqa: E402

DOCS = ROOT / "docs"
PAPER = {"wob100": 212e3, "wob50": 280e3, "wob100_50sin": 306e3, "wob100_25sin": 244e3}
DRILLING = {
    "wob100": (100e3, 0.0, 1.0, "WOB 100 kN"),
    "wob50": (50e3, 0.0, 1.0, "WOB 50 kN"),
    "wob100_50sin": (100e3, 50e3, 1.0, "WOB 100 + 50 sin(2πt) kN"),
    "wob100_50sin_2hz": (100e3, 50e3, 2.0, "WOB 100 + 50 sin(4πt) kN"),
    "wob100_25sin": (100e3, 25e3, 1.0, "WOB 100 + 25 sin(2πt) kN"),
}
RUNTIMES = {}


def kn(x):
    """Newtons to kilonewtons, elementwise."""
    return np.asarray(x) / 1e3


def timed(fmu, label, case, stop=STOP):
    """Runs `case` through the FMU to `stop`, recording its wall time under `label`."""
    result = fmu.run(*case, stop)
    RUNTIMES[label] = result.wall_time
    return result


def hook_load_axes(ax, title):
    """Labels, titles, grids and adds the legend of a hook-load-versus-time axes."""
    ax.set_xlabel("time [s]")
    ax.set_ylabel("hook load [kN]")
    ax.set_title(title)
    ax.grid(True)
    ax.legend()


# ---------------------------------------------------------------- figures 5-14: trips


def figure5():
    """Fig. 5: the trapezoidal and parabolic hook modes' displacement, velocity and acceleration."""
    t = np.linspace(0, STOP, 6001)
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    for mode in ["trapezoidal", "parabolic"]:
        if mode == "trapezoidal":
            u, v, a = trapezoidal(t, -TRIP["distance"], TRIP["start"], TRIP["duration"], RAMP)
        else:
            u, v, a = parabolic(t, -TRIP["distance"], TRIP["start"], TRIP["duration"])
        for ax, y in zip(axes, [u, v, a]):
            ax.plot(t, y, label=mode)
    for ax, label in zip(axes, ["displacement [m, + down]", "velocity [m/s]", "acceleration [m/s²]"]):
        ax.set_ylabel(label)
        ax.grid(True)
        ax.legend()
    axes[0].set_title("Fig. 5: hook control modes (trip out 10 m in 20 s)")
    axes[-1].set_xlabel("time [s]")
    save(fig, "fig05_hook_modes.png")


def trip_figures(fmu, direction, numbers):
    """The trip figures (Figs. 6-14) of `direction` "out" or "in": every friction model and hook
    mode, with and without fluid; their numbers into `numbers`."""
    d = "out" if direction == "out" else "in"
    first = 6 if d == "out" else 11
    word = "Tripping out" if d == "out" else "Tripping in"
    runs = {}
    for model in ["rigid", "elastic_constant", "elastic_karnopp"]:
        for mode in ["trapezoidal", "parabolic"]:
            for fluid in [False, True]:
                label = f"trip {d}, {model}, {mode}, {'fluid' if fluid else 'no fluid'}"
                runs[(model, mode, fluid)] = timed(fmu, label, trip(model, mode, d, fluid))

    fig, ax = plt.subplots(figsize=(9, 5))
    for model, name in [("rigid", "rigid (Miska)"), ("elastic_constant", "elastic, constant friction")]:
        r = runs[(model, "trapezoidal", False)]
        ax.plot(r.time, kn(r["hook_load"]), label=name)
    hook_load_axes(ax, f"Fig. {first}: {word}, previous models (trapezoidal, no fluid)")
    save(fig, f"fig{first:02d}_trip_{d}_rigid_vs_constant.png")

    fig, ax = plt.subplots(figsize=(9, 5))
    for mode in ["trapezoidal", "parabolic"]:
        r = runs[("elastic_karnopp", mode, False)]
        ax.plot(r.time, kn(r["hook_load"]), label=f"elastic Karnopp, {mode}")
    hook_load_axes(ax, f"Fig. {first + 1}: {word}, new model (no fluid)")
    save(fig, f"fig{first + 1:02d}_trip_{d}_karnopp.png")

    r = runs[("elastic_karnopp", "trapezoidal", False)]
    states = r.friction_states
    md = np.linspace(0.0, 2700.0, len(states))
    code = np.array([{"S": 0, "U": -1, "D": 1, "R": 2, "F": 3}[c] for c in states])
    fig, ax = plt.subplots(figsize=(9, 4))
    for value, colour, name in [(0, "red", "stick"), (-1, "blue", "slide up"), (1, "green", "slide down"), (2, "magenta", "turning"), (3, "black", "free (no wall contact)")]:
        mask = code == value
        ax.scatter(md[mask], code[mask], s=8, color=colour, label=name)
    ax.axvspan(0, 1000, color="grey", alpha=0.15, label="vertical: no wall contact")
    ax.set_yticks([-1, 0, 1, 2, 3], ["slide up", "stick", "slide down", "turning", "free"])
    ax.set_xlabel("measured depth [m]")
    ax.set_ylabel("friction state")
    ax.set_title(f"Fig. {8 if d == 'out' else '12b'}: friction state at t = 60 s after tripping {d} (trapezoidal, no fluid)")
    ax.legend(loc="lower right")
    ax.grid(True)
    save(fig, f"fig{'08' if d == 'out' else '12b'}_friction_states_trip_{d}.png")

    fluid_first = 9 if d == "out" else 13
    for k, mode in enumerate(["trapezoidal", "parabolic"]):
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
        for fluid in [False, True]:
            r = runs[("elastic_karnopp", mode, fluid)]
            name, style = ("with fluid", "--") if fluid else ("no fluid", "-")
            a1.plot(r.time, kn(r["hook_load"]), style, label=name)
            a2.plot(r.time, r["string_stretch"] * 1e3, style, label=name)
        hook_load_axes(a1, f"Fig. {fluid_first + k}: {word}, new model, {mode}, with and without fluid")
        a2.set_ylabel("string stretch change [mm]")
        a2.set_xlabel("time [s]")
        a2.grid(True)
        a2.legend()
        save(fig, f"fig{fluid_first + k:02d}_trip_{d}_{mode}_fluid.png")

    for key, r in runs.items():
        model, mode, fluid = key
        during = (r.time > TRIP["start"] + RAMP) & (r.time < HOOK_STOPS - RAMP)
        numbers[f"trip_{d}|{model}|{mode}|{fluid}"] = dict(
            initial=float(r["hook_load"][0]),
            peak=float(r["hook_load"].max()),
            minimum=float(r["hook_load"].min()),
            final=stable(r, 5.0),
            after_stop_std=oscillation(r),
            bit_velocity_after_stop_std=oscillation(r, "bit_velocity"),
            during_std=float(np.std(r["hook_load"][during])),
            stretch_during_std=float(np.std(r["string_stretch"][during])),
            states=r.friction_states,
        )


# ---------------------------------------------------------------- calibration


def bisect(f, lo, hi, target, tol=1e-6, iterations=60):
    """x in [lo, hi] with f(x) = target, f monotonic."""
    f_lo = f(lo) - target
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        f_mid = f(mid) - target
        if (f_mid < 0) == (f_lo < 0):
            lo, f_lo = mid, f_mid
        else:
            hi = mid
        if hi - lo < tol * max(1.0, abs(mid)):
            break
    return 0.5 * (lo + hi)


def static_sliding(fmu, wob, mu, fluid=True, **extra):
    """Static soft-string sliding (slack-off) hook load with bit force -WOB [N]."""
    parameters = dict(friction_model="static", initial_friction="slack_off", fluid_enabled=fluid,
                      mu_dynamic=mu, mu_static=1.25 * mu, **extra)
    return fmu.initial_hook_load(parameters, wob)


def calibrate(fmu):
    """Friction calibrations A, B1 and B2 against the paper's drilling hook loads (static soft string)."""
    cal = {"frictionless_wob100": static_sliding(fmu, 100e3, 0.0), "frictionless_wob50": static_sliding(fmu, 50e3, 0.0)}
    # A: one friction factor, the stated string, in mud (and in air, for comparison).
    for fluid in [True, False]:
        mu = bisect(lambda m: -static_sliding(fmu, 100e3, m, fluid), 0.0, 0.5, -PAPER["wob100"])
        cal["A_mud" if fluid else "A_air"] = dict(
            mu=mu, wob100=static_sliding(fmu, 100e3, mu, fluid), wob50=static_sliding(fmu, 50e3, mu, fluid)
        )
    # B1: the WOB 100 -> 50 kN difference (68 kN) fixes mu; the rest is a constant offset
    # in the measured hook load (travelling block and top drive hang on the hook line).
    target = PAPER["wob50"] - PAPER["wob100"]
    mu = bisect(lambda m: static_sliding(fmu, 50e3, m) - static_sliding(fmu, 100e3, m), 0.0, 0.5, target)
    offset = PAPER["wob100"] - static_sliding(fmu, 100e3, mu)
    cal["B1"] = dict(mu=mu, offset=offset, wob100=static_sliding(fmu, 100e3, mu) + offset,
                     wob50=static_sliding(fmu, 50e3, mu) + offset)
    # B2: both numbers with no offset: mu and an effective linear mass of the pipe.
    def mass_for(m):
        return bisect(lambda lm: static_sliding(fmu, 100e3, m, pipe_linear_mass=lm), 20.0, 80.0, PAPER["wob100"], tol=1e-7)

    def difference(m):
        lm = mass_for(m)
        return static_sliding(fmu, 50e3, m, pipe_linear_mass=lm) - static_sliding(fmu, 100e3, m, pipe_linear_mass=lm)

    mu2 = bisect(difference, 0.05, 0.4, target, tol=1e-5)
    mass = mass_for(mu2)
    cal["B2"] = dict(mu=mu2, linear_mass=mass, wob100=static_sliding(fmu, 100e3, mu2, pipe_linear_mass=mass),
                     wob50=static_sliding(fmu, 50e3, mu2, pipe_linear_mass=mass))
    return cal


def buoyancy(fmu, cal):
    """SPEC §9 (issue 11): the displaced volume is the mass over the steel density, tool
    joints included. The earlier convention, Eq. 3 with the pipe body's area A_s, is the
    same model with steel_density = m / A_s; rerun the buoyancy-sensitive numbers with it."""
    area = math.pi / 4 * (0.127**2 - (4.276 * 0.0254) ** 2)
    body = dict(steel_density=29.05 / area)
    target = PAPER["wob50"] - PAPER["wob100"]
    mu_a = bisect(lambda m: -static_sliding(fmu, 100e3, m, **body), 0.0, 0.5, -PAPER["wob100"])
    mu_b1 = bisect(lambda m: static_sliding(fmu, 50e3, m, **body) - static_sliding(fmu, 100e3, m, **body),
                   0.0, 0.5, target)
    return dict(
        body_area_steel_density=body["steel_density"],
        linear_weight=dict(displaced=29.05 * (1 - 1100 / 7850), body_area=29.05 - 1100 * area),
        hanging=dict(displaced=static_sliding(fmu, 0.0, 0.0), body_area=static_sliding(fmu, 0.0, 0.0, **body)),
        mu_A=dict(displaced=cal["A_mud"]["mu"], body_area=mu_a),
        mu_B1=dict(displaced=cal["B1"]["mu"], body_area=mu_b1),
        offset_B1=dict(displaced=cal["B1"]["offset"],
                       body_area=PAPER["wob100"] - static_sliding(fmu, 100e3, mu_b1, **body)),
    )


def drilling_runs(fmu, cal, numbers):
    """Figs. 15-19: the drilling cases with each calibration; their stable hook loads into `numbers`."""
    sets = {
        "A": dict(mu_dynamic=cal["A_mud"]["mu"]),
        "B1": dict(mu_dynamic=cal["B1"]["mu"]),
        "B2": dict(mu_dynamic=cal["B2"]["mu"], pipe_linear_mass=cal["B2"]["linear_mass"]),
    }
    offsets = {"A": 0.0, "B1": cal["B1"]["offset"], "B2": 0.0}
    out = {}
    for name, params in sets.items():
        for case, (mean, amp, freq, _) in DRILLING.items():
            r = timed(fmu, f"drilling {case}, calibration {name}", drilling(mean, amp, freq, **params))
            late = r.time >= STOP - 20.0
            out[(name, case)] = r
            numbers[f"drill|{name}|{case}"] = dict(
                stable=stable(r) + offsets[name],
                peak_to_peak=float(np.ptp(r["hook_load"][late])),
                stick=float(np.mean(r["stick_fraction"][late])),
            )
    for name, params in sets.items():
        for case in ["wob100", "wob50"]:
            mean = DRILLING[case][0]
            extra = {k: v for k, v in params.items() if k != "mu_dynamic"}
            numbers[f"static|{name}|{case}"] = static_sliding(fmu, mean, params["mu_dynamic"], **extra) + offsets[name]
    for k, (case, (_, _, _, title)) in enumerate(DRILLING.items()):
        fig, ax = plt.subplots(figsize=(9, 5))
        for name, style in [("B1", "-"), ("B2", "-"), ("A", "-")]:
            r = out[(name, case)]
            extra = f" + {kn(offsets[name]):.0f} kN offset" if offsets[name] else ""
            ax.plot(r.time, kn(r["hook_load"] + offsets[name]), style, lw=0.8, label=f"calibration {name}{extra}")
        if case in PAPER:
            ax.axhline(kn(PAPER[case]), color="k", ls="--", label=f"paper: about {kn(PAPER[case]):.0f} kN")
        lo, hi = ax.get_ylim()
        if hi - lo < 80.0:  # keep a sense of scale: ±2 kN of wave noise is not a swing
            middle = 0.5 * (lo + hi)
            ax.set_ylim(middle - 40.0, middle + 40.0)
        hook_load_axes(ax, f"Fig. {15 + k}: sliding drilling, ROP 36 m/h, {title}")
        save(fig, f"fig{15 + k:02d}_drilling_{case}.png")
    return sets, offsets


# ---------------------------------------------------------------- sensitivity, convergence


def sensitivity(fmu, mu, quick):
    """Stable drilling hook load versus the Karnopp band δ, μs/μd and the time step (Fig. 20)."""
    deltas = [1e-5, 1e-4, 1e-3, 1e-2, 5e-2] if quick else [1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 2e-2, 5e-2]
    table = {}
    for case in ["wob100_50sin", "wob100_25sin"]:
        mean, amp, freq, _ = DRILLING[case]
        for ratio in [1.0, 1.25, 1.5]:
            for delta in deltas:
                r = fmu.run(*drilling(mean, amp, freq, mu_dynamic=mu, mu_ratio=ratio, karnopp_velocity=delta), STOP)
                table[f"{case}|{ratio}|{delta}"] = stable(r)
        for dt in [2e-4, 1e-4]:
            r = fmu.run(*drilling(mean, amp, freq, mu_dynamic=mu, max_time_step=dt), STOP)
            table[f"{case}|dt|{dt}"] = stable(r)
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    for ax, case in zip(axes, ["wob100_50sin", "wob100_25sin"]):
        for ratio in [1.0, 1.25, 1.5]:
            ax.semilogx(deltas, [kn(table[f"{case}|{ratio}|{d}"]) for d in deltas], "o-", label=f"μs/μd = {ratio}")
        ax.axvline(36 / 3600, color="grey", ls=":", label="ROP 36 m/h = 0.01 m/s")
        ax.set_xlabel("Karnopp velocity band δ [m/s]")
        ax.set_title(DRILLING[case][3])
        ax.grid(True, which="both")
        ax.legend()
    axes[0].set_ylabel(f"stable hook load [kN] (μd = {mu:.3f}, no offset)")
    save(fig, "fig20_sensitivity_delta_ratio.png")
    return deltas, table


def convergence(fmu, mu):
    """Trip-out and drilling results on three meshes and two time steps."""
    rows = []
    for ds in [9.0, 4.5, 2.25]:
        for dt in [2e-4, 1e-4]:
            grid = dict(segment_length=ds, max_time_step=dt)
            r = fmu.run(*trip("elastic_karnopp", "trapezoidal", "out", False, **grid), STOP)
            d = fmu.run(*drilling(100e3, mu_dynamic=mu, **grid), STOP)
            o = fmu.run(*drilling(100e3, 50e3, 1.0, mu_dynamic=mu, **grid), STOP)
            rows.append(dict(ds=ds, dt=dt, peak=float(r["hook_load"].max()), final=stable(r, 5.0),
                             drill=stable(d), drill_osc=stable(o), wall=r.wall_time))
    return rows


# ---------------------------------------------------------------- calibrated scenarios, report


def write_scenarios(cal):
    """Writes scenarios/calibrated/: each drilling case with each calibration."""
    folder = ROOT / "scenarios" / "calibrated"
    folder.mkdir(parents=True, exist_ok=True)
    for name in ["A", "B1", "B2"]:
        c = cal["A_mud"] if name == "A" else cal[name]
        for case, (mean, amp, freq, title) in DRILLING.items():
            mass = f"\n[[model.string.sections]]\nname = \"5 in drill pipe, effective mass\"\nod = 0.127\nid = 0.1086104\nlinear_mass = {c['linear_mass']:.4f}\nyoung_modulus = 2.07e11\npoisson_ratio = 0.3\n" if name == "B2" else ""
            note = f"# Add {c['offset'] / 1e3:.1f} kN (calibrated constant offset) to the hook load to compare with the paper.\n" if name == "B1" else ""
            text = (
                f"# Sliding drilling, {title}, friction calibrated by docs/validation.md ({name}).\n"
                f"# Generated by scripts/paper.sh; copy before editing.\n{note}"
                f"name = \"Sliding drilling, {title}, calibration {name}\"\nduration = 60.0\noutput_step = 0.01\n\n"
                f"[model.friction]\nfriction_model = \"elastic_karnopp\"\nmu_static = {1.25 * c['mu']:.6f}\nmu_dynamic = {c['mu']:.6f}\n"
                f"karnopp_velocity = 1e-4\ninitial_friction = \"slack_off\"\n\n[model.fluid]\nfluid_enabled = true\n{mass}\n"
                f"[hook]\nprofile = \"constant_rop\"\nrop = 0.01\n\n[wob]\nmean = {mean:.1f}\namplitude = {amp:.1f}\nfrequency = {freq:.1f}\n"
            )
            (folder / f"drilling_{case}_{name}.toml").write_text(text)


def main():
    """Runs everything and writes docs/results.json and docs/validation.md."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    FIGURES.mkdir(parents=True, exist_ok=True)
    started = clock.perf_counter()
    fmu = Cases()
    numbers = {}
    figure5()
    trip_figures(fmu, "out", numbers)
    trip_figures(fmu, "in", numbers)
    cal = calibrate(fmu)
    cal["buoyancy"] = buoyancy(fmu, cal)
    drilling_runs(fmu, cal, numbers)
    deltas, sens = sensitivity(fmu, cal["B1"]["mu"], args.quick)
    conv = convergence(fmu, cal["B1"]["mu"])
    write_scenarios(cal)
    results = dict(numbers=numbers, calibration=cal, sensitivity=sens, deltas=deltas, convergence=conv,
                   runtimes=RUNTIMES, total_wall=clock.perf_counter() - started)
    (DOCS / "results.json").write_text(json.dumps(results, indent=1))
    write_report(results, DOCS / "validation.md")
    fmu.close()
    print(f"figures in {FIGURES}, report {DOCS / 'validation.md'} ({results['total_wall']:.0f} s)")


if __name__ == "__main__":
    main()
