"""Honest comparisons in sweeps: method names that say what was run, tuned heuristics named by a
tuning file, pre-registered hypotheses, and seeds extended after results."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
import yaml

from mcec.algos.config import TrainConfig
from mcec.config import ConfigError, load_env_config
from mcec.evaluation.tuning import Tuning, write_tuning
from mcec.experiments import SerialBackend, expand, load_sweep, run_sweep
from mcec.experiments.names import departures, method_name, run_label

ROOT = Path(__file__).resolve().parents[2]
SHORT = {"scenario.episode_steps": 10}


def test_the_paper_name_is_kept_for_the_papers_configuration() -> None:
    paper = TrainConfig().model_dump(mode="json")
    assert departures(paper) == [] and method_name(paper) == "MCEC-MADDPG"
    assert method_name(TrainConfig(algo="iddpg").model_dump(mode="json")) == "IDDPG"
    # Table 1 hyperparameters do not change the method
    tuned = TrainConfig(gamma=0.99, actor_lr=1e-5, episodes=10).model_dump(mode="json")
    assert method_name(tuned) == "MCEC-MADDPG"
    assert method_name(TrainConfig(algo="matd3").model_dump(mode="json")) == "MATD3"
    # nor does the exploration noise, which the paper leaves open; the Methods table lists it
    from mcec.algos.config import NoiseConfig
    from mcec.experiments.names import hyperparameter_changes

    noisy = TrainConfig(noise=NoiseConfig(sigma_end=0.3)).model_dump(mode="json")
    assert method_name(noisy) == "MCEC-MADDPG"
    assert hyperparameter_changes(noisy) == {"noise": {"sigma_end": 0.3}}  # the changed entry
    from mcec.algos.ppo_config import CloneConfig

    ppo = TrainConfig(algo="mappo", action_mode="job", features={"kind": "set"})
    ppo = ppo.model_copy(update={"ppo": ppo.ppo.model_copy(update={
        "lr": 1e-3, "clone": CloneConfig(controller="njnp")})})
    assert hyperparameter_changes(ppo.model_dump(mode="json")) == {"ppo": {"lr": 1e-3}}


def test_a_departing_configuration_is_named_by_what_it_changes() -> None:
    spec, base = load_sweep(ROOT / "configs" / "sweeps" / "charge-kl.yaml")
    runs = {r.run.method: r.run for r in expand(spec, base)}
    name = run_label(runs["maddpg"].model_dump(mode="json"))
    assert name == ("MADDPG [set, pointer, prior, KL, guided, deadzone, global obs, teammates, "
                    "delta reward]")
    assert run_label(runs["iddpg"].model_dump(mode="json")).startswith("IDDPG [set, pointer")
    assert run_label(runs["prior"].model_dump(mode="json")) == "prior"  # the sweep's short name
    assert run_label(runs["njnp"].model_dump(mode="json")) == "NJNP"


def _sweep(tmp_path: Path, text: str, name: str = "s.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def test_a_sweep_cannot_call_a_departing_configuration_mcec_maddpg(tmp_path: Path) -> None:
    base = (ROOT / "configs" / "sweeps" / "tiny.yaml").as_posix()
    bad = _sweep(tmp_path, f"""
base: {base}
name: bad
learned:
  MCEC-MADDPG: {{algo: maddpg, prior_kl: 0.0, warmup_controller: njnp}}
methods: [MCEC-MADDPG, njnp]
""")
    spec, d = load_sweep(bad)
    with pytest.raises(ConfigError, match=r"'MCEC-MADDPG' is the paper's method.*guided"):
        expand(spec, d)
    ok = _sweep(tmp_path, f"""
base: {base}
name: ok
learned:
  MCEC-MADDPG: {{algo: maddpg}}
methods: [MCEC-MADDPG, njnp]
""", "ok.yaml")
    spec, d = load_sweep(ok)
    assert {r.run.method for r in expand(spec, d)} == {"MCEC-MADDPG", "njnp"}
    # the paper's name for an algorithm it does not fit is refused as well
    iddpg = _sweep(tmp_path, f"""
base: {base}
name: iddpg-as-maddpg
learned:
  mcec_maddpg: {{algo: iddpg}}
methods: [mcec_maddpg]
""", "i.yaml")
    spec, d = load_sweep(iddpg)
    with pytest.raises(ConfigError, match="is the paper's method"):
        expand(spec, d)


def _tuning(tmp_path: Path, overrides: dict[str, object], threshold: float) -> Path:
    cfg = load_env_config("paper", overrides)
    path = tmp_path / f"tuned-{threshold}.yaml"
    write_tuning(path, Tuning(
        metric="avg_residual_energy_j", direction="max", preset="paper", overrides=overrides,
        env=cfg.model_dump(mode="json"), seeds=[0, 1], layouts=[0, 1], episodes=1,
        grid={"request_threshold": [threshold]},
        controllers={"njnp": {"request_threshold": threshold}}))
    return path


def test_tuned_heuristics_come_from_the_tuning_file(tmp_path: Path) -> None:
    tuned = _tuning(tmp_path, SHORT, 0.97)
    path = _sweep(tmp_path, f"""
name: tuned
env: {{scenario.episode_steps: 10}}
tuned: {tuned.name}
eval: {{seeds: 2, layouts: 2, trajectory: false}}
methods: [njnp, njnp-tuned]
""")
    spec, d = load_sweep(path)
    runs = {r.run.method: r.run for r in expand(spec, d)}
    assert runs["njnp-tuned"].controller["request_threshold"] == 0.97
    assert runs["njnp"].controller["request_threshold"] == 0.9
    assert run_label(runs["njnp-tuned"].model_dump(mode="json")) == \
        "NJNP tuned (request_threshold=0.97)"
    result = run_sweep(spec, tmp_path / "out", SerialBackend(), base_dir=d)
    assert not result.failed, result.failed
    for m, threshold in (("njnp", 0.9), ("njnp-tuned", 0.97)):
        folder = tmp_path / "out" / "runs" / runs[m].run_id / "eval"
        assert len(pd.read_csv(folder / "episodes.csv")) == 2 * (2 + 1)  # seeds x (2 + own map)
        played = yaml.safe_load((folder / "config.yaml").read_text())["evaluation"]
        assert played["controllers"][m]["request_threshold"] == threshold
    # a file tuned on another environment is refused
    other = _sweep(tmp_path, f"""
name: other
env: {{scenario.episode_steps: 10, scenario.num_nodes: 20}}
tuned: {tuned.name}
methods: [njnp-tuned]
""", "other.yaml")
    spec, d = load_sweep(other)
    with pytest.raises(ConfigError, match="num_nodes"):
        expand(spec, d)
    missing = _sweep(tmp_path, "name: m\nmethods: [edf-tuned]\n", "m.yaml")
    spec, d = load_sweep(missing)
    with pytest.raises(ConfigError, match="unknown method 'edf-tuned'"):
        expand(spec, d)


def test_hypothesis_is_validated_and_extensions_are_recorded(tmp_path: Path) -> None:
    text = """
name: prereg
env: {scenario.episode_steps: 10}
hypothesis:
  claim: NJNP keeps more energy than EDF.
  metric: avg_residual_energy_j
  comparison: njnp - edf
  test: Welch t over episodes
  alpha: 0.05
eval: {seeds: 2, trajectory: false}
methods: [njnp, edf]
"""
    path = _sweep(tmp_path, text)
    spec, d = load_sweep(path)
    assert spec.hypothesis is not None and spec.hypothesis.alpha == 0.05
    out = tmp_path / "out"
    run_sweep(spec, out, SerialBackend(), base_dir=d)
    manifest = out / "sweeps" / "prereg.yaml"
    assert yaml.safe_load(manifest.read_text())["history"] == []
    run_sweep(spec, out, SerialBackend(), base_dir=d)  # unchanged: nothing to record
    assert yaml.safe_load(manifest.read_text())["history"] == []
    path.write_text(text.replace("seeds: 2", "seeds: 3"))
    spec, d = load_sweep(path)
    run_sweep(spec, out, SerialBackend(), base_dir=d)
    history = yaml.safe_load(manifest.read_text())["history"]
    assert len(history) == 1 and history[0]["eval_seeds"] == [2, 3]
    assert history[0]["runs_done_before"] == 2

    from mcec.report import build_report

    build_report(out, animation_frames=0)
    md = (out / "report" / "report.md").read_text()
    assert "Pre-registered hypothesis: NJNP keeps more energy than EDF." in md
    assert "Sweep changed after results existed" in md and "from 2 to 3" in md
    # methods added and a hypothesis edited after results are recorded too
    path.write_text(text.replace("seeds: 2", "seeds: 3").replace("[njnp, edf]", "[njnp, edf, idle]")
                    .replace("alpha: 0.05", "alpha: 0.1"))
    spec, d = load_sweep(path)
    run_sweep(spec, out, SerialBackend(), base_dir=d)
    last = yaml.safe_load(manifest.read_text())["history"][-1]
    assert last["methods_added"] == ["idle"] and last["hypothesis_changed"] is True
    build_report(out, animation_frames=0)
    md = (out / "report" / "report.md").read_text()
    assert "methods ['idle'] added" in md and "the hypothesis was edited" in md
    bad = _sweep(tmp_path, text.replace("metric: avg_residual_energy_j", "metric: energy"),
                 "bad.yaml")
    with pytest.raises(ConfigError, match=r"hypothesis\.metric"):
        load_sweep(bad)


@pytest.mark.parametrize("preset", ["quick", "paper"])
def test_reproduce_presets_play_held_out_maps_and_tuned_heuristics(preset: str) -> None:
    from mcec.experiments import reproduce_preset

    spec, d = load_sweep(reproduce_preset(preset))
    assert spec.eval.layouts >= 5
    runs = {r.run.method: r.run for r in expand(spec, d)}
    tuned = [m for m in runs if m.endswith("-tuned")]
    assert len(tuned) == 5 and "njnp" in runs  # the defaults stay beside the tuned ones
    assert runs["njnp-tuned"].controller != runs["njnp"].controller
