"""The examples in the core's docstrings run as written (doctest); the solver modules have some."""
import doctest
import importlib
import pkgutil

import pytest

import freecad_euler.core as core

MODULES = sorted(m.name for m in pkgutil.walk_packages(core.__path__, "freecad_euler.core."))
#: Modules whose public solvers show their use in examples.
WITH_EXAMPLES = [
    "freecad_euler.core.blends.hermite",
    "freecad_euler.core.blends.hermite_g2",
    "freecad_euler.core.blends.reduced",
    "freecad_euler.core.blends.space",
    "freecad_euler.core.fairness.bernstein",
    "freecad_euler.core.fairness.energy",
    "freecad_euler.core.fairness.extrema",
    "freecad_euler.core.fairness.order",
    "freecad_euler.core.fillets.asymmetric",
    "freecad_euler.core.fillets.curved_corner",
    "freecad_euler.core.numerics.homotopy",
    "freecad_euler.core.numerics.roots",
]
OPTIONS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


@pytest.mark.parametrize("name", WITH_EXAMPLES)
def test_the_solver_modules_have_examples(name):
    assert [t for t in doctest.DocTestFinder().find(importlib.import_module(name)) if t.examples]


@pytest.mark.parametrize("name", MODULES)
def test_the_examples_run(name):
    failed, _ = doctest.testmod(importlib.import_module(name), optionflags=OPTIONS, verbose=False)
    assert failed == 0
