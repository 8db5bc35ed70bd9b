"""The ``design`` command-line interface: argument parsing and printing, nothing else.

Public: :func:`main` (the ``design`` entry point) and :func:`build_parser`. The modules behind it
are thin adapters from arguments to the package's public functions: ``main`` (parser and the
design/spec/model sub-commands), ``aircraft`` (``design trim``, ``linearize``, ``modes``) and
``rotor`` (``design rotor``, the isolated-rotor trim). Every error a user can cause is a
:class:`workbench.WorkbenchError`, printed as one line with exit status 2.
"""
from workbench.cli.main import build_parser, main

__all__ = ["build_parser", "main"]
