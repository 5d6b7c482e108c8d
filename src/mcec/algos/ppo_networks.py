"""The networks of MAPPO and IPPO (:mod:`mcec.algos.ppo`): TorchRL's ``MultiAgentMLP`` actor with
a state-independent scale, and its deterministic view for evaluation."""

from __future__ import annotations

import torch
from tensordict.nn import AddStateIndependentNormalScale
from torch import nn
from torchrl.modules import MultiAgentMLP

from mcec.algos.config import TrainConfig
from mcec.algos.vecenv import AgentSpec

ACTIVATIONS: dict[str, type[nn.Module]] = {"relu": nn.ReLU, "tanh": nn.Tanh, "elu": nn.ELU,
                                           "leaky_relu": nn.LeakyReLU}


def actor_net(cfg: TrainConfig, spec: AgentSpec) -> nn.Sequential:
    """The policy's network: (..., M, obs_dim) -> (loc, scale), each (..., M, act_dim); with
    target actions, -> logits (..., M, K), K = ``spec.act_dim`` choices."""
    hidden = list(cfg.network.actor_hidden)
    if cfg.action_mode == "target":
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


class DeterministicActor(nn.Module):
    """The trained policy without its noise, behind the off-policy actors' interface:
    (M, B, obs_dim) -> (M, B, act_dim), the TanhNormal's location mapped into the action box."""

    def __init__(self, net: nn.Sequential, low: torch.Tensor, high: torch.Tensor) -> None:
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
                        high: float = 1.0) -> DeterministicActor:
    """An untrained :class:`DeterministicActor` of ``cfg``'s widths, for loading weights into."""
    lo, hi = torch.full((spec.act_dim,), low), torch.full((spec.act_dim,), high)
    return DeterministicActor(actor_net(cfg, spec), lo, hi)
