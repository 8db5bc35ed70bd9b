"""A design file's ``plant.drop_states``: applied by plant_from_design_section for aircraft plants
and by the design loader for stored plants, checked against numpy and python-control."""
import shutil
from pathlib import Path

import control
import numpy as np
import pytest

from workbench.design.plant_source import plant_from_section
from workbench.config import loads_yaml
from workbench.design import load_design
from workbench.errors import ConfigError
from workbench.lti import LinearModel

RIGID = Path(__file__).resolve().parents[2] / "models" / "examples" / "rigid_aero.yaml"
W = np.logspace(-2, 1.5, 40)
ARCHITECTURE = """
architecture:
  actuators: {natural_frequency_hz: 8.0, damping: 0.7}
  axes:
    roll:
      stick: dlat
      actuator: dlat
      response: phi
      feedback:
        - {signal: phi, reference: none, proportional: K_phi}
gains:
  K_phi: {initial: 0.5, bounds: [0.0, 5.0]}
"""


def _response(model, outputs, inputs):
    """(nw, nout, nin) response of some channels of ``model`` by python-control."""
    sys = control.ss(model.A, model.B, model.C, model.D)
    H = control.frequency_response(sys, W).complex
    return np.moveaxis(H[np.ix_(model.output_index(outputs), model.input_index(inputs))], -1, 0)


@pytest.fixture(scope="module")
def aircraft_dir(tmp_path_factory):
    folder = tmp_path_factory.mktemp("aircraft")
    shutil.copy(RIGID, folder / "a.yaml")
    return folder


def _section(text, source="design.yaml"):
    return loads_yaml(text, source)["plant"]


def test_plant_from_design_section_drops_the_heading(aircraft_dir):
    bare = plant_from_section(_section(
        "plant: {aircraft: a.yaml, condition: {speed_kt: 60}}"), aircraft_dir)
    plant = plant_from_section(_section(
        "plant: {aircraft: a.yaml, condition: {speed_kt: 60}, drop_states: [psi]}"), aircraft_dir)
    assert "psi" in bare.states and "psi" in bare.outputs
    assert plant.states == tuple(s for s in bare.states if s != "psi")
    assert plant.outputs == tuple(y for y in bare.outputs if y != "psi")
    assert plant.metadata["dropped_states"] == ["psi"]
    # nothing reads psi in level flight, so eig(bare) = eig(plant) + {A[psi, psi]} (numpy)
    j = bare.states.index("psi")
    np.testing.assert_allclose(np.sort_complex(np.r_[np.linalg.eigvals(plant.A), bare.A[j, j]]),
                               np.sort_complex(np.linalg.eigvals(bare.A)), atol=1e-9)
    reference = _response(bare, plant.outputs, plant.inputs)
    # structurally zero channels carry the round-off of the largest ones
    np.testing.assert_allclose(plant.freqresp(W), reference, rtol=1e-9,
                               atol=1e-12 * np.abs(reference).max())
    # the cache stores the model before dropping: one entry serves both sections, with psi
    cached = list((aircraft_dir / "reports" / ".cache").glob("*.npz"))
    assert len(cached) == 1 and "psi" in LinearModel.load(cached[0]).states


def test_drop_states_errors_are_located_at_the_field(aircraft_dir):
    with pytest.raises(ConfigError, match=r"design.yaml:3: field plant.drop_states: drop_states: "
                                          r"state 'theta' is not ignorable"):
        plant_from_section(_section(
            "plant:\n  aircraft: a.yaml\n  drop_states: [theta]\n"), aircraft_dir)
    with pytest.raises(ConfigError, match=r"field plant.drop_states: drop_states: no state named "
                                          r"'heading'"):
        plant_from_section(_section(
            "plant: {aircraft: a.yaml, drop_states: [heading]}"), aircraft_dir)
    with pytest.raises(ConfigError, match="drop_states is a list of state names"):
        plant_from_section(_section(
            "plant: {aircraft: a.yaml, drop_states: psi}"), aircraft_dir)
    with pytest.raises(ConfigError, match="unknown field 'drop_state'"):
        plant_from_section(_section(
            "plant: {aircraft: a.yaml, drop_state: [psi]}"), aircraft_dir)


def test_design_file_drops_states_of_stored_and_aircraft_plants(aircraft_dir):
    """The same field through the design loader: a stored .npz plant and an aircraft plant."""
    # p' = -2 p + dlat, phi' = p, psi' = 0.3 p (nothing reads psi)
    stored = LinearModel([[-2.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.3, 0.0, 0.0]], [[1.0], [0.0], [0.0]],
                         np.eye(3), states=["p", "phi", "psi"], inputs=["dlat"],
                         outputs=["p", "phi", "psi"], name="roll")
    stored.save(aircraft_dir / "roll.npz")
    design = aircraft_dir / "stored.yaml"
    design.write_text("name: stored\nplant:\n  model: roll.npz\n  drop_states: [psi]\n" + ARCHITECTURE)
    _d = load_design(design)
    plant, arch = _d.plant, _d.architecture
    assert plant.states == ("p", "phi") and plant.outputs == ("p", "phi")
    np.testing.assert_array_equal(plant.A, [[-2.0, 0.0], [1.0, 0.0]])
    assert "psi" not in arch.plant.states
    design.write_text("name: stored\nplant:\n  model: roll.npz\n  drop_states: [p]\n" + ARCHITECTURE)
    with pytest.raises(ConfigError, match=r"stored.yaml:4: field plant.drop_states: .*'p' is not "
                                          r"ignorable \(the derivative of 'phi'"):
        load_design(design)

    flying = aircraft_dir / "flying.yaml"
    flying.write_text("name: flying\nplant:\n  aircraft: a.yaml\n  condition: {speed_kt: 60}\n"
                      "  drop_states: [psi]\n" + ARCHITECTURE)
    _d = load_design(flying)
    plant, _ = _d.plant, _d.architecture
    direct = plant_from_section(_section(
        "plant: {aircraft: a.yaml, condition: {speed_kt: 60}, drop_states: [psi]}"), aircraft_dir)
    assert "psi" not in plant.states and plant.states == direct.states
    np.testing.assert_array_equal(plant.A, direct.A)


def test_a_stored_plant_refuses_trim_fields(aircraft_dir):
    """``condition`` and ``reduce`` only mean something for an aircraft plant: on a stored or
    published ``model`` they are an error at the field, not silently ignored."""
    design = aircraft_dir / "stored_condition.yaml"
    design.write_text("name: stored\nplant:\n  model: hover_latdir_multibody\n"
                      "  condition: {speed_kt: 40}\n" + ARCHITECTURE)
    with pytest.raises(ConfigError, match=r"stored_condition.yaml:4: field plant.condition: "
                                          r"plant.condition applies to an aircraft plant"):
        load_design(design)
