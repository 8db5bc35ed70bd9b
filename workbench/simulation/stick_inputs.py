"""Pilot inputs for a simulation: a recorded stick trace (CSV), a step, a sinusoid.

A :class:`StickTrace` is a time grid and one column per axis, in inches of stick. Between its
samples it is linear (the first-order hold the simulation applies to sticks), before the first
sample and after the last it holds the end values; axes it does not name stay at zero.

Stick CSV (``design simulate --input STICK.csv``): a header row, then numbers. The first column
is the time in s (header ``time`` or ``t``, increasing, not necessarily uniform); every other
column is one stick in inches, named by the axis (``roll``), by the axis' stick (``dlat``, as
the design file's ``stick:`` field) or as the simulation writes it (``roll/stick``). Columns that
name no stick of the design are an error (a misspelt stick would otherwise fly as zero).
"""
from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping

import numpy as np

from workbench.errors import ConfigError

__all__ = ["StickTrace", "read_stick_csv", "step_input", "sine_input", "function_input"]


@dataclass(frozen=True)
class StickTrace:
    """Stick inputs over time, in inches, by axis.

    Attributes
    ----------
    time : ndarray
        Increasing sample times, s.
    values : mapping of str to ndarray
        Per axis, the stick at ``time``, in.
    source : str
        What the trace is (a file, ``step roll 1 in``), for the result's metadata.
    """

    time: np.ndarray
    values: Mapping[str, np.ndarray] = field(default_factory=dict)
    source: str = ""

    def sample(self, axis: str, t: np.ndarray) -> np.ndarray:
        """The stick of ``axis`` at times ``t`` (s): linear between samples, ends held, 0 if absent."""
        v = self.values.get(axis)
        if v is None:
            return np.zeros(len(t))
        return np.interp(t, self.time, v)

    @property
    def duration(self) -> float:
        """Time of the last sample, s."""
        return float(self.time[-1])


def step_input(axis: str, amplitude: float = 1.0) -> StickTrace:
    """A step of ``amplitude`` (in) on ``axis`` at t = 0 (held for any duration)."""
    return StickTrace(np.array([0.0, 1.0]), {axis: np.full(2, float(amplitude))}, f"step {axis} {amplitude:g} in")


def sine_input(axis: str, amplitude: float, frequency: float, duration: float, step: float = 1e-3,
               ramp_cycles: float = 0.0) -> StickTrace:
    """``amplitude sin(frequency t)`` on ``axis`` (in, rad/s), sampled every ``step`` s.

    ``ramp_cycles`` > 0 fades the amplitude in over that many periods (a raised cosine), so the
    start does not excite the loop's transients as a suddenly started sinusoid would.
    """
    t = np.arange(0.0, duration + step / 2, step)
    v = amplitude * np.sin(frequency * t)
    if ramp_cycles > 0:
        t_ramp = ramp_cycles * 2 * math.pi / frequency
        v *= np.where(t < t_ramp, 0.5 - 0.5 * np.cos(math.pi * np.minimum(t / t_ramp, 1.0)), 1.0)
    return StickTrace(t, {axis: v}, f"sine {axis} {amplitude:g} in at {frequency:g} rad/s")


def function_input(axis: str, function: Callable[[np.ndarray], np.ndarray], duration: float,
                   step: float = 1e-3, source: str = "function") -> StickTrace:
    """``function(t)`` (in) on ``axis``, sampled every ``step`` s up to ``duration``."""
    t = np.arange(0.0, duration + step / 2, step)
    return StickTrace(t, {axis: np.asarray(function(t), dtype=float)}, source)


def read_stick_csv(path, sticks: Mapping[str, str]) -> StickTrace:
    """Read a stick CSV (module docstring) for a design.

    Parameters
    ----------
    path : path-like
    sticks : mapping
        ``{axis: stick name}`` of the design's axes that take a stick.

    Raises
    ------
    ConfigError
        At the file (and line): unreadable, no time column, a column that names no stick, a
        cell that is not a finite number, times not increasing.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"cannot read stick file ({exc})", str(path)) from None
    rows = [r for r in csv.reader(io.StringIO(text)) if r and any(c.strip() for c in r)]
    if len(rows) < 3:
        raise ConfigError("a stick file needs a header row and at least two rows of numbers", str(path))
    header = [h.strip() for h in rows[0]]
    if header[0].lower() not in ("time", "t", "time_s", "time [s]"):
        raise ConfigError(f"the first column must be the time in s (header 'time'), got {header[0]!r}",
                          f"{path}:1")
    names = {}
    for a, s in sticks.items():
        names.update({a: a, s: a, f"{a}/stick": a})
    columns = []
    for h in header[1:]:
        if h not in names:
            raise ConfigError(f"column {h!r} names no stick of the design (sticks: "
                              f"{', '.join(f'{a} ({s})' for a, s in sticks.items())})", f"{path}:1")
        columns.append(names[h])
    data = np.empty((len(rows) - 1, len(header)))
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise ConfigError(f"{len(row)} cells, the header has {len(header)}", f"{path}:{i}")
        try:
            data[i - 2] = [float(c) for c in row]
        except ValueError:
            raise ConfigError("every cell must be a number", f"{path}:{i}") from None
    if not np.all(np.isfinite(data)):
        raise ConfigError("every cell must be a finite number", str(path))
    t = data[:, 0]
    if np.any(np.diff(t) <= 0):
        line = int(np.flatnonzero(np.diff(t) <= 0)[0]) + 3
        raise ConfigError("times must increase", f"{path}:{line}")
    return StickTrace(t - t[0], {a: data[:, j + 1] for j, a in enumerate(columns)}, str(path))
