"""The design-file reference (``workbench.design.schema``, rendered as ``docs/design_file.md``)
against the loaders it documents.

The schema is hand-written data, so each test pins it to an independent source: the committed
document to the renderer, the documented keys to the key lists the loaders check (imported, or
read from the loaders' source where a list is written inline), the documented defaults to what
the loaders, the trim and the optimiser actually use, and the committed design and spec-set
files to the documented paths.
"""
import ast
import inspect
import math
import re
from pathlib import Path
from types import SimpleNamespace

import pytest
import yaml

from workbench.design import architecture_file, design_file, plant_source, spec_sets
from workbench.design.architecture_file import (ARCHITECTURE_KEYS, AXIS_KEYS, COMMAND_MODEL_TYPES, FEEDBACK_KEYS,
                                                GAIN_KEYS, read_architecture, read_gains)
from workbench.design.design_file import DESIGN_SECTIONS, DMO_KEYS, OPTIMIZER_KEYS, DmoSection
from workbench.design.plant_source import CONDITION_KEYS, PLANT_KEYS
from workbench.design.schema import (COMMAND_MODEL_KINDS, DMO_DEFAULTS, FIELDS, FIELDS_BY_PATH, OPTIMIZER_DEFAULTS,
                                     REGENERATE, main, render_markdown)
from workbench.design.spec_sets import ENTRY_KEYS, FILE_KEYS, SECTION_KEYS
from workbench.errors import ConfigError

ROOT = Path(__file__).resolve().parents[2]
AXIS = "architecture.axes.<axis>"
NOTCH_KEYS_AT = (f"{AXIS}.notches.feedforward[]", f"{AXIS}.notches.feedback[]", f"{AXIS}.feedback[].notches[]",
                 f"{AXIS}.structural[].notches[]")

#: Key lists the loaders write inline in ``check_keys(mapping, [...])``, by (function, first key):
#: the schema paths whose keys they are. A new inline list fails the test until it is added here.
INLINE_KEY_LISTS = {
    ("_notches", "frequency"): NOTCH_KEYS_AT,
    ("_actuator", "natural_frequency_hz"): ("architecture.actuators", f"{AXIS}.actuator_dynamics"),
    ("_command_model", "type"): (f"{AXIS}.command_model",),
    ("_inverse", "type"): (f"{AXIS}.inverse",),
    ("_crossfeed", "to"): (f"{AXIS}.crossfeeds[]",),
    ("_axis", "feedforward"): (f"{AXIS}.notches",),
    ("_signals", "left"): ("architecture.signals.<signal>.isolate",),
    ("_nacelles", "torque"): ("architecture.nacelles[]",),
    ("_turbulence", "provenance"): ("architecture.turbulence",),
    ("_turbulence", "gain"): ("architecture.turbulence.filters.<axis>",),
}
#: The key tuples the loaders import; ``check_keys`` may take no other named list.
NAMED_KEY_LISTS = {"DESIGN_SECTIONS", "OPTIMIZER_KEYS", "DMO_KEYS", "PLANT_KEYS", "CONDITION_KEYS",
                   "ARCHITECTURE_KEYS", "AXIS_KEYS", "FEEDBACK_KEYS", "GAIN_KEYS", "ENTRY_KEYS", "SECTION_KEYS",
                   "FILE_KEYS"}
LOADERS = (design_file, plant_source, architecture_file, spec_sets)


def _inline_key_lists():
    """``{(function, first key): keys}`` of every literal list passed to ``check_keys`` by the
    loaders, after checking that every named list they pass is one of NAMED_KEY_LISTS."""
    found = {}
    for module in LOADERS:
        tree = ast.parse(Path(module.__file__).read_text(encoding="utf-8"))
        for func in (n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)):
            for call in (n for n in ast.walk(func) if isinstance(n, ast.Call)):
                name = getattr(call.func, "id", getattr(call.func, "attr", None))
                if name != "check_keys" or len(call.args) < 2:
                    continue
                arg = call.args[1]
                if isinstance(arg, (ast.List, ast.Tuple)) and all(isinstance(e, ast.Constant) for e in arg.elts):
                    keys = tuple(e.value for e in arg.elts)
                    found[(func.name, keys[0])] = keys
                    continue
                names = {n.id for n in ast.walk(arg) if isinstance(n, ast.Name) and n.id.lstrip("_").isupper()}
                unknown = names - NAMED_KEY_LISTS
                assert not unknown, (f"{module.__name__}.{func.name} checks keys against {unknown}: document "
                                     "them in workbench/design/schema.py and add them to this test")
    return found


def _accepted() -> dict[str, set[str]]:
    """Every mapping of a design (or spec-set) file, by schema path, with the keys its loader
    accepts (empty: only names the user chooses, ``<axis>``)."""
    accepted = {
        "": set(DESIGN_SECTIONS), "plant": set(PLANT_KEYS), "plant.condition": set(CONDITION_KEYS),
        "plant.condition.nacelle_deg": set(), "architecture": set(ARCHITECTURE_KEYS),
        "architecture.signals": set(), "architecture.signals.<signal>.combine": set(),
        # _signals accepts exactly one of these two keys per signal (not through check_keys)
        "architecture.signals.<signal>": {"combine", "isolate"},
        "architecture.turbulence.filters": set(), "architecture.axes": set(), AXIS: set(AXIS_KEYS),
        # the loader's own exclusions (checked by test_feedback_key_exclusions_are_the_loaders)
        f"{AXIS}.feedback[]": set(FEEDBACK_KEYS) - {"pi_ratio"},
        f"{AXIS}.structural[]": set(FEEDBACK_KEYS) - {"reference", "integral_ratio"},
        "gains": set(), "gains.<gain>": set(GAIN_KEYS), "specs": set(SECTION_KEYS), "specs.override": set(),
        "specs.override.<key>": {"type"}, "specs.add[]": set(ENTRY_KEYS), "optimizer": set(OPTIMIZER_KEYS),
        "dmo": set(DMO_KEYS), "<spec_set>": set(FILE_KEYS), "<spec_set>.specs[]": set(ENTRY_KEYS),
    }
    inline = _inline_key_lists()
    unmapped = set(inline) - set(INLINE_KEY_LISTS)
    assert not unmapped, (f"new check_keys lists {sorted(unmapped)} in the loaders: document their keys in "
                          "workbench/design/schema.py and map them in INLINE_KEY_LISTS")
    assert set(INLINE_KEY_LISTS) <= set(inline), "INLINE_KEY_LISTS names a key list the loaders no longer have"
    for ident, parents in INLINE_KEY_LISTS.items():
        for parent in parents:
            accepted[parent] = set(inline[ident])
    return accepted


def test_document_is_the_rendered_schema():
    """docs/design_file.md is exactly what the schema renders, so the reference cannot drift
    from the data the tests below check; the message says how to regenerate it."""
    path = ROOT / "docs" / "design_file.md"
    assert path.is_file(), f"docs/design_file.md is missing: run {REGENERATE}"
    assert path.read_text(encoding="utf-8") == render_markdown(), \
        f"docs/design_file.md is out of date: run {REGENERATE}"


def test_check_and_write(tmp_path, capsys):
    """``--check`` exits 1 on a stale file and 0 once ``--write`` has rewritten it (the two
    commands the test message and the module docstring tell a user to run)."""
    target = tmp_path / "design_file.md"
    target.write_text("stale\n", encoding="utf-8")
    assert main(["--check", "--file", str(target)]) == 1
    assert "out of date" in capsys.readouterr().err
    assert main(["--write", "--file", str(target)]) == 0
    assert main(["--check", "--file", str(target)]) == 0
    assert target.read_text(encoding="utf-8") == render_markdown()


def test_every_field_is_complete_and_has_a_documented_parent():
    """Paths are unique, every row says type, default, meaning and example, and every field
    except a top-level one or a spec-set file's lies under a documented field (so the tables
    form one tree a reader can follow from its section)."""
    assert len(FIELDS_BY_PATH) == len(FIELDS), "two fields share a path"
    for f in FIELDS:
        assert f.type and f.default and f.meaning and f.example, f.path
        if f.parent not in ("", "<spec_set>"):
            assert f.parent in FIELDS_BY_PATH, f"{f.path}: its parent {f.parent} is not documented"


def test_schema_covers_exactly_the_keys_the_loaders_accept():
    """Every key a loader accepts is documented under the mapping it belongs to, and every
    documented key is one a loader accepts there: adding a key to a loader (a named tuple or
    an inline check_keys list) without documenting it, or documenting a key no loader reads,
    fails here."""
    accepted = _accepted()
    for f in FIELDS:
        assert f.parent in accepted, f"{f.path}: no loader reads a mapping at {f.parent!r}"
        if not f.is_placeholder:
            assert f.key in accepted[f.parent], f"{f.path}: {f.key!r} is not accepted under {f.parent!r}"
    for parent, keys in accepted.items():
        documented = {f.key for f in FIELDS if f.parent == parent}
        assert keys <= documented, f"{parent or 'top level'}: undocumented keys {sorted(keys - documented)}"


def test_feedback_key_exclusions_are_the_loaders():
    """The exclusions _accepted makes from FEEDBACK_KEYS are the loader's: a rigid-body entry
    rejects pi_ratio, a structural entry rejects reference and integral_ratio."""
    axis = {"stick": "s", "actuator": "a", "response": "phi", "command_model": {"type": "acah"}}
    with pytest.raises(ConfigError, match="pi_ratio"):
        read_architecture({"axes": {"roll": {**axis, "feedback": [{"signal": "phi", "proportional": 1.0,
                                                                   "pi_ratio": 2.0}]}}})
    with pytest.raises(ConfigError, match="reference"):
        read_architecture({"axes": {"roll": {**axis, "structural": [{"signal": "x", "proportional": 1.0,
                                                                     "reference": 0}]}}})
    with pytest.raises(ConfigError, match="integral_ratio"):
        read_architecture({"axes": {"roll": {**axis, "structural": [{"signal": "x", "proportional": 1.0,
                                                                     "integral_ratio": 2.0}]}}})


def test_command_model_types_are_documented():
    """Each command-model type the loader knows has its own line in the reference."""
    assert set(COMMAND_MODEL_KINDS) == set(COMMAND_MODEL_TYPES)
    cm = FIELDS_BY_PATH[f"{AXIS}.command_model.type"]
    for kind in COMMAND_MODEL_TYPES:
        assert kind in cm.type and f"{kind}:" in cm.meaning


def test_optimizer_and_dmo_defaults_are_the_optimisers():
    """The documented optimizer defaults are MinimaxOptions' (the design stage cannot import
    optimize, so schema writes them out), and the DMO defaults are what dmo_settings uses for
    a dmo: section that gives only its specs."""
    from workbench.optimize.dmo import dmo_settings
    from workbench.optimize.minimax import MinimaxOptions

    options = MinimaxOptions()
    for key in OPTIMIZER_KEYS:
        assert float(FIELDS_BY_PATH[f"optimizer.{key}"].default) == getattr(options, key), key
        assert OPTIMIZER_DEFAULTS[key] == getattr(options, key), key
    design = SimpleNamespace(path="d.yaml", file=SimpleNamespace(dmo=DmoSection(("DstBwG1.roll",))),
                             spec_ids=["DstBwG1.roll"], spec_types=["soft"], spec_index=lambda name: 0)
    settings = dmo_settings(design)
    for key in ("step_percent", "start_percent", "steps"):
        assert float(FIELDS_BY_PATH[f"dmo.{key}"].default) == getattr(settings, key) == DMO_DEFAULTS[key], key


def _doc(path):
    return yaml.safe_load(FIELDS_BY_PATH[path].default)


def test_documented_defaults_are_the_loaders():
    """Fields left out of a minimal architecture, gains and plant condition take the documented
    defaults: read back from the typed objects the loaders build (and from the trim command's
    signature for the condition)."""
    arch = read_architecture({
        "nacelles": [{"torque": "tq", "angle": "nac", "rate": "nac_dot", "proportional": 1.0}],
        "signals": {"mode": {"isolate": {"left": "a_l", "right": "a_r", "cg": "p_dot", "arm": 2.0}}},
        "axes": {
            "roll": {"stick": "s", "actuator": "a", "response": "phi", "command_model": {"type": "acah"},
                     "inverse": {"type": "fit", "output": "p"}, "crossfeeds": [{"to": "yaw", "output": "r"}],
                     "feedback": [{"signal": "phi", "proportional": "K"}],
                     "structural": [{"signal": "mode", "proportional": "K2"}]},
            "yaw": {"stick": "s2", "actuator": "b", "response": "r", "command_model": {"type": "yaw"},
                    "inverse": {"gain": 2.0, "time_constant": 0.5}},
        },
    })
    assert arch.delay_order == _doc("architecture.delay_order")
    assert arch.algebraic_loops == _doc("architecture.algebraic_loops")
    roll, yaw = arch.axes
    act = roll.actuator
    assert act.natural_frequency_hz == _doc("architecture.actuators.natural_frequency_hz")
    assert act.damping == _doc("architecture.actuators.damping")
    assert act.position_limit is None and _doc("architecture.actuators.position_limit") == "none"
    assert act.rate_limit is None and _doc("architecture.actuators.rate_limit") == "none"
    assert _doc(f"{AXIS}.delay") == "auto" and roll.delay == pytest.approx(2 * 0.7 / (2 * math.pi * 8.0))
    assert roll.inverse.fit_range == tuple(_doc(f"{AXIS}.inverse.range"))
    assert roll.inverse.order == roll.command_model.order - 1
    assert yaw.inverse.fit_output is None and _doc(f"{AXIS}.inverse.type") == "given"
    cf = roll.crossfeeds[0]
    assert cf.gain is None and _doc(f"{AXIS}.crossfeeds[].gain") == "fit"
    assert cf.fit_range == tuple(_doc(f"{AXIS}.crossfeeds[].range"))
    for entry, kind in zip(roll.feedback, ("feedback", "structural")):
        assert entry.derivative_filter == _doc(f"{AXIS}.{kind}[].derivative_filter")
        assert entry.integral_leak == _doc(f"{AXIS}.{kind}[].integral_leak")
    assert roll.feedback[0].reference == _doc(f"{AXIS}.feedback[].reference")
    assert _doc(f"{AXIS}.command_model.axis") == "lateral" and roll.command_model.damping == 1.0
    assert f"yaw {yaw.command_model.gain:g}" in FIELDS_BY_PATH[f"{AXIS}.command_model.gain"].default
    assert f"yaw {yaw.command_model.time_constant:g}" in FIELDS_BY_PATH[f"{AXIS}.command_model.time_constant"].default
    # antisymmetric (difference) unless symmetric: true
    assert _doc("architecture.signals.<signal>.isolate.symmetric") is False
    assert arch.signals[0].weights == {"a_l": 0.5, "a_r": -0.5, "p_dot": -2.0}
    ctrl = arch.nacelles[0].controller
    for key in ("integral_ratio", "derivative", "trim_deg", "limit_deg", "rate_limit_deg_s"):
        assert getattr(ctrl, key) == _doc(f"architecture.nacelles[].{key}"), key

    free, tied = read_gains({"K": {"initial": 1.0, "bounds": [0.0, 2.0]}, "T": {"tie": "K"}})
    assert (free.kind == "free") == _doc("gains.<gain>.free")
    assert tied.ratio == _doc("gains.<gain>.ratio")

    from workbench.aircraft.plant_cache import aircraft_plant

    params = inspect.signature(aircraft_plant).parameters
    for key in ("speed_kt", "climb_deg", "turn_rate_deg_s"):
        assert params[key].default == _doc(f"plant.condition.{key}"), key


def _pattern(path: str) -> re.Pattern:
    """A schema path as a regex over concrete paths (``<...>`` matches one key; the spec-set
    file's root ``<spec_set>`` only itself)."""
    parts = re.split(r"(<[^>]+>)", path)
    return re.compile("".join(r"[^.\[\]]+" if p.startswith("<") and p != "<spec_set>" else re.escape(p)
                              for p in parts) + r"\Z")


def _concrete_paths(node, prefix=""):
    """``(parent, path)`` of every mapping key below ``node`` (dots inside keys such as
    ``DstBwG1.roll`` kept out of the path syntax); list entries that are mappings add ``[]``."""
    if isinstance(node, dict):
        for key, value in node.items():
            path = f"{prefix}.{str(key).replace('.', '~')}" if prefix else str(key).replace(".", "~")
            yield prefix, path
            yield from _concrete_paths(value, path)
    elif isinstance(node, list):
        for item in node:
            yield from _concrete_paths(item, prefix + "[]")


def _undocumented(doc, root=""):
    """Concrete paths of ``doc`` under a documented mapping that match no documented field
    (mappings the schema leaves free-form, e.g. a spec's parameters, are not descended)."""
    fields = [_pattern(f.path) for f in FIELDS]
    parents = {_pattern(f.parent) for f in FIELDS}
    return [path for parent, path in _concrete_paths(doc, root)
            if any(p.match(parent) for p in parents) and not any(p.match(path) for p in fields)]


@pytest.mark.parametrize("design", sorted((ROOT / "designs").glob("*.yaml")), ids=lambda p: p.name)
def test_committed_design_files_use_only_documented_fields(design):
    """Every top-level and axis key of each committed design file is documented, and so is every
    other key it uses wherever the reference documents the mapping's keys."""
    doc = yaml.safe_load(design.read_text(encoding="utf-8"))
    for key in doc:
        assert key in FIELDS_BY_PATH, f"{design.name}: top-level {key!r} is not documented"
    for axis, fields in doc["architecture"]["axes"].items():
        for key in fields:
            assert f"{AXIS}.{key}" in FIELDS_BY_PATH, f"{design.name}: axes.{axis}.{key} is not documented"
    assert not _undocumented(doc), f"{design.name}: undocumented fields {_undocumented(doc)}"


@pytest.mark.parametrize("spec_set", sorted((ROOT / "specs").glob("*.yaml")), ids=lambda p: p.name)
def test_committed_spec_sets_use_only_documented_fields(spec_set):
    """The committed spec-set files use only the documented <spec_set> fields."""
    doc = yaml.safe_load(spec_set.read_text(encoding="utf-8"))
    assert not _undocumented(doc, "<spec_set>"), f"{spec_set.name}: undocumented {_undocumented(doc, '<spec_set>')}"
