"""Results several specs of one evaluation share (the scan grids of a path, the margins of a
loop), computed once even when the specs run interleaved.

Specs that run one after the other find a finished result; specs that run in lockstep
(:mod:`workbench.specs.lockstep`) may find one still being computed by another spec, marked
:class:`Pending`: they then wait for it through the store's ``wait`` hook (the lockstep runner
parks the waiting spec until the computing one has finished) instead of computing it twice.
"""
from __future__ import annotations

from typing import Any, Callable

#: What :meth:`SharedStore.lookup` returns for a key nobody has computed.
MISSING = object()


class Pending:
    """A shared result still being computed: its value, or the exception it ended with, once
    :attr:`done`."""

    def __init__(self):
        self.done = False
        self.value: Any = None
        self.error: BaseException | None = None

    def finish(self, value=None, error: BaseException | None = None):
        """Record the outcome (a value, or the exception the computation raised)."""
        self.done, self.value, self.error = True, value, error

    def result(self):
        """The value, or raise the computation's exception."""
        if self.error is not None:
            raise self.error
        return self.value


class SharedStore(dict):
    """A dict of shared results with compute-once semantics.

    Parameters
    ----------
    wait : callable, optional
        ``wait(pending) -> value``: block the calling spec until ``pending`` is done (given by
        the lockstep runner; without it the specs run one after the other and never meet a
        pending result).
    """

    def __init__(self, wait: Callable[[Pending], Any] | None = None):
        super().__init__()
        self.wait = wait

    def lookup(self, key):
        """The result stored under ``key`` (waiting for it if it is being computed), or
        :data:`MISSING`."""
        hit = self.get(key, MISSING)
        if isinstance(hit, Pending):
            if self.wait is None:
                raise RuntimeError(f"shared result {key!r} requested while it is being computed")
            return self.wait(hit)
        return hit

    def compute(self, key, compute: Callable[[], Any]):
        """``compute()`` stored under ``key``; while it runs, ``key`` is :class:`Pending` for
        other specs. A computation that raises stores nothing (the others see the exception)."""
        pending = self[key] = Pending()
        try:
            value = compute()
        except BaseException as exc:
            del self[key]
            pending.finish(error=exc)
            raise
        self[key] = value
        pending.finish(value)
        return value

    def child(self, key) -> "SharedStore":
        """The sub-store under ``key`` (made on first use), with the same ``wait`` hook."""
        sub = self.get(key)
        if sub is None:
            sub = self[key] = SharedStore(self.wait)
        return sub


__all__ = ["MISSING", "Pending", "SharedStore"]
