"""``design simulate`` on the command line: files written, and errors a user can make.

Contract (README "Commands", the CLI's rule): every user error prints one located line and
exits 2, without a traceback; a run writes simulation.csv (names, units, samples), simulation.json
and the figures.
"""
import json

import pytest

from workbench.cli.main import main

HEAVE = "designs/lctr_hover_heave.yaml"


def test_step_run_writes_the_records(tmp_path, capsys):
    out = tmp_path / "sim"
    assert main(["simulate", HEAVE, "--step", "heave=0.5", "--duration", "3", "--rate", "50", "--out", str(out)]) == 0
    lines = (out / "simulation.csv").read_text().splitlines()
    assert lines[0].startswith("time,heave/stick,") and lines[1].startswith("s,in,")
    assert len(lines) == 2 + 301
    doc = json.loads((out / "simulation.json").read_text())
    assert doc["controller"].startswith("discrete (Tustin) at 50 Hz")
    assert doc["saturation"]["heave"] == {"rate_s": 0.0, "position_s": 0.0}
    assert (out / "time_histories.png").stat().st_size > 1000


@pytest.mark.parametrize("argv,message", [
    (["--nonlinear"], "--nonlinear needs a plant given as an aircraft model"),
    (["--nonlinear", "--rate", "50"], "--nonlinear flies the continuous controller without turbulence"),
    (["--step", "roll"], "takes no stick"),
    (["--step", "heave=x"], "amplitude must be a number"),
    (["--duration", "-1"], "--duration must be positive"),
    (["--input", "missing.csv"], "cannot read stick file"),
    (["--turbulence", "1", "--rate", "33.5"], "whole numbers of Hz"),
])
def test_user_errors_are_one_line(tmp_path, capsys, argv, message):
    code = main(["simulate", HEAVE, *argv, "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2 and message in err and len(err.strip().splitlines()) == 1, err


def test_stick_csv_errors_are_located(tmp_path, capsys):
    bad = tmp_path / "stick.csv"
    bad.write_text("time,dlat\n0,1\n0.1,2\n")
    assert main(["simulate", HEAVE, "--input", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert f"{bad}:1" in capsys.readouterr().err
    bad.write_text("time,dcol\n0,1\n0.1,x\n")
    assert main(["simulate", HEAVE, "--input", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert f"{bad}:3" in capsys.readouterr().err


@pytest.mark.slow
def test_nonlinear_run_writes_the_records(tmp_path, capsys):
    """``--nonlinear`` on the full-order design: the same files, the plant and IDAS cost recorded."""
    out = tmp_path / "nl"
    assert main(["simulate", "designs/lctr_acah_full.yaml", "--step", "roll=0.1", "--duration", "0.5",
                 "--nonlinear", "--out", str(out)]) == 0
    doc = json.loads((out / "simulation.json").read_text())
    assert doc["plant"].startswith("nonlinear aircraft") and doc["idas"]["nsteps"] > 0
    lines = (out / "simulation.csv").read_text().splitlines()
    assert lines[0].startswith("time,roll/stick,") and len(lines) == 2 + 51
    assert "nonlinear aircraft, IDAS" in capsys.readouterr().out
