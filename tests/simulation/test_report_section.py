"""The report's simulation section, from the folders ``design simulate`` wrote.

Contract (issue 22 item 6): the records read back equal what was simulated (CSV round trip at
its 10 significant digits, limit modes included); the section shows the time histories and
autospectra figures and one table row per run in the comparison's order; ``design report
--simulation`` puts it into the page with its table-of-contents entry.
"""
import json

import numpy as np
import pytest

from workbench.cli.main import main
from workbench.report.simulation_section import simulation_section
from workbench.simulation import ClosedLoopSimulation, step_input
from workbench.simulation.simulation_files import read_simulation, write_simulation

HEAVE = "designs/lctr_hover_heave.yaml"


def test_records_read_back(heave, tmp_path):
    res = ClosedLoopSimulation(heave.architecture, heave.initial_gains).run(step_input("heave", 4.0), 3.0)
    assert (np.abs(res.limit_modes["heave"]) == 1).any()          # a 4 in step reaches the rate limit
    write_simulation(res, tmp_path)
    back, doc = read_simulation(tmp_path)
    assert list(back.signals) == list(res.signals)
    for k, v in res.signals.items():
        assert np.allclose(back.signals[k], v, rtol=1e-9, atol=1e-12 * max(1.0, np.abs(v).max())), k
    assert np.array_equal(back.limit_modes["heave"], res.limit_modes["heave"])
    assert doc["saturation"] == res.saturation and back.units["heave/actuator"] == "in"


def test_section_and_report_hook(tmp_path, capsys):
    (tmp_path / "b.json").write_text(json.dumps({"gains": {"K_hdot": 0.5, "K_str_heave": 0.0}}))
    (tmp_path / "a.json").write_text(json.dumps({"gains": {"K_hdot": 0.5, "K_str_heave": -0.03}}))
    sim = tmp_path / "sim"
    assert main(["simulate", HEAVE, "--compare", str(tmp_path / "b.json"), str(tmp_path / "a.json"),
                 "--step", "heave=0.5", "--turbulence", "2", "--duration", "20", "--out", str(sim)]) == 0
    html = simulation_section([sim])
    assert html.count('<figure class="plot">') == 2
    rows = html.split("<tr>")[2:]
    assert [r.split("</td>")[0].removeprefix("<td>") for r in rows] == ["b", "a"]
    assert "no RmsAcG1 comparison" in html
    with pytest.raises(Exception, match="not a simulation folder"):
        simulation_section([tmp_path / "nothing"])
    # the hook: a result folder of the same design (gains only) and --simulation
    from workbench.design import load_design

    design = load_design(HEAVE)
    result = tmp_path / "result"
    result.mkdir()
    (result / "result.json").write_text(json.dumps({
        "format": "workbench-result", "format_version": 1,
        "design": {"name": design.name, "file": str(design.path), "plant": "heave_multibody", "axes": ["heave"]},
        "gains": design.gains_dict(design.initial_gains), "specs": [], "stages": [], "success": True}))
    assert main(["report", str(result), "--simulation", str(sim)]) == 0
    page = (result / "report.html").read_text()
    assert '<h2 id="simulation">' in page and 'href="#simulation"' in page
