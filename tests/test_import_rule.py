"""The one-way data flow holds in the code: no module imports a higher stage, not even inside a
function, and the optimiser imports nothing from ``aircraft``.

Independent source: the source text itself (every ``import`` statement, parsed with ``ast``,
wherever it stands), against the stage order the package docstring states.
"""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "workbench"
#: The data flow, lowest first (DESIGN.md "Data flows one way"; ``errors`` and ``config`` are
#: the common base every stage may use).
STAGES = ("errors", "config", "lti", "aircraft", "control", "specs", "design", "optimize", "simulation", "report",
          "cli")


def _stage(module: str) -> str | None:
    parts = module.split(".")
    if parts[0] != "workbench":
        return None
    return parts[1] if len(parts) > 1 else "workbench"


def _imports(path: Path) -> list[tuple[int, str]]:
    """Every workbench module an ``import`` anywhere in ``path`` names (line, module)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.append((node.lineno, node.module))
    return [(line, m) for line, m in out if m.split(".")[0] == "workbench"]


def _modules():
    return sorted(p for p in PACKAGE.rglob("*.py") if "__pycache__" not in p.parts)


def test_every_stage_is_in_the_order():
    """Every folder and top-level module of the package is a stage of the stated order."""
    found = {p.relative_to(PACKAGE).parts[0].removesuffix(".py") for p in _modules()}
    assert found - {"__init__"} <= set(STAGES), sorted(found - set(STAGES) - {"__init__"})


@pytest.mark.parametrize("path", _modules(), ids=lambda p: str(p.relative_to(ROOT)))
def test_no_module_imports_a_higher_stage(path):
    """A module of stage k imports only stages <= k. The top package may be imported (for
    ``__version__``: it loads only the errors eagerly; its front door sits above every stage)."""
    own = path.relative_to(PACKAGE).parts[0].removesuffix(".py")
    if own == "__init__":
        return
    level = STAGES.index(own)
    bad = []
    for line, module in _imports(path):
        stage = _stage(module)
        if stage not in (None, "workbench") and STAGES.index(stage) > level:
            bad.append(f"{path.relative_to(ROOT)}:{line}: {own} imports {module} ({stage} is above {own})")
    assert not bad, "\n".join(bad)


def test_the_optimiser_knows_nothing_of_aircraft():
    """``optimize`` reaches plants only through the design stage."""
    bad = [f"{p.name}:{line} {m}" for p in (PACKAGE / "optimize").glob("*.py") for line, m in _imports(p)
           if _stage(m) == "aircraft"]
    assert not bad, bad


def test_the_stated_order_matches_this_one():
    """The package docstring states the order of the stages this test enforces.

    (DESIGN.md lives outside the repository, in a shared folder CI does not version with the code,
    so it is not asserted here; the package docstring is the copy that travels with the code.)
    """
    import workbench

    doc_order = [w.strip("`") for w in workbench.__doc__.split("higher one):", 1)[1]
                 .split("See", 1)[0].replace("->", " ").replace(".", " ").split() if w.strip("`").isidentifier()]
    assert doc_order == [s for s in STAGES if s not in ("errors",)], doc_order
