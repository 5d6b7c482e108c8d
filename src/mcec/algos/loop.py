"""The round loop both trainers share (:class:`mcec.algos.trainer.Trainer` and
:class:`mcec.algos.ppo.PPOTrainer`): play rounds until the episode budget, log them, evaluate and
checkpoint on their intervals, and end with an evaluation and a checkpoint of the final state;
and the validation step they share (:func:`validate`, :func:`record_evaluation`)."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from mcec.algos.checkpoint import BEST, save_checkpoint
from mcec.algos.rollout import evaluate_bssn, run_episodes, summarize
from mcec.config import EnvConfig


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
            if crossed(before, tr.episodes, cfg.evaluation.interval):
                tr.evaluate()
            if crossed(before, tr.episodes, cfg.checkpoints.interval):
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


def validate(policy: Any, env_cfg: EnvConfig | None, make_env: Callable[[int], Any],
             seeds: Sequence[int]) -> dict[str, float]:
    """The policy's episode metrics on the validation ``seeds``: the BSSN evaluator where the
    env config is known, else the episodes of ``make_env``'s vec env."""
    if env_cfg is not None:
        return evaluate_bssn(policy, env_cfg, list(seeds))
    return summarize(run_episodes(make_env(len(seeds)), policy, list(seeds)))


def selection_score(row: dict[str, Any]) -> tuple[float, ...]:
    """What ``evaluation.keep_best`` maximizes: (survival rate, average residual energy) on the
    BSSN env, the episode reward elsewhere."""
    if "survival_rate" in row:
        return (float(row["survival_rate"]), float(row.get("avg_residual_energy_j", 0.0)))
    return (float(row.get("episode_reward", 0.0)),)


def record_evaluation(tr: Any, res: dict[str, float],
                      best_state: Callable[[], dict[str, Any]]) -> dict[str, Any]:
    """Log an evaluation's row (eval.csv, TensorBoard) and, with ``evaluation.keep_best``, write
    ``best_state()`` as the best checkpoint when the row's :func:`selection_score` is the
    highest so far. Returns the row."""
    row = {"episode": tr.episodes, "env_steps": tr.env_steps, **res}
    tr.logger.evaluation(row)
    tr.last_eval, tr.last_eval_episode = row, tr.episodes
    if tr.cfg.evaluation.keep_best:
        score = selection_score(row)
        if tr.best_score is None or score > tr.best_score:
            tr.best_score, tr.best_episode = score, tr.episodes
            save_checkpoint(Path(tr.run_dir) / "checkpoints" / BEST, best_state(), keep=None)
    return row
