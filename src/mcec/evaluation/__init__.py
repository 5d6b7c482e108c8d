"""The evaluation harness: run any controller on fixed evaluation seeds and report Table 2.

Python API (the ``mcec evaluate`` command wraps it)::

    from mcec.config import load_env_config
    from mcec.evaluation import eval_seeds, evaluate, write_run
    from mcec.policies import make_policy

    cfg = load_env_config("paper")
    res = evaluate(make_policy("njnp"), cfg, eval_seeds(10), episodes=1)
    res.episodes  # pandas DataFrame, one row per episode
    write_run(Path("runs/evaluate/njnp"), [res], cfg, eval_seeds(10), episodes=1)
"""

from mcec.evaluation.harness import EvalResult, evaluate
from mcec.evaluation.report import REPORT_METRICS
from mcec.evaluation.runfolder import summarize_results, write_run
from mcec.evaluation.seeds import (
    EVAL_SEED_BASE,
    TRAIN_SEED_LIMIT,
    VALIDATION_START,
    check_train_seeds,
    eval_seeds,
)
from mcec.evaluation.stats import summarize, summary_table

__all__ = [
    "EVAL_SEED_BASE",
    "REPORT_METRICS",
    "TRAIN_SEED_LIMIT",
    "VALIDATION_START",
    "EvalResult",
    "check_train_seeds",
    "eval_seeds",
    "evaluate",
    "summarize",
    "summarize_results",
    "summary_table",
    "write_run",
]
