"""YAML inputs are safe by construction: UTF-8 text, plain types only, YAML 1.2 numbers,
bounded alias expansion; each refusal is one located line, also through the CLI (exit 2).

Independent sources: the YAML 1.2 core schema (the spec's resolution of ``1e-5``, ``yes``,
``010``) and the file bytes the tests write.
"""
from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest

from workbench.config import MAX_YAML_NODES, load_yaml, loads_yaml
from workbench.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]


def test_core_schema_numbers_booleans_and_strings():
    """YAML 1.2 core schema: exponents without a dot are floats, only true/false are booleans,
    decimal integers are base 10, dates and yes/no/on/off stay strings."""
    doc = loads_yaml("a: 1e-5\nb: 3e300\nc: 1.0e300\nd: yes\ne: off\nf: 010\ng: 0x1F\nh: 2024-01-01\n"
                     "i: true\nj: null\nk: -2.5E+3\n")
    assert doc == {"a": 1e-5, "b": 3e300, "c": 1e300, "d": "yes", "e": "off", "f": 10, "g": 31,
                   "h": "2024-01-01", "i": True, "j": None, "k": -2500.0}


@pytest.mark.parametrize("text, words", [
    ("a: !!python/tuple [1, 2]\n", ["tag", "python/tuple"]),
    ("a: !!python/object/apply:os.system {args: [echo]}\n", ["tag", "python/object"]),
    ("a: !!binary aGVsbG8=\n", ["tag", "binary"]),
    ("a: !local {b: 1}\n", ["tag", "!local"]),
    ("b: 1\na: !!set {x: null}\n", ["tag", "set"]),
    ("? [a, b]\n: 1\n", ["key must be a plain name"]),
    ("a: &x [1, *x]\n", ["recursive alias"]),
])
def test_tags_complex_keys_and_recursive_aliases_are_located_errors(text, words):
    """Every non-plain construct is refused at its line, in one line (mappings and sequences
    too, not only scalars)."""
    with pytest.raises(ConfigError) as exc:
        loads_yaml(text, source="f.yaml")
    message = str(exc.value)
    assert message.startswith("f.yaml:") and "\n" not in message
    assert all(w in message for w in words), message


def test_alias_bomb_is_refused_quickly():
    """A 1 kB "billion laughs" (9 levels of 9 aliases, 9^9 nodes) stops at the node bound."""
    rows = ["l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    rows += [f"l{k}: &l{k} [{', '.join([f'*l{k - 1}'] * 9)}]" for k in range(1, 9)]
    text = "\n".join(rows) + "\n"
    assert len(text) < 1100
    started = time.perf_counter()
    with pytest.raises(ConfigError, match=f"more than {MAX_YAML_NODES} nodes"):
        loads_yaml(text, source="bomb.yaml")
    assert time.perf_counter() - started < 30.0    # the old loader hung for more than 30 s


@pytest.mark.parametrize("data, words", [
    (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", ["not UTF-8 text", "0x89"]),
    ("name: caf\u00e9\n".encode("latin-1"), ["not UTF-8 text", "0xe9"]),
    (b"name: a\x00b\n", ["invalid YAML", "unacceptable character"]),
])
def test_files_that_are_not_utf8_text_are_refused_with_their_name(tmp_path, data, words):
    """A binary or Latin-1 file is one line naming the file; a UTF-8 BOM is accepted."""
    path = tmp_path / "input.yaml"
    path.write_bytes(data)
    with pytest.raises(ConfigError) as exc:
        load_yaml(path)
    assert str(path) in str(exc.value) and all(w in str(exc.value) for w in words), str(exc.value)
    path.write_bytes("\ufeffname: caf\u00e9\n".encode("utf-8"))
    assert load_yaml(path) == {"name": "caf\u00e9"}


@pytest.mark.parametrize("command", [["run"], ["model", "show"], ["modes"], ["specs", "--set"]])
def test_the_cli_refuses_a_binary_input_in_one_line(tmp_path, command):
    """Design, model, aircraft and spec-set inputs through the CLI: exit 2, one line, no
    traceback."""
    path = tmp_path / "binary.yaml"
    path.write_bytes(bytes(range(256)))
    proc = subprocess.run([sys.executable, "-m", "workbench.cli", *command, str(path)], cwd=tmp_path,
                          capture_output=True, text=True, timeout=120)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2 and len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert "not UTF-8 text" in lines[0] and str(path) in lines[0]


def test_airfoil_table_that_is_not_utf8_is_a_located_error(tmp_path):
    """The other text input of an aircraft model, an airfoil CSV table, is held to UTF-8 too."""
    from workbench.aircraft.airfoil import load_airfoil_csv

    path = tmp_path / "foil.csv"
    path.write_bytes("alpha_deg,mach,cl,cd\n0,0,0,0.01 \u00b0\n".encode("latin-1"))
    with pytest.raises(ConfigError) as exc:
        load_airfoil_csv(path)
    assert str(path) in str(exc.value) and "UTF-8" in str(exc.value)


def test_dump_yaml_round_trips_strings_that_look_like_numbers():
    """What the workbench writes (model files, sweep points) reads back unchanged: the dumper
    quotes by the loader's own YAML 1.2 rules."""
    from workbench.config import dump_yaml

    data = {"names": ["1e3", "true", "null", "010", "yes", "-2.5E+3", "0x1F", ""], "x": 1e-5, "n": 10,
            "flag": False, "none": None}
    assert loads_yaml(dump_yaml(data)) == data
