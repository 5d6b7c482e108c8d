"""Update cost of the set networks (features.kind: set) against the fixed-length networks over
the egocentric 4 + 4 listed nodes, both with the pointer head, measured in turns in one run
(mcec.bench.timing.rates), on the paper preset at M = 3, batch 256, one torch thread; and the
set update with each of the sixth and seventh rounds' options (docs/lab-log.md) against it.

    .venv/bin/python scripts/bench_set_update.py [--seconds 3]

Recorded in docs/performance.md ('Set networks').
"""

from __future__ import annotations

import argparse

import torch

from mcec.algos.config import TrainConfig
from mcec.algos.features import make_features
from mcec.algos.learner import Learner
from mcec.algos.threads import configure_threads
from mcec.algos.vecenv import AgentSpec
from mcec.bench.timing import rates
from mcec.bench.train import played_buffer
from mcec.config import load_env_config
from mcec.envs.vector import BSSNVecEnv

FLAGS = {"observation.global_nodes": True, "observation.see_teammates": True}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--seconds", type=float, default=3.0)
    args = p.parse_args()
    configure_threads(1)
    env_cfg = load_env_config("paper", FLAGS)
    spec = AgentSpec.of(BSSNVecEnv(env_cfg, 1))
    buf = played_buffer(BSSNVecEnv(env_cfg, 16), 40)  # the update's cost ignores the values
    gen = torch.Generator().manual_seed(0)
    batch = buf.sample(256, gen)
    variants = {
        "egocentric": {"features": {"kind": "egocentric"}},
        "set": {"features": {"kind": "set"}},
        "set, egocentric critics": {"features": {"kind": "set", "critic_view": "egocentric"}},
    }
    fns = {}
    for algo in ("maddpg", "matd3"):
        for name, extra in variants.items():
            cfg = TrainConfig.model_validate({"algo": algo, "network": {"actor_head": "pointer"},
                                              **extra})
            learner = Learner(cfg, spec, torch.Generator().manual_seed(1),
                              features=make_features(cfg, env_cfg))
            fns[f"{algo}, {name}"] = (lambda lr=learner: lr.update(batch))
    st = {"actor_head": "pointer", "pointer_mode": "straight_through"}
    options: dict[str, dict[str, object]] = {  # the rounds' options, MADDPG only
        "set, straight-through": {},
        "set, pointer_gradient expected": {"pointer_gradient": "expected"},
        "set, cql_alpha": {"cql_alpha": 0.1},
        "set, critic_readout target": {"network": {**st, "critic_readout": "target"}},
        "set, prior_kl": {"prior_kl": 1.0},
    }
    for name, opt in options.items():
        cfg = TrainConfig.model_validate({"algo": "maddpg", "network": st,
                                          "features": {"kind": "set"}, **opt})
        learner = Learner(cfg, spec, torch.Generator().manual_seed(1),
                          features=make_features(cfg, env_cfg))
        fns[f"maddpg, {name}"] = (lambda lr=learner: lr.update(batch))
    got = rates(fns, args.seconds)
    print("| learner | updates/s | relative to egocentric | relative to set, straight-through |")
    print("| --- | ---: | ---: | ---: |")
    for key, r in got.items():
        base = got[f"{key.split(',')[0]}, egocentric"]
        st_rel = (f"{r / got['maddpg, set, straight-through']:.2f}"
                  if key.removeprefix("maddpg, ") in options else "")
        print(f"| {key} | {r:.1f} | {r / base:.2f} | {st_rel} |")


if __name__ == "__main__":
    main()
