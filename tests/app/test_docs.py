"""The examples of docs/api.md and of the App layer's public docstrings run as written (doctest)."""
import doctest
from pathlib import Path

import pytest

import freecad_euler.app.api
import freecad_euler.app.sketch_fillet

ROOT = Path(__file__).resolve().parents[2]
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def test_the_api_page_runs():
    failed, attempted = doctest.testfile(str(ROOT / "docs" / "api.md"), module_relative=False, optionflags=FLAGS,
                                         verbose=False)
    assert attempted >= 30 and failed == 0


@pytest.mark.parametrize("module", [freecad_euler.app.api, freecad_euler.app.sketch_fillet])
def test_the_docstring_examples_run(module):
    failed, attempted = doctest.testmod(module, optionflags=FLAGS, verbose=False)
    assert attempted >= 5 and failed == 0
