"""Errors a user can cause.

Every error a user can cause (bad YAML, unknown name, wrong matrix size, missing signal, trim that
does not converge, ...) is a :class:`WorkbenchError` subclass whose message is one line naming
*where* (file, line, field) and *what to do*. The CLI prints ``str(error)`` and exits with
status 2; programming errors are left to propagate as ordinary exceptions.
"""
from __future__ import annotations


class WorkbenchError(Exception):
    """Base class of every error a user can cause.

    Parameters
    ----------
    message : str
        What is wrong and how to fix it.
    location : str, optional
        Where: ``"file.yaml:12"``, ``"file.yaml:12: field plant.model"``, a model name, ...
    """

    def __init__(self, message: str, location: str | None = None):
        self.message = message
        self.location = location
        super().__init__(f"{location}: {message}" if location else message)


class ConfigError(WorkbenchError):
    """A YAML input (design, model, spec set) is malformed or inconsistent."""


class ModelError(WorkbenchError):
    """A linear or aircraft model is inconsistent (sizes, names, unknown model)."""


class SignalError(WorkbenchError):
    """A named state, input or output does not exist."""


class SpecError(WorkbenchError):
    """A specification or spec set is unknown or ill-defined."""


class ArchitectureError(WorkbenchError):
    """The control architecture cannot be assembled (unknown gain, algebraic loop, ...)."""


class OptimizationError(WorkbenchError):
    """The optimiser cannot proceed (no free gains, inconsistent bounds, ...)."""


class TrimError(WorkbenchError):
    """Trim of the nonlinear aircraft model did not converge."""


class OutputError(WorkbenchError):
    """An output file or folder cannot be written (read-only, under a file, a folder in the way,
    a name too long, the disk full)."""


class WorkbenchWarning(UserWarning):
    """An input the workbench accepts but whose result a user should not trust blindly (an
    advance ratio beyond the range the model was checked in, ...). Located like an error; the
    CLI prints it as one line (``design: warning: ...``) and goes on."""
