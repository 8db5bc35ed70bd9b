"""workbench.report stage: the only plotting layer and the self-contained HTML report.

Modules: ``plots`` (the figure primitives and the response figures: Bode, Nichols with exclusion
zones, command, step, disturbance and strain responses), ``spec_windows`` (each spec's window,
drawn from the data the spec describes it with), ``dmo_figures`` (the DMO sweep figures),
``inline_figures`` (a figure as inline SVG or PNG), ``figure_jobs`` (the figures as picklable
jobs, drawn in this process or in worker processes, same bytes either way), ``data`` (what the
report shows of one result directory) and ``html`` (the page).

Public: :func:`write_report` (one result directory, or a comparison of several).
"""
from workbench.report.html import write_report

__all__ = ["write_report"]
