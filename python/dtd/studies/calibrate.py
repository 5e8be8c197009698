"""Friction calibration: the friction factors (one, or cased and open hole when the
scenario has a casing shoe) that make the static soft-string hook loads meet measured
ones in the least-squares sense, with standard errors from the Jacobian at the fit."""

import csv
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.optimize import least_squares  # noqa: E402

from . import loads  # noqa: E402

#: Forward-difference step of the Jacobian (friction factors are O(0.1)).
JACOBIAN_STEP = 1e-4
#: Bounds of every friction factor.
BOUNDS = (0.0, 1.0)
#: Singular values of the Jacobian below this fraction of the largest leave a direction
#: of the factors undetermined by the measurements.
RANK_TOLERANCE = 1e-9


class Residuals:
    """Model minus measured hook loads [N] as functions of the factors, evaluated on the
    cluster; the Jacobian's perturbed cases go out as one batch."""

    def __init__(self, cluster, description, scenario, points, names):
        self.cluster, self.description, self.scenario = cluster, description, scenario
        self.points, self.names = points, names
        self.measured = np.array([p.hook_load for p in points])
        self.cache = {}
        self.evaluations = 0

    def _cases(self, x):
        factors = dict(zip(self.names, map(float, x)))
        return [loads.static_case(self.description, self.scenario, p.bit_depth, p.operation, factors) for p in self.points]

    def _model(self, xs):
        todo = [tuple(x) for x in xs if tuple(x) not in self.cache]
        if todo:
            cases = [c for x in todo for c in self._cases(x)]
            results = self.cluster.map(loads.evaluate, cases, chunk=16, label="calibration")
            m = len(self.points)
            for k, x in enumerate(todo):
                self.cache[x] = np.array([r["hook_load"] for r in results[k * m : (k + 1) * m]])
            self.evaluations += len(cases)
        return [self.cache[tuple(x)] for x in xs]

    def __call__(self, x):
        return self._model([x])[0] - self.measured

    def jacobian(self, x):
        steps = [np.array(x, dtype=float) for _ in self.names]
        for j, s in enumerate(steps):
            s[j] = s[j] + JACOBIAN_STEP if s[j] + JACOBIAN_STEP <= BOUNDS[1] else s[j] - JACOBIAN_STEP
        base, *perturbed = self._model([np.asarray(x, dtype=float)] + steps)
        return np.column_stack([(p - base) / (s[j] - x[j]) for j, (p, s) in enumerate(zip(perturbed, steps))])


def standard_errors(jac, residuals):
    """Standard errors and correlation of the factors from J at the fit: cov = s² (JᵀJ)⁻¹,
    s² = Σr² / (m − p). Directions the data do not constrain get an infinite error."""
    m, p = jac.shape
    dof = m - p
    s2 = float(residuals @ residuals) / dof if dof > 0 else float("inf")
    u, sv, vt = np.linalg.svd(jac, full_matrices=False)
    determined = sv > RANK_TOLERANCE * max(sv.max(), 1e-300)
    if not determined.all():
        return np.full(p, np.inf), np.full((p, p), np.nan), s2
    cov = s2 * (vt.T / sv**2) @ vt
    se = np.sqrt(np.diag(cov))
    return se, cov / np.outer(se, se), s2


def run(cluster, description, scenario, points, out):
    """Fits, prints the fit, writes calibration.json, residuals.csv and calibration.png
    into `out`; returns the JSON document."""
    names = loads.friction_factors(description, scenario)
    residuals = Residuals(cluster, description, scenario, points, names)
    x0 = [min(max(scenario.parameters.get(n, description.start(n)), BOUNDS[0]), BOUNDS[1]) for n in names]
    fit = least_squares(residuals, x0, jac=residuals.jacobian, bounds=BOUNDS, x_scale=0.1)
    jac = residuals.jacobian(fit.x)
    r = residuals(fit.x)
    se, corr, s2 = standard_errors(jac, r)
    model = residuals.measured + r
    document = {
        "scenario": str(scenario.path),
        "points": len(points),
        "parameters": {n: float(x) for n, x in zip(names, fit.x)},
        # null: the measurements do not determine the factor (JSON has no infinity).
        "standard_errors": {n: float(e) if np.isfinite(e) else None for n, e in zip(names, se)},
        "correlation": [[float(c) if np.isfinite(c) else None for c in row] for row in corr],
        "residual_rms": float(np.sqrt(np.mean(r**2))),
        "residual_standard_deviation": float(np.sqrt(s2)),
        "model_evaluations": residuals.evaluations,
        "converged": bool(fit.success),
        "fmu": vars(description.identity),
        # What every case of the fit shared; the bit depth and the friction state at rest
        # (initial_friction) come per point from its depth and operation (residuals.csv).
        "fmu_parameters": {
            **{k: v for k, v in scenario.parameters.items() if k != "initial_friction"},
            **loads.friction_parameters(description, scenario, dict(zip(names, fit.x))),
            "friction_model": "static",
        },
    }
    out.mkdir(parents=True, exist_ok=True)
    (out / "calibration.json").write_text(json.dumps(document, indent=2) + "\n")
    with open(out / "residuals.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["line", "bit_depth", "operation", "measured_hook_load", "model_hook_load", "residual"])
        for p, mod, res in zip(points, model, r):
            writer.writerow([p.line, p.bit_depth, p.operation, p.hook_load, repr(float(mod)), repr(float(res))])
    plot(points, model, r, document, out / "calibration.png")
    print(report(document))
    return document


def report(document):
    """The fit in words: each factor with its standard error, and the residuals."""
    lines = [f"calibration on {document['points']} measured hook loads ({document['scenario']}):"]
    for name, value in document["parameters"].items():
        se = document["standard_errors"][name]
        if se is not None:
            lines.append(f"  {name} = {value:.4f} ± {se:.4f} (standard error, {100 * se / max(value, 1e-12):.1f} %)")
        else:
            lines.append(f"  {name} = {value:.4f}: not determined by these measurements")
    if len(document["parameters"]) > 1 and document["correlation"][0][1] is not None:
        lines.append(f"  correlation of the two factors: {document['correlation'][0][1]:+.2f}")
    lines.append(
        f"  residuals: rms {document['residual_rms'] / 1e3:.2f} kN, "
        f"standard deviation {document['residual_standard_deviation'] / 1e3:.2f} kN"
    )
    return "\n".join(lines)


def plot(points, model, residuals, document, path):
    """Measured and fitted hook loads against depth, and the residuals."""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 6), sharey=True)
    colours = {"pick_up": "tab:red", "slack_off": "tab:blue", "rotating": "tab:green"}
    for operation, colour in colours.items():
        idx = [i for i, p in enumerate(points) if p.operation == operation]
        if not idx:
            continue
        depth = np.array([points[i].bit_depth for i in idx])
        order = np.argsort(depth)
        ax1.scatter([points[i].hook_load / 1e3 for i in idx], depth, color=colour, label=f"measured {operation}")
        ax1.plot(model[idx][order] / 1e3, depth[order], color=colour, label=f"fitted {operation}")
        ax2.scatter(residuals[idx] / 1e3, depth, color=colour, label=operation)
    errors = document["standard_errors"]
    fitted = ", ".join(
        f"{n} = {v:.3f} ± {errors[n]:.3f}" if errors[n] is not None else f"{n} = {v:.3f} (not determined)"
        for n, v in document["parameters"].items()
    )
    ax1.set_title(f"Fit: {fitted}")
    ax1.set_xlabel("hook load [kN]")
    ax1.set_ylabel("bit depth [m MD]")
    ax1.invert_yaxis()
    ax1.legend(fontsize=8)
    ax1.grid(True)
    ax2.axvline(0.0, color="black", lw=0.8)
    ax2.set_title(f"Residuals (model − measured), rms {document['residual_rms'] / 1e3:.2f} kN")
    ax2.set_xlabel("residual [kN]")
    ax2.grid(True)
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
