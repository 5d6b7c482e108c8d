"""What the report says before and around its numbers: the training budget, the pre-registered
hypothesis and any seeds added after results, the methods by what was run, and how our ordering
compares with the paper's. Every sentence is computed from the run folders."""

from __future__ import annotations

import itertools
import json
from typing import Any

import pandas as pd

from mcec.report import style
from mcec.report.data import Group
from mcec.report.document import Block, Para, Table

PAPER_BUDGET_SLOTS = 5000 * 500
"""Table 1's training budget: K = 5000 episodes of T = 500 slots."""

SMOKE_FRACTION = 0.01
"""Below this share of Table 1's budget a learned method is called essentially untrained."""


def trained_slots(group: Group) -> list[int]:
    """Training slots (episodes x episode length) of each learned run of the group."""
    out = []
    for run_id in group.done[group.done["kind"] == "learned"]["run_id"]:
        spec = group.run_yaml(str(run_id))
        if not spec.get("train"):  # a policy evaluated from elsewhere: its budget is unknown here
            continue
        env = spec.get("train_env") or spec["env"]
        out.append(int(spec["train"]["episodes"]) * int(env["scenario"]["episode_steps"]))
    return out


def budget_banner(group: Group) -> Para | None:
    """A warning when the learned methods trained on a small share of Table 1's budget; a
    smoke-scale one says they are essentially untrained and not comparable to the paper."""
    slots = [s for s in trained_slots(group) if s > 0]
    if not slots:
        return None
    share = max(slots) / PAPER_BUDGET_SLOTS
    if share < SMOKE_FRACTION:
        return Para(f"**Smoke scale: the learned methods are essentially untrained.** They "
                    f"trained for at most {max(slots):,} slots, {100 * share:.2g}% of Table 1's "
                    "K x T = 2,500,000. This report checks the pipeline; its learned rows are "
                    "not comparable to the paper's, nor a result about the methods.")
    if share < 1.0:
        return Para(f"Training budget: the learned methods trained for at most {max(slots):,} "
                    f"slots, {100 * share:.2g}% of Table 1's K x T = 2,500,000.")
    return None


def hypothesis_blocks(manifest: dict[str, Any] | None) -> list[Block]:
    """The sweep's ``hypothesis:`` and the seeds it fixed, as written before it ran, and the
    sweep's extensions after results existed."""
    if not manifest:
        return []
    spec = manifest.get("spec") or {}
    blocks: list[Block] = []
    hyp = spec.get("hypothesis")
    if hyp:
        blocks.append(Para(
            f"Pre-registered hypothesis: {hyp['claim']} Metric: {hyp['metric']}. Comparison: "
            f"{hyp['comparison']}. Test: {hyp['test']}, alpha = {hyp['alpha']}. Training seeds "
            f"fixed in the sweep file: {spec.get('seeds')}; held-out evaluation: "
            f"{(spec.get('eval') or {}).get('seeds')} seeds x "
            f"{(spec.get('eval') or {}).get('layouts', 0)} layouts."))
    for h in manifest.get("history") or []:
        parts = []
        if h.get("training_seeds_added"):
            parts.append(f"training seeds {h['training_seeds_added']} added")
        if h.get("training_seeds_removed"):
            parts.append(f"training seeds {h['training_seeds_removed']} removed")
        for key in ("seeds", "layouts", "episodes"):
            if f"eval_{key}" in h:
                was, now = h[f"eval_{key}"]
                parts.append(f"evaluation {key} changed from {was} to {now}")
        for key in ("added", "removed"):
            if h.get(f"methods_{key}"):
                parts.append(f"methods {h[f'methods_{key}']} {key}")
        if h.get("hypothesis_changed"):
            parts.append("the hypothesis was edited")
        if h.get("tuned_changed"):
            parts.append("the tuning files changed")
        blocks.append(Para(f"**Sweep changed after results existed** ({h['when']}, "
                           f"{h['runs_done_before']} runs done before): {'; '.join(parts)}. "
                           "A test over what was added after a look is not that of a fixed "
                           "design."))
    return blocks


def methods_table(group: Group) -> Table:
    """Every method: its name in the tables, what was run, and Table 1 changes."""
    from mcec.experiments.names import hyperparameter_changes, method_name

    rows = []
    done = group.done.drop_duplicates("method")
    for m in style.ordered(done["method"].unique()):
        spec = group.run_yaml(str(done[done["method"] == m]["run_id"].iloc[0]))
        train = spec.get("train")
        learned = bool((done[done["method"] == m]["kind"] == "learned").any())
        if learned and not train:
            what, hyper, budget = "a trained policy (its training folder is not here)", "-", "-"
        elif train is not None:
            what = method_name(train, spec.get("train_env"), spec.get("env"))
            hyper = ", ".join(f"{k} {v}" for k, v in hyperparameter_changes(train).items())
            budget = f"{train['episodes']} episodes"
        else:
            what = "heuristic, parameters: " + json.dumps(spec.get("controller") or {})
            hyper, budget = "-", "-"
        rows.append({"Method": style.label(m, group.labels), "What was run": what,
                     "Table 1 hyperparameters changed": hyper or "none", "Training": budget})
    return Table("Methods", pd.DataFrame(rows),
                 "'MCEC-MADDPG' and 'IDDPG' name only the paper's method (MLP actors on eq. 11 "
                 "observations, velocity actions, the paper's critics, the eq. 14 reward, no "
                 "prior, guide or extra observation); any other configuration is named by what "
                 "it changes (mcec.experiments.names).")


def ordering_sentence(group: Group) -> Para | None:
    """How our ordering of the paper's methods and their survival rates compare with its
    Table 2, on the methods both have."""
    from mcec.experiments.names import PAPER_NAMES
    from mcec.report.tables import PAPER_TABLE2

    ep = group.episodes
    if ep.empty or "survival_rate" not in ep:
        return None
    ours = ep.groupby("method")["survival_rate"].mean()
    common = [m for m in PAPER_TABLE2 if m in ours.index]
    if len(common) < 2:
        return None
    paper = {m: PAPER_TABLE2[m]["survival_rate"][0] for m in common}
    p_order = sorted(common, key=lambda m: -paper[m])
    o_order = sorted(common, key=lambda m: -float(ours[m]))
    labels = group.labels

    def names(order: list[str], value: dict[str, float], own: dict[str, str]) -> str:
        out = style.label(order[0], own)
        for prev, m in itertools.pairwise(order):
            tie = abs(value[prev] - value[m]) <= 1e-9 * max(1.0, abs(value[m]))
            out += (" = " if tie else " > ") + style.label(m, own)
        return out

    where = "held-out layouts" if group.heldout else "the configuration's node map"
    mine = {m: 100 * float(ours[m]) for m in common}

    def span(values: list[float]) -> str:
        lo, hi = min(values), max(values)
        return f"{lo:.4g}%" if abs(hi - lo) <= 1e-9 * max(1.0, hi) else f"{lo:.4g}-{hi:.4g}%"

    text = (f"Survival ordering, paper: {names(p_order, paper, PAPER_NAMES)} "
            f"({span(list(paper.values()))}); ours on {where}: {names(o_order, mine, labels)} "
            f"({span(list(mine.values()))}).")
    learned = [m for m in common if m in ("maddpg", "iddpg")]
    heur = [m for m in common if m not in learned]
    if learned and heur:
        low = min(mine[m] for m in learned)
        above = [h for h in heur if mine[h] > low + 1e-9]
        tied = [h for h in heur if abs(mine[h] - low) <= 1e-9]
        if above:
            text += (f" Unlike the paper, heuristics are above a learned method here "
                     f"({len(above)} of {len(heur)}): our ordering reverses its "
                     "heuristics-below-learning one.")
        elif tied:
            text += (f" Unlike the paper, heuristics tie with a learned method here ({len(tied)} "
                     f"of {len(heur)}): survival does not separate them as it does there.")
        else:
            text += " As in the paper, every learned method is above every heuristic."
    text += " The labels say what each of our methods ran; only rows named as the paper's are "
    text += "its method."
    return Para(text)

