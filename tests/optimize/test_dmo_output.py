"""What ``design dmo`` tells a designer about a DMO on a spec that is not a strain RMS: figures,
report table and CLI output named by the DMO's own spec, "best so far" for a run ``--steps``
stopped, and ``start_percent: auto`` starting where the spec's boundary first binds.

Independent sources: the spec's description and units come from the spec library
(``design specs``' :func:`workbench.specs.library.spec_reference`); the baseline's value of the
DMO spec is re-evaluated by ``design evaluate --gains baseline/result.json`` (a separate command
and evaluation of the stored gains), and the requirement of a margin is the closed form
``level12 - m (level23 - level12)`` of the spec's boundaries.
"""
from __future__ import annotations

import contextlib
import io
import json
import math
import re
from pathlib import Path

import pandas as pd
import pytest

REPO = Path(__file__).resolve().parents[2]
HEAVE = REPO / "designs" / "lctr_hover_heave.yaml"
SPEC = "DstBwG1.heave"
STEP = 10.0


def _design(folder: Path, dmo: str) -> Path:
    """A copy of the heave design with another ``dmo:`` section."""
    text = HEAVE.read_text()
    line = next(ln for ln in text.splitlines() if ln.startswith("dmo:"))
    path = folder / "heave_drb.yaml"
    path.write_text(text.replace(line, f"dmo: {dmo}"))
    return path


def _cli(*args) -> tuple[int, str]:
    from workbench.cli import main

    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        code = main([str(a) for a in args])
    return code, buffer.getvalue()


@pytest.fixture(scope="module")
def stopped_dmo(tmp_path_factory):
    """A two-step DMO of the disturbance-rejection bandwidth from the auto start, with its
    report: (design file, output folder, CLI output)."""
    folder = tmp_path_factory.mktemp("drb")
    design = _design(folder, f"{{specs: [{SPEC}], step_percent: {STEP:g}, start_percent: auto}}")
    out = folder / "dmo"
    code, text = _cli("dmo", design, "--out", out, "--steps", 2)
    assert code == 0
    return design, out, text


def _dmo_section(out: Path) -> str:
    page = (out / "report.html").read_text()
    return page[page.index('<h2 id="dmo-'):]


def _visible_text(section: str) -> list[str]:
    """Text a reader sees in the DMO section: headings, table cells, captions and the SVG
    text elements (titles, axis labels, legends) of its figures."""
    return [t.strip() for t in re.findall(r">([^<>]+)<", section) if t.strip()]


def test_figures_and_table_are_named_by_the_dmo_spec(stopped_dmo):
    from workbench.specs.library import spec_reference

    _, out, _ = stopped_dmo
    section = _dmo_section(out)
    figures = re.findall(r'<figure class="plot" data-kind="dmo".*?</figure>', section, flags=re.S)
    assert len(figures) >= 4
    for fig in figures:                     # every figure names the DMO spec by its key
        assert SPEC in " ".join(_visible_text(fig)), re.search(r"<figcaption>(.*?)<", fig).group(1)
    text = " ".join(_visible_text(section))
    assert "strain" not in text.lower()
    # the description and units of the spec library label the table and the value axes
    ref = spec_reference("DstBwG1")
    unit = next(b["units"] for b in ref["boundaries"] if b["parameter"] == "level12")
    assert f"{SPEC} required ({unit})" in text and f"{SPEC} achieved ({unit})" in text
    assert f"{ref['description']} ({unit})" in text
    # a rigid-body gain moved, so the gains are not called structural
    table = pd.read_csv(out / "dmo.csv")
    assert table["gain:K_hdot"].nunique() > 1
    assert "Structural gains" not in text and "Gains that move per step" in text


def test_a_run_stopped_by_steps_is_best_so_far(stopped_dmo):
    _, out, text = stopped_dmo
    table = pd.read_csv(out / "dmo.csv")
    # stopped by --steps, not by the DMO's own end (an infeasible step or every spec frozen)
    assert len(table) == 2 and bool(table["feasible"].iloc[-1])
    assert "best step so far: 1" in text and "Pareto" not in text
    assert not table["pareto"].any()
    outcome = json.loads((out / "result.json").read_text())["dmo"]["outcome"]
    assert outcome["complete"] is False and outcome["best_step"] == 1
    section = " ".join(_visible_text(_dmo_section(out)))
    assert "Best step so far: 1, not Pareto-optimal" in section
    assert section.count("Pareto-optimal") == 1


def test_auto_start_is_the_first_margin_the_baseline_misses(stopped_dmo):
    design, out, text = stopped_dmo
    code, evaluated = _cli("evaluate", design, "--gains", out / "baseline" / "result.json", "--format", "json")
    assert code == 0
    row = next(s for s in json.loads(evaluated)["specs"] if s["key"] == SPEC)
    normalized, raw = row["normalized"], row["raw"]
    table = pd.read_csv(out / "dmo.csv")
    start = float(table[f"margin:{SPEC}"].iloc[0])
    assert start % STEP == 0                                    # on the whole-step grid from 0 %
    assert normalized + start / 100.0 > 0                       # the baseline misses the start ...
    assert normalized + (start - STEP) / 100.0 <= 0             # ... and meets the step before it
    # in raw units: DRB (bigger is better) required at the start exceeds the baseline's DRB
    from workbench.design import load_design

    spec = load_design(design).specs[load_design(design).spec_index(SPEC)]
    lo, hi = spec.params["level12"], spec.params["level23"]
    required = lo - start / 100.0 * (hi - lo)
    assert table[f"required:{SPEC}"].iloc[0] == pytest.approx(required, rel=1e-12)
    assert required > raw
    assert f"{SPEC} up to {-100 * normalized:+.3g} %" in text and f"{SPEC} {start:+g} %" in text


def test_a_dmo_that_reaches_its_own_end_is_pareto_optimal(tmp_path):
    """freeze_after at the first margin: the DMO ends by its own rule after one step, even
    though --steps 1 would have stopped it there too."""
    design = _design(tmp_path, f"{{specs: [{SPEC}], step_percent: {STEP:g}, start_percent: auto, "
                               "freeze_after: 0}")
    code, text = _cli("dmo", design, "--out", tmp_path / "dmo", "--steps", 1, "--no-report")
    assert code == 0
    table = pd.read_csv(tmp_path / "dmo" / "dmo.csv")
    assert list(table[f"margin:{SPEC}"]) == [0.0]                  # the auto start capped at 0 %
    assert list(table["feasible"]) == [True] and list(table["pareto"]) == [True]
    assert "freeze_after" in text and "Pareto-optimal step: 0" in text and "so far" not in text


@pytest.mark.parametrize("normalized, expected", [(-0.3, 40.0), (-0.2999, 30.0), (0.0, 10.0),
                                                  (0.23, -20.0), (-0.5608, 60.0)])
def test_auto_start_closed_form(normalized, expected):
    """k = floor(-100 n / step) + 1 whole steps: a baseline exactly on a margin meets it, so the
    start is the next one; a baseline in Level 2 starts inside Level 2, just above its value."""
    from workbench.optimize.dmo import DmoSettings, _first_unmet_count

    settings = DmoSettings((SPEC,), STEP, 0.0, auto_start=True)
    count = _first_unmet_count(settings, SPEC, normalized, "test")
    assert count * STEP == expected
    assert expected == STEP * (math.floor(round(-100 * normalized / STEP, 9)) + 1)
    capped = DmoSettings((SPEC,), STEP, 0.0, freeze_after={SPEC: 25.0}, auto_start=True)
    assert _first_unmet_count(capped, SPEC, normalized, "test") * STEP == min(expected, 20.0)


def test_auto_start_resumes_to_the_same_table(stopped_dmo, tmp_path):
    """The auto start is recomputed from baseline/result.json on --resume: a stopped auto DMO
    resumed with more steps writes the same dmo.csv as one run with them from the start."""
    import shutil

    design, out, _ = stopped_dmo
    resumed = tmp_path / "resumed"
    shutil.copytree(out, resumed)
    assert _cli("dmo", design, "--out", resumed, "--steps", 3, "--resume", "--no-report")[0] == 0
    assert _cli("dmo", design, "--out", tmp_path / "whole", "--steps", 3, "--no-report")[0] == 0
    assert (resumed / "dmo.csv").read_bytes() == (tmp_path / "whole" / "dmo.csv").read_bytes()
    assert len(pd.read_csv(resumed / "dmo.csv")) == 3


def test_start_percent_neither_number_nor_auto(tmp_path, capsys):
    from workbench.cli import main

    design = _design(tmp_path, f"{{specs: [{SPEC}], start_percent: automatic}}")
    line_no = next(i for i, ln in enumerate(design.read_text().splitlines(), 1) if ln.startswith("dmo:"))
    assert main(["dmo", str(design), "--out", str(tmp_path / "out"), "--quiet"]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert f"{design}:{line_no}: field dmo.start_percent" in line and "a number or auto" in line
    assert not (tmp_path / "out").exists()
