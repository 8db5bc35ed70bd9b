"""Closed-loop time simulation of a design (Ch. 7 of the dissertation).

Stage between ``optimize`` and ``report``: it imports ``lti``, ``control`` and ``design`` and is
imported by ``report`` and ``cli`` only. Public:

* :class:`ClosedLoopSimulation`, :class:`SimulationResult` (:mod:`.closed_loop_simulation`): a
  design's loop flown with actuator position and rate saturations, the controller continuous
  or sampled (Tustin law, zero-order hold);
* :class:`NonlinearClosedLoopSimulation`, :func:`trimmed_aircraft`
  (:mod:`.nonlinear_simulation`): the control law around the nonlinear aircraft from its trim,
  one IDAS DAE (``design simulate --nonlinear``);
* :class:`SaturatingSystem`, :class:`LimitedActuator` (:mod:`.saturating_system`): the exact
  piecewise-linear stepping;
* :class:`StickTrace`, :func:`read_stick_csv`, :func:`step_input`, :func:`sine_input`
  (:mod:`.stick_inputs`);
* :func:`turbulence_noise`, :func:`rms_relative_error`, :func:`record_length`
  (:mod:`.turbulence`);
* :func:`autospectrum`, :func:`band_rms`, :func:`pilot_cutoff` (:mod:`.spectra`);
* :func:`saturates_at`, :func:`saturation_onset` (:mod:`.olop_onset`): the rate-limit onset
  frequency in time, the counterpart of OlpOpG1;
* :func:`simulate_design`, :func:`read_simulation` (:mod:`.simulation_files`): ``design
  simulate`` and its records.
"""
from workbench.simulation.closed_loop_simulation import ClosedLoopSimulation, SimulationResult
from workbench.simulation.nonlinear_simulation import NonlinearClosedLoopSimulation, trimmed_aircraft
from workbench.simulation.olop_onset import saturates_at, saturation_onset
from workbench.simulation.saturating_system import LimitedActuator, SaturatingSystem
from workbench.simulation.simulation_files import read_simulation, simulate_design
from workbench.simulation.spectra import autospectrum, band_rms, pilot_cutoff
from workbench.simulation.stick_inputs import StickTrace, read_stick_csv, sine_input, step_input
from workbench.simulation.turbulence import record_length, rms_relative_error, turbulence_noise

__all__ = ["ClosedLoopSimulation", "SimulationResult", "NonlinearClosedLoopSimulation", "trimmed_aircraft", "LimitedActuator", "SaturatingSystem", "autospectrum",
           "band_rms", "pilot_cutoff", "StickTrace", "read_stick_csv", "sine_input", "step_input", "record_length",
           "rms_relative_error", "turbulence_noise", "saturates_at", "saturation_onset", "read_simulation",
           "simulate_design"]
