"""Spec sets: Table 6.1 content, design-file sections with overrides, and bad input (one located
line, exit 2)."""
import subprocess
import sys

import pytest

from workbench.config import loads_yaml
from workbench.errors import SpecError, WorkbenchError
from workbench.specs import get_spec_class
from workbench.design.spec_sets import load_spec_set, repo_root

ACAH = repo_root() / "specs" / "acah_hover.yaml"
TRC = repo_root() / "specs" / "trc_hover.yaml"


def by_id(specs):
    return {s.id: s for s in specs}


def test_acah_set_is_table_6_1():
    specs = by_id(load_spec_set(ACAH, axes=["roll", "yaw", "pitch", "heave"]))
    # hard
    for name in ("StbMgG1", "StbMgG2", "NicMgG1", "NicMgSt"):
        for ax in ("roll", "yaw", "pitch", "heave"):
            assert specs[f"{name}.{ax}"].type == "hard"
    assert specs["EigLcG1.all"].type == "hard"
    assert specs["StbMgG1.roll"].params["gm_level12"] == 6.0 and specs["StbMgG1.roll"].params["pm_level12"] == 45.0
    assert specs["StbMgG2.yaw"].params["gm_level12"] == 8.0 and specs["StbMgG2.yaw"].params["pm_level12"] == 60.0
    assert specs["StbMgG1.roll.nostruct"].params["path"] == "broken_nostruct"
    # soft: DRB per axis (Sec. 6.3.4), DRP 5 dB, design crossovers (Sec. 6.3.1)
    assert [specs[f"DstBwG1.{a}"].params["level12"] for a in ("roll", "yaw", "pitch", "heave")] == [0.9, 0.7, 0.5, 1.0]
    assert all(specs[f"DstPkG1.{a}"].params["level12"] == 5.0 for a in ("roll", "yaw", "pitch", "heave"))
    assert specs["CrsMnG2.heave"].params["level12"] == 1.5 and specs["CrsMnG2.roll"].params["level12"] == 2.0
    assert specs["FreHeH1.heave"].type == "soft" and "FreHeH1.roll" not in specs
    assert specs["EigDpG1.band_0_5"].params["band"] == (0.0, 5.0)
    assert specs["EigDpG1.band_5_10"].params["band"] == (5.0, 10.0)
    assert specs["RmsAcG1.strain_beam"].params["w_range"] == (1.0, 100.0)
    # summed and check
    assert specs["CrsLnG1.roll"].type == "summed" and specs["RmsAcG1.roll"].type == "summed"
    assert specs["BnwAtH1.roll"].type == "check" and specs["EigDpG1.band_10_18"].type == "check"
    # every boundary carries a provenance
    for s in specs.values():
        assert s.provenance


def test_axes_filter_keeps_axis_free_specs():
    specs = by_id(load_spec_set(ACAH, axes=["heave"]))
    assert "EigLcG1.all" in specs and "RmsAcG1.strain_beam" in specs
    assert "DstBwG1.heave" in specs and "DstBwG1.roll" not in specs


def test_trc_set_is_one_fifth_of_acah():
    acah = by_id(load_spec_set(ACAH))
    trc = by_id(load_spec_set(TRC))
    assert trc["DstBwG1.lateral_trc"].params["level12"] == pytest.approx(acah["DstBwG1.roll"].params["level12"] / 5)
    assert trc["DstBwG1.longitudinal_trc"].params["level12"] == pytest.approx(acah["DstBwG1.pitch"].params["level12"] / 5)
    assert trc["CrsMnG2.lateral_trc"].params["level12"] == pytest.approx(2.0 / 5)
    assert trc["DstPkG1.lateral_trc"].params["level12"] == acah["DstPkG1.roll"].params["level12"]


def test_design_section_resolves_set_and_overrides(tmp_path):
    design = tmp_path / "designs" / "d.yaml"
    design.parent.mkdir()
    design.write_text(f"""
specs:
  set: {ACAH}
  override:
    DstBwG1.roll: {{level12: 1.2}}
    NicMgG1: {{shape: diamond}}
  remove: [BnwAtH1.yaw]
""")
    from workbench.config import load_yaml
    section = load_yaml(design)["specs"]
    specs = by_id(load_spec_set(section, axes=["roll", "yaw"]))
    assert specs["DstBwG1.roll"].params["level12"] == 1.2
    assert specs["DstBwG1.roll"].parameter_provenance["level12"].startswith(f"set: {design}:")
    assert specs["DstBwG1.yaw"].params["level12"] == 0.7
    assert specs["NicMgG1.roll"].params["shape"] == "diamond" and specs["NicMgG1.yaw"].params["shape"] == "diamond"
    assert "BnwAtH1.yaw" not in specs and "BnwAtH1.roll" in specs


def test_relative_set_path_from_a_design_in_the_repo():
    section = loads_yaml("set: specs/acah_hover.yaml\n", source=str(repo_root() / "designs" / "x.yaml"))
    assert len(load_spec_set(section, axes=["roll"])) > 10


def test_extra_overrides_argument():
    specs = by_id(load_spec_set(ACAH, axes=["roll"], overrides={"StbMgG1.roll": {"type": "soft"}}))
    assert specs["StbMgG1.roll"].type == "soft" and specs["StbMgG1.roll.nostruct"].type == "soft"


BAD = [
    ("specs:\n  - {spec: DstBwG1, axes: [roll]}\n  - {spec: StbMgG9, axis: roll}\n",
     ":3: field specs[1].spec: unknown spec 'StbMgG9'"),
    ("specs:\n  - spec: DstBwG1\n    axes: [roll]\n    per_axis:\n      roll: {level12: 0.5, level23: 0.9}\n",
     ":5: field specs[0].per_axis.roll.level12: DstBwG1: Level 1 outside Level 2"),
    ("specs:\n  - spec: StbMgG1\n    axis: roll\n    parameters:\n      w_range: [10, 1]\n",
     ":5: field specs[0].parameters.w_range: parameter 'w_range': frequency range must satisfy 0 < min < max"),
    ("specs:\n  - spec: NicMgG1\n    axis: roll\n    parameters: {gm_level23: 7.0}\n",
     "Level 1 outside Level 2"),
    ("specs:\n  - spec: StbMgG1\n    axis: roll\n    parameters: {gain_margin: 7.0}\n",
     "unknown parameter 'gain_margin'"),
    ("specs:\n  - {spec: StbMgG1, axis: roll, color: red}\n", "unknown field 'color'"),
]


@pytest.mark.parametrize("text,message", BAD)
def test_bad_spec_set_is_one_located_line(tmp_path, text, message):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(WorkbenchError) as info:
        load_spec_set(path)
    msg = str(info.value)
    assert "\n" not in msg and msg.startswith(str(path))
    assert message in msg


def test_override_matching_nothing_is_located(tmp_path):
    path = tmp_path / "d.yaml"
    path.write_text(f"specs:\n  set: {ACAH}\n  override:\n    DstBwG1.rol: {{level12: 1.0}}\n")
    from workbench.config import load_yaml
    with pytest.raises(SpecError, match=r"d.yaml:4: field specs.override.DstBwG1.rol: override 'DstBwG1.rol' matches no spec"):
        load_spec_set(load_yaml(path)["specs"])


def test_cli_exits_2_on_bad_set(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD[0][0])
    proc = subprocess.run([sys.executable, "-m", "workbench.cli", "specs", "--set", str(path)],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "unknown spec 'StbMgG9'" in lines[0] and "Traceback" not in proc.stderr

def test_cli_lists_a_good_set(capsys):
    from workbench.cli import main
    assert main(["specs", "--set", str(ACAH), "--axes", "roll"]) == 0
    assert "StbMgG1.roll" in capsys.readouterr().out


def test_spec_constructor_rejects_bad_values():
    with pytest.raises(SpecError, match="Level 1 outside Level 2"):
        get_spec_class("DstPkG1")("roll", level12=5.0, level23=3.0)
    with pytest.raises(SpecError, match="spec type"):
        get_spec_class("DstPkG1")("roll", type="sometimes")
    with pytest.raises(SpecError, match="finite number"):
        get_spec_class("DstPkG1")("roll", level12="five")
    with pytest.raises(SpecError, match="unknown spec"):
        get_spec_class("NoSuchSpec")
