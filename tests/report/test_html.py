"""The HTML report: content against independent computations, self-containment, comparison,
bad input."""
from __future__ import annotations

import json
import math
import re
import shutil
from html.parser import HTMLParser
from pathlib import Path

import control
import numpy as np
import pandas as pd
import pytest
from scipy.optimize import brentq

from workbench.errors import WorkbenchError
from workbench.report.html import write_report


class _Page(HTMLParser):
    """Tags with their attributes, figures with their inner SVG text, style/script blocks."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.tags: list[tuple[str, dict]] = []
        self.figures: list[dict] = []
        self._fig = None
        self._in = []
        self.styles: list[str] = []
        self.scripts = 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        self.tags.append((tag, a))
        self._in.append(tag)
        if tag == "figure" and "plot" in (a.get("class") or ""):
            self._fig = {"attrs": a, "text": [], "svg": 0, "img": 0}
        elif self._fig is not None and tag == "svg":
            self._fig["svg"] += 1
        elif self._fig is not None and tag == "img":
            self._fig["img"] += 1
        if tag == "script":
            self.scripts += 1

    def handle_endtag(self, tag):
        if self._in:
            self._in.pop()
        if tag == "figure" and self._fig is not None:
            self.figures.append(self._fig)
            self._fig = None

    def handle_data(self, data):
        if self._fig is not None and "text" in self._in:
            self._fig["text"].append(data)
        if self._in and self._in[-1] == "style":
            self.styles.append(data)


def _parse(path: Path) -> _Page:
    page = _Page()
    page.feed(path.read_text(encoding="utf-8"))
    return page


@pytest.fixture(scope="module")
def latdir_report(latdir_result) -> Path:
    """The report `design run` wrote (through write_report)."""
    return latdir_result / "report.html"


def test_write_report_default_path_and_atomic(latdir_result, tmp_path):
    d = tmp_path / "copy"
    shutil.copytree(latdir_result, d)
    (d / "report.html").unlink()
    assert write_report([d]) == d / "report.html"
    assert (d / "report.html").read_text(encoding="utf-8").startswith("<!DOCTYPE html>")
    assert not list(d.glob(".report.html.*"))  # no temporary left


def test_every_section_and_figure(latdir_report, latdir_result):
    page = _parse(latdir_report)
    result = json.loads((latdir_result / "result.json").read_text())
    axes = result["design"]["axes"]
    by = {}
    for f in page.figures:
        by.setdefault((f["attrs"].get("data-kind"), f["attrs"].get("data-axis")), []).append(f)
    for axis in axes:
        assert len(by[("bode", axis)]) == 1
        assert len(by[("nichols", axis)]) == 2  # rigid-body and structural ranges
        for kind in ("command", "step", "disturbance"):
            assert len(by[(kind, axis)]) == 1, (kind, axis)
    assert by[("strain", "strain_root_beam")]
    # one spec window per spec of the result
    assert len(by[("spec", "")]) == len(result["specs"])
    for f in page.figures:
        assert f["svg"] + f["img"] == 1
    text = latdir_report.read_text(encoding="utf-8")
    for heading in ("Summary", "Key figures", "Specifications", "Spec windows", "Axis: roll", "Axis: yaw",
                    "Strain response to turbulence", "hard specs"):
        assert heading in text
    for gain in result["gains"]:
        assert f"<td>{gain}</td>" in text
    # every spec of the result in the table with its Level colour
    for s in result["specs"]:
        assert f"level{s['level']}" in text


def test_no_external_references(latdir_report):
    page = _parse(latdir_report)
    assert page.scripts == 0  # nothing to run
    for tag, attrs in page.tags:
        for key in ("src", "href", "xlink:href", "data"):
            v = (attrs.get(key) or "").strip().lower()
            assert not v.startswith(("http:", "https:", "//", "file:", "ftp:")), (tag, key, v)
            if tag == "img" and key == "src":
                assert v.startswith("data:image/"), v
        assert not (tag == "link" and "stylesheet" in (attrs.get("rel") or "")), attrs
    css = "\n".join(page.styles)
    assert "@import" not in css and "url(" not in css


def test_key_figures_match_python_control(latdir_result):
    """Crossover and rigid-body phase margin of the table against python-control on the
    exported broken-loop state-space model (an independent path: state space, dense grid)."""
    from workbench.design import load_design
    from workbench.report.data import collect

    view = collect(latdir_result)
    result = json.loads((latdir_result / "result.json").read_text())
    design = load_design(result["design"]["file"])
    free = np.array([result["gains"][n] for n in design.architecture.gain_names])
    for axis in view.axes:
        L = design.architecture.loop_model("broken", axis, free).to_control()
        logmag = lambda lw: math.log(abs(complex(L(1j * math.exp(lw)))))
        w = np.geomspace(*view.ranges[axis].low, 4001)
        mag = np.abs(control.frequency_response(L, w).complex.ravel())
        cross = np.nonzero((mag[:-1] - 1) * (mag[1:] - 1) < 0)[0]
        wc = [math.exp(brentq(logmag, math.log(w[i]), math.log(w[i + 1]), xtol=1e-12)) for i in cross]
        assert view.key_figures[axis]["crossover"] == pytest.approx(wc[0], rel=1e-6)
        pm = [math.degrees(np.angle(-complex(L(1j * x)))) for x in wc]  # arg L + 180, wrapped
        assert abs(view.key_figures[axis]["pm_rigid"]) == pytest.approx(min(abs(p) for p in pm), abs=1e-4)


def test_comparison_shows_every_design_in_every_overlaid_figure(three_results, tmp_path):
    out = write_report(three_results, tmp_path / "comparison.html")
    page = _parse(out)
    overlaid = [f for f in page.figures if f["attrs"].get("data-designs")]
    kinds = {f["attrs"]["data-kind"] for f in overlaid}
    assert {"bode", "nichols", "command", "step", "disturbance", "strain", "stages"} <= kinds
    labels = overlaid[0]["attrs"]["data-designs"].split("|")
    assert len(set(labels)) == 3
    for f in overlaid:
        assert f["attrs"]["data-designs"].split("|") == labels
        legend = " ".join(f["text"])
        for label in labels:
            assert label in legend, (f["attrs"]["data-kind"], f["attrs"].get("data-axis"), label)
    text = out.read_text(encoding="utf-8")
    # key-figure table: one column per design, strain change vs the first design (0 % for it)
    row = re.search(r"<td>strain_root_beam RMS change vs [^<]*</td>(.*?)</tr>", text, re.S).group(1)
    cells = re.findall(r'<td class="num">([^<]*)</td>', row)
    assert len(cells) == 3 and cells[0] == "0"


def test_mixed_plants_are_labelled(latdir_result, heave_result, tmp_path):
    out = write_report([latdir_result, heave_result], tmp_path / "mixed.html")
    text = out.read_text(encoding="utf-8")
    assert "different plants" in text
    assert "(hover_latdir_multibody)" in text and "(heave_multibody)" in text
    page = _parse(out)
    axes = {f["attrs"].get("data-axis") for f in page.figures if f["attrs"].get("data-kind") == "bode"}
    assert axes == {"roll", "yaw", "heave"}


def test_dmo_section(latdir_result, tmp_path):
    d = tmp_path / "dmo"
    shutil.copytree(latdir_result, d)
    steps = np.arange(4)
    pd.DataFrame({"step": steps, "margin_percent": 10.0 * steps, "feasible": [True, True, True, False],
                  "raw:RmsAcG1.strain_root_beam": 1.0 - 0.1 * steps,
                  "required:RmsAcG1.strain_root_beam": 1.05 - 0.1 * steps,
                  "gain:K_str_roll": 0.01 * steps, "actuator_rms:roll": 0.2 + 0.01 * steps,
                  "damping:antisym_beam": 0.05 + 0.01 * steps}).to_csv(d / "dmo.csv", index=False)
    page = _parse(write_report([d]))
    dmo = [f for f in page.figures if f["attrs"].get("data-kind") == "dmo"]
    assert len(dmo) == 5
    assert (d / "report.html").exists()


def test_bad_input(tmp_path, latdir_result):
    out = tmp_path / "out.html"
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(WorkbenchError, match="no result.json"):
        write_report([empty], out)
    with pytest.raises(WorkbenchError, match="no such result directory"):
        write_report([tmp_path / "missing"], out)
    with pytest.raises(WorkbenchError, match="no result directory given"):
        write_report([], out)
    old = tmp_path / "old"
    shutil.copytree(latdir_result, old)
    data = json.loads((old / "result.json").read_text())
    data["format_version"] = 0
    (old / "result.json").write_text(json.dumps(data))
    with pytest.raises(WorkbenchError, match="format version 0") as exc:
        write_report([old], out)
    assert "\n" not in str(exc.value)
    gone = tmp_path / "gone"
    shutil.copytree(latdir_result, gone)
    data = json.loads((gone / "result.json").read_text())
    data["design"]["file"] = str(tmp_path / "nowhere.yaml")
    (gone / "result.json").write_text(json.dumps(data))
    with pytest.raises(WorkbenchError, match="does not exist"):
        write_report([latdir_result, gone], out)
    assert not out.exists() and not list(tmp_path.glob(".out.html.*"))
