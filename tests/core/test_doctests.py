"""The examples in the docstrings of the solver modules run (doctest)."""
import doctest
import importlib

import pytest

MODULES = [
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


@pytest.mark.parametrize("name", MODULES)
def test_examples(name):
    module = importlib.import_module(name)
    failed, tried = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert tried > 0 and failed == 0
