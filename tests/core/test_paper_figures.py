"""The draft's reference figures (Figs. 2 and 3) and the properties of every fillet in them."""
import numpy as np
import pytest

from freecad_euler.core import fillet_polyline
from fillet_checks import check_fillet, corner_pieces


def regular_hexagon(radius=1.0):
    a = np.radians(60.0 * np.arange(6))
    return radius * np.c_[np.cos(a), np.sin(a)]


def pentagram_outline(radius=1.0):
    """10 vertices, starting with a tip; inner vertices on the circle of r cos72/cos36."""
    inner = radius * np.cos(np.radians(72)) / np.cos(np.radians(36))
    pts = []
    for k in range(5):
        a = np.radians(90 + 72 * k)
        pts.append((radius * np.cos(a), radius * np.sin(a)))
        pts.append((inner * np.cos(a + np.radians(36)), inner * np.sin(a + np.radians(36))))
    return np.array(pts)


def check_all(points, result):
    m = len(points)
    figures = []
    for v in result.column("degree"):
        a, b, c = points[(v - 1) % m], points[v], points[(v + 1) % m]
        figures.append(check_fillet(corner_pieces(result, v), a, b, c, result.corners[v].setback))
    return figures


def test_hexagon_trisection_bezier_is_six_degree_4_fillets():
    pts = regular_hexagon()
    result = fillet_polyline(pts, closed=True, fraction=1 / 3)
    assert result.column("degree") == {v: 4 for v in range(6)}
    assert [s.kind for s in result.segments].count("bezier") == 12
    assert [s.kind for s in result.segments].count("line") == 6
    check_all(pts, result)


def test_pentagram_midpoints_bezier_is_degree_7_at_tips_and_4_inside():
    pts = pentagram_outline()
    result = fillet_polyline(pts, closed=True, fraction=0.5)
    assert result.column("degree") == {v: (7 if v % 2 == 0 else 4) for v in range(10)}
    # fillets meet at the edge midpoints: no straight piece is left
    assert all(s.kind == "bezier" for s in result.segments)
    check_all(pts, result)


@pytest.mark.parametrize("points, fraction", [(regular_hexagon(), 1 / 3), (pentagram_outline(), 0.5)])
def test_bspline_figures_are_all_cubic(points, fraction):
    result = fillet_polyline(points, closed=True, fraction=fraction, method="bspline")
    assert set(result.column("degree").values()) == {3}
    assert all(s.degree == 3 for s in result.segments if s.kind == "bspline")
    for seg in result.segments:
        if seg.kind == "bspline":
            n = result.corners[seg.corner].polygon_size
            assert len(seg.poles) == 2 * n - 1
    check_all(points, result)


def test_midpoint_fillets_share_the_edge_midpoint():
    pts = pentagram_outline()
    result = fillet_polyline(pts, closed=True, fraction=0.5)
    segs = list(result.segments)
    midpoints = 0.5 * (pts + np.roll(pts, -1, axis=0))
    second_halves = segs[1::2]
    assert [s.corner for s in second_halves] == list(range(10))
    assert np.abs(np.array([s.end for s in second_halves]) - midpoints).max() <= 1e-15
    assert np.abs(segs[0].start - midpoints[-1]).max() <= 1e-15
