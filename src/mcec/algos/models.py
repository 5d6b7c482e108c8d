"""Build a run's actor and critic from its :class:`~mcec.algos.config.TrainConfig`: the
fixed-length networks of :mod:`mcec.algos.networks`, or with ``features.kind: set`` the set
networks of :mod:`mcec.algos.set_networks`. The learner and :func:`mcec.algos.load_policy` both
build through here, so a loaded actor is the trainer's."""

from __future__ import annotations

import torch
from torch import nn

from mcec.algos.config import TrainConfig
from mcec.algos.features import NodeFeatures
from mcec.algos.networks import Actor, Critic
from mcec.algos.set_networks import SetActor, SetCritic
from mcec.algos.vecenv import AgentSpec

AnyActor = Actor | SetActor

CRITIC_READOUT_SCALE = 0.05
"""s of ``network.critic_readout: target``, in action units (commands toward two far nodes 10
degrees apart differ by 0.17; exploration noise is 0.05-0.1)."""


def make_actor(cfg: TrainConfig, spec: AgentSpec, features: NodeFeatures | None,
               generator: torch.Generator) -> AnyActor:
    """mu_j for every UAV: (M, B, obs_dim) -> (M, B, act_dim)."""
    net = cfg.network
    if cfg.set_networks:
        assert features is not None, "features.kind: set needs the node features"
        return SetActor(features, spec.act_dim, net.actor_hidden, net.set_embed,
                        activation=net.activation, final_init=net.final_layer_init,
                        generator=generator, head=net.actor_head,
                        prior=net.pointer_prior,
                        prior_weights=net.pointer_prior_weights,
                        straight_through=net.pointer_mode == "straight_through",
                        hover=cfg.hover_deadzone,
                        groups=spec.num_agents if net.set_actor == "per_uav" else 1)
    return Actor(spec.num_agents, spec.obs_dim, spec.act_dim, net.actor_hidden,
                 shared=net.share_parameters, activation=net.activation,
                 final_init=net.final_layer_init, generator=generator, features=features,
                 head=net.actor_head,
                 straight_through=net.pointer_mode == "straight_through",
                 hover=cfg.hover_deadzone)


def make_critic(cfg: TrainConfig, spec: AgentSpec, features: NodeFeatures | None,
                generator: torch.Generator) -> nn.Module:
    """Q_j for every UAV with K = 1 or 2 heads: ``critic(x, a)`` -> (K, M, B); the inputs are
    :meth:`mcec.algos.learner.Learner.critic_input`'s. ``features``: what the critics read
    (the set view for set critics, the listed rows for fixed-length ones; None: raw)."""
    net, m, a = cfg.network, spec.num_agents, spec.act_dim
    heads = 2 if cfg.twin_critics else 1
    if cfg.set_critics:
        assert features is not None
        return SetCritic(m, features, a, net.critic_hidden, net.set_embed, heads=heads,
                         scope=cfg.critic_scope, activation=net.activation,
                         final_init=net.final_layer_init, generator=generator,
                         readout_scale=(CRITIC_READOUT_SCALE
                                        if net.critic_readout == "target" else None),
                         hover=cfg.hover_deadzone)
    obs_in = features.out_dim if features is not None else spec.obs_dim
    if cfg.critic_scope == "local":
        x_dim, a_dim = obs_in, a
    elif cfg.critic_input == "state":
        x_dim, a_dim = spec.state_dim, m * a
    else:
        x_dim, a_dim = m * obs_in, m * a
    return Critic(m, x_dim, a_dim, net.critic_hidden, heads=heads, shared=net.share_parameters,
                  activation=net.activation, final_init=net.final_layer_init,
                  generator=generator)
