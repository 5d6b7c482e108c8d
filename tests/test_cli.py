"""The ``mcec`` entry point itself (each command is tested beside its package)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("unbuffered", ["0", "1"])
def test_a_closed_pipe_ends_quietly(unbuffered: str) -> None:
    # ``mcec sweep --list | head -1``: the reader is gone before the listing is written.
    env = {**os.environ, "PYTHONUNBUFFERED": unbuffered} if unbuffered == "1" else {
        k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "mcec.cli", "sweep", str(ROOT / "configs/sweeps/tiny.yaml"),
         "--list"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, cwd=ROOT)
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.close()
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=60) == 141
    assert "Traceback" not in err and "BrokenPipeError" not in err, err


@pytest.mark.parametrize(("argv", "names"), [
    (["demo", "--controller", "nosuch"], "--controller"),
    (["demo", "--seed", "-1"], "--seed"),
    (["demo", "--set", "controller.nokey=1", "--set", "scenario.episode_steps=5"],
     "controller.nokey"),
    (["bench", "env", "--seconds", "0"], "--seconds"),
    (["bench", "env", "--seconds", "-1"], "--seconds"),
    (["bench", "train", "--threads", "0"], "--threads"),
])
def test_bad_input_is_one_line_naming_the_field(argv: list[str], names: str,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    from mcec.cli import main

    assert main(argv) == 2
    err = capsys.readouterr().err
    assert names in err and "Traceback" not in err


def test_demo_takes_controller_parameters(tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    from mcec.cli import main

    assert main(["demo", "--set", "controller.request_threshold=0.95", "--set",
                 "scenario.episode_steps=5", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "final_state.png").is_file()


def test_help_texts_are_plain_text(capsys: pytest.CaptureFixture[str]) -> None:
    from mcec.cli import COMMANDS, main

    for argv in ([], *([c] for c in COMMANDS)):
        with pytest.raises(SystemExit):
            main([*argv, "--help"])
        out = capsys.readouterr().out
        assert "``" not in out and ":mod:" not in out and ":func:" not in out, argv
        if argv:  # every command describes itself beyond its one-line help
            assert len(" ".join(out.split("options:")[0].split("\n\n")[1:]).split()) > 8, argv
    from mcec.cli import build_parser

    assert "(mcec COMMAND --help)" in " ".join(build_parser().format_help().split())


@pytest.mark.parametrize("argv", [
    ["evaluate", "--controller", "njnp", "--seeds", "1"],
    ["train", "--algo", "maddpg", "--set", "episodes=1"],
    ["sweep", "tiny"],
    ["reproduce", "--preset", "smoke"],
    ["demo"],
])
def test_an_unwritable_output_fails_up_front_in_one_line(
        argv: list[str], tmp_path: Path, capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    import mcec.evaluation.harness
    from mcec.cli import main

    def forbidden(*args: object, **kwargs: object) -> None:
        raise AssertionError("the work started before the output folder was checked")

    monkeypatch.setattr(mcec.evaluation.harness, "evaluate", forbidden)
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    assert main([*argv, "--out", str(blocker / "sub")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("mcec: --out: cannot write to") and str(blocker) in err


def test_evaluation_counts_are_bounded(capsys: pytest.CaptureFixture[str]) -> None:
    from mcec.cli import main

    assert main(["evaluate", "--controller", "njnp", "--seeds", "1000000000"]) == 2
    assert "--seeds is at most 100000" in capsys.readouterr().err
