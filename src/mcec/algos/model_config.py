"""The settings of the trainer's networks, exploration noise and input features:
``TrainConfig.network``, ``.noise`` and ``.features`` (:mod:`mcec.algos.config`)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, Strict, model_validator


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
        "softmax(logits)_i reach_i over the listed nodes' reach commands "
        "(every node with set), z a tanh unit; a one-hot softmax flies to node i and stops on "
        "it (mcec.algos.networks.Actor, mcec.algos.set_networks.SetActor)."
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
        "e_i over the nodes' commands c_i (s = 0.05 action units; commands toward two far "
        "nodes 10 degrees apart differ by 0.17): with pooling alone the critic cannot tell "
        "which node a command goes to, and so not what that node needs."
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
        "gaussian", description="Gaussian (TD3's choice) or Ornstein-Uhlenbeck (DDPG's, "
        "mean reversion theta = 0.15 per step)."
    )
    sigma_start: float = Field(0.3, ge=0, le=10, description="Noise scale at the first step "
                               "(actions lie in [-1, 1]).")
    sigma_end: float = Field(0.05, ge=0, le=10, description="Noise scale after the annealing.")
    anneal_fraction: float = Field(
        0.5, gt=0, le=1, description="Fraction of the training budget over which sigma anneals."
    )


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


class MATD3Config(_Frozen):
    """MATD3's settings (Fujimoto et al. 2018, TD3, per agent): read only by ``algo: matd3``.
    The flat spellings (``policy_delay``, ``target_noise``, ``target_noise_clip``) are read into
    this section (:data:`mcec.config.legacy.MOVED`)."""

    policy_delay: int = Field(2, ge=1, description="Critic updates per actor update.")
    target_noise: float = Field(0.2, ge=0, description="Std of the target smoothing noise.")
    target_noise_clip: float = Field(0.5, ge=0, description="Clip of that noise.")


class EvaluationConfig(_Frozen):
    """Periodic validation during training. Flat spellings ``eval_interval``,
    ``eval_episodes`` and ``keep_best`` are read into this section."""

    interval: int = Field(
        200, ge=0, description="Episodes between deterministic evaluations (0: only at the end)."
    )
    episodes: int = Field(
        16, gt=0, description="Held-out episodes per periodic evaluation, on the validation "
        "block of evaluation seeds (mcec.evaluation.VALIDATION_START on), never the first ones "
        "that `mcec evaluate --seeds N` reports; training seeds stay below all of them."
    )
    keep_best: bool = Field(
        False, description="After each periodic evaluation on the validation seeds, write "
        "checkpoints/best.pt when it beats every earlier one (survival rate, then average "
        "residual energy; episode reward on other envs). `mcec evaluate --policy RUN` and the "
        "sweep runner then evaluate best.pt: model selection on validation seeds, never on the "
        "reporting seeds."
    )


class CheckpointConfig(_Frozen):
    """Checkpoints during training (written atomically, mcec.algos.checkpoint). Flat spellings
    ``checkpoint_interval``, ``keep_checkpoints`` and ``save_buffer`` are read into this
    section."""

    interval: int = Field(
        100, ge=0, description="Episodes between checkpoints (0: only at the end)."
    )
    keep: int = Field(2, ge=1, description="How many recent checkpoints to keep.")
    save_buffer: bool = Field(
        True, description="Store the replay buffer in checkpoints (needed for an exact resume)."
    )


class ExperimentalConfig(_Frozen):
    """Options of the off-policy learner kept for the results in docs/lab-log.md that rest on
    them (n-step targets, TD3+BC, conservative critics, critic-only warm-up, node shaping); no
    shipped configuration sets them. ``TrainConfig(n_step=3)`` and the other flat spellings are
    read into this section (:data:`mcec.config.legacy.MOVED`)."""

    n_step: int = Field(
        1, ge=1, le=32, description="Steps per stored transition: the target bootstraps after "
        "n steps, z = sum_{k<h} gamma^k r_{t+k} + gamma^h (1 - terminated) Q'(O_{t+h}, ...), "
        "h = n or fewer where the episode ended first (mcec.algos.nstep). 1 is eq. 22; 3 and 5 "
        "are the values of Rainbow and D4PG."
    )
    bc_alpha: float | None = Field(
        None, gt=0, description="TD3+BC (Fujimoto & Gu 2021): the actor maximises lambda Q_j - "
        "||mu_j(o_j) - a_j||^2 over the buffer's actions a_j, lambda = bc_alpha / mean |Q_j| "
        "(2.5 in that paper). With warmup_controller and guided_envs the buffer holds the "
        "heuristic's actions, so this pulls the actors toward it where the critic is unsure. "
        "null: eq. 24 alone."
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
    critic_warmup_updates: int = Field(
        0, ge=0, description="Updates at the start of learning that train the critics (and "
        "soft-update their targets) without moving the actors. A fresh critic's action-gradients "
        "are noise; with a good initial actor (the pointer prior) or a heuristic's buffer, the "
        "actor would follow that noise away from where it started before the critic has "
        "learned anything."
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
