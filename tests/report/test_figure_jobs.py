"""Figure jobs: drawing the report's figures in worker processes gives the page drawn in this
process, byte for byte, and a drawing error keeps its located message.

The serial page is the reference: the same result directory rendered with no worker and with
worker processes (spawned, so nothing is inherited but what the job carries) must be the same
bytes but for the footer's timing; a job list rendered by a renderer with workers equals the
list rendered without.
"""
from __future__ import annotations

import re
import shutil

import numpy as np
import pytest

from workbench.report import figure_jobs
from workbench.report import plots as P
from workbench.report.figure_jobs import (MIN_PARALLEL_JOBS, FigureJob, FigureRenderer, JobFailure,
                                          default_workers, run_job)
from workbench.report.html import write_report
from workbench.report.spec_windows import level_bar

W = np.geomspace(0.01, 100.0, 400)


def _footerless(text: str) -> str:
    return re.sub(r"in [0-9.]+ s\.</p>", "", text)


def test_parallel_page_is_the_serial_page(latdir_result, tmp_path):
    d = tmp_path / "copy"
    shutil.copytree(latdir_result, d)
    serial = write_report([d], tmp_path / "serial.html", workers=0).read_text(encoding="utf-8")
    parallel = write_report([d], tmp_path / "parallel.html", workers=1).read_text(encoding="utf-8")
    assert serial.count('<figure class="plot"') >= MIN_PARALLEL_JOBS
    assert _footerless(parallel) == _footerless(serial)


def test_renderer_with_workers_returns_the_serial_output_in_order(monkeypatch):
    monkeypatch.setattr(figure_jobs, "MIN_PARALLEL_JOBS", 2)
    jobs = [FigureJob(level_bar, (0.2 * k, f"spec {k}"), salt=f"fig{k}") for k in range(6)]
    jobs[2] = FigureJob(P.bode, ([P.Curve("A", W, 2.0 / (1j * W * (0.5j * W + 1.0)))],), {"title": "loop"},
                        salt="fig2")
    with FigureRenderer(workers=0) as serial:
        expected = serial.render(jobs)
    with FigureRenderer(workers=1) as parallel:
        assert parallel.render(jobs) == expected
    assert len(set(expected)) == len(jobs)
    assert default_workers() >= 0


def _bad_table(rows):
    raise ValueError(f"a DMO table needs a 'step' column ({rows} rows)")


def test_a_drawing_error_is_reported_with_its_location():
    failure = run_job(FigureJob(_bad_table, (3,), error=("DMO table", "results/dmo.csv")))
    assert failure == JobFailure("a DMO table needs a 'step' column (3 rows)", "DMO table", "results/dmo.csv")
    with pytest.raises(ValueError, match="step"):
        run_job(FigureJob(_bad_table, (3,)))


def test_a_script_without_main_guard_is_not_run_again_by_the_workers(tmp_path):
    """Spawned workers run nothing of the caller's main module: a script with no ``if __name__
    == "__main__":`` guard that renders through workers runs once (it counts its runs)."""
    import subprocess
    import sys
    from pathlib import Path

    marker = tmp_path / "runs.txt"
    script = tmp_path / "unguarded.py"
    script.write_text(
        "from workbench.report.figure_jobs import FigureJob, FigureRenderer\n"
        "from workbench.report.spec_windows import level_bar\n"
        f"open({str(marker)!r}, 'a').write('run\\n')\n"
        "with FigureRenderer(workers=1) as renderer:\n"
        "    out = renderer.render([FigureJob(level_bar, (0.1 * k, 'x'), salt=f'f{k}') for k in range(16)])\n"
        "assert len(out) == 16\n")
    root = Path(__file__).resolve().parents[2]
    subprocess.run([sys.executable, str(script)], check=True, cwd=tmp_path, timeout=120,
                   env={**__import__("os").environ, "PYTHONPATH": str(root)})
    assert marker.read_text().splitlines() == ["run"]
