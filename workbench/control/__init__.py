"""workbench.control stage: blocks of the model-following architecture (Fig. 6.1), its typed
definition, and its assembly as fast, exactly differentiable functions of the gains.

Public: :class:`Architecture` (plant + :class:`ArchitectureDefinition` + :class:`GainTable`),
the definition objects, :class:`GainDefinition` and :func:`gain_table`, the blocks a definition
is made of, the analysis contract (:class:`Analysis`, :class:`Response`, ``PATH_KINDS``) and its
implementation :class:`DesignAnalysis`, and :class:`SignalKind` (the ``y:``/``z:``/``v:``/...
port names the exported law and the closed loop use). Reading a design file into these objects
is the design stage's job (:mod:`workbench.design`).

Modules: ``blocks`` (the blocks), ``plant_fits`` (inverse plant and crossfeed fitted to the bare
airframe), ``structural_feedback`` (Eqn 6.6, App. C's PI mode), ``architecture_definition``,
``gains``, ``signal_names``, ``wiring`` (blocks -> the fixed system ``Sigma``), ``closed_loop``
(the LFT over the gains, :class:`DesignAnalysis`), ``actuator_loop`` (that LFT in the frequency
domain reduced to the plant inputs), ``architecture`` (the whole, realised against
a plant), ``analysis`` (the contract with the specs), ``control_law`` (the controller, out).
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
from workbench.control.signal_names import SignalKind

__all__ = ["PATH_KINDS", "Analysis", "Response", "eigenvalue_gradients", "Architecture", "DesignAnalysis",
           "LOOP_CONVENTION", "ArchitectureDefinition", "AxisDefinition", "CrossfeedDefinition",
           "FeedbackDefinition", "InverseDefinition", "NacelleDefinition", "SignalDefinition", "SignalRef",
           "TurbulenceDefinition", "GainDefinition", "GainTable", "gain_table", "Actuator", "CommandModel",
           "InversePlant", "NacelleController", "Notch", "TurbulenceFilter", "acah_command_model",
           "first_order_command_model", "SignalKind"]
