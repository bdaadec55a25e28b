"""pytest setup: tests/ on sys.path (for `scenes`), a fixture restoring the thread count, and
the option --long that runs the tests marked long (ensembles at the study's spacing, tens of
minutes on 2 cores; skipped otherwise, so that `make test` stays within CI's budget).

OMP_WAIT_POLICY=PASSIVE (unless set): the engine opens several short parallel regions per
step, and libgomp's default spin-waiting at their barriers makes 2-thread runs orders of
magnitude slower whenever the cores are also busy with other work.  It must be set before
libgomp is loaded, hence before scoursph is imported.
"""
import os
import sys
from pathlib import Path

import pytest

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

from scoursph.engine.simulation import set_threads  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))


@pytest.fixture
def restore_threads():
    """Put the engine's OpenMP thread count back after a test that changes it."""
    before = set_threads(None)
    yield
    set_threads(before)


def pytest_addoption(parser):
    parser.addoption("--long", action="store_true", help="also run the tests marked long (tens of minutes)")


def pytest_collection_modifyitems(config, items):
    if config.getoption("--long"):
        return
    skip = pytest.mark.skip(reason="marked long: run with pytest --long")
    for item in items:
        if "long" in item.keywords:
            item.add_marker(skip)
