"""The CLI's error contract, for every subcommand: bad input prints `error: ...` on stderr and exits 2, with no
traceback and nothing on stdout that claims a result (`cosim.errors`)."""

from __future__ import annotations

from pathlib import Path

import pytest

from cosim.cli import COMMANDS, main

SCENARIOS = Path(__file__).resolve().parent.parent / "sumo_scenarios"


def _refused(argv: list[str], capsys: pytest.CaptureFixture[str], *needles: str) -> str:
    rc = main(argv)
    out, err = capsys.readouterr()
    assert rc == 2, f"{argv}: exit {rc}, stderr {err!r}"
    assert "Traceback" not in err + out
    lines = [ln for ln in err.strip().splitlines() if ln.strip()]
    assert lines and "error:" in lines[-1], err
    for n in needles:
        assert n in err, f"{argv}: {n!r} not in {err!r}"
    return err


@pytest.mark.parametrize("command", COMMANDS)
def test_every_subcommand_refuses_an_unknown_option(command: str, capsys: pytest.CaptureFixture[str]) -> None:
    _refused([command, "--no-such-option-xyz"], capsys, "error:")


@pytest.mark.parametrize("command", COMMANDS)
def test_every_subcommand_has_help(command: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main([command, "--help"]) == 0
    assert f"usage: cosim {command}" in capsys.readouterr().out


def test_no_subcommand_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([]) == 2
    assert "usage: cosim" in capsys.readouterr().err


def test_run_refuses_a_missing_scenario(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    missing = tmp_path / "nope.toml"
    _refused(["run", str(missing), "--out", str(tmp_path / "o")], capsys, str(missing))
    assert not (tmp_path / "o").exists()


def test_run_refuses_an_out_that_is_a_file_before_sumo_starts(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    f = tmp_path / "afile"
    f.write_text("x")
    scenario = str(SCENARIOS / "basic_follow.toml")
    _refused(["run", scenario, "--perception", "oracle", "--out", str(f)], capsys, "--out", "not a folder")
    _refused(["run", scenario, "--perception", "oracle", "--out", str(f / "sub")], capsys, "is a file")
    assert f.read_text() == "x"


def test_scenarios_refuses_an_empty_folder(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _refused(["scenarios", "--dir", str(tmp_path)], capsys, str(tmp_path))


def test_kinematic_refuses_an_alpha_without_a_finite_quantile(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "k"
    argv = ["kinematic", "--controller", "fixed_alpha_tube", "--alpha", "1e-6", "--out", str(out)]
    _refused(argv, capsys, "--alpha", "1e-06")
    assert not out.exists()


def test_kinematic_refuses_an_out_that_is_a_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "afile"
    f.write_text("x")
    _refused(["kinematic", "--out", str(f / "sub")], capsys, "--out", "which is a file")
    assert f.read_text() == "x"


def test_train_refuses_a_bad_profile_on_stderr(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    err = _refused(
        ["train", "--profile", "bogus", "--out", str(tmp_path / "t")], capsys, "--profile", "bogus"
    )
    assert "quick" in err  # the valid profiles are listed
    _refused(["train", "--threads", "0", "--out", str(tmp_path / "t")], capsys, "--threads")
    _refused(["train", "--prep-workers", "0", "--out", str(tmp_path / "t")], capsys, "--prep-workers")
    _refused(["train", "--time-budget-min", "0", "--out", str(tmp_path / "t")], capsys, "--time-budget-min")
    _refused(["train", "--train-until", "25:99", "--out", str(tmp_path / "t")], capsys, "--train-until")
    assert not (tmp_path / "t").exists()


def test_evaluate_refuses_missing_and_corrupt_weights(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    missing = tmp_path / "nope"
    _refused(
        ["evaluate", "--model", str(missing), "--out", str(tmp_path / "o"), "--quick"], capsys, str(missing)
    )
    # a folder that exists but holds no model: the weights loader's error, named by file, without a traceback
    empty = tmp_path / "empty"
    empty.mkdir()
    _refused(
        ["evaluate", "--model", str(empty), "--out", str(tmp_path / "o"), "--quick", "--no-progress"],
        capsys,
        "model_card.json",
    )
    _refused(["evaluate", "--n-test", "0", "--out", str(tmp_path / "o")], capsys, "--n-test", "n_test")
    # corrupt weights (a file that no longer matches its checksum in the model card): named, exit 2
    import shutil

    from perception.ensemble.io import SHIPPED_DIR

    bad = tmp_path / "corrupt"
    shutil.copytree(SHIPPED_DIR, bad)
    victim = sorted(bad.glob("*.pt"))[0]
    data = bytearray(victim.read_bytes())
    data[len(data) // 2] ^= 0xFF  # one flipped byte
    victim.write_bytes(bytes(data))
    _refused(
        ["evaluate", "--model", str(bad), "--out", str(tmp_path / "o2"), "--quick", "--no-progress"],
        capsys,
        victim.name,
    )
    assert not (tmp_path / "o2" / "results.json").exists()


def test_a_bug_is_not_dressed_as_bad_input(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    # Only user errors are translated; anything else keeps its traceback (a fault injected into the check).
    import cosim.kinematic

    def broken(*_a: object, **_k: object) -> None:
        raise ZeroDivisionError("injected")

    monkeypatch.setattr(cosim.kinematic, "run_kinematic_check", broken)
    with pytest.raises(ZeroDivisionError, match="injected"):
        main(["kinematic", "--out", str(tmp_path / "k")])


def test_ctrl_c_is_reported_not_dumped(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import cosim.kinematic

    def interrupted(*_a: object, **_k: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(cosim.kinematic, "run_kinematic_check", interrupted)
    assert main(["kinematic", "--out", str(tmp_path / "k")]) == 130
    err = capsys.readouterr().err
    assert "error: interrupted" in err and "Traceback" not in err


@pytest.mark.parametrize("module", ["cosim.ood_calibration", "cosim.presence_calibration"])
def test_calibration_commands_refuse_a_missing_model(
    module: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import importlib

    main_of = importlib.import_module(module).main
    assert main_of(["--model", str(tmp_path / "no_model"), "--no-save"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "no_model" in err and "Traceback" not in err


def test_the_console_exit_keeps_what_a_normal_exit_guarantees(tmp_path: Path) -> None:
    """`cosim`'s fast exit (no module teardown) still joins non-daemon threads, runs the atexit handlers, flushes
    the standard streams and returns the command's code."""
    import subprocess
    import sys

    code = f"""
import atexit, sys, threading, time
from pathlib import Path
from cosim.cli import _exit
out = Path({str(tmp_path)!r})
def late():
    time.sleep(0.3)
    (out / "thread.txt").write_text("done")
threading.Thread(target=late).start()
atexit.register(lambda: (out / "atexit.txt").write_text("ran"))
sys.stdout.write("buffered, no newline")
_exit(3)
"""
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert p.returncode == 3, p.stderr
    assert p.stdout == "buffered, no newline"
    assert (tmp_path / "thread.txt").read_text() == "done" and (tmp_path / "atexit.txt").read_text() == "ran"
