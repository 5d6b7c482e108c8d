"""``build_report(folder)``: every figure and table of a run or sweep folder, from its files
alone, gathered in ``report.md`` and a self-contained ``report.html``.

Outputs (in ``folder/report`` by default): fig2..fig6 (PNG and PDF), fig6-training, fig3,
animation.gif, scaling-*.png/pdf for grid sweeps, table2.csv (long: ours and the paper's),
comparisons.csv (pairs of learned methods), metrics.csv (complementary metrics), results.csv
(the index), report.md, report.html.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from mcec.config import ConfigError, flatten
from mcec.experiments.results import load_results
from mcec.report import style
from mcec.report.claims import budget_banner, hypothesis_blocks, methods_table, ordering_sentence
from mcec.report.data import Group, grid_manifests, labels_of, paper_groups
from mcec.report.document import Block, Code, Heading, Image, Para, Table, to_markdown
from mcec.report.figures import (
    FigureFile,
    fig2_learning,
    fig4_energy,
    fig5_throughput,
    fig6_nodes,
    fig6_training,
)
from mcec.report.html import to_html
from mcec.report.scaling import grid_paired, scaling_figure, tradeoff_figure
from mcec.report.tables import (
    EXTRA_METRICS,
    PAIRED_NOTE,
    TABLE2_METRICS,
    UNITS_NOTE,
    compare_note,
    comparison_display,
    comparison_frame,
    display,
    num,
    paired_display,
    paired_frame,
    paired_metrics,
    stats_frame,
    table2_frame,
    training_frame,
)
from mcec.report.trajectories import animation, fig3_trajectories

STATS_NOTE = ("Cells: mean ± sample std. n counts the units of variation: training seeds for a "
              "learned method (each first averaged over its held-out episodes), held-out "
              "episodes for a heuristic (no training seed). Every method ran on the same "
              "held-out evaluation seeds (1,000,000 + k), never trained on. table2.csv adds "
              "95% intervals of the mean: Student-t for the reward; for a bounded metric "
              "(energy, counts, rates) the percentile bootstrap with 10 or more units, and with "
              "fewer the t-interval cut to the metric's range, so none reaches below 0.")
PAPER_NOTE = ("The paper's values are copied from its Table 2 (mean ± the value it prints); "
              "methods it does not report have '-'.")


def software_versions() -> dict[str, str]:
    from mcec.experiments.runner import RUN_PACKAGES, versions

    return versions((*RUN_PACKAGES, "matplotlib", "pydantic", "gymnasium", "pettingzoo",
                     "imageio", "ray"))


def env_differences(env: dict[str, Any]) -> list[str]:
    """Dotted keys where ``env`` (an EnvConfig dump) differs from the paper preset."""
    from mcec.config import load_env_config

    paper = load_env_config("paper").model_dump(mode="json")
    return [f"{sec}.{k} = {v} (paper preset: {paper[sec][k]})"
            for sec, fields in env.items() for k, v in fields.items()
            if paper.get(sec, {}).get(k) != v]


def _img(f: FigureFile | None) -> list[Block]:
    return [] if f is None else [Image(f.key, f.title, f.caption, f.png, f.pdf)]


def _group_blocks(group: Group, out: Path, prefix: str, frames: int) -> list[Block]:
    done = group.done
    learned = done[done["kind"] == "learned"]
    first = group.run_yaml(str(done["run_id"].iloc[0]))
    ev = first.get("eval", {})
    banner = budget_banner(group)
    ep = group.episodes
    n_maps = int(ep.loc[ep["layout_set"] == "heldout", "layout"].nunique()) if group.heldout else 0
    layouts = (f" on {n_maps} held-out node maps (layout seeds 1,000,000 + k, never "
               "trained or tuned on); the configuration's own map beside them" if group.heldout
               else " on the configuration's own node map only")
    blocks: list[Block] = [
        *([banner] if banner else []),
        *hypothesis_blocks(group.manifest),
        Para(f"Training seeds of the learned methods: "
             f"{sorted(int(s) for s in learned['seed'].unique()) or 'none'}. "
             f"Held-out evaluation: {ev.get('seeds')} seeds x {ev.get('episodes')} episode(s) "
             f"of {first['env']['scenario']['episode_steps']} slots of "
             f"{first['env']['scenario']['slot_s']} s{layouts}."),
        methods_table(group),
    ]
    if group.own_map_only:
        blocks.append(Para("Played on the configuration's own node map only (no held-out maps), "
                           "so their rows below are on that map: "
                           + ", ".join(style.label(m, group.labels) for m in group.own_map_only)
                           + "."))
    diffs = env_differences(first["env"])
    blocks.append(Para("Environment: the paper preset (Table 1)." if not diffs else
                       "Environment: the paper preset except " + "; ".join(diffs) + "."))
    t2 = table2_frame(group)
    if not t2.empty:
        t2.to_csv(out / f"{prefix}table2.csv", index=False)
        where = "held-out node maps" if group.heldout else "the configuration's node map"
        blocks.append(Table(f"Table 2: quantitative comparison on {where} (ours, and the "
                            "paper's)", display(t2, TABLE2_METRICS, True, group.labels),
                            f"{STATS_NOTE} {PAPER_NOTE} {UNITS_NOTE}"))
    if group.heldout and not group.episodes_fixed.empty:
        fixed = replace(group, episodes=group.episodes_fixed)
        tf = table2_frame(fixed)
        tf.to_csv(out / f"{prefix}table2-fixed.csv", index=False)
        blocks.append(Table("Table 2 on the configuration's own node map (the one the learned "
                            "methods trained on), beside the held-out maps above",
                            display(tf, TABLE2_METRICS, True, group.labels), STATS_NOTE))
    order = ordering_sentence(group)
    if order is not None:
        blocks.append(order)
    compared = paired_metrics(group)
    paired = paired_frame(group, compared)
    if not paired.empty:
        paired.to_csv(out / f"{prefix}paired.csv", index=False)
        blocks.append(Table("Learned methods against the best heuristics, paired on the same "
                            "episodes", paired_display(paired, group.labels, compared),
                            PAIRED_NOTE))
    pairs = comparison_frame(group)
    if not pairs.empty:
        pairs.to_csv(out / f"{prefix}comparisons.csv", index=False)
        blocks.append(Table("Learned methods compared",
                            comparison_display(pairs, labels=group.labels),
                            compare_note(pairs)))
    blocks += _img(fig2_learning(group, out, prefix))
    blocks += _img(fig3_trajectories(group, out, prefix))
    blocks += _img(fig4_energy(group, out, prefix))
    blocks += _img(fig5_throughput(group, out, prefix))
    blocks += _img(fig6_nodes(group, out, prefix))
    blocks += _img(fig6_training(group, out, prefix))
    anim = animation(group, out, prefix, max_frames=frames) if frames > 0 else None
    if anim is not None:
        blocks.append(Image("animation", "Animation of one evaluated episode", anim[1], anim[0]))
    extra = stats_frame(group, EXTRA_METRICS)
    if not extra.empty:
        extra.to_csv(out / f"{prefix}metrics.csv", index=False)
        blocks.append(Table("Complementary metrics",
                            display(extra, EXTRA_METRICS, False, group.labels),
                            "Same statistics as Table 2. Dead nodes at the episode's end; min "
                            "energy over nodes and slots; collisions summed over the episode."))
    tr = training_frame(group)
    if not tr.empty:
        blocks.append(Table("Training runs", tr))
    return blocks


SCALING_EXTRA = (("min_residual_energy_j", "Min energy (J)"), ("collisions", "Collisions"),
                 ("safety_interventions", "Shield interventions"))


def _scaling_blocks(root: Path, index: pd.DataFrame, out: Path) -> list[Block]:
    blocks: list[Block] = []
    for man in grid_manifests(root):
        key = str(man["_key"])
        kind = "Scenarios" if "preset" in man["spec"]["grid"] else "Scaling"
        blocks.append(Heading(f"{kind}: sweep {key}"))
        blocks += hypothesis_blocks(man)
        train_env = man["spec"].get("train_env") or {}
        if train_env:
            flat = ", ".join(f"{k} = {v}" for k, v in flatten(train_env).items())
            blocks.append(Para(f"The learned methods are trained with {flat} and evaluated "
                               "unchanged at every grid point (a transfer study); the "
                               "heuristics run at each point."))
        fig, trade = tradeoff_figure(man, index, out)
        blocks += _img(fig)
        if not trade.empty:
            trade.to_csv(out / f"tradeoff-{key.replace('/', '_')}.csv", index=False)
        blocks += _grid_paired_blocks(man, index, out)
        for axis in man["grid"]:
            if axis == "preset":
                blocks += _scenario_blocks(key, [str(p) for p in man["spec"]["grid"]["preset"]],
                                           index[index["sweep"] == key], out)
                continue
            fig, st = scaling_figure(man, index, axis, out)
            blocks += _img(fig)
            if st.empty:
                continue
            slug = key.replace("/", "_")
            st.to_csv(out / f"scaling-{slug}-{axis.replace('.', '_')}.csv", index=False)
            rows = []
            for (m, x), g in st.groupby(["method", axis], sort=False):
                r = g.set_index("metric")
                rows.append({"Method": style.label(str(m), labels_of(index)), axis: x,
                             "n": int(r["n"].iloc[0]),
                             "Survival (%)": f"{num(100 * r.loc['survival_rate', 'mean'])} ± "
                                             f"{num(100 * r.loc['survival_rate', 'std'])}",
                             "Avg residual energy (J)":
                                 f"{num(r.loc['avg_residual_energy_j', 'mean'])} ± "
                                 f"{num(r.loc['avg_residual_energy_j', 'std'])}",
                             **{lab: f"{num(r.loc[k, 'mean'])} ± {num(r.loc[k, 'std'])}"
                                for k, lab in SCALING_EXTRA if k in r.index}})
            blocks.append(Table(f"{key}: against {axis}", pd.DataFrame(rows)))
    return blocks


def _grid_paired_blocks(man: dict[str, Any], index: pd.DataFrame, out: Path) -> list[Block]:
    """The paired table of :func:`_group_blocks`, at every grid point of the sweep."""
    key = str(man["_key"])
    long = grid_paired(man, index)
    if long.empty:
        return []
    long.to_csv(out / f"paired-{key.replace('/', '_')}.csv", index=False)
    labels = labels_of(index)
    metrics = paired_metrics(Group(key, index, man))  # the hypothesis's metric first
    shown = []
    for point, g in long.groupby("point", sort=False):
        shown.append(paired_display(g, labels, metrics).assign(**{"Grid point": point}))
    frame = pd.concat(shown, ignore_index=True)
    frame = frame[["Grid point", *[c for c in frame.columns if c != "Grid point"]]]
    return [Table(f"{key}: learned methods against the best heuristics and the hypothesis's "
                  "baseline, paired on the same episodes, at each grid point", frame,
                  PAIRED_NOTE + " Each grid point's runs only: its own environment, its own "
                  "heuristic runs.")]


def _scenario_blocks(key: str, presets: list[str], index: pd.DataFrame, out: Path
                     ) -> list[Block]:
    from mcec.report.scenarios import scenario_facts, scenario_stats, scenario_tables

    st = scenario_stats(index)
    if st.empty:
        return []
    st.to_csv(out / f"scenarios-{key.replace('/', '_')}.csv", index=False)
    blocks: list[Block] = [Table("Scenarios (resolved configuration of their runs)",
                                 scenario_facts(index, presets),
                                 "Information: what the heuristics may read "
                                 "(information.model, docs/model.md); learned actors read their "
                                 "observation (eq. 11) under every model.")]
    for title, frame in scenario_tables(st, presets, labels_of(index)):
        blocks.append(Table(f"{title}, method by scenario", frame, STATS_NOTE))
    return blocks


def _status_blocks(index: pd.DataFrame) -> list[Block]:
    bad = index[index["status"] != "done"].drop_duplicates("run_id")
    if bad.empty:
        return []
    frame = bad[["run_id", "status", "error"]].fillna("")
    return [Heading("Runs that did not complete"),
            Table("Failed or incomplete runs (not in the figures)", frame,
                  "A failed run's traceback is in its error.txt; run the sweep again to redo it.")]


def _config_blocks(root: Path, groups: list[Group], index: pd.DataFrame) -> list[Block]:
    from mcec.experiments.results import load_manifests

    blocks: list[Block] = [Heading("Configuration")]
    for man in load_manifests(root):
        blocks.append(Code(f"Sweep {man['_key']} (as loaded)",
                           yaml.safe_dump(man["spec"], sort_keys=False)))
    for g in groups:
        first = g.run_yaml(str(g.done["run_id"].iloc[0]))
        blocks.append(Code(f"{g.name}: resolved environment", yaml.safe_dump(first["env"],
                                                                             sort_keys=False)))
        lr = g.done[g.done["kind"] == "learned"]
        tcfg = g.run_yaml(str(lr["run_id"].iloc[0])) if len(lr) else {}
        if tcfg.get("train"):
            blocks.append(Code(f"{g.name}: training configuration of {lr['run_id'].iloc[0]} "
                               "(the others differ in algo and seed)",
                               yaml.safe_dump(tcfg["train"], sort_keys=False)))
    return blocks


def _version_blocks(index: pd.DataFrame) -> list[Block]:
    from mcec.experiments import runfolder as rf

    used: dict[str, set[str]] = {}
    for p in index.drop_duplicates("run_id")["path"]:
        for k, v in rf.read_done(Path(str(p))).get("versions", {}).items():
            used.setdefault(k, set()).add(str(v))
    here = software_versions()
    keys = list(dict.fromkeys([*used, *here]))
    frame = pd.DataFrame([{"software": k, "runs used": ", ".join(sorted(used.get(k, {"-"}))),
                           "report built with": here.get(k, "-")} for k in keys])
    return [Heading("Software versions"), Table("Versions", frame)]


def build_report(folder: str | Path, out: str | Path | None = None, *,
                 animation_frames: int = 60, title: str | None = None,
                 log: Callable[[str], None] | None = None) -> Path:
    """Build the report of a run or sweep folder from its files; returns ``report.html``.

    Args:
        folder: a sweep folder (``runs/``, ``sweeps/``), a folder of run folders, or one run.
        out: the report folder (default ``folder/report``); its files are overwritten.
        animation_frames: frames of the GIF (0: no animation).
    """
    root = Path(folder)
    index = load_results(root)
    if index.empty:
        raise ConfigError(f"{root}: no run folders (run.yaml) found")
    outdir = Path(out) if out is not None else root / "report"
    outdir.mkdir(parents=True, exist_ok=True)
    index.to_csv(outdir / "results.csv", index=False)
    say = log or (lambda _msg: None)
    groups = [g for g in paper_groups(root, index) if not g.done.empty]
    counts = index.drop_duplicates("run_id")["status"].value_counts().to_dict()
    blocks: list[Block] = [Para(
        f"Built by mcec report from the run folders under {root.resolve()} on "
        f"{time.strftime('%Y-%m-%d %H:%M')}: " + ", ".join(f"{v} {k}" for k, v in
                                                           sorted(counts.items())) +
        " runs. Every number and figure below is read from those folders' files.")]
    for g in groups:
        say(f"group {g.name}: {len(g.done)} runs")
        prefix = f"{g.slug}-" if len(groups) > 1 else ""
        heading = ("The paper's evaluation (section 5.2)" if len(groups) == 1
                   else f"Evaluation: {g.name}")
        blocks += [Heading(heading), *_group_blocks(g, outdir, prefix, animation_frames)]
    blocks += _scaling_blocks(root, index, outdir)
    blocks += _status_blocks(index)
    blocks += _config_blocks(root, groups, index)
    blocks += _version_blocks(index)
    name = title or f"MCEC-MADDPG reproduction: {root.resolve().name}"
    (outdir / "report.md").write_text(to_markdown(name, blocks, outdir))
    html_path = outdir / "report.html"
    html_path.write_text(to_html(name, blocks))
    return html_path
