"""The examples in the core's docstrings run as written (doctest)."""
import doctest
import importlib
import pkgutil

import pytest

import freecad_euler.core as core

MODULES = sorted(m.name for m in pkgutil.walk_packages(core.__path__, "freecad_euler.core."))


def test_the_core_has_examples():
    counts = [len([t for t in doctest.DocTestFinder().find(importlib.import_module(name)) if t.examples])
              for name in MODULES]
    assert sum(counts) >= 6


@pytest.mark.parametrize("name", MODULES)
def test_the_examples_run(name):
    failed, _ = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS, verbose=False)
    assert failed == 0
