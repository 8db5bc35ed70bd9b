"""Handling-qualities specification library (Table 6.1 of the dissertation).

``core`` holds the pure functions on frequency-response / LinearModel data; one module per family
defines the Spec classes, registered by CONDUIT name (:func:`get_spec_class`); ``spec_set`` loads
the YAML spec sets of ``specs/`` (the design stage reads them). The normalization rule and the Spec contract are documented in
:mod:`workbench.specs.base`.
"""
from workbench.specs.base import (ABSENT_COMPONENT, NOT_EVALUABLE, NotEvaluable, Parameter, Spec, SpecResult,
                                  get_spec_class, level_of, list_specs, meets, normalize_1d)
from workbench.specs import (bandwidth, crossover, disturbance, eigenvalues, loes, model_following,  # noqa: F401
                             nichols, olop, rms, stability)

__all__ = ["Spec", "SpecResult", "Parameter", "get_spec_class", "list_specs", "level_of", "meets",
           "normalize_1d", "ABSENT_COMPONENT", "NOT_EVALUABLE", "NotEvaluable"]
