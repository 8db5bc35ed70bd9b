"""The uniform articulated test rotor the rotor and MBC tests share (closed forms hold for it:
constant chord, linear twist, analytic lift slope)."""
import math

from workbench.aircraft.airfoil import analytic_airfoil
from workbench.aircraft.rotor import Rotor
from workbench.aircraft.rotor_data import RotorData, uniform_stations

LIFT_SLOPE = 5.73
RADIUS, CHORD, MASS, OMEGA, RHO = 8.0, 0.5, 10.0, 27.0, 1.225
TWIST = math.radians(-8.0)


def articulated(n_blades=4, inflow="pitt_peters", hinge_offset=0.0, density=RHO, twist=TWIST,
                **options):
    """A uniform articulated rotor (SI: m, kg/m, rad/s, kg/m^3; linear twist, rad) with an analytic
    airfoil; ``options`` go to :class:`RotorData`."""
    stations = uniform_stations(RADIUS, CHORD, 0.0, twist, mass_per_length=MASS)
    data = RotorData(n_blades=n_blades, radius=RADIUS, rotation_speed=OMEGA, stations=stations,
                     airfoils={"default": analytic_airfoil("default", lift_slope=LIFT_SLOPE)},
                     inflow=inflow, hinge_offset=hinge_offset, density=density, **options)
    return Rotor(data)
