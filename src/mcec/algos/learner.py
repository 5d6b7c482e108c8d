"""The MADDPG / IDDPG / MATD3 update (section 4.2, Algorithm 1 lines 16-28) for all agents at once.

One implementation; the variants are parameters of :class:`~mcec.algos.config.TrainConfig`:

- ``maddpg``: centralized critics Q_j(O, A) (eqs. 20-22) or Q_j(s, A), decentralized actors
  (eq. 24).
- ``iddpg``: the same update with local critics Q_j(o_j, a_j) (eqs. 17-19 per UAV).
- ``matd3``: twin critics (the target takes their minimum), target policy smoothing clipped to
  the action bounds, and actor and target updates every ``matd3.policy_delay`` critic updates.

The loss variants (the pointer's gradient, the prior anchor, the conservative critic penalty)
are objects of :mod:`mcec.algos.objectives`, chosen at construction.
"""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
import torch
from numpy.typing import NDArray
from torch import Tensor, nn
from torch.nn.modules import module as _module

from mcec.algos import backprop
from mcec.algos import flat as flat_mod
from mcec.algos.buffer import Batch
from mcec.algos.config import TrainConfig
from mcec.algos.features import NodeFeatures
from mcec.algos.flat import FlatNet, fused_adam_applies
from mcec.algos.models import AnyActor, make_actor, make_critic
from mcec.algos.networks import Actor, Critic
from mcec.algos.objectives import ActorObjective, actor_objective, actor_terms, critic_terms
from mcec.algos.vecenv import AgentSpec


def clip_grad_per_network(params: list[nn.Parameter], max_norm: float) -> Tensor:
    """Clip the gradient norm of each stacked network (dim 0 of every parameter) separately,
    as ``clip_grad_norm_`` would on M separate modules; returns the (G,) pre-clip norms. When the
    leading dims differ (networks that share a part), all of them are clipped as one."""
    grads = [p.grad for p in params if p.grad is not None]
    if len({g.shape[0] for g in grads}) > 1:  # parts shared by the stacked networks (set critic)
        grads = [g.unsqueeze(0) for g in grads]  # one network, as clip_grad_norm_ on a module
    # the norm of the per-parameter norms, as clip_grad_norm_ computes it: one reduction per
    # parameter and one multiply for all of them
    norm = torch.linalg.vector_norm(torch.stack(
        [torch.linalg.vector_norm(g, dim=_DIMS[g.dim()]) for g in grads]), dim=0)
    # min(1, max_norm / (norm + 1e-6)) with the ops `max_norm / tensor` runs, in place
    scale = norm.add(1e-6).reciprocal_().mul_(max_norm).clamp_(max=1.0)
    views = {d: scale.view(_VIEWS[d]) for d in {g.dim() for g in grads}}
    for g in grads:  # a few tensors per network: the public in-place product
        g.mul_(views[g.dim()])
    return norm


_DIMS = {d: tuple(range(1, d)) for d in range(2, 9)}
_VIEWS = {d: (-1, *([1] * (d - 1))) for d in range(2, 9)}


def _drop_grads(params: list[nn.Parameter]) -> None:
    """``zero_grad(set_to_none=True)`` without ``Optimizer.zero_grad``'s profiler scope and
    bookkeeping, which cost more than the assignments themselves."""
    for p in params:
        p.grad = None


class Learner:
    """Actors, critics, their targets and optimizers for M agents, updated as one batch.

    Args:
        cfg: the training configuration.
        spec: agent count and dimensions.
        generator: CPU ``torch.Generator`` for initialisation, minibatch sampling and target
            smoothing; the learner owns it from then on.
        features: the actors' input transform, required when ``cfg.features.kind`` is not
            ``raw`` (:meth:`mcec.algos.features.NodeFeatures.for_env`); with
            ``cfg.critic_features`` the critics read it too.
    """

    def __init__(self, cfg: TrainConfig, spec: AgentSpec, generator: torch.Generator,
                 device: torch.device | str = "cpu", features: NodeFeatures | None = None) -> None:
        self.cfg, self.spec, self.gen = cfg, spec, generator
        self.device = torch.device(device)
        if (features is None) != (cfg.features.kind == "raw"):
            raise ValueError(f"features.kind={cfg.features.kind!r} needs exactly a NodeFeatures "
                             "transform (and raw none)")
        self.features = features
        # What critic_obs applies before the critic input is formed. Set critics read the raw
        # observation and take their own set view of it (they get the features themselves);
        # fixed-length critics of a set actor list k_nearest + k_neediest nodes.
        self.critic_features: NodeFeatures | None = None
        if features is not None and cfg.critic_features and not cfg.set_critics:
            self.critic_features = (features.with_rows(cfg.features.k_nearest,
                                                       cfg.features.k_neediest)
                                    if cfg.set_networks else features)
        critic_features = features if cfg.set_critics else self.critic_features
        self.scope = cfg.critic_scope
        m = spec.num_agents

        def actor() -> AnyActor:
            return make_actor(cfg, spec, features, generator)

        def critic() -> nn.Module:
            return make_critic(cfg, spec, critic_features, generator)

        self.actor, self.critic = actor().to(self.device), critic().to(self.device)
        self.actor_target, self.critic_target = actor().to(self.device), critic().to(self.device)
        # Algorithm 1 line 5: targets start as copies.
        self.actor_target.load_state_dict(self.actor.state_dict())
        self.critic_target.load_state_dict(self.critic.state_dict())
        # prior_kl: the actor as initialised, frozen, whose pointer softmax anchors the actor's.
        self.actor_ref: AnyActor | None = None
        if cfg.prior_kl > 0:
            self.actor_ref = copy.deepcopy(self.actor)
        refs = () if self.actor_ref is None else tuple(self.actor_ref.parameters())
        for p in (*self.actor_target.parameters(), *self.critic_target.parameters(), *refs):
            p.requires_grad_(False)
        # Adam is elementwise, so one optimizer over stacked weights equals M separate ones.
        # The fused kernel is 3-4x faster than foreach for these small tensors on CPU.
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=cfg.actor_lr, fused=True)
        self.critic_opt = torch.optim.Adam(self.critic.parameters(), lr=cfg.critic_lr, fused=True)
        self.num_updates = 0
        self.objective = actor_objective(cfg)
        self.actor_terms, self.critic_terms = actor_terms(cfg), critic_terms(cfg)
        self._eye = torch.eye(m, dtype=torch.bool, device=self.device)
        self.by_hand = cfg.hand_backward and self.hand_backward_applies()
        self._flats: dict[str, FlatNet] = {}  # mcec.algos.flat buffers of the hand update

    def _hand(self) -> bool:
        """Use :mod:`mcec.algos.backprop` now: it applies, the optimizers' step is the fused
        kernel alone (:func:`mcec.algos.flat.fused_adam_applies`: no step hooks), and no hooks
        would miss it. The hand-written passes call neither the modules nor autograd, so module
        hooks anywhere in the four networks (or global ones) and gradient hooks on the trained
        parameters would not run."""
        if not (self.by_hand and fused_adam_applies(self.critic_opt)
                and fused_adam_applies(self.actor_opt)):
            return False
        mods: list[nn.Module] = self.__dict__.get("_modules_list") or self.__dict__.setdefault(
            "_modules_list", [m for net in (self.actor, self.critic, self.actor_target,
                                            self.critic_target) for m in net.modules()])
        return not (
            _module._global_forward_hooks or _module._global_forward_pre_hooks
            or _module._global_backward_hooks or _module._global_backward_pre_hooks
            or any(m._forward_hooks or m._forward_pre_hooks or m._backward_hooks
                   or m._backward_pre_hooks for m in mods)
            or any(p._backward_hooks or p._post_accumulate_grad_hooks
                   for net in (self.actor, self.critic) for p in self._params(net)))

    def hand_backward_applies(self) -> bool:
        """Whether :mod:`mcec.algos.backprop` covers this learner's update: unshared MLP
        actors (tanh head, at least one hidden layer) and critics with ReLU or tanh, and none
        of the actor-loss terms or critic penalties that need the set networks."""
        cfg, actor, critic = self.cfg, self.actor, self.critic
        return (isinstance(actor, Actor) and actor.head == "mlp" and not actor.mlp.shared
                and len(actor.mlp.net.layers) > 0
                and isinstance(critic, Critic) and not critic.mlp.shared
                and cfg.network.activation in backprop.BACKWARD and not self.critic_terms
                and not self.actor_terms and type(self.objective) is ActorObjective)

    # ------------------------------------------------------------------ critic inputs
    def _joint(self, x: Tensor) -> Tensor:
        """(M, W, D) -> (W, M*D): agent j's block at j*D."""
        return x.transpose(0, 1).reshape(x.shape[1], -1)

    def critic_obs(self, obs: Tensor) -> Tensor:
        """What the critics read of each agent's observation: (M, W, obs_dim) -> (M, W, d)."""
        return obs if self.critic_features is None else self.critic_features(obs)

    def critic_input(self, obs: Tensor, actions: Tensor,
                     state: Tensor | None) -> tuple[Tensor, Tensor]:
        """Critic inputs (X, A) for the executed (or target) joint action: (W, x_dim) and
        (W, M*A), or for local critics (M, W, obs_dim) and (M, W, A). ``obs`` is raw; see
        :meth:`critic_obs`."""
        obs = self.critic_obs(obs)
        if self.scope == "local":
            return obs, actions
        x = state if self.cfg.critic_input == "state" else self._joint(obs)
        assert x is not None, "critic_input='state' needs states in the batch"
        return x, self._joint(actions)

    def actor_critic_input(self, obs: Tensor, actions: Tensor, mu: Tensor,
                           state: Tensor | None) -> tuple[Tensor, Tensor]:
        """Eq. (24)'s critic input: for agent j, the buffer's joint action A^n with a_{u_j}
        replaced by mu_j(o_j): X as in :meth:`critic_input`, A as (M, W, M*A)."""
        obs = self.critic_obs(obs)
        if self.scope == "local":
            return obs, mu
        m, w = obs.shape[0], obs.shape[1]
        # mixed[j, n, k] = mu[k, n] if k == j else actions[k, n]
        mixed = torch.where(self._eye[:, None, :, None], mu.transpose(0, 1)[None],
                            actions.transpose(0, 1)[None]).reshape(m, w, -1)
        x = state if self.cfg.critic_input == "state" else self._joint(obs)
        assert x is not None, "critic_input='state' needs states in the batch"
        return x, mixed

    # ------------------------------------------------------------------ acting
    @torch.no_grad()
    def act(self, obs: NDArray[np.float32]) -> NDArray[np.float64]:
        """Deterministic actions mu_j(o_j): (B, M, obs_dim) -> (B, M, act_dim) in [-1, 1]."""
        x = torch.as_tensor(obs, dtype=torch.float32, device=self.device).transpose(0, 1)
        return self.actor(x).transpose(0, 1).cpu().numpy().astype(np.float64)

    # ------------------------------------------------------------------ update
    def update(self, batch: Batch) -> dict[str, Tensor]:
        """One gradient step of every critic (eqs. 21-22) and, every ``actor_delay`` steps, of
        every actor (eq. 24) followed by the soft target update (eq. 15). During the first
        ``critic_warmup_updates`` steps only the critics and their targets move.

        Returns detached scalar tensors (no host sync): losses, mean Q and target.
        """
        cfg = self.cfg
        hand = self._hand()
        flats = None
        if hand:
            flats = self._flat_nets()
        else:
            self._release_flats()
        z = self.td_target(batch, hand)
        inputs = self.critic_input(batch.obs, batch.actions, batch.state)
        terms: dict[str, Tensor] = {}
        if hand:
            assert isinstance(self.critic, Critic)
            with torch.no_grad():
                q, critic_loss = backprop.critic_loss_grads(self.critic, *inputs, z)
        else:
            q = self.critic(*inputs)  # (K, M, W)
            # Eq. 21 per agent and head, summed: sum over heads, agents and the batch of
            # squared errors, over W (one fused kernel forward and backward)
            critic_loss = nn.functional.mse_loss(q, z.expand_as(q), reduction="sum") / q.shape[-1]
            for term in self.critic_terms:
                value = term(self, batch, q)
                critic_loss = critic_loss + term.weight * value
                terms[term.stat] = value.detach() / (q.shape[0] * q.shape[1])
            _drop_grads(self._params(self.critic))
            critic_loss.backward()
        self._step(self.critic, self.critic_opt, flats)
        out = {"critic_loss": critic_loss.detach() / q.shape[1], "q": q[0].detach().mean(),
               "q_target": z.mean(), **terms}
        self.num_updates += 1
        if self.num_updates <= cfg.experimental.critic_warmup_updates:
            self.soft_update(actors=False, flats=flats)
        elif self.num_updates % cfg.actor_delay == 0:
            out["actor_loss"] = self._actor_step(batch, out, inputs, flats, hand)
            self.soft_update(flats=flats)
        return out

    def _step(self, net: nn.Module, opt: torch.optim.Optimizer,
              flats: dict[str, FlatNet] | None) -> None:
        """Clip ``net``'s gradients and take ``opt``'s Adam step: on its flat buffers where
        ``flats`` has them (:mod:`mcec.algos.flat`), else parameter by parameter."""
        clip = self.cfg.grad_clip_norm
        flat = flats.get("critic" if net is self.critic else "actor") if flats else None
        if flat is not None:
            if clip is not None:
                flat_mod.clip_(flat, clip)
            if flat_mod.adam_step(opt, flat):
                return
            self._release_flats()  # the optimizer's own step must not see the flat views
        elif clip is not None:
            clip_grad_per_network(self._params(net), clip)
        if self.cfg.hand_backward:
            flat_mod.fused_adam_step(opt)  # the kernel without Optimizer.step's bookkeeping
        else:
            opt.step()

    def _flat_nets(self) -> dict[str, FlatNet]:
        """The four networks' :class:`~mcec.algos.flat.FlatNet` (:func:`flat.refresh`)."""
        nets = {name: self._params(getattr(self, name))
                for name in ("actor", "critic", "actor_target", "critic_target")}
        return flat_mod.refresh(self._flats, nets, self._opts())

    def _release_flats(self) -> None:
        """Back to ordinary parameters (and moments), for autograd and ``Optimizer.step``."""
        if self._flats:
            flat_mod.release_all(self._flats, self._opts())

    def _opts(self) -> flat_mod.Optimizers:
        return {"actor": self.actor_opt, "critic": self.critic_opt}

    @torch.no_grad()
    def td_target(self, batch: Batch, hand: bool | None = None) -> Tensor:
        """Eq. (22): z_j = r_j + gamma (1 - terminated) Q'_j(O', mu'_1(o'_1), ..., mu'_M(o'_M)),
        (M, W); with twin critics the minimum of the two target heads. For n-step transitions
        r_j is the discounted sum of h rewards and gamma is gamma^h (``batch.discount``)."""
        cfg = self.cfg
        if hand is None:  # the same kernels without the modules' calls
            hand = self._hand()
        actor, critic = self.actor_target, self.critic_target
        if hand:
            assert isinstance(actor, Actor) and isinstance(critic, Critic)
            next_a = backprop.actor_forward(actor, batch.next_obs)[0]
        else:
            next_a = actor(batch.next_obs)  # eq. 23, (M, W, A)
        if cfg.smoothing:  # target policy smoothing, clipped to the action bounds
            eps = torch.randn(next_a.shape, generator=self.gen).to(self.device)
            noise, clip = cfg.matd3.target_noise, cfg.matd3.target_noise_clip
            eps = (eps * noise).clamp(-clip, clip)
            next_a = (next_a + eps).clamp(-1.0, 1.0)
        target_in = self.critic_input(batch.next_obs, next_a, batch.next_state)
        if hand:
            assert isinstance(critic, Critic)
            q_next = backprop.critic_forward(critic, *target_in)[0]
        else:
            q_next = critic(*target_in)
        q_next = q_next.min(dim=0).values if cfg.twin_critics else q_next[0]
        # Bootstrap unless the episode *terminated*: a truncation at the step limit is not a
        # terminal state of the MDP, so its next value counts.
        gamma = cfg.gamma if batch.discount is None else batch.discount  # gamma^h, n-step
        return batch.rewards + gamma * (1.0 - batch.terminated) * q_next

    def _actor_step(self, batch: Batch, stats: dict[str, Tensor] | None = None,
                    inputs: tuple[Tensor, Tensor] | None = None,
                    flats: dict[str, FlatNet] | None = None,
                    hand: bool | None = None) -> Tensor:
        """One step of every actor (eq. 24); ``inputs``: :meth:`critic_input` of ``batch``,
        ``flats``: :meth:`_flat_nets`, ``hand``: :meth:`_hand`, when the caller
        (:meth:`update`) has them. Returns the loss per agent."""
        cfg = self.cfg
        if self._hand() if hand is None else hand:
            assert isinstance(self.actor, Actor) and isinstance(self.critic, Critic)
            flats = flats or self._flat_nets()
            x, a = inputs or self.critic_input(batch.obs, batch.actions, batch.state)
            with torch.no_grad():
                loss, q_pi = backprop.actor_loss_grads(
                    self.actor, self.critic, batch.obs, x, a, batch.actions, cfg.action_reg,
                    cfg.experimental.bc_alpha)
            self._step(self.actor, self.actor_opt, flats)
            return loss / q_pi.shape[0]
        self._release_flats()
        critic_params = self._params(self.critic)
        for p in critic_params:  # the actor loss must not build critic weight grads
            p.requires_grad_(False)
        q_pi, mu, pre, logits = self.objective.values(self, batch)
        # Eq. 24: ascend Q_j along a_{u_j} = mu_j(o_j)
        loss = backprop.actor_loss(q_pi, mu, pre, batch.actions, cfg.action_reg,
                                   cfg.experimental.bc_alpha)[0]
        for term in self.actor_terms:
            value = term(self, batch, logits)  # (M,)
            loss = loss + term.weight * value.sum()
            if stats is not None:
                stats[term.stat] = value.detach().mean()
        _drop_grads(self._params(self.actor))
        loss.backward()
        self._step(self.actor, self.actor_opt, None)
        for p in critic_params:
            p.requires_grad_(True)
        return loss.detach() / q_pi.shape[0]

    def _actor_values(self, batch: Batch, mu: Tensor) -> Tensor:
        """Q_j(O, A with a_{u_j} = mu_j(o_j)) of the first head, (M, W) (eq. 24)."""
        critic = self.critic
        if isinstance(critic, Critic) and self.scope != "local" and not critic.mlp.shared:
            x, a = self.critic_input(batch.obs, batch.actions, batch.state)
            return critic.own_action_values(x, a, mu - batch.actions)[0]
        return critic(*self.actor_critic_input(batch.obs, batch.actions, mu, batch.state))[0]

    @torch.no_grad()
    def soft_update(self, actors: bool = True, flats: dict[str, FlatNet] | None = None) -> None:
        """Eq. (15): theta' <- tau theta + (1 - tau) theta' for every critic and, unless
        ``actors`` is false, every actor. ``flats``: :meth:`_flat_nets` of this update."""
        if flats is None:
            flats = self._flats
            if flats and not all(f.intact() for f in flats.values()):
                flats = {}
        pairs = [("critic_target", "critic"), *([("actor_target", "actor")] if actors else [])]
        if flats:
            torch._foreach_lerp_([flats[t].data for t, _ in pairs],
                                 [flats[o].data for _, o in pairs], self.cfg.tau)
            return
        targets: list[Tensor] = [*self._params(self.critic_target)]
        online: list[Tensor] = [*self._params(self.critic)]
        if actors:
            targets += self._params(self.actor_target)
            online += self._params(self.actor)
        if self.cfg.hand_backward:
            torch._foreach_lerp_(targets, online, self.cfg.tau)
            return
        for t, p in zip(targets, online, strict=True):
            t.lerp_(p, self.cfg.tau)

    def _params(self, net: nn.Module) -> list[nn.Parameter]:
        """``list(net.parameters())``, listed once per network: an update asks for it ten
        times, and walking the module tree each time costs more than the kernels it feeds."""
        cache: dict[int, tuple[nn.Module, list[nn.Parameter]]] = self.__dict__.setdefault(
            "_param_lists", {})
        hit = cache.get(id(net))
        if hit is None or hit[0] is not net:
            hit = cache[id(net)] = (net, list(net.parameters()))
        return hit[1]

    # ------------------------------------------------------------------ state
    def state_dict(self) -> dict[str, Any]:
        """Everything a resume needs, every tensor contiguous: the flat buffers' views are
        copied out (:func:`mcec.algos.flat.contiguous`), the rest are the live tensors."""
        plain = flat_mod.contiguous
        return {
            "actor": plain(self.actor.state_dict()), "critic": plain(self.critic.state_dict()),
            "actor_target": plain(self.actor_target.state_dict()),
            "critic_target": plain(self.critic_target.state_dict()),
            "actor_opt": plain(self.actor_opt.state_dict()),
            "critic_opt": plain(self.critic_opt.state_dict()),
            "num_updates": self.num_updates, "generator": self.gen.get_state(),
            **({} if self.actor_ref is None else {"actor_ref": self.actor_ref.state_dict()}),
        }

    def load_state_dict(self, d: dict[str, Any], source: object = "checkpoint") -> None:
        """Restore :meth:`state_dict`; networks that do not fit raise
        :class:`~mcec.algos.checkpoint.CheckpointError` naming ``source``."""
        from mcec.algos.checkpoint import CheckpointError, load_weights

        names: tuple[str, ...] = ("actor", "critic", "actor_target", "critic_target")
        if self.actor_ref is not None:
            if "actor_ref" not in d:
                raise CheckpointError(f"{source}: no prior_kl reference actor (actor_ref) in the "
                                      "checkpoint, but the config sets prior_kl")
            names += ("actor_ref",)
        for name in names:
            load_weights(getattr(self, name), d[name], source, name.replace("_", " "))
        for opt, key in ((self.actor_opt, "actor_opt"), (self.critic_opt, "critic_opt")):
            opt.load_state_dict(d[key])
            for st in opt.state.values():  # the fused kernel reads each tensor as contiguous
                for k, v in st.items():
                    if isinstance(v, Tensor) and not v.is_contiguous():
                        st[k] = v.contiguous()
            # a checkpoint of the fast path holds one step count shared by the parameters,
            # which Optimizer.step would advance once per parameter
            flat_mod.own_steps(opt)
        self.num_updates = int(d["num_updates"])
        self.gen.set_state(d["generator"])
