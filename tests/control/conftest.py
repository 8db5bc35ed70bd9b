"""Shared fixtures of the control tests: the two shipped designs, assembled once per session."""
from pathlib import Path

import pytest

from workbench.design import load_design

DESIGNS = Path(__file__).resolve().parents[2] / "designs"


@pytest.fixture(scope="session")
def heave():
    """(plant, Architecture) of the heave design with every block (tests/control/data)."""
    design = load_design(Path(__file__).resolve().parent / "data" / "heave_all_blocks.yaml")
    return design.plant, design.architecture


@pytest.fixture(scope="session")
def latdir():
    """(plant, Architecture) of designs/lctr_hover_latdir.yaml."""
    design = load_design(DESIGNS / "lctr_hover_latdir.yaml")
    return design.plant, design.architecture
