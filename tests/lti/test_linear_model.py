"""LinearModel: names, reductions, interconnection and storage, checked against python-control."""
import control
import numpy as np
import pytest

from workbench.errors import ModelError, SignalError
from workbench.lti import LinearModel, load_model

W = np.logspace(-2, 2, 200)


def _random_model(n, m, p, seed, name="rand"):
    rng = np.random.default_rng(seed)
    A = rng.standard_normal((n, n)) - (np.sqrt(n) + 1) * np.eye(n)
    return LinearModel(A, rng.standard_normal((n, m)), rng.standard_normal((p, n)),
                       rng.standard_normal((p, m)), states=[f"{name}x{i}" for i in range(n)],
                       inputs=[f"{name}u{i}" for i in range(m)], outputs=[f"{name}y{i}" for i in range(p)],
                       name=name)


def test_python_control_round_trip_keeps_every_name():
    m = load_model("hover_latdir_multibody")
    sys = m.to_control()
    assert list(sys.state_labels) == list(m.states)
    assert list(sys.input_labels) == list(m.inputs)
    assert list(sys.output_labels) == list(m.outputs)
    back = LinearModel.from_control(sys)
    assert back.states == m.states and back.inputs == m.inputs and back.outputs == m.outputs
    np.testing.assert_array_equal(back.A, m.A)
    np.testing.assert_array_equal(back.D, m.D)


def test_dotted_aircraft_names_survive_python_control():
    """Aircraft models name signals ``body.signal``; python-control forbids '.', so
    ``to_control`` writes '/' and ``from_control`` restores it; the response is unchanged."""
    base = _random_model(3, 2, 2, seed=7)
    m = base.rename(states={s: f"rotor_right.{s}" for s in base.states},
                    inputs={base.inputs[0]: "nacelle_left.tau"},
                    outputs={base.outputs[1]: "wing_right.strain"})
    sys = m.to_control()
    assert "rotor_right/randx0" in sys.state_labels and "nacelle_left/tau" in sys.input_labels
    back = LinearModel.from_control(sys, dot_replacement="/")
    assert back.states == m.states and back.inputs == m.inputs and back.outputs == m.outputs
    w = np.logspace(-1, 1, 7)
    ref = control.frequency_response(sys, w).complex       # (nout, nin, nw)
    np.testing.assert_allclose(np.moveaxis(ref, -1, 0), m.freqresp(w), rtol=1e-10)
    with pytest.raises(SignalError, match="ambiguous"):
        m.rename(states={"rotor_right.randx1": "rotor_right/randx0"}).to_control()
    with pytest.raises(SignalError, match="contains"):
        m.to_control(dot_replacement=".")


def test_select_matches_python_control_subsystem():
    m = load_model("hover_latdir_multibody")
    sub = m.select(inputs=["dped"], outputs=["r", "phi"])
    ref = control.frequency_response(m.to_control()[[m.outputs.index("r"), m.outputs.index("phi")],
                                                    m.inputs.index("dped")], W)
    np.testing.assert_allclose(sub.freqresp(W)[:, :, 0], np.moveaxis(np.asarray(ref.complex).reshape(2, -1), -1, 0), rtol=1e-10)


def test_series_feedback_append_agree_with_python_control():
    g = _random_model(5, 2, 2, 1, "g")
    k = _random_model(3, 2, 2, 2, "k").rename(inputs={"ku0": "gy0", "ku1": "gy1"},
                                              outputs={"ky0": "gu0", "ky1": "gu1"})
    cl = g.feedback(k, sign=-1)
    ref = control.feedback(g.to_control(), k.to_control(), sign=-1)
    np.testing.assert_allclose(cl.freqresp(W), np.moveaxis(control.frequency_response(ref, W).complex, -1, 0),
                               rtol=1e-9, atol=1e-12)
    ser = g.series(k)
    ref = control.series(g.to_control(), k.to_control())
    np.testing.assert_allclose(ser.freqresp(W), np.moveaxis(control.frequency_response(ref, W).complex, -1, 0),
                               rtol=1e-9, atol=1e-12)
    both = g.append(_random_model(2, 1, 1, 3, "h"))
    assert both.n_states == 7 and both.inputs == ("gu0", "gu1", "hu0")


def test_append_many_is_the_block_diagonal_and_python_control_append():
    """``a.append(b, c)`` is scipy's block diagonal of A, B, C, D exactly (it only places
    blocks), names concatenate in order, it equals python-control's ``append``, and a shared
    name raises."""
    from scipy.linalg import block_diag

    from workbench.errors import ModelError

    models = [_random_model(3, 2, 1, 4, "a"), _random_model(1, 1, 2, 5, "b"), _random_model(2, 2, 2, 6, "c")]
    both = models[0].append(*models[1:])
    for key in "ABCD":
        np.testing.assert_array_equal(getattr(both, key), block_diag(*(getattr(m, key) for m in models)))
    assert both.states == sum((m.states for m in models), ()) and both.name == "a+b+c"
    ref = control.append(*(m.to_control() for m in models))
    np.testing.assert_allclose(both.freqresp(W), np.moveaxis(control.frequency_response(ref, W).complex, -1, 0),
                               rtol=1e-12, atol=1e-14)
    with pytest.raises(ModelError):
        models[0].append(models[1], models[0])


def test_add_outputs_rows_and_shapes():
    """Added outputs are ``C x + D u`` rows (frequency response of the new row equals C (jwI-A)^-1 B
    + D); no names adds nothing (a model file's ``outputs: {}``, found by the slow fuzz test);
    rows of the wrong size are a located ModelError, not a numpy error."""
    from workbench.errors import ModelError

    g = _random_model(3, 2, 1, 7, "g")
    c, d = np.array([1.0, -2.0, 0.5]), np.array([0.3, 0.0])
    out = g.add_outputs(["z"], c, d)
    direct = np.array([c @ np.linalg.solve(1j * w * np.eye(3) - g.A, g.B) + d for w in W])
    np.testing.assert_allclose(out.freqresp(W)[:, -1, :], direct, rtol=1e-12, atol=1e-14)
    same = g.add_outputs([], np.zeros((0, 3)))
    assert same.outputs == g.outputs and same.C.shape == g.C.shape
    assert g.add_outputs([], []).outputs == g.outputs
    with pytest.raises(ModelError, match="expected"):
        g.add_outputs(["z"], [1.0, 2.0])


def test_connect_closes_named_loop():
    # plant 1/(s+1) with unit negative feedback: closed loop 1/(s+2)
    plant = LinearModel([[-1.0]], [[1.0]], [[1.0]], states=["x"], inputs=["u"], outputs=["y"])
    cl = plant.connect([("y", "u", -1.0)])
    assert cl.A[0, 0] == pytest.approx(-2.0)


def test_truncate_and_state_derivative_outputs():
    m = load_model("hover_latdir_multibody")
    t = m.truncate(["v", "p", "r", "phi"])
    np.testing.assert_array_equal(t.A, m.A[:4, :4])
    d = m.state_derivative_outputs(["phi"])
    k = d.output_index("phi_dot")[0]
    np.testing.assert_array_equal(d.C[k], m.A[m.state_index("phi")[0]])


def test_modes_table_frequency_and_damping():
    # oscillator wn = 3 rad/s, zeta = 0.2
    m = LinearModel([[0, 1], [-9, -1.2]], [[0], [1]], [[1, 0]], states=["x", "xd"])
    row = m.modes().iloc[0]
    assert row.frequency == pytest.approx(3.0)
    assert row.damping == pytest.approx(0.2)


def test_save_load_and_mat(tmp_path):
    import scipy.io

    m = load_model("heave_multibody")
    path = m.save(tmp_path / "heave.npz")
    back = LinearModel.load(path)
    assert back.states == m.states and back.outputs == m.outputs and back.name == m.name
    assert back.metadata["source"] == m.metadata["source"]
    assert back.units["a_z_wingtip"] == "ft/s^2"
    np.testing.assert_array_equal(back.C, m.C)
    m.to_mat(tmp_path / "heave.mat")
    mat = scipy.io.loadmat(tmp_path / "heave.mat")
    np.testing.assert_array_equal(mat["A"], m.A)
    assert [str(s[0]) if hasattr(s, "__len__") else str(s) for s in mat["StateName"].ravel()] == list(m.states)


def test_immutable():
    m = load_model("heave_multibody")
    with pytest.raises(ValueError):
        m.A[0, 0] = 1.0
    with pytest.raises(AttributeError):
        m.name = "x"


def test_bad_sizes_and_names():
    with pytest.raises(ModelError, match="B must have 2 rows"):
        LinearModel(np.eye(2), np.ones((3, 1)), np.ones((1, 2)))
    with pytest.raises(ModelError, match="duplicate state"):
        LinearModel(np.eye(2), np.ones((2, 1)), np.ones((1, 2)), states=["a", "a"])
    m = load_model("hover_latdir_multibody")
    with pytest.raises(SignalError, match="hover_latdir_multibody'?: no state named 'zeta'"):
        m.quasi_static(["zeta"])
    with pytest.raises(SignalError, match="no input named"):
        m.select(inputs=["dcol"])


def test_connect_accepts_a_well_posed_loop_with_disparate_units_and_rejects_a_singular_one():
    # feedthrough y = 1e-6 u closed with gain 1e6 * 0.5: I - K D = 0.5, solvable, although the
    # unscaled K and D differ by 12 orders of magnitude
    m = LinearModel([[-1.0]], [[1.0, 0.0]], [[1.0], [0.0]], [[0.0, 0.0], [0.0, 1e-6]],
                    states=["x"], inputs=["u", "tau"], outputs=["y", "angle"])
    cl = m.connect([("angle", "tau", 0.5e6)])
    assert cl.D[1, 1] == pytest.approx(1e-6 / 0.5)
    # y = u fed back with +1: I - K D = 0, no solution
    static = LinearModel(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), [[1.0]],
                         inputs=["u"], outputs=["y"])
    with pytest.raises(ModelError, match="singular algebraic loop"):
        static.connect([("y", "u", 1.0)])
