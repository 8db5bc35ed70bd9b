"""The lockstep evaluation of a spec set (workbench.specs.lockstep): the same results as
evaluating the specs one after the other, deterministic, requests batched, shared results
computed once, and errors raised as in the sequential order."""
from pathlib import Path

import numpy as np
import pytest

from workbench.design import load_design
from workbench.specs.base import shared_result
from workbench.specs.lockstep import LockstepAnalysis, evaluate_specs

DESIGNS = Path(__file__).resolve().parents[2] / "designs"


@pytest.fixture(scope="module")
def latdir():
    return load_design(DESIGNS / "lctr_hover_latdir.yaml")


def test_lockstep_equals_sequential_and_is_deterministic(latdir):
    """Every spec's normalized value equals the sequential evaluation's to roundoff (the same
    formulas, other batch sizes) and its gradient to the stencil's amplification of roundoff
    (the frequency derivative of a root is a 4-point difference with step 1e-6 relative:
    eps / 1e-6 ~ 1e-10, times the implicit-derivative conditioning); two lockstep runs agree
    bit for bit."""
    x = np.asarray(latdir.initial_gains) * 1.01
    sequential = [spec.evaluate(latdir.analysis(x), gradient=True) for spec in latdir.specs]
    first = evaluate_specs(latdir.specs, latdir.analysis(x), gradient=True)
    second = evaluate_specs(latdir.specs, latdir.analysis(x), gradient=True)
    for a, b, c in zip(sequential, first, second):
        assert (a.name, a.axis, a.level) == (b.name, b.axis, b.level)
        assert b.normalized == pytest.approx(a.normalized, rel=1e-11, abs=1e-12)
        np.testing.assert_allclose(b.gradient, a.gradient, rtol=1e-6, atol=1e-8 * max(1.0, np.abs(a.gradient).max()))
        assert c.normalized == b.normalized and np.array_equal(c.gradient, b.gradient)


class _CountingAnalysis:
    """A toy analysis: ``response`` returns ``w`` itself; counts batches and requests."""

    gain_names = ("k",)

    def __init__(self):
        self.batches = []

    def response(self, kind, axis, w, gradient=False):
        return np.asarray(w, dtype=float)

    def responses(self, requests):
        self.batches.append(len(requests))
        return [ValueError(f"bad path {axis}") if axis == "bad" else np.asarray(w, dtype=float)
                for kind, axis, w, gradient in requests]


class _StepSpec:
    """Asks ``steps`` responses one after the other; optionally shares one result."""

    def __init__(self, steps, share=None, axis="a", fail=None):
        self.steps, self.share, self.axis, self.fail = steps, share, axis, fail

    def evaluate(self, analysis, gradient=False):
        total = 0.0
        if self.share is not None:
            def compute():
                self.share.append(1)
                return float(analysis.response("k", "a", [10.0])[0] + analysis.response("k", "a", [1.0])[0])
            total += shared_result(analysis, "shared", False, compute)
        for k in range(self.steps):
            total += float(analysis.response("k", self.axis, [float(k)])[0])
        if self.fail is not None:
            raise self.fail
        return total


def test_requests_of_all_specs_are_batched_and_shared_results_computed_once():
    """Three specs of 4, 2 and 3 sequential steps, two of them first needing a shared result of
    2 steps: the first spec computes it while the third waits, and the 11 requests come in 6
    batches (rounds: shared+spec 2 twice, then the first spec alone while the third resumes,
    then the two together)."""
    analysis = _CountingAnalysis()
    computed = []
    specs = [_StepSpec(4, share=computed), _StepSpec(2), _StepSpec(3, share=computed)]
    results = evaluate_specs(specs, analysis)
    assert results == [11.0 + 6.0, 1.0, 11.0 + 3.0]
    assert computed == [1]
    assert analysis.batches == [2, 2, 1, 2, 2, 2]


def test_errors_reach_their_spec_and_are_raised_in_order():
    """A request's error is raised inside the spec that asked (the others go on); a spec's
    exception is raised by evaluate_specs (the first in list order) after every spec ended."""
    analysis = _CountingAnalysis()
    with pytest.raises(ValueError, match="bad path"):
        evaluate_specs([_StepSpec(2), _StepSpec(2, axis="bad"), _StepSpec(3)], analysis)
    with pytest.raises(KeyError):
        evaluate_specs([_StepSpec(1), _StepSpec(3, fail=KeyError("x")), _StepSpec(2, fail=TypeError())],
                       _CountingAnalysis())


def test_calls_outside_a_spec_task_go_straight_to_the_analysis():
    """The lockstep analysis used from the caller's own thread answers directly."""
    wrapped = LockstepAnalysis(_CountingAnalysis())
    assert wrapped.response("k", "a", [2.0])[0] == 2.0
    assert wrapped.gain_names == ("k",)
