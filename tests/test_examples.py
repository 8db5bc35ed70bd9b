"""Every script in ``examples/`` runs to the end as a user would run it, in a fresh interpreter.

What each asserts is its own printed outcome; this test holds them to running without an error
and to the files they promise (a report where they write one, the linearized plant of the LCTR2
script). About 40 s together.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = sorted((ROOT / "examples").glob("*.py"))
#: Scripts whose argument is the plant file they write (the others take an output folder).
PLANT_WRITERS = {"lctr2_trim_linearize.py"}


def test_every_example_is_run_here():
    """A new example is picked up (no list to forget to update) and there is one per concept."""
    assert {p.name for p in EXAMPLES} >= {"latdir_design.py", "own_helicopter.py", "lctr2_trim_linearize.py",
                                         "architecture_in_python.py"}


@pytest.mark.parametrize("script", EXAMPLES, ids=lambda p: p.name)
def test_example_runs(script, tmp_path):
    """The script exits 0; a script that writes a report leaves a non-empty report.html."""
    out = tmp_path / "out"
    args = [sys.executable, str(script)] + ([str(out / "plant.npz")] if script.name in PLANT_WRITERS else [str(out)])
    if script.name in PLANT_WRITERS:
        out.mkdir()
    proc = subprocess.run(args, cwd=tmp_path, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    reports = list(out.rglob("report.html")) if out.exists() else []
    if "write_report" in script.read_text():
        assert reports and all(r.stat().st_size > 10_000 for r in reports), proc.stdout
    if script.name in PLANT_WRITERS:
        assert (out / "plant.npz").is_file()
