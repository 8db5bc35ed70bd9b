"""The numbers most sensitive to rounding hold on every OpenBLAS kernel this CPU can run.

A newcomer's machine rounds differently from ours: another CPU makes OpenBLAS (numpy's and
scipy's, built with DYNAMIC_ARCH) pick another kernel. ``OPENBLAS_CORETYPE`` forces a kernel, so
one machine can stand in for several. This runs the pinned spec numbers (derived tolerances) and
the mean-axis eigenvalue matching, the two things that once failed only on other machines, in a
fresh interpreter per kernel. Independent source: the same assertions as on the native kernel;
what this adds is that they do not depend on which kernel rounded.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SENSITIVE = ["tests/specs/test_speed_regression.py", "tests/lti/test_structural.py"]
#: Kernel asked for -> (the /proc/cpuinfo flag it needs, "pni" being SSE3; the name OpenBLAS
#: reports for it): the distinct x86-64 kernels of OpenBLAS's DYNAMIC_ARCH builds (Zen and
#: Cooperlake reuse Haswell and SkylakeX; OpenBLAS 0.3.31 reports Prescott's as Katmai).
KERNELS = {"Prescott": ("pni", ("Prescott", "Katmai")), "Nehalem": ("sse4_2", ("Nehalem",)),
           "Sandybridge": ("avx", ("Sandybridge",)), "Haswell": ("avx2", ("Haswell",)),
           "SkylakeX": ("avx512f", ("SkylakeX",))}


def _openblas_dynamic() -> bool:
    """numpy links an OpenBLAS built with DYNAMIC_ARCH (so OPENBLAS_CORETYPE selects a kernel)."""
    try:
        blas = np.show_config(mode="dicts")["Build Dependencies"]["blas"]
    except Exception:          # numpy < 2 prints only; its wheels are DYNAMIC_ARCH OpenBLAS too
        return "openblas" in str(getattr(np, "__config__", "")).lower()
    return "openblas" in str(blas.get("name", "")).lower() and "DYNAMIC_ARCH" in str(blas.get("openblas configuration", ""))


def _cpu_flags() -> set[str]:
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return set()
    line = next((ln for ln in text.splitlines() if ln.startswith("flags")), "")
    return set(line.split(":", 1)[-1].split())


#: The kernels this machine can run (a kernel its CPU lacks the instructions of would crash).
RUNNABLE = sorted(k for k, (flag, _) in KERNELS.items() if flag in _cpu_flags())


@pytest.mark.slow
def test_numpy_links_a_dynamic_arch_openblas_with_several_runnable_kernels():
    """The wheels pip installs link OpenBLAS built with DYNAMIC_ARCH, and this x86-64 CPU runs
    at least the generic and the SSE4.2 kernels: the comparison below has kernels to compare."""
    assert _openblas_dynamic(), np.show_config(mode="dicts")["Build Dependencies"]["blas"]
    assert {"Prescott", "Nehalem"} <= set(RUNNABLE), RUNNABLE


@pytest.mark.slow
@pytest.mark.parametrize("kernel", RUNNABLE)
def test_sensitive_numbers_hold_on_every_openblas_kernel(kernel):
    """The speed-regression pins and the mean-axis matching pass with ``kernel`` forced."""
    reported = KERNELS[kernel][1]
    env = {**os.environ, "OPENBLAS_CORETYPE": kernel, "OPENBLAS_VERBOSE": "2", "OPENBLAS_NUM_THREADS": "1"}
    # OpenBLAS names its kernel on stderr when it loads (pytest's capture would swallow it)
    probe = subprocess.run([sys.executable, "-c", "import numpy, scipy.linalg"], env=env,
                           capture_output=True, text=True, timeout=120)
    assert any(f"Core: {name}" in probe.stderr for name in reported), f"OpenBLAS did not load the {kernel} kernel: {probe.stderr}"
    proc = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *SENSITIVE],
                          cwd=ROOT, env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-6000:]
