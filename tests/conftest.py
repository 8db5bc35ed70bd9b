"""Session-wide test helpers: the fuzz suite's case count, printed in the terminal summary."""
from __future__ import annotations

import pytest

FUZZ_LOG = pytest.StashKey[dict]()


@pytest.fixture(scope="session")
def fuzz_log(request) -> dict:
    """``{kind of file: [commands refused (exit 2), commands that succeeded (exit 0)]}``,
    filled by ``tests/test_fuzz_inputs.py``."""
    return request.config.stash.setdefault(FUZZ_LOG, {})


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    log = config.stash.get(FUZZ_LOG, None)
    if not log:
        return
    failed = [r for r in terminalreporter.stats.get("failed", []) if "test_fuzz_inputs" in r.nodeid]
    total = sum(sum(v) for v in log.values())
    parts = ", ".join(f"{kind} {refused + ok} ({refused} refused, {ok} accepted)"
                      for kind, (refused, ok) in sorted(log.items()))
    terminalreporter.write_line(f"fuzz: {total} hostile-input commands run through the CLI: {parts}; "
                                f"{len(failed)} fuzz test(s) failed (a traceback, another exit status "
                                f"or a partial output)")
