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
            block = controller.freqresp(w, output_index=self.loop_rows, input_index=self.loop_cols)
        else:
            o, i = path
            rows = np.concatenate([self.loop_rows, [o]])
            cols = np.concatenate([self.loop_cols, [i]])
            whole = controller.freqresp(w, output_index=rows, input_index=cols)
            block = whole[:, :-1, :-1]
            nv = self.n_v
            self._rows[o] = (whole[:, -1, :nv], whole[:, -1, nv:-1])
            self._columns[i] = (whole[:, :self.n_z, -1:], whole[:, self.n_z:-1, -1:])
            self._direct[(o, i)] = whole[:, -1, -1]
        c = np.ascontiguousarray
        nz, nv = self.n_z, self.n_v
        self.z_v, self.z_y = c(block[:, :nz, :nv]), c(block[:, :nz, nv:])
        self.u_v, self.u_y = c(block[:, nz:, :nv]), c(block[:, nz:, nv:])
        self.zv = None if graph is None else c(self.z_v[:, graph.rows][:, :, graph.cols])
        self.plant = plant.freqresp(w)

    def output_row(self, o: int):
        """``(o_v, o_y)`` of external output ``o``: shapes (nw, n_v), (nw, n_y)."""
        hit = self._rows.get(o)
        if hit is None:
            row = self.controller.freqresp(self.w, output_index=[o], input_index=self.loop_cols)[:, 0, :]
            hit = (row[:, :self.n_v], row[:, self.n_v:])
            self._rows[o] = hit
        return hit

    def input_column(self, i: int):
        """``(z_e, u_e)`` of external input ``i``: shapes (nw, n_z, 1), (nw, n_u, 1)."""
        hit = self._columns.get(i)
        if hit is None:
            col = self.controller.freqresp(self.w, output_index=self.loop_rows, input_index=[i])
            hit = (col[:, :self.n_z], col[:, self.n_z:])
            self._columns[i] = hit
        return hit

    def direct(self, o: int, i: int) -> np.ndarray:
        """``o_e[:, o, i]``: the controller's own path from input ``i`` to output ``o``, (nw,)."""
        hit = self._direct.get((o, i))
        if hit is None:
            hit = self.controller.freqresp(self.w, output_index=[o], input_index=[i])[:, 0, 0]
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
    """One loop configuration (gain-use values ``gamma``) closed on one grid, at the plant inputs.

    ``(I - C_zv Gamma)^-1 = I + Delta`` where ``Delta`` (the finite sum without its ``I``) has
    non-zero rows only where ``C_zv`` has (the few gain inputs that other gains feed, e.g. the
    loop-break entries): every product with it is kept to those rows (``*_delta`` arrays of
    shape (nw, rows, ...)), so no (nw, m, ...) array is copied.

    Parameters
    ----------
    grid : GridResponses
    gamma : ndarray, shape (m,)
        Gain-use values with the opened uses set to zero.
    """

    def __init__(self, grid: GridResponses, gamma: np.ndarray):
        self.grid, self.gamma, self.graph = grid, gamma, grid.graph
        rows = self.graph.rows
        self.b_delta = self.delta(grid.z_y)                                    # (nw, r, n_y)
        self.u_v_gamma = grid.u_v * gamma[None, None, :]
        self.u_v_gamma_rows = np.ascontiguousarray(self.u_v_gamma[:, :, rows])
        k_uy = grid.u_y + self.u_v_gamma @ grid.z_y + self.u_v_gamma_rows @ self.b_delta
        n_u = grid.u_v.shape[1]
        self.return_difference = np.eye(n_u)[None] - k_uy @ grid.plant       # L, (nw, n_u, n_u)
        self._columns: dict = {}

    def delta(self, x: np.ndarray) -> np.ndarray:
        """The graph rows of ``Delta x = ((I - C_zv Gamma)^-1 - I) x`` for ``x`` of shape
        (nw, m, k): ``C_zv Gamma x + (C_zv Gamma)^2 x + ...`` (``depth - 1`` terms)."""
        graph, zv = self.graph, self.grid.zv
        gamma_cols = self.gamma[graph.cols][None, :, None]
        term = zv @ (gamma_cols * x[:, graph.cols])
        total = term
        for _ in range(graph.depth - 2):
            fed = np.zeros((x.shape[0], len(graph.cols), x.shape[2]), dtype=complex)
            fed[:, graph.chain_at_cols] = term[:, graph.chain_from_rows]
            term = zv @ (gamma_cols * fed)
            total = total + term
        return total

    def delta_left(self, c: np.ndarray) -> np.ndarray:
        """``c (I - Gamma C_zv)^-1`` for row vectors ``c`` of shape (nw, m), by the finite sum
        (only the graph columns change)."""
        graph, zv = self.graph, self.grid.zv
        gamma_rows = self.gamma[graph.rows][None, :]
        out = c.copy()
        term = c[:, graph.rows]
        for k in range(graph.depth - 1):
            added = ((term * gamma_rows)[:, None, :] @ zv)[:, 0, :]            # on the columns
            out[:, graph.cols] += added
            if k < graph.depth - 2:
                # the next term's rows: the added columns that are Delta rows
                term = np.zeros((c.shape[0], len(graph.rows)), dtype=complex)
                term[:, graph.chain_from_rows] = added[:, graph.chain_at_cols]
        return out

    def column(self, i: int):
        """Closed-loop plant outputs ``y`` (nw, n_y) and gain inputs ``z`` (nw, m) for external
        input ``i``, cached (every output of one input shares them)."""
        hit = self._columns.get(i)
        if hit is None:
            g = self.grid
            z_e, u_e = g.input_column(i)                                        # (nw, m, 1), (nw, n_u, 1)
            a_delta = self.delta(z_e)
            ku = u_e + self.u_v_gamma @ z_e + self.u_v_gamma_rows @ a_delta
            u = np.linalg.solve(self.return_difference, ku)
            y = g.plant @ u
            z = z_e + g.z_y @ y
            z[:, self.graph.rows] += a_delta + self.b_delta @ y
            hit = (y[:, :, 0], z[:, :, 0])
            self._columns[i] = hit
        return hit

    def transfer(self, o: int, i: int, gradient: bool):
        """Closed-loop transfer from external input ``i`` to external output ``o``.

        Returns
        -------
        value : complex ndarray (nw,)
        d_gamma : complex ndarray (nw, m) or None
            ``d value / d gamma`` (all uses; the caller masks the opened ones).
        """
        g = self.grid
        y, z = self.column(i)
        o_v, o_y = g.output_row(o)
        o_v_gamma = o_v * self.gamma[None, :]
        value = g.direct(o, i) + np.einsum("km,km->k", o_v_gamma, z) + np.einsum("ky,ky->k", o_y, y)
        if not gradient:
            return value, None
        k_oy = (o_y + (o_v_gamma[:, None, :] @ g.z_y)[:, 0, :]
                + (o_v_gamma[:, None, self.graph.rows] @ self.b_delta)[:, 0, :])
        t = (k_oy[:, None, :] @ g.plant)[:, 0, :]                                # (nw, n_u)
        s = np.linalg.solve(self.return_difference.transpose(0, 2, 1), t[:, :, None])[:, :, 0]
        c = o_v + (s[:, None, :] @ g.u_v)[:, 0, :]
        return value, self.delta_left(c) * z


__all__ = ["ActuatorLoop", "GainGraph", "GridResponses", "gain_graph_depth", "transfer_pattern"]
