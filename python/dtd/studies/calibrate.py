"""Friction calibration: the parameters that make the static soft-string hook loads meet
measured ones in the least-squares sense, with standard errors and correlations from the
Jacobian at the fit. The parameters (a `Parameters`): the friction factors (one, or
cased and open hole when the scenario has a casing shoe), optionally one set per
direction (pick-up, slack-off), a string-weight factor (the pipe's mass per metre, its
displacement with it) and a tare correction (a constant added to every model hook load).
A fit on the points of one depth or time range (`train`, a `Span`) predicts those of
another (`predict`)."""

import csv
import json
from dataclasses import dataclass
from datetime import datetime, timezone

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.optimize import least_squares  # noqa: E402

from . import loads  # noqa: E402
from .loads import StudyError  # noqa: E402

#: Forward-difference step of the Jacobian (friction and weight factors are O(0.1-1)).
JACOBIAN_STEP = 1e-4
#: Bounds of every friction factor.
BOUNDS = (0.0, 1.0)
#: Bounds of the string-weight factor and of the tare correction [N].
WEIGHT_BOUNDS = (0.5, 2.0)
TARE_BOUNDS = (-1e6, 1e6)
#: Singular values of the Jacobian below this fraction of the largest leave a direction
#: of the parameters undetermined by the measurements.
RANK_TOLERANCE = 1e-9
#: The directions a per-direction factor belongs to.
DIRECTIONS = ("pick_up", "slack_off")
WEIGHT = "weight_factor"
TARE = "tare_correction"


@dataclass(frozen=True)
class Parameters:
    """Which parameters a fit varies. Friction factors are FMU factors (`mu_dynamic`, or
    `mu_cased` and `mu_open`); per direction each is `<factor>_pick_up` and
    `<factor>_slack_off` (rotating points have no axial friction and take the pick-up
    set, on which they do not depend)."""

    factors: tuple
    per_direction: bool = False
    weight: bool = False
    tare: bool = False

    def names(self):
        """Names of the parameters, in the order of the fit vector."""
        names = [f"{f}_{d}" for d in DIRECTIONS for f in self.factors] if self.per_direction else list(self.factors)
        return names + [WEIGHT] * self.weight + [TARE] * self.tare

    def start(self, description, scenario):
        """Start vector: the scenario's factors (else the FMU's), weight factor 1, tare 0."""
        x = {}
        for name in self.names():
            factor = self.factor_of(name)
            if factor is not None:
                x[name] = min(max(scenario.parameters.get(factor, description.start(factor)), BOUNDS[0]), BOUNDS[1])
        return np.array([x.get(n, 1.0 if n == WEIGHT else 0.0) for n in self.names()])

    def bounds(self):
        """(lower, upper) vectors."""
        pick = {WEIGHT: WEIGHT_BOUNDS, TARE: TARE_BOUNDS}
        b = [pick.get(n, BOUNDS) for n in self.names()]
        return np.array([lo for lo, _ in b]), np.array([hi for _, hi in b])

    def scale(self):
        """Typical size of each parameter (least_squares' x_scale)."""
        return np.array([1e4 if n == TARE else 0.1 for n in self.names()])

    def factor_of(self, name):
        """The FMU friction factor a parameter sets, or None."""
        for f in self.factors:
            if name == f or (self.per_direction and name in (f"{f}_{d}" for d in DIRECTIONS)):
                return f
        return None

    def friction(self, x, operation):
        """{FMU factor: value} for a point of `operation`."""
        values = dict(zip(self.names(), map(float, x)))
        if not self.per_direction:
            return {f: values[f] for f in self.factors}
        direction = operation if operation in DIRECTIONS else DIRECTIONS[0]
        return {f: values[f"{f}_{direction}"] for f in self.factors}

    def case(self, description, scenario, point, x):
        """FMU parameters of the static hook load of `point` under `x`."""
        case = loads.static_case(description, scenario, point.bit_depth, point.operation, self.friction(x, point.operation))
        if self.weight:
            mass = scenario.parameters.get("pipe_linear_mass", description.start("pipe_linear_mass"))
            case["pipe_linear_mass"] = float(x[self.names().index(WEIGHT)]) * mass
        return case

    def offset(self, x):
        """The tare correction [N] under `x` (0 without one)."""
        return float(x[self.names().index(TARE)]) if self.tare else 0.0


def parameters(description, scenario, per_direction=False, weight=False, tare=False):
    """The `Parameters` of a fit on `scenario`; a weight factor needs a one-section string."""
    if weight and "string_file" in scenario.parameters:
        raise StudyError("--weight-factor scales pipe_linear_mass: give the string as one section, not a string_file")
    return Parameters(tuple(loads.friction_factors(description, scenario)), per_direction, weight, tare)


class Residuals:
    """Model minus measured hook loads [N] as functions of the parameters, evaluated on the
    cluster; the Jacobian's perturbed cases go out as one batch. The tare correction adds
    to every load, so its column of the Jacobian is 1 and needs no run."""

    def __init__(self, cluster, description, scenario, points, params):
        self.cluster, self.description, self.scenario = cluster, description, scenario
        self.points, self.params = points, params
        self.measured = np.array([p.hook_load for p in points])
        self.cache = {}
        self.evaluations = 0

    def _key(self, x):
        # The tare correction does not change a run: cache on the other parameters.
        x = np.array(x, dtype=float)
        if self.params.tare:
            x[self.params.names().index(TARE)] = 0.0
        return tuple(x)

    def _model(self, xs):
        todo = list(dict.fromkeys(self._key(x) for x in xs if self._key(x) not in self.cache))
        if todo:
            cases = [self.params.case(self.description, self.scenario, p, x) for x in todo for p in self.points]
            results = self.cluster.map(loads.evaluate, cases, chunk=16, label="calibration")
            m = len(self.points)
            for k, x in enumerate(todo):
                self.cache[x] = np.array([r["hook_load"] for r in results[k * m : (k + 1) * m]])
            self.evaluations += len(cases)
        return [self.cache[self._key(x)] + self.params.offset(x) for x in xs]

    def model(self, x):
        """Model hook loads [N] of the points under `x`."""
        return self._model([x])[0]

    def __call__(self, x):
        return self.model(x) - self.measured

    def jacobian(self, x):
        x = np.asarray(x, dtype=float)
        _, upper = self.params.bounds()
        names = self.params.names()
        run = [j for j, n in enumerate(names) if n != TARE]
        steps = []
        for j in run:
            s = x.copy()
            s[j] = s[j] + JACOBIAN_STEP if s[j] + JACOBIAN_STEP <= upper[j] else s[j] - JACOBIAN_STEP
            steps.append(s)
        base, *perturbed = self._model([x] + steps)
        jac = np.ones((len(self.points), len(names)))
        for j, p, s in zip(run, perturbed, steps):
            jac[:, j] = (p - base) / (s[j] - x[j])
        return jac


def standard_errors(jac, residuals):
    """Standard errors and correlation of the parameters from J at the fit: cov =
    s² (JᵀJ)⁻¹, s² = Σr² / (m − p). A parameter the data do not move (its column of J
    nought) gets an infinite error and NaN correlations, and the others are estimated
    without it; if what remains is still singular, every error is infinite."""
    m, p = jac.shape
    norms = np.linalg.norm(jac, axis=0)
    moved = norms > RANK_TOLERANCE * max(norms.max(), 1e-300)
    dof = m - int(moved.sum())
    s2 = float(residuals @ residuals) / dof if dof > 0 else float("inf")
    se, corr = np.full(p, np.inf), np.full((p, p), np.nan)
    if not moved.any():
        return se, corr, s2
    u, sv, vt = np.linalg.svd(jac[:, moved], full_matrices=False)
    if not (sv > RANK_TOLERANCE * sv.max()).all():
        return se, corr, s2
    cov = s2 * (vt.T / sv**2) @ vt
    se_moved = np.sqrt(np.diag(cov))
    se[moved] = se_moved
    corr[np.ix_(moved, moved)] = cov / np.outer(se_moved, se_moved)
    return se, corr, s2


def errors(points, model):
    """Misfit of `model` [N] against `points`: count, rms [N], mean (bias, model −
    measured) [N] and rms of the relative error [%], over all points and per operation."""
    def stats(idx):
        if not idx:
            return None
        r = np.array([model[i] - points[i].hook_load for i in idx])
        rel = r / np.array([abs(points[i].hook_load) for i in idx])
        return {"points": len(idx), "rms": float(np.sqrt(np.mean(r**2))), "mean": float(np.mean(r)),
                "relative_rms_percent": float(100.0 * np.sqrt(np.mean(rel**2)))}

    everything = {"all": stats(list(range(len(points))))}
    for operation in loads.OPERATIONS:
        s = stats([i for i, p in enumerate(points) if p.operation == operation])
        if s is not None:
            everything[operation] = s
    return everything


@dataclass(frozen=True)
class Span:
    """A range of points, both ends included: bit depths [m MD] (`by` "depth") or the
    points' times [s since 1970 UTC] (`by` "time")."""

    lo: float
    hi: float
    by: str = "depth"

    def contains(self, point):
        """Whether `point` lies in the span (a time span needs the point's time)."""
        if self.by == "depth":
            return self.lo <= point.bit_depth <= self.hi
        if point.time is None:
            raise StudyError(f"measured line {point.line}: a time range needs the measured file's `time` column")
        return self.lo <= point.time <= self.hi

    def __str__(self):
        if self.by == "depth":
            return f"{self.lo:g}-{self.hi:g} m MD"
        iso = [datetime.fromtimestamp(t, timezone.utc).isoformat(timespec="seconds") for t in (self.lo, self.hi)]
        return " to ".join(t.replace("+00:00", "Z") for t in iso)


def in_range(points, span):
    """The points in `span` (a Span), or all if None."""
    return [p for p in points if span is None or span.contains(p)]


def run(cluster, description, scenario, points, out, params=None, train=None, predict=None):
    """Fits `params` (default: the friction factors) on the points in the Span `train`
    (default all), predicts those in the Span `predict` (default: the points outside
    `train`, if it is given), prints the report, writes calibration.json, residuals.csv and
    calibration.png into `out`; returns the JSON document."""
    params = params or parameters(description, scenario)
    fit_points = in_range(points, train)
    held_out = in_range(points, predict) if predict else ([p for p in points if p not in fit_points] if train else [])
    if len(fit_points) == 0:
        raise StudyError(f"no measured point in the training range {train}")
    names = params.names()
    residuals = Residuals(cluster, description, scenario, fit_points, params)
    lower, upper = params.bounds()
    x0 = np.clip(params.start(description, scenario), lower, upper)
    fit = least_squares(residuals, x0, jac=residuals.jacobian, bounds=(lower, upper), x_scale=params.scale())
    jac = residuals.jacobian(fit.x)
    r = residuals(fit.x)
    se, corr, s2 = standard_errors(jac, r)
    # A parameter the data do not move did not move the fit: report it at its start value.
    x = np.where(np.linalg.norm(jac, axis=0) > 0, fit.x, x0)
    model = residuals.measured + r
    predicted = Residuals(cluster, description, scenario, held_out, params).model(x) if held_out else np.array([])
    document = {
        "scenario": str(scenario.path),
        "points": len(fit_points),
        "train": str(train) if train else None,
        "parameters": {n: float(v) for n, v in zip(names, x)},
        # null: the measurements do not determine the parameter (JSON has no infinity).
        "standard_errors": {n: float(e) if np.isfinite(e) else None for n, e in zip(names, se)},
        "correlation": [[float(c) if np.isfinite(c) else None for c in row] for row in corr],
        "residual_rms": float(np.sqrt(np.mean(r**2))),
        "residual_standard_deviation": float(np.sqrt(s2)),
        "fit_errors": errors(fit_points, model),
        "predict": str(predict) if predict else None,
        "prediction_errors": errors(held_out, predicted) if held_out else None,
        "model_evaluations": residuals.evaluations,
        "converged": bool(fit.success),
        "fmu": vars(description.identity),
        # What every case of the fit shared; the bit depth and the friction state at rest
        # (initial_friction) come per point from its depth and operation (residuals.csv).
        "fmu_parameters": {
            k: v
            for k, v in params.case(description, scenario, fit_points[0], x).items()
            if k not in ("initial_friction", "bit_depth") and not (params.per_direction and k.startswith("mu_"))
        },
    }
    if params.per_direction:
        document["fmu_parameters_by_direction"] = {
            d: loads.friction_parameters(description, scenario, params.friction(x, d)) for d in DIRECTIONS
        }
    if params.tare:
        document["fmu_parameters"][TARE] = params.offset(x)
    out.mkdir(parents=True, exist_ok=True)
    (out / "calibration.json").write_text(json.dumps(document, indent=2) + "\n")
    with open(out / "residuals.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["line", "bit_depth", "operation", "set", "measured_hook_load", "model_hook_load", "residual"])
        for part, these, values in (("train", fit_points, model), ("predict", held_out, predicted)):
            for p, mod in zip(these, values):
                writer.writerow([p.line, p.bit_depth, p.operation, part, p.hook_load, repr(float(mod)),
                                 repr(float(mod - p.hook_load))])
    plot(fit_points, model, held_out, predicted, document, out / "calibration.png")
    print(report(document))
    return document


def _error_line(label, e):
    return (f"  {label}: {e['points']} points, rms {e['rms'] / 1e3:.1f} kN ({e['relative_rms_percent']:.1f} %), "
            f"mean {e['mean'] / 1e3:+.1f} kN")


def report(document):
    """The fit in words: each parameter with its standard error, the correlations, the
    residuals by direction and the prediction error on the held-out points."""
    lines = [f"calibration on {document['points']} measured hook loads ({document['scenario']}):"]
    names = list(document["parameters"])
    for name, value in document["parameters"].items():
        se = document["standard_errors"][name]
        unit = " N" if name == TARE else ""
        if se is not None:
            share = f"{100 * se / abs(value):.1f} %" if abs(value) > se else "larger than the value"
            lines.append(f"  {name} = {value:.4g}{unit} ± {se:.2g}{unit} (standard error, {share})")
        else:
            lines.append(f"  {name} = {value:.4g}{unit}: not determined by these measurements")
    corr = document["correlation"]
    for i in range(len(names)):
        for j in range(i + 1, len(names)):
            if corr[i][j] is not None:
                lines.append(f"  correlation of {names[i]} and {names[j]}: {corr[i][j]:+.2f}")
    lines.append(
        f"  residuals: rms {document['residual_rms'] / 1e3:.2f} kN, "
        f"standard deviation {document['residual_standard_deviation'] / 1e3:.2f} kN"
    )
    for label, e in document["fit_errors"].items():
        if label != "all":
            lines.append(_error_line(f"fit, {label}", e))
    if document["prediction_errors"]:
        where = f" {document['predict']}" if document["predict"] else ""
        for label, e in document["prediction_errors"].items():
            lines.append(_error_line(f"prediction{where}, {label}", e))
    return "\n".join(lines)


def plot(points, model, held_out, predicted, document, path):
    """Measured and model hook loads against depth (fitted and predicted), and the
    residuals."""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 6), sharey=True)
    colours = {"pick_up": "tab:red", "slack_off": "tab:blue", "rotating": "tab:green"}
    for these, values, part in ((points, model, "fitted"), (held_out, predicted, "predicted")):
        for operation, colour in colours.items():
            idx = [i for i, p in enumerate(these) if p.operation == operation]
            if not idx:
                continue
            depth = np.array([these[i].bit_depth for i in idx])
            order = np.argsort(depth)
            marker = "o" if part == "fitted" else "^"
            ax1.scatter([these[i].hook_load / 1e3 for i in idx], depth, color=colour, marker=marker,
                        facecolor="none" if part == "predicted" else colour, label=f"measured {operation} ({part})")
            ax1.plot(np.asarray(values)[idx][order] / 1e3, depth[order], color=colour,
                     ls="-" if part == "fitted" else "--", label=f"{part} {operation}")
            ax2.scatter((np.asarray(values)[idx] - [these[i].hook_load for i in idx]) / 1e3, depth, color=colour,
                        marker=marker, facecolor="none" if part == "predicted" else colour, label=f"{operation} ({part})")
    errors_ = document["standard_errors"]
    fitted = ", ".join(
        f"{n} = {v:.3g} ± {errors_[n]:.2g}" if errors_[n] is not None else f"{n} = {v:.3g} (not determined)"
        for n, v in document["parameters"].items()
    )
    ax1.set_title(f"Fit: {fitted}", fontsize=8)
    ax1.set_xlabel("hook load [kN]")
    ax1.set_ylabel("bit depth [m MD]")
    ax1.invert_yaxis()
    ax1.legend(fontsize=7)
    ax1.grid(True)
    ax2.axvline(0.0, color="black", lw=0.8)
    title = f"Residuals (model − measured), fit rms {document['residual_rms'] / 1e3:.1f} kN"
    if document["prediction_errors"]:
        title += f", prediction rms {document['prediction_errors']['all']['rms'] / 1e3:.1f} kN"
    ax2.set_title(title, fontsize=9)
    ax2.set_xlabel("residual [kN]")
    ax2.grid(True)
    ax2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
