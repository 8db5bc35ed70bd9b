"""No module reaches into another module's private names.

Contract (DESIGN.md, "How we write code"): a leading underscore marks a name private to the module
that defines it. This test parses every module of ``workbench/`` and fails on

- ``from workbench.<m> import _name`` (a private function, class or constant of another module),
- ``module._name`` where ``module`` is an imported workbench module,
- ``obj._name`` where ``_name`` is defined nowhere in the accessing module (neither assigned as
  ``self._name``/``cls._name``, nor a def/class/assignment of the module): the attribute then
  belongs to a class of another module.

Dunder names (``__name__``, ...) are public protocol and are allowed.
"""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "workbench"


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _defined_here(tree: ast.AST) -> set[str]:
    """Private names this module defines: defs, classes, assignments, attributes set on any object."""
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            names.add(node.id)
        elif isinstance(node, ast.Attribute) and isinstance(node.ctx, (ast.Store, ast.Del)):
            names.add(node.attr)
        elif isinstance(node, ast.arg):
            names.add(node.arg)
        elif isinstance(node, ast.alias):
            names.add(node.asname or node.name.split(".")[0])
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "setattr":
            if len(node.args) >= 2 and isinstance(node.args[1], ast.Constant) and isinstance(node.args[1].value, str):
                names.add(node.args[1].value)
    # dataclass / NamedTuple fields and class-level annotations
    for node in ast.walk(tree):
        if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
    return {n for n in names if _private(n)}


def _violations(path: Path) -> list[str]:
    tree = ast.parse(path.read_text(), filename=str(path))
    here = _defined_here(tree)
    modules = set()
    bad = []
    rel = path.relative_to(ROOT)
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("workbench"):
            for alias in node.names:
                if _private(alias.name):
                    bad.append(f"{rel}:{node.lineno}: imports private {node.module}.{alias.name}")
                else:
                    modules.add(alias.asname or alias.name)
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("workbench"):
                    modules.add(alias.asname or alias.name.split(".")[0])
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and _private(node.attr) and isinstance(node.ctx, ast.Load):
            base = node.value
            if isinstance(base, ast.Name) and base.id in modules:
                bad.append(f"{rel}:{node.lineno}: uses private {base.id}.{node.attr}")
            elif node.attr not in here:
                bad.append(f"{rel}:{node.lineno}: uses {node.attr}, private to another module")
    return bad


@pytest.mark.parametrize("path", sorted(p for p in PACKAGE.rglob("*.py") if "__pycache__" not in p.parts),
                         ids=lambda p: str(p.relative_to(ROOT)))
def test_no_module_uses_another_modules_private_names(path):
    """A module reads only its own underscore names (see the module docstring for the rule)."""
    bad = _violations(path)
    assert not bad, "\n".join(bad)
