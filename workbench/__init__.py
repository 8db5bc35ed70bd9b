"""Open flight-control design workbench for flexible rotorcraft.

Stages, in the one-way order of the data flow (a lower stage never imports a higher one):
``config`` -> ``lti`` -> ``aircraft`` -> ``control`` -> ``specs`` -> ``design`` -> ``optimize``
-> ``simulation`` -> ``report`` -> ``cli``. See ``README.md`` for the map and ``DESIGN.md`` for
the contracts.

The front door for Python users (each name is the stage's own, loaded on first use so that
``import workbench`` stays light)::

    import workbench
    design = workbench.load_design("designs/lctr_hover_latdir.yaml")
    evaluation = design.evaluate()                    # every spec, optionally with gradients
    folder, result = workbench.run(design, "reports/latdir")
    workbench.write_report([folder])                  # self-contained HTML

``load_design``/``Design`` (:mod:`workbench.design`), ``run``/``optimize_design``
(:mod:`workbench.optimize`), ``write_report`` (:mod:`workbench.report`), ``LinearModel``,
``load_model``/``read_model``/``write_model`` (:mod:`workbench.lti`), and the errors.
"""
from importlib import import_module

from workbench.errors import (
    ArchitectureError,
    ConfigError,
    ModelError,
    OptimizationError,
    SignalError,
    SpecError,
    TrimError,
    WorkbenchError,
)

__version__ = "0.1.0"

#: The front door: public name -> the module that defines it.
_FRONT_DOOR = {
    "load_design": "workbench.design", "Design": "workbench.design",
    "run": "workbench.optimize", "optimize_design": "workbench.optimize",
    "write_report": "workbench.report",
    "LinearModel": "workbench.lti", "load_model": "workbench.lti", "read_model": "workbench.lti",
    "write_model": "workbench.lti",
}

__all__ = [
    "WorkbenchError", "ConfigError", "ModelError", "SignalError", "SpecError",
    "ArchitectureError", "OptimizationError", "TrimError", "__version__", *_FRONT_DOOR,
]


def __getattr__(name: str):
    """Load a front-door name from its stage on first use (PEP 562)."""
    if name in _FRONT_DOOR:
        value = getattr(import_module(_FRONT_DOOR[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'workbench' has no attribute {name!r}")
