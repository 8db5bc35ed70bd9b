"""The ``result.json`` that ``design run`` writes, and reading it back.

Format (``format_version`` 1)::

    {
      "format": "workbench-result", "format_version": 1,
      "design": {"name": str, "file": str (absolute path of the design YAML),
                 "plant": str (model name or file), "axes": [str, ...]},
      "gains": {name: value, ...},                 # every gain, free, fixed and tied
      "free_gains": [name, ...], "fixed_gains": [name, ...], "tied_gains": {name: "expr"},
      "initial_gains": {name: value}, "initial_gains_source": "yaml" | "heuristic" | "result",
      "specs": [ {"name": "StbMgG1", "axis": "roll", "type": "hard", "key": "StbMgG1.roll",
                  "raw": {...} | float, "normalized": float, "level": 1 | 2 | 3,
                  "margin": float, "provenance": str, "gradient_method": str}, ... ],
      "stages": [ {"stage": "hard" | "soft" | "summed", "status": str, "iterations": int,
                   "evaluations": int, "wall_time_s": float, "worst_history": [float],
                   "constraint_history": [float | null], "reached_level1": bool}, ... ],
      "controller": {...},                         # every realised element of the control law per
                                                   # axis (Architecture.controller_elements)
      "success": bool, "message": str, "failing": {spec key: normalized},
      "timings": {"setup_s": float, "optimize_s": float, "total_s": float, ...},
                                                   # wall-clock s; design run also writes load_s,
                                                   # initial_s, result_s (optimize.run.run); the
                                                   # report's time is printed, not stored
      "versions": {"workbench": str, "python": str, "numpy": str, "scipy": str,
                   "casadi": str, "control": str, "cvxpy": str}
    }
"""
from __future__ import annotations

import json
import platform
from pathlib import Path
from typing import Any

from workbench.config import atomic_write
from workbench.errors import ConfigError

RESULT_FORMAT = "workbench-result"
RESULT_FORMAT_VERSION = 1


def versions() -> dict[str, str]:
    """Versions of the workbench and of the libraries a result depends on."""
    import casadi
    import control
    import cvxpy
    import numpy
    import scipy

    import workbench

    return {"workbench": workbench.__version__, "python": platform.python_version(),
            "numpy": numpy.__version__, "scipy": scipy.__version__, "casadi": casadi.__version__,
            "control": control.__version__, "cvxpy": cvxpy.__version__}


def write_result(path: str | Path, result: dict[str, Any]) -> Path:
    """Write ``result.json`` atomically (format header added)."""
    payload = {"format": RESULT_FORMAT, "format_version": RESULT_FORMAT_VERSION, **result}
    return atomic_write(path, json.dumps(payload, indent=2, default=_json_default) + "\n")


def read_result(path: str | Path) -> dict[str, Any]:
    """Read a ``result.json`` (or the one inside a result directory).

    Raises
    ------
    ConfigError
        No result there, not a workbench result, or a format version this code does not read.
    """
    path = Path(path)
    if path.is_dir():
        path = path / "result.json"
    if not path.exists():
        raise ConfigError("no result.json here (run `design run DESIGN.yaml` first)", str(path.parent))
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise ConfigError(f"not valid JSON ({exc.msg}, line {exc.lineno})", str(path)) from None
    except UnicodeDecodeError as exc:
        raise ConfigError(f"not UTF-8 text (byte 0x{exc.object[exc.start]:02x} at offset {exc.start})",
                          str(path)) from None
    except OSError as exc:
        raise ConfigError(f"cannot read file ({exc.strerror})", str(path)) from None
    if not isinstance(data, dict) or data.get("format") != RESULT_FORMAT:
        raise ConfigError("not a workbench result file", str(path))
    if not isinstance(data.get("design", {}), dict) or not isinstance(data.get("gains", {}), dict):
        raise ConfigError("not a workbench result file ('design' and 'gains' must be mappings)", str(path))
    if data.get("format_version") != RESULT_FORMAT_VERSION:
        raise ConfigError(f"result format version {data.get('format_version')!r} is not "
                          f"{RESULT_FORMAT_VERSION}; re-run `design run` with this version", str(path))
    return data


def _json_default(obj):
    import numpy as np

    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")
