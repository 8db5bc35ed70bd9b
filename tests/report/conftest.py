"""Result directories of the real lat/dir and heave designs for the report tests.

The lat/dir result comes from ``design run`` on ``designs/lctr_hover_latdir.yaml`` (a short run:
the report is tested, not the optimiser); the comparison designs are the same design at other
gains, their spec entries re-evaluated by the design itself.
"""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
LATDIR = REPO / "designs" / "lctr_hover_latdir.yaml"
HEAVE = REPO / "designs" / "lctr_hover_heave.yaml"


def _run(design: Path, out: Path) -> Path:
    from workbench.cli import main

    code = main(["run", str(design), "--out", str(out), "--quiet", "--max-iter", "2"])
    assert code in (0, None, 1), f"design run exited {code}"
    assert (out / "result.json").exists()
    return out


def _regain(src: Path, dst: Path, factors: dict[str, float]) -> Path:
    """Copy a result directory with some gains scaled, its spec entries re-evaluated."""
    from workbench.design import load_design
    from workbench.report.data import spec_results

    shutil.copytree(src, dst)
    result = json.loads((dst / "result.json").read_text())
    design = load_design(result["design"]["file"])
    gains = {k: v * factors.get(k, 1.0) for k, v in result["gains"].items()}
    by_key = {s["key"]: s for s in result["specs"]}
    for spec, res in spec_results(design, gains):
        entry = by_key.get(spec.id)
        if entry is not None:
            entry.update(raw=res.raw, normalized=res.normalized, level=res.level)
    result["gains"] = gains
    from workbench.optimize.result import write_result

    result.pop("format"), result.pop("format_version")
    write_result(dst / "result.json", result)
    (dst / "report.html").unlink(missing_ok=True)
    return dst


@pytest.fixture(scope="session")
def latdir_result(tmp_path_factory) -> Path:
    return _run(LATDIR, tmp_path_factory.mktemp("latdir") / "lctr_hover_latdir")


@pytest.fixture(scope="session")
def heave_result(tmp_path_factory) -> Path:
    return _run(HEAVE, tmp_path_factory.mktemp("heave") / "lctr_hover_heave")


@pytest.fixture(scope="session")
def three_results(latdir_result, tmp_path_factory) -> list[Path]:
    base = tmp_path_factory.mktemp("compare")
    return [latdir_result,
            _regain(latdir_result, base / "softer", {"K_phi": 0.8, "K_r": 0.8}),
            _regain(latdir_result, base / "structural", {"K_str_roll": 2.0, "K_str_yaw": 2.0})]
