"""``mcec reproduce``: its overrides on a tiny sweep, and the smoke preset end to end."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
import yaml

from mcec.cli import main


def test_reproduce_overrides_seeds_and_env(tiny_sweep: Path, tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "rep"
    assert main(["reproduce", "--preset", str(tiny_sweep), "--seeds", "1", "--eval-seeds", "2",
                 "--env", "stressed", "--out", str(out), "--backend", "serial",
                 "--frames", "0"]) == 0
    text = capsys.readouterr().out
    assert "4 done" in text and "report:" in text  # 2 learned x 1 seed + 2 heuristics
    index = pd.read_csv(out / "results.csv")
    assert sorted(index["seed"].dropna().unique()) == [0]
    assert (index["n_episodes"] == 2).all()
    run = yaml.safe_load(next(out.glob("runs/maddpg-*/run.yaml")).read_text())
    assert run["env"]["scenario"]["num_nodes"] == 120  # the stressed preset
    assert run["env"]["scenario"]["episode_steps"] == 20  # the sweep's own override stays
    assert (out / "report" / "report.html").is_file()


@pytest.mark.expensive
def test_smoke_preset_end_to_end(tmp_path: Path) -> None:
    """The README's main command (about a minute on 2 cores)."""
    out = tmp_path / "smoke"
    assert main(["reproduce", "--preset", "smoke", "--out", str(out)]) == 0
    t2 = pd.read_csv(out / "report" / "table2.csv")
    assert {"maddpg", "iddpg", "partition-greedy", "kmeans", "two-layer", "njnp", "edf", "idle",
            "random"} <= set(t2["method"])
    for name in ("fig2.png", "fig3.pdf", "fig6.png", "animation.gif", "report.html"):
        assert (out / "report" / name).is_file()
    assert main(["reproduce", "--preset", "smoke", "--out", str(out)]) == 0  # all skipped
