"""The linear model every stage of the workbench meets in.

A :class:`LinearModel` is ``xdot = A x + B u``, ``y = C x + D u`` with a name for every state,
input and output (and optionally a unit). It is immutable: every operation returns a new model
and keeps the names, so signals can be picked, reduced and connected by name rather than by index.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any, Iterable, Mapping, Sequence

import numpy as np

from workbench.errors import ModelError, SignalError
from workbench.lti.frequency_response import FrequencyResponder


def _frozen(M) -> np.ndarray:
    arr = np.array(M, dtype=float, copy=True)
    arr.setflags(write=False)
    return arr


def _names(values, kind: str, count: int, where: str) -> tuple[str, ...]:
    if values is None:
        return tuple(f"{kind}{i}" for i in range(count))
    names = tuple(str(v) for v in values)
    if len(names) != count:
        raise ModelError(f"{len(names)} {kind} names given for {count} {kind}s", where)
    seen = set()
    for nm in names:
        if nm in seen:
            raise ModelError(f"duplicate {kind} name {nm!r}", where)
        seen.add(nm)
    return names


@dataclass(frozen=True, eq=False)
class LinearModel:
    """An immutable, named state-space model.

    Parameters
    ----------
    A, B, C, D : array_like
        State-space matrices, shapes (n, n), (n, m), (p, n), (p, m). ``D`` may be omitted (zero).
    states, inputs, outputs : sequence of str, optional
        Names (default ``x0.., u0.., y0..``). Names are unique within each group.
    units : mapping of str to str, optional
        Unit of any named signal (``{"p": "rad/s", "dlat": "in"}``).
    name : str
        Model name, used in messages and reports.
    metadata : mapping, optional
        JSON-serialisable facts about the model (source, flight condition, conventions).

    Raises
    ------
    ModelError
        Inconsistent matrix sizes or names, or non-finite entries.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray | None = None
    states: Sequence[str] | None = None
    inputs: Sequence[str] | None = None
    outputs: Sequence[str] | None = None
    units: Mapping[str, str] | None = None
    name: str = "model"
    metadata: Mapping[str, Any] | None = None
    _responder: Any = field(default=None, init=False, repr=False, compare=False)

    def __post_init__(self):
        where = f"model {self.name!r}"
        A = np.atleast_2d(np.asarray(self.A, dtype=float)) if np.size(self.A) else np.zeros((0, 0))
        n = A.shape[0]
        if A.shape != (n, n):
            raise ModelError(f"A must be square, got shape {A.shape}", where)
        B = np.asarray(self.B, dtype=float)
        C = np.asarray(self.C, dtype=float)
        if B.ndim != 2 or B.shape[0] != n:
            m = B.shape[1] if B.ndim == 2 else (len(self.inputs) if self.inputs is not None else 0)
            if B.size == 0:
                B = np.zeros((n, m))
            else:
                raise ModelError(f"B must have {n} rows (one per state), got shape {B.shape}", where)
        m = B.shape[1]
        if C.ndim != 2 or C.shape[1] != n:
            p = C.shape[0] if C.ndim == 2 else (len(self.outputs) if self.outputs is not None else 0)
            if C.size == 0:
                C = np.zeros((p, n))
            else:
                raise ModelError(f"C must have {n} columns (one per state), got shape {C.shape}", where)
        p = C.shape[0]
        D = np.zeros((p, m)) if self.D is None or np.size(self.D) == 0 else np.asarray(self.D, dtype=float)
        if D.shape != (p, m):
            raise ModelError(f"D must have shape {(p, m)} (outputs x inputs), got {D.shape}", where)
        for label, M in (("A", A), ("B", B), ("C", C), ("D", D)):
            if not np.all(np.isfinite(M)):
                raise ModelError(f"matrix {label} has non-finite entries", where)
        set_ = object.__setattr__
        set_(self, "A", _frozen(A))
        set_(self, "B", _frozen(B))
        set_(self, "C", _frozen(C))
        set_(self, "D", _frozen(D))
        set_(self, "states", _names(self.states, "state", n, where))
        set_(self, "inputs", _names(self.inputs, "input", m, where))
        set_(self, "outputs", _names(self.outputs, "output", p, where))
        set_(self, "units", MappingProxyType(dict(self.units or {})))
        set_(self, "metadata", MappingProxyType(dict(self.metadata or {})))

    # ------------------------------------------------------------------ sizes and names
    @property
    def n_states(self) -> int:
        """Number of states."""
        return self.A.shape[0]

    @property
    def n_inputs(self) -> int:
        """Number of inputs."""
        return self.B.shape[1]

    @property
    def n_outputs(self) -> int:
        """Number of outputs."""
        return self.C.shape[0]

    def _index(self, kind: str, names: Iterable[str] | str) -> list[int]:
        pool = {"state": self.states, "input": self.inputs, "output": self.outputs}[kind]
        if isinstance(names, str):
            names = [names]
        out = []
        for nm in names:
            if nm not in pool:
                raise SignalError(f"no {kind} named {nm!r} (has: {', '.join(pool) or 'none'})",
                                  f"model {self.name!r}")
            out.append(pool.index(nm))
        return out

    def state_index(self, names) -> list[int]:
        """Indices of the named states (``SignalError`` for an unknown name)."""
        return self._index("state", names)

    def input_index(self, names) -> list[int]:
        """Indices of the named inputs (``SignalError`` for an unknown name)."""
        return self._index("input", names)

    def output_index(self, names) -> list[int]:
        """Indices of the named outputs (``SignalError`` for an unknown name)."""
        return self._index("output", names)

    def replace(self, **changes) -> "LinearModel":
        """A copy with some fields changed (matrices, names, units, name, metadata)."""
        fields = dict(A=self.A, B=self.B, C=self.C, D=self.D, states=self.states,
                      inputs=self.inputs, outputs=self.outputs, units=dict(self.units),
                      name=self.name, metadata=dict(self.metadata))
        fields.update(changes)
        return LinearModel(**fields)

    def rename(self, states=None, inputs=None, outputs=None, name=None) -> "LinearModel":
        """A copy with signals renamed through mappings ``{old: new}``."""
        def apply(names, mapping):
            mapping = mapping or {}
            return tuple(mapping.get(nm, nm) for nm in names)
        return self.replace(states=apply(self.states, states), inputs=apply(self.inputs, inputs),
                            outputs=apply(self.outputs, outputs), name=name or self.name)

    def __repr__(self) -> str:
        return (f"LinearModel({self.name!r}: {self.n_states} states, {self.n_inputs} inputs "
                f"[{', '.join(self.inputs)}], {self.n_outputs} outputs [{', '.join(self.outputs)}])")

    # ------------------------------------------------------------------ sub-models
    def select(self, inputs=None, outputs=None) -> "LinearModel":
        """The sub-model from some inputs to some outputs (all states kept).

        Parameters
        ----------
        inputs, outputs : sequence of str, optional
            Names to keep, in the order given; ``None`` keeps all.
        """
        iu = self.input_index(inputs) if inputs is not None else list(range(self.n_inputs))
        iy = self.output_index(outputs) if outputs is not None else list(range(self.n_outputs))
        return self.replace(B=self.B[:, iu], C=self.C[iy, :], D=self.D[np.ix_(iy, iu)],
                            inputs=[self.inputs[i] for i in iu], outputs=[self.outputs[i] for i in iy])

    def truncate(self, keep: Sequence[str]) -> "LinearModel":
        """Keep only the named states, dropping the others and their coupling (no residualisation).

        Parameters
        ----------
        keep : sequence of str
            States to keep, in the order given.
        """
        ix = self.state_index(keep)
        return self.replace(A=self.A[np.ix_(ix, ix)], B=self.B[ix, :], C=self.C[:, ix],
                            states=[self.states[i] for i in ix])

    def drop_ignorable_states(self, names: Sequence[str]) -> "LinearModel":
        """Remove states no other state depends on (e.g. the heading ``psi`` in hover), exactly.

        A state ``x_j`` whose column of ``A`` is zero in the rows of the kept states (no kept
        state's derivative reads it) only integrates the others: with ``x = [x1; x2]``, ``x2``
        the dropped states, ``A12 = 0`` makes ``A`` block lower-triangular, so the kept states
        obey ``x1' = A11 x1 + B1 u`` whatever ``x2`` does and ``eig(A) = eig(A11) + eig(A22)``.
        Removing ``x2`` (a truncation that is exact here, unlike :meth:`truncate` in general)
        keeps every other eigenvalue and every transfer to an output that does not read ``x2``;
        it removes the eigenvalues of ``A22`` (for the heading ``A[psi, psi] = 0``, a marginal
        root that no gain can move and that the left-half-plane spec EigLcG1 would otherwise
        always see). Outputs that read a removed state (a non-zero entry of ``C``) are removed
        too: their transfer would change.

        "Zero" is relative: ``|A[i, j]| <= 1e-12 max(1, max |A|)``.

        Parameters
        ----------
        names : sequence of str
            States to remove (a design file's ``plant.drop_states``).

        Returns
        -------
        LinearModel
            This model without those states and the outputs that read them;
            ``metadata["dropped_states"]`` lists the names.

        Raises
        ------
        ModelError
            ``names`` is not a list of state names, or a kept state's derivative depends on a
            named state (the message names the first such state).
        SignalError
            A named state does not exist.
        """
        if isinstance(names, str) or not all(isinstance(nm, str) for nm in names):
            raise ModelError(f"states to drop must be a list of state names, got {names!r}",
                             f"model {self.name!r}")
        names = list(names)
        drop = self.state_index(names)
        keep = [i for i in range(self.n_states) if i not in drop]
        scale = max(1.0, float(np.max(np.abs(self.A)))) if self.A.size else 1.0
        for j, nm in zip(drop, names):
            coupling = np.abs(self.A[keep, j])
            if coupling.size and coupling.max() > 1e-12 * scale:
                reader = self.states[keep[int(np.argmax(coupling))]]
                raise ModelError(f"state {nm!r} is not ignorable (the derivative of {reader!r} "
                                 f"depends on it, A = {coupling.max():.3g}); only states no other "
                                 "state reads can be removed", f"model {self.name!r}")
        outputs = [k for k in range(self.n_outputs) if not np.any(self.C[k, drop] != 0.0)]
        return self.replace(A=self.A[np.ix_(keep, keep)], B=self.B[keep, :],
                            C=self.C[np.ix_(outputs, keep)], D=self.D[outputs, :],
                            states=[self.states[i] for i in keep],
                            outputs=[self.outputs[k] for k in outputs],
                            metadata={**dict(self.metadata), "dropped_states": names})

    def tie_inputs(self, keep: str, other: str) -> "LinearModel":
        """Input ``other`` tied to input ``keep`` (``u_other = u_keep``), e.g. two nacelles
        driven by one command.

        Substituting ``u_other = u_keep`` in ``B u`` and ``D u`` adds the ``other`` columns of
        ``B`` and ``D`` to the ``keep`` columns; ``other`` is then removed, so the transfer
        from ``keep`` is the sum of the two inputs' transfers and the others are unchanged.

        Parameters
        ----------
        keep : str
            The input that remains and drives both.
        other : str
            The input removed.

        Returns
        -------
        LinearModel
            Same states and outputs, inputs in their order without ``other``.

        Raises
        ------
        SignalError
            An input does not exist.
        ModelError
            ``keep`` and ``other`` are the same input.
        """
        k, o = self.input_index([keep, other])
        if k == o:
            raise ModelError(f"cannot tie input {keep!r} to itself", f"model {self.name!r}")
        B, D = self.B.copy(), self.D.copy()
        B[:, k] += B[:, o]
        D[:, k] += D[:, o]
        cols = [j for j in range(self.n_inputs) if j != o]
        return self.replace(B=B[:, cols], D=D[:, cols], inputs=[self.inputs[j] for j in cols])

    def quasi_static(self, eliminate: Sequence[str]) -> "LinearModel":
        """Static-elastic (quasi-static) reduction: the named states' derivatives set to zero.

        Partitioning ``x = [x1; x2]`` with ``x2`` the eliminated states, ``0 = A21 x1 + A22 x2 + B2 u``
        gives ``x2 = -A22^-1 (A21 x1 + B2 u)`` and (Eqns 5.23-5.24 of the dissertation)::

            A_se = A11 - A12 A22^-1 A21     B_se = B1 - A12 A22^-1 B2
            C_se = C1  - C2  A22^-1 A21     D_se = D  - C2  A22^-1 B2

        so outputs (wing-tip acceleration, strain) are reduced consistently with the states.

        Parameters
        ----------
        eliminate : sequence of str
            States to eliminate (for a flexible model, each mode's displacement and rate).

        Raises
        ------
        SignalError
            A named state does not exist.
        ModelError
            ``A22`` is singular (an eliminated state has no static equilibrium, e.g. a rigid mode).
        """
        i2 = self.state_index(eliminate)
        i1 = [i for i in range(self.n_states) if i not in i2]
        A, B, C, D = self.A, self.B, self.C, self.D
        A22 = A[np.ix_(i2, i2)]
        if np.linalg.cond(A22) > 1e13:
            raise ModelError(f"cannot eliminate {list(eliminate)}: their block of A is singular "
                             "(no static equilibrium)", f"model {self.name!r}")
        S_A = np.linalg.solve(A22, A[np.ix_(i2, i1)])
        S_B = np.linalg.solve(A22, B[i2, :])
        A12, C2 = A[np.ix_(i1, i2)], C[:, i2]
        return self.replace(A=A[np.ix_(i1, i1)] - A12 @ S_A, B=B[i1, :] - A12 @ S_B,
                            C=C[:, i1] - C2 @ S_A, D=D - C2 @ S_B,
                            states=[self.states[i] for i in i1],
                            name=f"{self.name} (quasi-static)")

    def add_outputs(self, names: Sequence[str], C, D=None, units: Mapping[str, str] | None = None
                    ) -> "LinearModel":
        """A copy with extra output rows ``y_new = C x + D u`` appended.

        Parameters
        ----------
        names : sequence of str
            The new outputs (none: the model unchanged).
        C : array_like, shape (len(names), n_states)
            Their state rows.
        D : array_like, shape (len(names), n_inputs), optional
            Their input rows (default zero).
        units : mapping, optional
            Units of the new outputs.

        Raises
        ------
        ModelError
            ``C`` or ``D`` does not have one row per name and one column per state or input.
        """
        names = list(names)
        shapes = {"C": (len(names), self.n_states), "D": (len(names), self.n_inputs)}
        rows = {"C": C, "D": np.zeros(shapes["D"]) if D is None else D}
        for key, value in rows.items():
            value = np.asarray(value, dtype=float)
            if value.size != shapes[key][0] * shapes[key][1] or (value.ndim == 2 and value.shape != shapes[key]):
                raise ModelError(f"{key} of the added outputs has shape {value.shape}, expected {shapes[key]} "
                                 f"(one row per output, one column per {'state' if key == 'C' else 'input'})",
                                 f"model {self.name!r}")
            rows[key] = value.reshape(shapes[key])
        C, D = rows["C"], rows["D"]
        return self.replace(C=np.vstack([self.C, C]), D=np.vstack([self.D, D]),
                            outputs=list(self.outputs) + list(names),
                            units={**self.units, **(units or {})})

    def state_derivative_outputs(self, states: Sequence[str], suffix: str = "_dot") -> "LinearModel":
        """A copy with the derivatives of some states as outputs (rows of ``A`` and ``B``)."""
        ix = self.state_index(states)
        return self.add_outputs([self.states[i] + suffix for i in ix], self.A[ix, :], self.B[ix, :])

    # ------------------------------------------------------------------ interconnection
    def append(self, *others: "LinearModel", name: str | None = None) -> "LinearModel":
        """Block-diagonal combination: this model and ``others`` side by side, no connection.

        One block-diagonal assembly for any number of models (appending pairwise would copy the
        growing matrices once per model).

        Parameters
        ----------
        *others : LinearModel
            Models placed after this one, in order.
        name : str, optional
            Name of the result (default the names joined by ``+``).

        Raises
        ------
        ModelError
            Two of the models share a state, input or output name.
        """
        models = (self, *others)

        def diagonal(blocks, rows, columns):
            out = np.zeros((sum(rows), sum(columns)))
            r = c = 0
            for block, nr, nc in zip(blocks, rows, columns):
                out[r:r + nr, c:c + nc] = block
                r, c = r + nr, c + nc
            return out

        n = [m.n_states for m in models]
        m_in = [m.n_inputs for m in models]
        p_out = [m.n_outputs for m in models]
        units = {}
        for m in models:
            units.update(m.units)
        return LinearModel(diagonal([m.A for m in models], n, n), diagonal([m.B for m in models], n, m_in),
                           diagonal([m.C for m in models], p_out, n),
                           diagonal([m.D for m in models], p_out, m_in),
                           states=sum((m.states for m in models), ()),
                           inputs=sum((m.inputs for m in models), ()),
                           outputs=sum((m.outputs for m in models), ()),
                           units=units, name=name or "+".join(m.name for m in models),
                           metadata=dict(self.metadata))

    def connect(self, connections: Sequence[tuple[str, str, float] | tuple[str, str]],
                inputs: Sequence[str] | None = None, outputs: Sequence[str] | None = None,
                name: str | None = None) -> "LinearModel":
        """Close connections from outputs to inputs of this (usually appended) model.

        Each connection ``(output, input[, gain])`` adds ``gain * y[output]`` to ``u[input]``;
        the external inputs then enter in addition: ``u = K y + v``. With ``y = C x + D u`` the
        closed loop is ``u = (I - K D)^-1 (K C x + v)``.

        Parameters
        ----------
        connections : sequence of tuples
            ``(output_name, input_name)`` or ``(output_name, input_name, gain)``.
        inputs, outputs : sequence of str, optional
            External inputs and outputs kept (default: all).
        name : str, optional
            Name of the result.

        Raises
        ------
        ModelError
            The connection forms an algebraic loop with no solution (``I - K D`` singular).
        """
        K = np.zeros((self.n_inputs, self.n_outputs))
        for conn in connections:
            out_name, in_name = conn[0], conn[1]
            gain = float(conn[2]) if len(conn) > 2 else 1.0
            K[self.input_index(in_name)[0], self.output_index(out_name)[0]] += gain
        M = np.eye(self.n_inputs) - K @ self.D
        # solvability, not raw conditioning: equilibrate rows and columns first, so a loop whose
        # signals merely have very different units (a torque gain of 1e6 lbf ft/rad) passes
        r = 1.0 / np.maximum(np.max(np.abs(M), axis=1), 1e-300)
        c = 1.0 / np.maximum(np.max(np.abs(M * r[:, None]), axis=0), 1e-300)
        if np.linalg.cond(M * r[:, None] * c[None, :]) > 1e12:
            raise ModelError("connection forms a singular algebraic loop (I - K D is singular)",
                             f"model {self.name!r}")
        Minv = np.linalg.inv(M)
        A = self.A + self.B @ Minv @ K @ self.C
        B = self.B @ Minv
        C = self.C + self.D @ Minv @ K @ self.C
        D = self.D @ Minv
        full = self.replace(A=A, B=B, C=C, D=D, name=name or self.name)
        return full.select(inputs=inputs, outputs=outputs)

    def series(self, other: "LinearModel", name: str | None = None) -> "LinearModel":
        """``other`` after ``self``: each input of ``other`` is fed by the output of ``self``
        with the same name; the result has ``self``'s inputs and ``other``'s outputs.

        Raises
        ------
        SignalError
            An input of ``other`` has no output of ``self`` with its name.
        """
        missing = [u for u in other.inputs if u not in self.outputs]
        if missing:
            raise SignalError(f"inputs {missing} of {other.name!r} are not outputs of {self.name!r}",
                              f"model {self.name!r}")
        iy = self.output_index(other.inputs)
        C1, D1 = self.C[iy, :], self.D[iy, :]
        n1, n2 = self.n_states, other.n_states
        A = np.block([[self.A, np.zeros((n1, n2))], [other.B @ C1, other.A]])
        B = np.vstack([self.B, other.B @ D1])
        C = np.hstack([other.D @ C1, other.C])
        D = other.D @ D1
        return LinearModel(A, B, C, D, states=self.states + other.states, inputs=self.inputs,
                           outputs=other.outputs, units={**self.units, **other.units},
                           name=name or f"{other.name}*{self.name}", metadata=dict(self.metadata))

    def feedback(self, other: "LinearModel | None" = None, sign: float = -1.0,
                 name: str | None = None) -> "LinearModel":
        """Close a feedback loop around ``self``.

        ``other`` (default: unit gain) takes ``self``'s outputs by name and returns signals added,
        times ``sign``, to ``self``'s inputs of the same names: ``u = v + sign * other(y)``.
        Negative feedback is ``sign=-1``. The result has ``self``'s inputs and outputs.
        """
        if other is None:
            common = [nm for nm in self.inputs if nm in self.outputs]
            if not common:
                raise SignalError("unit feedback needs outputs named like inputs", f"model {self.name!r}")
            return self.connect([(nm, nm, sign) for nm in common], name=name)
        missing = [u for u in other.inputs if u not in self.outputs]
        missing += [y for y in other.outputs if y not in self.inputs]
        if missing:
            raise SignalError(f"feedback signals {missing} do not match {self.name!r}",
                              f"model {other.name!r}")
        fb = other.rename(inputs={u: f"__fb_in__{u}" for u in other.inputs},
                          outputs={y: f"__fb_out__{y}" for y in other.outputs},
                          states={x: f"__fb__{x}" for x in other.states})
        joined = self.append(fb)
        conns = [(u, f"__fb_in__{u}", 1.0) for u in other.inputs]
        conns += [(f"__fb_out__{y}", y, sign) for y in other.outputs]
        closed = joined.connect(conns, inputs=self.inputs, outputs=self.outputs, name=name or self.name)
        return closed.rename(states={f"__fb__{x}": f"{other.name}.{x}" for x in other.states})

    # ------------------------------------------------------------------ analysis
    def eig(self) -> np.ndarray:
        """Eigenvalues of ``A`` (rad/s), sorted by frequency then real part."""
        lam = np.linalg.eigvals(self.A)
        order = np.lexsort((lam.imag, lam.real, np.abs(lam)))
        return lam[order]

    def modes(self, n_dominant: int = 3):
        """Modes of the model as a table.

        Each row is one eigenvalue (complex pairs once, by their positive-frequency member):
        ``real`` and ``imag`` (rad/s), ``frequency`` (natural frequency ``|lambda|``, rad/s),
        ``damping`` (``-Re(lambda)/|lambda|``; 1 for a stable real root, -1 unstable) and
        ``dominant``: the states with the largest participation factors ``|w_i v_i|`` (left
        times right eigenvector, unit-free), most participating first, with their share.

        Parameters
        ----------
        n_dominant : int
            How many dominant states to list per mode.

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd
        import scipy.linalg as sla

        lam, W, V = sla.eig(self.A, left=True, right=True)
        rows = []
        for k, lk in enumerate(lam):
            if lk.imag < -1e-12 * max(1.0, abs(lk)):
                continue
            part = np.abs(W[:, k].conj() * V[:, k])
            part = part / part.sum() if part.sum() > 0 else part
            top = np.argsort(-part)[:n_dominant]
            wn = abs(lk)
            rows.append({
                "real": lk.real, "imag": abs(lk.imag), "frequency": wn,
                "damping": (-lk.real / wn) if wn > 0 else 0.0,
                "dominant": ", ".join(f"{self.states[i]} ({part[i]:.2f})" for i in top if part[i] > 0.01),
            })
        frame = pd.DataFrame(rows, columns=["real", "imag", "frequency", "damping", "dominant"])
        return frame.sort_values(["frequency", "real"], ignore_index=True)

    def freqresp(self, w, inputs=None, outputs=None, method: str = "auto") -> np.ndarray:
        """Frequency response ``C (jw I - A)^-1 B + D``.

        The factorisation (eigen- or Schur, chosen and verified per model) is made once and
        kept (:meth:`responder`: sub-blocks by position, the exact frequency derivative).

        Parameters
        ----------
        w : array_like
            Frequencies, rad/s.
        inputs, outputs : sequence of str, optional
            Restrict to these signals (in the order given).
        method : {"auto", "modal", "schur", "direct"}
            Evaluation method.

        Returns
        -------
        ndarray, complex, shape (len(w), n_outputs, n_inputs)
        """
        model = self if inputs is None and outputs is None else self.select(inputs, outputs)
        if method == "auto":
            return model.responder().evaluate(w)
        return FrequencyResponder(model.A, model.B, model.C, model.D, method).evaluate(w)

    def responder(self) -> FrequencyResponder:
        """This model's kept :class:`~workbench.lti.frequency_response.FrequencyResponder` (its
        ``evaluate(w, rows, cols, derivative)``: a block, or d/dw, with no new factorisation)."""
        if self._responder is None:
            object.__setattr__(self, "_responder", FrequencyResponder(self.A, self.B, self.C, self.D))
        return self._responder

    def dcgain(self) -> np.ndarray:
        """Steady-state gain ``D - C A^-1 B`` (outputs x inputs)."""
        return self.D - self.C @ np.linalg.solve(self.A, self.B)

    def is_stable(self, tol: float = 0.0) -> bool:
        """True when every eigenvalue has real part below ``tol``."""
        return bool(np.all(np.linalg.eigvals(self.A).real < tol)) if self.n_states else True

    # ------------------------------------------------------------------ conversion and storage
    def to_control(self, dot_replacement: str = "/"):
        """The model as a python-control ``StateSpace`` with the same signal names.

        python-control forbids ``.`` in signal names (it reserves it for ``system.signal``
        references), while the aircraft models name their signals ``body.signal``
        (``rotor_right.lambda_0``). Each ``.`` is therefore replaced by ``dot_replacement``;
        :meth:`from_control` with the same argument restores the names.

        Parameters
        ----------
        dot_replacement : str
            Text written in place of each ``.`` of a state, input or output name.

        Raises
        ------
        SignalError
            ``dot_replacement`` contains ``.``, or the replacement makes two names equal.
        """
        import control

        if "." in dot_replacement:
            raise SignalError(f"to_control: dot_replacement {dot_replacement!r} contains '.'",
                              location=f"model {self.name}")
        labels = {}
        for kind, names in (("states", self.states), ("inputs", self.inputs),
                            ("outputs", self.outputs)):
            mapped = [n.replace(".", dot_replacement) for n in names]
            clash = sorted({m for m in mapped if mapped.count(m) > 1})
            if clash:
                raise SignalError(f"to_control: replacing '.' by {dot_replacement!r} makes the "
                                  f"{kind} names {clash} ambiguous", location=f"model {self.name}")
            labels[kind] = mapped
        return control.ss(self.A, self.B, self.C, self.D, **labels,
                          name=_control_name(self.name))

    @classmethod
    def from_control(cls, sys, name: str | None = None, units=None, metadata=None,
                     dot_replacement: str | None = None) -> "LinearModel":
        """Build from a python-control ``StateSpace`` (or anything ``control.ss`` accepts),
        keeping its signal names.

        Parameters
        ----------
        dot_replacement : str, optional
            If given, each occurrence in a signal name is turned back into ``.`` (the inverse
            of :meth:`to_control`).
        """
        import control

        sys = control.ss(sys)

        def restore(names):
            if not dot_replacement:
                return list(names)
            return [n.replace(dot_replacement, ".") for n in names]

        return cls(sys.A, sys.B, sys.C, sys.D, states=restore(sys.state_labels),
                   inputs=restore(sys.input_labels), outputs=restore(sys.output_labels),
                   name=name or sys.name, units=units, metadata=metadata)

    def save(self, path) -> Path:
        """Save as ``.npz`` (matrices, names, units and metadata as JSON), written atomically."""
        import io

        from workbench.config import atomic_write

        buf = io.BytesIO()
        np.savez(buf, A=self.A, B=self.B, C=self.C, D=self.D,
                 states=np.array(self.states, dtype=str), inputs=np.array(self.inputs, dtype=str),
                 outputs=np.array(self.outputs, dtype=str),
                 info=np.array(json.dumps({"name": self.name, "units": dict(self.units),
                                           "metadata": dict(self.metadata)})))
        return atomic_write(path, buf.getvalue())

    @classmethod
    def load(cls, path) -> "LinearModel":
        """Load a model written by :meth:`save`.

        Raises
        ------
        ModelError
            The file is missing or is not a workbench model file.
        """
        path = Path(path)
        try:
            with np.load(path, allow_pickle=False) as data:
                info = json.loads(str(data["info"]))
                return cls(data["A"], data["B"], data["C"], data["D"],
                           states=[str(s) for s in data["states"]], inputs=[str(s) for s in data["inputs"]],
                           outputs=[str(s) for s in data["outputs"]], units=info.get("units"),
                           name=info.get("name", path.stem), metadata=info.get("metadata"))
        except (OSError, KeyError, ValueError) as exc:
            raise ModelError(f"not a readable workbench model file ({exc})", str(path)) from None

    def to_mat(self, path) -> Path:
        """Save for MATLAB, written atomically: A, B, C, D, the names and units as cell arrays
        (the layout of :func:`workbench.lti.model_files.write_mat`, which this calls)."""
        # model_files imports this module, so the one .mat writer is imported when used
        from workbench.lti.model_files import write_mat

        return write_mat(self, path)


def _control_name(name: str) -> str:
    # python-control system names may not contain spaces or dots in some versions' checks
    return "".join(ch if ch.isalnum() or ch in "_-" else "_" for ch in name) or "model"
