"""The ACAH spec set on the real architecture (workbench.control.architecture) and its design
files: every spec evaluates with an exact gradient that matches central finite differences."""
import numpy as np
import pytest

from workbench.design import load_design
from workbench.design.spec_sets import load_spec_set, repo_root

from tests.support.toy_analysis import central_difference

DESIGNS = repo_root() / "designs"


def check(spec, analysis):
    res = spec.evaluate(analysis, gradient=True)
    assert res.gradient_method == "exact"
    # 1e-5 of each gain: at 1e-6 the round-off of the eigenvalue specs (scaled by 1/0.001 in
    # their normalization) already shows at the 1e-5 relative level of the comparison
    fd = central_difference(spec, analysis, step=1e-5)
    scale = np.max(np.abs(fd))
    np.testing.assert_allclose(res.gradient, fd, rtol=0, atol=1e-5 * scale if scale > 0 else 1e-12)
    return res


@pytest.fixture(scope="module")
def latdir():
    return load_design(DESIGNS / "lctr_hover_latdir.yaml").architecture.evaluate()


@pytest.fixture(scope="module")
def heave():
    return load_design(DESIGNS / "lctr_hover_heave.yaml").architecture.evaluate()


def test_heave_design_full_acah_set(heave):
    specs = load_spec_set(repo_root() / "specs" / "acah_hover.yaml", axes=heave.axes())
    ids = {s.id for s in specs}
    assert "FreHeH1.heave" in ids and "DstBwG1.heave" in ids and not any(".roll" in i for i in ids)
    for spec in specs:
        check(spec, heave)


@pytest.mark.parametrize("spec_id", ["StbMgG1.roll", "NicMgSt.roll", "DstBwG1.roll", "BnwAtH1.yaw",
                                     "OlpOpG1.yaw", "ModFoG2.roll"])
def test_latdir_design_selected_specs(latdir, spec_id):
    specs = {s.id: s for s in load_spec_set(repo_root() / "specs" / "acah_hover.yaml", axes=latdir.axes())}
    check(specs[spec_id], latdir)


@pytest.mark.slow
def test_latdir_design_full_acah_set(latdir):
    specs = load_spec_set(repo_root() / "specs" / "acah_hover.yaml", axes=latdir.axes())
    for spec in specs:
        check(spec, latdir)
