"""The design stage: a design file read once into frozen, located objects; one path rule; the
rigid-aircraft spec set and the located error of a strain spec on a plant without strain.

Independent sources: the design file's own text (line numbers of its fields), the full Table 6.1
spec set (``specs/acah_hover.yaml``) that the rigid set must equal minus the structural specs,
and python-control-free closed forms where numbers appear (none are computed here).
"""
from __future__ import annotations

import dataclasses
import shutil
from pathlib import Path

import numpy as np
import pytest

from workbench.design import load_design, load_spec_set, read_design_file, resolve_input_path
from workbench.errors import ConfigError, SpecError
from workbench.lti import LinearModel, write_model

ROOT = Path(__file__).resolve().parents[2]
HEAVE = ROOT / "designs" / "lctr_hover_heave.yaml"
STRUCTURAL = {"RmsAcG1.strain_beam", "EigDpG1.band_10_18"}


def test_design_file_is_typed_frozen_and_located():
    """Every object of the read file is frozen, and an axis field knows its file line."""
    f = read_design_file(HEAVE)
    with pytest.raises(dataclasses.FrozenInstanceError):
        f.name = "other"
    heave = f.architecture.axes[0]
    with pytest.raises(dataclasses.FrozenInstanceError):
        heave.crossover = 3.0
    line = 1 + next(i for i, text in enumerate(HEAVE.read_text().splitlines()) if text.strip().startswith("crossover:"))
    assert heave.at("crossover").startswith(f"{HEAVE}:{line}")
    assert heave.crossover == 1.5 and f.plant.model == "heave_multibody"


def test_the_path_rule_tries_the_design_folder_then_its_parent(tmp_path):
    """``designs/x.yaml`` naming ``models/m.yaml`` finds it in the repository; a file beside the
    design wins over one in the parent."""
    (tmp_path / "designs").mkdir()
    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "m.yaml").write_text("x")
    design = tmp_path / "designs" / "d.yaml"
    assert resolve_input_path("models/m.yaml", design) == tmp_path / "models" / "m.yaml"
    (tmp_path / "designs" / "models").mkdir()
    (tmp_path / "designs" / "models" / "m.yaml").write_text("y")
    assert resolve_input_path("models/m.yaml", design) == tmp_path / "designs" / "models" / "m.yaml"


def test_rigid_set_is_the_full_set_without_the_structural_specs():
    """acah_hover_rigid.yaml = acah_hover.yaml minus the nostruct margins, the strain RMS and the
    structural-band check, with every other spec's parameters and type unchanged."""
    axes = ["roll", "yaw", "pitch", "heave"]
    full = {s.id: s for s in load_spec_set(ROOT / "specs" / "acah_hover.yaml", axes=axes)}
    rigid = {s.id: s for s in load_spec_set(ROOT / "specs" / "acah_hover_rigid.yaml", axes=axes)}
    dropped = set(full) - set(rigid)
    assert set(rigid) <= set(full)
    assert dropped == STRUCTURAL | {f"StbMgG1.{a}.nostruct" for a in axes}
    for key, spec in rigid.items():
        assert spec.params == full[key].params and spec.type == full[key].type, key


def _rigid_design(tmp_path, spec_set):
    """A heave design around a rigid first-order heave model (no strain output)."""
    plant = LinearModel(np.array([[-0.3]]), np.array([[-3.0]]), np.array([[1.0], [-1.0]]), np.zeros((2, 1)),
                        states=["w"], inputs=["dcol"], outputs=["w", "hdot"], name="rigid_heave")
    write_model(plant, tmp_path / "rigid.npz")
    path = tmp_path / f"rigid_{spec_set}"
    path.write_text(f"""name: rigid_heave
plant: {{model: rigid.npz}}
architecture:
  turbulence:
    provenance: "assumed: first-order filter, gain 0.1 in"
    filters: {{heave: {{gain: 0.1, break_frequency: 1.0}}}}
  axes:
    heave:
      stick: dcol
      actuator: dcol
      response: hdot
      crossover: 1.5
      command_model: {{type: heave}}
      inverse: {{type: fit, output: hdot, order: 0, range: [1.0, 10.0]}}
      feedback:
        - {{signal: hdot, reference: 0, proportional: K_hdot, integral_ratio: crossover/5}}
gains:
  K_hdot: {{initial: 0.5, bounds: [0.0, 2.0]}}
specs: {{set: {ROOT / "specs" / spec_set}}}
""")
    return path


def test_strain_spec_on_a_plant_without_strain_is_a_located_error_naming_remove(tmp_path):
    """The full set on a rigid plant fails at the strain spec's line of the set file, naming
    specs.remove and the rigid set; the rigid set loads the same design."""
    path = _rigid_design(tmp_path, "acah_hover.yaml")
    with pytest.raises(SpecError) as exc:
        load_design(path)
    message = str(exc.value)
    line = 1 + next(i for i, t in enumerate((ROOT / "specs" / "acah_hover.yaml").read_text().splitlines())
                    if "axis: strain_beam" in t)
    assert "specs.remove: [RmsAcG1.strain_beam]" in message and "acah_hover_rigid.yaml" in message
    # the entry spans three lines (spec, axis, parameters): any of them locates it
    assert any(f"acah_hover.yaml:{n}:" in message for n in (line - 1, line, line + 1)), message
    design = load_design(_rigid_design(tmp_path, "acah_hover_rigid.yaml"))
    assert not STRUCTURAL & set(design.spec_ids)
    assert np.all(np.isfinite(design.evaluate().values))


@pytest.mark.parametrize("old, new, words", [
    ("name: lctr_hover_heave", "name: ../../escaped", ["name '../../escaped'", "result folder"]),
    ("name: lctr_hover_heave", "name: " + "x" * 101, ["at most 100 characters"]),
    ("name: lctr_hover_heave", "name: [a, b]", ["name and description are text"]),
    ("      crossover: 1.5", "      crossover: 0.0", ["crossover must be a frequency > 0 rad/s"]),
])
def test_names_that_become_paths_and_meaningless_crossovers_are_located_errors(tmp_path, old, new, words):
    """A design name is a folder name (no separators, no '..', bounded length) and a crossover
    is a positive frequency: each refusal names the file and the line of the field."""
    text = HEAVE.read_text()
    assert old in text
    path = tmp_path / "design.yaml"
    path.write_text(text.replace(old, new, 1).replace("specs/acah_hover.yaml", str(ROOT / "specs" / "acah_hover.yaml")))
    line = 1 + path.read_text()[:path.read_text().index(new)].count("\n")
    with pytest.raises(ConfigError) as exc:
        read_design_file(path)
    assert f"{path}:{line}" in str(exc.value) and all(w in str(exc.value) for w in words), str(exc.value)


def test_max_iter_must_be_positive_on_the_command_line():
    """``--max-iter -1`` is refused like the YAML form (exit 2, one message), before any work."""
    import subprocess
    import sys

    proc = subprocess.run([sys.executable, "-m", "workbench.cli", "run", str(HEAVE), "--max-iter", "-1"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "whole number >= 1" in proc.stderr and "Traceback" not in proc.stderr
