"""Every analysed loop of a design as a LinearModel file: ``design loops DESIGN.yaml --out DIR``."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from workbench.config import check_writable
from workbench.design.design import load_design
from workbench.lti.linear_model import LinearModel


def export_loops(design_path, out_dir, gains=None) -> list[Path]:
    """Write every analysed path of a design as a LinearModel ``.npz`` (atomically).

    Files: ``broken_<axis>.npz`` (loop transfer L from the injected actuator command to the
    returning actuator command, sign-inverted so the closed loop is 1/(1+L) — negative feedback;
    the convention is in the file's metadata), ``broken_<axis>_nostruct.npz`` (structural paths
    cut), ``command_<axis>.npz`` (stick -> response, second output the command model with its
    delay), ``disturbance_<axis>.npz`` (output disturbance -> response) and ``closed_loop.npz``
    (all states, every external input and output).

    Parameters
    ----------
    design_path : path-like
        Design YAML.
    out_dir : path-like
        Output folder (created).
    gains : None, path-like, mapping or array
        Free gains: ``None`` (initial values), a ``result.json`` path, ``{name: value}`` or a
        vector in the order of ``Architecture.gain_names``.

    Returns
    -------
    list of Path
        The files written.

    Raises
    ------
    OutputError
        The folder or one of the files cannot be written (checked before anything is computed
        and again, per file, before anything is written).
    """
    out_dir = check_writable(out_dir, folder=True)
    design = load_design(design_path)
    arch = design.architecture
    if gains is None:
        free = arch.initial_gains
    elif isinstance(gains, (str, Path)):
        free = design.gains_from_file(gains)
    elif isinstance(gains, dict):
        free = arch.gain_table.free_from_mapping(gains)
    else:
        free = np.asarray(gains, dtype=float)
        arch.gain_table.values(free)  # checks the size
    # build every model before writing, so a failure leaves no partial set
    models: list[tuple[str, LinearModel]] = []
    for axis in arch.definition.axes:
        a = axis.name
        models.append((f"broken_{a}.npz", arch.loop_model("broken", a, free)))
        models.append((f"broken_{a}_nostruct.npz", arch.loop_model("broken_nostruct", a, free)))
        if axis.command_model is not None:
            models.append((f"command_{a}.npz", arch.loop_model("command", a, free)))
        models.append((f"disturbance_{a}.npz", arch.loop_model("disturbance", a, free)))
    models.append(("closed_loop.npz", arch.closed_loop(free)))
    for fname, _ in models:
        check_writable(out_dir / fname)
    return [model.save(out_dir / fname) for fname, model in models]
