"""Model files in and out (workbench.lti.model_files): generic state-space YAML, descriptor form,
MATLAB .mat, .npz and python-control, each checked against an independent source (python-control,
scipy.io as MATLAB would write it, the closed-form descriptor response, the bits of the input)."""
import json
import subprocess
import sys

import control
import numpy as np
import pytest
import scipy.io

from workbench.cli import main
from workbench.errors import ConfigError, ModelError
from workbench.lti import LinearModel, load_model, read_model, write_model

G = 32.17        # ft/s^2
W = np.array([0.1, 0.5, 1.0, 3.0, 10.0])       # rad/s

STATES = ["u", "w", "q", "theta", "v", "p", "r", "phi"]
INPUTS = ["dlon", "dcol", "dlat", "dped"]
# a made-up, plausible hover helicopter with an attitude-hold SCAS (M_theta, L_phi): stable,
# slowest mode about 0.31 rad/s; ft, s, rad, inches of stick
A_HELI = np.array([
    [-0.020, 0.010, 0.90, -G, 0.004, -0.60, 0.00, 0.0],
    [0.005, -0.310, 0.10, -0.5, 0.002, 0.05, 0.00, 0.0],
    [0.006, 0.002, -1.40, -1.2, 0.003, 0.30, 0.00, 0.0],
    [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [-0.003, 0.001, 0.40, 0.0, -0.045, -0.95, -0.20, G],
    [0.010, 0.004, 0.60, 0.0, -0.030, -4.50, 0.20, -2.0],
    [0.001, -0.006, 0.01, 0.0, 0.012, -0.25, -0.60, 0.0],
    [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.02, 0.0]])
B_HELI = np.array([
    [0.75, -0.15, 0.0, 0.0],
    [0.05, -4.2, 0.0, 0.0],
    [0.22, 0.01, 0.01, 0.0],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.1, 0.35, -0.9],
    [-0.02, 0.06, 0.95, 0.05],
    [0.0, 0.25, 0.04, -0.42],
    [0.0, 0.0, 0.0, 0.0]])
# outputs: every state, and the heave acceleration w_dot (a row of A and B: a non-zero D)
OUTPUTS = STATES + ["w_dot"]
C_HELI = np.vstack([np.eye(8), A_HELI[1]])
D_HELI = np.vstack([np.zeros((8, 4)), B_HELI[1]])
UNITS = {"u": "ft/s", "w": "ft/s", "q": "rad/s", "theta": "rad", "v": "ft/s", "p": "rad/s",
         "r": "rad/s", "phi": "rad", "dlon": "in", "dcol": "in", "dlat": "in", "dped": "in",
         "w_dot": "ft/s^2"}


def _rows(M):
    text = []
    for row in np.atleast_2d(M):
        cells = [repr(float(v)) for v in row]
        assert not any("e" in c for c in cells)      # YAML 1.1 needs 1.0e-05, not 1e-05
        text.append("  - [" + ", ".join(cells) + "]")
    return "\n".join(text)


def _heli_yaml(path, E=None, A=A_HELI, B=B_HELI):
    units = ", ".join(f"{k}: {v}" for k, v in UNITS.items())
    text = (f"name: heli_hover\ndescription: made-up 8-state hover helicopter\n"
            f"states: [{', '.join(STATES)}]\ninputs: [{', '.join(INPUTS)}]\n"
            f"outputs: [{', '.join(OUTPUTS)}]\nunits: {{{units}}}\n"
            f"A:\n{_rows(A)}\nB:\n{_rows(B)}\nC:\n{_rows(C_HELI)}\nD:\n{_rows(D_HELI)}\n")
    if E is not None:
        text += f"E:\n{_rows(E)}\n"
    path.write_text(text)
    return path


def _response(sys):
    """python-control's frequency response as (len(W), outputs, inputs)."""
    return np.moveaxis(control.frequency_response(sys, W).complex, -1, 0)


def _bits(M):
    return np.ascontiguousarray(M, dtype=float).view(np.int64)


def _assert_same(a: LinearModel, b: LinearModel, units=True):
    for key in "ABCD":
        np.testing.assert_array_equal(_bits(getattr(a, key)), _bits(getattr(b, key)), err_msg=key)
    assert (a.states, a.inputs, a.outputs) == (b.states, b.inputs, b.outputs)
    if units:
        signals = a.states + a.inputs + a.outputs
        assert {s: a.units[s] for s in signals if s in a.units} == dict(b.units)


# ---------------------------------------------------------------------------------- YAML
def test_generic_yaml_of_an_8_state_helicopter_matches_python_control(tmp_path):
    m = read_model(_heli_yaml(tmp_path / "heli.yaml"))
    assert m.name == "heli_hover" and m.states == tuple(STATES) and m.inputs == tuple(INPUTS)
    assert m.units["q"] == "rad/s" and m.metadata["description"].startswith("made-up")
    assert m.is_stable()
    ref = _response(control.ss(A_HELI, B_HELI, C_HELI, D_HELI))
    np.testing.assert_allclose(m.freqresp(W), ref, rtol=1e-10, atol=1e-14)


def test_descriptor_form_has_the_response_of_its_standard_form(tmp_path):
    rng = np.random.default_rng(3)
    # a well-conditioned, non-identity, non-symmetric mass matrix (what a model in physical
    # coordinates carries), the descriptor matrices A_d = E A, B_d = E B of the helicopter
    E = np.eye(8) + 0.3 * rng.standard_normal((8, 8))
    E = np.round(E, 3)
    A_d, B_d = np.round(E @ A_HELI, 6), np.round(E @ B_HELI, 6)
    m = read_model(_heli_yaml(tmp_path / "descriptor.yaml", E=E, A=A_d, B=B_d))
    # python-control on the standard form E^-1 A_d, E^-1 B_d
    ref = _response(control.ss(np.linalg.solve(E, A_d), np.linalg.solve(E, B_d), C_HELI, D_HELI))
    np.testing.assert_allclose(m.freqresp(W), ref, rtol=1e-9, atol=1e-13)
    # and the descriptor response itself, C (jw E - A_d)^-1 B_d + D, in closed form
    direct = np.array([C_HELI @ np.linalg.solve(1j * w * E - A_d, B_d) + D_HELI for w in W])
    np.testing.assert_allclose(m.freqresp(W), direct, rtol=1e-9, atol=1e-13)


def _heli_model(A=A_HELI):
    return LinearModel(A, B_HELI, C_HELI, D_HELI, states=STATES, inputs=INPUTS, outputs=OUTPUTS,
                       units=UNITS, name="heli_hover", metadata={"description": "made-up", "source": "tests"})


@pytest.mark.parametrize("suffix", [".yaml", ".yml", ".npz", ".mat"])
def test_round_trip_is_bit_exact_and_keeps_names_and_units(tmp_path, suffix):
    # numbers whose shortest text is awkward: a third, tiny, huge, subnormal and negative zero
    A = A_HELI.copy()
    A[0, 6], A[1, 6], A[2, 6], A[3, 3], A[6, 3] = 1 / 3, 1e-300, 1.2345678901234567e300, 5e-324, -0.0
    m = _heli_model(A)
    path = write_model(m, tmp_path / f"heli{suffix}")
    back = read_model(path)
    _assert_same(m, back)
    assert back.name == "heli_hover"
    assert back.metadata["description"] == "made-up" and back.metadata["source"] == "tests"
    assert [p.name for p in tmp_path.iterdir()] == [path.name]       # atomic: no temp files left


def test_yaml_keeps_names_that_yaml_would_read_as_booleans_or_numbers(tmp_path):
    m = LinearModel(-np.eye(3), np.ones((3, 1)), np.eye(3), states=["on", "no", "1"], inputs=["null"],
                    outputs=["yes", "1e3", "a: b"], name="awkward")
    _assert_same(m, read_model(write_model(m, tmp_path / "awkward.yaml")))


def test_python_control_round_trip_keeps_matrices_names_and_units(tmp_path):
    m = _heli_model()
    sys_ = m.to_control()
    assert list(sys_.state_labels) == STATES and list(sys_.input_labels) == INPUTS
    assert list(sys_.output_labels) == OUTPUTS
    _assert_same(m, LinearModel.from_control(sys_, units=UNITS))
    # a system made in python-control, through a .mat file and back to python-control
    own = control.ss(A_HELI, B_HELI, C_HELI, D_HELI, states=STATES, inputs=INPUTS, outputs=OUTPUTS,
                     name="heli")
    back = read_model(write_model(LinearModel.from_control(own), tmp_path / "heli.mat")).to_control()
    assert (back.state_labels, back.input_labels, back.output_labels) == \
        (own.state_labels, own.input_labels, own.output_labels)
    for key in "ABCD":
        np.testing.assert_array_equal(_bits(getattr(back, key)), _bits(getattr(own, key)))


# ---------------------------------------------------------------------------------- .mat / .npz
def _cell(names, column=False):
    out = np.empty((len(names), 1) if column else (1, len(names)), dtype=object)
    for i, s in enumerate(names):
        out.flat[i] = s
    return out


def test_mat_as_matlab_saves_it(tmp_path):
    """The variables MATLAB's ``save`` writes: names as cell arrays (row or column) or char
    matrices, under MATLAB's ss property names, units as a struct."""
    path = tmp_path / "heli.mat"
    scipy.io.savemat(path, {"A": A_HELI, "B": B_HELI, "C": C_HELI, "D": D_HELI,
                            "StateName": _cell(STATES, column=True),
                            "InputName": np.array([s.ljust(5) for s in INPUTS]),      # char matrix
                            "outputs": _cell(OUTPUTS),
                            "units": {"q": "rad/s", "dlon": "in"}})
    m = load_model(path)
    assert m.states == tuple(STATES) and m.inputs == tuple(INPUTS) and m.outputs == tuple(OUTPUTS)
    assert dict(m.units) == {"q": "rad/s", "dlon": "in"} and m.name == "heli"
    np.testing.assert_array_equal(m.D, D_HELI)
    np.testing.assert_allclose(m.freqresp(W), _response(control.ss(A_HELI, B_HELI, C_HELI, D_HELI)),
                               rtol=1e-10, atol=1e-14)


def test_mat_without_names_and_with_descriptor(tmp_path):
    E = np.diag([2.0, 1.0, 4.0, 1.0, 2.0, 1.0, 0.5, 1.0])
    path = tmp_path / "bare.mat"
    # MATLAB's unnamed signals are '' in StateName; D missing means zero
    scipy.io.savemat(path, {"A": E @ A_HELI, "B": E @ B_HELI, "C": C_HELI, "E": E,
                            "StateName": _cell([""] * 8)})
    m = read_model(path)
    assert m.states == tuple(f"x{i}" for i in range(1, 9))
    assert m.inputs == ("u1", "u2", "u3", "u4") and m.outputs[-1] == "y9"
    np.testing.assert_allclose(m.A, A_HELI, rtol=1e-14, atol=1e-15)
    assert not m.D.any()


def test_plain_npz_arrays(tmp_path):
    path = tmp_path / "plain.npz"
    np.savez(path, A=A_HELI, B=B_HELI, C=C_HELI, states=np.array(STATES))
    m = load_model(path)
    assert m.states == tuple(STATES) and m.inputs == ("u1", "u2", "u3", "u4")
    np.testing.assert_array_equal(m.A, A_HELI)


def test_matlab_class_object_and_singular_e_name_file_and_variable(tmp_path):
    path = tmp_path / "sing.mat"
    E = np.eye(8)
    E[7, 7] = 0.0
    scipy.io.savemat(path, {"A": A_HELI, "B": B_HELI, "C": C_HELI, "E": E})
    with pytest.raises(ModelError, match=r"sing\.mat: variable E: matrix E is singular \(rank 7 of 8\)"):
        read_model(path)
    scipy.io.savemat(path, {"A": A_HELI, "B": B_HELI[:, :3], "C": C_HELI, "D": D_HELI})
    with pytest.raises(ModelError, match=r"sing\.mat: variable D: D has shape 9x4, expected 9x3"):
        read_model(path)


# ---------------------------------------------------------------------------------- errors
def _error(path, text, error=ConfigError):
    path.write_text(text)
    with pytest.raises(error) as info:
        read_model(path)
    return str(info.value)


SMALL = "states: [x, xdot]\ninputs: [f]\noutputs: [x]\nA: [[0, 1], [-4, -0.4]]\nB: [[0], [1]]\nC: [[1, 0]]\n"


def test_singular_e_is_located(tmp_path):
    msg = _error(tmp_path / "dae.yaml", SMALL + "E:\n  - [1, 0]\n  - [2, 0]\n")
    assert msg.startswith(f"{tmp_path / 'dae.yaml'}:7: field E:") and "singular (rank 1 of 2)" in msg


def test_wrong_shaped_b_is_located(tmp_path):
    msg = _error(tmp_path / "b.yaml", SMALL.replace("B: [[0], [1]]", "B: [[0, 1], [1, 2]]"))
    assert f"{tmp_path / 'b.yaml'}:5: field B" in msg and "2x2, expected 2x1 (states x inputs)" in msg


def test_missing_states_is_located(tmp_path):
    msg = _error(tmp_path / "s.yaml", "# my model\n" + SMALL.replace("states: [x, xdot]\n", ""))
    assert msg.startswith(f"{tmp_path / 's.yaml'}:2") and "missing required field 'states'" in msg


def test_bad_entries_names_and_units_are_located(tmp_path):
    f = tmp_path / "e.yaml"
    msg = _error(f, SMALL.replace("A: [[0, 1], [-4, -0.4]]", "A:\n  - [0, 1]\n  - [-4, x]"))
    assert f"{f}:6: field A[1][1]" in msg and "must be a number, got 'x'" in msg
    msg = _error(f, SMALL.replace("states: [x, xdot]", "states: [x, x]"))
    assert f"{f}:1: field states[1]" in msg and "duplicate state name 'x'" in msg
    msg = _error(f, SMALL + "units: {x: ft, F: lbf}\n")
    assert f"{f}:7: field units.F" in msg and "not a state, input or output" in msg
    msg = _error(f, SMALL.replace("outputs: [x]", "outputs: [true]"))
    assert f"{f}:3: field outputs[0]" in msg and "quote it" in msg
    msg = _error(f, SMALL + "Lp: 1\n")
    assert f"{f}:7: field Lp" in msg and "unknown field 'Lp'" in msg


def test_derivative_file_without_structure_says_so(tmp_path):
    msg = _error(tmp_path / "d.yaml", "Z: {w: -0.02}\nzeta: 0.1\n")
    assert "missing required field 'structure'" in msg and "'Z'" in msg


def test_unknown_suffix(tmp_path):
    with pytest.raises(ModelError, match="unknown model file type '.txt'"):
        read_model(tmp_path / "m.txt")
    with pytest.raises(ModelError, match="cannot write a model as '.csv'"):
        write_model(_heli_model(), tmp_path / "m.csv")
    assert not list(tmp_path.iterdir())


def test_load_model_reads_every_format_from_a_path(tmp_path):
    """What a design file's ``plant.model: my_heli.yaml`` (or .mat, .npz) resolves through."""
    yaml_file = _heli_yaml(tmp_path / "my_heli.yaml")
    ref = load_model(str(yaml_file))
    for suffix in (".npz", ".mat"):
        _assert_same(ref, load_model(str(write_model(ref, tmp_path / f"my_heli{suffix}"))))
    assert load_model("heave_multibody").name == "heave_multibody"       # names still work


# ---------------------------------------------------------------------------------- CLI
def _run(*args):
    proc = subprocess.run([sys.executable, "-m", "workbench.cli", *args], capture_output=True, text=True)
    return proc.returncode, proc.stdout, proc.stderr


def test_cli_import_writes_the_file(tmp_path, capsys):
    src = _heli_yaml(tmp_path / "heli.yaml")
    for suffix in (".npz", ".mat", ".yaml"):
        out = tmp_path / f"out{suffix}"
        assert main(["model", "import", str(src), "--out", str(out)]) == 0
        lines = capsys.readouterr().out.strip().splitlines()
        assert len(lines) == 1 and str(out) in lines[0]
        _assert_same(read_model(src), read_model(out))


def test_cli_import_of_a_bad_file_is_one_line_exit_2(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(SMALL.replace("B: [[0], [1]]", "B: [[0], [1], [2]]"))
    code, _, err = _run("model", "import", str(bad), "--out", str(tmp_path / "x.npz"))
    lines = [ln for ln in err.strip().splitlines() if ln]
    assert code == 2 and len(lines) == 1 and "Traceback" not in err, err
    assert f"{bad}:5: field B" in lines[0] and "3x1, expected 2x1" in lines[0]
    assert not (tmp_path / "x.npz").exists()


def test_cli_show_lists_every_state_row_of_a_generic_model(tmp_path, capsys):
    src = _heli_yaml(tmp_path / "heli.yaml")
    assert main(["model", "show", str(src)]) == 0
    out = capsys.readouterr().out
    row_labels = [line.split("│")[1].strip() for line in out.splitlines() if line.startswith("│")]
    # u w q theta v p r phi: the force/moment letters, the attitudes' kinematics as d(.)/dt
    assert row_labels == ["X", "Z", "M", "d(theta)/dt", "Y", "L", "N", "d(phi)/dt"], out
    assert main(["model", "show", str(src), "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    np.testing.assert_array_equal(doc["A"], A_HELI)
    np.testing.assert_array_equal([[row[x] for x in STATES] for row in doc["derivatives"].values()], A_HELI)
    assert doc["derivatives"]["M"]["q"] == -1.4
