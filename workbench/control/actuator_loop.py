"""The closed loop in the frequency domain, reduced to the plant inputs.

:class:`~workbench.control.closed_loop.GainLFT` closes ``v = Gamma z`` around ``Sigma``, an
``m x m`` loop (``m`` gain uses, 23 on the full-order LCTR2 design) at every frequency. The loop
has more structure than that: ``Sigma`` is the controller ``Cf`` closed around the plant ``G``
(``n_u`` inputs, 5 on the LCTR2), and inside the controller the gains only feed forward (a
feedback gain drives the actuator command, which drives the loop-break entry; no gain's output
returns to its own input without passing the plant). Writing the controller's responses by
output group (``o`` external outputs, ``z`` gain inputs, ``u`` plant inputs) and input group
(``e`` external inputs, ``v`` gain outputs, ``y`` plant outputs), ``C_zv`` is then *nilpotent*
after the gains, ``(C_zv Gamma)^d = 0`` for the depth ``d`` of the gain graph (2 on every
shipped design), and the closed loop needs only an ``n_u x n_u`` solve::

    A^-1  = (I - C_zv Gamma)^-1 = I + C_zv Gamma + ... + (C_zv Gamma)^(d-1)   (a finite sum)
    b     = A^-1 C_zy                     plant outputs -> gain inputs, inner gains closed
    K_uy  = C_uy + C_uv Gamma b           plant outputs -> plant inputs (the controller)
    L     = I - K_uy G                    the return difference at the plant inputs (n_u x n_u)

and for one external input ``i``: ``a = A^-1 C_ze[:, i]``, ``u = L^-1 (C_ue[:, i] + C_uv Gamma a)``,
``y = G u``, ``z = a + b y`` (the closed-loop gain inputs, ``Q[:, i]`` of the LFT) and the output
``o``: ``T = C_oe + C_ov Gamma z + C_oy y``. The gain derivative ``dT/dgamma_m = P[o, m] Q[m, i]``
needs the response ``P[o, :]`` of ``o`` to an injection at the gain outputs, by the adjoint of the
same loop: ``k = C_oy + C_ov Gamma b``, ``c = C_ov + (k G) L^-1 C_uv`` (one transposed ``n_u x n_u``
solve) and ``P[o, :] = c (I - Gamma C_zv)^-1`` (the same finite sum from the right).

Per frequency that is a few products with the sparse ``C_zv`` (18 non-zeros of 529 on the LCTR2)
and ``n_u x n_u`` solves instead of forming and factorising the ``m x m`` loop matrix; ``b``,
``K_uy`` and ``L`` are shared by every path of one loop configuration, ``a, u, y, z`` by every
output of one input (the turbulence paths of all axes).

When the gain graph has a cycle (a gain loop inside the controller) the reduction does not
apply; :func:`gain_graph_depth` returns None and the closed loop uses the ``m x m`` form.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from workbench.lti.linear_model import LinearModel


def transfer_pattern(model: LinearModel) -> np.ndarray:
    """Structural non-zeros of a model's transfer matrix.

    ``pattern[k, j]`` is True when output ``k`` can respond to input ``j``: a non-zero
    feedthrough ``D[k, j]``, or a path in the graph of ``A`` from a state ``B[:, j]`` drives to a
    state ``C[k, :]`` reads. A False entry is an exact zero at every frequency.

    Parameters
    ----------
    model : LinearModel

    Returns
    -------
    ndarray of bool, shape (n_outputs, n_inputs)
    """
    n = model.n_states
    direct = model.D != 0
    if n == 0:
        return direct
    # reach[a, b]: state b reachable from state a (b's derivative depends on a through A)
    step = (model.A != 0).T | np.eye(n, dtype=bool)
    reach = step.copy()
    while True:
        nxt = (reach.astype(np.int64) @ reach.astype(np.int64)) > 0
        if np.array_equal(nxt, reach):
            break
        reach = nxt
    drives = (model.B != 0).T.astype(np.int64) @ reach.astype(np.int64) > 0      # (inputs, states)
    return direct | ((model.C != 0).astype(np.int64) @ drives.T.astype(np.int64) > 0)


def gain_graph_depth(pattern: np.ndarray) -> int | None:
    """Nilpotency index of the gain-input-per-gain-output pattern (None if it has a cycle).

    Parameters
    ----------
    pattern : ndarray of bool, shape (m, m)
        ``pattern[k, j]``: gain input ``k`` responds to gain output ``j`` inside the controller.

    Returns
    -------
    int or None
        The least ``d`` with ``(C_zv Gamma)^d = 0`` for every diagonal ``Gamma`` (1 when the
        gains do not feed each other at all), or None when a cycle makes the sum infinite.
    """
    m = pattern.shape[0]
    power = np.eye(m, dtype=np.int64)
    adj = pattern.astype(np.int64)
    for d in range(1, m + 2):
        power = (power @ adj > 0).astype(np.int64)
        if not power.any():
            return d
    return None


@dataclass(frozen=True)
class GainGraph:
    """Where the gains feed each other inside the controller (gain-independent, per design).

    Attributes
    ----------
    rows, cols : ndarray of int
        Structurally non-zero rows (gain inputs fed by gains) and columns (gain outputs feeding
        gain inputs) of ``C_zv``.
    depth : int
        :func:`gain_graph_depth`.
    chain_at_cols, chain_from_rows : ndarray of int
        Positions in ``cols`` of the gain uses that are also in ``rows``, and their positions in
        ``rows`` (a fed gain that feeds another: the terms beyond the first of the finite sum).
    """

    rows: np.ndarray
    cols: np.ndarray
    depth: int
    chain_at_cols: np.ndarray
    chain_from_rows: np.ndarray

    @classmethod
    def from_pattern(cls, pattern: np.ndarray) -> "GainGraph | None":
        """The graph of a ``C_zv`` pattern (:func:`transfer_pattern`), None if it has a cycle."""
        depth = gain_graph_depth(pattern)
        if depth is None:
            return None
        rows = np.flatnonzero(pattern.any(axis=1))
        cols = np.flatnonzero(pattern.any(axis=0))
        at_cols = np.flatnonzero(np.isin(cols, rows))
        return cls(rows, cols, depth, at_cols, np.searchsorted(rows, cols[at_cols]))


def loop_blocks(block: np.ndarray, n_z: int, n_v: int, graph) -> dict[str, np.ndarray]:
    """``z_v, z_y, u_v, u_y`` and ``zv`` (``z_v`` on the gain graph's rows and columns; None
    without a graph) of a controller block over rows ``z + u`` and columns ``v + y``."""
    c = np.ascontiguousarray
    z_v = c(block[:, :n_z, :n_v])
    return {"z_v": z_v, "z_y": c(block[:, :n_z, n_v:]), "u_v": c(block[:, n_z:, :n_v]),
            "u_y": c(block[:, n_z:, n_v:]), "zv": None if graph is None else c(z_v[:, graph.rows][:, :, graph.cols])}


class GridResponses:
    """The gain-independent responses of one frequency grid, by signal group, evaluated as the
    closed loop asks for them.

    Groups: ``o`` external outputs, ``z`` gain inputs, ``u`` plant inputs (the controller's
    outputs); ``e`` external inputs, ``v`` gain outputs, ``y`` plant outputs (its inputs).
    Attribute names are ``<output group>_<input group>``, arrays of shape (len(w), rows,
    columns). The blocks every loop configuration needs (``z_v``, ``z_y``, ``u_v``, ``u_y`` and
    the plant) are evaluated at once; one external output's row and one external input's column
    on first use (:meth:`output_row`, :meth:`input_column`), so a refinement point of one path
    costs a few rows of the controller, not all of it. With ``path`` given (a grid of one
    path's refinement points) that path's row and column come in the same evaluation.

    Parameters
    ----------
    controller, plant : LinearModel
        ``Cf`` (inputs ``e + v + y``, outputs ``o + z + u``) and ``G`` (``u -> y``).
    sizes : tuple of int
        ``(n_e, n_v, n_o, n_z)``.
    graph : GainGraph or None
        The gains' graph (``zv`` is ``z_v`` restricted to its rows and columns); None when it
        has a cycle (the ``m x m`` form).
    w : ndarray
        Frequencies, rad/s.
    path : (int, int), optional
        ``(external output, external input)`` to evaluate with the loop blocks.
    """

    def __init__(self, controller: LinearModel, plant: LinearModel, sizes, graph, w, path=None):
        self.controller, self.w, self.graph = controller, w, graph
        self.n_e, self.n_v, self.n_o, self.n_z = sizes
        n_cols, n_rows = controller.n_inputs, controller.n_outputs
        self.loop_rows = np.arange(self.n_o, n_rows)                  # z, u
        self.loop_cols = np.arange(self.n_e, n_cols)                  # v, y
        self._rows: dict = {}
        self._columns: dict = {}
        self._direct: dict = {}
        if path is None:
            block = controller.responder().evaluate(w, self.loop_rows, self.loop_cols)
        else:
            o, i = path
            rows = np.concatenate([self.loop_rows, [o]])
            cols = np.concatenate([self.loop_cols, [i]])
            whole = controller.responder().evaluate(w, rows, cols)
            block = whole[:, :-1, :-1]
            nv = self.n_v
            self._rows[o] = (whole[:, -1, :nv], whole[:, -1, nv:-1])
            self._columns[i] = (whole[:, :self.n_z, -1:], whole[:, self.n_z:-1, -1:])
            self._direct[(o, i)] = whole[:, -1, -1]
        for name, value in loop_blocks(block, self.n_z, self.n_v, graph).items():
            setattr(self, name, value)
        self.plant = plant.freqresp(w)

    def output_row(self, o: int):
        """``(o_v, o_y)`` of external output ``o``: shapes (nw, n_v), (nw, n_y)."""
        hit = self._rows.get(o)
        if hit is None:
            row = self.controller.responder().evaluate(self.w, [o], self.loop_cols)[:, 0, :]
            hit = (row[:, :self.n_v], row[:, self.n_v:])
            self._rows[o] = hit
        return hit

    def input_column(self, i: int):
        """``(z_e, u_e)`` of external input ``i``: shapes (nw, n_z, 1), (nw, n_u, 1)."""
        hit = self._columns.get(i)
        if hit is None:
            col = self.controller.responder().evaluate(self.w, self.loop_rows, [i])
            hit = (col[:, :self.n_z], col[:, self.n_z:])
            self._columns[i] = hit
        return hit

    def direct(self, o: int, i: int) -> np.ndarray:
        """``o_e[:, o, i]``: the controller's own path from input ``i`` to output ``o``, (nw,)."""
        hit = self._direct.get((o, i))
        if hit is None:
            hit = self.controller.responder().evaluate(self.w, [o], [i])[:, 0, 0]
            self._direct[(o, i)] = hit
        return hit

    def all_blocks(self) -> dict[str, np.ndarray]:
        """Every block (``o_e, o_v, o_y, z_e, z_v, z_y, u_e, u_v, u_y``) on the whole grid."""
        cf = self.controller.freqresp(self.w)
        e, v, o, z = self.n_e, self.n_e + self.n_v, self.n_o, self.n_o + self.n_z
        return {"o_e": cf[:, :o, :e], "o_v": cf[:, :o, e:v], "o_y": cf[:, :o, v:],
                "z_e": cf[:, o:z, :e], "z_v": self.z_v, "z_y": self.z_y,
                "u_e": cf[:, z:, :e], "u_v": self.u_v, "u_y": self.u_y}


class ActuatorLoop:
    """Loop configurations (gain-use values ``gamma``) closed on one grid, at the plant inputs.

    ``(I - C_zv Gamma)^-1 = I + Delta`` where ``Delta`` (the finite sum without its ``I``) has
    non-zero rows only where ``C_zv`` has (the few gain inputs that other gains feed, e.g. the
    loop-break entries): every product with it is kept to those rows (``*_delta`` arrays of
    shape (nw, rows, ...)), so no (nw, m, ...) array is copied.

    Parameters
    ----------
    grid : GridResponses or PointResponses
        The loop blocks on the grid.
    gamma : ndarray, shape (m,) or (nw, m)
        Gain-use values with the opened uses set to zero: one configuration for the whole grid,
        or one per frequency point (a batch of refinement points of different paths).
    """

    def __init__(self, grid, gamma: np.ndarray):
        self.grid, self.graph = grid, grid.graph
        self.gamma = np.asarray(gamma, dtype=float)
        g = self.gamma if self.gamma.ndim == 2 else self.gamma[None, :]      # (1 or nw, m)
        rows = self.graph.rows
        self._gamma_cols = g[:, self.graph.cols][:, :, None]
        self._gamma_rows = g[:, rows]
        self.b_delta = self.delta(grid.z_y)                                    # (nw, r, n_y)
        self.u_v_gamma = grid.u_v * g[:, None, :]
        self.u_v_gamma_rows = np.ascontiguousarray(self.u_v_gamma[:, :, rows])
        self.k_uy = grid.u_y + self.u_v_gamma @ grid.z_y + self.u_v_gamma_rows @ self.b_delta
        n_u = grid.u_v.shape[1]
        self.return_difference = np.eye(n_u)[None] - self.k_uy @ grid.plant  # L, (nw, n_u, n_u)
        self._columns: dict = {}

    def delta(self, x: np.ndarray) -> np.ndarray:
        """The graph rows of ``Delta x = ((I - C_zv Gamma)^-1 - I) x`` for ``x`` of shape
        (nw, m, k): ``C_zv Gamma x + (C_zv Gamma)^2 x + ...`` (``depth - 1`` terms)."""
        graph, zv = self.graph, self.grid.zv
        term = zv @ (self._gamma_cols * x[:, graph.cols])
        total = term
        for _ in range(graph.depth - 2):
            fed = np.zeros((x.shape[0], len(graph.cols), x.shape[2]), dtype=complex)
            fed[:, graph.chain_at_cols] = term[:, graph.chain_from_rows]
            term = zv @ (self._gamma_cols * fed)
            total = total + term
        return total

    def delta_left(self, c: np.ndarray) -> np.ndarray:
        """``c (I - Gamma C_zv)^-1`` for row vectors ``c`` of shape (nw, m), by the finite sum
        (only the graph columns change)."""
        graph, zv = self.graph, self.grid.zv
        out = c.copy()
        term = c[:, graph.rows]
        for k in range(graph.depth - 1):
            added = ((term * self._gamma_rows)[:, None, :] @ zv)[:, 0, :]      # on the columns
            out[:, graph.cols] += added
            if k < graph.depth - 2:
                # the next term's rows: the added columns that are Delta rows
                term = np.zeros((c.shape[0], len(graph.rows)), dtype=complex)
                term[:, graph.chain_from_rows] = added[:, graph.chain_at_cols]
        return out

    def closed_column(self, z_e: np.ndarray, u_e: np.ndarray):
        """Closed-loop plant outputs ``y`` (nw, n_y) and gain inputs ``z`` (nw, m) of an
        external input whose controller columns are ``z_e`` (nw, m, 1) and ``u_e`` (nw, n_u, 1)."""
        return self.column_parts(z_e, u_e)[2:]

    def column_parts(self, z_e: np.ndarray, u_e: np.ndarray):
        """:meth:`closed_column` with its intermediates: ``(a_delta, u, y, z)`` (``a_delta`` the
        graph rows of ``Delta z_e``, ``u`` the closed-loop plant inputs, (nw, n_u, 1))."""
        g = self.grid
        a_delta = self.delta(z_e)
        ku = u_e + self.u_v_gamma @ z_e + self.u_v_gamma_rows @ a_delta
        u = np.linalg.solve(self.return_difference, ku)
        y = g.plant @ u
        z = z_e + g.z_y @ y
        z[:, self.graph.rows] += a_delta + self.b_delta @ y
        return a_delta, u, y[:, :, 0], z[:, :, 0]

    def closed_output(self, o_v, o_y, direct, y, z, gradient: bool):
        """Closed-loop transfer to an external output whose controller rows are ``o_v`` (nw, m),
        ``o_y`` (nw, n_y) and ``direct`` (nw,) (from the input), given that input's
        :meth:`closed_column` ``y, z``: ``(value (nw,), d value / d gamma (nw, m) or None)``."""
        g = self.grid
        gam = self.gamma if self.gamma.ndim == 2 else self.gamma[None, :]
        o_v_gamma = o_v * gam
        value = direct + np.einsum("km,km->k", o_v_gamma, z) + np.einsum("ky,ky->k", o_y, y)
        if not gradient:
            return value, None
        k_oy = (o_y + (o_v_gamma[:, None, :] @ g.z_y)[:, 0, :]
                + (o_v_gamma[:, None, self.graph.rows] @ self.b_delta)[:, 0, :])
        t = (k_oy[:, None, :] @ g.plant)[:, 0, :]                                # (nw, n_u)
        s = np.linalg.solve(self.return_difference.transpose(0, 2, 1), t[:, :, None])[:, :, 0]
        c = o_v + (s[:, None, :] @ g.u_v)[:, 0, :]
        return value, self.delta_left(c) * z

    # ------------------------------------------------------------------ d/dw (forward mode)
    def _delta_dw(self, x, dx):
        """``d/dw`` of :meth:`delta` ``x`` given ``dx = dx/dw`` (product rule through the sum)."""
        graph, zv, dzv = self.graph, self.grid.zv, self.grid.d_zv
        term = zv @ (self._gamma_cols * x[:, graph.cols])
        d_term = dzv @ (self._gamma_cols * x[:, graph.cols]) + zv @ (self._gamma_cols * dx[:, graph.cols])
        d_total = d_term
        for _ in range(graph.depth - 2):
            fed = np.zeros((x.shape[0], len(graph.cols), x.shape[2]), dtype=complex)
            d_fed = np.zeros_like(fed)
            fed[:, graph.chain_at_cols] = term[:, graph.chain_from_rows]
            d_fed[:, graph.chain_at_cols] = d_term[:, graph.chain_from_rows]
            term = zv @ (self._gamma_cols * fed)
            d_term = dzv @ (self._gamma_cols * fed) + zv @ (self._gamma_cols * d_fed)
            d_total = d_total + d_term
        return d_total

    def closed_transfer_dw(self, column_parts, gradient: bool):
        """Closed-loop transfer of every point of a :class:`PointResponses` built with
        ``derivative=True``, with its exact frequency derivative.

        Parameters
        ----------
        column_parts : tuple
            :meth:`column_parts` of the points' input columns (reused, not recomputed).
        gradient : bool
            Also ``d value / d gamma``.

        Returns
        -------
        value : complex ndarray (nw,)
        d_gamma : complex ndarray (nw, m) or None
        d_w : complex ndarray (nw,)
            ``d value / d w``, per rad/s (forward mode through the loop: the module
            docstring's formulas differentiated term by term, ``dL = -(dK_uy G + K_uy dG)``).
        """
        g = self.grid
        a_delta, u, y, z = column_parts
        value, d_gamma = self.closed_output(g.o_v, g.o_y, g.direct, y, z, gradient)
        gam = self.gamma if self.gamma.ndim == 2 else self.gamma[None, :]
        rows = self.graph.rows
        # the loop
        d_u_v_gamma = g.d_u_v * gam[:, None, :]
        d_u_v_gamma_rows = d_u_v_gamma[:, :, rows]
        d_b_delta = self._delta_dw(g.z_y, g.d_z_y)
        d_k_uy = (g.d_u_y + d_u_v_gamma @ g.z_y + self.u_v_gamma @ g.d_z_y
                  + d_u_v_gamma_rows @ self.b_delta + self.u_v_gamma_rows @ d_b_delta)
        d_L = -(d_k_uy @ g.plant + self.k_uy @ g.d_plant)
        # the input column
        d_a_delta = self._delta_dw(g.z_e, g.d_z_e)
        d_ku = (g.d_u_e + d_u_v_gamma @ g.z_e + self.u_v_gamma @ g.d_z_e
                + d_u_v_gamma_rows @ a_delta + self.u_v_gamma_rows @ d_a_delta)
        d_u = np.linalg.solve(self.return_difference, d_ku - d_L @ u)
        d_y = g.d_plant @ u + g.plant @ d_u
        d_z = g.d_z_e + g.d_z_y @ y[:, :, None] + g.z_y @ d_y
        d_z[:, rows] += d_a_delta + d_b_delta @ y[:, :, None] + self.b_delta @ d_y
        d_y, d_z = d_y[:, :, 0], d_z[:, :, 0]
        # the output
        o_v_gamma = g.o_v * gam
        d_w = (g.d_direct + np.einsum("km,km->k", g.d_o_v * gam, z) + np.einsum("km,km->k", o_v_gamma, d_z)
               + np.einsum("ky,ky->k", g.d_o_y, y) + np.einsum("ky,ky->k", g.o_y, d_y))
        return value, d_gamma, d_w

    def column(self, i: int):
        """:meth:`closed_column` of external input ``i`` of the grid, cached (every output of
        one input shares it)."""
        hit = self._columns.get(i)
        if hit is None:
            hit = self._columns[i] = self.closed_column(*self.grid.input_column(i))
        return hit

    def transfer(self, o: int, i: int, gradient: bool):
        """Closed-loop transfer from external input ``i`` to external output ``o`` on the grid.

        Returns
        -------
        value : complex ndarray (nw,)
        d_gamma : complex ndarray (nw, m) or None
            ``d value / d gamma`` (all uses; the caller masks the opened ones).
        """
        y, z = self.column(i)
        o_v, o_y = self.grid.output_row(o)
        return self.closed_output(o_v, o_y, self.grid.direct(o, i), y, z, gradient)


def _distinct(indices: np.ndarray):
    """``np.unique(indices, return_inverse=True)``, without the sort when all are equal (a batch of
    one path's points)."""
    indices = np.asarray(indices)
    if indices.size and np.all(indices == indices[0]):
        return indices[:1], np.zeros(indices.size, dtype=int)
    return np.unique(indices, return_inverse=True)


class PointResponses:
    """The loop blocks and one path's controller rows and columns at frequency points, each
    point with its own path: the batch of refinement points of many specs (duck type of
    :class:`GridResponses` for :class:`ActuatorLoop`).

    Parameters
    ----------
    controller, plant : LinearModel
        As for :class:`GridResponses`.
    sizes : tuple of int
        ``(n_e, n_v, n_o, n_z)``.
    graph : GainGraph
    w : ndarray (nw,)
        Frequencies, rad/s.
    outputs, inputs : ndarray of int (nw,)
        External output and input of each point's path.

    derivative : bool
        Also the frequency derivatives of every block (``d_<name>``, per rad/s).

    Attributes
    ----------
    o_v, o_y, direct, z_e, u_e : ndarray
        Per point: the path's output row over ``v`` (nw, m) and ``y`` (nw, n_y), the
        controller's own input-to-output response (nw,), and the input column over ``z``
        (nw, m, 1) and ``u`` (nw, n_u, 1).
    """

    def __init__(self, controller: LinearModel, plant: LinearModel, sizes, graph: GainGraph, w, outputs, inputs,
                 derivative: bool = False):
        n_e, n_v, n_o, n_z = sizes
        self.w, self.graph, self.derivative = w, graph, derivative
        outputs, inputs = np.asarray(outputs), np.asarray(inputs)
        nw = len(w)
        loop_rows = np.arange(n_o, controller.n_outputs)              # z, u
        loop_cols = np.arange(n_e, controller.n_inputs)               # v, y
        n_loop_rows, n_loop_cols = len(loop_rows), len(loop_cols)

        def evaluate(points, rows, cols):
            got = controller.responder().evaluate(w[points], rows, cols, derivative)
            return got if derivative else (got, None)

        # the loop blocks at every point; then each output's row only at its own points and each
        # input's column only at its own (a dense union of all rows and columns at every point
        # would be mostly never-read entries)
        every = np.arange(nw)
        parts = [evaluate(every, loop_rows, loop_cols)]
        shapes = {"o_v": (nw, n_v), "o_y": (nw, n_loop_cols - n_v), "direct": (nw,),
                  "z_e": (nw, n_z, 1), "u_e": (nw, n_loop_rows - n_z, 1)}
        fields = [{name: np.zeros(shape, dtype=complex) for name, shape in shapes.items()}
                  for _ in range(2 if derivative else 1)]
        for o in _distinct(outputs)[0]:
            points = np.flatnonzero(outputs == o)
            ins, at = _distinct(inputs[points])
            rows_o = evaluate(points, [o], np.concatenate([loop_cols, ins]))
            for target, block in zip(fields, rows_o):
                target["o_v"][points] = block[:, 0, :n_v]
                target["o_y"][points] = block[:, 0, n_v:n_loop_cols]
                target["direct"][points] = block[np.arange(len(points)), 0, n_loop_cols + at]
        for i in _distinct(inputs)[0]:
            points = np.flatnonzero(inputs == i)
            for target, block in zip(fields, evaluate(points, loop_rows, [i])):
                target["z_e"][points] = block[:, :n_z]
                target["u_e"][points] = block[:, n_z:]

        block, d_block = parts[0]
        for name, value in {**loop_blocks(block, n_z, n_v, graph), **fields[0]}.items():
            setattr(self, name, value)
        if derivative:
            self.plant, self.d_plant = plant.responder().evaluate(w, derivative=True)
            for name, value in {**loop_blocks(d_block, n_z, n_v, graph), **fields[1]}.items():
                setattr(self, "d_" + name, value)
        else:
            self.plant = plant.freqresp(w)


__all__ = ["ActuatorLoop", "GainGraph", "GridResponses", "PointResponses", "gain_graph_depth", "transfer_pattern"]
