"""Shared pytest configuration for all test folders.

Nothing here imports FreeCAD: ``tests/core`` must run on plain numpy.
FreeCAD is made importable by ``tests/app/conftest.py`` only.
"""
import os
import sys
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parent.parent

# ``make test`` exports PYTHONPATH; this keeps a bare ``python3 -m pytest``
# from the checkout working too.
if str(REPO_ROOT) not in sys.path:
    sys.path.insert(0, str(REPO_ROOT))

try:
    from hypothesis import HealthCheck, settings
except ImportError:  # hypothesis is optional for folders that do not use it
    settings = None

if settings is not None:
    # Timing-based checks are meaningless on shared 2-core CI machines.
    settings.register_profile(
        "ci", deadline=None, derandomize=True, print_blob=True,
        suppress_health_check=[HealthCheck.too_slow])
    settings.register_profile("dev", deadline=None)
    settings.load_profile(os.environ.get(
        "HYPOTHESIS_PROFILE", "ci" if os.environ.get("CI") else "dev"))


@pytest.fixture(scope="session")
def repo_root():
    """Absolute path of the checkout (a :class:`pathlib.Path`)."""
    return REPO_ROOT
