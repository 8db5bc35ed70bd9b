"""CETI turbulence as a time series, and how long a record its RMS needs.

The design's turbulence filters (``architecture.turbulence``, Sec. 6.5; the same filters the RMS
spec RmsAcG1 integrates) are driven by one unit white noise ``n(t)`` entering at the actuators.
In time the noise is a sequence of independent normal samples held over each internal step
``h`` (zero-order hold) with variance ``1/h``: its two-sided spectral density is then
``sinc^2(f h)``, 1 at low frequency as the spec's ``input_psd = 1`` (``E[n(t) n(t+s)] =
delta(s)``), and flat within 0.1 % up to 100 rad/s at the default 1 ms step. A seed fixes the
sequence, so designs replayed with the same seed, duration and rates see identical turbulence.

Statistical error of a record's RMS (:func:`rms_relative_error`): for a Gaussian signal with
one-sided spectral density ``G(f)``, the mean square of a record of ``T`` s has variance
``(1/T) int G^2 df`` (Bendat & Piersol, *Random Data*, Sec. 8.2); with the spec's convention
``G = 2 |H|^2`` per Hz, ``sigma^2 = (1/pi) int |H|^2 dw`` and the variance of the mean square
is ``(2/pi) int |H|^4 dw / T``. The RMS's relative error is half the mean square's:
``e = sqrt((2/pi) int |H|^4 dw / T) / (2 sigma^2)``, so a record of
``T = (2/pi) int |H|^4 dw / (2 e sigma^2)^2`` s gives relative error ``e``
(:func:`record_length`). For the heave design's wing-root strain over RmsAcG1's 1-100 rad/s
band (initial gains), a 60 s record has 5.9 % and a 600 s record 1.9 %; 5 % takes 82 s of
record and 1 % 34 min (``simulation.json`` states the expected error of each run).
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["turbulence_noise", "rms_relative_error", "record_length"]


def turbulence_noise(seed: int, step: float, count: int, scale: float = 1.0) -> np.ndarray:
    """Unit-intensity white noise held over steps of ``step`` s (module docstring), seeded.

    Parameters
    ----------
    seed : int
        numpy ``default_rng`` seed.
    step : float
        s.
    count : int
        Samples.
    scale : float
        Multiplies the noise (its intensity is ``scale**2``).
    """
    return np.random.default_rng(int(seed)).standard_normal(count) * (scale / math.sqrt(step))


def _moments(w, H) -> tuple[float, float]:
    """``(1/pi) int |H|^2 dw`` and ``(2/pi) int |H|^4 dw`` by the trapezoidal rule."""
    p = np.abs(np.asarray(H)) ** 2
    return float(np.trapezoid(p, w) / math.pi), float(2 * np.trapezoid(p ** 2, w) / math.pi)


def rms_relative_error(w, H, duration: float) -> float:
    """Relative standard deviation of the RMS of a record of ``duration`` s.

    Parameters
    ----------
    w : ndarray
        Frequencies over the band the RMS covers, rad/s.
    H : ndarray
        The noise -> signal response at ``w`` (per unit-intensity white noise).
    duration : float
        s.
    """
    var, fourth = _moments(w, H)
    return math.sqrt(fourth / duration) / (2 * var)


def record_length(w, H, relative_error: float) -> float:
    """Record length (s) whose RMS has relative standard deviation ``relative_error``."""
    var, fourth = _moments(w, H)
    return fourth / (2 * relative_error * var) ** 2
