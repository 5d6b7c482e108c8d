"""The loss variants are chosen once, from the config (mcec.algos.objectives)."""

from __future__ import annotations

import pytest

from mcec.algos import TrainConfig
from mcec.algos.objectives import (
    ActorObjective,
    Conservative,
    ExpectedPointer,
    PointerCandidates,
    PriorKL,
    actor_objective,
    actor_terms,
    critic_terms,
)

SET = {"kind": "set"}
POINTER = {"actor_head": "pointer", "pointer_mode": "straight_through"}


@pytest.mark.parametrize("kw, objective, actor, critic", [
    ({}, ActorObjective, (), ()),
    ({"pointer_gradient": "expected"}, ExpectedPointer, (), ()),
    ({"prior_kl": 0.5}, PointerCandidates, (PriorKL,), ()),
    ({"pointer_gradient": "expected", "prior_kl": 0.5}, ExpectedPointer, (PriorKL,), ()),
    ({"cql_alpha": 0.1}, ActorObjective, (), (Conservative,)),
])
def test_each_option_picks_its_objects(kw: dict[str, object], objective: type,
                                       actor: tuple[type, ...], critic: tuple[type, ...]) -> None:
    cfg = TrainConfig(features=SET, network=POINTER, **kw)
    assert type(actor_objective(cfg)) is objective
    assert tuple(type(t) for t in actor_terms(cfg)) == actor
    assert tuple(type(t) for t in critic_terms(cfg)) == critic
    weights = [t.weight for t in (*actor_terms(cfg), *critic_terms(cfg))]
    assert weights == [v for k, v in kw.items() if k in ("prior_kl", "cql_alpha")]
