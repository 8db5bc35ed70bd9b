"""Property tests over random stable and unstable systems (hypothesis, derandomized)."""
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from workbench.control.analysis import Response
from workbench.lti import LinearModel
from workbench.specs import get_spec_class, list_specs
from workbench.specs.bandwidth import attitude_bandwidth
from workbench.specs.disturbance import disturbance_rejection
from workbench.specs.loes import first_order_loes
from workbench.specs.model_following import model_following_cost
from workbench.specs.nichols import nichols_margin
from workbench.specs.olop import rate_limit_onset
from workbench.specs.rms import rms
from workbench.specs.stability import stability_margins
from workbench.specs.base import OneDimensionalSpec, level_of

SETTINGS = settings(max_examples=25, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])


@st.composite
def systems(draw, max_states=8):
    """Random SISO state space: real and complex poles (some lightly damped, some unstable),
    random B, C and feedthrough."""
    n_pairs = draw(st.integers(0, max_states // 2))
    n_real = draw(st.integers(0 if n_pairs else 1, max_states - 2 * n_pairs))
    seed = draw(st.integers(0, 2 ** 31 - 1))
    rng = np.random.default_rng(seed)
    blocks = []
    for _ in range(n_pairs):
        wn = 10 ** rng.uniform(-1.5, 2)
        zeta = rng.choice([rng.uniform(-0.3, -0.001), rng.uniform(0.001, 0.05), rng.uniform(0.05, 1.0)])
        blocks.append(np.array([[0.0, 1.0], [-wn ** 2, -2 * zeta * wn]]))
    for _ in range(n_real):
        blocks.append(np.array([[rng.choice([-1, 1]) * 10 ** rng.uniform(-2, 2)]]))
    import scipy.linalg as sla
    A = sla.block_diag(*blocks)
    T = rng.normal(size=A.shape) + 3 * np.eye(A.shape[0])   # mix the blocks
    A = T @ A @ np.linalg.inv(T)
    n = A.shape[0]
    B = rng.normal(size=(n, 1))
    C = rng.normal(size=(1, n))
    D = np.array([[draw(st.sampled_from([0.0, 0.0, 0.5, 2.0]))]])
    return LinearModel(A, B, C, D)


class ModelAnalysis:
    """Every path is derived from one random loop L (S = 1/(1+L), T = L/(1+L)); the gain is a
    scalar multiplying L, so each path has an exact derivative."""

    gain_names = ("k",)

    def __init__(self, model, k=1.0):
        self.model, self.gains = model, np.array([k])

    def with_gains(self, g):
        return ModelAnalysis(self.model, float(g[0]))

    def axes(self):
        return ("roll",)

    def response(self, kind, axis, w, gradient=False):
        w = np.atleast_1d(np.asarray(w, dtype=float))
        L0 = self.model.freqresp(w)[:, 0, 0]
        k = self.gains[0]
        L = k * L0
        S = 1.0 / (1.0 + L)
        if kind in ("broken", "broken_nostruct"):
            v, dv = L, L0
        elif kind == "disturbance":
            v, dv = S, -L0 * S ** 2
        elif kind in ("command", "turbulence_strain", "turbulence_actuator", "actuator_command"):
            v, dv = L * S, L0 * S ** 2
        elif kind == "command_model":
            v, dv = 1.0 / (1j * w + 1.0) * np.exp(-0.1j * w), np.zeros_like(L0)
        else:
            raise KeyError(kind)
        return Response(w, v, dv[:, None] if gradient else None, kind)

    def closed_loop_matrix(self, gradient=False):
        m = self.model
        k = self.gains[0]
        # u = -y: A_cl = A - k B (1 + k D)^-1 C
        den = 1.0 + k * m.D[0, 0]
        A = m.A - k * m.B @ m.C / den
        dA = -(m.B @ m.C) / den ** 2
        return A, (dA[None] if gradient else None)


@settings(max_examples=12, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(systems(max_states=6))
def test_cores_never_raise_unexpected_exceptions(model):
    from workbench.errors import WorkbenchError
    for fn in (lambda: stability_margins(model, (0.01, 100.0)),
               lambda: nichols_margin(model, 6.0, 45.0, (0.01, 100.0), level23=(3.0, 22.5)),
               lambda: nichols_margin(model, 6.0, 45.0, (0.01, 100.0), shape="diamond"),
               lambda: attitude_bandwidth(model, (0.01, 100.0)),
               lambda: disturbance_rejection(model, (0.01, 100.0)),
               lambda: rms(model, (1.0, 100.0)),
               lambda: model_following_cost(model, lambda w: 1 / (1j * w + 1), (0.1, 10.0)),
               lambda: first_order_loes(model, (0.1, 10.0)),
               lambda: rate_limit_onset(model, 1.0, 1.0)):
        try:
            out = fn()
        except WorkbenchError:
            continue      # a located user-facing error is allowed (e.g. zero response)
        assert isinstance(out, dict)


@SETTINGS
@given(systems())
def test_every_spec_evaluates_on_random_systems(model):
    a = ModelAnalysis(model)
    for name in list_specs():
        cls = get_spec_class(name)
        spec = cls("roll") if name != "RmsAcG1" else cls("roll", path="turbulence_actuator")
        res = spec.evaluate(a, gradient=True)
        assert res.level in (1, 2, 3)
        assert not math.isnan(res.normalized)
        assert res.gradient.shape == (1,)


@SETTINGS
@given(systems())
def test_eiglcg1_level3_exactly_when_an_eigenvalue_is_in_the_rhp(model):
    a = ModelAnalysis(model)
    A, _ = a.closed_loop_matrix()
    unstable = bool(np.max(np.linalg.eigvals(A).real) > 0)
    res = get_spec_class("EigLcG1")("all").evaluate(a)
    assert (res.level == 3) == unstable
    assert res.raw == pytest.approx(np.max(np.linalg.eigvals(A).real), abs=1e-9 * max(1, abs(res.raw)))


@settings(max_examples=40, deadline=None, derandomize=True)
@given(st.lists(systems(max_states=4), min_size=2, max_size=2))
def test_eiglcg1_normalized_monotone_in_raw_across_systems(models):
    spec = get_spec_class("EigLcG1")("all")
    res = [spec.evaluate(ModelAnalysis(m)) for m in models]
    (r1, r2) = res
    if r1.raw < r2.raw:
        assert r1.normalized < r2.normalized
    elif r1.raw > r2.raw:
        assert r1.normalized > r2.normalized


ONE_D = [n for n in list_specs() if issubclass(get_spec_class(n), OneDimensionalSpec)]


@pytest.mark.parametrize("name", ONE_D)
@settings(max_examples=30, deadline=None, derandomize=True)
@given(x=st.floats(-1e3, 1e3), dx=st.floats(1e-6, 1e3))
def test_normalized_monotone_in_raw_and_levels_consistent(name, x, dx):
    spec = get_spec_class(name)("roll")
    p = spec.params
    n = lambda v: (v - p["level12"]) / (p["level23"] - p["level12"])
    from workbench.specs import normalize_1d
    a, b = normalize_1d(x, p["level12"], p["level23"]), normalize_1d(x + dx, p["level12"], p["level23"])
    lvl = spec.level_from_raw(x)
    if spec.bigger_is_better:
        assert b <= a
        assert (lvl == 1) == (x >= p["level12"]) and (lvl == 3) == (x < p["level23"])
    else:
        assert b >= a
        assert (lvl == 1) == (x <= p["level12"]) and (lvl == 3) == (x > p["level23"])
    # away from rounding at the boundaries the normalized value gives the same level
    if abs(a) > 1e-9 and abs(a - 1) > 1e-9:
        assert level_of(a) == lvl
    assert a == pytest.approx(n(x))


@SETTINGS
@given(systems(max_states=6), st.floats(0.2, 5.0))
def test_dstbwg1_normalized_tracks_raw_through_the_spec(model, k):
    """Through the full spec path: a larger DRB never gives a larger normalized value."""
    spec = get_spec_class("DstBwG1")("roll")
    r1 = spec.evaluate(ModelAnalysis(model, 1.0))
    r2 = spec.evaluate(ModelAnalysis(model, k))
    if r1.raw != r2.raw:
        assert (r1.raw < r2.raw) == (r1.normalized > r2.normalized)


def test_bad_inputs_are_located_errors():
    from workbench.errors import SpecError
    m = LinearModel(np.eye(2) * -1, np.ones((2, 2)), np.ones((1, 2)))
    with pytest.raises(SpecError, match="SISO"):
        stability_margins(m)
    with pytest.raises(SpecError, match="0 < min < max"):
        rms(lambda w: np.ones_like(w), (10.0, 1.0))
    with pytest.raises(SpecError, match="increasing"):
        disturbance_rejection((np.array([2.0, 1.0]), np.array([1.0, 1.0])))
    with pytest.raises(SpecError, match="sizes differ"):
        disturbance_rejection((np.array([1.0, 2.0, 3.0]), np.array([1.0, 1.0])))
    with pytest.raises(SpecError, match="shape"):
        nichols_margin(lambda w: 0.5 * np.ones_like(w), 6, 45, (0.1, 10), shape="circle")
    with pytest.raises(SpecError, match="no derivative"):
        stability_margins(lambda w: 1 / (1j * w), (0.1, 10), gradient=True)
