"""workbench.optimize stage: the multi-stage minimax optimiser and what runs it on a design.

Public: :func:`run` (optimise a loaded :class:`~workbench.design.Design` and write its
``result.json``), :func:`run_design` (the same from a design file, ``design run``),
:func:`optimize_design` (the three stages, nothing written), :func:`evaluate_design`
(``design evaluate``), :func:`run_dmo` (``design dmo``), :func:`run_sweep` (``design sweep``),
:func:`read_result`/:func:`write_result`, and the optimiser itself (:func:`minimax_stage`,
:func:`optimize_stages`, :class:`MinimaxOptions`), which knows nothing of aircraft.
"""
from workbench.optimize.dmo import run_dmo
from workbench.optimize.minimax import MinimaxOptions, minimax_stage
from workbench.optimize.result import read_result, write_result
from workbench.optimize.run import evaluate_design, optimize_design, run, run_design
from workbench.optimize.stages import optimize_stages
from workbench.optimize.sweep import run_sweep

__all__ = ["run", "run_design", "optimize_design", "evaluate_design", "run_dmo", "run_sweep",
           "read_result", "write_result", "MinimaxOptions", "minimax_stage", "optimize_stages"]
