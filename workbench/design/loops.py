"""Every analysed loop of a design as a LinearModel file: ``design loops DESIGN.yaml --out DIR``.

Full or minimal
---------------
By default (``design loops``) every path model is the *full* realisation the architecture's
linear fractional transformation gives: the closed loop's whole state vector, with its state
names, so a SISO broken loop carries every state of the closed loop, most of them uncontrollable
from its input or unobservable at its output (the heave design's broken loop has 14 states, 9 of
them minimal; the lateral/directional design's 30, 17 minimal). A transfer function of that
order makes polynomial methods (python-control's ``stability_margins``) overflow or report
spurious crossings near 1e8 rad/s. The minimal loops halve that order, and python-control's
margins on them equal the full loops' in 0.01-1000 rad/s; on the 16- and 17-state loops of the
lateral/directional design the polynomial method can still report a crossing above 1e7 rad/s
and overflow in its stability-margin (``sm``) polynomial, which says nothing about the loop.

With ``minimal=True`` (``design loops ... --minimal``) each path model (``broken_*``,
``command_*``, ``disturbance_*``) is replaced by a minimal realisation of the same transfer
function (:func:`workbench.lti.minimal.minimal_realisation`: a Kalman decomposition that keeps only the part both
controllable from its inputs and observable at its outputs). Its states are combinations of
the closed-loop states, named ``minimal_1 ..``, and its metadata records ``realisation:
minimal`` and the full model's state count. ``closed_loop.npz`` is always the full closed loop:
a minimal realisation of it would hide closed-loop modes that no external input excites or no
output sees, and their stability matters.

python-control's own ``minreal`` needs slycot (SLICOT's TB01PD), which is not a dependency; the
decomposition here is the same kind (balancing, then orthogonal staircases), with a rank
tolerance of its own (:data:`workbench.lti.minimal.MINIMAL_RANK_TOLERANCE`).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from workbench.config import check_writable
from workbench.design.design import load_design
from workbench.lti.linear_model import LinearModel
from workbench.lti.minimal import minimal_realisation

def export_loops(design_path, out_dir, gains=None, minimal: bool = False) -> list[Path]:
    """Write every analysed path of a design as a LinearModel ``.npz`` (atomically).

    Files: ``broken_<axis>.npz`` (loop transfer L from the injected actuator command to the
    returning actuator command, sign-inverted so the closed loop is 1/(1+L) — negative feedback;
    the convention is in the file's metadata), ``broken_<axis>_nostruct.npz`` (structural paths
    cut), ``command_<axis>.npz`` (stick -> response, second output the command model with its
    delay), ``disturbance_<axis>.npz`` (output disturbance -> response) and ``closed_loop.npz``
    (all states, every external input and output).

    Each path model is the full realisation (the closed loop's states, named), or with
    ``minimal`` its :func:`minimal_realisation` (see the module docstring); ``closed_loop.npz``
    is full either way.

    Parameters
    ----------
    design_path : path-like
        Design YAML.
    out_dir : path-like
        Output folder (created).
    gains : None, path-like, mapping or array
        Free gains: ``None`` (initial values), a ``result.json`` path, ``{name: value}`` or a
        vector in the order of ``Architecture.gain_names``.
    minimal : bool
        Write minimal realisations of the path models instead of the full ones.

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
    if minimal:
        models = [(fname, minimal_realisation(model)) for fname, model in models]
    models.append(("closed_loop.npz", arch.closed_loop(free)))
    for fname, _ in models:
        check_writable(out_dir / fname)
    return [model.save(out_dir / fname) for fname, model in models]
