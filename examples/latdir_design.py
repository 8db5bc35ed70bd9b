"""The LCTR2 hover lateral/directional design in Python, end to end.

Loads the design file of the Quick start (the published multi-body model, Eqn 5.34, with
structural feedback), evaluates every Table 6.1 spec at the file's initial gains, optimises the
gains (hard -> soft -> summed), writes ``result.json`` and the HTML report. About 15 s.

    python examples/latdir_design.py [OUT_DIR]
"""
import sys
from pathlib import Path

import workbench

ROOT = Path(__file__).resolve().parents[1]
out = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "reports" / "example_latdir"

design = workbench.load_design(ROOT / "designs" / "lctr_hover_latdir.yaml")
before = design.evaluate()                       # every spec at the initial gains
print(f"{design.name}: {len(design.specs)} specs, {sum(v > 0 for v in before.values)} not Level 1 at the start")
folder, result = workbench.run(design, out)      # optimise, write result.json
report = workbench.write_report([folder])        # self-contained HTML
failing = [s["key"] for s in result["specs"] if s["type"] in ("hard", "soft") and s["level"] > 1]
print(f"gains {result['gains']}")
print(f"hard/soft specs not Level 1: {failing or 'none'}; report: {report}")
