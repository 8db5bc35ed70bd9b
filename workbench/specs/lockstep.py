"""Evaluate a spec set against one analysis in lockstep, so that the frequency-response requests
of all specs are answered together.

Most of a spec set's work is small: each spec refines its crossings and peaks with a few
frequency points per step (:func:`~workbench.specs.frequency_function.solve_brackets`,
:func:`~workbench.specs.frequency_function.maximize`), and each step waits for the last. Run
one spec after the other, the 65 specs of the full-order LCTR2 design make ~500 such requests,
each a separate evaluation of controller, plant and closed loop. Run in lockstep, every spec
advances to its next request, the requests of all specs are answered in one batch
(``analysis.responses``, e.g. :meth:`workbench.control.closed_loop.DesignAnalysis.responses`),
and every spec resumes: a few dozen batches instead of hundreds of calls.

How: each spec runs in its own thread, but only one thread runs at a time and always in the
same order (a baton, a plain lock, passed from spec to spec in list order, then to the
coordinator, which answers the batch), so the evaluation is deterministic: the same requests in the same batches
on every run, and no two specs ever touch shared state at once. Results several specs share
(:mod:`workbench.specs.shared_store`) are computed once: a spec that needs one another spec is
still computing waits (is parked) until it is done. A spec's exception is re-raised by
:func:`evaluate_specs` as if the specs had run one after the other (the first in list order).

An analysis without ``responses`` is evaluated one spec after the other, as before.
"""
from __future__ import annotations

import threading
from typing import Any, Sequence

#: States of a spec task.
_READY, _REQUEST, _PARKED, _DONE = "ready", "request", "parked", "done"


class _Aborted(BaseException):
    """The coordinator stopped (an error of its own): unwinds a waiting spec's thread."""


class _Task:
    """One spec's evaluation: its state, what it waits for, and its baton (an event set when it
    may run)."""

    def __init__(self, index: int, spec):
        self.index, self.spec = index, spec
        self.state = _READY
        self.request = None            # (kind, axis, w, gradient) while waiting for a response
        self.answer: Any = None        # the response, or an exception to raise in the task
        self.pending = None            # the shared result a parked task waits for
        self.result: Any = None
        self.error: BaseException | None = None
        # the baton: a plain lock, held by the coordinator while it is not this task's turn (a
        # lock hand-over costs ~5 us, an Event's condition variable ~90 us on a loaded machine)
        self.turn = threading.Lock()
        self.turn.acquire()
        self.thread: threading.Thread | None = None


class LockstepAnalysis:
    """The analysis as the specs of one lockstep evaluation see it: ``response`` is batched, the
    rest of the analysis (gains, closed-loop matrix, ...) is the wrapped one's.

    Parameters
    ----------
    analysis : Analysis
        Must provide ``responses(requests)``.
    """

    def __init__(self, analysis):
        self._analysis = analysis
        self._back = threading.Lock()            # released when the running task gives the baton back
        self._back.acquire()
        self._aborted = False
        self._tasks: dict[int, _Task] = {}       # by thread identity
        self._following: dict[int, _Task] = {}   # the next task of the current round, by index

    def __getattr__(self, name):
        # everything but response/wait_for is the wrapped analysis' (only one thread runs at
        # a time, so its caches are used as in a sequential evaluation)
        return getattr(self.__dict__["_analysis"], name)

    # ------------------------------------------------------------------ called by the specs
    def response(self, kind: str, axis: str, w, gradient: bool = False, frequency_derivative: bool = False):
        """``analysis.response`` answered in the next batch (see the module docstring)."""
        task = self._tasks.get(threading.get_ident())
        if task is None:                          # not a spec task (e.g. the caller's thread)
            if frequency_derivative:
                return self._analysis.response(kind, axis, w, gradient, frequency_derivative=True)
            return self._analysis.response(kind, axis, w, gradient)
        task.request = (kind, axis, w, gradient) + ((True,) if frequency_derivative else ())
        self._yield(task, _REQUEST)
        answer, task.answer = task.answer, None
        if isinstance(answer, BaseException):
            raise answer
        return answer

    def wait_for(self, pending):
        """Park the calling spec until the shared result ``pending`` is done; its value (the
        wait hook of :class:`~workbench.specs.shared_store.SharedStore`)."""
        task = self._tasks.get(threading.get_ident())
        if task is None:
            raise RuntimeError("a shared result is being computed by a spec that is not running")
        if not pending.done:
            task.pending = pending
            self._yield(task, _PARKED)
            task.pending = None
        return pending.result()

    # ------------------------------------------------------------------ the baton
    def _wait_turn(self, task: _Task):
        task.turn.acquire()
        if self._aborted:
            raise _Aborted

    def _pass_baton(self, task: _Task):
        """Hand the baton to the task after ``task`` in this round's order, or back to the
        coordinator after the last (one hand-over per task per round, not two)."""
        following = self._following.get(task.index)
        if following is None:
            self._back.release()
        else:
            following.state = _READY
            following.turn.release()

    def _yield(self, task: _Task, state: str):
        """Pass the baton on and wait for it again."""
        task.state = state
        self._pass_baton(task)
        self._wait_turn(task)

    def _run_task(self, task: _Task, gradient: bool):
        try:
            self._wait_turn(task)
            task.result = task.spec.evaluate(self, gradient=gradient)
        except _Aborted:
            pass
        except BaseException as exc:              # re-raised by evaluate_specs, in list order
            task.error = exc
        task.state = _DONE
        self._pass_baton(task)

    def _run_round(self, order: list):
        """Let every task of ``order`` run to its next request (or its end), in order."""
        self._following = {a.index: b for a, b in zip(order, order[1:])}
        order[0].state = _READY
        order[0].turn.release()
        self._back.acquire()

    def run(self, specs: Sequence, gradient: bool) -> list:
        """Evaluate ``specs`` (in lockstep); their results in order."""
        tasks = [_Task(k, spec) for k, spec in enumerate(specs)]
        for task in tasks:
            task.thread = threading.Thread(target=self._run_task, args=(task, gradient),
                                           name=f"spec-{task.index}", daemon=True)
            task.thread.start()
            self._tasks[task.thread.ident] = task
        try:
            runnable = list(tasks)
            while runnable:
                self._run_round(runnable)
                waiting = [t for t in tasks if t.state == _REQUEST]
                if waiting:
                    answers = self._analysis.responses([t.request for t in waiting])
                    for t, answer in zip(waiting, answers):
                        t.request, t.answer = None, answer
                runnable = [t for t in tasks if t.state == _REQUEST
                            or (t.state == _PARKED and t.pending.done)]
                if not runnable and any(t.state == _PARKED for t in tasks):
                    raise RuntimeError("lockstep evaluation: every spec waits for a shared result")
        except BaseException:
            self._aborted = True
            for task in tasks:
                if task.state != _DONE and task.turn.locked():
                    task.turn.release()
            raise
        finally:
            for task in tasks:
                task.thread.join()
        for task in tasks:
            if task.error is not None:
                raise task.error
        return [task.result for task in tasks]


def evaluate_specs(specs: Sequence, analysis, gradient: bool = False) -> list:
    """Every spec of ``specs`` at ``analysis`` (``Spec.evaluate`` of each, in order).

    Parameters
    ----------
    specs : sequence of Spec
    analysis : Analysis
        With ``responses(requests)`` the specs run in lockstep and their frequency-response
        requests are answered in batches (module docstring); without it one after the other.
    gradient : bool
        Also the gradients.

    Returns
    -------
    list of SpecResult
    """
    if not hasattr(analysis, "responses") or len(specs) < 2:
        return [spec.evaluate(analysis, gradient=gradient) for spec in specs]
    return LockstepAnalysis(analysis).run(specs, gradient)


__all__ = ["LockstepAnalysis", "evaluate_specs"]
