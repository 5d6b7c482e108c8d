"""``mcec demo``: one episode of the paper scenario with a heuristic controller; prints the
episode's metrics and writes a picture of the final state. ``--set`` takes environment keys and,
as in ``mcec evaluate``, the controller's parameters (``controller.request_threshold=0.95``)."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from mcec.commands.common import (
    add_env_args,
    controller_kwargs,
    overrides,
    plain,
    split_overrides,
    writable,
)
from mcec.config import ConfigError, load_env_config
from mcec.envs import make_vec_env
from mcec.policies import make_policy


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("demo", help="run one short episode and draw the final state",
                       description=plain(__doc__))
    add_env_args(p)
    p.add_argument("--controller", default="njnp",
                   help="registered controller (default: njnp, nearest job next)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, default=Path("runs/demo"), help="output folder")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.table import Table

    from mcec.policies import registered

    if args.controller not in registered():
        raise ConfigError(f"--controller: unknown controller {args.controller!r}; known: "
                          f"{sorted(registered())}")
    if args.seed < 0:
        raise ConfigError(f"--seed must be >= 0, got {args.seed}")
    writable(args.out)
    env_over, ctl = split_overrides(overrides(args))
    cfg = load_env_config(args.preset, env_over)
    env = make_vec_env(1, cfg)
    try:
        policy = make_policy(args.controller, **controller_kwargs([args.controller], ctl)[
            args.controller])
    except TypeError as exc:  # a controller without a config model got an unknown argument
        raise ConfigError(f"controller.*: {exc}") from None
    obs, _ = env.reset(seed=args.seed)
    policy.reset(env, np.ones(1, dtype=bool))
    trails: list[list[np.ndarray]] = [[p[:2].copy()] for p in env.core.state.uav_pos[0]]
    episode = None
    targets = np.full(cfg.scenario.num_uavs, -1)
    last_state = env.core.state.select(slice(0, 1))
    while episode is None:
        obs, _, _, _, info = env.step(policy.act(obs, env))
        if info["episode_done"][0]:
            episode = {k: float(v[0]) for k, v in info["episode"].items()}
        else:
            last_state = env.core.state.select(slice(0, 1))
            targets = info["charging_target"][0]
            for j, p in enumerate(last_state.uav_pos[0]):
                trails[j].append(p[:2].copy())
    table = Table(title=f"mcec demo: {args.controller} on {args.preset}, seed {args.seed}")
    table.add_column("metric")
    table.add_column("value", justify="right")
    for k, v in episode.items():
        table.add_row(k, f"{v:.4g}")
    Console().print(table)

    from matplotlib.image import imsave

    from mcec.envs.render import draw_field

    img = draw_field(cfg, last_state.node_xy[0], last_state.energy[0], last_state.alive[0],
                     last_state.uav_pos[0], [np.array(t[-200:]) for t in trails], targets >= 0,
                     title=f"{args.controller}: slot {int(last_state.t[0])}, "
                     f"dead {int(episode['dead_nodes'])}/{cfg.scenario.num_nodes}")
    args.out.mkdir(parents=True, exist_ok=True)
    path = args.out / "final_state.png"
    imsave(path, img)
    print(f"picture of the final state: {path}")
    return 0
