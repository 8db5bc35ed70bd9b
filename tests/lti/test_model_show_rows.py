"""``design model show`` prints every row of a model's derivative table, whatever its state names.

Independent sources: the matrices the model was built from (every entry of A and B must appear
once, in its row and column) and the published model's own YAML file (a known derivative).
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import yaml

from workbench.cli import main
from workbench.lti import LinearModel

PUBLISHED = Path(__file__).resolve().parents[2] / "models" / "published"


def _arbitrary_model(states, inputs, seed):
    """A model from seeded random A, B (a third of the entries zero), states named as given."""
    rng = np.random.default_rng(seed)
    n, m = len(states), len(inputs)
    A = rng.normal(scale=10.0, size=(n, n)) * (rng.random((n, n)) > 1 / 3)
    B = rng.normal(size=(n, m)) * (rng.random((n, m)) > 1 / 3)
    return LinearModel(A, B, np.eye(n), states=states, inputs=inputs, name="arbitrary")


def _show(capsys, path, *options):
    assert main(["model", "show", str(path), *options]) == 0
    return capsys.readouterr().out


def _table_rows(out):
    """``{row label: [cell text, ...]}`` of the body rows of the rich tables in ``design model show``
    output (the header row is drawn with other characters)."""
    rows = {}
    for line in out.splitlines():
        if line.startswith("│"):
            cells = [c.strip() for c in line.strip("│").split("│")]
            rows[cells[0]] = cells[1:]
    return rows


def test_every_entry_of_a_and_b_of_an_unconventionally_named_model_is_shown_once(tmp_path, capsys):
    """States x1..x5 and inputs c1, c2 match no convention: every equation is a d(x)/dt row with
    every state and input as a column, each value the matrix entry (json exactly, the table to
    its printed 4 digits) and no entry printed twice."""
    states, inputs = [f"x{k}" for k in range(1, 6)], ["c1", "c2"]
    model = _arbitrary_model(states, inputs, seed=7)
    path = model.save(tmp_path / "arbitrary.npz")

    doc = json.loads(_show(capsys, path, "--format", "json"))
    table = doc["derivatives"]
    assert list(table) == [f"d({s})/dt" for s in states]
    assert doc["row_labels"] == {s: f"d({s})/dt" for s in states}
    for i, row in enumerate(table.values()):
        assert list(row) == states + inputs
        assert [row[s] for s in states] == model.A[i].tolist()
        assert [row[u] for u in inputs] == model.B[i].tolist()

    rows = _table_rows(_show(capsys, path))
    assert list(rows) == list(table)                # one row per state, and no other table
    expected = np.hstack([model.A, model.B])
    shown = np.array([[float(c) for c in cells] for cells in rows.values()])
    assert shown.shape == expected.shape            # every entry once
    np.testing.assert_allclose(shown, expected, rtol=5e-4, atol=0)


def test_conventional_and_other_names_mix_row_by_row(tmp_path, capsys):
    """A model whose states are partly conventional: u and q take X and M, the others d(.)/dt;
    the json rows are the matrices' rows (exactly)."""
    states, inputs = ["u", "flap", "q", "theta", "lag_dot"], ["dlon"]
    model = _arbitrary_model(states, inputs, seed=11)
    doc = json.loads(_show(capsys, model.save(tmp_path / "mixed.npz"), "--format", "json"))
    assert list(doc["derivatives"]) == ["X", "d(flap)/dt", "M", "d(theta)/dt", "d(lag_dot)/dt"]
    np.testing.assert_array_equal([[r[c] for c in states] for r in doc["derivatives"].values()], model.A)
    np.testing.assert_array_equal([[r["dlon"]] for r in doc["derivatives"].values()], model.B)


def test_published_lctr_model_keeps_its_conventional_labels(capsys):
    """hover_latdir_multibody (Eqn 5.34): rows Y, L, N, the mode's rate row as eta, the
    kinematic rows d(phi)/dt and d(eta)/dt; L_p, N_dped and eta_dlat as the model file states."""
    source = yaml.safe_load((PUBLISHED / "hover_latdir_multibody.yaml").read_text())
    doc = json.loads(_show(capsys, "hover_latdir_multibody", "--format", "json"))
    table = doc["derivatives"]
    assert list(table) == ["Y", "L", "N", "d(phi)/dt", "eta", "d(eta)/dt"]
    assert table["L"]["p"] == source["L"]["p"] == 0.785
    assert table["N"]["dped"] == source["controls"]["dped"]["N"]
    assert table["eta"]["dlat"] == source["controls"]["dlat"]["eta"]
    assert table["d(eta)/dt"] == {"v": 0.0, "p": 0.0, "r": 0.0, "phi": 0.0, "eta_dot": 1.0, "eta": 0.0,
                                  "dlat": 0.0, "dped": 0.0}
    rows = _table_rows(_show(capsys, "hover_latdir_multibody"))
    assert list(rows) == list(table)
