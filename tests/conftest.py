"""pytest setup: tests/ on sys.path (for `scenes`), and a fixture restoring the thread count.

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
