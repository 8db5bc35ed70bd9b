"""User errors in a design file: one located line (file:line: field ...)."""
import json
import re
from pathlib import Path

import pytest

from workbench.design import export_loops, load_design
from workbench.errors import ArchitectureError, ConfigError, WorkbenchError

HEAVE = (Path(__file__).resolve().parents[2] / "designs" / "lctr_hover_heave.yaml").read_text()


def _write(tmp_path, old, new):
    assert old in HEAVE, old
    text = HEAVE.replace(old, new, 1)
    path = tmp_path / "design.yaml"
    path.write_text(text)
    line = 1 + text[:text.index(new)].count("\n") if new else None
    return path, line


def _check(exc_info, path, line, words):
    msg = str(exc_info.value)
    assert "\n" not in msg
    assert re.search(rf"{re.escape(str(path))}:{line}\b", msg), msg
    for w in words:
        assert w in msg, msg


def test_unknown_plant_signal(tmp_path):
    path, line = _write(tmp_path, "- {signal: hdot, reference: 0", "- {signal: hdotx, reference: 0")
    with pytest.raises(ArchitectureError) as e:
        load_design(path)
    _check(e, path, line, ["unknown signal 'hdotx'", "hdot"])


def test_unknown_actuator_input(tmp_path):
    path, line = _write(tmp_path, "      actuator: dcol", "      actuator: dcolx")
    with pytest.raises(ArchitectureError) as e:
        load_design(path)
    _check(e, path, line, ["'dcolx'", "input"])


def test_gain_used_but_not_defined(tmp_path):
    path, line = _write(tmp_path, "proportional: K_str_heave", "proportional: K_str_heav")
    with pytest.raises(ArchitectureError) as e:
        load_design(path)
    _check(e, path, line, ["'K_str_heav' is used but not defined"])


def test_tie_to_unknown_gain(tmp_path):
    path, line = _write(tmp_path, "  K_str_heave: {initial: -0.03,",
                        "  K_i_heave: {tie: K_hdt, ratio: 0.3}\n  K_str_heave: {initial: -0.03,")
    with pytest.raises(ArchitectureError) as e:
        load_design(path)
    _check(e, path, line, ["tied to unknown gain 'K_hdt'"])


def test_algebraic_loop(tmp_path):
    # an ideal actuator: the tip accelerometer then sees the collective instantly (D = -14.4)
    path, _ = _write(tmp_path, "      actuator: dcol\n", "      actuator: dcol\n      actuator_dynamics: none\n")
    text = path.read_text()
    line = 1 + text[:text.index("- {signal: a_z_modal_sym")].count("\n")
    with pytest.raises(ArchitectureError) as e:
        load_design(path)
    _check(e, path, line, ["algebraic loop", "algebraic_loops: solve"])


def test_unknown_field_and_bad_bounds(tmp_path):
    path, line = _write(tmp_path, "      crossover: 1.5", "      crossovr: 1.5")
    with pytest.raises(ConfigError) as e:
        load_design(path)
    _check(e, path, line, ["unknown field 'crossovr'"])
    path, line = _write(tmp_path, "K_hdot: {initial: 0.5, bounds: [0.0, 2.0]",
                        "K_hdot: {initial: 2.5, bounds: [0.0, 2.0]")
    with pytest.raises(ConfigError) as e:
        load_design(path)
    assert "outside the bounds" in str(e.value) and f"{path}:{line}" in str(e.value)


def test_gains_file_with_unknown_gain_writes_nothing(tmp_path):
    path, _ = _write(tmp_path, "name: lctr_hover_heave", "name: lctr_hover_heave")
    result = tmp_path / "result.json"
    result.write_text(json.dumps({"gains": {"K_hdot": 0.4, "K_nope": 1.0}}))
    out = tmp_path / "loops"
    with pytest.raises(ConfigError) as e:
        export_loops(path, out, gains=result)
    assert "K_nope" in str(e.value) and "\n" not in str(e.value)
    assert not out.exists() or not any(out.iterdir())


def test_unknown_path_kind_and_axis(heave):
    _, arch = heave
    an = arch.evaluate()
    with pytest.raises(WorkbenchError, match="unknown path kind"):
        an.response("brokn", "heave", [1.0])
    with pytest.raises(WorkbenchError, match="unknown axis"):
        an.response("broken", "roll", [1.0])
