"""The closed loop as a function of the gains: the LFT over the wired system, and its evaluation.

The wiring (:mod:`workbench.control.wiring`) gives one *fixed* linear system ``Sigma`` whose only
open connections are the gains. Each use of a gain (a proportional, integral or derivative
path, a crossfeed, and one unit "break" entry per actuator) is one entry ``gamma_m`` of a
diagonal matrix ``Gamma`` closing ``v = Gamma z``::

    [y]   [S11 S12] [u]          T(Gamma) = S11 + S12 Gamma (I - S22 Gamma)^-1 S21
    [z] = [S21 S22] [v]

and ``gamma = gamma_0 + W g`` is affine in the free gains ``g`` (ties such as "integral = ratio x
proportional" are rows of ``W``). The derivative of any closed-loop transfer with respect to one
entry is the outer product ``dT/dgamma_m = P[:, m] Q[m, :]`` with ``P = S12 (I - Gamma S22)^-1``
and ``Q = (I - S22 Gamma)^-1 S21``, so exact gradients cost about as much as the values.

Speed by structure: ``Sigma(jw)`` is formed once per frequency grid from the plant's frequency
response (:meth:`LinearModel.freqresp`, factorised once) and the small controller system's,
``Sigma = Cf_oe + Cf_oy G Cf_ue`` (the controller part never feeds the plant back without a
gain, so no inverse is needed); gain-dependent paths are then batched ``m x m`` solves per
frequency, ``m`` being the number of gain uses (about 10-25). Because the gains only feed
forward inside the controller, the same loop closes at the plant inputs with ``n_u x n_u``
solves (:mod:`workbench.control.actuator_loop`, the form used whenever it applies), which also
gives the exact frequency derivative of every path and evaluates many paths' refinement points
in one batch (:meth:`DesignAnalysis.responses`).

The state-space closed loop uses the same LFT on the state-space ``Sigma`` (``A_cl = A + B2
Gamma (I - D22 Gamma)^-1 C2``), with the analytic derivative of ``A_cl``.

Loop breaking: the break entry ``beta_a`` of axis ``a`` sits between the actuator command
``u_cmd`` (the sum of feedforward and feedback) and the actuator. Setting it to zero and
injecting ``e`` at the actuator gives the broken-loop transfer ``L = -u_cmd/e`` with every other
loop closed (negative-feedback convention, closed loop ``1/(1+L)``).

:class:`GainLFT` holds ``Sigma`` partitioned, the gain map and the per-grid cache of
``Sigma(jw)``; :class:`DesignAnalysis` is one gain vector's evaluation of it (the
``workbench.control.analysis.Analysis`` the specs read).
"""
from __future__ import annotations

from collections import OrderedDict
from typing import TYPE_CHECKING, Mapping, Sequence

import numpy as np

from workbench.control.actuator_loop import ActuatorLoop, GainGraph, GridResponses, PointResponses, transfer_pattern
from workbench.control.analysis import Response
from workbench.control.gains import GainTable
from workbench.control.wiring import GainUse, Interconnection
from workbench.errors import ArchitectureError, WorkbenchError

if TYPE_CHECKING:  # the architecture builds the LFT; the type only annotates
    from workbench.control.architecture import Architecture

#: Condition number of I - D22 Gamma (the algebraic loop's matrix, module docstring) above which
#: the loop counts as singular: beyond ~1e12 the closed loop's matrices lose all but ~4 digits.
ALGEBRAIC_LOOP_MAX_CONDITION = 1e12

#: Grids of at least this many frequencies are the specs' scan and integration grids, the
#: same at every gain vector: kept in their own LRU so the many few-point calls of root
#: refinement (new frequencies at every gain vector) never evict them.
LARGE_GRID_POINTS = 64
#: Frequency grids whose ``Sigma(jw)`` a :class:`GainLFT` keeps: large grids, small grids.
LARGE_GRIDS_KEPT = 32
SMALL_GRIDS_KEPT = 256
#: Loop configurations a :class:`DesignAnalysis` keeps per grid kind (large, small) before it
#: starts afresh.
LARGE_CONFIGURATIONS_KEPT = 64
SMALL_CONFIGURATIONS_KEPT = 512


class GainLFT:
    """The closed loop of an interconnection as a function of its gain uses.

    Parameters
    ----------
    interconnection : Interconnection
        ``Sigma`` and its signal names (:func:`workbench.control.wiring.wire`).
    uses : sequence of GainUse
        The gain uses, in the order of ``interconnection.gain_inputs``.
    gains : GainTable
        Maps the free gains to the gain-table values the uses scale.
    name : str
        Design name (messages).
    frequency_form : {"auto", "actuator", "gain"}
        How the frequency-domain loop is closed: at the plant inputs
        (:mod:`~workbench.control.actuator_loop`, ``n_u x n_u`` solves; possible when the gains
        do not form a loop inside the controller, as in every wiring of
        :mod:`~workbench.control.wiring`) or as the ``m x m`` gain loop ``I - S22 Gamma``
        (general). ``"auto"`` takes the first when it applies.

    Attributes
    ----------
    gamma_offset : ndarray, shape (m,)
        ``gamma_0``: the constants and the fixed part of tied gains.
    gain_map : ndarray, shape (m, n_free)
        ``W``, ``d gamma / d free gains``.
    break_use : dict
        Per axis, the index of its loop-break entry.
    structural : ndarray of bool, shape (m,)
        Uses in a structural feedback path.
    frequency_form : str
        ``"actuator"`` or ``"gain"``, the form in use.
    gain_graph : GainGraph or None
        Where the gains feed each other inside the controller (None: they form a loop).
    """

    def __init__(self, interconnection: Interconnection, uses: Sequence[GainUse], gains: GainTable,
                 name: str = "design", frequency_form: str = "auto"):
        self.interconnection = interconnection
        self.uses = tuple(uses)
        self.name = name
        m = len(self.uses)
        self.gamma_offset = np.zeros(m)
        self.gain_map = np.zeros((m, len(gains.free)))
        for k, u in enumerate(self.uses):
            if u.gain is None:
                self.gamma_offset[k] = u.scale
            else:
                i = gains.index(u.gain)
                self.gamma_offset[k] = u.scale * gains.offset[i]
                self.gain_map[k] = u.scale * gains.J[i]
        self.structural = np.array([u.structural for u in self.uses])
        self.break_use = {u.axis: k for k, u in enumerate(self.uses) if u.beta}
        ic = interconnection
        nE, nO, nZ = len(ic.inputs), len(ic.outputs), len(ic.gain_inputs)
        zv = transfer_pattern(ic.controller)[nO:nO + nZ, nE:nE + len(ic.gain_outputs)]
        if frequency_form not in ("auto", "actuator", "gain"):
            raise ValueError(f"unknown frequency form {frequency_form!r}")
        self.gain_graph = GainGraph.from_pattern(zv)
        if frequency_form == "actuator" and self.gain_graph is None:
            raise ArchitectureError("the gains form a loop inside the controller: the closed loop "
                                    "cannot be reduced to the plant inputs", name)
        self.frequency_form = "gain" if frequency_form == "gain" or self.gain_graph is None else "actuator"
        self._grid_cache: OrderedDict = OrderedDict()
        self._small_grid_cache: OrderedDict = OrderedDict()

    def gamma(self, free) -> np.ndarray:
        """Diagonal gain-use entries at free gains ``free``."""
        return self.gamma_offset + self.gain_map @ np.asarray(free, dtype=float)

    def loop_mask(self, loops: str, axis: str | None) -> np.ndarray:
        """1 for the gain uses kept closed in loop configuration ``loops`` of ``axis`` (see
        :class:`~workbench.control.wiring.Path`), 0 for those opened (all of them for a
        ``"fixed"`` path, which no gain reaches)."""
        if loops == "fixed":
            return np.zeros(len(self.uses))
        mask = np.ones(len(self.uses))
        if loops in ("broken", "broken_nostruct"):
            mask[self.break_use[axis]] = 0.0
        if loops == "broken_nostruct":
            mask[self.structural] = 0.0
        return mask

    # ------------------------------------------------------------------ frequency domain
    def frequency_blocks(self, w: np.ndarray, path=None) -> GridResponses:
        """The controller's and the plant's responses on grid ``w`` (rad/s) split by signal
        group (:class:`~workbench.control.actuator_loop.GridResponses`), cached per grid
        (``path``: the ``(output, input)`` a new few-point grid is for, evaluated with it)."""
        key = w.tobytes()
        cache = self._grid_cache if len(w) >= LARGE_GRID_POINTS else self._small_grid_cache
        hit = cache.get(key)
        if hit is not None:
            cache.move_to_end(key)
            return hit
        ic = self.interconnection
        sizes = (len(ic.inputs), len(ic.gain_outputs), len(ic.outputs), len(ic.gain_inputs))
        hit = GridResponses(ic.controller, ic.plant_part, sizes, self.gain_graph, w,
                            path if len(w) < LARGE_GRID_POINTS else None)
        cache[key] = hit
        if len(cache) > (LARGE_GRIDS_KEPT if cache is self._grid_cache else SMALL_GRIDS_KEPT):
            cache.popitem(last=False)
        return hit

    def sigma_blocks(self, grid: GridResponses) -> dict[str, np.ndarray]:
        """``Sigma(jw)`` partitioned (the ``m x m`` form of the module docstring): ``S11``
        (external outputs per external inputs), ``S12`` (per ``v``), ``S21`` (``z`` per external
        inputs), ``S22`` (``z`` per ``v``), each of shape (len(w), rows, columns).

        The plant loop is closed first, ``u = (I - C_uy G)^-1 (C_ue e + C_uv v)``; the wiring
        never feeds a plant output to a plant input without a gain (``C_uy = 0``), so that is
        the identity."""
        G, b = grid.plant, grid.all_blocks()
        right = np.concatenate([b["u_e"], b["u_v"]], axis=2)
        if np.any(b["u_y"] != 0):
            n_u = G.shape[2]
            right = np.linalg.solve(np.eye(n_u)[None] - b["u_y"] @ G, right)
        left = np.concatenate([b["o_y"], b["z_y"]], axis=1) @ G
        top = np.concatenate([np.concatenate([b["o_e"], b["o_v"]], axis=2),
                              np.concatenate([b["z_e"], b["z_v"]], axis=2)], axis=1)
        sig = top + left @ right
        nO, nE = b["o_e"].shape[1], b["o_e"].shape[2]
        return {"S11": sig[:, :nO, :nE], "S12": np.ascontiguousarray(sig[:, :nO, nE:]),
                "S21": np.ascontiguousarray(sig[:, nO:, :nE]), "S22": np.ascontiguousarray(sig[:, nO:, nE:])}

    # ------------------------------------------------------------------ state space
    def _ss_parts(self):
        ic = self.interconnection
        s = ic.sigma
        nE = len(ic.inputs)
        nO, nZ = len(ic.outputs), len(ic.gain_inputs)
        zr = slice(nO, nO + nZ)
        yr = np.r_[0:nO, nO + nZ:s.n_outputs]
        return (s.A, s.B[:, :nE], s.B[:, nE:], s.C[yr], s.C[zr], s.D[np.ix_(yr, np.arange(nE))],
                s.D[yr, nE:], s.D[zr, :nE], s.D[zr, nE:], [s.outputs[i] for i in yr])

    def state_space(self, gamma) -> tuple:
        """The closed loop at gain-use values ``gamma``.

        Returns
        -------
        tuple
            ``(A, B, C, D, outputs, E, Gamma)``: the closed loop from the external inputs to the
            external outputs and every plant output (their names ``outputs``), with
            ``E = (I - D22 Gamma)^-1`` and ``Gamma = diag(gamma)``.

        Raises
        ------
        ArchitectureError
            The algebraic loop is singular at these gains.
        """
        A, B1, B2, C1, C2, D11, D12, D21, D22, outs = self._ss_parts()
        G = np.diag(gamma)
        M = np.eye(len(gamma)) - D22 @ G
        condition = np.linalg.cond(M)
        if not condition <= ALGEBRAIC_LOOP_MAX_CONDITION:
            raise ArchitectureError(f"the algebraic loop is singular at these gains (I - D Gamma has condition "
                                    f"number {condition:.3g}): {self._loop_gains_text(D22, gamma)}; keep "
                                    f"these gains away from the values that close the loop at unit gain "
                                    f"(narrow their bounds) or give the actuators dynamics", self.name)
        E = np.linalg.inv(M)
        GE = G @ E
        return (A + B2 @ GE @ C2, B1 + B2 @ GE @ D21, C1 + D12 @ GE @ C2, D11 + D12 @ GE @ D21, outs, E, G)

    def closed_loop_matrix(self, free, gradient: bool = False):
        """``A_cl`` at free gains ``free`` and, if asked, ``d A_cl / d free gains`` (shape
        (n_free, n, n)), exact."""
        gamma = self.gamma(free)
        A_cl, _, _, _, _, E, G = self.state_space(gamma)
        if not gradient:
            return A_cl, None
        _, _, B2, _, C2, _, _, _, D22, _ = self._ss_parts()
        # d(Gamma E)/d gamma_m = (I - Gamma D22)^-1 e_m e_m^T E
        left = B2 @ np.linalg.inv(np.eye(len(gamma)) - G @ D22)
        right = E @ C2
        dA = np.einsum("im,mj,mk->jik", left, self.gain_map, right, optimize=True)
        return A_cl, dA

    def _loop_gains_text(self, D22, gamma) -> str:
        """The gains on the instantaneous (feedthrough) loops, with their values, for a message."""
        on_loop = [k for k in range(len(self.uses))
                   if gamma[k] != 0 and np.any(np.abs(D22[k]) > 0) and np.any(np.abs(D22[:, k]) > 0)]
        names = [f"{self.uses[k].gain or self.uses[k].label} = {gamma[k] / (self.uses[k].scale or 1.0):.4g}"
                 for k in on_loop]
        return "gains on the loop: " + (", ".join(dict.fromkeys(names)) or "none identified")

    def check_algebraic_loops(self, option: str, axis_where: Mapping[str, str]):
        """Refuse a loop of instantaneous (feedthrough) paths through the gains unless
        ``option`` is ``"solve"``.

        Parameters
        ----------
        option : {"error", "solve"}
            ``architecture.algebraic_loops``.
        axis_where : mapping
            Location of each axis (for a use that has none of its own).

        Raises
        ------
        ArchitectureError
            At the gain use on the loop, with what to change.
        """
        ic = self.interconnection
        nO, nE = len(ic.outputs), len(ic.inputs)
        D22 = ic.sigma.D[nO:nO + len(ic.gain_inputs), nE:nE + len(ic.gain_outputs)]
        adj = (np.abs(D22) > 1e-14).astype(float)
        P = adj.copy()
        for _ in range(len(ic.gain_outputs)):
            if not P.any():
                return
            P = (P @ adj > 0).astype(float)
        if option == "solve":
            return
        # locate: a gain use on a cycle whose loop passes a plant feedthrough
        cyc = [k for k in range(len(self.uses)) if P[k].any() and not self.uses[k].beta]
        k = cyc[0] if cyc else int(np.nonzero(P.any(axis=1))[0][0])
        u = self.uses[k]
        raise ArchitectureError(f"algebraic loop: the feedback {u.label!r} responds instantly (plant "
                                f"feedthrough, no actuator dynamics) to the actuator of axis {u.axis!r} "
                                "it drives; give the axis actuator dynamics or set "
                                "architecture.algebraic_loops: solve", u.where or axis_where[u.axis])


class DesignAnalysis:
    """A design evaluated at one free-gain vector; implements ``workbench.control.analysis.Analysis``.

    The loop matrix ``I - S22 Gamma`` is cached per frequency grid and loop configuration; each
    path is then one batched ``m x m`` solve (two with the gradient).

    Parameters
    ----------
    architecture : Architecture
    gains : array_like
        Free gains, in the order of ``architecture.gain_names``.
    lft : GainLFT, optional
        The LFT to evaluate (default the architecture's); e.g. one built with the other
        ``frequency_form``, to compare the two.

    Raises
    ------
    ArchitectureError
        ``gains`` has the wrong length.
    """

    def __init__(self, architecture: "Architecture", gains, lft: GainLFT | None = None):
        self.architecture = architecture
        self.lft: GainLFT = architecture.lft if lft is None else lft
        self.gain_names = architecture.gain_names
        self.gains = np.array(gains, dtype=float).reshape(-1)
        if self.gains.shape != (len(self.gain_names),):
            raise ArchitectureError(f"expected {len(self.gain_names)} free gains "
                                    f"({', '.join(self.gain_names)}), got {self.gains.size}",
                                    architecture.name)
        self._gamma = self.lft.gamma(self.gains)
        self._cache: dict = {}
        self._small_cache: dict = {}

    def with_gains(self, gains) -> "DesignAnalysis":
        """The same design at other free-gain values."""
        return DesignAnalysis(self.architecture, gains, self.lft)

    def axes(self):
        """Axis names."""
        return self.architecture.axes()

    def _closed(self, w, loops, axis, path=None):
        """``(grid responses, closed loop, mask)`` of one loop configuration on grid ``w``: an
        :class:`~workbench.control.actuator_loop.ActuatorLoop`, or for the ``m x m`` form the
        Sigma blocks, ``gamma`` and ``I - S22 Gamma``."""
        key = (w.tobytes(), loops, axis)
        # scan grids and refinement points in separate caches (see GainLFT.frequency_blocks)
        cache = self._cache if len(w) >= LARGE_GRID_POINTS else self._small_cache
        hit = cache.get(key)
        if hit is None:
            grid = self.lft.frequency_blocks(w, path)
            mask = self.lft.loop_mask(loops, axis)
            gamma = mask * self._gamma
            if self.lft.frequency_form == "actuator":
                loop = ActuatorLoop(grid, gamma)
            else:
                S = self.lft.sigma_blocks(grid)
                loop = (S, gamma, np.eye(len(gamma))[None] - S["S22"] * gamma[None, None, :])
            hit = (grid, loop, mask)
            if len(cache) > (LARGE_CONFIGURATIONS_KEPT if cache is self._cache else SMALL_CONFIGURATIONS_KEPT):
                cache.clear()
            cache[key] = hit
        return hit

    def response(self, kind: str, axis: str, w, gradient: bool = False,
                 frequency_derivative: bool = False) -> Response:
        """The SISO path ``kind`` of ``axis`` at ``w`` (rad/s); see ``analysis.PATH_KINDS``.

        With ``frequency_derivative`` (actuator form only, :attr:`frequency_derivatives`) the
        response carries its exact ``d value / d w`` (``Response.d_w``), by forward-mode
        differentiation of the loop (:meth:`ActuatorLoop.closed_transfer_dw`).

        ``turbulence_strain`` takes a strain output name as ``axis`` (one unit white-noise source
        drives every axis' CETI filter, "turbulence inputs excite all the axes simultaneously",
        Sec. 6.5); ``"<strain>@<axis>"`` selects one axis' channel. ``turbulence_actuator`` gives
        the actuator position (in per unit noise); its rate is ``jw`` times it.

        In the actuator form one path is a few products and ``n_u x n_u`` solves
        (:meth:`ActuatorLoop.transfer`). In the ``m x m`` form it needs one column of
        ``(I - S22 Gamma)^-1 S21`` and, for the gradient, one row of
        ``S12 Gamma (I - S22 Gamma)^-1``: two batched LU solves with one right-hand side each,
        not the inverse (a third of the work, and backward stable).
        """
        if frequency_derivative:
            answer = self.responses([(kind, axis, w, gradient, True)])[0]
            if isinstance(answer, BaseException):
                raise answer
            return answer
        return self._response(kind, axis, np.atleast_1d(np.asarray(w, dtype=float)), gradient)

    def _response(self, kind: str, axis: str, w: np.ndarray, gradient: bool) -> Response:
        """:meth:`response` on the per-grid path (cached grids and loop configurations)."""
        o, i, sign, loops = self.lft.interconnection.path(kind, axis)
        name = f"{kind} {axis}"
        nf = len(self.gain_names)
        if loops == "fixed":
            grid, loop, _ = self._closed(w, "fixed", None, (o, i))
            value = sign * self._fixed_value(grid, loop, o, i)
            return Response(w, value, np.zeros((len(w), nf), dtype=complex) if gradient else None, name)
        grid, loop, mask = self._closed(w, loops, axis if loops != "full" else None, (o, i))
        if isinstance(loop, ActuatorLoop):
            value, d_gamma = loop.transfer(o, i, gradient)
            value = sign * value
        else:
            S, gamma, matrix = loop
            s12g = S["S12"][:, o, :] * gamma[None, :]
            q = np.linalg.solve(matrix, S["S21"][:, :, i, None])[:, :, 0]
            value = sign * (S["S11"][:, o, i] + np.einsum("km,km->k", s12g, q))
            d_gamma = None
            if gradient:
                # P row = S12 (I - Gamma S22)^-1 = S12 + (S12 Gamma (I - S22 Gamma)^-1) S22
                row = np.linalg.solve(matrix.transpose(0, 2, 1), s12g[:, :, None])[:, :, 0]
                d_gamma = (S["S12"][:, o, :] + (row[:, None, :] @ S["S22"])[:, 0, :]) * q
        grad = sign * (d_gamma @ (mask[:, None] * self.lft.gain_map)) if gradient else None
        return Response(w, value, grad, name)

    @property
    def frequency_derivatives(self) -> bool:
        """True: :meth:`response` gives the exact ``d value / d w`` on request (actuator form)."""
        return self.lft.frequency_form == "actuator"

    def responses(self, requests) -> list:
        """Many paths at once: ``requests`` is a sequence of ``(kind, axis, w, gradient)`` or
        ``(kind, axis, w, gradient, frequency_derivative)`` as for :meth:`response`; returns
        one :class:`Response` per request, or the exception that request raised (an unknown
        path), in order.

        Grids of at least ``LARGE_GRID_POINTS`` frequencies (the scan and integration grids,
        the same at every gain vector) go through :meth:`response` and its per-grid caches. The
        smaller ones (root refinement, peak search: new frequencies at every gain vector) and
        every request for the frequency derivative are evaluated together as batches of points,
        each point with its own path and loop configuration
        (:class:`~workbench.control.actuator_loop.PointResponses`): one controller and one
        plant evaluation and one closed loop per batch, whatever the number of paths and specs
        it serves. The numbers are those of :meth:`response` (the same formulas, point by
        point).
        """
        out: list = [None] * len(requests)
        batches: dict[bool, list] = {False: [], True: []}
        for index, request in enumerate(requests):
            kind, axis, w, gradient = request[:4]
            derivative = bool(request[4]) if len(request) > 4 else False
            w = np.atleast_1d(np.asarray(w, dtype=float))
            try:
                path = self.lft.interconnection.path(kind, axis)
                if derivative and not self.frequency_derivatives:
                    raise ArchitectureError("the frequency derivative needs the actuator form of the "
                                            "closed loop", self.architecture.name)
                if not derivative and (len(w) >= LARGE_GRID_POINTS or not self.frequency_derivatives):
                    out[index] = self._response(kind, axis, w, gradient)
                    continue
            except (WorkbenchError, np.linalg.LinAlgError) as exc:
                out[index] = exc
                continue
            batches[derivative].append((index, kind, axis, w, gradient, path))
        if batches[True]:
            # one batch: the derivative costs less than a second pass over controller and loop
            batch = sorted(batches[True] + batches[False], key=lambda b: b[0])
            for index, response in self._point_batch(batch, True):
                out[index] = response if requests[index][4:5] == (True,) else Response(
                    response.w, response.value, response.gradient, response.name)
        elif batches[False]:
            for index, response in self._point_batch(batches[False], False):
                out[index] = response
        return out

    def _point_batch(self, batch, derivative: bool):
        """``(index, Response)`` of every request of ``batch`` (see :meth:`responses`)."""
        ws, outputs, inputs, gammas, masks = [], [], [], [], []
        for _, _, axis, w, _, (o, i, _, loops) in batch:
            mask = self.lft.loop_mask(loops, axis if loops not in ("full", "fixed") else None)
            ws.append(w)
            outputs.append(np.full(len(w), o))
            inputs.append(np.full(len(w), i))
            gammas.append(np.broadcast_to(mask * self._gamma, (len(w), len(mask))))
            masks.append(mask)
        ic = self.lft.interconnection
        sizes = (len(ic.inputs), len(ic.gain_outputs), len(ic.outputs), len(ic.gain_inputs))
        points = PointResponses(ic.controller, ic.plant_part, sizes, self.lft.gain_graph, np.concatenate(ws),
                                np.concatenate(outputs), np.concatenate(inputs), derivative)
        loop = ActuatorLoop(points, np.concatenate(gammas))
        parts = loop.column_parts(points.z_e, points.u_e)
        y, z = parts[2:]
        any_gradient = any(b[4] for b in batch)
        if derivative:
            value, d_gamma, d_w = loop.closed_transfer_dw(parts, any_gradient)
        else:
            value, d_gamma = loop.closed_output(points.o_v, points.o_y, points.direct, y, z, any_gradient)
        start = 0
        nf = len(self.gain_names)
        for (index, kind, axis, w, gradient, (_, _, sign, loops)), mask in zip(batch, masks):
            part = slice(start, start + len(w))
            start += len(w)
            grad = None
            if gradient:
                grad = (np.zeros((len(w), nf), dtype=complex) if loops == "fixed"
                        else sign * (d_gamma[part] @ (mask[:, None] * self.lft.gain_map)))
            yield index, Response(w, sign * value[part], grad, f"{kind} {axis}",
                                  sign * d_w[part] if derivative else None)

    def _fixed_value(self, grid, loop, o, i):
        """``S11[o, i]``: the path with every gain open."""
        if isinstance(loop, ActuatorLoop):
            return loop.transfer(o, i, False)[0]
        return loop[0]["S11"][:, o, i].copy()

    def closed_loop_matrix(self, gradient: bool = False):
        """Closed-loop ``A`` (n x n) and, if asked, ``dA/dgains`` (n_gains, n, n)."""
        return self.architecture.closed_loop_matrix(self.gains, gradient)

    def closed_loop(self):
        """The closed-loop ``LinearModel`` at these gains."""
        return self.architecture.closed_loop(self.gains)


__all__ = ["ALGEBRAIC_LOOP_MAX_CONDITION", "LARGE_GRID_POINTS", "GainLFT", "DesignAnalysis"]
