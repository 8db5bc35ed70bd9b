"""Autospectra of simulated or recorded signals, band RMS, and the pilot cut-off frequency.

Autospectrum (:func:`autospectrum`): Welch's method, ``scipy.signal.welch``: the record is cut
into segments of ``segment`` s (default: the longer of 20 s and a quarter of the record, at most
the record), 50 % overlapped, each detrended by its mean and Hann-windowed, their periodograms
averaged; a 60 s record at 20 s segments averages 5 segments (about 10 degrees of freedom
per frequency). The result is one-sided and returned per rad/s, ``G_xx(w)`` with
``int_0^inf G_xx dw = mean square`` (as CIFER's autospectra are plotted against rad/s, Ch. 7).

Band RMS (:func:`band_rms`): ``sqrt(int_{w1}^{w2} G_xx dw)``, the time-domain counterpart of
the RMS spec's Eqn 6.8 over the same band (RmsAcG1 integrates 1-100 rad/s).

Pilot cut-off frequency (:func:`pilot_cutoff`, Sec. 7.6, Ref. 97): "the frequency which
captures 50 % of the area under the [stick autospectrum]". The area is taken on a linear
frequency axis from the lowest resolved frequency above zero to an upper frequency the text
does not state; we use 10 rad/s (:data:`CUTOFF_UPPER_FREQUENCY`): the band of manual control
(pilot crossover below about 5 rad/s, the neuromuscular limit near 10 rad/s), above which stick
content is remnant and biodynamic feedthrough at the structural modes rather than piloting
(Fig. 7.2's stick autospectra fall away by 10 rad/s; Fig. 7.10's cut-offs all lie below 2 rad/s).
"""
from __future__ import annotations

import math

import numpy as np
import scipy.signal

from workbench.errors import SignalError

__all__ = ["autospectrum", "band_rms", "pilot_cutoff", "CUTOFF_UPPER_FREQUENCY", "DEFAULT_SEGMENT"]

#: Upper integration frequency of the pilot cut-off, rad/s (module docstring).
CUTOFF_UPPER_FREQUENCY = 10.0
#: Default Welch segment, s (resolution 2 pi / 20 = 0.31 rad/s).
DEFAULT_SEGMENT = 20.0


def autospectrum(x, sample_rate: float, segment: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """One-sided autospectrum of ``x`` by Welch's method (module docstring).

    Parameters
    ----------
    x : array_like
        Uniformly sampled signal.
    sample_rate : float
        Hz.
    segment : float, optional
        Segment length, s.

    Returns
    -------
    (w, G) : ndarray, ndarray
        Frequencies (rad/s) and the autospectrum (signal units^2 per rad/s).

    Raises
    ------
    SignalError
        Fewer than 16 samples, or a segment shorter than 16 samples.
    """
    x = np.asarray(x, dtype=float)
    if x.size < 16:
        raise SignalError(f"a spectrum needs at least 16 samples, got {x.size}", "autospectrum")
    record = x.size / sample_rate
    seg = min(record, max(DEFAULT_SEGMENT, record / 4)) if segment is None else min(float(segment), record)
    n = int(round(seg * sample_rate))
    if n < 16:
        raise SignalError(f"segment of {seg:g} s is shorter than 16 samples", "autospectrum")
    f, G = scipy.signal.welch(x, fs=sample_rate, window="hann", nperseg=n, noverlap=n // 2, detrend="constant",
                              scaling="density", return_onesided=True)
    return 2 * math.pi * f, G / (2 * math.pi)


def _band_area(w, G, lo, hi) -> float:
    """``int_lo^hi G dw``, trapezoidal, with the band's ends interpolated."""
    inside = (w > lo) & (w < hi)
    ww = np.concatenate([[lo], w[inside], [hi]])
    gg = np.concatenate([[np.interp(lo, w, G)], G[inside], [np.interp(hi, w, G)]])
    return float(np.trapezoid(gg, ww))


def band_rms(x, sample_rate: float, w_range=(1.0, 100.0), segment: float | None = None) -> float:
    """RMS of ``x`` over the band ``w_range`` (rad/s) from its autospectrum."""
    w, G = autospectrum(x, sample_rate, segment)
    lo, hi = map(float, w_range)
    if not 0 <= lo < hi <= w[-1]:
        raise SignalError(f"band {lo:g}-{hi:g} rad/s is not inside 0-{w[-1]:.4g} rad/s (Nyquist)", "band_rms")
    return math.sqrt(_band_area(w, G, lo, hi))


def pilot_cutoff(w, G, upper: float = CUTOFF_UPPER_FREQUENCY, fraction: float = 0.5) -> float:
    """Frequency (rad/s) below which ``fraction`` of the autospectrum's area up to ``upper`` lies.

    Parameters
    ----------
    w, G : ndarray
        An autospectrum (:func:`autospectrum`), rad/s and units^2/(rad/s).
    upper : float
        Upper integration frequency, rad/s (module docstring).
    fraction : float
        0.5 in Sec. 7.6.

    Returns
    -------
    float
        nan when the spectrum has no area below ``upper``.
    """
    keep = (w > 0) & (w <= upper)
    ww, gg = w[keep], G[keep]
    if ww.size < 2:
        return math.nan
    area = np.concatenate([[0.0], np.cumsum(0.5 * (gg[1:] + gg[:-1]) * np.diff(ww))])
    if not area[-1] > 0:
        return math.nan
    return float(np.interp(fraction * area[-1], area, ww))
