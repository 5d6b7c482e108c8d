"""The round loop both trainers share (:class:`mcec.algos.trainer.Trainer` and
:class:`mcec.algos.ppo.PPOTrainer`): play rounds until the episode budget, log them, evaluate and
checkpoint on their intervals, and end with an evaluation and a checkpoint of the final state."""

from __future__ import annotations

import time
from typing import Any, Protocol

import numpy as np


class RoundTrainer(Protocol):
    """What :func:`run_rounds` needs of a trainer."""

    cfg: Any
    episodes: int
    wall_s: float
    progress: bool
    logger: Any
    last_eval_episode: int
    last_save_episode: int

    def _round(self) -> tuple[list[dict[str, Any]], dict[str, float]]: ...
    def evaluate(self) -> dict[str, float]: ...
    def save(self) -> Any: ...


def crossed(before: int, after: int, interval: int) -> bool:
    """Whether a multiple of ``interval`` lies in (before, after]."""
    return interval > 0 and after // interval > before // interval


def run_rounds(tr: RoundTrainer) -> None:
    """Rounds until ``tr.cfg.episodes``; the final evaluation and checkpoint happen once, also
    when a resumed run had already played its budget."""
    from tqdm import tqdm

    cfg = tr.cfg
    t0, wall0 = time.perf_counter(), tr.wall_s
    bar = tqdm(total=cfg.played_episodes, initial=tr.episodes, disable=not tr.progress,
               unit="ep", dynamic_ncols=True)
    try:
        while tr.episodes < cfg.episodes:
            before = tr.episodes
            rows, stats = tr._round()
            tr.wall_s = wall0 + time.perf_counter() - t0
            for row in rows:
                row.update(stats, wall_s=round(tr.wall_s, 3))
            tr.logger.episodes(rows, stats)
            bar.update(len(rows))
            if rows:
                reward = np.mean([r["episode_reward"] for r in rows])
                survival = np.mean([r.get("survival_rate", np.nan) for r in rows])
                bar.set_postfix(reward=f"{reward:.1f}", survival=f"{survival:.3f}",
                                refresh=False)
            if crossed(before, tr.episodes, cfg.eval_interval):
                tr.evaluate()
            if crossed(before, tr.episodes, cfg.checkpoint_interval):
                tr.save()
            tr.logger.flush()
        final_eval = tr.last_eval_episode != tr.episodes
        if final_eval:
            tr.evaluate()
        if final_eval or tr.last_save_episode != tr.episodes:
            tr.save()  # (again) so that a resume knows the final evaluation happened
    finally:
        bar.close()
        tr.logger.close()
