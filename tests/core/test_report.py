"""The comparison report's numbers against the closed forms, and docs/comparison.md against the code."""
import importlib.util

import numpy as np
import pytest

from freecad_euler.core import BEZIER, BSPLINE, compare_corner, critical_angle, fresnel, max_curvature_unit
from freecad_euler.core.measures import LARGER_N, REPORT_ANGLES, comparison


@pytest.fixture(scope="module")
def report(repo_root):
    spec = importlib.util.spec_from_file_location("report", repo_root / "scripts" / "report.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("angle", [15.0, 60.0, 90.0, 144.0, 165.0])
def test_rows_match_the_closed_forms(angle):
    alpha = np.radians(angle)
    arc, clothoid, bez, bez_n, bsp, bsp_n = compare_corner(alpha, 1.0)
    assert np.isclose(arc.measures.kappa_max, np.tan(alpha / 2), rtol=1e-14)
    assert np.isclose(arc.measures.length, alpha / np.tan(alpha / 2), rtol=1e-14)
    t1 = np.sqrt(alpha / np.pi)
    c, s = fresnel(t1)
    scale = 1.0 / (c + s * np.tan(alpha / 2))
    assert np.isclose(clothoid.measures.kappa_max, np.sqrt(np.pi * alpha) / scale, rtol=1e-14)
    assert np.isclose(clothoid.measures.length, 2 * scale * t1, rtol=1e-14)
    for row, method in ((bez, BEZIER), (bez_n, BEZIER), (bsp, BSPLINE), (bsp_n, BSPLINE)):
        assert np.isclose(row.measures.kappa_max, row.closed_form_kappa, rtol=1e-12)
        assert row.measures.extrema == 1 and row.measures.is_g2
        assert alpha <= critical_angle(row.polygon_size, method)
    for row, method in ((bez, BEZIER), (bsp, BSPLINE)):
        assert row.polygon_size == 4 or alpha > critical_angle(row.polygon_size - 1, method)
    assert bez_n.polygon_size == bsp_n.polygon_size == LARGER_N
    # kappa_max of the unit-edge half over the edge: the same closed form as the core's.
    edge = bez.segments[0].poles[1] - bez.segments[0].poles[0]
    assert np.isclose(bez.closed_form_kappa, max_curvature_unit(alpha, bez.polygon_size, BEZIER)[()] / np.linalg.norm(edge))


def test_the_polynomial_curves_approach_the_clothoid():
    rows = compare_corner(np.radians(120.0), 1.0)
    ref = rows[1].measures.kappa_max
    assert abs(rows[3].measures.kappa_max / ref - 1) < abs(rows[2].measures.kappa_max / ref - 1)
    assert abs(rows[5].measures.kappa_max / ref - 1) < abs(rows[4].measures.kappa_max / ref - 1)
    assert rows[0].measures.kappa_max < min(r.measures.kappa_max for r in rows[1:])


def test_the_committed_report_is_what_the_code_writes(report, repo_root):
    text = report.markdown(comparison(REPORT_ANGLES)) + "\n"
    committed = (repo_root / "docs" / "comparison.md").read_text(encoding="utf-8")
    assert committed == text, "docs/comparison.md is stale: run `make report`"
    assert f"| circular arc (G1) | — | {report.num(1.0)} | {report.num(np.pi / 2)} |" in text
    for name in (report.CURVATURE_PNG, report.RATIOS_PNG, report.SHAPES_PNG):
        assert f"]({name})" in text and (repo_root / "docs" / name).is_file()
