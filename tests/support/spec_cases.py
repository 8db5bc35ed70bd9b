"""Spec cases the gradient and spec-window tests share: one entry per spec family and option
that changes its maths, on the toy analysis of :mod:`support.toy_analysis`."""
from workbench.specs import get_spec_class

#: ``(spec name, axis, parameters)``; ``type_`` sets the spec type.
CASES = [
    ("EigLcG1", "all", {}),
    ("EigDpG1", "band_0_5", {"band": [0, 5]}),
    ("EigDpG1", "band_10_18", {"band": [10, 18]}),
    ("StbMgG1", "roll", {}),
    ("StbMgG2", "roll", {}),
    ("StbMgG1", "yaw", {"w_range": [0.1, 100]}),
    ("NicMgG1", "roll", {}),
    ("NicMgSt", "roll", {}),
    ("NicMgSt", "roll", {"shape": "diamond"}),
    ("ModFoG2", "roll", {}),
    ("ModFoG2", "yaw", {"w_range": [0.1, 4.0]}),
    ("DstBwG1", "roll", {}),
    ("DstPkG1", "yaw", {}),
    ("CrsMnG2", "roll", {}),
    ("CrsLnG1", "yaw", {}),
    ("OlpOpG1", "roll", {"rate_limit": 20.0, "stick_amplitude": 1.0}),
    ("RmsAcG1", "strain", {"signal": "strain_root_beam", "level12": 5e-5, "level23": 1.5e-4}),
    ("RmsAcG1", "roll", {"path": "turbulence_actuator", "type_": "summed"}),
    ("FreHeH1", "roll", {}),
    ("BnwAtH1", "roll", {}),
    ("BnwAtH1", "roll", {"boundaries": "lctr2", "response_type": "rate"}),
    ("RisLoG1", "yaw", {}),
]


def make(name, axis, params):
    """The spec ``name`` on ``axis`` with ``params`` (``type_`` is the spec type)."""
    params = dict(params)
    typ = params.pop("type_", None)
    return get_spec_class(name)(axis, type=typ, **params)
