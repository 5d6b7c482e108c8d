"""Learned methods played from finished training folders (``pretrained:``): no training, the same
policy as the folder's, refused with a clear line when the folder is not one; and the demo
preset, which plays the committed policies."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from mcec.config import ConfigError
from mcec.experiments import SerialBackend, expand, load_sweep, reproduce_preset, run_sweep


def test_a_pretrained_method_evaluates_the_folder_without_training(
        sweep_root: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import mcec.algos.trainer

    def forbidden(*args: object, **kwargs: object) -> None:
        raise AssertionError("a pretrained run must not train")

    source = sorted((sweep_root / "runs").glob("maddpg-s*"))
    sweep = tmp_path / "p.yaml"
    sweep.write_text(f"""
name: p
env: {{scenario.episode_steps: 20}}
pretrained:
  shipped: [{source[0]}, {source[1]}]
eval: {{seeds: 3, trajectory: false}}
methods: [shipped, njnp]
""")
    spec, d = load_sweep(sweep)
    runs = [r.run for r in expand(spec, d) if r.run.method == "shipped"]
    assert sorted(r.seed for r in runs) == [0, 1] and all(r.pretrained for r in runs)
    monkeypatch.setattr(mcec.algos.trainer.Trainer, "train", forbidden)
    result = run_sweep(spec, tmp_path / "out", SerialBackend(), base_dir=d)
    assert not result.failed, result.failed
    for r, src in zip(sorted(runs, key=lambda r: r.seed), source, strict=True):
        got = pd.read_csv(tmp_path / "out" / "runs" / r.run_id / "eval" / "episodes.csv")
        want = pd.read_csv(src / "eval" / "episodes.csv")  # the same policy, seeds and env
        pd.testing.assert_series_equal(got["avg_residual_energy_j"],
                                       want["avg_residual_energy_j"])
    sweep.write_text(sweep.read_text().replace(str(source[0]), str(tmp_path)))
    spec, d = load_sweep(sweep)
    with pytest.raises(ConfigError, match=r"pretrained\.shipped: .*no training folder"):
        expand(spec, d)


def test_the_demo_preset_plays_the_committed_policies_on_held_out_maps() -> None:
    spec, d = load_sweep(reproduce_preset("demo"))
    runs = {r.run.run_id: r.run for r in expand(spec, d)}
    learned = [r for r in runs.values() if r.kind == "learned"]
    assert len(learned) == 3 and all(r.pretrained for r in learned)
    assert all((Path(r.pretrained) / "checkpoints" / "best.pt").is_file() for r in learned)
    assert spec.eval.layouts >= 2 and {"njnp", "njnp-tuned"} <= {r.method for r in runs.values()}
