"""The evaluation harness: run any controller on fixed evaluation seeds and report Table 2.

Python API (the ``mcec evaluate`` command wraps it)::

    from mcec.config import load_env_config
    from mcec.evaluation import eval_seeds, evaluate, write_run
    from mcec.policies import make_policy

    cfg = load_env_config("paper")
    res = evaluate(make_policy("njnp"), cfg, eval_seeds(10), episodes=1)
    res.episodes  # pandas DataFrame, one row per episode
    write_run(Path("runs/evaluate/njnp"), [res], cfg, eval_seeds(10), episodes=1)
    # the same 10 seeds on each of 5 held-out node maps (50 episodes), besides the config's own
    res = evaluate_layouts(make_policy("njnp"), cfg, eval_seeds(10), heldout_layouts(5))
"""

from mcec.evaluation.harness import EvalResult, evaluate, evaluate_layouts
from mcec.evaluation.metrics import REPORT_METRICS
from mcec.evaluation.runfolder import summarize_results, write_run
from mcec.evaluation.seeds import (
    EVAL_SEED_BASE,
    LAYOUT_TEST_BASE,
    TRAIN_LAYOUT_LIMIT,
    TRAIN_SEED_LIMIT,
    VALIDATION_START,
    check_train_seeds,
    eval_seeds,
    heldout_layouts,
    train_layouts,
)
from mcec.evaluation.stats import summarize, summary_table

__all__ = [
    "EVAL_SEED_BASE",
    "LAYOUT_TEST_BASE",
    "REPORT_METRICS",
    "TRAIN_LAYOUT_LIMIT",
    "TRAIN_SEED_LIMIT",
    "VALIDATION_START",
    "EvalResult",
    "check_train_seeds",
    "eval_seeds",
    "evaluate",
    "evaluate_layouts",
    "heldout_layouts",
    "summarize",
    "summarize_results",
    "summary_table",
    "train_layouts",
    "write_run",
]
