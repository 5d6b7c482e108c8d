"""The on-policy trainers' settings: ``TrainConfig.ppo`` (MAPPO and IPPO, :mod:`mcec.algos.ppo`).

Defaults follow Yu et al. 2022 ("The Surprising Effectiveness of PPO in Cooperative Multi-Agent
Games"), the MAPPO paper, for continuous control (MPE): clip 0.2, GAE lambda 0.95, advantage
normalisation, an entropy bonus of 0.01, a gradient-norm clip. The paper gives no on-policy
method; these are baselines beside it.
"""

from __future__ import annotations

import importlib.util
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from mcec.config import ConfigError

PPO_ALGOS = ("mappo", "ippo")
"""The TrainConfig.algo values trained by :class:`mcec.algos.ppo.PPOTrainer`."""


def require_torchrl(what: str) -> None:
    """A one-line :class:`~mcec.config.ConfigError` when the extra mcec[torchrl] is missing."""
    missing = [m for m in ("torchrl", "tensordict") if importlib.util.find_spec(m) is None]
    if missing:
        raise ConfigError(f"{what} needs TorchRL ({', '.join(missing)} not installed): pip "
                          "install 'mcec[torchrl]'")


class CloneConfig(BaseModel):
    """A start by behaviour cloning of a heuristic (:mod:`mcec.algos.clone`; beyond the paper,
    named "cloned from NAME"): before PPO's first round the policy is fitted to the decisions of
    ``controller`` with ``params``, played on training seeds of the training map. Target and
    job actions only."""

    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False,
                              validate_default=True, strict=True)

    controller: str = Field(min_length=1, description="A registered target heuristic "
                            "(mcec.policies: edf, njnp, two-layer, ...).")
    params: dict[str, float | int | bool] = Field(
        default_factory=dict, description="Its parameters, e.g. the ones mcec tune chose "
        "(configs/tuned/*.yaml).")
    rounds: int = Field(4, ge=1, le=1000, description="Demonstration rounds: one episode in "
                        "each of num_envs envs per round, on training seeds disjoint from the "
                        "training rounds'.")
    epochs: int = Field(20, ge=1, le=1000, description="Passes over the demonstrations.")
    lr: float = Field(1e-3, gt=0, le=1, description="Adam step size of the cloning.")
    batch_size: int = Field(1024, ge=1, description="Examples per cloning minibatch.")
    critic_rounds: int = Field(
        0, ge=0, description="PPO's first rounds update only the critic, so that the cloned "
        "policy is not moved by the advantages of an untrained value network.")


class PPOConfig(BaseModel):
    """Clipped PPO (Schulman et al. 2017) with GAE, as MAPPO (centralised critic) or IPPO."""

    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False,
                              validate_default=True, strict=True)

    lr: float = Field(5e-4, gt=0, le=1, description="Adam step size of actors and critics "
                      "(MAPPO's MPE value is 7e-4; 5e-4 with 64-wide networks).")
    clip_epsilon: float = Field(0.2, gt=0, le=1, description="PPO ratio clip epsilon.")
    gae_lambda: float = Field(0.95, ge=0, le=1, description="GAE lambda (Schulman et al. 2016).")
    epochs: int = Field(10, ge=1, le=100, description="Passes over each round's batch (MAPPO: "
                        "10-15 on MPE).")
    minibatches: int = Field(4, ge=1, le=4096, description="Minibatches per pass; the batch is "
                             "num_envs x episode_steps transitions, split at random.")
    entropy_coef: float = Field(0.01, ge=0, description="Weight of the entropy bonus.")
    critic_coef: float = Field(1.0, gt=0, description="Weight of the value loss.")
    init_log_std: float = Field(
        0.0, ge=-5, le=2, description="The policy's starting log standard deviation, before "
        "the tanh (a state-independent, learned parameter per UAV and action component, as in "
        "MAPPO's continuous policies)."
    )
    delivery_reward: float = Field(
        0.0, ge=0, description="Weight of a training reward added to eq. 14's: each UAV is paid "
        "its share of the energy stored in the nodes it charged, / E_cap, times 2 (1 - the "
        "node's level), mcec.envs.torchrl.delivery_credit (beyond the paper, named 'delivery "
        "reward'; BSSN only). Eq. 14 is still the reward logged and reported."
    )
    job_level: float = Field(
        1.0, gt=0, le=1, description="action_mode job: a node job ends when the node holds this "
        "fraction of E_cap (mcec.envs.target.JobBook), as a heuristic's target_level releases "
        "its node; tuned like it (docs/baselines.md)."
    )
    eval_choice: Literal["mode", "sample"] = Field(
        "mode", description="Target and job actions: how the evaluated policy chooses. mode: the "
        "most probable available choice; sample: a draw from the policy, from a generator "
        "seeded with the run's seed at the start of every evaluation batch (reproducible). A "
        "categorical policy still spread over many nodes has a mode that is not the policy: "
        "every UAV of a nearly uniform one makes the same choice."
    )
    clone: CloneConfig | None = Field(
        None, description="Start by behaviour cloning of a heuristic (CloneConfig); None: the "
        "untrained start.")
