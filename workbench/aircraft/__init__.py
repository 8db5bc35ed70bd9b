"""workbench.aircraft stage: the symbolic CasADi aircraft model.

Public: :func:`load_aircraft` (an aircraft model file), :func:`trim` at a
:class:`TrimCondition` into a :class:`TrimResult` (the harmonic-balance result the isolated rotor's
trim returns too), :func:`linearize` (exact Jacobians, multi-blade coordinates) into a
:class:`~workbench.lti.LinearModel`, and the beam finite elements (:class:`Beam`,
:func:`uniform_beam`, :class:`BeamModes`, :class:`ModalBeam`, :class:`BeamData`,
:func:`load_beam_data`).
"""
from workbench.aircraft.aircraft_data import load_aircraft
from workbench.aircraft.beam import Beam, uniform_beam
from workbench.aircraft.beam_data import BeamData, LumpedMass, load_beam_data
from workbench.aircraft.beam_modes import BeamModes
from workbench.aircraft.harmonic_balance import TrimResult
from workbench.aircraft.linearize import linearize
from workbench.aircraft.modal_beam import ModalBeam
from workbench.aircraft.trim import TrimCondition, trim

__all__ = ["load_aircraft", "trim", "TrimCondition", "TrimResult", "linearize", "Beam", "BeamModes",
           "ModalBeam", "uniform_beam", "BeamData", "LumpedMass", "load_beam_data"]
