"""OlpOpG1 with every feedback gain at zero: the broken loop is identically 0 (checked against
the architecture's own loop model through python-control), so the OLOP is at -inf dB and the
spec must grade it Level 1 instead of failing on log(0)."""
import control
import numpy as np

from workbench.design import load_design
from workbench.specs.base import ABSENT_COMPONENT
from workbench.specs.olop import OlpOpG1
from workbench.design.spec_sets import repo_root


def test_zero_feedback_gains_give_level_1():
    arch = load_design(repo_root() / "designs" / "lctr_hover_heave.yaml").architecture
    an = arch.evaluate(np.zeros(len(arch.gain_names)))
    L = arch.loop_model("broken", "heave", np.zeros(len(arch.gain_names))).to_control()
    assert abs(complex(control.evalfr(L, 3j))) == 0.0
    res = OlpOpG1("heave", rate_limit=100.0).evaluate(an, gradient=True)
    assert res.level == 1 and res.normalized == ABSENT_COMPONENT
    assert np.all(res.gradient == 0)
