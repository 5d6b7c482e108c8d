"""Every folder mcec writes is reportable and every learned run folder evaluable: the folders
of mcec evaluate and mcec train, and a sweep's run folder given to evaluate --policy."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from mcec.cli import main

SHORT = ["--set", "scenario.episode_steps=20"]


def test_report_of_an_evaluate_folder(tmp_path: Path) -> None:
    ev = tmp_path / "ev"
    assert main(["evaluate", "--controller", "all", "--seeds", "2", "--layouts", "1",
                 "--no-progress", "--out", str(ev), *SHORT]) == 0
    assert main(["report", str(ev), "--frames", "0"]) == 0
    t2 = pd.read_csv(ev / "report" / "table2.csv")
    episodes = pd.read_csv(ev / "episodes.csv")
    assert set(t2["method"]) == set(episodes["controller"])
    row = t2[(t2["method"] == "njnp") & (t2["metric"] == "avg_residual_energy_j")].iloc[0]
    njnp = episodes[episodes["controller"] == "njnp"]
    assert row["n"] == len(njnp) == 2 and row["mean"] == pytest.approx(
        njnp["avg_residual_energy_j"].mean())
    md = (ev / "report" / "report.md").read_text()
    assert "on 1 held-out node maps" in md and "NJNP" in md


def test_report_of_a_train_folder_and_evaluate_of_a_sweep_run(tmp_path: Path,
                                                             sweep_root: Path,
                                                             capsys: pytest.CaptureFixture[str]
                                                             ) -> None:
    tr = tmp_path / "tr"
    assert main(["train", "--algo", "iddpg", "--set", "episodes=2", "--set", "num_envs=2",
                 "--set", "warmup_steps=20", "--set", "batch_size=16", "--set",
                 "tensorboard=false", "--no-progress", "--out", str(tr), *SHORT]) == 0
    assert main(["report", str(tr), "--frames", "0"]) == 0
    md = (tr / "report" / "report.md").read_text()
    assert "Training runs" in md and "IDDPG" in md and (tr / "report" / "fig2.png").is_file()
    run = next((sweep_root / "runs").glob("maddpg-s0-*"))
    out = tmp_path / "ev"
    assert main(["evaluate", "--policy", str(run), "--seeds", "1", "--no-progress", "--out",
                 str(out), *SHORT]) == 0
    assert len(pd.read_csv(out / "episodes.csv")) == 1
    readme = Path(__file__).resolve().parents[2] / "README.md"
    capsys.readouterr()
    assert main(["evaluate", "--policy", str(readme), "--seeds", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"mcec: not an mcec checkpoint: {readme}"
