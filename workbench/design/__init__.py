"""workbench.design stage: the design file, read once into typed objects, and the live design.

Public:

* :func:`load_design` (the one way to load a design file) and :class:`Design` (plant,
  architecture and spec set, evaluated at gain vectors);
* :func:`read_design_file` and the typed :class:`DesignFile`, :class:`PlantSource`,
  :class:`OptimizerSettings`, :class:`DmoSection`, :class:`SpecSetReference`;
* :func:`read_architecture` / :func:`read_gains` (the ``architecture:`` and ``gains:`` sections
  as :mod:`workbench.control` definitions), :func:`load_spec_set` (spec-set files and a design's
  ``specs:`` section as :mod:`workbench.specs` objects), :func:`resolve_input_path` (the one path
  rule), :func:`export_loops`.

Data flow: this stage reads YAML (``config``) and builds plants (``lti``, ``aircraft``),
architectures (``control``) and spec sets (``specs``); ``optimize`` and ``report`` take its
:class:`Design`. No stage below it reads a design file.
"""
from workbench.design.architecture_file import architecture_from_sections, read_architecture, read_gains
from workbench.design.design import Design, Evaluation, load_design
from workbench.design.design_file import DesignFile, DmoSection, OptimizerSettings, read_design_file
from workbench.design.loops import export_loops
from workbench.design.plant_source import PlantSource, read_plant_source, resolve_input_path
from workbench.design.spec_sets import (SpecSetReference, apply_overrides, build_spec_set, load_spec_file,
                                        load_spec_set, read_specs_section, resolve_set_path)

__all__ = ["load_design", "Design", "Evaluation", "read_design_file", "DesignFile", "DmoSection",
           "OptimizerSettings", "PlantSource", "read_plant_source", "resolve_input_path", "read_architecture",
           "read_gains", "architecture_from_sections", "load_spec_set", "load_spec_file", "apply_overrides", "resolve_set_path", "SpecSetReference",
           "read_specs_section", "build_spec_set",
           "export_loops"]
