"""Hostile-input fuzz suite: mutations of every committed design, model and spec-set file, run
through the ``design`` entry point in-process, never end in a traceback or a partial output.

Independent source: the CLI's contract itself (``workbench.cli`` docstring, DESIGN.md
"Conventions"): exit status 0 or 2, an error printed as one line ``design: error: ...``, output
files written atomically (a failed command leaves no output and no temporary file). Hypothesis
draws the mutations (delete a key, change a type, a NaN / inf / huge / negative / zero value, a
broken encoding, a YAML tag, a truncated file) from a fixed seed (``derandomize``), so a run is
reproducible; the default run has a fixed example count per file, ``-m slow`` a larger one and
the slow files (the 63-state design, the LCTR2 and XV-15 aircraft). The number of cases and of
failures is printed in the terminal summary (``tests/conftest.py``).
"""
from __future__ import annotations

import contextlib
import io
import json
import math
import os
import shutil
import signal
import traceback
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from workbench.cli import main

ROOT = Path(__file__).resolve().parents[1]
#: A case that runs longer than this is a failure (a hostile value must not make a command hang).
CASE_TIMEOUT_S = 120
#: Multiplies every example count (``FUZZ_SCALE=10 python -m pytest tests/test_fuzz_inputs.py``
#: for a longer exploration; the committed counts are those below).
SCALE = int(os.environ.get("FUZZ_SCALE", "1"))

# Values a mutation puts in place of a node: non-finite, huge, tiny, negative, zero, other types.
HOSTILE_NUMBERS = [math.nan, math.inf, -math.inf, 1e308, -1e308, 1e12, 1e-300, -1.0, -1e6, 0, 0.0, 10 ** 30]
OTHER_TYPES = [None, "", "not a number", True, [], {}, [1, 2, 3], {"unexpected": 1}, "1e-5"]
TAGS = ["!!python/object/apply:os.system ['echo pwned']", "!!binary aGVsbG8=", "!custom 1",
        "!!python/name:os.system", "!!set {a: null}", "!!timestamp 2024-01-01"]
MUTATIONS = ("delete", "number", "retype", "encoding", "tag", "truncate")


def _nodes(doc, path=()):
    """Every (path, node) of a plain YAML tree, root first."""
    out = [(path, doc)]
    if isinstance(doc, dict):
        for key, value in doc.items():
            out += _nodes(value, path + (key,))
    elif isinstance(doc, list):
        for k, value in enumerate(doc):
            out += _nodes(value, path + (k,))
    return out


def _replace(doc, path, value=None, delete=False):
    parent = doc
    for key in path[:-1]:
        parent = parent[key]
    if delete:
        del parent[path[-1]]
    else:
        parent[path[-1]] = value


@st.composite
def mutated_bytes(draw, original: str, json_file: bool = False) -> bytes:
    """One hostile variant of a YAML (or, with ``json_file``, a JSON) file's text."""
    kind = draw(st.sampled_from([m for m in MUTATIONS if not (json_file and m == "tag")]))
    if kind in ("delete", "number", "retype"):
        doc = json.loads(original) if json_file else yaml.safe_load(original)
        paths = [p for p, _ in _nodes(doc) if p]
        path = paths[draw(st.integers(0, len(paths) - 1))]
        if kind == "delete":
            _replace(doc, path, delete=True)
        else:
            _replace(doc, path, draw(st.sampled_from(HOSTILE_NUMBERS if kind == "number" else OTHER_TYPES)))
        if json_file:
            return json.dumps(doc).encode()
        return yaml.safe_dump(doc, sort_keys=False, allow_unicode=True).encode()
    data = original.encode()
    if kind == "encoding":
        at = draw(st.integers(0, len(data)))
        junk = draw(st.sampled_from([b"\xff\xfe", b"\xe9", b"\x80\x81", b"\x00", b"\xc3("]))
        return data[:at] + junk + data[at:]
    if kind == "truncate":
        return data[:draw(st.integers(0, len(data) - 1))]
    lines = original.splitlines(keepends=True)
    candidates = [k for k, line in enumerate(lines) if ": " in line and not line.lstrip().startswith("#")]
    k = candidates[draw(st.integers(0, len(candidates) - 1))]
    key, _, value = lines[k].partition(": ")
    lines[k] = f"{key}: {draw(st.sampled_from(TAGS))} {value}" if value.strip() else f"{key}: {draw(st.sampled_from(TAGS))}\n"
    return "".join(lines).encode()


class _Timeout(Exception):
    pass


def _on_alarm(signum, frame):
    raise _Timeout(f"the command ran longer than {CASE_TIMEOUT_S} s")


def run_cli(argv: list[str], outputs: list[Path]) -> tuple[int, str]:
    """Run ``design argv`` in-process; fail on a traceback, an exit status other than 0 or 2,
    an error that is not one ``design: error:`` line, or (exit 2) any output left behind."""
    err, out = io.StringIO(), io.StringIO()
    previous = signal.signal(signal.SIGALRM, _on_alarm)
    signal.alarm(CASE_TIMEOUT_S)
    try:
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
            try:
                rc = main(argv)
            except SystemExit as exc:  # argparse: usage errors exit 2
                rc = exc.code
    except BaseException:
        pytest.fail(f"design {' '.join(argv)} raised:\n{traceback.format_exc()}")
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    text = err.getvalue()
    assert rc in (0, 2), (argv, rc, text)
    assert "Traceback" not in text, (argv, text)
    if rc == 2:
        lines = [line for line in text.splitlines() if line and not line.startswith("design: warning:")]
        assert lines and (lines[-1].startswith("design: error:") or lines[-1].startswith("usage:")
                          or "error:" in lines[-1]), (argv, text)
        for path in outputs:
            assert not path.exists() or (path.is_dir() and not any(path.iterdir())), (argv, text, path)
    for path in outputs:
        base = path if path.is_dir() else path.parent
        if base.exists():
            assert not list(base.rglob("*.tmp")), (argv, "temporary file left", list(base.rglob("*.tmp")))
    return rc, text


@pytest.fixture(scope="module")
def workspace(tmp_path_factory):
    """A copy of the committed inputs (designs, specs, models) the mutated files replace, and a
    result of the heave design (``results/heave/result.json``) for the result-file cases."""
    ws = tmp_path_factory.mktemp("fuzz")
    for folder in ("designs", "specs", "models"):
        shutil.copytree(ROOT / folder, ws / folder)
    rc, text = run_cli(["run", str(ws / "designs/lctr_hover_heave.yaml"), "--max-iter", "1", "--no-report",
                        "--quiet", "--out", str(ws / "results/heave")], [])
    assert rc == 0, text
    return ws


class _Case:
    """Writes one mutated file over its copy in the workspace, runs the commands, restores it."""

    def __init__(self, workspace: Path, relative: str, log: dict, kind: str):
        self.ws, self.relative, self.log, self.kind = workspace, relative, log, kind
        self.target = workspace / relative
        self.original = self.target.read_bytes()
        self.count = 0

    def __call__(self, data: bytes, commands) -> None:
        self.count += 1
        self.target.write_bytes(data)
        try:
            for make_argv in commands:
                out = self.ws / "out" / f"{self.target.stem}_{self.count}"
                argv, outputs = make_argv(self.target, out)
                rc, _ = run_cli(argv, outputs)
                self.log.setdefault(self.kind, [0, 0])[rc == 0] += 1
                shutil.rmtree(self.ws / "out", ignore_errors=True)
        finally:
            self.target.write_bytes(self.original)


# ---------------------------------------------------------------- commands per kind of file
def _evaluate(path, out):
    return ["evaluate", str(path), "--format", "json"], []


def _run_one_iteration(path, out):
    return ["run", str(path), "--max-iter", "1", "--no-report", "--quiet", "--out", str(out)], [out]


def _model_show(path, out):
    return ["model", "show", str(path), "--format", "json"], []


def _model_import(path, out):
    return ["model", "import", str(path), "--out", str(out / "model.npz")], [out / "model.npz"]


def _spec_set(path, out):
    return ["specs", "--set", str(path), "--format", "json"], []


def _trim(path, out):
    return ["trim", str(path), "--format", "json"], []


def _rotor(path, out):
    return ["rotor", str(path), "--format", "json"], []


def _evaluate_at_result(path, out):
    return ["evaluate", str(path.parents[2] / "designs/lctr_hover_heave.yaml"), "--gains", str(path),
            "--format", "json"], []


def _report(path, out):
    return ["report", str(path.parent), "--out", str(out / "report.html")], [out / "report.html"]


def _dmo_one_step(path, out):
    return ["dmo", str(path), "--steps", "1", "--no-report", "--quiet", "--out", str(out)], [out]


def _design_using_spec_set(design: str):
    def make(path, out):
        return ["evaluate", str(path.parents[1] / "designs" / design), "--format", "json"], []
    return make


def _fuzz(relative: str, kind: str, commands, examples: int, slow: bool = False):
    """A hypothesis test of ``examples`` mutations of one committed file (marked ``slow`` on
    request)."""

    @settings(max_examples=examples * SCALE, derandomize=True, database=None, deadline=None,
              suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                                     HealthCheck.data_too_large])
    @given(data=st.data())
    def test(workspace, fuzz_log, data):
        case = _Case(workspace, relative, fuzz_log, kind)
        original = case.original.decode()
        case(data.draw(mutated_bytes(original, json_file=relative.endswith(".json")), label=relative), commands)

    return pytest.mark.slow(test) if slow else test


# Default run: a fixed number of examples per file (the published-model designs, the spec sets,
# the published linear models, the fast aircraft examples, the rotors).
test_fuzz_heave_design = _fuzz("designs/lctr_hover_heave.yaml", "design", [_evaluate, _run_one_iteration], 80)
test_fuzz_latdir_design = _fuzz("designs/lctr_hover_latdir.yaml", "design", [_evaluate], 30)
test_fuzz_acah_spec_set = _fuzz("specs/acah_hover.yaml", "spec set",
                                [_spec_set, _design_using_spec_set("lctr_hover_heave.yaml")], 40)
test_fuzz_rigid_spec_set = _fuzz("specs/acah_hover_rigid.yaml", "spec set", [_spec_set], 20)
test_fuzz_trc_spec_set = _fuzz("specs/trc_hover.yaml", "spec set", [_spec_set], 20)
test_fuzz_published_models = [
    _fuzz(f"models/published/{p.name}", "linear model", [_model_show, _model_import], 10)
    for p in sorted((ROOT / "models/published").glob("*.yaml"))]
for _p, _test in zip(sorted((ROOT / "models/published").glob("*.yaml")), test_fuzz_published_models):
    globals()[f"test_fuzz_model_{_p.stem}"] = _test
del test_fuzz_published_models
test_fuzz_rigid_point_force = _fuzz("models/examples/rigid_point_force.yaml", "aircraft", [_trim], 40)
test_fuzz_rigid_aero = _fuzz("models/examples/rigid_aero.yaml", "aircraft", [_trim], 20)
test_fuzz_result_file = _fuzz("results/heave/result.json", "result", [_evaluate_at_result], 40)
test_fuzz_tiltrotor_rotor = _fuzz("models/rotors/tiltrotor_3blade.yaml", "rotor", [_rotor], 20)
test_fuzz_articulated_rotor = _fuzz("models/rotors/articulated_demo.yaml", "rotor", [_rotor], 15)

# Slow run (-m slow): ten times the examples of the fast files, and the files whose commands take
# seconds per case (the 63-state full-order design, the LCTR2 and XV-15 aircraft, the rotor
# aircraft examples).
for _relative, _kind, _commands, _n in [
        ("designs/lctr_hover_heave.yaml", "design", [_evaluate, _run_one_iteration], 300),
        ("designs/lctr_hover_latdir.yaml", "design", [_evaluate, _run_one_iteration], 100),
        ("designs/lctr_acah_full.yaml", "design", [_evaluate], 30),
        ("specs/acah_hover.yaml", "spec set", [_spec_set, _design_using_spec_set("lctr_hover_heave.yaml")], 200),
        ("models/published/hover_latdir_multibody.yaml", "linear model", [_model_show, _model_import], 100),
        ("models/examples/rigid_point_force.yaml", "aircraft", [_trim], 120),
        ("models/examples/coaxial.yaml", "aircraft", [_trim], 25),
        ("models/examples/tiltrotor_rotors.yaml", "aircraft", [_trim], 15),
        ("models/examples/uh60a_helicopter.yaml", "aircraft", [_trim], 15),
        ("models/xv15.yaml", "aircraft", [_trim], 12),
        ("models/lctr2.yaml", "aircraft", [_trim], 8),
        ("models/rotors/uh60a_main.yaml", "rotor", [_rotor], 40),
        ("results/heave/result.json", "result", [_evaluate_at_result, _report], 25)]:
    globals()[f"test_fuzz_slow_{Path(_relative).stem}"] = _fuzz(_relative, _kind, _commands, _n, slow=True)
test_fuzz_slow_dmo = _fuzz("designs/lctr_hover_heave.yaml", "design", [_dmo_one_step], 15, slow=True)
