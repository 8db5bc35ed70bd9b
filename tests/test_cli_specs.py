"""``design specs [NAME]`` (the spec library with parameters, defaults, Level boundaries and their
provenance) and the help string of every option of the ``design`` command."""
import argparse
import json
import subprocess
import sys
from pathlib import Path

from workbench.cli import build_parser, main
from workbench.specs.base import list_specs

ROOT = Path(__file__).resolve().parents[1]


def _run(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_specs_lists_the_library(capsys):
    """Without NAME every registered spec is listed, in the table and in JSON (one row per
    name of the registry, with its family and default type)."""
    code, out, _ = _run(capsys, "specs")
    assert code == 0
    for name in ("StbMgG1", "DstBwG1", "RmsAcG1"):
        assert name in out
    code, out, _ = _run(capsys, "specs", "--format", "json")
    rows = json.loads(out)
    assert code == 0 and [r["name"] for r in rows] == list_specs()
    row = next(r for r in rows if r["name"] == "StbMgG1")
    assert row["family"] == "stability" and row["default_type"] == "hard"


def test_specs_name_shows_parameters_and_boundaries(capsys):
    """StbMgG1's Level 1/2 boundaries are the 6 dB / 45 deg of Table 6.1 (MIL-F-9490D, marked
    "D:"), its Level 2/3 ones are marked assumed; both appear in the table and in JSON."""
    code, out, _ = _run(capsys, "specs", "StbMgG1")
    assert code == 0
    for text in ("gm_level12", "pm_level12", "gm_level23", "pm_level23", "w_range", "MIL-F-9490D", "assumed"):
        assert text in out
    code, out, _ = _run(capsys, "specs", "StbMgG1", "--format", "json")
    ref = json.loads(out)
    bounds = {b["parameter"]: b for b in ref["boundaries"] if b["axis"] == "all"}
    assert bounds["gm_level12"]["value"] == 6.0 and bounds["gm_level12"]["level"] == "1/2"
    assert bounds["pm_level12"]["value"] == 45.0 and bounds["pm_level12"]["provenance"].startswith("D:")
    assert bounds["gm_level23"]["level"] == "2/3" and bounds["gm_level23"]["provenance"].startswith("assumed")
    assert {p["name"] for p in ref["parameters"]} >= {"gm_level12", "w_range", "path"}


def test_specs_name_shows_per_axis_boundaries(capsys):
    """DstBwG1's per-axis Level 1/2 boundaries are the ADS-33E values of Sec. 6.3.4 (pitch
    0.5, yaw 0.7, heave 1.0 rad/s), each with its own provenance."""
    code, out, _ = _run(capsys, "specs", "DstBwG1", "--format", "json")
    assert code == 0
    level12 = {b["axis"]: b for b in json.loads(out)["boundaries"] if b["parameter"] == "level12"}
    assert {a: level12[a]["value"] for a in ("pitch", "yaw", "heave")} == {"pitch": 0.5, "yaw": 0.7, "heave": 1.0}
    assert "6.3.4" in level12["pitch"]["provenance"]


def test_unknown_spec_is_one_line_exit_2():
    """An unknown NAME is a user error: one line on stderr naming it, exit 2, no traceback."""
    proc = subprocess.run([sys.executable, "-m", "workbench.cli", "specs", "Nope"], capture_output=True,
                          text=True, cwd=ROOT)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Nope" in lines[0] and "StbMgG1" in lines[0]
    assert "Traceback" not in proc.stderr and not proc.stdout


def _parsers(parser, name="design"):
    """``(command, parser)`` of the parser and every sub-command below it."""
    yield name, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub, subparser in action.choices.items():
                yield from _parsers(subparser, f"{name} {sub}")


def test_every_option_and_subcommand_has_help():
    """Every argument, option and sub-command of every parser of ``design`` (the parser main()
    builds) says what it is in --help (-h itself excepted)."""
    missing = []
    commands = []
    for name, parser in _parsers(build_parser()):
        commands.append(name)
        for action in parser._actions:
            if isinstance(action, argparse._HelpAction):
                continue
            if not (action.help or "").strip() or action.help == argparse.SUPPRESS:
                missing.append(f"{name}: {'/'.join(action.option_strings) or action.dest}")
            if isinstance(action, argparse._SubParsersAction):
                missing += [f"{name} {choice.dest}" for choice in action._choices_actions
                            if not (choice.help or "").strip()]
    assert {"design specs", "design run", "design model show"} <= set(commands)
    assert not missing, f"no help string: {missing}"
