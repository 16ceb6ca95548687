"""docs/asymmetric_range.md is what scripts/asymmetric_range.py writes from the code, and its
ranges are the ones corner_fillet accepts and refuses."""
import importlib
import re
import sys

import numpy as np
import pytest

from freecad_euler.core import EulerFilletError, corner_fillet


@pytest.fixture(scope="module")
def table(repo_root):
    """The table script as a module (scripts/ is no package)."""
    sys.path.insert(0, str(repo_root / "scripts"))
    try:
        return importlib.import_module("asymmetric_range")
    finally:
        sys.path.remove(str(repo_root / "scripts"))


def test_the_page_is_what_the_code_writes(table, repo_root):
    written = (repo_root / "docs" / "asymmetric_range.md").read_text(encoding="utf-8")
    assert written == table.markdown(), "docs/asymmetric_range.md is stale: run make report"


def rows(text, label):
    """{turning: (low, high) of the first range column} of one method's table."""
    section = text.split(f"## {label}")[1].split("## ")[0]
    found = re.findall(r"\| (\d+)° \| ([\d.]+) – ([\d.]+) \|", section)
    return {int(t): (float(a), float(b)) for t, a, b in found}


@pytest.mark.parametrize("method, label", [("bezier", "Euler Bézier"), ("bspline", "Euler B-spline")])
def test_tabulated_ranges_are_accepted_inside_and_refused_outside(table, method, label):
    ranges = rows(table.markdown(), label)
    assert sorted(ranges) == list(table.TURNINGS)
    for turning in (30, 90, 150, 170):
        low, high = ranges[turning]
        alpha = np.radians(turning)
        a, b, c = [-3.0, 0.0], [0.0, 0.0], [3 * np.cos(alpha), 3 * np.sin(alpha)]
        for ratio in (low + 2e-3 * (high - low), 1.0 + 0.5 * (high - 1.0), high - 2e-3 * (high - low)):
            fillet = corner_fillet(a, b, c, setback=(1.0, ratio), method=method)
            assert fillet.setback_out == ratio
        for ratio in (low * 0.999, high * 1.001):
            with pytest.raises(EulerFilletError, match="corner 1: setback ratio"):
                corner_fillet(a, b, c, setback=(1.0, ratio), method=method)
