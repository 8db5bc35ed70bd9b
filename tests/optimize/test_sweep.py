"""``design sweep`` and the executors: grid order, parameter paths into the design file, plant
perturbations (closed form: the scaled entry and the state-derivative output that follows it),
a Dask ``LocalCluster`` run equal to the serial one, BLAS pinning in worker processes, and bad
input (one located line, exit 2, nothing written)."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

REPO = Path(__file__).resolve().parents[2]
HEAVE = REPO / "designs" / "lctr_hover_heave.yaml"


def _sweep(*args) -> int:
    from workbench.cli import main

    return main(["sweep", *map(str, args)])


def test_grid_is_the_product_in_order():
    from workbench.optimize.sweep import parse_param, sweep_points

    a = parse_param("architecture.axes.heave.crossover=1.5,2")
    b = parse_param("specs.override.DstBwG1.heave.level12=0.9,1.0,1.1")
    assert a == ("architecture.axes.heave.crossover", [1.5, 2])
    points = sweep_points([a, b])
    assert len(points) == 6
    assert [p[0][1] for p in points] == [1.5, 1.5, 1.5, 2, 2, 2]
    assert [p[1][1] for p in points] == [0.9, 1.0, 1.1] * 2


def test_point_design_sets_fields(tmp_path):
    from workbench.design import load_design
    from workbench.optimize.sweep import point_design

    path = point_design(HEAVE, [("architecture.axes.heave.crossover", 2.5),
                                ("specs.override.DstBwG1.heave.level12", 1.2),
                                ("specs.override.RmsAcG1.strain_beam.level23", 5.0e-5),
                                ("architecture.axes.heave.feedback.0.integral_ratio", 0.5)], tmp_path)
    doc = yaml.safe_load(path.read_text())
    axis = doc["architecture"]["axes"]["heave"]
    assert axis["crossover"] == 2.5 and axis["feedback"][0]["integral_ratio"] == 0.5
    assert doc["specs"]["override"]["DstBwG1.heave"] == {"level12": 1.2}
    assert doc["specs"]["override"]["RmsAcG1.strain_beam"]["level23"] == 5.0e-5
    # the point's file is a working design from its own folder
    design = load_design(path)
    assert design.specs[design.spec_index("DstBwG1.heave")].params["level12"] == 1.2
    strain = design.specs[design.spec_index("RmsAcG1.strain_beam")].params
    original = load_design(HEAVE).specs[load_design(HEAVE).spec_index("RmsAcG1.strain_beam")].params
    assert strain["level23"] == 5.0e-5 and strain["level12"] == original["level12"]


def test_plant_perturbation_closed_form(tmp_path):
    from workbench.lti import LinearModel
    from workbench.lti.published import load_model
    from workbench.optimize.sweep import point_design

    plant = load_model("heave_multibody")
    path = point_design(HEAVE, [("plant.scale.A.w.w", 1.3), ("plant.B.w.dcol", -0.5)], tmp_path)
    model = LinearModel.load(yaml.safe_load(path.read_text())["plant"]["model"])
    i, u = plant.states.index("w"), plant.inputs.index("dcol")
    expected_A, expected_B = plant.A.copy(), plant.B.copy()
    expected_A[i, i] *= 1.3
    expected_B[i, u] = -0.5
    np.testing.assert_array_equal(model.A, expected_A)
    np.testing.assert_array_equal(model.B, expected_B)
    # w_dot is the state derivative of w: its output row follows (C = A row, D = B row)
    k = plant.outputs.index("w_dot")
    np.testing.assert_array_equal(model.C[k], expected_A[i])
    np.testing.assert_array_equal(model.D[k], expected_B[i])
    # an output that is not a state derivative keeps its published row
    s = plant.outputs.index("strain_root_beam")
    np.testing.assert_array_equal(model.C[s], plant.C[s])


PARAM = "architecture.axes.heave.crossover=1.5,2.0"


@pytest.fixture(scope="module")
def heave_file(tmp_path_factory):
    """The heave design as it is when the tests start (the one in designs/ is being tuned)."""
    copy = tmp_path_factory.mktemp("design") / HEAVE.name
    copy.write_bytes(HEAVE.read_bytes())
    return copy


@pytest.fixture(scope="module")
def serial_sweep(tmp_path_factory, heave_file):
    out = tmp_path_factory.mktemp("sweep") / "serial"
    assert _sweep(heave_file, "--param", PARAM, "--workers", "1", "--out", out, "--quiet") == 0
    return out


def test_serial_sweep_outputs(serial_sweep, heave_file):
    import json

    from workbench.design import load_design
    from workbench.optimize.run import initial_point, optimize_design

    table = pd.read_csv(serial_sweep / "sweep.csv")
    assert list(table["point"]) == [0, 1]
    assert list(table["param:architecture.axes.heave.crossover"]) == [1.5, 2.0]
    # point 0 is the design itself (crossover 1.5 in the file): same gains as optimising it directly
    design = load_design(heave_file)
    assert {a.name: a for a in design.file.architecture.axes}["heave"].crossover == 1.5
    direct = optimize_design(design, initial_point(design)[0])
    for k, name in enumerate(design.gain_names):
        assert table.loc[0, f"gain:{name}"] == pytest.approx(direct.x[k], rel=1e-9, abs=1e-12)
    for k in (0, 1):
        doc = json.loads((serial_sweep / f"point_{k:03d}" / "result.json").read_text())
        assert doc["sweep"]["point"] == k
        assert doc["gains"]["K_hdot"] == table.loc[k, "gain:K_hdot"]
    assert table.loc[0, "gain:K_hdot"] != table.loc[1, "gain:K_hdot"]


def test_dask_local_cluster_equals_serial(serial_sweep, heave_file, tmp_path):
    distributed = pytest.importorskip("distributed", reason="the [distributed] extra is not installed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        out = tmp_path / "dask"
        assert _sweep(heave_file, "--param", PARAM, "--scheduler", cluster.scheduler_address,
                      "--out", out, "--quiet") == 0
    serial = pd.read_csv(serial_sweep / "sweep.csv")
    dask = pd.read_csv(out / "sweep.csv")
    assert list(dask.columns) == list(serial.columns)
    pd.testing.assert_frame_equal(dask, serial, rtol=1e-9, atol=1e-14)


def test_worker_processes_pin_blas_threads():
    from workbench.optimize.executors import BLAS_THREAD_VARIABLES, ProcessExecutor

    saved = {k: os.environ.get(k) for k in BLAS_THREAD_VARIABLES}
    with ProcessExecutor(2) as ex:
        seen = ex.map(os.getenv, list(BLAS_THREAD_VARIABLES))
    assert seen == ["1"] * len(BLAS_THREAD_VARIABLES)
    assert {k: os.environ.get(k) for k in BLAS_THREAD_VARIABLES} == saved


def _one_error_line(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    return err[0]


@pytest.mark.parametrize("param, expected", [
    ("architecture.axes.pitch.crossover=1,2", "field architecture.axes"),
    ("architecture.axes.heave.feedback.3.proportional=1", "is a list"),
    ("plant.scale.A.w.theta=1.1", "'theta' is not a column of A"),
    ("architecture.axes.heave.crossover=", "comma-separated values"),
])
def test_bad_param_is_one_located_line_and_writes_nothing(tmp_path, capsys, param, expected):
    out = tmp_path / "out"
    assert _sweep(HEAVE, "--param", param, "--out", out, "--workers", "1", "--quiet") == 2
    line = _one_error_line(capsys)
    assert line.startswith("design: error: ") and expected in line
    if "architecture" in expected or "list" in expected:
        assert f"{HEAVE}:" in line
    assert not out.exists()


def test_point_design_of_an_aircraft_plant_finds_its_model(tmp_path):
    """A design whose plant is an aircraft file (``plant: {aircraft: ...}``, relative to the
    design's folder or its parent) gives sweep points that load from their own folder: the
    point's plant is the original's (same trim and linearization, compared exactly)."""
    import shutil

    from workbench.design import load_design
    from workbench.optimize.sweep import point_design

    repo = tmp_path / "repo"
    (repo / "models").mkdir(parents=True)
    (repo / "designs").mkdir()
    shutil.copy(REPO / "models" / "examples" / "rigid_aero.yaml", repo / "models" / "a.yaml")
    design = repo / "designs" / "flying.yaml"
    design.write_text(
        "name: flying\nplant:\n  aircraft: models/a.yaml\n  condition: {speed_kt: 60}\n"
        "  drop_states: [psi]\narchitecture:\n  actuators: {natural_frequency_hz: 8.0, "
        "damping: 0.7}\n  axes:\n    roll:\n      stick: dlat\n      actuator: dlat\n"
        "      response: phi\n      feedback:\n        - {signal: phi, reference: none, "
        "proportional: K_phi}\ngains:\n  K_phi: {initial: 0.5, bounds: [0.0, 5.0]}\n")
    path = point_design(design, [("gains.K_phi.initial", 0.7)], tmp_path / "points" / "p0")
    doc = yaml.safe_load(path.read_text())
    assert Path(doc["plant"]["aircraft"]) == (repo / "models" / "a.yaml").resolve()
    _d = load_design(path)
    plant, arch = _d.plant, _d.architecture
    _d = load_design(design)
    original, _ = _d.plant, _d.architecture
    assert plant.states == original.states and "psi" not in plant.states
    np.testing.assert_array_equal(plant.A, original.A)
    np.testing.assert_array_equal(plant.B, original.B)
