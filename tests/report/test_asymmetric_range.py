"""docs/asymmetric_range.md is what scripts/asymmetric_range.py writes from the code, and its
ranges are the ones corner_fillet accepts and refuses."""
import importlib
import sys

import numpy as np
import pytest

from freecad_euler.core import EulerFilletError, corner_fillet
from rounding import same_up_to_rounding


@pytest.fixture(scope="module")
def table(repo_root):
    """The table script as a module (scripts/ is no package)."""
    sys.path.insert(0, str(repo_root / "scripts"))
    try:
        return importlib.import_module("asymmetric_range")
    finally:
        sys.path.remove(str(repo_root / "scripts"))


@pytest.fixture(scope="module")
def page(table):
    """The page the script writes (made once per module)."""
    return table.markdown()


def test_the_page_is_what_the_code_writes(page, repo_root):
    written = (repo_root / "docs" / "asymmetric_range.md").read_text(encoding="utf-8")
    assert same_up_to_rounding(written, page), "docs/asymmetric_range.md is stale: run make report"


def rows(text, label, column=0):
    """{turning: (low, high) of range column ``column``} of one method's table (0: any pair up
    to the default max_polygon_size 20, 2: any pair up to 60)."""
    section = text.split(f"## {label}")[1].split("## ")[0]
    found = {}
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells and cells[0].endswith("°"):
            low, high = cells[1 + column].split(" – ")
            found[int(cells[0][:-1])] = (float(low), float(high))
    return found


LABELS = [("bezier", "Euler Bézier"), ("bspline", "Euler B-spline")]


@pytest.mark.parametrize("method, label", LABELS)
def test_tabulated_ranges_are_accepted_inside_and_refused_outside(table, page, method, label):
    ranges = rows(page, label)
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


@pytest.mark.parametrize("method, label", LABELS)
def test_the_range_at_the_largest_polygon_size_is_the_one_in_use(table, page, method, label):
    """At max_polygon_size = 60 the wider range of the page's third column is accepted, and
    a refusal gives that range; at the default 20 the same ratio is refused with the first
    column's range."""
    wide, narrow = rows(page, label, column=2), rows(page, label)
    assert table.LIMITS == (20, 60)
    widened = [t for t in table.TURNINGS if wide[t][0] < narrow[t][0] - 1e-4]
    assert widened, "polygon sizes up to 60 reach no wider range than up to 20"
    for turning in widened[:2]:
        alpha = np.radians(turning)
        a, b, c = [-3.0, 0.0], [0.0, 0.0], [3 * np.cos(alpha), 3 * np.sin(alpha)]
        ratio = 0.5 * (wide[turning][0] + narrow[turning][0])
        fillet = corner_fillet(a, b, c, setback=(1.0, ratio), method=method, max_polygon_size=60)
        assert fillet.setback_out == ratio and max(fillet.polygon_size, fillet.polygon_size_out) > 20
        with pytest.raises(EulerFilletError, match="reachable: {:.4g} to {:.4g}".format(*narrow[turning])):
            corner_fillet(a, b, c, setback=(1.0, ratio), method=method)
        with pytest.raises(EulerFilletError, match="polygon sizes up to 60; reachable: {:.4g} to {:.4g}".format(
                *wide[turning])):
            corner_fillet(a, b, c, setback=(1.0, wide[turning][0] * 0.999), method=method, max_polygon_size=60)
