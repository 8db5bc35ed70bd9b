"""Beam YAML input and located one-line errors for bad input."""
import textwrap

import numpy as np
import pytest

from workbench.aircraft.beam import Beam, uniform_beam
from workbench.aircraft.beam_data import BeamData, load_beam_data
from workbench.aircraft.modal_beam import ModalBeam
from workbench.errors import ConfigError, ModelError, WorkbenchError

GOOD = """\
beam:
  n_elements: 4
  connection_node: 0
  stations:
    - {x: 0.0, mass_per_length: 3.0, EI_flap: 50.0, EI_lag: 500.0, GJ: 40.0,
       polar_inertia_per_length: 0.02, cg_offset: 0.0, twist: 0.0, chord: 0.3}
    - {x: 1.0, mass_per_length: 3.0, EI_flap: 50.0, EI_lag: 500.0, GJ: 40.0,
       polar_inertia_per_length: 0.02}
    - {x: 2.0, mass_per_length: 3.0, EI_flap: 50.0, EI_lag: 500.0, GJ: 40.0,
       polar_inertia_per_length: 0.02}
  lumped_masses:
    - {station: 2.0, mass: 1.0, offset: [0.0, 0.0, 0.0], radii_of_gyration: [0.1, 0.1, 0.1]}
"""


def write(tmp_path, text, name="blade.yaml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def test_yaml_beam_matches_python_beam(tmp_path):
    beam = Beam.from_yaml(write(tmp_path, GOOD))
    assert beam.n_elements == 4 and beam.length == 2.0
    data, _ = load_beam_data(write(tmp_path, GOOD))
    assert data.lumped_masses[0].mass == 1.0
    from workbench.aircraft.beam_data import LumpedMass
    same = uniform_beam(2.0, 3.0, 50.0, 500.0, 40.0, 0.02, n_elements=4,
                        lumped_masses=[LumpedMass(2.0, 1.0, radii_of_gyration=(0.1,) * 3)])
    np.testing.assert_allclose(beam.modes(n_modes=4).frequencies,
                               same.modes(n_modes=4).frequencies, rtol=1e-12)


def line_of(text, needle, occurrence=1):
    lines = [i + 1 for i, line in enumerate(text.splitlines()) if needle in line]
    return lines[occurrence - 1]


@pytest.mark.parametrize("old, new, needle, occurrence, words", [
    ("{x: 1.0,", "{x: 2.5,", "{x: 2.0", 1, "x = 2 follows x = 2.5"),
    ("EI_flap: 50.0, EI_lag: 500.0, GJ: 40.0,\n       polar_inertia_per_length: 0.02}\n    - {x: 2.0",
     "EI_flap: -50.0, EI_lag: 500.0, GJ: 40.0,\n       polar_inertia_per_length: 0.02}\n    - {x: 2.0",
     "EI_flap: -50.0", 1, "EI_flap must be positive"),
    ("{x: 2.0, mass_per_length: 3.0", "{x: 2.0, mass_per_length: -3.0", "mass_per_length: -3.0",
     1, "mass_per_length must be positive"),
    ("connection_node: 0", "connection_node: 7", "connection_node", 1, "does not exist"),
    ("chord: 0.3", "chord: 0.3, cord: 1", "cord: 1", 1, "unknown field 'cord'"),
    ("{station: 2.0,", "{station: 2.5,", "station: 2.5", 1, "off the beam"),
    ("GJ: 40.0,\n       polar_inertia_per_length: 0.02, cg_offset: 0.0",
     "GJ: 40.0,\n       polar_inertia_per_length: 0.02, cg_offset: 0.5", "cg_offset: 0.5", 1,
     "mass_per_length * cg_offset^2"),
])
def test_bad_input_gives_one_located_line(tmp_path, old, new, needle, occurrence, words):
    assert old in GOOD
    text = GOOD.replace(old, new, 1)
    path = write(tmp_path, text)
    with pytest.raises(ConfigError) as info:
        Beam.from_yaml(path)
    message = str(info.value)
    assert "\n" not in message
    assert words in message
    assert f"{path}:{line_of(text, needle, occurrence)}" in message


def test_missing_field_is_located(tmp_path):
    text = GOOD.replace(" GJ: 40.0,", "", 1)
    path = write(tmp_path, text)
    with pytest.raises(ConfigError, match=r"blade\.yaml:5: field beam\.stations\[0\].*'GJ'"):
        Beam.from_yaml(path)


def test_python_api_errors_are_workbench_errors():
    with pytest.raises(ModelError, match="connection_node 5 does not exist .nodes 0..4"):
        uniform_beam(1.0, 1.0, 1.0, 1.0, 1.0, 0.1, n_elements=4, connection_node=5)
    beam = uniform_beam(1.0, 1.0, 1.0, 1.0, 1.0, 0.1, n_elements=2)
    with pytest.raises(ModelError, match="node 3 does not exist"):
        beam.modes(boundary="pinned", node=3)
    with pytest.raises(ModelError, match="unknown boundary 'clamped'"):
        beam.modes(boundary="clamped")
    with pytest.raises(ConfigError, match=r"field x\[2\]: stations must be strictly increasing"):
        BeamData(x=[0.0, 1.0, 1.0], mass_per_length=1.0, EI_flap=1.0, EI_lag=1.0, GJ=1.0,
                 polar_inertia_per_length=0.1)
    with pytest.raises(ConfigError, match=r"field GJ\[0\]: GJ must be positive"):
        uniform_beam(1.0, 1.0, 1.0, 1.0, -1.0, 0.1)
    with pytest.raises(ModelError, match=r"mode shapes must be a \(17, n_modes\)"):
        ModalBeam(beam, np.zeros((12, 2)))
    with pytest.raises(WorkbenchError, match="load station 2 is off the beam"):
        uniform_beam(1.0, 1.0, 1.0, 1.0, 1.0, 0.1, load_stations=[2.0])


def test_mode_file_of_wrong_size_is_located(tmp_path):
    beam = uniform_beam(1.0, 1.0, 1.0, 1.0, 1.0, 0.1, n_elements=2)
    np.savez(tmp_path / "wrong.npz", shapes=np.zeros((12, 2)))
    with pytest.raises(ConfigError, match=r"wrong\.npz: mode shapes must be a \(17, n_modes\)"):
        ModalBeam.from_file(beam, tmp_path / "wrong.npz")
