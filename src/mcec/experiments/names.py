"""Method names that say what was run.

The paper's names belong to the paper's method only: "MCEC-MADDPG" (and "IDDPG" for its
independent baseline) is an MLP actor on the eq. 11 observation, velocity actions, critics on the
joint observation (IDDPG: on the agent's own), the eq. 14 reward, and no prior, no guide
controller, no extra observation. :func:`departures` lists what a training configuration changes
of that; :func:`method_name` builds the name from it, e.g.
``MADDPG [set, pointer, prior, KL, guided, global obs]``. Table 1's hyperparameters (learning
rates, gamma, budget) are not part of the name; :func:`hyperparameter_changes` lists them.
"""

from __future__ import annotations

import copy
import functools
import re
from collections.abc import Mapping
from typing import Any

from mcec.config import ConfigError, flatten
from mcec.config.legacy import flat_identity
from mcec.evaluation.tuning import TUNED_SUFFIX

PAPER_NAMES = {"maddpg": "MCEC-MADDPG", "iddpg": "IDDPG"}
"""Algorithm -> the paper's name for it, used only for a configuration without departures."""

ALGO_NAMES = {"maddpg": "MADDPG", "iddpg": "IDDPG", "matd3": "MATD3", "mappo": "MAPPO",
              "ippo": "IPPO"}

OBSERVATION_TAGS = {"observation.global_nodes": "global obs",
                    "observation.see_teammates": "teammates",
                    "observation.share_memory": "shared memory",
                    "observation.sensing_radius_m": "sensing radius",
                    "observation.node_frame": "node frame"}

HYPERPARAMETERS = ("actor_lr", "critic_lr", "gamma", "tau", "batch_size", "buffer_size",
                   "n_step", "utd_ratio", "action_reg", "grad_clip_norm", "noise",
                   "ppo")
"""TrainConfig fields of Table 1, the optimiser, the exploration noise xi of eq. (16), whose
process the paper does not give, and the PPO settings of mappo and ippo: changing them tunes the
method, it does not make another one."""


def _norm(name: str) -> str:
    return re.sub(r"[^a-z0-9]", "", name.lower())


RESERVED = {_norm(n) for n in PAPER_NAMES.values()}


@functools.cache
def _defaults(algo: str) -> dict[str, Any]:
    """TrainConfig's defaults (Table 1) for ``algo``, as a JSON dump; computed once."""
    from mcec.algos.config import TrainConfig

    return TrainConfig(algo=algo).model_dump(mode="json")  # type: ignore[arg-type]


@functools.cache
def _paper_observation() -> dict[str, Any]:
    """The eq. 11 observation options: EnvConfig's defaults, which are the paper preset's."""
    from mcec.config import EnvConfig

    return dict(EnvConfig().model_dump(mode="json")["observation"])


def _legacy_form(train: Mapping[str, Any]) -> dict[str, Any]:
    """A copy of a train dump in the form run identities hash (moved options flat, retired ones
    at their value), so folders written before and after those changes read alike."""
    out = copy.deepcopy(dict(train))
    flat_identity(out)
    return out


def departures(train: Mapping[str, Any], train_env: Mapping[str, Any] | None = None,
               env: Mapping[str, Any] | None = None) -> list[str]:
    """What a training configuration (a TrainConfig dump) changes of the paper's method, as short
    tags in a fixed order. ``env`` (the evaluation EnvConfig dump, with the method's
    ``env_overrides``) adds observation options that differ from the paper preset's;
    ``train_env`` with it adds a reward changed for training only and random training maps."""
    t, d = (flatten(_legacy_form(x)) for x in (train, _defaults(str(train.get("algo", "maddpg")))))
    tags: list[str] = []
    if t.get("action_mode", "velocity") != "velocity":
        tags.append(f"{t['action_mode']} actions")
    if t.get("features.kind", "raw") != "raw":
        tags.append(str(t["features.kind"]))
        if t.get("network.set_actor", "shared") != "shared":
            tags.append("per-UAV actors")
    if t.get("network.share_parameters"):
        tags.append("shared networks")
    if t.get("network.actor_head", "mlp") != "mlp":
        tags.append(str(t["network.actor_head"]))
        if float(t.get("network.pointer_prior", 0.0)) > 0:
            tags.append("prior")
    if float(t.get("prior_kl", 0.0)) > 0:
        tags.append("KL")
    if t.get("bc_alpha") is not None:
        tags.append("BC")
    if float(t.get("cql_alpha", 0.0)) > 0:
        tags.append("CQL")
    if t.get("warmup_controller") is not None or int(t.get("guided_envs", 0)) > 0:
        tags.append("guided")
    if float(t.get("hover_deadzone", 0.0)) > 0:
        tags.append("deadzone")
    if float(t.get("node_shaping", 0.0)) > 0:
        tags.append("shaping")
    if float(t.get("ppo.delivery_reward", 0.0)) > 0:
        tags.append("delivery reward")
    if t.get("ppo.clone.controller"):
        tags.append(f"cloned from {t['ppo.clone.controller']}")
    if t.get("critic_input", d.get("critic_input")) != d.get("critic_input") \
            and train.get("algo") not in ("iddpg", "ippo"):  # local critics ignore it
        tags.append(f"{t['critic_input']} critic")
    if t.get("features.energy_estimate") and t.get("features.kind", "raw") != "raw":
        tags.append("energy estimate")
    tags += _observation_tags(t, env)
    if train_env is not None and env is not None:
        a, b = flatten(dict(train_env)), flatten(dict(env))
        changed = sorted(k for k in set(a) | set(b) if k.startswith("reward.")
                         and a.get(k) != b.get(k))
        if a.get("reward.avg_mode") != b.get("reward.avg_mode") and "reward.avg_mode" in a:
            tags.append(f"{a['reward.avg_mode']} reward")
        elif changed:
            tags.append("reward")
        if a.get("scenario.layout") == "random":
            tags.append("random maps")
    return tags


def _observation_tags(t: Mapping[str, Any], env: Mapping[str, Any] | None) -> list[str]:
    """Observation options that differ from the paper preset's eq. 11 observation: those of the
    evaluation env (which includes the method's ``env_overrides``), else of ``env_overrides``."""
    paper = _paper_observation()
    if env is not None:
        seen = dict(dict(env).get("observation") or {})
    else:
        seen = {k[len("env_overrides.observation."):]: v for k, v in t.items()
                if k.startswith("env_overrides.observation.")}
    keys = [k for k in paper if k in seen and seen[k] != paper[k]]
    keys += sorted(k for k in seen if k not in paper)
    return [OBSERVATION_TAGS.get(f"observation.{k}", k) for k in keys]


def hyperparameter_changes(train: Mapping[str, Any]) -> dict[str, Any]:
    """Table 1 / optimiser fields that differ from their defaults."""
    default = _legacy_form(_defaults(str(train.get("algo", "maddpg"))))
    flat = _legacy_form(train)
    out: dict[str, Any] = {}
    for k in HYPERPARAMETERS:
        if k not in flat or flat[k] == default.get(k):
            continue
        if isinstance(flat[k], dict) and isinstance(default.get(k), dict):
            # a section: only its changed entries; ppo.clone is a departure, named, not tuned
            changed = {leaf: v for leaf, v in flat[k].items()
                       if v != default[k].get(leaf) and (k, leaf) != ("ppo", "clone")}
            if changed:
                out[k] = changed
        else:
            out[k] = flat[k]
    return out


def method_name(train: Mapping[str, Any], train_env: Mapping[str, Any] | None = None,
                env: Mapping[str, Any] | None = None) -> str:
    """The paper's name for a configuration without departures, else the algorithm's name with
    the departures in brackets."""
    algo = str(train.get("algo", "maddpg"))
    tags = departures(train, train_env, env)
    if not tags and algo in PAPER_NAMES:
        return PAPER_NAMES[algo]
    base = ALGO_NAMES.get(algo, algo.upper())
    return f"{base} [{', '.join(tags)}]" if tags else base


def check_name(name: str, train: Mapping[str, Any], train_env: Mapping[str, Any] | None,
               env: Mapping[str, Any] | None, where: str) -> None:
    """Refuse a short name that claims the paper's method for a configuration departing from it
    (the algorithm keys ``maddpg``, ``iddpg`` are identifiers, labelled by :func:`method_name`)."""
    if name in ALGO_NAMES or _norm(name) not in RESERVED:
        return
    tags = departures(train, train_env, env)
    algo = str(train.get("algo", "maddpg"))
    if tags or PAPER_NAMES.get(algo) is None or _norm(PAPER_NAMES[algo]) != _norm(name):
        honest = method_name(train, train_env, env)
        raise ConfigError(f"{where}: {name!r} is the paper's method, and this configuration "
                          f"is {honest!r}" + (f" (departs in: {', '.join(tags)})" if tags else "")
                          + "; give it another name")


HEURISTIC_NAMES = {
    "partition-greedy": "Partition-Greedy", "kmeans": "K-Means", "two-layer": "Two-Layer",
    "njnp": "NJNP", "edf": "EDF", "idle": "Idle (floor)", "random": "Random (floor)",
}


def heuristic_base(method: str) -> str:
    """``njnp-tuned`` -> ``njnp``; other names unchanged."""
    return method.removesuffix(TUNED_SUFFIX)


def heuristic_name(method: str, params: Mapping[str, Any] | None = None) -> str:
    """``NJNP`` at its defaults; with the parameters that differ from them otherwise:
    ``NJNP (request_threshold=0.3)``, and a tuned one ``NJNP tuned (request_threshold=0.97)``."""
    base = heuristic_base(method)
    name = HEURISTIC_NAMES.get(base, base)
    changed = ""
    if params:
        from mcec.evaluation.harness import policy_params
        from mcec.policies import make_policy

        default = policy_params(make_policy(base))
        changed = ", ".join(f"{k}={v}" for k, v in params.items() if default.get(k) != v)
    if base == method:
        return f"{name} ({changed})" if changed else name
    return f"{name} tuned ({changed or 'defaults'})"


def run_label(spec: Mapping[str, Any]) -> str:
    """The display name of a run (a run.yaml): the configuration's honest name for an algorithm
    key, the sweep's short name for a learned variant, the heuristic's name otherwise."""
    method = str(spec.get("method"))
    train = spec.get("train")
    if train is not None:
        if method in ALGO_NAMES:
            return method_name(train, spec.get("train_env"), spec.get("env"))
        return method
    return heuristic_name(method, spec.get("controller"))
