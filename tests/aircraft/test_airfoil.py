"""Airfoil tables and analytic default; bad rotor input gives one located line."""
import math
import textwrap

import casadi as ca
import numpy as np
import pytest

from workbench.aircraft.airfoil import (analytic_airfoil, load_airfoil_csv, load_airfoil_file,
                                       table_airfoil)
from workbench.aircraft.rotor import load_rotor
from workbench.cli.rotor import rotor_command
from workbench.errors import ConfigError

MODELS = __import__("pathlib").Path(__file__).resolve().parents[2] / "models" / "rotors"


def test_analytic_airfoil_linear_and_post_stall():
    foil = analytic_airfoil("a", lift_slope=5.7, cd0=0.01, cd2=0.5, stall_angle=math.radians(15))
    alpha = ca.SX.sym("alpha")
    f = ca.Function("f", [alpha], [foil.lift(alpha, 0.0), ca.jacobian(foil.lift(alpha, 0.0), alpha),
                                   foil.drag(alpha, 0.0)])
    # Below stall the flat-plate blend leaks only its tanh tail (~1e-6 at 4 deg).
    cl, slope, cd = (float(v) for v in f(math.radians(4)))
    assert cl == pytest.approx(5.7 * math.radians(4), rel=1e-5)
    assert slope == pytest.approx(5.7, rel=1e-4)
    assert cd == pytest.approx(0.01 + 0.5 * math.radians(4) ** 2, rel=1e-4)
    # Far past stall: flat plate, C_L = sin 2 alpha, C_D -> 2 sin^2 alpha.
    cl, _, cd = (float(v) for v in f(math.radians(60)))
    assert cl == pytest.approx(math.sin(math.radians(120)), rel=1e-9)


def test_table_reproduces_grid_and_has_exact_derivatives():
    alpha = np.radians(np.arange(-20.0, 21.0, 2.0))
    mach = np.array([0.0, 0.3, 0.6, 0.8])
    cl = np.outer(np.sin(2 * alpha), 1 / np.sqrt(1 - mach**2)) * 3.0
    foil = table_airfoil("t", alpha, cl, 0.01 + 0 * cl, mach=mach)
    a, m = ca.SX.sym("a"), ca.SX.sym("m")
    value = foil.lift(a, m)
    f = ca.Function("f", [a, m], [value, ca.jacobian(value, a)])
    for i in (3, 10):
        assert float(f(alpha[i], 0.3)[0]) == pytest.approx(cl[i, 1], abs=1e-12)
    h = 1e-6
    exact = float(f(0.05, 0.45)[1])
    fd = (float(f(0.05 + h, 0.45)[0]) - float(f(0.05 - h, 0.45)[0])) / (2 * h)
    assert exact == pytest.approx(fd, rel=1e-6)


def test_csv_table_of_the_example(tmp_path):
    foil = load_airfoil_csv(MODELS / "naca0012_like.csv")
    assert float(foil.lift(0.0, 0.0)) == pytest.approx(0.0, abs=1e-12)
    assert float(foil.lift(math.radians(4), 0.0)) == pytest.approx(5.73 * math.radians(4),
                                                                   rel=0.01)


ROTOR = """\
rotor:
  n_blades: 3
  radius: 5.0
  rotation_speed: 40.0
  blade:
    stations:
      - {r: 1.0, chord: 0.3, airfoil: sc}
      - {r: 5.0, chord: 0.3, airfoil: sc}
  airfoils:
    sc:
      alpha_deg: [-10, 0, 10]
      cl: [-1.0, 0.0, 1.0]
      cd: [0.01, 0.01, 0.01]
"""


def _write(tmp_path, text):
    path = tmp_path / "rotor.yaml"
    path.write_text(textwrap.dedent(text))
    return path


def _one_located_line(error, path, line):
    message = str(error.value)
    assert "\n" not in message
    assert message.startswith(f"{path}:{line}:")
    return message


def test_good_file_loads(tmp_path):
    rotor, analysis = load_rotor(_write(tmp_path, ROTOR))
    assert rotor.data.n_blades == 3 and analysis["n_harmonics"] == 2


def test_non_monotonic_alpha_is_located(tmp_path):
    path = _write(tmp_path, ROTOR.replace("[-10, 0, 10]", "[-10, 5, 0]"))
    with pytest.raises(ConfigError) as error:
        load_rotor(path)
    assert "strictly increasing" in _one_located_line(error, path, 11)


def test_stations_out_of_order_are_located(tmp_path):
    path = _write(tmp_path, ROTOR.replace("{r: 5.0,", "{r: 0.5,"))
    with pytest.raises(ConfigError) as error:
        load_rotor(path)
    assert "increasing r" in _one_located_line(error, path, 8)


def test_unknown_airfoil_is_located(tmp_path):
    path = _write(tmp_path, ROTOR.replace("{r: 1.0, chord: 0.3, airfoil: sc}",
                                          "{r: 1.0, chord: 0.3, airfoil: vr12}"))
    with pytest.raises(ConfigError) as error:
        load_rotor(path)
    message = _one_located_line(error, path, 7)
    assert "unknown airfoil 'vr12'" in message and "sc" in message


def test_rotor_command_on_example_file():
    result = rotor_command(MODELS / "articulated_demo.yaml", thrust_lb=6000.0)
    assert result["thrust"] == pytest.approx(6000.0 * 4.4482216152605, rel=1e-8)
    assert result["inflow"]["lambda_0"] == pytest.approx(math.sqrt(result["C_T"] / 2), rel=1e-8)


AIRFOILS = MODELS.parent / "airfoils"


def test_cambered_flat_plate_airfoil_against_closed_forms():
    """Zero-lift angle, broadside drag C_D90 and post-stall centre of pressure: below stall
    ``C_L = a (alpha - alpha_0)``; broadside (90 deg from zero lift) the flat plate's normal
    force ``C_N = C_D90`` is all drag, no lift, and acts at mid chord, i.e. ``C_M = -C_D90/4``
    about the quarter chord (Hoerner, Fluid-Dynamic Drag, Ch. 3)."""
    a0, cd90 = math.radians(-1.5), 1.98
    foil = analytic_airfoil("c", lift_slope=5.73, cd0=0.0065, cm0=-0.04,
                            stall_angle=math.radians(14), zero_lift_angle=a0, normal_drag=cd90,
                            post_stall_moment=True)
    assert float(foil.lift(a0, 0.0)) == pytest.approx(0.0, abs=1e-9)
    assert float(foil.lift(math.radians(4), 0.0)) == pytest.approx(
        5.73 * (math.radians(4) - a0), rel=1e-5)
    assert float(foil.moment(math.radians(4), 0.0)) == pytest.approx(-0.04, rel=1e-4)
    for sign in (1.0, -1.0):
        broadside = a0 + sign * math.pi / 2
        cl, cd, cm = (float(c) for c in foil.coefficients(broadside, 0.0))
        assert cl == pytest.approx(0.0, abs=1e-12)
        assert cd == pytest.approx(0.0065 + cd90, rel=1e-9)
        assert cm == pytest.approx(-sign * cd90 / 4, rel=1e-4)
    # at 45 deg past zero lift the plate's normal force splits evenly into lift and drag
    cl, cd, _ = (float(c) for c in foil.coefficients(a0 + math.pi / 4, 0.0))
    assert cl == pytest.approx(cd90 / 2, rel=1e-6)
    assert cd - 0.0065 == pytest.approx(cd90 / 2, rel=1e-6)
    # the defaults keep the Newtonian plate of the rotor airfoils
    plain = analytic_airfoil("p", lift_slope=5.73, stall_angle=math.radians(14))
    assert float(plain.drag(math.pi / 2, 0.0)) == pytest.approx(2.0, rel=1e-9)


def test_shared_airfoil_file_of_the_xv15_wing():
    foil = load_airfoil_file(AIRFOILS / "naca64a223.yaml")
    assert foil.name == "naca64a223" and foil.lift_slope == pytest.approx(5.73)
    # zero lift at -1.5 deg; broadside drag 1.98 + cd0 at -90 deg from zero lift
    assert float(foil.lift(math.radians(-1.5), 0.0)) == pytest.approx(0.0, abs=1e-9)
    assert float(foil.drag(math.radians(-91.5), 0.0)) == pytest.approx(1.98 + 0.0065, rel=1e-9)
    alpha = ca.SX.sym("alpha")
    f = ca.Function("f", [alpha], [ca.jacobian(foil.moment(alpha, 0.0), alpha)])
    h = 1e-6
    fd = (float(foil.moment(0.3 + h, 0.0)) - float(foil.moment(0.3 - h, 0.0))) / (2 * h)
    assert float(f(0.3)) == pytest.approx(fd, rel=1e-6)


def test_bad_airfoil_file_is_located(tmp_path):
    path = tmp_path / "plate.yaml"
    path.write_text("type: analytic\nlift_slope: 5.7\nnormal_drag: -1.0\n")
    with pytest.raises(ConfigError) as error:
        load_airfoil_file(path)
    assert "normal_drag must be positive" in _one_located_line(error, path, 3)
    with pytest.raises(ConfigError, match="airfoil file not found"):
        load_airfoil_file(tmp_path / "missing.yaml")
