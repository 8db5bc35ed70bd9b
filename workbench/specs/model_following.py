"""Model following: ModFoG2, the mismatch cost between the closed-loop command response and the
command model with its equivalent delay.

``J = 20/n sum[(dG_dB)^2 + 0.01745 (dphase_deg)^2]`` ([V] OpenFlightAnalysis ``LoesCost.m``; the
CONDUIT cost) over 0.1–10 rad/s, reduced to 4 rad/s for the flexible-wing cases ([D] Table 6.1
footnote). Paths ``command`` and ``command_model``. Level boundaries not found (hq_boundaries.md):
assumed 50 (Level 1/2) and 200 (Level 2/3), with 30 log-spaced frequencies (assumed).
"""
from __future__ import annotations

from workbench.specs import core
from workbench.specs.base import OneDimensionalSpec, Parameter, register


@register
class ModFoG2(OneDimensionalSpec):
    """Model-following cost, smaller is better."""

    name = "ModFoG2"
    description = "Model following"
    default_type = "soft"
    bigger_is_better = False
    raw_label = "mismatch cost J"
    parameters = {
        "level12": Parameter(50.0, "", "assumed: ModFoG2 boundaries not found", "Level 1/2 cost"),
        "level23": Parameter(200.0, "", "assumed: ModFoG2 boundaries not found", "Level 2/3 cost"),
        "w_range": Parameter((0.1, 10.0), "rad/s", "D: Table 6.1 footnote (10 rad/s; 4 rad/s flexible wing)",
                             "frequency range", "range"),
        "n_points": Parameter(30.0, "", "assumed: CONDUIT's point count not found", "number of frequencies", "count"),
    }

    def value(self, analysis, gradient):
        p = self.params
        H = self.path(analysis, "command", gradient=gradient)
        Hc = self.path(analysis, "command_model", gradient=gradient)
        out = core.model_following_cost(H, Hc, p["w_range"], int(p["n_points"]), gradient=gradient)
        return out["cost"], out.get("cost_gradient"), {"w": out["w"], "curve": out["plot"]["value"],
                                                        "command": out["plot"]["command"]}
