"""mcec archive keeps what the report needs and a loadable policy, and leaves the buffers."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from mcec.algos.checkpoint import load_checkpoint
from mcec.cli import main


def test_archive_rebuilds_the_same_report_without_buffers(sweep_root: Path,
                                                          tmp_path: Path) -> None:
    out = tmp_path / "results" / "tiny"
    assert main(["archive", str(sweep_root), str(out)]) == 0
    files = [p for p in out.rglob("*") if p.is_file()]
    assert files and not any(p.is_symlink() for p in out.rglob("*"))
    weights = [p for p in files if p.suffix == ".pt"]
    assert weights and all(load_checkpoint(p)["buffer"] is None for p in weights)
    assert all(p.stat().st_size < 1_000_000 for p in files)
    assert not any("tb" in p.parts for p in files)
    for folder in (sweep_root, out):
        assert main(["report", str(folder), "--out", str(tmp_path / folder.name / "r"),
                     "--frames", "0"]) == 0
    a = pd.read_csv(tmp_path / sweep_root.name / "r" / "table2.csv")
    b = pd.read_csv(tmp_path / "tiny" / "r" / "table2.csv")
    pd.testing.assert_frame_equal(a, b)
    # the slot-by-slot series travel gzipped and read back the same (Figs. 4-6)
    from mcec.experiments import load_frames, load_results

    assert list(out.rglob("timeseries.csv.gz")) and not list(out.rglob("timeseries.csv"))
    cols = ["method", "train_seed", "eval_seed", "slot", "reward"]
    indexes = [load_results(f) for f in (sweep_root, out)]
    ts = [load_frames(ix[ix["sweep"] == "tiny"], "timeseries.csv")[cols].sort_values(
        cols[:4], ignore_index=True) for ix in indexes]
    assert len(ts[0]) and pd.testing.assert_frame_equal(ts[0], ts[1]) is None
    # a grid sweep's report draws no series: its runs travel without them
    grid = indexes[1][indexes[1]["sweep"] == "grid"]
    assert load_frames(grid, "timeseries.csv").empty and len(load_frames(grid, "episodes.csv"))
    # the training curves travel gzipped too and give the same Fig. 2 data
    from mcec.report.data import learning_curves, paper_groups

    assert list(out.rglob("train/metrics.csv.gz")) and not list(out.rglob("train/metrics.csv"))
    curves = [learning_curves(next(g for g in paper_groups(f, ix) if g.name == "tiny"))[0]
              .sort_values(["algo", "seed", "episode"], ignore_index=True)
              for f, ix in zip((sweep_root, out), indexes, strict=True)]
    assert len(curves[0]) and pd.testing.assert_frame_equal(curves[0], curves[1]) is None
    run = next((out / "runs").glob("maddpg-s0-*"))
    assert main(["evaluate", "--policy", str(run), "--seeds", "1", "--no-progress", "--out",
                 str(tmp_path / "ev"), "--set", "scenario.episode_steps=20"]) == 0


def test_committed_results_rebuild_their_tables(tmp_path: Path) -> None:
    """Every folder of results/ rebuilds the tables committed beside it, from its files alone."""
    root = Path(__file__).resolve().parents[2] / "results"
    folders = sorted(p for p in root.iterdir() if (p / "sweeps").is_dir())
    assert folders, "results/ holds no committed sweep"
    for folder in folders:
        out = tmp_path / folder.name
        assert main(["report", str(folder), "--out", str(out), "--frames", "0"]) == 0
        for table in sorted((folder / "report").glob("*.csv")):
            if table.name == "results.csv":  # the index holds this machine's paths
                continue
            pd.testing.assert_frame_equal(pd.read_csv(out / table.name), pd.read_csv(table),
                                          check_exact=False, rtol=1e-12)



def test_archive_keeps_a_cloned_starts_record(tmp_path: Path) -> None:
    """clone.json (ppo.clone's fit and teacher) is one of a training folder's small files."""
    from mcec.experiments.archive import archive

    src = tmp_path / "sweep"
    (src / "sweeps").mkdir(parents=True)
    (src / "sweeps" / "s.yaml").write_text("name: s\nruns: []\n")
    train = src / "runs" / "mappo-s0-x" / "train"
    train.mkdir(parents=True)
    (train.parent / "run.yaml").write_text("method: mappo\n")
    (train / "clone.json").write_text('{"accuracy_after": 0.5}\n')
    (train / "config.yaml").write_text("train: {}\n")
    archive(src, tmp_path / "kept")
    kept = tmp_path / "kept" / "runs" / "mappo-s0-x" / "train"
    assert (kept / "clone.json").read_text() == '{"accuracy_after": 0.5}\n'
    assert (kept / "config.yaml").is_file()
