"""A small, independent implementation of the Analysis contract for the spec tests.

Static output feedback with integrators around a LinearModel plant: each axis drives one plant
input with ``u = -sum_k g_k z_k`` where ``z_k`` is a plant output (proportional term) or the
integral of one (integral term). Every path is then a state-space system whose matrices are
affine in the gains, so its exact derivative is
``dG/dg = dC X + C R dA X + C R dB + dD`` with ``R = (sI - A)^-1`` and ``X = R B``.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from workbench.control.analysis import Response
from workbench.errors import ArchitectureError


@dataclass
class Axis:
    actuator: str                       # plant input
    primary: str                        # controlled response (plant output)
    terms: list                         # [(signal, gain name, "P" or "I"), ...]
    command_model: tuple = (1.0, 1.0, 0.1)   # (natural frequency, damping, delay) of an ACAH model


class ToyDesign:
    """Plant + per-axis PI/rate feedback; ``gust_input`` carries turbulence with a first-order
    CETI-like shaping filter of break frequency ``gust_break``."""

    def __init__(self, plant, axes: dict, gain_names, gust_input=None, gust_break=1.0,
                 strain_outputs=(), struct_gains=()):
        self.plant, self.axes_def = plant, axes
        self.gain_names = tuple(gain_names)
        self.gust_input = gust_input or plant.inputs[0]
        self.gust_break = gust_break
        self.strain_outputs = tuple(strain_outputs)
        self.struct_gains = set(struct_gains)
        n, m = plant.n_states, plant.n_inputs
        integ = [(a, t) for a, ax in axes.items() for t in ax.terms if t[2] == "I"]
        self.ni = len(integ)
        N = n + self.ni
        self.A0 = np.zeros((N, N))
        self.A0[:n, :n] = plant.A
        self.B = np.vstack([plant.B, np.zeros((self.ni, m))])
        # z: one row per term; integral terms read their integrator state
        rows, self.terms = [], []
        i_int = 0
        self.Bdist = {}
        for a, ax in axes.items():
            for t in ax.terms:
                sig, gname, kind = t
                iy = plant.output_index([sig])[0]
                if abs(plant.D[iy]).max() > 0:
                    raise ArchitectureError(f"feedback signal {sig} has feedthrough", "toy")
                row = np.zeros(N)
                if kind == "P":
                    row[:n] = plant.C[iy]
                else:
                    self.A0[n + i_int, :n] = plant.C[iy]
                    row[n + i_int] = 1.0
                    i_int += 1
                rows.append(row)
                self.terms.append((a, sig, gname, kind, n + i_int - 1 if kind == "I" else None))
        self.Cz = np.array(rows)
        self.N = N

    # ---------------------------------------------------------------- affine pieces
    def K(self, gains, only=None, drop_axis=None, drop_struct=False):
        """Gain matrix (m x n_terms) and its derivatives (n_gains, m, n_terms)."""
        m = self.plant.n_inputs
        K = np.zeros((m, len(self.terms)))
        dK = np.zeros((len(self.gain_names), m, len(self.terms)))
        for j, (a, sig, gname, kind, _) in enumerate(self.terms):
            if drop_axis is not None and a == drop_axis:
                continue
            if drop_struct and gname in self.struct_gains:
                continue
            iu = self.plant.input_index([self.axes_def[a].actuator])[0]
            k = self.gain_names.index(gname)
            K[iu, j] = gains[k]
            dK[k, iu, j] = 1.0
        return K, dK

    def disturbance_columns(self, axis):
        """z and integrator-state sensitivity to a sensor disturbance on the axis' primary signal."""
        dz = np.zeros(len(self.terms))
        bx = np.zeros(self.N)
        for j, (a, sig, gname, kind, ist) in enumerate(self.terms):
            if a == axis and sig == self.axes_def[axis].primary:
                if kind == "P":
                    dz[j] = 1.0
                else:
                    bx[ist] = 1.0
        return dz, bx

    def path(self, kind, axis, gains):
        """(A, B, C, D, dA, dB, dC, dD, extra(w) -> complex factor) of a path."""
        G = len(self.gain_names)
        n, N = self.plant.n_states, self.N
        if kind not in ("broken", "broken_nostruct", "command", "command_model", "disturbance",
                        "turbulence_strain", "turbulence_actuator", "actuator_command"):
            raise ArchitectureError(f"unknown path kind {kind!r}", "toy")
        if kind.startswith("turbulence_strain"):
            if axis not in self.strain_outputs:
                raise ArchitectureError(f"no strain output {axis!r}", "toy")
        elif axis not in self.axes_def:
            raise ArchitectureError(f"no axis {axis!r}", "toy")
        K, dK = self.K(gains, drop_struct=(kind == "broken_nostruct"))
        Acl = self.A0 - self.B @ K @ self.Cz
        dAcl = -np.einsum("ij,kjl,lm->kim", self.B, dK, self.Cz)
        one = lambda w: np.ones(len(w))
        zeros = lambda *s: np.zeros((G,) + s)
        if kind in ("broken", "broken_nostruct"):
            ax = self.axes_def[axis]
            iu = self.plant.input_index([ax.actuator])[0]
            Kb, dKb = K.copy(), dK.copy()
            Kb[iu], dKb[:, iu] = 0.0, 0.0
            A = self.A0 - self.B @ Kb @ self.Cz
            dA = -np.einsum("ij,kjl,lm->kim", self.B, dKb, self.Cz)
            C = (K[iu] @ self.Cz)[None, :]
            dC = np.einsum("kj,jl->kl", dK[:, iu], self.Cz)[:, None, :]
            return A, self.B[:, [iu]], C, np.zeros((1, 1)), dA, zeros(N, 1), dC, zeros(1, 1), one
        if kind == "command_model":
            wn, zeta, tau = self.axes_def[axis].command_model
            A = np.array([[0.0, 1.0], [-wn ** 2, -2 * zeta * wn]])
            return (A, np.array([[0.0], [wn ** 2]]), np.array([[1.0, 0.0]]), np.zeros((1, 1)),
                    zeros(2, 2), zeros(2, 1), zeros(1, 2), zeros(1, 1), lambda w: np.exp(-1j * w * tau))
        ax = self.axes_def.get(axis)
        if kind in ("disturbance", "command", "actuator_command"):
            dz, bx = self.disturbance_columns(axis)
            sign = 1.0 if kind == "disturbance" else -1.0   # a command is a disturbance of opposite sign
            Bd = sign * (bx - self.B @ K @ dz)[:, None]
            dBd = sign * (-np.einsum("ij,kjl,l->ki", self.B, dK, dz))[:, :, None]
            if kind == "actuator_command":
                iu = self.plant.input_index([ax.actuator])[0]
                C = -(K[iu] @ self.Cz)[None, :]
                dC = -np.einsum("kj,jl->kl", dK[:, iu], self.Cz)[:, None, :]
                D = np.array([[-sign * K[iu] @ dz]])
                dD = (-sign * dK[:, iu] @ dz)[:, None, None]
                return Acl, Bd, C, D, dAcl, dBd, dC, dD, one
            iy = self.plant.output_index([ax.primary])[0]
            C = np.concatenate([self.plant.C[iy], np.zeros(self.ni)])[None, :]
            D = np.array([[1.0 if kind == "disturbance" else 0.0]])
            return Acl, Bd, C, D, dAcl, dBd, zeros(1, N), zeros(1, 1), one
        # turbulence paths: gust through the plant input column, CETI-like first-order shaping
        ig = self.plant.input_index([self.gust_input])[0]
        Bg = self.B[:, [ig]]
        shaping = lambda w: 1.0 / (1j * w / self.gust_break + 1.0)
        if kind == "turbulence_strain":
            iy = self.plant.output_index([axis])[0]
            Dy = self.plant.D[iy]
            C = np.concatenate([self.plant.C[iy], np.zeros(self.ni)])[None, :] - (Dy @ K @ self.Cz)[None, :]
            dC = -np.einsum("j,kjl,lm->km", Dy, dK, self.Cz)[:, None, :]
            D = np.array([[Dy[ig]]])
            return Acl, Bg, C, D, dAcl, zeros(N, 1), dC, zeros(1, 1), shaping
        iu = self.plant.input_index([ax.actuator])[0]
        C = -(K[iu] @ self.Cz)[None, :]
        dC = -np.einsum("kj,jl->kl", dK[:, iu], self.Cz)[:, None, :]
        return Acl, Bg, C, np.zeros((1, 1)), dAcl, zeros(N, 1), dC, zeros(1, 1), shaping

    def closed_loop_matrix(self, gains):
        K, dK = self.K(gains)
        return self.A0 - self.B @ K @ self.Cz, -np.einsum("ij,kjl,lm->kim", self.B, dK, self.Cz)


def ss_response(A, B, C, D, dA, dB, dC, dD, w, gradient):
    """Frequency response of a SISO state space and its derivative for affine matrices."""
    n = A.shape[0]
    s = 1j * np.asarray(w, dtype=float)
    M = s[:, None, None] * np.eye(n)[None] - A[None]
    X = np.linalg.solve(M, np.broadcast_to(B, (len(s), n, 1)))[:, :, 0]         # (nw, n)
    value = X @ C[0] + D[0, 0]
    if not gradient:
        return value, None
    Y = np.linalg.solve(np.transpose(M, (0, 2, 1)), np.broadcast_to(C.T, (len(s), n, 1)))[:, :, 0]  # C R
    grad = (np.einsum("wi,ki->wk", X, dC[:, 0, :]) + np.einsum("wi,kij,wj->wk", Y, dA, X)
            + np.einsum("wi,ki->wk", Y, dB[:, :, 0]) + dD[:, 0, 0][None, :])
    return value, grad


@dataclass
class ToyAnalysis:
    """:class:`workbench.control.analysis.Analysis` for a :class:`ToyDesign` at one gain vector."""

    design: ToyDesign
    gains: np.ndarray
    calls: dict = field(default_factory=lambda: {"response": 0})

    @property
    def gain_names(self):
        return self.design.gain_names

    def with_gains(self, gains):
        return ToyAnalysis(self.design, np.asarray(gains, dtype=float), self.calls)

    def axes(self):
        return tuple(self.design.axes_def)

    def response(self, kind, axis, w, gradient=False):
        self.calls["response"] += 1
        w = np.atleast_1d(np.asarray(w, dtype=float))
        A, B, C, D, dA, dB, dC, dD, extra = self.design.path(kind, axis, self.gains)
        value, grad = ss_response(A, B, C, D, dA, dB, dC, dD, w, gradient)
        f = extra(w)
        return Response(w, value * f, None if grad is None else grad * f[:, None], f"{kind} {axis}")

    def closed_loop_matrix(self, gradient=False):
        A, dA = self.design.closed_loop_matrix(self.gains)
        return A, (dA if gradient else None)


def latdir_toy(flexible_modes: int = 0, seed: int = 0, first_mode: float = 5.0):
    """The LCTR2 hover lat/dir multi-body model (optionally with extra lightly damped modes on the
    strain output, for a 100+ state plant) with roll (phi PI + p + structural eta_dot) and yaw
    (r PI) loops. Gains and signs chosen for a stable closed loop with crossovers near 2 rad/s."""
    from workbench.lti import LinearModel
    from workbench.lti.published import load_model

    plant = load_model("hover_latdir_multibody")
    if flexible_modes:
        rng = np.random.default_rng(seed)
        n0 = plant.n_states
        blocks, Bs, Cs = [plant.A], [plant.B], []
        import scipy.linalg as sla
        for k in range(flexible_modes):
            wn = first_mode * 1.04 ** k
            zeta = rng.uniform(0.01, 0.03)
            blocks.append(np.array([[0.0, 1.0], [-wn ** 2, -2 * zeta * wn]]))
            Bs.append(rng.normal(scale=0.05 * wn, size=(2, plant.n_inputs)) * np.array([[0.0], [1.0]]))
        A = sla.block_diag(*blocks)
        B = np.vstack(Bs)
        C = np.hstack([plant.C, np.zeros((plant.n_outputs, 2 * flexible_modes))])
        strain_row = plant.output_index(["strain_root_beam"])[0]
        p_row = plant.output_index(["p"])[0]
        for k in range(flexible_modes):
            C[strain_row, n0 + 2 * k] = rng.normal(scale=0.01)
            C[p_row, n0 + 2 * k + 1] = rng.normal(scale=0.002)
        states = list(plant.states) + [f"q{k}{d}" for k in range(flexible_modes) for d in ("", "_dot")]
        plant = LinearModel(A, B, C, plant.D, states=states, inputs=plant.inputs, outputs=plant.outputs,
                            name=f"latdir+{flexible_modes}modes")
    axes = {
        "roll": Axis("dlat", "phi", [("phi", "K_phi", "P"), ("phi", "K_phi_i", "I"), ("p", "K_p", "P"),
                                     ("eta_dot", "K_str", "P")], command_model=(1.0, 1.0, 0.12)),
        "yaw": Axis("dped", "r", [("r", "K_r", "P"), ("r", "K_r_i", "I")], command_model=(1.0, 1.0, 0.1)),
    }
    names = ["K_phi", "K_phi_i", "K_p", "K_str", "K_r", "K_r_i"]
    design = ToyDesign(plant, axes, names, gust_input="dlat", strain_outputs=("strain_root_beam",),
                       struct_gains=("K_str",))
    return design


#: A stabilising gain vector for :func:`latdir_toy` (order of its gain names).
LATDIR_GAINS = np.array([-15.0, -1.0, -3.15, 0.3, 64.0, 6.9])


def siso_toy(K=2.0, Ki=0.8):
    """First-order plant 1/(s(0.2 s + 1)) (rate to attitude), PI on the attitude, axis 'roll'."""
    from workbench.lti import LinearModel

    A = np.array([[0.0, 1.0], [0.0, -5.0]])
    B = np.array([[0.0], [5.0]])
    C = np.array([[1.0, 0.0], [0.0, 1.0]])
    plant = LinearModel(A, B, C, np.zeros((2, 1)), states=["phi", "p"], inputs=["dlat"], outputs=["phi", "p"])
    design = ToyDesign(plant, {"roll": Axis("dlat", "phi", [("phi", "K", "P"), ("phi", "Ki", "I")])},
                       ["K", "Ki"], gust_input="dlat", strain_outputs=("p",))
    return ToyAnalysis(design, np.array([K, Ki]))


def central_difference(spec, analysis, step=1e-6):
    """Central finite differences of ``spec``'s normalized value over the free gains, with a
    step of ``step`` times each gain's magnitude (at least ``step``): the independent check of
    the specs' exact gradients."""
    g0 = np.asarray(analysis.gains, dtype=float)
    out = np.zeros(g0.size)
    for k in range(g0.size):
        h = step * max(1.0, abs(g0[k]))
        gp, gm = g0.copy(), g0.copy()
        gp[k] += h
        gm[k] -= h
        out[k] = (spec.evaluate(analysis.with_gains(gp)).normalized
                  - spec.evaluate(analysis.with_gains(gm)).normalized) / (2 * h)
    return out
