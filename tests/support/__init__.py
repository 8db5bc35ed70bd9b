"""Helpers the tests share (imported as ``support.<module>``: pyproject's pytest ``pythonpath``
puts ``tests/`` on the path). Not tests themselves: independent references and toy models.

- ``toy_analysis``: a toy :class:`workbench.control.analysis.Analysis` with analytic gain derivatives;
- ``spec_cases``: the spec cases the gradient and spec-window tests share.
"""
