"""The Python route to what the command line does, for notebooks: :func:`evaluate` and
:func:`train` (``mcec.evaluate``, ``mcec.train``; imported on first use, so ``import mcec`` stays
light).

    >>> import mcec
    >>> res = mcec.evaluate("njnp", seeds=5, layouts=2, overrides={"scenario.episode_steps": 50})
    >>> res.episodes["avg_residual_energy_j"].mean()          # 10 episodes: 2 maps x 5 seeds
    >>> run = mcec.train("maddpg", episodes=8, overrides={"scenario.episode_steps": 50})
    >>> mcec.evaluate(run, seeds=5)                            # the trained policy, same harness
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from mcec.evaluation import EvalResult


def evaluate(controller: Any, preset: str | Path = "paper",
             overrides: Mapping[str, Any] | None = None, *, seeds: int = 10, layouts: int = 0,
             episodes: int = 1, progress: bool = False, **params: Any) -> EvalResult:
    """Play ``controller`` on the held-out seeds, as ``mcec evaluate``.

    Args:
        controller: a registered heuristic's name (``params`` are its parameters), a policy object
            (:class:`mcec.policies.Policy`), or a training run folder or checkpoint (a path).
        preset: env preset name or YAML file; ``overrides``: dotted env keys.
        seeds: held-out evaluation seeds 1,000,000 .. (``mcec.evaluation.eval_seeds``).
        layouts: held-out node maps to play each seed on instead of the preset's own map (0: its
            own map only).

    Returns:
        The :class:`mcec.evaluation.EvalResult`: ``episodes`` (one row per episode, with
        ``layout``), ``timeseries``, timings; ``mcec.evaluation.summarize_results([res])`` gives
        the mean, std and 95% interval per metric.
    """
    from mcec.config import load_env_config
    from mcec.evaluation import eval_seeds, evaluate_layouts, heldout_layouts

    cfg = load_env_config(preset, dict(overrides or {}))
    policy: Any
    if isinstance(controller, (str, Path)) and (isinstance(controller, Path)
                                                or Path(controller).exists()):
        from mcec.algos.policy import load_policy

        if params:
            raise TypeError(f"parameters {sorted(params)} apply to a heuristic, not a trained "
                            "policy")
        policy = load_policy(Path(controller), cfg)
    elif isinstance(controller, str):
        from mcec.policies import make_policy

        policy = make_policy(controller, **params)
    else:
        policy = controller
    return evaluate_layouts(policy, cfg, eval_seeds(seeds), heldout_layouts(layouts), episodes,
                            include_fixed=layouts == 0, progress=progress)


def train(algo: str = "maddpg", preset: str | Path = "paper",
          overrides: Mapping[str, Any] | None = None, *, out: str | Path | None = None,
          progress: bool = False, **fields: Any) -> Path:
    """Train ``algo`` (maddpg, iddpg, matd3; mappo, ippo with mcec[torchrl]) as ``mcec train``;
    returns the run folder.

    ``fields`` are :class:`mcec.algos.TrainConfig` fields (``episodes=400, seed=1``);
    ``overrides`` are dotted env keys. The run folder (default ``runs/train/ALGO-sSEED-TIME``)
    holds the config, the curves, the checkpoints and the final evaluation (summary.json).
    """
    import time

    from mcec.algos import TrainConfig, bssn_factory, make_trainer
    from mcec.config import build, load_env_config

    cfg = build(TrainConfig, {**fields, "algo": algo}, prefix="train")
    env_cfg = load_env_config(load_env_config(preset, dict(overrides or {})), cfg.env_overrides)
    run = Path(out) if out is not None else Path("runs/train") / (
        f"{cfg.algo}-s{cfg.seed}-{time.strftime('%Y%m%d-%H%M%S')}")
    make_trainer(cfg, bssn_factory(env_cfg), run, env_cfg, progress).train()
    return run
