"""workbench.report stage: the only plotting layer (Bode, Nichols with exclusion zones, spec
windows, DMO figures) and the self-contained HTML report.

Public: :func:`write_report` (one result directory, or a comparison of several).
"""
from workbench.report.html import write_report

__all__ = ["write_report"]
