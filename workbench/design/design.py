"""A design: plant + architecture + specification set + optimiser settings, from one YAML file.

:class:`Design` is what ``design run``, ``design evaluate``, ``design dmo`` and the report share
(:func:`load_design` is the one way to make one from a file). It builds the plant from the
file's typed :class:`~workbench.design.design_file.DesignFile`, the architecture
(``workbench.control``) and the spec set (``workbench.specs``), and evaluates every spec's
normalized value and exact gradient at a free-gain vector, caching the last evaluations (the
optimiser's line search and its gradient step ask for the same point twice).
"""
from __future__ import annotations

import json
import time
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from workbench.control.architecture import Architecture
from workbench.control.gains import gain_table
from workbench.design.design_file import DesignFile, read_design_file
from workbench.design.spec_sets import load_spec_set
from workbench.errors import ConfigError, SpecError
from workbench.specs.lockstep import evaluate_specs


@dataclass
class Evaluation:
    """Every spec at one free-gain vector.

    Attributes
    ----------
    x : ndarray
        Free gains.
    results : list of SpecResult
        In the order of ``Design.specs``.
    values : ndarray
        Normalized value of every spec.
    gradients : ndarray or None
        ``d normalized / d free gains``, shape (n_specs, n_free), when asked.
    seconds : float
        Wall time of the evaluation, s.
    """

    x: np.ndarray
    results: list
    values: np.ndarray
    gradients: np.ndarray | None
    seconds: float


def load_design(path, spec_overrides=None) -> "Design":
    """Read a design file and build its plant, architecture and spec set.

    Parameters
    ----------
    path : path-like
        The design YAML (sections ``name``, ``plant``, ``architecture``, ``gains``, ``specs``,
        optional ``optimizer`` and ``dmo``; :mod:`workbench.design.design_file`).
    spec_overrides : mapping, optional
        Extra spec overrides applied after the file's own (``{"RmsAcG1.strain_beam":
        {"level12": 0.01}}``), as a DMO step does.

    Returns
    -------
    Design

    Raises
    ------
    ConfigError, SpecError, ArchitectureError, ModelError
        One located line naming the file, field and problem.
    """
    return Design(read_design_file(path), spec_overrides)


class Design:
    """A design file made live: plant, architecture and spec set, evaluated at gain vectors.

    Parameters
    ----------
    file : DesignFile
        The design file, read (:func:`load_design` reads and builds in one call).
    spec_overrides : mapping, optional
        Extra spec overrides applied after the file's own, as a DMO step does.

    Raises
    ------
    ConfigError, SpecError, ArchitectureError, ModelError
        One located line naming the file, field and problem.
    """

    def __init__(self, file: DesignFile, spec_overrides=None):
        t0 = time.perf_counter()
        self.file = file
        self.path = file.path
        self.name = file.name
        src = str(file.path)
        self.plant = file.plant.load()
        self.architecture = Architecture(self.plant, file.architecture, gain_table(file.gains), name=file.name,
                                         source=src)
        self.specs = ([] if file.specs is None else
                      load_spec_set(file.specs, axes=self.architecture.axes(), overrides=spec_overrides))
        self._check_strain_specs()
        self.spec_ids = [s.id for s in self.specs]
        self.spec_types = [s.type for s in self.specs]
        bounds = self.architecture.gain_bounds
        self.lower, self.upper = bounds[:, 0].copy(), bounds[:, 1].copy()
        for k, name in enumerate(self.gain_names):
            if not (np.isfinite(self.lower[k]) and np.isfinite(self.upper[k])):
                raise ConfigError(f"free gain {name!r} needs finite bounds for the optimiser",
                                  self.architecture.gain_table.where.get(name, src))
        self._cache: OrderedDict = OrderedDict()
        self.setup_seconds = time.perf_counter() - t0

    def _check_strain_specs(self) -> None:
        """A structural-strain spec needs a strain output the architecture analyses: a rigid
        plant has none, and its design should drop the spec rather than fail at evaluation."""
        strains = self.architecture.strain_outputs
        for spec in self.specs:
            if spec.params.get("path") != "turbulence_strain":
                continue
            signal = spec.params.get("signal") or spec.axis
            if signal not in strains:
                raise SpecError(f"spec {spec.id} needs the strain output {signal!r}, which plant "
                                f"{self.plant.name!r} does not have (strain outputs: "
                                f"{', '.join(strains) or 'none'}); remove it with specs.remove: "
                                f"[{spec.id}], or use the rigid-aircraft set specs/acah_hover_rigid.yaml",
                                spec.location)

    # ------------------------------------------------------------------ facts
    @property
    def gain_names(self) -> tuple[str, ...]:
        """Free gains, the optimiser's variables."""
        return self.architecture.gain_names

    @property
    def initial_gains(self) -> np.ndarray:
        """Initial free gains from the file."""
        return self.architecture.initial_gains

    def axes(self) -> tuple[str, ...]:
        """The design's axes."""
        return self.architecture.axes()

    def spec_index(self, spec_id: str) -> int:
        """Index of a spec by ``Name.axis[.variant]`` (``SpecError`` if unknown)."""
        if spec_id in self.spec_ids:
            return self.spec_ids.index(spec_id)
        raise SpecError(f"the design has no spec {spec_id!r} (has: {', '.join(self.spec_ids)})",
                        str(self.path))

    def gains_from_file(self, path) -> np.ndarray:
        """Free-gain vector from a ``result.json`` (``{"gains": {name: value}}``); missing free
        gains keep their initial values.

        Parameters
        ----------
        path : path-like
            A ``result.json``, or the result folder holding one.

        Returns
        -------
        ndarray
            Free gains, in the order of :attr:`gain_names`.

        Raises
        ------
        ConfigError
            The file is unreadable, has no ``gains`` mapping, names a gain that is not free, or
            gives one a value that is not a finite number inside its bounds.
        """
        path = Path(path)
        if path.is_dir():  # a result folder, as design report takes it
            path = path / "result.json"
        try:
            doc = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as exc:
            raise ConfigError(f"cannot read gains file ({exc})", str(path)) from None
        if not isinstance(doc, dict) or not isinstance(doc.get("gains"), dict):
            raise ConfigError('a gains file is JSON {"gains": {name: value}}', str(path))
        return self.architecture.gain_table.free_from_mapping(doc["gains"], source=f"{path}: gains")

    def gains_dict(self, x) -> dict[str, float]:
        """Free gains by name."""
        return dict(zip(self.gain_names, map(float, x)))

    def all_gains(self, x) -> dict[str, float]:
        """Every gain (free, fixed, tied) by name."""
        return self.architecture.gain_table.as_dict(x)

    # ------------------------------------------------------------------ evaluation
    def analysis(self, x=None):
        """The design at free gains ``x`` (default initial), as a ``control.analysis.Analysis``."""
        return self.architecture.evaluate(self.initial_gains if x is None else np.asarray(x, float))

    def evaluate(self, x=None, gradient: bool = False) -> Evaluation:
        """Every spec at free gains ``x``.

        Parameters
        ----------
        x : array_like, optional
            Free gains (default: initial).
        gradient : bool
            Also the exact gradients of the normalized values.

        Returns
        -------
        Evaluation
        """
        x = np.array(self.initial_gains if x is None else x, dtype=float)
        key = (x.tobytes(), gradient)
        hit = self._cache.get(key) or (self._cache.get((x.tobytes(), True)) if not gradient else None)
        if hit is not None:
            return hit
        t0 = time.perf_counter()
        analysis = self.analysis(x)
        # in lockstep: the refinement requests of all specs are answered in batches
        results = evaluate_specs(self.specs, analysis, gradient)
        values = np.array([r.normalized for r in results], dtype=float)
        grads = np.array([r.gradient for r in results], dtype=float) if gradient else None
        ev = Evaluation(x, results, values, grads, time.perf_counter() - t0)
        self._cache[key] = ev
        while len(self._cache) > 8:
            self._cache.popitem(last=False)
        return ev

    def objective_function(self, finite_difference: bool = False, step: float = 1e-6):
        """``x -> (normalized values, gradients)`` for the optimiser.

        Parameters
        ----------
        finite_difference : bool
            Central finite differences of every spec instead of the exact gradients (for the
            benchmark that measures what the exact derivatives buy).
        step : float
            Relative finite-difference step (of each gain's range).
        """
        if not finite_difference:
            def evaluate(x):
                ev = self.evaluate(x, gradient=True)
                return ev.values, ev.gradients
            return evaluate

        span = self.upper - self.lower

        def evaluate_fd(x):
            x = np.asarray(x, float)
            base = self.evaluate(x).values
            grads = np.zeros((len(base), len(x)))
            for j in range(len(x)):
                h = step * span[j]
                e = np.zeros(len(x))
                e[j] = h
                grads[:, j] = (self.evaluate(x + e).values - self.evaluate(x - e).values) / (2 * h)
            return base, grads
        return evaluate_fd

    def spec_table(self, evaluation: Evaluation, margins: Sequence[float] | None = None) -> list[dict[str, Any]]:
        """JSON-ready rows: every spec's identity, raw, normalized value and level."""
        rows = []
        for k, (spec, res) in enumerate(zip(self.specs, evaluation.results)):
            rows.append({"key": spec.id, "name": spec.name, "axis": spec.axis, "variant": spec.variant,
                         "type": spec.type, "raw": _plain(res.raw), "normalized": float(res.normalized),
                         "level": int(res.level),
                         "margin": float(margins[k]) if margins is not None else 0.0,
                         "provenance": spec.provenance, "gradient_method": res.gradient_method})
        return rows


def _plain(value):
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, (np.floating, float)):
        v = float(value)
        return v if np.isfinite(v) else None
    if isinstance(value, np.integer):
        return int(value)
    return value
