"""Where does a trained set pointer actor choose differently from the prior it started from?

The trained actor plays validation seeds (states it visits itself). In every UAV-slot both
actors see the same observation and their pointers choose a node (the argmax, which the
straight-through pointer executes). The slots where the two choices differ are split into:

- **stays longer**: the trained actor stays on the node it is charging (the node of the
  ``charging`` feature: its nearest, within the charging radius, alive, below E_cap); the prior
  would leave it;
- **leaves earlier**: the prior would stay on that node; the trained actor leaves it;
- **stays on a full node**: the trained actor points at a node within the charging radius
  that it cannot charge (full, or not its nearest); the prior would leave;
- **elsewhere**: both leave (or neither is charging) and fly to different nodes.

For each it prints the share of UAV-slots, the energy of the node being charged (stay/leave),
the distance and energy of each actor's target, and the prior's logit margin between its own
choice and the trained one (small: the prior nearly tied them). The reference actor is the
checkpoint's ``prior_kl`` reference (``actor_ref``), or ``--reference CKPT``'s actor.
docs/lab-log.md, eighth round:

    .venv/bin/python scripts/compare_choices.py RUN/checkpoints/best.pt --seeds 4
    .venv/bin/python scripts/compare_choices.py RUN/checkpoints/best.pt \\
        --reference PRIOR_RUN/checkpoints/best.pt                   # a run without prior_kl

Validation seeds (mcec.evaluation.VALIDATION_START on), never the test seeds.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from mcec.algos.checkpoint import CheckpointError, load_checkpoint
from mcec.algos.features import SET_NODE_FEATURES
from mcec.algos.policy import LearnedPolicy, actor_from_payload
from mcec.algos.set_networks import SetActor
from mcec.config import EnvConfig
from mcec.envs.vector import BSSNVecEnv
from mcec.evaluation import VALIDATION_START, eval_seeds

CLASSES = ("same", "stays longer", "leaves earlier", "stays on a full node", "elsewhere")


def choice_classes(new: torch.Tensor, old: torch.Tensor, here: torch.Tensor,
                   new_near: torch.Tensor) -> torch.Tensor:
    """Index into :data:`CLASSES` per UAV-slot: the trained and the prior's chosen node, the
    node being charged (-1: none) and whether the trained choice is within the charging radius,
    all of one shape."""
    cls = torch.full_like(new, 4)
    cls[new_near] = 3
    cls[new == here] = 1
    cls[old == here] = 2
    cls[new == old] = 0
    return cls


def reference_actor(payload: dict, source: Path, reference: Path | None,
                    env_cfg: EnvConfig) -> SetActor:
    """The checkpoint's ``actor_ref`` (the checkpoint read from ``source``), else the actor of
    ``reference``."""
    if reference is None:
        state = payload["learner"].get("actor_ref")
        if state is None:
            raise SystemExit("compare_choices: the checkpoint has no prior_kl reference actor; "
                             "pass --reference CKPT")
        # the same checkpoint, with the reference's weights in the actor's place
        ref, _, _ = actor_from_payload({**payload, "learner": {"actor": state}}, env_cfg,
                                       source=f"{source} (actor_ref)")
    else:
        ref, _, _ = actor_from_payload(load_checkpoint(reference), env_cfg, source=reference)
    if not isinstance(ref, SetActor):
        raise SystemExit("compare_choices: needs set pointer actors")
    return ref


def main() -> None:
    try:
        run()
    except CheckpointError as exc:
        raise SystemExit(f"compare_choices: {exc}") from None


def run() -> None:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("checkpoint", type=Path)
    p.add_argument("--reference", type=Path, default=None)
    p.add_argument("--seeds", type=int, default=4)
    args = p.parse_args()
    payload = load_checkpoint(args.checkpoint)
    actor, cfg, sp = actor_from_payload(payload, source=args.checkpoint)
    env_cfg = EnvConfig.model_validate(payload["config"]["env"])
    if not (isinstance(actor, SetActor) and actor.head == "pointer"):
        raise SystemExit("compare_choices: needs a set pointer actor")
    ref = reference_actor(payload, args.checkpoint, args.reference, env_cfg)
    policy = LearnedPolicy(actor, "trained", sp["obs_shape"][0], sp["num_agents"], env_cfg,
                           hover=cfg.hover_deadzone)
    env = BSSNVecEnv(env_cfg, args.seeds)
    obs, _ = env.reset(seed=eval_seeds(args.seeds, start=VALIDATION_START))
    col = {f: SET_NODE_FEATURES.index(f) for f in ("dist", "energy", "charging")}
    rows: dict[str, list[np.ndarray]] = {k: [] for k in (
        "cls", "e_here", "margin", "d_new", "e_new", "d_ref", "e_ref")}
    for _ in range(env_cfg.scenario.episode_steps):
        o = torch.as_tensor(obs).transpose(0, 1)  # (M, B, D)
        with torch.no_grad():
            _, _, logits, _ = actor.candidates(o)
            _, _, ref_logits, _ = ref.candidates(o)
            _, nodes, _ = actor.features.set_view(o)
        new, old = logits.argmax(dim=-1), ref_logits.argmax(dim=-1)  # (M, B)
        charging = nodes[..., col["charging"]] > 0.5
        here = torch.where(charging.any(dim=-1), charging.float().argmax(dim=-1), -1)
        near = nodes[..., col["dist"]] <= actor.features.radius
        cls = choice_classes(new, old, here, torch.gather(near, -1, new[..., None]).squeeze(-1))

        def at(x: torch.Tensor, i: torch.Tensor) -> np.ndarray:
            return torch.gather(x, -1, i.clamp(min=0)[..., None]).squeeze(-1).numpy().ravel()

        d, e = nodes[..., col["dist"]], nodes[..., col["energy"]]
        rows["cls"].append(cls.numpy().ravel())
        rows["e_here"].append(np.where(here.numpy().ravel() >= 0, at(e, here), np.nan))
        rows["margin"].append(at(ref_logits, old) - at(ref_logits, new))
        rows["d_new"].append(at(d, new))
        rows["e_new"].append(at(e, new))
        rows["d_ref"].append(at(d, old))
        rows["e_ref"].append(at(e, old))
        obs, *_ = env.step(policy.act(obs, env))
    s = {k: np.concatenate(v) for k, v in rows.items()}
    area = env_cfg.scenario.area_size_m
    print(f"{args.checkpoint}: {len(s['cls'])} UAV-slots of the trained actor's play "
          f"({args.seeds} validation seeds)")
    for c, name in enumerate(CLASSES):
        m = s["cls"] == c
        line = f"  {name:21s} {m.mean():6.3f} of the slots"
        if c and m.any():
            line += (f"; prior's logit margin {np.median(s['margin'][m]):.3f} (median)"
                     f"; target dist trained / prior {area * s['d_new'][m].mean():.1f} / "
                     f"{area * s['d_ref'][m].mean():.1f} m; target energy "
                     f"{s['e_new'][m].mean():.3f} / {s['e_ref'][m].mean():.3f} E_cap")
            if c in (1, 2):
                line += f"; charged node's energy {np.nanmean(s['e_here'][m]):.3f} E_cap"
        print(line)


if __name__ == "__main__":
    main()
