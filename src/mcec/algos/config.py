"""The trainer's configuration: one frozen, validated model per axis (algorithm, networks, noise,
run), with the paper's Table 1 as defaults where the paper gives a value.

Values the paper leaves open are choices explained in each field's description and in
``docs/training.md``. Variants are parameters: ``algo="iddpg"`` is the MADDPG trainer with local
critics, ``algo="matd3"`` adds twin critics, delayed actor updates and target policy smoothing.
``algo="mappo"`` and ``"ippo"`` are the on-policy trainers of :mod:`mcec.algos.ppo`, built from
TorchRL's parts, with their own settings in ``ppo``.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, Strict, field_validator, model_validator

from mcec.algos.ppo_config import PPO_ALGOS, PPOConfig

Algo = Literal["maddpg", "iddpg", "matd3", "mappo", "ippo"]
CriticInput = Literal["joint-obs", "state"]


class _Frozen(BaseModel):
    # strict, as the env config: "8" or true for an int is an error, not a silent coercion
    model_config = ConfigDict(
        frozen=True, extra="forbid", allow_inf_nan=False, validate_default=True, strict=True
    )


Layers = Annotated[tuple[int, ...], Strict(False)]
"""Layer widths: YAML and JSON give lists, so the tuple is built from one."""


DEFAULT_PRIOR_WEIGHTS = {"dist": -1.0, "energy": -1.0, "team_closer": -1.0}
"""network.pointer_prior_weights by default: a soft nearest-neediest rule."""


class NetworkConfig(_Frozen):
    """Actor and critic MLPs (not in the paper; see docs/training.md 'Networks')."""

    actor_hidden: Layers = Field(
        (64, 64), description="Hidden widths of each actor mu_j. Two layers of 64 as in the "
        "original MADDPG (Lowe et al. 2017): on 2 CPU cores a 64-wide update is ~3x cheaper than "
        "a 256-wide one, which buys 3x more updates in the same wall time."
    )
    critic_hidden: Layers = Field(
        (64, 64), description="Hidden widths of each critic Q_j (same reasoning)."
    )
    activation: Literal["relu", "tanh", "elu", "leaky_relu"] = Field(
        "relu", description="Hidden activation; the actor's output is tanh (eq. 12's [-1, 1])."
    )
    share_parameters: bool = Field(
        False, description="One actor and one critic for all UAVs, with a one-hot agent id "
        "appended to their inputs (the paper has one network per UAV: False)."
    )
    set_actor: Literal["shared", "per_uav"] = Field(
        "shared", description="features.kind: set only. shared: one set actor for all UAVs, so "
        "a policy fits every N and M; UAVs on one spot with the same observation act alike, "
        "and without teammates in view (the paper's o_j) they fly as one stack. per_uav: one "
        "set actor per UAV (stacked weights, "
        "initialised apart, the same pointer prior), as the paper's one network per UAV: any "
        "N, this M only."
    )
    final_layer_init: float = Field(
        3e-3, gt=0, description="Output layers start uniform in +-this (DDPG, Lillicrap et al.)."
    )
    actor_head: Literal["mlp", "pointer"] = Field(
        "mlp", description="mlp: the action is tanh of the actor MLP's output (eq. 12). pointer "
        "(needs features.kind: egocentric or set): the horizontal velocity is sum_i "
        "softmax(logits / pointer_temperature)_i reach_i over the listed nodes' reach commands "
        "(every node with set), z a tanh unit; a one-hot softmax flies to node i and stops on "
        "it (mcec.algos.networks.Actor, mcec.algos.set_networks.SetActor)."
    )
    pointer_temperature: float = Field(
        1.0, gt=0, description="Softmax temperature of the pointer head's logits."
    )
    pointer_mode: Literal["soft", "straight_through"] = Field(
        "soft", description="soft: the velocity is the softmax mixture of reach commands. "
        "straight_through: the executed velocity is the reach command of the argmax node, so "
        "the UAV stops exactly on it, and the actor's gradient is the softmax's (the "
        "straight-through estimator, as MADDPG's Gumbel-softmax for discrete actions). A soft "
        "mixture hovers only when one node has ~90 % of the weight (the hover dead-zone 0.1)."
    )
    pointer_prior: float = Field(
        1.0, ge=0, description="features.kind: set with the pointer head: the learned linear "
        "term of each node's logit starts at this times pointer_prior_weights; by default -this "
        "on its distance / L, its energy / E_cap and 'a teammate is nearer' "
        "(mcec.algos.set_networks.SetActor), a soft nearest-neediest rule; 0 starts from a "
        "uniform softmax, which flies every UAV to the nodes' centroid. "
        "The straight-through argmax does not depend on the scale, the gradient does: at 10 "
        "the softmax saturates and the actor barely learns (docs/training.md)."
    )
    pointer_prior_weights: dict[str, float] = Field(
        default_factory=lambda: dict(DEFAULT_PRIOR_WEIGHTS), description="The shape of that "
        "linear term: its starting weight on each named node feature "
        "(mcec.algos.features.SET_NODE_FEATURES), times pointer_prior; unnamed features start "
        "at 0. The default is the soft nearest-neediest rule; configs/train/maddpg-set-charge.yaml "
        "adds 'charging' (stay on the node being charged until it is full) and weighs energy "
        "8x distance."
    )
    set_embed: Layers = Field(
        (32,), min_length=1, description="features.kind: set only: widths of the shared "
        "per-node and per-teammate encoders (mcec.algos.set_networks). One layer of 32: a node "
        "token has 11 features, and every update encodes M x batch x N tokens (30,720 for the "
        "paper preset), so the encoder's width sets the update's cost."
    )
    critic_readout: Literal["pool", "target"] = Field(
        "pool", description="Set critics: what the value reads of the nodes. pool: the mean and "
        "maximum of the node embeddings, the same for every action. target: also the "
        "embedding of the node the action flies to, sum_i softmax_i(-||a_xy - c_i||^2 / s^2) "
        "e_i over the nodes' commands c_i (s = critic_readout_scale): with pooling alone the "
        "critic cannot tell which node a command goes to, and so not what that node needs."
    )
    critic_readout_scale: float = Field(
        0.05, gt=0, description="s of critic_readout: target, in action units. Commands toward "
        "two far nodes 10 degrees apart differ by 0.17; exploration noise is 0.05-0.1."
    )

    @model_validator(mode="after")
    def _widths(self) -> NetworkConfig:
        for name in ("actor_hidden", "critic_hidden", "set_embed"):
            if any(w <= 0 for w in getattr(self, name)):
                raise ValueError(f"{name}: every width must be positive")
        if not self.critic_hidden:
            # The critic's action branch joins at its first hidden layer: without one it would
            # ignore the actions (and the actor would get no gradient).
            raise ValueError("critic_hidden: needs at least one hidden layer")
        from mcec.algos.features import SET_NODE_FEATURES

        unknown = sorted(set(self.pointer_prior_weights) - set(SET_NODE_FEATURES))
        if unknown:
            raise ValueError(f"pointer_prior_weights: unknown node feature(s) {unknown}; "
                             f"known: {', '.join(SET_NODE_FEATURES)}")
        return self


class NoiseConfig(_Frozen):
    """Exploration noise xi of eq. (16), annealed linearly over env steps."""

    kind: Literal["gaussian", "ou"] = Field(
        "gaussian", description="Gaussian (TD3's choice) or Ornstein-Uhlenbeck (DDPG's)."
    )
    sigma_start: float = Field(0.3, ge=0, le=10, description="Noise scale at the first step "
                               "(actions lie in [-1, 1]).")
    sigma_end: float = Field(0.05, ge=0, le=10, description="Noise scale after the annealing.")
    anneal_fraction: float = Field(
        0.5, gt=0, le=1, description="Fraction of the training budget over which sigma anneals."
    )
    ou_theta: float = Field(0.15, ge=0, description="OU mean reversion per step.")


class FeatureConfig(_Frozen):
    """What the actors (and critics) read: the raw observation, or egocentric sorted node
    features computed from it (:class:`mcec.algos.features.NodeFeatures`; BSSN envs only)."""

    kind: Literal["raw", "egocentric", "set"] = Field(
        "raw", description="raw: the observation as the env gives it (eq. 11). egocentric: the "
        "k nearest and k neediest nodes, sorted, each as (reach command, offset, distance, "
        "energy, age), so that 'fly to the neediest nearby node and stop' is a simple function "
        "of the input; the buffer still stores raw observations. set: every node and teammate "
        "as a token of a shared encoder with mean and max pooling (mcec.algos.set_networks); "
        "no weight depends on N or M and all UAVs share the networks, so a policy trained on "
        "one network size runs on others (docs/beyond.md); k_nearest and k_neediest unused."
    )
    energy_estimate: bool = Field(
        False, description="egocentric and set: a node's energy feature is its reading less "
        "the middle of the consumption range for every slot since the reading, at least 0: "
        "the estimate the heuristics use under information.model local (docs/model.md). "
        "False: the reading as observed. With observation.global_nodes every age is 0 and "
        "both are the same; a node never sensed reads 0 either way."
    )
    k_nearest: int = Field(4, ge=0, description="Nearest nodes listed, nearest first.")
    k_neediest: int = Field(4, ge=0, description="Lowest-energy live nodes listed, lowest first.")
    critic: bool = Field(
        True, description="Centralized (joint-obs) and local critics read each agent's features "
        "instead of its raw observation; critic_input=state critics read the state either way."
    )
    critic_view: Literal["same", "egocentric"] = Field(
        "same", description="kind: set only: same gives the critics the set view (set "
        "critics); egocentric gives them the k_nearest + k_neediest listed nodes (fixed-length "
        "critics, whose first layer sees each listed node's reach command next to the action). "
        "Only the actor has to run on other N and M; the critics are needed in training only."
    )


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
        "joint-obs", description="Centralized critics read the joint observation O (eq. 20) or "
        "the global state (eqs. 8-10). Ignored by iddpg."
    )
    actor_lr: float = Field(1e-4, gt=0, le=1, description="alpha (Table 1).")
    critic_lr: float = Field(1e-3, gt=0, le=1, description="beta (Table 1).")
    gamma: float = Field(0.95, ge=0, lt=1, description="Discount factor (Table 1).")
    n_step: int = Field(
        1, ge=1, le=32, description="Steps per stored transition: the target bootstraps after "
        "n steps, z = s sum_{k<h} gamma^k r_{t+k} + gamma^h (1 - terminated) Q'(O_{t+h}, ...), "
        "h = n or fewer where the episode ended first (mcec.algos.nstep). 1 is eq. 22; 3 and 5 "
        "are the values of Rainbow and D4PG."
    )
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
    reward_scale: float = Field(1.0, gt=0, le=1e6, description="Rewards are multiplied by this "
                                "in eq. 22.")
    bc_alpha: float | None = Field(
        None, gt=0, description="TD3+BC (Fujimoto & Gu 2021): the actor maximises lambda Q_j - "
        "||mu_j(o_j) - a_j||^2 over the buffer's actions a_j, lambda = bc_alpha / mean |Q_j| "
        "(2.5 in that paper). With warmup_controller and guided_envs the buffer holds the "
        "heuristic's actions, so this pulls the actors toward it where the critic is unsure. "
        "null: eq. 24 alone."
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
    cql_alpha: float = Field(
        0.0, ge=0, description="Conservative critics over the nodes (CQL(H), Kumar et al. 2020, "
        "for a discrete choice): the critic loss adds alpha (logsumexp_i Q_j(o, c_i, a_-j) - "
        "Q_j(o, a)) over the commands c_i toward every live node, the other action components "
        "the buffer's. It pushes down the values of moves the buffer does not hold, which a "
        "critic can rank above charging (scripts/probe_critic.py measures it). Needs "
        "features.kind: set, the pointer head with pointer_mode: straight_through and set "
        "critics; 0 disables it."
    )
    prior_kl: float = Field(
        0.0, ge=0, description="Anchor the pointer to its untrained start: the actor loss adds "
        "this times KL(pi || pi_0) between the softmax over the nodes and that of the actor as "
        "initialised (a frozen copy; KL-regularised RL toward a behaviour prior, as Tirumala et "
        "al. 2020). The policy then leaves the prior's choice only where the critic's gain "
        "outweighs it. Needs features.kind: set and the pointer head; 0 disables it."
    )
    critic_warmup_updates: int = Field(
        0, ge=0, description="Updates at the start of learning that train the critics (and "
        "soft-update their targets) without moving the actors. A fresh critic's action-gradients "
        "are noise; with a good initial actor (the pointer prior) or a heuristic's buffer, the "
        "actor would follow that noise away from where it started before the critic has "
        "learned anything."
    )
    policy_delay: int = Field(2, ge=1, description="matd3: critic updates per actor update.")
    target_noise: float = Field(0.2, ge=0, description="matd3: std of target smoothing noise.")
    target_noise_clip: float = Field(0.5, ge=0, description="matd3: clip of that noise.")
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
    node_shaping: float = Field(
        0.0, ge=0, description="Weight w of a potential-based shaping term the trainer adds to "
        "each UAV's stored reward, w (gamma Phi(o') - Phi(o)) with Phi(o) = -(distance / L to the "
        "nearest live node observed below node_shaping_full). Potential-based shaping (Ng et al. "
        "1999) leaves the optimal policies unchanged and gives the approach to a node the dense "
        "signal that charging alone lacks. The env's reward and the logged rewards are "
        "untouched. BSSN only."
    )
    node_shaping_full: float = Field(
        0.9, gt=0, le=1, description="Nodes at or above this energy fraction do not attract "
        "the shaping potential."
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
        "(actor_hidden, critic_hidden, activation, share_parameters), eval_*, checkpoint_*, "
        "keep_checkpoints, keep_best, tensorboard, device, torch_threads and env_overrides; the "
        "replay, noise and update-ratio fields are unused, and the options that change the "
        "off-policy learner are refused."
    )
    features: FeatureConfig = FeatureConfig()
    network: NetworkConfig = NetworkConfig()
    noise: NoiseConfig = NoiseConfig()
    eval_interval: int = Field(
        200, ge=0, description="Episodes between deterministic evaluations (0: only at the end)."
    )
    eval_episodes: int = Field(
        16, gt=0, description="Held-out episodes per periodic evaluation, on the validation "
        "block of evaluation seeds (mcec.evaluation.VALIDATION_START on), never the first ones "
        "that `mcec evaluate --seeds N` reports; training seeds stay below all of them."
    )
    checkpoint_interval: int = Field(
        100, ge=0, description="Episodes between checkpoints (0: only at the end)."
    )
    keep_checkpoints: int = Field(2, ge=1, description="How many recent checkpoints to keep.")
    keep_best: bool = Field(
        False, description="After each periodic evaluation on the validation seeds, write "
        "checkpoints/best.pt when it beats every earlier one (survival rate, then average "
        "residual energy; episode reward on other envs). `mcec evaluate --policy RUN` and the "
        "sweep runner then evaluate best.pt: model selection on validation seeds, never on the "
        "reporting seeds."
    )
    save_buffer: bool = Field(
        True, description="Store the replay buffer in checkpoints (needed for an exact resume)."
    )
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
    env_overrides: dict[str, Any] = Field(
        default_factory=dict, description="Dotted env overrides the run applies on top of the "
        "preset (e.g. observation.see_teammates); stored in the resolved config."
    )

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
        changed = [k for k in OFF_POLICY_OPTIONS if getattr(self, k) != getattr(defaults, k)]
        if self.features.kind != "raw" and not (self.features.kind == "set"
                                                and self.action_mode != "velocity"):
            changed.append("features.kind")
        if self.network.actor_head != "mlp":
            changed.append("network.actor_head")
        if changed:
            raise ValueError(f"algo {self.algo}: {', '.join(changed)}: options of the off-policy "
                             "trainer (maddpg, iddpg, matd3), which must stay at their "
                             "defaults here")
        return self

    @model_validator(mode="after")
    def _buffer(self) -> TrainConfig:
        if self.network.actor_head == "pointer" and self.features.kind == "raw":
            raise ValueError("network.actor_head: pointer needs features.kind: egocentric or "
                             "set (it points at nodes)")
        lists = self.features.kind == "egocentric" or (
            self.features.kind == "set" and self.features.critic_view == "egocentric")
        if lists and self.features.k_nearest + self.features.k_neediest == 0:
            raise ValueError("features: k_nearest and k_neediest are both 0, so the egocentric "
                             "features list no node")
        if self.guided_envs and (self.warmup_controller is None
                                 or self.guided_envs >= self.num_envs):
            raise ValueError("guided_envs: needs a warmup_controller and must be below num_envs "
                             "(some envs must play the actors)")
        if self.network.critic_readout == "target" and not self.set_critics:
            raise ValueError("network.critic_readout: target needs set critics (features.kind: "
                             "set, critic_view: same, critic features)")
        pointer_set = self.set_critics and self.network.actor_head == "pointer"
        if self.pointer_gradient == "expected" and not pointer_set:
            raise ValueError("pointer_gradient: expected needs features.kind: set with "
                             "critic_view: same and critic features, and network.actor_head: "
                             "pointer (it evaluates the set critic at every node's command)")
        if self.cql_alpha > 0 and not (
                pointer_set and self.network.pointer_mode == "straight_through"):
            raise ValueError("cql_alpha: needs features.kind: set with critic_view: same and "
                             "critic features, and network.actor_head: pointer with "
                             "pointer_mode: straight_through (its actions are node commands)")
        if self.prior_kl > 0 and not (self.set_networks and self.network.actor_head == "pointer"):
            raise ValueError("prior_kl: needs features.kind: set and network.actor_head: pointer "
                             "(it compares the pointer's softmax over the nodes)")
        if self.network.set_actor == "per_uav" and not self.set_networks:
            raise ValueError("network.set_actor: per_uav needs features.kind: set (the "
                             "fixed-length actors are one network per UAV already unless "
                             "network.share_parameters)")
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
                or self.warmup_controller is not None or self.node_shaping > 0)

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
        return self.policy_delay if self.algo == "matd3" else 1

    @property
    def smoothing(self) -> bool:
        return self.algo == "matd3" and self.target_noise > 0

    @property
    def learning_starts(self) -> int:
        """Learning starts once the buffer holds this many transitions."""
        return max(self.batch_size, self.warmup_steps)


OFF_POLICY_OPTIONS = ("critic_input", "n_step", "bc_alpha", "pointer_gradient", "cql_alpha",
                      "prior_kl", "critic_warmup_updates", "hover_deadzone",
                      "warmup_controller", "guided_envs", "node_shaping", "hand_backward")
"""TrainConfig fields that change the off-policy learner; mappo and ippo refuse them."""
