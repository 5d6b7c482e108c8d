"""The networks of MAPPO and IPPO (:mod:`mcec.algos.ppo`): TorchRL's ``MultiAgentMLP`` actor with
a state-independent scale, and its deterministic view for evaluation; for target and job
actions with ``features.kind: set``, :class:`NodeScorer`, which gives every node a logit from
one shared network."""

from __future__ import annotations

import torch
from tensordict.nn import AddStateIndependentNormalScale
from torch import nn
from torchrl.modules import MultiAgentMLP

from mcec.algos.config import TrainConfig
from mcec.algos.features import SET_NODE_FEATURES, TEAM_FEATURES, NodeFeatures
from mcec.algos.vecenv import AgentSpec
from mcec.config import EnvConfig
from mcec.sim.observation import HEAD_DEPOT

ACTIVATIONS: dict[str, type[nn.Module]] = {"relu": nn.ReLU, "tanh": nn.Tanh, "elu": nn.ELU,
                                           "leaky_relu": nn.LeakyReLU}


class NodeScorer(nn.Module):
    """Target logits from the set view of the observation: (..., M, obs_dim) -> (..., M, K),
    K = N nodes + D depots + 1 (stay), every UAV with the same weights.

    A UAV's context is an MLP of its own entries (position, battery, nearest depot) and of the
    mean and maximum of its teammates' :data:`~mcec.algos.features.TEAM_FEATURES`. Node k's
    logit is a shared MLP of node k's :data:`~mcec.algos.features.SET_NODE_FEATURES` (offset,
    distance, energy, age, dead, nearest teammate) next to that context, the pointer of Vinyals
    et al. 2015 with a concatenation score; the depots' and stay's logits are a linear map of the
    context. Both output layers start at zero, so the untrained policy is uniform over the
    available choices. No weight depends on N.
    """

    def __init__(self, features: NodeFeatures, num_depots: int, hidden: list[int],
                 activation: type[nn.Module]) -> None:
        super().__init__()
        self.features = features
        width = hidden[-1]
        ctx_in = HEAD_DEPOT + 2 * len(TEAM_FEATURES)
        self.context = _mlp(ctx_in, hidden, activation)
        self.node = nn.Sequential(_mlp(len(SET_NODE_FEATURES) + width, hidden, activation),
                                  nn.Linear(width, 1))
        self.rest = nn.Linear(width, num_depots + 1)
        for head in (self.node[-1], self.rest):
            assert isinstance(head, nn.Linear)
            nn.init.zeros_(head.weight)
            nn.init.zeros_(head.bias)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        own, nodes, mates = self.features.set_view(obs)
        if mates.shape[-2]:
            pooled = torch.cat([mates.mean(dim=-2), mates.amax(dim=-2)], dim=-1)
        else:
            pooled = own.new_zeros((*own.shape[:-1], 2 * len(TEAM_FEATURES)))
        ctx = self.context(torch.cat([own, pooled], dim=-1))  # (..., width)
        tokens = torch.cat([nodes, ctx.unsqueeze(-2).expand(*nodes.shape[:-1], -1)], dim=-1)
        return torch.cat([self.node(tokens).squeeze(-1), self.rest(ctx)], dim=-1)


def _mlp(n_in: int, hidden: list[int], activation: type[nn.Module]) -> nn.Sequential:
    layers: list[nn.Module] = []
    for width in hidden:
        layers += [nn.Linear(n_in, width), activation()]
        n_in = width
    return nn.Sequential(*layers)


def actor_net(cfg: TrainConfig, spec: AgentSpec, env_cfg: EnvConfig | None = None) -> nn.Module:
    """The policy's network: (..., M, obs_dim) -> (loc, scale), each (..., M, act_dim); with
    target or job actions, -> logits (..., M, K), K = ``spec.act_dim`` choices: a
    :class:`NodeScorer` with ``features.kind: set`` (which needs ``env_cfg``), else an MLP."""
    hidden = list(cfg.network.actor_hidden)
    if cfg.action_mode != "velocity" and cfg.features.kind == "set":
        if env_cfg is None:
            raise ValueError("features.kind: set needs the BSSN env config (its observation "
                             "layout)")
        feats = NodeFeatures.for_env(env_cfg, 0, 0, energy_estimate=cfg.features.energy_estimate)
        return NodeScorer(feats, len(env_cfg.depot_positions), hidden,
                          ACTIVATIONS[cfg.network.activation])
    if cfg.action_mode != "velocity":
        return nn.Sequential(
            MultiAgentMLP(spec.obs_dim, spec.act_dim, spec.num_agents, centralized=False,
                          share_params=cfg.network.share_parameters, depth=len(hidden),
                          num_cells=hidden,
                          activation_class=ACTIVATIONS[cfg.network.activation]))
    return nn.Sequential(
        MultiAgentMLP(spec.obs_dim, spec.act_dim, spec.num_agents, centralized=False,
                      share_params=cfg.network.share_parameters, depth=len(hidden),
                      num_cells=hidden, activation_class=ACTIVATIONS[cfg.network.activation]),
        AddStateIndependentNormalScale((spec.num_agents, spec.act_dim),
                                       init_value=cfg.ppo.init_log_std))


class StateCritic(nn.Module):
    """MAPPO's critic on the global state (``critic_input: state``): (..., state_dim) ->
    (..., M, 1), one value per UAV, each from its own MLP (one shared with
    ``network.share_parameters``) over the same state, eqs. (8)-(10) plus the node map and the
    elapsed fraction (:func:`mcec.sim.observation.global_state`). Yu et al. 2022 give the
    critic the environment state rather than the concatenated observations."""

    def __init__(self, state_dim: int, num_agents: int, hidden: list[int], share: bool,
                 activation: type[nn.Module]) -> None:
        super().__init__()
        self.num_agents = num_agents
        self.mlp = MultiAgentMLP(state_dim, 1, num_agents, centralized=False, share_params=share,
                                 depth=len(hidden), num_cells=hidden,
                                 activation_class=activation)

    def forward(self, state: torch.Tensor) -> torch.Tensor:
        per_agent = state.unsqueeze(-2).expand(*state.shape[:-1], self.num_agents, -1)
        return self.mlp(per_agent)


def critic_net(cfg: TrainConfig, spec: AgentSpec) -> tuple[nn.Module, str | tuple[str, str]]:
    """The value network and the key it reads: MAPPO's reads the joint observation (a
    centralised :class:`~torchrl.modules.MultiAgentMLP`) or, with ``critic_input: state``, the
    global state (:class:`StateCritic`); IPPO's reads its UAV's own observation."""
    hidden, act = list(cfg.network.critic_hidden), ACTIVATIONS[cfg.network.activation]
    share = cfg.network.share_parameters
    if cfg.critic_scope == "joint" and cfg.critic_input == "state":
        return StateCritic(spec.state_dim, spec.num_agents, hidden, share, act), "state"
    net = MultiAgentMLP(spec.obs_dim, 1, spec.num_agents, centralized=cfg.critic_scope == "joint",
                        share_params=share, depth=len(hidden), num_cells=hidden,
                        activation_class=act)
    return net, ("agents", "observation")


class DeterministicActor(nn.Module):
    """The trained policy without its noise, behind the off-policy actors' interface:
    (M, B, obs_dim) -> (M, B, act_dim), the TanhNormal's location mapped into the action box."""

    def __init__(self, net: nn.Module, low: torch.Tensor, high: torch.Tensor) -> None:
        super().__init__()
        self.net = net
        self.register_buffer("low", low)
        self.register_buffer("high", high)

    low: torch.Tensor
    high: torch.Tensor

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        loc, _ = self.net(x.transpose(0, 1))
        a = self.low + (torch.tanh(loc) + 1.0) * (self.high - self.low) / 2.0
        return a.transpose(0, 1)


def deterministic_actor(cfg: TrainConfig, spec: AgentSpec, low: float = -1.0,
                        high: float = 1.0, env_cfg: EnvConfig | None = None
                        ) -> DeterministicActor:
    """An untrained :class:`DeterministicActor` of ``cfg``'s widths, for loading weights into."""
    lo, hi = torch.full((spec.act_dim,), low), torch.full((spec.act_dim,), high)
    return DeterministicActor(actor_net(cfg, spec, env_cfg), lo, hi)
