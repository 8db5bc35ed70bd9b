"""Functions behind design trim / linearize / modes and the aircraft plant section."""
import shutil
from pathlib import Path

import numpy as np
import pytest

from workbench.cli.aircraft import trim_command
from workbench.design.plant_source import plant_from_section
from workbench.errors import ConfigError

MODEL = Path(__file__).parents[2] / "models" / "examples" / "rigid_aero.yaml"


def test_trim_command_converts_knots():
    out = trim_command(MODEL, speed_kt=80.0)
    assert out["max_residual"] < 1e-9
    y = out["unknowns"]
    # level flight: flight-path angle zero means theta = alpha at zero bank and sideslip
    assert y["theta_deg"] == pytest.approx(np.rad2deg(y["alpha"]), abs=1e-9)
    assert out["condition"]["speed_kt"] == 80.0


def test_plant_section_is_cached_by_content(tmp_path):
    shutil.copy(MODEL, tmp_path / "a.yaml")
    section = {"aircraft": "a.yaml", "condition": {"speed_kt": 60}}
    first = plant_from_section(section, tmp_path)
    cached = list((tmp_path / "reports" / ".cache").glob("*.npz"))
    assert len(cached) == 1
    second = plant_from_section(section, tmp_path)
    assert np.array_equal(first.A, second.A) and first.states == second.states
    # a changed file is a new cache entry
    (tmp_path / "a.yaml").write_text((tmp_path / "a.yaml").read_text().replace("2000.0", "2100.0", 1))
    third = plant_from_section(section, tmp_path)
    assert len(list((tmp_path / "reports" / ".cache").glob("*.npz"))) == 2
    assert not np.allclose(third.A, first.A)
    with pytest.raises(ConfigError, match="not found"):
        plant_from_section({"aircraft": "missing.yaml"}, tmp_path)


def test_plant_cache_sees_an_edited_included_file(tmp_path):
    """The cache is keyed on every file the plant was built from: editing the rotor file that the
    aircraft file includes (not the aircraft file) trims afresh, and the new plant differs; a
    damaged cache entry is rebuilt, not trusted."""
    models = Path(__file__).parents[2] / "models"
    (tmp_path / "examples").mkdir()
    (tmp_path / "rotors").mkdir()
    shutil.copy(models / "examples" / "tiltrotor_rigid_rotors.yaml", tmp_path / "examples" / "tr.yaml")
    rotor = tmp_path / "rotors" / "tiltrotor_3blade.yaml"
    shutil.copy(models / "rotors" / "tiltrotor_3blade.yaml", rotor)
    section = {"aircraft": "examples/tr.yaml"}
    first = plant_from_section(section, tmp_path)
    manifests = list((tmp_path / "reports" / ".cache").glob("*.inputs.json"))
    assert len(manifests) == 1 and str(rotor.resolve()) in manifests[0].read_text()
    assert np.array_equal(plant_from_section(section, tmp_path).A, first.A)
    rotor.write_text(rotor.read_text().replace("lift_slope: 5.73", "lift_slope: 6.2"))
    edited = plant_from_section(section, tmp_path)
    assert not np.allclose(edited.A, first.A)
    # the rebuilt entry replaced the stale one under the same name (same top-level file)
    assert len(list((tmp_path / "reports" / ".cache").glob("*.npz"))) == 1
    manifests[0].write_text("{not json")
    assert np.array_equal(plant_from_section(section, tmp_path).A, edited.A)


TILTROTOR = Path(__file__).parents[2] / "models" / "examples" / "tiltrotor_point_force.yaml"


def test_nacelle_angles_are_a_trim_condition():
    from workbench.aircraft.aircraft_data import load_aircraft
    from workbench.cli.aircraft import linearize_command
    from workbench.aircraft.trim import TrimCondition, trim

    tilt = {"nacelle_right": 10.0, "nacelle_left": 10.0}
    model = linearize_command(TILTROTOR, nacelle_deg=tilt)
    assert model.metadata["condition"]["nacelle_deg"] == tilt
    out = trim_command(TILTROTOR, nacelle_deg=tilt)
    ac = load_aircraft(TILTROTOR)
    result = trim(ac, TrimCondition(nacelle_angles={k: np.deg2rad(v) for k, v in tilt.items()}))
    assert result.point.x[0, ac.states.index("nacelle_right.angle")] == pytest.approx(
        np.deg2rad(10.0), abs=1e-15)
    assert out["unknowns"]["theta"] == pytest.approx(result.unknowns["theta"], abs=1e-12)
    # the fixed point forces tilt with the nacelles: the fuselage pitches the other way
    level = trim(ac, TrimCondition())
    assert out["unknowns"]["theta"] < level.unknowns["theta"] - np.deg2rad(5.0)
    with pytest.raises(ConfigError, match="no nacelle 'pylon'"):
        trim_command(TILTROTOR, nacelle_deg={"pylon": 5.0})
