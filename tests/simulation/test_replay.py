"""Replay (Figs 7.3-7.4): one stick trace and one turbulence record through two gain sets.

Independent source: the dissertation's finding (Sec. 7.3.1) that with identical pilot and
turbulence inputs the structural-feedback design differs from the one without "at the
structural frequencies", and nearly not elsewhere. Here the heave design (StrFB) and the same
design with its structural gain at zero (noStrFB) fly a 60 s pilot-like stick trace
(seeded noise through a 1.5 rad/s low-pass, 0.5 in RMS, written as a stick CSV) with seed-4
turbulence through ``design simulate --compare``. Measured (Welch, 20 s segments) strain
autospectrum ratio StrFB/noStrFB: -0.1 dB at 0.3-1 rad/s, +0.6 dB at 1-3, +1.4 dB at 3-6,
-11.3 dB at 8-12 rad/s around the 9.7 rad/s wing beam mode.
"""
import json

import numpy as np
import scipy.signal

from workbench.cli.main import main
from workbench.simulation import autospectrum


def _stick_csv(path):
    rng = np.random.default_rng(3)
    t = np.arange(0, 60.0 + 1e-9, 0.02)
    b, a = scipy.signal.butter(2, 1.5 / (2 * np.pi), fs=50)
    x = scipy.signal.lfilter(b, a, rng.standard_normal(t.size))
    np.savetxt(path, np.column_stack([t, 0.5 * x / np.std(x)]), delimiter=",", header="time,dcol", comments="")


def _mean_db(w, ratio, lo, hi):
    k = (w > lo) & (w < hi)
    return float(np.mean(10 * np.log10(ratio[k])))


def test_replay_differs_only_near_the_wing_mode(tmp_path, capsys):
    _stick_csv(tmp_path / "stick.csv")
    (tmp_path / "StrFB.json").write_text(json.dumps({"gains": {"K_hdot": 0.5, "K_str_heave": -0.03}}))
    (tmp_path / "noStrFB.json").write_text(json.dumps({"gains": {"K_hdot": 0.5, "K_str_heave": 0.0}}))
    out = tmp_path / "out"
    assert main(["simulate", "designs/lctr_hover_heave.yaml", "--compare", str(tmp_path / "noStrFB.json"),
                 str(tmp_path / "StrFB.json"), "--input", str(tmp_path / "stick.csv"), "--turbulence", "4",
                 "--out", str(out)]) == 0
    for f in ("noStrFB/simulation.csv", "StrFB/simulation.json", "comparison.json", "time_histories.png",
              "autospectra.png"):
        assert (out / f).is_file(), f
    data = {k: np.genfromtxt(out / k / "simulation.csv", delimiter=",", names=True, skip_header=0)[1:]
            for k in ("noStrFB", "StrFB")}
    assert np.array_equal(data["noStrFB"]["turbulenceheave"], data["StrFB"]["turbulenceheave"])
    assert np.array_equal(data["noStrFB"]["heavestick"], data["StrFB"]["heavestick"])
    w, g_no = autospectrum(data["noStrFB"]["strainstrain_root_beam"], 100.0)
    _, g_str = autospectrum(data["StrFB"]["strainstrain_root_beam"], 100.0)
    ratio = g_str / g_no
    assert abs(_mean_db(w, ratio, 0.3, 1.0)) < 0.5
    assert abs(_mean_db(w, ratio, 1.0, 6.0)) < 2.0
    assert _mean_db(w, ratio, 8.0, 12.0) < -8.0
    doc = json.loads((out / "StrFB" / "simulation.json").read_text())
    assert doc["spectra"]["sticks"]["heave/stick"]["pilot_cutoff_rad_s"] < 2.0
