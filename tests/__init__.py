"""The test suite (pytest). A package so that the shared helpers import as ``tests.support.*``
from the tests, the benchmarks and the regeneration scripts alike (run those from the repository
root as ``python -m tests.benchmarks.<name>``)."""
