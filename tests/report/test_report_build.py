"""The report is built from run folders alone, with every figure, Table 2 beside the paper's
values, and a self-contained HTML that headless Chromium renders."""

from __future__ import annotations

import base64
import itertools
import os
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest

from mcec.cli import main
from mcec.experiments import load_results
from mcec.report import PAPER_TABLE2

FIGURES = ("fig2", "fig3", "fig4", "fig5", "fig6")
"""fig6-training is left out here: the tiny sweep's 20-slot training episodes have no deaths."""
CHROMIUM = os.environ.get("MCEC_CHROMIUM", "/usr/bin/chromium")


class Images(HTMLParser):
    """Every <img>: id -> src."""

    def __init__(self) -> None:
        super().__init__()
        self.images: dict[str, str] = {}

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = dict(attrs)
        if tag == "img":
            self.images[str(a.get("id"))] = str(a.get("src"))


@pytest.fixture(scope="module")
def report(sweep_root: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The report of a *copy* of the sweep folder, built with training and simulation disabled:
    it can only read files."""
    copy = tmp_path_factory.mktemp("copy") / "sweep"
    shutil.copytree(sweep_root, copy)
    mp = pytest.MonkeyPatch()

    def forbidden(*args: Any, **kwargs: Any) -> Any:
        raise AssertionError("the report must not train or simulate")

    import mcec.algos.trainer
    import mcec.envs.vector
    import mcec.evaluation.harness

    mp.setattr(mcec.evaluation.harness, "evaluate", forbidden)
    mp.setattr(mcec.algos.trainer.Trainer, "train", forbidden)
    mp.setattr(mcec.envs.vector.BSSNVecEnv, "step", forbidden)
    try:
        assert main(["report", str(copy), "--frames", "4"]) == 0
    finally:
        mp.undo()
    return copy / "report"


def test_every_figure_and_table_is_written(report: Path) -> None:
    for key in FIGURES:
        for ext in ("png", "pdf"):
            assert (report / f"{key}.{ext}").stat().st_size > 1000, f"{key}.{ext}"
    assert (report / "animation.gif").read_bytes()[:6] == b"GIF89a"
    assert (report / "scaling-grid-scenario_num_nodes.png").is_file()
    md = (report / "report.md").read_text()
    for key in FIGURES:
        assert f"]({key}.png)" in md
    assert "800 J capacitor" in md and "Table 2" in md
    assert not (report / "fig6-training.png").exists()
    assert "Smoke scale: the learned methods are essentially untrained" in md
    # the ordering sentence, computed from the numbers: every method keeps all nodes alive here
    assert ("Survival ordering, paper: MCEC-MADDPG > IDDPG > K-Means (61-87.5%); ours on the "
            "configuration's node map: ") in md
    assert "heuristics tie with a learned method here (1 of 1)" in md


def test_table2_is_ours_beside_the_papers(report: Path, sweep_root: Path) -> None:
    t2 = pd.read_csv(report / "table2.csv")
    df = load_results(sweep_root)
    tiny = df[df["sweep"] == "tiny"]
    for method in ("maddpg", "iddpg", "kmeans", "njnp"):
        assert method in set(t2["method"])
    # A learned method: the mean and std over its training seeds of each run's mean.
    runs = tiny[tiny["method"] == "maddpg"]["survival_rate"] * 100.0
    row = t2[(t2["method"] == "maddpg") & (t2["metric"] == "survival_rate")].iloc[0]
    assert row["n"] == 2 and row["unit_of"] == "training seeds"
    assert row["mean"] == pytest.approx(runs.mean()) and row["std"] == pytest.approx(runs.std())
    assert (row["paper_mean"], row["paper_std"]) == PAPER_TABLE2["maddpg"]["survival_rate"]
    # A heuristic: over its held-out episodes.
    ep = pd.read_csv(Path(tiny[tiny["method"] == "njnp"]["path"].iloc[0]) / "eval/episodes.csv")
    row = t2[(t2["method"] == "njnp") & (t2["metric"] == "episode_reward")].iloc[0]
    assert row["n"] == len(ep) == 3 and row["unit_of"] == "episodes"
    assert row["mean"] == pytest.approx(ep["episode_reward"].mean())
    assert np.isnan(row["paper_mean"])  # the paper has no NJNP
    kmeans = t2[(t2["method"] == "kmeans") & (t2["metric"] == "avg_residual_energy_j")]
    assert kmeans["paper_mean"].iloc[0] == 1350


@pytest.mark.filterwarnings("ignore:Precision loss")  # a seed-independent side, in scipy's check
def test_learned_methods_are_compared_over_training_seeds(report: Path,
                                                         sweep_root: Path) -> None:
    from scipy import stats

    pairs = pd.read_csv(report / "comparisons.csv")
    assert set(zip(pairs["method_a"], pairs["method_b"], strict=True)) == {("maddpg", "iddpg")}
    row = pairs[pairs["metric"] == "episode_reward"].iloc[0]
    df = load_results(sweep_root)
    tiny = df[df["sweep"] == "tiny"]
    a = tiny[tiny["method"] == "maddpg"]["episode_reward"].to_numpy()
    b = tiny[tiny["method"] == "iddpg"]["episode_reward"].to_numpy()
    assert row["diff"] == pytest.approx(a.mean() - b.mean())
    assert row["p_welch"] == pytest.approx(stats.ttest_ind(a, b, equal_var=False).pvalue)
    # Every split of the four run means into two pairs, as extreme as the observed one or more.
    both = np.concatenate([a, b])
    diffs = [both[list(k)].mean() - np.delete(both, list(k)).mean()
             for k in itertools.combinations(range(4), 2)]
    extreme = np.mean(np.abs(diffs) >= abs(a.mean() - b.mean()) - 1e-9)
    assert row["p_permutation"] == pytest.approx(extreme)
    md = (report / "report.md").read_text()
    assert "Learned methods compared" in md
    assert "with 2 + 2 seeds p cannot go below 0.33" in md and "3 + 3" not in md


def test_scaling_table_has_each_method_at_each_value(report: Path) -> None:
    st = pd.read_csv(report / "scaling-grid-scenario_num_nodes.csv")
    got = set(zip(st["method"], st["scenario.num_nodes"], strict=True))
    assert got == {(m, n) for m in ("njnp", "edf") for n in (10, 20)}


def test_tradeoff_figure_has_a_point_per_method_and_grid_value(report: Path) -> None:
    assert (report / "tradeoff-grid.png").stat().st_size > 1000
    st = pd.read_csv(report / "tradeoff-grid.csv")
    got = set(zip(st["method"], st["point"].astype(str), strict=True))
    assert got == {(m, n) for m in ("njnp", "edf") for n in ("10", "20")}
    assert set(st["metric"]) == {"avg_residual_energy_j", "min_residual_energy_j"}


def test_method_by_scenario_table(report: Path, sweep_root: Path) -> None:
    st = pd.read_csv(report / "scenarios-scenarios.csv")
    got = set(zip(st["method"], st["preset"], strict=True))
    assert got == {(m, p) for m in ("njnp", "idle") for p in ("paper", "scarce")}
    df = load_results(sweep_root)
    run = df[(df["sweep"] == "scenarios") & (df["method"] == "idle") & (df["preset"] == "scarce")]
    ep = pd.read_csv(Path(run["path"].iloc[0]) / "eval/episodes.csv")
    row = st[(st["method"] == "idle") & (st["preset"] == "scarce")
             & (st["metric"] == "min_residual_energy_j")].iloc[0]
    assert row["mean"] == pytest.approx(ep["min_residual_energy_j"].mean())
    assert row["n"] == len(ep) == 2
    md = (report / "report.md").read_text()
    assert "Survival rate (%), method by scenario" in md
    assert "charging (W)" in md and "information" in md


def test_html_is_self_contained_and_renders_in_chromium(report: Path, tmp_path: Path) -> None:
    html = report / "report.html"
    parser = Images()
    parser.feed(html.read_text())
    for key in FIGURES:
        src = parser.images.get(key, "")
        assert src.startswith("data:image/png;base64,"), f"{key} is not embedded"
        assert base64.b64decode(src.split(",", 1)[1])[:8] == b"\x89PNG\r\n\x1a\n"
    assert parser.images.get("animation", "").startswith("data:image/gif;base64,")
    assert all(src.startswith("data:") for src in parser.images.values())  # nothing fetched

    assert Path(CHROMIUM).is_file(), (
        f"{CHROMIUM} not found: the HTML test needs headless Chromium. Install it with "
        "`sh scripts/ensure_chromium.sh` (apt-get install chromium) or set MCEC_CHROMIUM")
    shot = tmp_path / "report.png"
    cmd = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
           "--no-first-run", "--disable-background-networking", "--disable-component-update",
           "--disable-sync", f"--user-data-dir={tmp_path / 'profile'}", f"--screenshot={shot}",
           "--window-size=1280,4000", html.resolve().as_uri()]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0 and shot.is_file(), proc.stderr[-2000:]
    import imageio.v3 as iio

    img = iio.imread(shot)
    assert img.shape[:2] == (4000, 1280)
    assert img[..., :3].std() > 20  # not a blank page
    assert (img[..., :3] < 250).mean() > 0.05  # something is drawn on much of it
    keep = os.environ.get("MCEC_TEST_ARTIFACTS")  # e.g. a CI artifact folder
    if keep:
        Path(keep).mkdir(parents=True, exist_ok=True)
        shutil.copy(shot, Path(keep) / "report-screenshot.png")
    print(f"screenshot kept: {shot}")


def test_report_of_a_single_run_folder(sweep_root: Path, tmp_path: Path) -> None:
    df = load_results(sweep_root)
    run = Path(df[(df["method"] == "maddpg") & (df["seed"] == 0)]["path"].iloc[0])
    assert main(["report", str(run), "--out", str(tmp_path / "r"), "--frames", "0"]) == 0
    t2 = pd.read_csv(tmp_path / "r" / "table2.csv")
    assert set(t2["method"]) == {"maddpg"} and (t2["n"] == 1).all()
    assert (tmp_path / "r" / "fig2.png").is_file() and (tmp_path / "r" / "fig3.png").is_file()
    assert not (tmp_path / "r" / "animation.gif").exists()
