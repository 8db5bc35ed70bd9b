"""Linear models: the named :class:`LinearModel`, fast frequency responses, model files in and out
(generic state-space YAML, ``.mat``, ``.npz``), minimal realisations, the published LCTR2 models and the
structural-coupling tools of Chapter 5 of the dissertation (structural modes, derivatives, flex factors and
influence coefficients in :mod:`~workbench.lti.structural`; the mean-axis model in
:mod:`~workbench.lti.mean_axis`; the hybrid-flexible and decoupled models in
:mod:`~workbench.lti.hybrid_flexible`)."""
from workbench.lti.frequency_response import FrequencyResponder, frequency_response
from workbench.lti.linear_model import LinearModel

__all__ = ["LinearModel", "FrequencyResponder", "frequency_response"]
from workbench.lti.published import list_models, load_model, models_dir  # noqa: E402

__all__ += ["load_model", "list_models", "models_dir"]
from workbench.lti.model_files import read_model, write_model  # noqa: E402

__all__ += ["read_model", "write_model"]
from workbench.lti.minimal import minimal_realisation  # noqa: E402

__all__ += ["minimal_realisation"]
from workbench.lti.structural import (  # noqa: E402
    flex_factors,
    high_frequency_asymptote,
    influence_coefficient,
    stability_derivatives,
    structural_mode,
    with_derivatives,
)
from workbench.lti.mean_axis import to_mean_axis  # noqa: E402
from workbench.lti.hybrid_flexible import to_decoupled, to_hybrid_flexible  # noqa: E402

__all__ += ["flex_factors", "high_frequency_asymptote", "influence_coefficient", "stability_derivatives",
            "structural_mode", "to_decoupled", "to_hybrid_flexible", "to_mean_axis", "with_derivatives"]
