"""The report's simulation section: what ``design simulate`` recorded, read back from its folders.

Given one or more simulation folders (``design report RESULT_DIR --simulation SIM_DIR ...``;
a ``--compare`` folder counts as its runs, one subfolder each), the section shows the time
histories with the actuators' time at a limit shaded, the stick and strain autospectra overlaid
across runs with each stick's pilot cut-off marked
(:mod:`workbench.report.simulation_figures`), and a table per run: duration, controller,
turbulence seed, the time each actuator spent at its rate and position limits, each stick's
pilot cut-off frequency and each strain's band RMS next to its RmsAcG1 value and the record's
expected statistical error.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Sequence

from workbench.report.inline_figures import to_html
from workbench.report.simulation_figures import autospectra_figure, time_history_figure
from workbench.simulation.simulation_files import read_simulation

__all__ = ["simulation_runs", "simulation_section"]


def simulation_runs(directories: Sequence) -> list[tuple[str, object, dict]]:
    """``[(label, SimulationResult, simulation.json)]`` of the folders (a comparison folder:
    each of its run folders, by name)."""
    runs = []
    for d in map(Path, directories):
        if (d / "simulation.json").is_file():
            result, doc = read_simulation(d)
            runs.append((d.name, result, doc))
        else:
            subs = _run_folders(d)
            if not subs:
                read_simulation(d)          # raises the located error
            runs += [(p.name, *read_simulation(p)) for p in subs]
    return runs


def _run_folders(directory: Path) -> list[Path]:
    """The run folders of a comparison folder, in the comparison's order (``comparison.json``)."""
    if not directory.is_dir():
        return []
    subs = [p for p in sorted(directory.iterdir()) if (p / "simulation.json").is_file()]
    try:
        order = list(json.loads((directory / "comparison.json").read_text(encoding="utf-8"))["runs"])
    except (OSError, ValueError, KeyError, TypeError):
        return subs
    return sorted(subs, key=lambda p: order.index(p.name) if p.name in order else len(order))


def _fmt(x, digits: int = 4) -> str:
    return "–" if x is None else f"{x:.{digits}g}" if isinstance(x, float) else str(x)


def _rows(label: str, doc: dict) -> dict:
    spectra = doc.get("spectra", {})
    sat = ", ".join(f"{a}: {v['rate_s']:.2f} s rate, {v['position_s']:.2f} s position"
                    for a, v in doc.get("saturation", {}).items()) or "–"
    cut = ", ".join(f"{k}: {_fmt(v['pilot_cutoff_rad_s'], 3)} rad/s" for k, v in spectra.get("sticks", {}).items())
    strains = []
    for k, v in spectra.get("strains", {}).items():
        text = f"{k}: {_fmt(v['band_rms'])}"
        if "note" in v:
            text += f" ({v['note']})"
        if "rms_spec_value" in v:
            text += f" (RmsAcG1 {_fmt(v['rms_spec_value'])}, expected error {100 * v['expected_relative_error']:.1f} %)"
        strains.append(text)
    return {"label": label, "duration": _fmt(doc.get("duration_s")), "controller": doc.get("controller", ""),
            "seed": _fmt(doc.get("turbulence_seed")), "saturation": sat, "cutoff": cut or "–",
            "strains": "; ".join(strains) or "–"}


def simulation_section(directories: Sequence) -> str:
    """The section's HTML (figures inline, table); empty without folders."""
    if not directories:
        return ""
    runs = simulation_runs(directories)
    pairs = [(label, result) for label, result, _ in runs]
    # salts fixed by position in the section: the same page bytes in any process
    figures = [to_html(time_history_figure(pairs), salt="simulation-history", alt="Simulation time histories")]
    spectra = autospectra_figure(pairs)
    if spectra is not None:
        figures.append(to_html(spectra, salt="simulation-spectra", alt="Simulation autospectra"))
    head = ("<tr><th>Run</th><th>Duration (s)</th><th>Controller</th><th>Turbulence seed</th>"
            "<th>At the limits</th><th>Pilot cut-off (0-10 rad/s area)</th><th>Strain band RMS</th></tr>")
    body = "".join(
        "<tr>" + "".join(f"<td>{_escape(r[k])}</td>" for k in ("label", "duration", "controller", "seed",
                                                                 "saturation", "cutoff", "strains")) + "</tr>"
        for r in (_rows(label, doc) for label, _, doc in runs))
    return ('<h2 id="simulation">Simulation</h2>\n<p>Closed-loop time simulation (<code>design simulate</code>): '
            'actuator position and rate limits as saturations (shaded where an actuator sits at a limit); '
            'autospectra by Welch\'s method.</p>\n'
            + "\n".join(f'<figure class="plot">{f}</figure>' for f in figures)
            + f"\n<table>{head}{body}</table>\n")


def _escape(text: str) -> str:
    return str(text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
