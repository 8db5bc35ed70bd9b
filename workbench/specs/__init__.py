"""Handling-qualities specification library (Table 6.1 of the dissertation).

``frequency_function`` holds the machinery every family measures with (frequency-response
sources, scan grids, root refinement, maximisation, implicit / Danskin derivatives); one module
per family holds its maths (pure functions on frequency-response / LinearModel data) and defines
its Spec classes, registered by CONDUIT name (:func:`get_spec_class`); ``margin_levels`` is the
one table of the broken-loop margin requirements; ``ranges`` the edge rule of the frequency-range
specs; ``window`` the plain data of a spec's window (the report draws it; this stage draws
nothing). ``library`` lists the specs for a user. The normalization rule and the Spec contract are
documented in :mod:`workbench.specs.base`. ``lockstep`` evaluates a spec set against one analysis
with the frequency-response requests of all specs answered in batches
(:func:`~workbench.specs.lockstep.evaluate_specs`); ``shared_store`` holds the results several
specs share, computed once.
"""
from workbench.specs.base import (ABSENT_COMPONENT, NOT_EVALUABLE, NotEvaluable, Parameter, Spec, SpecResult,
                                  get_spec_class, level_of, list_specs, meets, normalize_1d)
from workbench.specs import (bandwidth, crossover, disturbance, eigenvalues, loes, model_following,  # noqa: F401
                             nichols, olop, rms, stability)
from workbench.specs.lockstep import evaluate_specs

__all__ = ["Spec", "SpecResult", "Parameter", "get_spec_class", "list_specs", "level_of", "meets",
           "normalize_1d", "ABSENT_COMPONENT", "NOT_EVALUABLE", "NotEvaluable", "evaluate_specs"]
