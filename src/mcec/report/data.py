"""What a report draws, loaded from run folders only (no simulation, no training).

A *group* is a set of runs compared with each other on one scenario: the runs of one sweep
without a grid (``mcec reproduce`` writes one), or, for a folder without sweep manifests (a
single run folder, or a folder of run folders), all of them. Sweeps with a grid get the scaling
figures instead (:mod:`mcec.report.scaling`).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd

from mcec.algos.logger import metrics_file
from mcec.experiments import runfolder as rf
from mcec.experiments.results import load_frames, load_manifests


@dataclass
class Group:
    """The runs of one comparison and their files, as DataFrames."""

    name: str
    index: pd.DataFrame  # rows of mcec.experiments.load_results
    manifest: dict[str, Any] | None = None
    episodes: pd.DataFrame = field(default_factory=pd.DataFrame)  # held-out maps if played
    episodes_fixed: pd.DataFrame = field(default_factory=pd.DataFrame)  # own map beside them
    timeseries: pd.DataFrame = field(default_factory=pd.DataFrame)

    @property
    def done(self) -> pd.DataFrame:
        return self.index[self.index["status"] == "done"].drop_duplicates("run_id")

    def load(self) -> Group:
        from mcec.evaluation.runfolder import fixed_episodes, primary_episodes

        every = load_frames(self.index, "episodes.csv")
        self.episodes = primary_episodes(every)
        fixed = fixed_episodes(every)
        self.episodes_fixed = fixed if fixed is not None else pd.DataFrame()
        self.timeseries = load_frames(self.index, "timeseries.csv")
        return self

    @property
    def own_map_only(self) -> list[str]:
        """Methods of a held-out group whose runs played only their own map (an older run)."""
        if not self.heldout:
            return []
        ep = self.episodes
        has = ep.groupby("method")["layout_set"].apply(lambda s: bool((s == "heldout").any()))
        return sorted(str(m) for m, h in has.items() if not h)

    @property
    def heldout(self) -> bool:
        """Whether the group's results are on held-out node maps (``episodes``), with the
        configuration's own map beside them (``episodes_fixed``)."""
        return "layout_set" in self.episodes and bool(
            (self.episodes["layout_set"] == "heldout").any())

    def learned_runs(self) -> pd.DataFrame:
        d = self.done
        return d[(d["kind"] == "learned")
                 & d.apply(lambda r: metrics_file(train_dir(r)) is not None, axis=1)]

    def run_yaml(self, run_id: str) -> dict[str, Any]:
        """The run's ``run.yaml``; for an evaluate or train folder, its equivalent."""
        row = self.index.loc[self.index["run_id"] == run_id].iloc[0]
        path = Path(str(row["path"])) / rf.RUN_YAML
        if path.is_file():
            return yaml_load(path)
        from mcec.experiments.adopted import spec_of

        return spec_of(row)

    @functools.cached_property
    def labels(self) -> dict[str, str]:
        """Method -> the name that says what was run (the index's ``label``)."""
        return labels_of(self.index)

    @property
    def slug(self) -> str:
        """The group's name as a file-name prefix."""
        return self.name.replace("/", "_")


def train_dir(row: Any) -> Path:
    """The trainer's folder of an index row (a sweep run's ``train/``, or a train folder)."""
    value = row.get("train_dir")
    return Path(str(value)) if isinstance(value, str) else Path(str(row["path"])) / rf.TRAIN_DIR


def labels_of(index: pd.DataFrame) -> dict[str, str]:
    """Method -> the label of its runs. Where they differ (a tuned heuristic of a grid sweep,
    tuned per grid point), the part before the parameters with "(tuned per grid point)": one
    point's parameters must not name the others' rows."""
    if "label" not in index:
        return {}
    rows = index.dropna(subset=["label"])
    out: dict[str, str] = {}
    for method, group in rows.groupby(rows["method"].astype(str), sort=False):
        names = list(dict.fromkeys(group["label"].astype(str)))
        out[method] = (names[0] if len(names) == 1
                       else f"{names[0].split(' (')[0]} (parameters per grid point)")
    return out


def yaml_load(path: Path) -> dict[str, Any]:
    import yaml

    data = yaml.safe_load(path.read_text())
    return data if isinstance(data, dict) else {}


def paper_groups(root: Path, index: pd.DataFrame) -> list[Group]:
    """The groups of a folder (see the module doc), in manifest order."""
    manifests = load_manifests(root)
    if not manifests:
        return [Group("runs", index).load()] if len(index) else []
    out = []
    for man in manifests:
        if man.get("grid"):
            continue
        sub = index[index["sweep"] == man["_key"]]
        if len(sub):
            out.append(Group(str(man["_key"]), sub, man).load())
    return out


def grid_manifests(root: Path) -> list[dict[str, Any]]:
    return [m for m in load_manifests(root) if m.get("grid")]


def learning_curves(group: Group, window: int | None = None) -> tuple[pd.DataFrame, int]:
    """Per-episode training metrics of the group's learned runs, smoothed by a trailing mean
    over ``window`` episodes (default: a tenth of the run, 1 to 50); returns (frame, window)."""
    from mcec.algos.curves import learning_curves as curves

    runs = group.learned_runs()
    if runs.empty:
        return pd.DataFrame(), 0
    dirs = [train_dir(r) for _, r in runs.iterrows()]
    if window is None:
        longest = max(len(pd.read_csv(metrics_file(d) or d / "metrics.csv")) for d in dirs)
        window = max(1, min(50, longest // 10))
    df = curves(dirs, window)
    df["method"] = df["algo"]
    return df, window


def eval_curves(group: Group) -> pd.DataFrame:
    """The trainer's periodic held-out evaluations (``train/eval.csv``), tagged with method and
    seed."""
    frames = []
    for _, row in group.learned_runs().iterrows():
        path = train_dir(row) / "eval.csv"
        if path.is_file():
            df = pd.read_csv(path).drop_duplicates("episode", keep="last")
            df["method"], df["seed"] = row["method"], row["seed"]
            frames.append(df)
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()


def trajectory_run(group: Group, prefer: tuple[str, ...] = ("maddpg", "matd3", "iddpg")
                   ) -> pd.Series | None:
    """The run whose recorded episode Fig. 3 and the animation show: MADDPG's lowest training
    seed, else another learned method's (a variant's), else the first run with a trajectory."""
    d = group.done
    d = d[d["path"].map(lambda p: (Path(p) / rf.TRAJECTORY).is_file())]
    if d.empty:
        return None
    for m in prefer:
        sub = d[d["method"] == m]
        if len(sub):
            return sub.sort_values("seed").iloc[0]
    learned = d[d["kind"] == "learned"]
    if len(learned):
        return learned.sort_values(["method", "seed"]).iloc[0]
    return d.iloc[0]
