"""Static soft-string hook loads (Johancsik) of the broomstick and the calibration: which
FMU parameters make a case at a bit depth, with given friction factors and operation,
and how a worker evaluates it."""

import json

#: Friction state at rest the static model takes for each operation: pick-up and
#: slack-off mobilise full sliding friction against the motion; rotating off bottom
#: leaves none axially (SPEC §6: the rotating hook load is the frictionless one).
OPERATIONS = {"pick_up": "pick_up", "slack_off": "slack_off", "rotating": "none"}

#: Sliding friction factor -> its static (Karnopp) partner, which must not be smaller.
STATIC_PARTNER = {"mu_dynamic": "mu_static", "mu_cased": "mu_cased_static", "mu_open": "mu_open_static"}


class StudyError(ValueError):
    """A study that cannot run as asked; the message says why."""


def friction_factors(description, scenario):
    """The sliding friction factors a study varies: `mu_cased`, `mu_open` when the FMU knows
    a casing shoe and the scenario sets one, else `mu_dynamic`."""
    if description.has("shoe_depth") and scenario.parameters.get("shoe_depth", description.start("shoe_depth")) > 0:
        return ["mu_cased", "mu_open"]
    return ["mu_dynamic"]


def depth_parameters(depth):
    """FMU parameters that put the bit at `depth` [m MD]: the string hangs in the upper
    part of the scenario's well, whatever its total depth."""
    return {"bit_depth": float(depth)}


def friction_parameters(description, scenario, factors):
    """`factors` ({mu_dynamic: x} or {mu_cased: x, mu_open: y}) with each static partner
    scaled by the scenario's static/dynamic ratio (so Karnopp stays valid; the static model
    uses only the sliding factor)."""
    out = {}
    for name, value in factors.items():
        partner = STATIC_PARTNER[name]
        dynamic = scenario.parameters.get(name, description.start(name))
        static = scenario.parameters.get(partner, description.start(partner))
        ratio = static / dynamic if dynamic > 0 else 1.0
        out[name], out[partner] = float(value), float(value) * max(ratio, 1.0)
    return out


def static_case(description, scenario, depth, operation, factors):
    """FMU parameters of one static hook load."""
    return {
        **scenario.parameters,
        **depth_parameters(depth),
        **friction_parameters(description, scenario, factors),
        "friction_model": "static",
        "initial_friction": OPERATIONS[operation],
    }


def evaluate(model, parameters):
    """On a worker: the hook load [N] with the FMU's identity and the parameters."""
    return {
        "hook_load": model.initial_hook_load(parameters),
        "fmu_guid": model.identity.guid,
        "fmu_version": model.identity.version,
        "fmu_sha256": model.identity.sha256,
        "parameters": json.dumps(parameters, sort_keys=True),
    }
