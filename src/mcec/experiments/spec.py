"""Sweep files and runs: frozen, validated models.

A *run* is one (method, resolved configuration, seed); its identity is a hash of exactly that, so
the same run always gets the same folder and a changed configuration a new one. A *sweep* is a
YAML file that expands into runs: the Cartesian product of its ``grid`` (dotted config keys), its
``methods`` and its training ``seeds``. See ``docs/reproduce.md`` for the file format.
"""

from __future__ import annotations

import copy
import hashlib
import json
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from mcec.config.legacy import flat_identity

Kind = Literal["learned", "heuristic"]

# TrainConfig fields whose value is a mapping of its own, kept whole when a train section is
# flattened to dotted keys.
TRAIN_MAPPING_FIELDS = frozenset({"env_overrides"})


class _Frozen(BaseModel):
    model_config = ConfigDict(
        frozen=True, extra="forbid", allow_inf_nan=False, validate_default=True
    )


def learned_methods() -> tuple[str, ...]:
    """The trainer's algorithms (``TrainConfig.algo``): maddpg, iddpg, matd3."""
    from typing import get_args

    from mcec.algos.config import Algo

    return tuple(get_args(Algo))


def method_kind(method: str) -> Kind:
    return "learned" if method in learned_methods() else "heuristic"


class EvalSpec(_Frozen):
    """How every method of a sweep is evaluated: on the same held-out seeds
    (:func:`mcec.evaluation.eval_seeds`: 1_000_000, 1_000_001, ...)."""

    seeds: int = Field(10, ge=1, le=100_000, description="Held-out evaluation seeds.")
    episodes: int = Field(1, ge=1, description="Consecutive episodes per evaluation seed.")
    timeseries_episodes: int = Field(
        1, ge=0, description="First episodes of each seed recorded slot by slot (Figs. 4-6)."
    )
    trajectory: bool = Field(
        True, description="Record UAV positions and node energies of the first held-out episode "
        "(Fig. 3 and the animation)."
    )
    layouts: int = Field(
        0, ge=0, le=1000, description="Held-out node maps (mcec.evaluation.heldout_layouts) on "
        "which every method also plays every evaluation seed; 0: only the configuration's own "
        "map. With layouts, the results are reported on the held-out maps, the own map beside "
        "them."
    )


class Hypothesis(_Frozen):
    """What a sweep tests, written before it runs (pre-registration); the report prints it above
    the results."""

    claim: str = Field(min_length=1, description="The statement the sweep tests.")
    metric: str = Field(description="The episode metric it is decided on "
                        "(mcec.sim.core.EPISODE_METRICS).")
    comparison: str = Field(min_length=1, description="Which methods against which, e.g. "
                            "'maddpg - njnp-tuned'.")
    test: str = Field(min_length=1, description="The test and its unit, e.g. 'paired "
                      "t-interval over training seeds on the shared held-out episodes'.")
    alpha: float = Field(0.05, gt=0, lt=1, description="Significance level.")
    baseline: str | None = Field(
        None, description="The method the test is against, when it is not the best tuned "
        "heuristic (e.g. idle: whether a learned method charges at all); the report's paired "
        "table then has that row too.")

    @field_validator("metric")
    @classmethod
    def _metric(cls, v: str) -> str:
        from mcec.sim.core import EPISODE_METRICS

        if v not in EPISODE_METRICS:
            raise ValueError(f"unknown episode metric {v!r}; one of {sorted(EPISODE_METRICS)}")
        return v


class SweepSpec(_Frozen):
    """A sweep file (YAML). Every section is optional except ``name`` and ``methods``."""

    name: str = Field(pattern=r"^[A-Za-z0-9][A-Za-z0-9_.-]*$",
                      description="Names the sweep's manifest (sweeps/NAME.yaml).")
    description: str = ""
    preset: str = Field("paper", description="Env preset (name in configs/ or YAML path, "
                        "relative to the sweep file).")
    env: dict[str, Any] = Field(default_factory=dict,
                                description="Env overrides for every run (nested or dotted).")
    train: dict[str, Any] = Field(
        default_factory=dict, description="TrainConfig fields for the learned methods; algo and "
        "seed come from methods and seeds.")
    train_env: dict[str, Any] = Field(
        default_factory=dict, description="Env overrides applied only while training (e.g. "
        "shorter episodes); evaluation uses the run's env.")
    controllers: dict[str, dict[str, Any]] = Field(
        default_factory=dict, description="Heuristic name -> its parameters.")
    learned: dict[str, dict[str, Any]] = Field(
        default_factory=dict, description="Named learned variants, usable in methods: name -> "
        "TrainConfig fields applied on top of train (nested or dotted), with algo (maddpg, "
        "iddpg, matd3) unless the name is an algorithm; e.g. an untrained baseline "
        "{algo: matd3, episodes: 0}.")
    pretrained: dict[str, tuple[str, ...]] = Field(
        default_factory=dict, description="Learned methods played from finished training "
        "folders instead of trained: name -> run folders (a sweep's run folder or its train/, "
        "paths relative to the sweep file), one per training seed; e.g. the committed "
        "results/*/runs/*. The sweep's seeds do not apply to them.")
    tuned: tuple[str, ...] = Field(
        (), description="Tuning files of mcec tune (paths relative to the sweep file): methods "
        "NAME-tuned play NAME with the parameters a file chose, from the first file tuned on "
        "the run's environment.")
    hypothesis: Hypothesis | None = Field(
        None, description="What the sweep tests, written before it runs; printed by the report.")
    eval: EvalSpec = EvalSpec()
    methods: tuple[str, ...] = Field(min_length=1)
    seeds: tuple[int, ...] = Field((0,), min_length=1, description="Training seeds of the "
                                   "learned methods (heuristics have none and run once).")
    grid: dict[str, tuple[Any, ...]] = Field(
        default_factory=dict, description="Dotted key -> values: an env key (scenario.num_nodes), "
        "train.KEY, or controller.NAME.KEY; or 'preset' -> preset names (a method-by-scenario "
        "comparison, docs/scenarios.md).")

    @field_validator("methods", "seeds")
    @classmethod
    def _unique(cls, v: tuple[Any, ...]) -> tuple[Any, ...]:
        if len(set(v)) != len(v):
            raise ValueError(f"repeated entries in {list(v)}")
        return v

    @field_validator("tuned", mode="before")
    @classmethod
    def _tuned(cls, v: Any) -> Any:
        return (v,) if isinstance(v, str) else v

    @field_validator("seeds")
    @classmethod
    def _train_seeds(cls, v: tuple[int, ...]) -> tuple[int, ...]:
        from mcec.evaluation import TRAIN_SEED_LIMIT

        bad = [s for s in v if not 0 <= s < TRAIN_SEED_LIMIT]
        if bad:
            raise ValueError(f"training seeds must lie in [0, {TRAIN_SEED_LIMIT}); "
                             f"seeds from {TRAIN_SEED_LIMIT} on are held out, got {bad}")
        return v

    @field_validator("grid")
    @classmethod
    def _grid(cls, v: dict[str, tuple[Any, ...]]) -> dict[str, tuple[Any, ...]]:
        for key, values in v.items():
            if not values:
                raise ValueError(f"grid.{key}: needs at least one value")
            if len({json.dumps(x, sort_keys=True) for x in values}) != len(values):
                raise ValueError(f"grid.{key}: repeated values in {list(values)}")
            if key == "preset":
                if not all(isinstance(x, str) for x in values):
                    raise ValueError("grid.preset: values must be preset names")
                continue
            head, _, rest = key.partition(".")
            if not rest:
                raise ValueError(f"grid.{key}: not a dotted key (section.field, train.field "
                                 "or controller.NAME.field)")
            if head == "controller" and "." not in rest:
                raise ValueError(f"grid.{key}: write controller.NAME.{rest}")
        return v


IDENTITY_NEUTRAL: tuple[tuple[tuple[str, ...], Any], ...] = (
    (("train", "n_step"), 1),
    (("train", "features", "energy_estimate"), False),
    (("train", "network", "set_actor"), "shared"),
    (("train", "action_mode"), "velocity"),
    (("train", "ppo", "clone"), None),
    (("train", "ppo"), {"lr": 5e-4, "clip_epsilon": 0.2, "gae_lambda": 0.95, "epochs": 10,
                        "minibatches": 4, "entropy_coef": 0.01, "critic_coef": 1.0,
                        "init_log_std": 0.0, "delivery_reward": 0.0,
                        "eval_choice": "mode", "job_level": 1.0}),
    (("eval", "layouts"), 0),
    (("pretrained",), None),
)
"""(path in a run's dump, value): fields added after run folders existed, at the value that
reproduces the runs made before the field; paths in the identity's form (moved options flat,
:func:`mcec.config.legacy.flat_identity`). While a field has that value it is left out of the
run identity, so adding it keeps the earlier folders valid; any other value is a new run.
List a field here only once a run with it at that value has been checked bit for bit against
the code before it (weights, optimizer, buffer and RNG states of a 3-episode set-network
training, docs/reproduce.md). ``train.ppo`` (``delivery_reward``, ``eval_choice`` and ``job_level``
added later that day, ``clone`` on 2026-12-22; listed first, so that a ppo section at its
defaults is still left out) and ``train.action_mode`` (2026-12-22) are read by mappo and ippo
only: the off-policy trainer never reads them."""


def portable_folder(path: str) -> str:
    """A pretrained training folder as its identity names it: the run folder's name (a content
    hash of that run) with its ``train`` part, not the absolute path the sweep resolved, so a
    sweep that plays committed ``results/*/runs/*`` names the same runs in every checkout."""
    p = Path(path)
    return f"{p.parent.name}/{p.name}" if p.name == "train" else p.name


def _identity(data: dict[str, Any]) -> str:
    """Canonical JSON of a run's dump, without the identity-neutral fields at their value, with
    the retired options at theirs and the moved ones flat (:func:`mcec.config.legacy
    .flat_identity`)."""
    data = copy.deepcopy(data)
    if isinstance(data.get("train"), dict):
        flat_identity(data["train"])
    if data.get("pretrained"):  # where the checkout lies is not part of what was run
        data["pretrained"] = portable_folder(data["pretrained"])
    for path, value in IDENTITY_NEUTRAL:
        node: Any = data
        for key in path[:-1]:
            node = node.get(key) if isinstance(node, dict) else None
        if isinstance(node, dict) and path[-1] in node and node[path[-1]] == value:
            del node[path[-1]]
    return json.dumps(data, sort_keys=True, separators=(",", ":"))


class RunSpec(_Frozen):
    """One run, fully resolved: every config is the validated model's JSON dump, so the spec
    pickles to any worker and hashes to a stable identity."""

    method: str
    seed: int | None = Field(description="Training seed; None for a heuristic.")
    env: dict[str, Any] = Field(description="EnvConfig of the evaluation (and of training when "
                                "train_env is None).")
    train: dict[str, Any] | None = Field(None, description="TrainConfig (learned methods).")
    train_env: dict[str, Any] | None = Field(None, description="EnvConfig while training.")
    controller: dict[str, Any] | None = Field(None, description="Heuristic parameters.")
    eval: EvalSpec = EvalSpec()
    pretrained: str | None = Field(
        None, description="A finished training folder this learned run evaluates instead of "
        "training (SweepSpec.pretrained).")
    shared_training: str | None = Field(
        None, description="Folder name, under the sweep's trained/, of a training that runs "
        "of this sweep with the same method, seed, train and train_env share: the policy is "
        "trained once and evaluated on each run's env (transfer, docs/beyond.md).")

    @property
    def kind(self) -> Kind:
        return "learned" if self.train is not None else "heuristic"

    @property
    def digest(self) -> str:
        """First 12 hex digits of the SHA-256 of the canonical JSON of this spec, without
        ``shared_training``: it follows from method, seed, train and train_env, and whether a
        training is shared depends on the other runs of the sweep, which must not change a
        run's identity; nor the fields of :data:`IDENTITY_NEUTRAL` at their neutral value."""
        data = self.model_dump(mode="json")
        del data["shared_training"]
        return hashlib.sha256(_identity(data).encode()).hexdigest()[:12]

    @property
    def training_id(self) -> str | None:
        """``METHOD-sSEED-DIGEST`` of what the training depends on (method, seed, train,
        train_env); None for a heuristic."""
        if self.train is None:
            return None
        data = {"method": self.method, "seed": self.seed, "train": self.train,
                "train_env": self.train_env}
        digest = hashlib.sha256(_identity(data).encode()).hexdigest()[:12]
        return f"{self.method}-s{self.seed}-{digest}"

    @property
    def run_id(self) -> str:
        """Folder name: ``METHOD-sSEED-DIGEST`` (learned) or ``METHOD-DIGEST`` (heuristic)."""
        seed = "" if self.seed is None else f"-s{self.seed}"
        return f"{self.method}{seed}-{self.digest}"

    @property
    def cost(self) -> int:
        """Rough relative cost, for scheduling the longest runs first: training slots, or the
        evaluation slots of a heuristic."""
        steps = int(self.env["scenario"]["episode_steps"])
        evals = self.eval.seeds * self.eval.episodes * steps
        if self.train is None or self.pretrained is not None:
            return evals
        train_env = self.train_env or self.env
        return int(self.train["episodes"]) * int(train_env["scenario"]["episode_steps"]) + evals
