"""workbench.control stage: blocks of the model-following architecture (Fig. 6.1), its typed
definition, and its assembly as fast, exactly differentiable functions of the gains.

Public: :class:`Architecture` (plant + :class:`ArchitectureDefinition` + :class:`GainTable`),
the definition objects, :class:`GainDefinition` and :func:`gain_table`, the blocks a definition
is made of, and the analysis contract (:class:`Analysis`, :class:`Response`, ``PATH_KINDS``).
Reading a design file into these objects is the design stage's job (:mod:`workbench.design`).
"""
from workbench.control.analysis import PATH_KINDS, Analysis, Response, eigenvalue_gradients
from workbench.control.architecture import LOOP_CONVENTION, Architecture
from workbench.control.architecture_definition import (ArchitectureDefinition, AxisDefinition,
                                                       CrossfeedDefinition, FeedbackDefinition,
                                                       InverseDefinition, NacelleDefinition,
                                                       SignalDefinition, SignalRef, TurbulenceDefinition)
from workbench.control.blocks import (Actuator, CommandModel, InversePlant, NacelleController, Notch,
                                      TurbulenceFilter, acah_command_model, first_order_command_model)
from workbench.control.closed_loop import DesignAnalysis
from workbench.control.gains import GainDefinition, GainTable, gain_table

__all__ = ["PATH_KINDS", "Analysis", "Response", "eigenvalue_gradients", "Architecture", "DesignAnalysis",
           "LOOP_CONVENTION", "ArchitectureDefinition", "AxisDefinition", "CrossfeedDefinition",
           "FeedbackDefinition", "InverseDefinition", "NacelleDefinition", "SignalDefinition", "SignalRef",
           "TurbulenceDefinition", "GainDefinition", "GainTable", "gain_table", "Actuator", "CommandModel",
           "InversePlant", "NacelleController", "Notch", "TurbulenceFilter", "acah_command_model",
           "first_order_command_model"]
