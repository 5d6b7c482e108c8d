"""The trainer's configuration: one frozen, validated model per axis (algorithm, networks, noise,
run), with the paper's Table 1 as defaults where the paper gives a value. The network, noise and
feature models live in :mod:`mcec.algos.model_config` and are re-exported here.

Values the paper leaves open are choices explained in each field's description and in
``docs/training.md``. Variants are parameters: ``algo="iddpg"`` is the MADDPG trainer with local
critics, ``algo="matd3"`` adds twin critics, delayed actor updates and target policy smoothing.
``algo="mappo"`` and ``"ippo"`` are the on-policy trainers of :mod:`mcec.algos.ppo`, built from
TorchRL's parts, with their own settings in ``ppo``.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field, field_validator, model_validator

from mcec.algos.model_config import (  # re-exported: TrainConfig's parts
    CheckpointConfig,
    EvaluationConfig,
    ExperimentalConfig,
    FeatureConfig,
    MATD3Config,
    NetworkConfig,
    NoiseConfig,
    _Frozen,
)
from mcec.algos.ppo_config import PPO_ALGOS, PPOConfig
from mcec.config.legacy import read_legacy

__all__ = ["OFF_POLICY_OPTIONS", "Algo", "CheckpointConfig", "CriticInput", "EvaluationConfig",
           "ExperimentalConfig", "FeatureConfig", "MATD3Config", "NetworkConfig", "NoiseConfig",
           "TrainConfig"]

Algo = Literal["maddpg", "iddpg", "matd3", "mappo", "ippo"]
CriticInput = Literal["joint-obs", "state"]


class TrainConfig(_Frozen):
    """Everything the trainer needs besides the environment.

    Defaults are Table 1 (learning rates, gamma, tau, buffer, batch, K episodes); the number of
    steps per episode is the environment's ``scenario.episode_steps`` (T = 500).
    """

    algo: Algo = Field("maddpg", description="maddpg (eqs. 20-24), iddpg (local critics "
                       "Q_j(o_j, a_j)), matd3 (twin critics, delayed actor, smoothing); mappo "
                       "(PPO, centralised critic on the joint observation) or ippo (PPO, local "
                       "critics), which need mcec[torchrl] (mcec.algos.ppo).")
    seed: int = Field(
        0, ge=0, lt=2**31, description="Seeds networks, sampling, noise and training envs."
    )
    critic_input: CriticInput = Field(
        "joint-obs", description="Centralized critics (maddpg, matd3, mappo) read the joint "
        "observation O (eq. 20) or the global state (eqs. 8-10). Ignored by iddpg and ippo."
    )
    actor_lr: float = Field(1e-4, gt=0, le=1, description="alpha (Table 1).")
    critic_lr: float = Field(1e-3, gt=0, le=1, description="beta (Table 1).")
    gamma: float = Field(0.95, ge=0, lt=1, description="Discount factor (Table 1).")
    tau: float = Field(0.01, gt=0, le=1, description="Soft-update coefficient, eq. (15) (Table 1).")
    buffer_size: int = Field(
        100_000, gt=0, description="Replay capacity D in transitions (Table 1)."
    )
    batch_size: int = Field(256, gt=0, description="Mini-batch W (Table 1).")
    episodes: int = Field(5000, ge=0, description="Training episodes K (Table 1), counted over "
                          "all parallel environments; episodes run in whole rounds of num_envs, "
                          "so a count that is not a multiple plays the next multiple (the "
                          "trainer warns). 0 trains nothing: the run evaluates and saves the "
                          "initial networks, an untrained baseline.")
    num_envs: int = Field(8, gt=0, le=4096, description="Parallel environments stepped as a batch.")
    warmup_steps: int = Field(
        5000, ge=0, description="Env steps with uniform random actions before learning starts."
    )
    utd_ratio: float = Field(
        0.125, gt=0, le=64, description="Gradient updates per env transition (Algorithm 1 has 1 "
        "with one env; 1/8 with 8 envs is one update per batched step, which fits a CPU budget)."
    )
    grad_clip_norm: float | None = Field(
        0.5, gt=0, description="Per-agent gradient-norm clip (0.5 as in the original MADDPG "
        "code); null disables it."
    )
    action_reg: float = Field(
        1e-3, ge=0, description="Penalty on the actor's squared pre-tanh output, keeps tanh out "
        "of saturation (the original MADDPG code uses 1e-3)."
    )
    pointer_gradient: Literal["deterministic", "expected"] = Field(
        "deterministic", description="How the pointer head's actor learns. deterministic: eq. "
        "24, the critic's action-gradient at mu_j(o_j), which with the straight-through pointer "
        "is a linearisation of Q_j around the chosen node's command. expected: ascend sum_i "
        "softmax_i Q_j(o, reach_i, a_-j), the critic evaluated at every node's command, the "
        "expected policy gradient over the nodes (Ciosek & Whiteson 2018), so the actor compares "
        "the values of the moves it can make rather than extrapolating a gradient to far ones. "
        "Needs features.kind: set, the pointer head and set critics."
    )
    prior_kl: float = Field(
        0.0, ge=0, description="Anchor the pointer to its untrained start: the actor loss adds "
        "this times KL(pi || pi_0) between the softmax over the nodes and that of the actor as "
        "initialised (a frozen copy; KL-regularised RL toward a behaviour prior, as Tirumala et "
        "al. 2020). The policy then leaves the prior's choice only where the critic's gain "
        "outweighs it. Needs features.kind: set and the pointer head; 0 disables it."
    )
    hover_deadzone: float = Field(
        0.0, ge=0, lt=1, description="The env receives the action with its horizontal part "
        "shrunk by this much in norm (||a_xy|| <= d hovers; mcec.algos.features.hover_deadzone). "
        "A UAV charges only while hovering, ||a_xy|| <= 0.1 on the paper preset, which noisy "
        "actions almost never hit; a ball of radius d makes hovering robust to the noise. The "
        "buffer and critics use the pre-map action; evaluation applies the same map. BSSN only."
    )
    warmup_controller: str | None = Field(
        None, description="A registered heuristic (mcec.policies, e.g. njnp) plays the warm-up "
        "steps instead of uniform random actions; its actions are stored as their pre-image "
        "under the hover map. DDPG is off-policy, so the buffer may come from any behaviour: this "
        "fills it with charging transitions, which random actions almost never produce. BSSN only."
    )
    guided_envs: int = Field(
        0, ge=0, description="After the warm-up, this many of the num_envs training envs keep "
        "playing warmup_controller (the others play mu + noise), so that charging transitions "
        "keep entering the buffer. Their episodes are logged like the others."
    )
    action_mode: Literal["velocity", "target", "job"] = Field(
        "velocity", description="velocity: the paper's continuous velocity actions (eq. 12). "
        "target (mappo and ippo only; a departure from the paper, named 'target actions'): each "
        "UAV picks a node, a depot or 'stay' from a masked categorical policy and the env "
        "flies it there (mcec.envs.target). job (named 'job actions'): the same choices, each "
        "kept until the job is done (the node charged to E_cap or dead, the battery full, one "
        "slot of stay), so a UAV decides only when free. With target or job, features.kind: "
        "set gives the actor a node scorer (mcec.algos.ppo_networks.NodeScorer)."
    )
    ppo: PPOConfig = Field(
        PPOConfig(), description="mappo and ippo only (mcec.algos.ppo_config). Of the other "
        "fields they read seed, episodes, num_envs, gamma, grad_clip_norm, network "
        "(actor_hidden, critic_hidden, activation, share_parameters), evaluation, checkpoints "
        "(not save_buffer), tensorboard, device, torch_threads and env_overrides; the "
        "replay, noise and update-ratio fields are unused, and the options that change the "
        "off-policy learner are refused."
    )
    features: FeatureConfig = FeatureConfig()
    network: NetworkConfig = NetworkConfig()
    noise: NoiseConfig = NoiseConfig()
    matd3: MATD3Config = MATD3Config()
    evaluation: EvaluationConfig = EvaluationConfig()
    checkpoints: CheckpointConfig = CheckpointConfig()
    tensorboard: bool = Field(True, description="Write TensorBoard event files.")
    device: str = Field("cpu", description="torch device: cpu, cuda, cuda:1, ...")
    torch_threads: int = Field(1, ge=1, le=256, description="torch.set_num_threads for the run.")
    hand_backward: bool = Field(
        False, description="Opt-in fast path, on private torch kernels: the update's gradients "
        "by the hand-written backward passes of mcec.algos.backprop, each network stepped on "
        "the flat buffers of mcec.algos.flat where they apply (unshared MLP actors with the "
        "tanh head and MLP critics, ReLU or tanh, no set-network terms, no hooks), and "
        "elsewhere Adam's fused kernel and the soft update's foreach kernel called directly. "
        "Equal to the default autograd update to rounding, 1.13-1.25x its speed at 64 wide "
        "(docs/performance.md). false (the default): autograd, Optimizer.step and public "
        "torch calls only."
    )
    experimental: ExperimentalConfig = Field(
        ExperimentalConfig(), description="Options of the off-policy learner that results in "
        "docs/lab-log.md rest on, none of them in a shipped configuration (mcec.algos.model_config"
        ".ExperimentalConfig). The flat spellings (n_step, bc_alpha, ...) of older configs and "
        "run folders are read into it."
    )
    env_overrides: dict[str, Any] = Field(
        default_factory=dict, description="Dotted env overrides the run applies on top of the "
        "preset (e.g. observation.see_teammates); stored in the resolved config."
    )

    @model_validator(mode="before")
    @classmethod
    def _legacy(cls, data: Any) -> Any:
        return read_legacy(data) if isinstance(data, dict) else data

    @field_validator("env_overrides", mode="before")
    @classmethod
    def _dotted(cls, v: Any) -> Any:
        """Nested entries become dotted keys, later ones winning: ``--set
        env_overrides.reward.avg_mode=delta`` on a file with flat ``reward.*`` keys must add one
        key, not replace the whole reward section."""
        from mcec.config import flatten

        return flatten(v) if isinstance(v, dict) else v

    @field_validator("device")
    @classmethod
    def _device(cls, v: str) -> str:
        import torch

        try:
            torch.device(v)
        except (RuntimeError, ValueError):
            raise ValueError(f"{v!r} is not a torch device (cpu, cuda, cuda:1, mps, ...)") \
                from None
        return v

    @field_validator("warmup_controller")
    @classmethod
    def _controller(cls, v: str | None) -> str | None:
        from mcec.policies import registered

        if v is not None and v not in registered():
            raise ValueError(f"unknown controller {v!r} (known {sorted(registered())})")
        return v

    @model_validator(mode="after")
    def _on_policy(self) -> TrainConfig:
        if self.algo not in PPO_ALGOS:
            if self.action_mode != "velocity":
                raise ValueError(f"action_mode: {self.action_mode} needs algo mappo or ippo "
                                 f"(a categorical policy); {self.algo} acts in velocities")
            return self
        defaults = TrainConfig.model_construct()
        changed = [k for k in OFF_POLICY_OPTIONS if _get(self, k) != _get(defaults, k)]
        if self.features.kind != "raw" and not (self.features.kind == "set"
                                                and self.action_mode != "velocity"):
            changed.append("features.kind")
        if self.network.actor_head != "mlp":
            changed.append("network.actor_head")
        if changed:
            raise ValueError(f"algo {self.algo}: {', '.join(changed)}: options of the off-policy "
                             "trainer (maddpg, iddpg, matd3), which must stay at their "
                             "defaults here")
        clone = self.ppo.clone
        if clone is not None:
            if self.action_mode == "velocity":
                raise ValueError("ppo.clone: clones a heuristic's choices, so it needs "
                                 "action_mode target or job")
            from mcec.policies import registered

            if clone.controller not in registered():
                raise ValueError(f"ppo.clone.controller: unknown controller "
                                 f"{clone.controller!r} (known {sorted(registered())})")
        return self

    @model_validator(mode="after")
    def _features(self) -> TrainConfig:
        """The node features the networks need exist."""
        if self.network.actor_head == "pointer" and self.features.kind == "raw":
            raise ValueError("network.actor_head: pointer needs features.kind: egocentric or "
                             "set (it points at nodes)")
        lists = self.features.kind == "egocentric" or (
            self.features.kind == "set" and self.features.critic_view == "egocentric")
        if lists and self.features.k_nearest + self.features.k_neediest == 0:
            raise ValueError("features: k_nearest and k_neediest are both 0, so the egocentric "
                             "features list no node")
        if self.network.set_actor == "per_uav" and not self.set_networks:
            raise ValueError("network.set_actor: per_uav needs features.kind: set (the "
                             "fixed-length actors are one network per UAV already unless "
                             "network.share_parameters)")
        return self

    @model_validator(mode="after")
    def _guide(self) -> TrainConfig:
        """Some training envs play the actors."""
        if self.guided_envs and (self.warmup_controller is None
                                 or self.guided_envs >= self.num_envs):
            raise ValueError("guided_envs: needs a warmup_controller and must be below num_envs "
                             "(some envs must play the actors)")
        return self

    @model_validator(mode="after")
    def _set_losses(self) -> TrainConfig:
        """The set-network loss terms have the set critics and pointer they read."""
        if self.network.critic_readout == "target" and not self.set_critics:
            raise ValueError("network.critic_readout: target needs set critics (features.kind: "
                             "set, critic_view: same, critic features)")
        pointer_set = self.set_critics and self.network.actor_head == "pointer"
        if self.pointer_gradient == "expected" and not pointer_set:
            raise ValueError("pointer_gradient: expected needs features.kind: set with "
                             "critic_view: same and critic features, and network.actor_head: "
                             "pointer (it evaluates the set critic at every node's command)")
        if self.experimental.cql_alpha > 0 and not (
                pointer_set and self.network.pointer_mode == "straight_through"):
            raise ValueError("cql_alpha: needs features.kind: set with critic_view: same and "
                             "critic features, and network.actor_head: pointer with "
                             "pointer_mode: straight_through (its actions are node commands)")
        if self.prior_kl > 0 and not (self.set_networks and self.network.actor_head == "pointer"):
            raise ValueError("prior_kl: needs features.kind: set and network.actor_head: pointer "
                             "(it compares the pointer's softmax over the nodes)")
        return self

    @model_validator(mode="after")
    def _buffer(self) -> TrainConfig:
        """The replay buffer can reach the learning start."""
        need = max(self.batch_size, self.warmup_steps, self.num_envs)
        if self.buffer_size < need:
            raise ValueError(
                f"buffer_size: {self.buffer_size} can never reach the learning start "
                f"(max(batch_size, warmup_steps, num_envs) = {need}); nothing would be learned"
            )
        return self

    @property
    def played_episodes(self) -> int:
        """The episodes a run plays: ``episodes`` rounded up to whole rounds of ``num_envs``."""
        return -(-self.episodes // self.num_envs) * self.num_envs

    @property
    def uses_bssn_transforms(self) -> bool:
        """Whether the run needs the BSSN env config (the hover map or node features)."""
        return (self.hover_deadzone > 0 or self.features.kind != "raw"
                or self.warmup_controller is not None or self.experimental.node_shaping > 0)

    @property
    def critic_features(self) -> bool:
        """Whether the critics read the actors' features rather than raw observations."""
        centralized_state = self.critic_scope == "joint" and self.critic_input == "state"
        return self.features.kind != "raw" and self.features.critic and not centralized_state

    @property
    def set_critics(self) -> bool:
        """Whether the critics are :class:`mcec.algos.set_networks.SetCritic`."""
        return self.set_networks and self.critic_features and self.features.critic_view == "same"

    @property
    def set_networks(self) -> bool:
        """Whether the actors (and, with :attr:`critic_features`, the critics) are the set
        networks of :mod:`mcec.algos.set_networks`."""
        return self.features.kind == "set"

    @property
    def critic_scope(self) -> Literal["joint", "local"]:
        """IDDPG's and IPPO's critics see only their own agent; the others are centralized."""
        return "local" if self.algo in ("iddpg", "ippo") else "joint"

    @property
    def on_policy(self) -> bool:
        """Whether :class:`mcec.algos.ppo.PPOTrainer` trains this config (mappo, ippo)."""
        return self.algo in PPO_ALGOS

    @property
    def twin_critics(self) -> bool:
        return self.algo == "matd3"

    @property
    def actor_delay(self) -> int:
        """Critic updates per actor (and target) update."""
        return self.matd3.policy_delay if self.algo == "matd3" else 1

    @property
    def smoothing(self) -> bool:
        return self.algo == "matd3" and self.matd3.target_noise > 0

    @property
    def learning_starts(self) -> int:
        """Learning starts once the buffer holds this many transitions."""
        return max(self.batch_size, self.warmup_steps)


def _get(cfg: TrainConfig, dotted: str) -> Any:
    section, _, leaf = dotted.rpartition(".")
    return getattr(getattr(cfg, section) if section else cfg, leaf)


OFF_POLICY_OPTIONS = ("pointer_gradient", "prior_kl", "hover_deadzone",
                      "warmup_controller", "guided_envs", "hand_backward",
                      *(f"experimental.{k}" for k in ExperimentalConfig.model_fields))
"""TrainConfig fields (dotted within a section) that change the off-policy learner; mappo and
ippo refuse them."""
