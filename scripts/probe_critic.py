"""Does a trained set critic rank a UAV's moves as NJNP would, where NJNP's move is plainly right?

- **Charging**: a UAV hovers over a node below ``--low`` of E_cap and NJNP stays: staying charges
  it now, so "stay" should have the highest value of all the nodes' commands.
- **Leaving**: a UAV hovers over a full node (at least ``--full``) and NJNP leaves it for a
  request: NJNP's move should be worth more than staying, where nothing is delivered.

The states come from NJNP playing on validation seeds (states the critic has trained on: the
warm-up and the guided envs play NJNP). For each case it prints how often the critic (Q_j over
every node's command, eq. 24's input with the teammates' actions NJNP's) and the actor agree
with NJNP, and the spread of the critic's values over the nodes' commands. docs/lab-log.md,
sixth round:

    .venv/bin/python scripts/probe_critic.py RUN/checkpoints/ckpt-00000104.pt --seeds 4
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from mcec.algos.checkpoint import load_checkpoint
from mcec.algos.config import TrainConfig
from mcec.algos.features import SET_NODE_FEATURES, hover_preimage, make_features
from mcec.algos.learner import Learner
from mcec.algos.set_networks import SetActor, SetCritic
from mcec.algos.vecenv import AgentSpec
from mcec.config import EnvConfig
from mcec.envs.vector import BSSNVecEnv
from mcec.evaluation import VALIDATION_START, eval_seeds
from mcec.policies.registry import make_policy


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("checkpoint", type=Path)
    p.add_argument("--seeds", type=int, default=4)
    p.add_argument("--steps", type=int, default=300)
    p.add_argument("--low", type=float, default=0.8)
    p.add_argument("--full", type=float, default=0.99)
    p.add_argument("--over-m", type=float, default=2.0, help="'over a node' within this, m")
    args = p.parse_args()
    payload = load_checkpoint(args.checkpoint)
    cfg = TrainConfig.model_validate(payload["config"]["train"])
    env_cfg = EnvConfig.model_validate(payload["config"]["env"])
    env = BSSNVecEnv(env_cfg, args.seeds)
    spec = AgentSpec.of(env)
    learner = Learner(cfg, spec, torch.Generator(), features=make_features(cfg, env_cfg))
    learner.load_state_dict(payload["learner"])
    actor, critic = learner.actor, learner.critic
    if not (isinstance(actor, SetActor) and isinstance(critic, SetCritic)):
        raise SystemExit("probe_critic: needs a set pointer actor and set critics")
    guide = make_policy("njnp")
    obs, _ = env.reset(seed=eval_seeds(args.seeds, start=VALIDATION_START))
    guide.reset(env, np.ones(args.seeds, dtype=bool))
    dist_col, energy_col = SET_NODE_FEATURES.index("dist"), SET_NODE_FEATURES.index("energy")
    over = args.over_m / env_cfg.scenario.area_size_m
    keys = ("case", "critic_agrees", "actor_agrees", "spread")
    stats: dict[str, list[np.ndarray]] = {k: [] for k in keys}
    for _ in range(args.steps):
        act = guide.act(obs, env)
        a = torch.as_tensor(hover_preimage(act, cfg.hover_deadzone),
                            dtype=torch.float32).transpose(0, 1)  # (M, B, A)
        o = torch.as_tensor(obs).transpose(0, 1)  # (M, B, D)
        with torch.no_grad():
            _, _, logits, cand = actor.candidates(o)
            x, mixed = learner.actor_critic_input(o, a, a, None)
            q = critic(x, mixed, own_candidates=cand)[0]  # (M, B, N)
            _, nodes, _ = actor.features.set_view(o)
        d, e = nodes[..., dist_col], nodes[..., energy_col]
        here = d.argmin(dim=-1)  # (M, B)
        on = d.min(dim=-1).values <= over
        e_here = torch.gather(e, -1, here[..., None]).squeeze(-1)
        gap = (cand[..., :2] - a[..., None, :2]).norm(dim=-1)
        njnp = torch.where(gap.min(dim=-1).values <= 1e-3, gap.argmin(dim=-1), -1)  # its node
        stays, leaves = njnp == here, (njnp >= 0) & (njnp != here)
        case = torch.zeros_like(here)
        case[on & stays & (e_here < args.low)] = 1
        case[on & leaves & (e_here >= args.full)] = 2
        best = q.argmax(dim=-1)
        q_here = torch.gather(q, -1, here[..., None]).squeeze(-1)
        q_njnp = torch.gather(q, -1, njnp.clamp(min=0)[..., None]).squeeze(-1)
        critic_agrees = torch.where(case == 1, best == here, q_njnp > q_here)
        stats["case"].append(case.numpy().ravel())
        stats["critic_agrees"].append(critic_agrees.numpy().ravel())
        stats["actor_agrees"].append((logits.argmax(dim=-1) == njnp).numpy().ravel())
        stats["spread"].append((q.max(dim=-1).values - q.min(dim=-1).values).numpy().ravel())
        obs, _, _, _, infos = env.step(act)
        if infos["episode_done"].any():
            guide.reset(env, infos["episode_done"])
    s = {k: np.concatenate(v) for k, v in stats.items()}
    print(f"{args.checkpoint}: {len(s['case'])} UAV-slots of NJNP play")
    for c, name, crit in (
            (1, f"charging (below {args.low} E_cap, NJNP stays)", "stay is the critic's best"),
            (2, f"leaving (at or above {args.full} E_cap, NJNP leaves)",
             "the critic values NJNP's move above staying")):
        m = s["case"] == c
        if not m.any():
            print(f"  {name}: none")
            continue
        print(f"  {name}: {int(m.sum())} UAV-slots; {crit} in {s['critic_agrees'][m].mean():.3f};"
              f" the actor picks NJNP's node in {s['actor_agrees'][m].mean():.3f}; value spread "
              f"over the nodes {s['spread'][m].mean():.3f}")


if __name__ == "__main__":
    main()
