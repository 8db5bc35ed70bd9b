"""Helpers the tests share, imported as ``tests.support.<module>`` (pytest's ``pythonpath``
puts the repository root on the path; scripts run with ``python -m`` from there). Not tests
themselves: independent references and toy models.

- ``toy_analysis``: a toy :class:`workbench.control.analysis.Analysis` with analytic gain derivatives;
- ``spec_cases``: the spec cases the gradient and spec-window tests share;
- ``beam_ritz``: Rayleigh-Ritz beam frequencies, the independent reference of the beam tests;
- ``rotors``: the uniform articulated rotor of the rotor and MBC tests;
- ``lctr2``: the LCTR2 model variants, cached trims and linear models, mode identification;
- ``trims``: two trims of one aircraft compared at the natural scale of each quantity.
"""
