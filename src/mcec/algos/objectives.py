"""The loss variants of the off-policy update, as objects a :class:`~mcec.algos.learner.Learner`
chooses once, at construction, from its :class:`~mcec.algos.config.TrainConfig`; the update
itself (:meth:`Learner.update`) has no branch on them.

- How the actor's action is valued in eq. 24 (:class:`ActorObjective`): the deterministic
  policy gradient through Q_j(O, A with a_{u_j} = mu_j(o_j)) (``pointer_gradient:
  deterministic``, the paper's), the same reading the pointer's logits too
  (:class:`PointerCandidates`, for a term that needs them), or the expectation over the
  pointer's softmax (:class:`ExpectedPointer`, ``pointer_gradient: expected``).
- Terms added to the actor's loss (:class:`PriorKL`, ``prior_kl``) and to the critics' loss
  (:class:`Conservative`, ``experimental.cql_alpha``), each with its weight and the statistic it
  logs.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar, Protocol

import torch
from torch import Tensor

from mcec.algos.buffer import Batch
from mcec.algos.config import TrainConfig
from mcec.algos.set_networks import SetActor, SetCritic, node_commands

if TYPE_CHECKING:
    from mcec.algos.learner import Learner

__all__ = ["ActorObjective", "Conservative", "ExpectedPointer", "LossTerm", "PointerCandidates",
           "PriorKL", "actor_objective", "actor_terms", "critic_terms"]

Values = tuple[Tensor, Tensor, Tensor, Tensor | None]
"""(q_pi (M, W), mu (M, W, A), the actor's pre-activations (M, W, A), the pointer's scaled logits
(M, W, N) or None)."""


class ActorObjective:
    """Eq. 24 with the deterministic policy gradient: Q_j of the first head at a_{u_j} =
    mu_j(o_j), the other actions from the buffer (:meth:`Learner._actor_values`)."""

    name: ClassVar[str] = "deterministic"

    def values(self, lr: Learner, batch: Batch) -> Values:
        mu, pre = lr.actor.act_and_pre(batch.obs)
        return lr._actor_values(batch, mu), mu, pre, None


class PointerCandidates(ActorObjective):
    """The deterministic gradient, with the set pointer's logits for a term that reads them
    (:class:`PriorKL`)."""

    name: ClassVar[str] = "deterministic+logits"

    def values(self, lr: Learner, batch: Batch) -> Values:
        assert isinstance(lr.actor, SetActor)
        mu, pre, logits, _ = lr.actor.candidates(batch.obs)
        return lr._actor_values(batch, mu), mu, pre, logits


class ExpectedPointer(ActorObjective):
    """``pointer_gradient: expected``: sum_i softmax_i Q_j(o, c_i, a_-j) over the commands c_i
    toward every node. The gradient reaches the logits through the softmax (w_i (Q_i - sum_k w_k
    Q_k), the values of the actual moves) and the tanh components through every c_i."""

    name: ClassVar[str] = "expected"

    def values(self, lr: Learner, batch: Batch) -> Values:
        assert isinstance(lr.actor, SetActor) and isinstance(lr.critic, SetCritic)
        mu, pre, logits, cand = lr.actor.candidates(batch.obs)
        w = torch.softmax(logits, dim=-1)
        x, mixed = lr.actor_critic_input(batch.obs, batch.actions, mu.detach(), batch.state)
        q = lr.critic(x, mixed, own_candidates=cand)[0]  # (M, W, N)
        return (w * q).sum(dim=-1), mu, pre, logits


class LossTerm(Protocol):
    """A weighted term of a loss, and the statistic the update logs of it."""

    weight: float
    stat: str


class PriorKL:
    """``prior_kl``'s anchor, per agent (M,): the batch mean of KL(pi || pi_0) between the
    pointer's softmax over the nodes (``logits`` (M, W, N), as :meth:`SetActor.candidates`
    scales them) and the frozen initial actor's (:attr:`Learner.actor_ref`) on the batch."""

    stat = "prior_kl"

    def __init__(self, weight: float) -> None:
        self.weight = weight

    def __call__(self, lr: Learner, batch: Batch, logits: Tensor | None) -> Tensor:
        return self.divergence(lr, batch.obs, logits)

    @staticmethod
    def divergence(lr: Learner, obs: Tensor, logits: Tensor | None) -> Tensor:
        assert isinstance(lr.actor_ref, SetActor) and logits is not None
        with torch.no_grad():
            ref = torch.log_softmax(lr.actor_ref.candidates(obs)[2], dim=-1)
        logp = torch.log_softmax(logits, dim=-1)
        return (logp.exp() * (logp - ref)).sum(dim=-1).mean(dim=-1)


class Conservative:
    """``experimental.cql_alpha``'s term, summed over heads and agents: the batch mean of
    logsumexp_i Q_j(o, c_i, a_-j) over the live nodes' commands c_i, minus Q_j(o, a), with ``q``
    (K, M, W) the values of the buffer's actions (Kumar et al. 2020)."""

    stat = "cql_gap"

    def __init__(self, weight: float) -> None:
        self.weight = weight

    def __call__(self, lr: Learner, batch: Batch, q: Tensor) -> Tensor:
        assert isinstance(lr.actor, SetActor) and isinstance(lr.critic, SetCritic)
        reach, dead = node_commands(lr.actor.features.set_view(batch.obs)[1], lr.actor.hover)
        rest = batch.actions[..., None, 2:].expand(-1, -1, reach.shape[2], -1)
        cand = torch.cat([reach, rest], dim=-1)  # (M, W, N, A)
        x, mixed = lr.actor_critic_input(batch.obs, batch.actions, batch.actions, batch.state)
        qc = lr.critic(x, mixed, own_candidates=cand)  # (K, M, W, N)
        lse = torch.logsumexp(qc.masked_fill(dead, float("-inf")), dim=-1)
        live = ~dead.all(dim=-1)  # a network with every node dead has no choice to penalise
        return torch.where(live, lse - q, torch.zeros_like(q)).mean(dim=-1).sum()


def actor_objective(cfg: TrainConfig) -> ActorObjective:
    """The :class:`ActorObjective` of ``cfg``."""
    if cfg.pointer_gradient == "expected":
        return ExpectedPointer()
    return PointerCandidates() if cfg.prior_kl > 0 else ActorObjective()


def actor_terms(cfg: TrainConfig) -> tuple[PriorKL, ...]:
    """The terms added to the actors' loss."""
    return (PriorKL(cfg.prior_kl),) if cfg.prior_kl > 0 else ()


def critic_terms(cfg: TrainConfig) -> tuple[Conservative, ...]:
    """The terms added to the critics' loss."""
    alpha = cfg.experimental.cql_alpha
    return (Conservative(alpha),) if alpha > 0 else ()
