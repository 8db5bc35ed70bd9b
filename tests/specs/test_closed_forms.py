"""The spec families' maths against closed-form results (margins, DRB, ADS-33E bandwidth, Nichols zone,
RMS, model following, LOES, eigenvalue derivatives, rate-limit onset)."""
import math

import control
import numpy as np
import pytest
import scipy.linalg as sla
from scipy import optimize

from workbench.lti import LinearModel
from workbench.specs.bandwidth import attitude_bandwidth
from workbench.specs.disturbance import disturbance_rejection
from workbench.specs.eigenvalues import eigenvalue_derivatives
from workbench.specs.loes import first_order_loes
from workbench.specs.model_following import model_following_cost
from workbench.specs.nichols import nichols_margin
from workbench.specs.olop import rate_limit_onset
from workbench.specs.rms import rms
from workbench.specs.stability import stability_margins


def tf_model(num, den):
    return LinearModel.from_control(control.tf(num, den), name="tf")


def crossover_k_over_s_ts1(K, T):
    """|K/(jw(jwT+1))| = 1  <=>  w^2 (1 + w^2 T^2) = K^2."""
    return math.sqrt((-1.0 + math.sqrt(1.0 + 4.0 * K ** 2 * T ** 2)) / (2.0 * T ** 2))


@pytest.mark.parametrize("K,T", [(2.0, 0.1), (5.0, 0.5), (0.8, 2.0)])
def test_margins_of_integrator_with_lag(K, T):
    out = stability_margins(tf_model([K], [T, 1.0, 0.0]), w_range=(1e-3, 1e3))
    wc = crossover_k_over_s_ts1(K, T)
    assert out["crossover_frequencies"] == pytest.approx([wc], rel=1e-10)
    assert out["phase_margins_deg"] == pytest.approx([90.0 - math.degrees(math.atan(wc * T))], rel=1e-9)
    assert out["gain_margins_db"].size == 0 and out["gain_margin_db"] == math.inf
    # python-control agrees on this easy loop
    gm, pm, wg, wp = control.margin(control.tf([K], [T, 1.0, 0.0]))
    assert out["phase_margin_deg"] == pytest.approx(pm, rel=1e-6)


@pytest.mark.parametrize("K,T,tau", [(2.0, 0.1, 0.1), (1.5, 0.5, 0.05)])
def test_margins_with_pure_delay(K, T, tau):
    L = lambda w: K * np.exp(-1j * w * tau) / (1j * w * (1j * w * T + 1.0))
    out = stability_margins(L, w_range=(1e-2, 200.0))
    wc = crossover_k_over_s_ts1(K, T)
    assert out["crossover_frequencies"] == pytest.approx([wc], rel=1e-10)
    pm = 90.0 - math.degrees(math.atan(wc * T) + wc * tau)
    assert out["phase_margins_deg"] == pytest.approx([pm], rel=1e-9)
    # phase crossovers: pi/2 + atan(wT) + w tau = (2k+1) pi, k = 0, 1, ...
    expected = []
    for k in range(40):
        g = lambda w: math.pi / 2 + math.atan(w * T) + w * tau - (2 * k + 1) * math.pi
        if g(200.0) < 0:
            break
        expected.append(optimize.brentq(g, 1e-6, 200.0, xtol=1e-14))
    assert len(expected) >= 2
    assert out["gain_margin_frequencies"] == pytest.approx(expected, rel=1e-9)
    gms = [-20 * math.log10(K / (w * math.hypot(1.0, w * T))) for w in expected]
    assert out["gain_margins_db"] == pytest.approx(gms, rel=1e-9)
    assert out["gain_margin_db"] == pytest.approx(gms[0], rel=1e-9)


def test_sampled_response_margins_close_to_exact():
    K, T = 2.0, 0.1
    w = np.geomspace(0.01, 100, 2000)
    L = K / (1j * w * (1j * w * T + 1))
    out = stability_margins((w, L), w_range=(0.01, 100))
    assert out["crossover_frequencies"] == pytest.approx([crossover_k_over_s_ts1(K, T)], rel=1e-4)


def test_drb_of_first_order_loop():
    K = 2.0
    S = tf_model([1.0, 0.0], [1.0, K])            # L = K/s, S = s/(s+K)
    out = disturbance_rejection(S, w_range=(0.01, 100.0))
    assert out["drb"] == pytest.approx(K, rel=1e-10)
    # |S| rises monotonically: the peak is at the top of the range
    assert out["drp_db"] == pytest.approx(20 * math.log10(100.0 / math.hypot(100.0, K)), abs=1e-9)
    # second-order loop K/(s(Ts+1)): |S|^2 = w^2(1+w^2T^2)/((K - w^2 T)^2 + w^2) = 1/2, and the peak
    K, T = 4.0, 0.25
    S2 = tf_model([T, 1.0, 0.0], [T, 1.0, K])
    out = disturbance_rejection(S2, w_range=(0.01, 100.0))
    s2 = lambda w: (w ** 2 * (1 + w ** 2 * T ** 2)) / ((K - w ** 2 * T) ** 2 + w ** 2)
    drb = optimize.brentq(lambda w: s2(w) - 0.5, 0.01, 100)
    assert out["drb"] == pytest.approx(drb, rel=1e-10)
    res = optimize.minimize_scalar(lambda w: -s2(w), bounds=(0.5, 20), method="bounded",
                                   options={"xatol": 1e-12})
    assert out["drp_db"] == pytest.approx(10 * math.log10(-res.fun), abs=1e-8)


@pytest.mark.parametrize("tau", [0.05, 0.1, 0.2])
def test_bandwidth_of_integrator_with_delay(tau):
    H = lambda w: np.exp(-1j * w * tau) / (1j * w)
    out = attitude_bandwidth(H, w_range=(0.01, 200.0))
    assert out["bandwidth_phase"] == pytest.approx(math.pi / (4 * tau), rel=1e-10)
    assert out["w180"] == pytest.approx(math.pi / (2 * tau), rel=1e-10)
    assert out["phase_delay"] == pytest.approx(tau / 2, rel=1e-9)
    # |H| = 1/w: 6 dB above |H(w180)| is at w180/2 = w135
    assert out["bandwidth_gain"] == pytest.approx(math.pi / (4 * tau), rel=1e-9)


@pytest.mark.parametrize("T,tau", [(0.1, 0.05), (0.3, 0.1)])
def test_bandwidth_of_delayed_first_order_rate(T, tau):
    """e^(-tau s)/(s(Ts+1)): phase = -pi/2 - atan(wT) - w tau."""
    H = lambda w: np.exp(-1j * w * tau) / (1j * w * (1j * w * T + 1))
    out = attitude_bandwidth(H, w_range=(0.01, 500.0))
    w135 = optimize.brentq(lambda w: math.atan(w * T) + w * tau - math.pi / 4, 1e-6, 1e3, xtol=1e-15)
    w180 = optimize.brentq(lambda w: math.atan(w * T) + w * tau - math.pi / 2, 1e-6, 1e3, xtol=1e-15)
    mag = lambda w: 1.0 / (w * math.hypot(1.0, w * T))
    wbg = optimize.brentq(lambda w: mag(w) - 2 * mag(w180), 1e-6, w180, xtol=1e-15)
    tau_p = (math.atan(2 * w180 * T) + 2 * w180 * tau - math.pi / 2) / (2 * w180)
    assert out["bandwidth_phase"] == pytest.approx(w135, rel=1e-9)
    assert out["w180"] == pytest.approx(w180, rel=1e-9)
    assert out["bandwidth_gain"] == pytest.approx(wbg, rel=1e-9)
    assert out["bandwidth"] == pytest.approx(min(w135, wbg), rel=1e-9)
    assert out["phase_delay"] == pytest.approx(tau_p, rel=1e-8)


def nichols_line(phase0, gain0, dphase, dgain):
    """A loop whose Nichols curve is the straight line (phase0 + t dphase, gain0 + t dgain), t = ln w."""
    def L(w):
        t = np.log(w)
        ph = np.radians(phase0 + t * dphase)
        return 10 ** ((gain0 + t * dgain) / 20) * np.exp(1j * ph)
    return L


@pytest.mark.parametrize("shape", ["ellipse", "diamond"])
def test_nichols_zone_penetration_on_constructed_curves(shape):
    rng = (math.exp(-3), math.exp(3))
    # horizontal line at +3 dB through -180 deg: gauge 3/6 for either shape
    out = nichols_margin(nichols_line(-180.0, 3.0, 30.0, 0.0), 6.0, 45.0, rng, shape=shape)
    assert out["gauge"] == pytest.approx(0.5, rel=1e-9) and out["penetrated"]
    assert out["frequency"] == pytest.approx(1.0, rel=1e-6)
    # vertical line at -160 deg: gauge 20/45
    out = nichols_margin(nichols_line(-160.0, 0.0, 0.0, 4.0), 6.0, 45.0, rng, shape=shape)
    assert out["gauge"] == pytest.approx(20 / 45, rel=1e-9)
    # a line clear of the zone
    out = nichols_margin(nichols_line(-180.0, 8.0, 30.0, 0.0), 6.0, 45.0, rng, shape=shape)
    assert out["gauge"] == pytest.approx(8 / 6, rel=1e-9) and not out["penetrated"]
    # Level 2/3 zone (3 dB, 22.5 deg): the +3 dB line touches it -> normalized exactly 1
    out = nichols_margin(nichols_line(-180.0, 3.0, 30.0, 0.0), 6.0, 45.0, rng, shape=shape,
                              level23=(3.0, 22.5))
    assert out["normalized"] == pytest.approx(1.0, rel=1e-8)


def test_nichols_oblique_line_ellipse_and_diamond():
    """Oblique line: the ellipse gauge is the distance to the line in axes scaled by (PM, GM);
    the diamond gauge is the L1 minimum, reached at a vertex of the line's intersection."""
    p0, g0, dp, dg = -150.0, 5.0, 20.0, -3.0
    gm, pm = 6.0, 45.0
    x0, y0, a, b = (p0 + 180) / pm, g0 / gm, dp / pm, dg / gm
    dist = abs(x0 * b - y0 * a) / math.hypot(a, b)
    rng = (math.exp(-6), math.exp(6))
    out = nichols_margin(nichols_line(p0, g0, dp, dg), gm, pm, rng)
    assert out["gauge"] == pytest.approx(dist, rel=1e-8)
    t = np.linspace(-6, 6, 2_000_001)
    l1 = np.min(np.abs(x0 + a * t) + np.abs(y0 + b * t))
    out = nichols_margin(nichols_line(p0, g0, dp, dg), gm, pm, rng, shape="diamond")
    assert out["gauge"] == pytest.approx(l1, rel=1e-6)


def random_stable(seed, n=6, light=True):
    rng = np.random.default_rng(seed)
    blocks = []
    for k in range(n // 2):
        wn = rng.uniform(1.0, 40.0)
        zeta = rng.uniform(0.02, 0.1) if light else rng.uniform(0.3, 0.9)
        blocks.append(np.array([[0.0, 1.0], [-wn ** 2, -2 * zeta * wn]]))
    A = sla.block_diag(*blocks)
    B = rng.normal(size=(n, 1))
    C = rng.normal(size=(1, n))
    return LinearModel(A, B, C, np.zeros((1, 1)))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_rms_equals_lyapunov(seed):
    m = random_stable(seed)
    P = sla.solve_continuous_lyapunov(m.A, -m.B @ m.B.T)
    exact = math.sqrt(float((m.C @ P @ m.C.T)[0, 0]))
    out = rms(m, w_range=(1e-4, 1e5))
    assert out["rms"] == pytest.approx(exact, rel=0.01)
    # band-limited: the integral over two halves adds up
    a = rms(m, w_range=(1e-4, 10.0))["variance"] + rms(m, w_range=(10.0, 1e5))["variance"]
    assert a == pytest.approx(out["variance"], rel=0.01)


def test_rms_equals_seeded_time_simulation():
    """Exact discretisation of the white-noise-driven system (Van Loan), long seeded run."""
    m = random_stable(7, n=4)
    n, dt, steps = m.n_states, 0.01, 400_000
    M = np.block([[-m.A, m.B @ m.B.T], [np.zeros((n, n)), m.A.T]]) * dt
    E = sla.expm(M)
    Ad = E[n:, n:].T
    Qd = Ad @ E[:n, n:]
    Lq = np.linalg.cholesky((Qd + Qd.T) / 2)
    rng = np.random.default_rng(1234)
    noise = rng.standard_normal((steps, n)) @ Lq.T
    x = np.zeros(n)
    y = np.empty(steps)
    for k in range(steps):
        x = Ad @ x + noise[k]
        y[k] = m.C[0] @ x
    sim = math.sqrt(np.mean(y[steps // 10:] ** 2))
    out = rms(m, w_range=(1e-4, 1e5))
    assert out["rms"] == pytest.approx(sim, rel=0.05)


def test_rms_with_shaped_input_psd():
    """First-order shaping: Phi(w) = 1/(1 + w^2) through H = 1 is the variance of 1/(s+1): 1/2."""
    out = rms(lambda w: np.ones_like(w), w_range=(1e-5, 1e6), input_psd=lambda w: 1 / (1 + w ** 2))
    assert out["variance"] == pytest.approx(0.5, rel=1e-3)


def test_model_following_cost_closed_form():
    """H = 2 H_cmd e^{-0.1 s}: dG = 6.0206 dB everywhere, dphase = -5.7296 w deg."""
    Hc = lambda w: 1.0 / (1j * w + 1.0)
    H = lambda w: 2.0 * np.exp(-0.1j * w) / (1j * w + 1.0)
    out = model_following_cost(H, Hc, (0.1, 10.0), n_points=20)
    w = np.geomspace(0.1, 10.0, 20)
    J = 20 / 20 * np.sum((20 * math.log10(2.0)) ** 2 + 0.01745 * np.degrees(0.1 * w) ** 2)
    assert out["cost"] == pytest.approx(J, rel=1e-12)
    assert model_following_cost(Hc, Hc, (0.1, 10.0))["cost"] == pytest.approx(0.0, abs=1e-20)


def test_first_order_loes_recovers_exact_model():
    K, T, tau = 3.0, 0.8, 0.12
    H = lambda w: K * np.exp(-1j * w * tau) / (1j * w * T + 1)
    out = first_order_loes(H, (0.1, 10.0))
    assert out["gain"] == pytest.approx(K, rel=1e-8)
    assert out["time_constant"] == pytest.approx(T, rel=1e-8)
    assert out["delay"] == pytest.approx(tau, rel=1e-7, abs=1e-9)
    assert out["cost"] == pytest.approx(0.0, abs=1e-12)


def test_eigenvalue_derivatives_match_finite_differences():
    rng = np.random.default_rng(3)
    A, dA = rng.normal(size=(5, 5)), rng.normal(size=(2, 5, 5))
    lam, dlam = eigenvalue_derivatives(A, dA)
    h = 1e-7
    for k in range(2):
        lp = np.linalg.eigvals(A + h * dA[k])
        lm = np.linalg.eigvals(A - h * dA[k])
        for i, l in enumerate(lam):
            fd = (lp[np.argmin(abs(lp - l))] - lm[np.argmin(abs(lm - l))]) / (2 * h)
            assert dlam[i, k] == pytest.approx(fd, rel=1e-5, abs=1e-7)


def test_rate_limit_onset_closed_form():
    """F = 1/(s+1): w A / sqrt(1+w^2) = R  <=>  w = R / sqrt(A^2 - R^2)."""
    F = tf_model([1.0], [1.0, 1.0])
    out = rate_limit_onset(F, rate_limit=2.0, amplitude=5.0, w_range=(0.01, 100))
    assert out["onset_frequency"] == pytest.approx(2.0 / math.sqrt(25.0 - 4.0), rel=1e-10)
