"""Hostile inputs and unwritable outputs, one real file or command per class (issue 18):
outputs checked before any computation, a computed result never lost, gains outside their
bounds and null gains refused where they are read, specs defined at any in-bounds gains,
meaningless physical inputs refused, errors located in the file that holds them.

Independent sources: the CLI's contract (exit 2 and one ``design: error:`` line naming the file;
atomic outputs), the file system itself (what can be written), and physics (a blade pitch beyond
90 deg, a stick travel beyond a metre, an advance ratio beyond 1, the unit-gain condition
``1 + P n = 0`` of the App. C.3 loop of :mod:`tests.control.test_margins_and_appc`).
"""
from __future__ import annotations

import contextlib
import importlib
import io
import json
import math
import os
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import pytest

from workbench.cli import main

ROOT = Path(__file__).resolve().parents[1]
HEAVE = ROOT / "designs" / "lctr_hover_heave.yaml"


def cli(*argv, cwd: Path | None = None):
    """``design argv`` in-process: (exit status, stdout, stderr); a traceback fails the test."""
    out, err = io.StringIO(), io.StringIO()
    old = Path.cwd()
    if cwd is not None:
        os.chdir(cwd)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                rc = main([str(a) for a in argv])
            except SystemExit as exc:
                rc = exc.code
    finally:
        os.chdir(old)
    return rc, out.getvalue(), err.getvalue()


def one_error_line(err: str) -> str:
    lines = [line for line in err.strip().splitlines() if not line.startswith("design: warning:")]
    assert len(lines) == 1 and lines[0].startswith("design: error:"), err
    return lines[0]


def _writable(folder: Path) -> bool:
    try:
        fd, name = tempfile.mkstemp(dir=folder)
    except OSError:
        return False
    os.close(fd)
    os.unlink(name)
    return True


@pytest.fixture
def read_only_folder(tmp_path):
    """A folder nobody (not even root) can write in: mode 0555, made immutable when the tests run
    as root (root ignores permission bits), else a folder of the read-only sysfs."""
    folder = tmp_path / "read_only"
    folder.mkdir()
    folder.chmod(0o555)
    immutable = False
    if _writable(folder) and shutil.which("chattr"):
        immutable = subprocess.run(["chattr", "+i", str(folder)], capture_output=True).returncode == 0
    if not _writable(folder):
        yield folder
    else:  # root without CAP_LINUX_IMMUTABLE: sysfs refuses new files to everyone
        yield Path("/sys/kernel")
    if immutable:
        subprocess.run(["chattr", "-i", str(folder)], capture_output=True)
    folder.chmod(0o755)


def _design_copy(tmp_path: Path, replace: tuple[str, str] | None = None, name: str = "design.yaml") -> Path:
    """The heave design in ``tmp_path`` (its spec set by absolute path), optionally edited."""
    text = HEAVE.read_text().replace("specs/acah_hover.yaml", str(ROOT / "specs" / "acah_hover.yaml"))
    if replace is not None:
        assert replace[0] in text
        text = text.replace(*replace)
    path = tmp_path / name
    path.write_text(text)
    return path


# ------------------------------------------------------------------ outputs that cannot be written
def test_run_into_a_read_only_folder_fails_at_once_before_optimising(read_only_folder, monkeypatch):
    """``design run --out <read-only>/x``: exit 2 in well under 2 s, one line, and the optimiser
    is never called (checked before the design is even loaded)."""
    run_module = importlib.import_module("workbench.optimize.run")  # the package exports a function `run`

    def never(*args, **kwargs):
        raise AssertionError("the optimiser ran although the output cannot be written")

    monkeypatch.setattr(run_module, "optimize_design", never)
    started = time.perf_counter()
    rc, _, err = cli("run", HEAVE, "--out", read_only_folder / "result")
    elapsed = time.perf_counter() - started
    assert rc == 2 and "cannot write in" in one_error_line(err), err
    assert elapsed < 2.0, elapsed


@pytest.mark.parametrize("command", [
    lambda f: ["run", HEAVE, "--out", f, "--no-report"],
    lambda f: ["dmo", HEAVE, "--out", f, "--steps", "1"],
    lambda f: ["loops", HEAVE, "--out", f],
    lambda f: ["export-controller", HEAVE, "--out", f],
    lambda f: ["linearize", ROOT / "models/examples/rigid_point_force.yaml", "--out", f / "m.npz"],
    lambda f: ["model", "import", ROOT / "models/published/heave_multibody.yaml", "--out", f / "m.npz"],
    lambda f: ["sweep", HEAVE, "--param", "gains.K_hdot.initial=0.4,0.5", "--out", f],
], ids=["run", "dmo", "loops", "export-controller", "linearize", "model-import", "sweep"])
def test_every_writing_command_refuses_an_output_under_a_regular_file(tmp_path, command):
    """An output path below a regular file: one located line, exit 2, nothing written."""
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder\n")
    rc, _, err = cli(*command(blocker / "sub"))
    line = one_error_line(err)
    assert rc == 2 and str(blocker) in line and "is a file" in line, err
    assert blocker.read_text() == "not a folder\n"


def test_outputs_that_are_folders_or_too_long_names_are_located_errors(tmp_path):
    """``report.html`` existing as a folder, ``linearize --out`` naming a folder, a file name
    longer than the file system allows: one line each, exit 2."""
    result = tmp_path / "r"
    rc, _, err = cli("run", HEAVE, "--out", result, "--max-iter", "1", "--no-report", "--quiet")
    assert rc == 0, err
    (result / "report.html").mkdir()
    rc, _, err = cli("report", result)
    assert rc == 2 and "report.html: is a folder" in one_error_line(err)
    rc, _, err = cli("linearize", ROOT / "models/examples/rigid_point_force.yaml", "--out", tmp_path)
    assert rc == 2 and "is a folder; name a file" in one_error_line(err)
    rc, _, err = cli("run", HEAVE, "--out", tmp_path / ("x" * 300))
    assert rc == 2 and "longer than the file system allows" in one_error_line(err)


def test_a_report_that_cannot_be_written_does_not_lose_the_result(tmp_path, monkeypatch):
    """The optimisation's result.json is written first; a report failure afterwards is one line
    saying so, and the result is there."""
    import workbench.report.html as html
    from workbench.errors import OutputError

    def disk_full(dirs, out=None, **options):      # the options write_report takes
        raise OutputError("could not write this file (No space left on device)", str(out))

    monkeypatch.setattr(html, "write_report", disk_full)
    rc, _, err = cli("run", HEAVE, "--out", tmp_path / "r", "--max-iter", "1", "--quiet")
    line = one_error_line(err)
    assert rc == 2 and "result.json was written" in line and "design report" in line, err
    assert json.loads((tmp_path / "r" / "result.json").read_text())["gains"]


def test_a_result_that_cannot_be_written_after_optimising_is_saved_elsewhere(tmp_path, monkeypatch):
    """If ``result.json`` fails after the optimisation (the folder vanished, the disk filled),
    the result is saved in the working folder and the message says where."""
    run_module = importlib.import_module("workbench.optimize.run")

    real = run_module.write_result
    target = tmp_path / "r" / "result.json"

    def fail_there(path, doc):
        if Path(path) == target:
            raise run_module.OutputError("could not write this file (No space left on device)", str(path))
        return real(path, doc)

    monkeypatch.setattr(run_module, "write_result", fail_there)
    rc, _, err = cli("run", HEAVE, "--out", tmp_path / "r", "--max-iter", "1", "--no-report", "--quiet",
                     cwd=tmp_path)
    line = one_error_line(err)
    assert rc == 2 and "the result was saved to" in line, err
    saved = Path(line.split("the result was saved to ", 1)[1].split(" instead", 1)[0])
    assert saved.parent == tmp_path and json.loads(saved.read_text())["gains"]


# ------------------------------------------------------------------ gains in and out of their bounds
def test_a_gain_inside_wide_bounds_gives_defined_spec_values_and_the_optimiser_recovers(tmp_path):
    """K_hdot = 50 in [0, 100] makes the heave loop unstable: FreHeH1's 5 s step response
    diverges, so the spec is 'not evaluable' (Level 3, normalized 10) rather than a crash; the
    optimiser starts there and leaves it: every hard spec Level 1, FreHeH1 measured and Level 1,
    K_hdot back near 0.5 (from this start it stops in the local optimum the design file describes,
    the beam-mode damping EigDpG1.band_5_10 its only soft spec outside Level 1)."""
    design = _design_copy(tmp_path, ("K_hdot: {initial: 0.5, bounds: [0.0, 2.0]",
                                     "K_hdot: {initial: 50, bounds: [0.0, 100.0]"))
    rc, out, err = cli("evaluate", design, "--format", "json")
    assert rc == 0, err
    fre = next(s for s in json.loads(out)["specs"] if s["key"] == "FreHeH1.heave")
    assert fre["level"] == 3 and fre["normalized"] == 10.0 and "diverges" in fre["raw"]["not_evaluable"]
    rc, _, err = cli("run", design, "--out", tmp_path / "r", "--max-iter", "5", "--no-report", "--quiet")
    assert rc == 0, err
    result = json.loads((tmp_path / "r" / "result.json").read_text())
    specs = {s["key"]: s for s in result["specs"]}
    assert all(s["level"] == 1 for s in specs.values() if s["type"] == "hard"), result["message"]
    assert specs["FreHeH1.heave"]["level"] == 1 and "not_evaluable" not in specs["FreHeH1.heave"]["raw"]
    assert set(result["failing"]) <= {"EigDpG1.band_5_10"} and 0.3 <= result["gains"]["K_hdot"] <= 0.7


@pytest.mark.parametrize("value, words", [(50.0, ["outside its bounds [0, 2]", "gains.K_hdot"]),
                                          (None, ["must be a finite number, got None"])])
def test_gains_files_outside_the_bounds_or_null_are_refused_by_every_reader(tmp_path, value, words):
    """``--gains`` (run, evaluate, loops) and ``design report`` read the same checked gains: a
    value outside the design's bounds or a null is one located line, exit 2."""
    rc, _, err = cli("run", HEAVE, "--out", tmp_path / "r", "--max-iter", "1", "--no-report", "--quiet")
    assert rc == 0, err
    path = tmp_path / "r" / "result.json"
    doc = json.loads(path.read_text())
    doc["gains"]["K_hdot"] = value
    path.write_text(json.dumps(doc))
    for argv in (["evaluate", HEAVE, "--gains", tmp_path / "r"], ["loops", HEAVE, "--gains", path, "--out", tmp_path / "l"],
                 ["report", tmp_path / "r"]):
        rc, _, err = cli(*argv)
        line = one_error_line(err)
        assert rc == 2 and str(path) in line and all(w in line for w in words), (argv, err)
    assert not (tmp_path / "l").exists() and not (tmp_path / "r" / "report.html").exists()


# ------------------------------------------------------------------ physical inputs
def test_a_trim_beyond_any_stick_travel_is_refused(tmp_path):
    """A 1e12 kg fuselage needs ~6e9 in of stick: refused (no controls.limits in the file, so the
    40 in bound of any cockpit control applies), naming the input and its value."""
    text = (ROOT / "models/examples/rigid_point_force.yaml").read_text()
    assert "    mass: 2000.0\n" in text
    path = tmp_path / "heavy.yaml"
    path.write_text(text.replace("    mass: 2000.0\n", "    mass: 1.0e12\n", 1))
    rc, _, err = cli("trim", path)
    line = one_error_line(err)
    assert rc == 2 and "beyond any stick's travel" in line and str(path) in line, err


def test_a_trim_needing_blade_pitch_beyond_90_deg_is_refused():
    """The physical bound holds whatever limits a file declares: a trim whose mixed blade pitch
    exceeds 90 deg is refused (checked on the trim's own numbers)."""
    from workbench.aircraft.trim import MAX_BLADE_PITCH, TrimCondition, _check_limits
    from workbench.aircraft import load_aircraft
    from workbench.errors import TrimError

    aircraft = load_aircraft(ROOT / "models/examples/coaxial.yaml")
    gearing = aircraft.mixing.gains["rotor_upper.theta_0"]["dcol"]
    needed = 1.01 * MAX_BLADE_PITCH / gearing               # inches of collective for 91 deg
    with pytest.raises(TrimError, match="blade pitch rotor_upper.theta_0"):
        _check_limits(aircraft, {"dcol": needed, "dlat": 0.0, "dlon": 0.0, "dped": 0.0}, TrimCondition())


@pytest.mark.parametrize("argv, words", [
    (["trim", ROOT / "models/examples/rigid_point_force.yaml", "--speed", "nan"], ["speed_kt (--speed)", "got nan"]),
    (["trim", ROOT / "models/examples/rigid_point_force.yaml", "--climb", "95"], ["strictly between -90 and 90"]),
    (["rotor", ROOT / "models/rotors/tiltrotor_3blade.yaml", "--mu", "50"], ["advance ratio", "[0, 1]"]),
    (["rotor", ROOT / "models/rotors/tiltrotor_3blade.yaml", "--collective", "400"], ["below 90 deg"]),
])
def test_meaningless_conditions_are_refused_before_any_trim(argv, words):
    rc, _, err = cli(*argv)
    line = one_error_line(err)
    assert rc == 2 and all(w in line for w in words), err


def test_a_high_advance_ratio_warns_in_one_line_and_trims():
    """mu = 0.7 is inside the model's range but the reverse-flow region is large: a one-line
    warning, exit 0, and the trim's advance ratio in the output."""
    rc, out, err = cli("rotor", ROOT / "models/rotors/tiltrotor_3blade.yaml", "--mu", "0.7", "--format", "json")
    assert rc == 0, err
    warnings = [line for line in err.splitlines() if line.startswith("design: warning:")]
    assert len(warnings) == 1 and "advance ratio 0.7" in warnings[0]
    assert json.loads(out)["mu"] == 0.7


# ------------------------------------------------------------------ errors where they belong
def test_an_error_inside_a_referenced_model_file_names_that_file_and_line(tmp_path):
    """A broken published-model file referenced by ``plant.model``: the message names the model
    file's own line as well as the design field."""
    model = tmp_path / "heave_model.yaml"
    text = (ROOT / "models/published/heave_multibody.yaml").read_text()
    assert "zeta:" in text
    model.write_text(text.replace("zeta:", "zeta: .nan #", 1))
    line = 1 + model.read_text().split("zeta:", 1)[0].count("\n")
    design = _design_copy(tmp_path, ("  model: heave_multibody", f"  model: {model}"))
    rc, _, err = cli("evaluate", design)
    message = one_error_line(err)
    assert rc == 2 and f"{model}:{line}" in message and str(design) in message, err


def test_delay_order_is_located_at_its_own_field(tmp_path):
    design = _design_copy(tmp_path, ("  delay_order: 2", "  delay_order: -3"))
    rc, _, err = cli("evaluate", design)
    assert rc == 2 and f"{design}:13: field architecture.delay_order" in one_error_line(err), err


def test_a_singular_algebraic_loop_names_its_gain():
    """App. C.3's loop around an ideal actuator, P n = -1 (unit loop gain): I - D Gamma is
    singular and the message names P and its value."""
    from workbench.config import loads_yaml
    from workbench.design.architecture_file import architecture_from_sections
    from workbench.errors import ArchitectureError
    from workbench.lti import LinearModel

    omega, zeta, n = 9.73, 0.08, 0.45
    plant = LinearModel([[-2 * zeta * omega, -omega ** 2], [1.0, 0.0]], [[n], [0.0]],
                        [[-2 * zeta * omega, -omega ** 2]], [[n]], states=["eta_dot", "eta"], inputs=["delta"],
                        outputs=["eta_ddot"])
    doc = loads_yaml(f"""
architecture:
  algebraic_loops: solve
  axes:
    mode: {{stick: pilot, actuator: delta, actuator_dynamics: none, response: eta_ddot,
            structural: [{{signal: eta_ddot, proportional: P, pi_ratio: 10}}]}}
gains:
  P: {{initial: {-1.0 / n!r}, bounds: [-5.0, 5.0]}}
""", source="appc.yaml")
    arch = architecture_from_sections(plant, doc["architecture"], doc["gains"], source="appc.yaml")
    with pytest.raises(ArchitectureError) as exc:
        arch.closed_loop()
    assert f"P = {-1.0 / n:.4g}" in str(exc.value) and "singular" in str(exc.value), str(exc.value)
    assert math.isfinite(arch.closed_loop([0.5]).A.sum())
