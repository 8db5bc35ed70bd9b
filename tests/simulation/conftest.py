"""Shared fixtures of the simulation tests: the two published-plant hover designs, loaded once."""
from pathlib import Path

import pytest

from workbench.design import load_design

DESIGNS = Path(__file__).resolve().parents[2] / "designs"


@pytest.fixture(scope="session")
def heave():
    """The Design of designs/lctr_hover_heave.yaml (published heave plant, 14 closed-loop states)."""
    return load_design(DESIGNS / "lctr_hover_heave.yaml")


@pytest.fixture(scope="session")
def latdir():
    """The Design of designs/lctr_hover_latdir.yaml (published lat/dir multi-body plant)."""
    return load_design(DESIGNS / "lctr_hover_latdir.yaml")
