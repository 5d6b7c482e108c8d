"""Evaluate an actor on validation seeds, with the share of UAV-slots it hovers: an untrained
actor of a training config, or the actor of checkpoints. The figures of docs/training.md 'Set
networks' and the fifth round's hover shares came from it:

    .venv/bin/python scripts/probe_actor.py --config configs/train/matd3-set.yaml \\
        --set network.pointer_mode=soft                       # untrained, soft pointer
    .venv/bin/python scripts/probe_actor.py --config configs/train/matd3-set.yaml \\
        --set hover_deadzone=0.0                              # no dead-zone (and no pre-image)
    .venv/bin/python scripts/probe_actor.py --checkpoint RUN/checkpoints/best.pt \\
        --checkpoint RUN/checkpoints/ckpt-00000200.pt --seeds 4
    .venv/bin/python scripts/probe_actor.py --config configs/train/matd3-set.yaml \\
        --prior-weight energy=-2 --train-seeds 200 --seeds 6   # a re-weighted prior (sixth round)

Validation seeds (mcec.evaluation.VALIDATION_START on), never the test seeds.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from mcec.algos.checkpoint import load_checkpoint
from mcec.algos.features import make_features
from mcec.algos.models import make_actor
from mcec.algos.policy import LearnedPolicy, actor_from_payload
from mcec.algos.set_networks import SetActor
from mcec.algos.vecenv import AgentSpec
from mcec.commands.train import resolve_configs
from mcec.config import ConfigError, EnvConfig, parse_overrides
from mcec.envs.vector import BSSNVecEnv
from mcec.evaluation import VALIDATION_START, eval_seeds, evaluate


def probe(policy: LearnedPolicy, env_cfg: EnvConfig, seeds: list[int]) -> dict[str, float]:
    res = evaluate(policy, env_cfg, seeds).episodes
    env = BSSNVecEnv(env_cfg, len(seeds))
    obs, _ = env.reset(seed=seeds)
    hover, slow = 0.0, env_cfg.charging.hover_speed_fraction  # the env's hover rule
    for _ in range(env_cfg.scenario.episode_steps):
        a = policy.act(obs, env)
        hover += float((np.hypot(a[..., 0], a[..., 1]) <= slow).mean())
        obs, *_ = env.step(a)
    out = {k: float(res[k].mean()) for k in ("survival_rate", "avg_residual_energy_j",
                                             "energy_delivered_j", "collisions")}
    out["hover_share"] = hover / env_cfg.scenario.episode_steps
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--config", help="training config file: probe its untrained actor")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--checkpoint", action="append", default=[], type=Path)
    p.add_argument("--seeds", type=int, default=8)
    p.add_argument("--prior-weight", action="append", default=[], metavar="FEATURE=W",
                   help="the untrained set actor's pointer-prior weight on a node feature "
                   "(mcec.algos.features.SET_NODE_FEATURES), e.g. energy=-2: shorthand for "
                   "--set network.pointer_prior_weights.FEATURE=W (times network.pointer_prior)")
    p.add_argument("--train-seeds", type=int, default=None, metavar="FIRST",
                   help="play training seeds FIRST, FIRST+1, ... instead of validation seeds "
                   "(for tuning)")
    args = p.parse_args()
    first = args.train_seeds
    seeds = (list(range(first, first + args.seeds)) if first is not None
             else eval_seeds(args.seeds, start=VALIDATION_START))
    if args.config:
        # --prior-weight is shorthand for the config key, which validates the feature name
        weights = [f"network.pointer_prior_weights.{w}" for w in args.prior_weight]
        try:
            cfg, env_cfg = resolve_configs(args.config, parse_overrides([*args.set, *weights]), {})
        except ConfigError as exc:
            raise SystemExit(f"probe_actor: {exc}") from None
        spec = AgentSpec.of(BSSNVecEnv(env_cfg, 1))
        actor = make_actor(cfg, spec, make_features(cfg, env_cfg),
                           torch.Generator().manual_seed(cfg.seed))
        if weights and not (isinstance(actor, SetActor) and actor.head == "pointer"):
            raise SystemExit("--prior-weight: needs features.kind: set and the pointer head")
        pol = LearnedPolicy(actor, "untrained", spec.obs_dim, spec.num_agents, env_cfg,
                            hover=cfg.hover_deadzone)
        print("untrained", probe(pol, env_cfg, seeds))
    for ck in args.checkpoint:
        payload = load_checkpoint(ck)
        actor, cfg, sp = actor_from_payload(payload, source=ck)
        env_cfg = EnvConfig.model_validate(payload["config"]["env"])
        pol = LearnedPolicy(actor, ck.name, sp["obs_shape"][0], sp["num_agents"], env_cfg,
                            hover=cfg.hover_deadzone)
        print(ck, probe(pol, env_cfg, seeds))


if __name__ == "__main__":
    main()
