"""Sizes of corners next to curves: the deviation measured to the fillet's curvature extremum
(both methods), (L_in, L_out) setback pairs along the neighbours."""
import numpy as np
import pytest

from freecad_euler.core import EulerFilletError
from freecad_euler.core import CircularArc, CurveStretch, fillet_path
from freecad_euler.core.curves.segments import Segment
from test_curved_corner import d_chain, end_state, extrema

METHODS = ["bezier", "bspline"]


def lens_chain():
    """Two arcs of radius sqrt(50) between (-5, 0) and (5, 0), one below, one above (two
    arc-arc corners turning 90 deg)."""
    r = np.sqrt(50.0)
    return np.array([[-5.0, 0.0], [5.0, 0.0]]), {0: CircularArc((0.0, 5.0), r, -0.75 * np.pi, 0.5 * np.pi),
                                                 1: CircularArc((0.0, -5.0), r, 0.25 * np.pi, 0.5 * np.pi)}


CHAINS = {"line-arc": d_chain, "arc-arc": lens_chain}


def fillet_of(result, vertex):
    return [p for p in result.segments if isinstance(p, Segment) and p.corner == vertex]


def measured_extremum(pieces):
    """The point of the largest |curvature| along the fillet pieces, found on the result by
    dense sampling and a golden-section search around the best sample."""
    best = None
    for segment in pieces:
        t = segment.parameters(20001)
        k = np.abs(segment.curvature(t))
        i = int(np.argmax(k))
        if best is None or k[i] > best[0]:
            best = (k[i], segment, t[max(i - 1, 0)], t[min(i + 1, len(t) - 1)])
    _, segment, a, b = best

    def size(s):
        return abs(segment.curvature(np.array([s]))[0])

    ratio = (np.sqrt(5.0) - 1.0) / 2.0
    for _ in range(100):
        c, d = b - ratio * (b - a), a + ratio * (b - a)
        if size(c) >= size(d):
            b = d
        else:
            a = c
    return segment.points(np.array([0.5 * (a + b)]))[0]


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("chain", sorted(CHAINS))
@pytest.mark.parametrize("size", [0.4, 0.8])
def test_deviation_next_to_curves_is_to_the_curvature_extremum(method, chain, size):
    points, curves = CHAINS[chain]()
    result = fillet_path(points, curves, closed=True, method=method, deviation=size)
    assert sorted(result.column("degree")) == [0, 1]
    for vertex in (0, 1):
        pieces = fillet_of(result, vertex)
        # Euler B-spline: one cubic of hermite_g2 next to the arc; two Bezier halves where that
        # cubic has more than one extremum (the arc-arc corners here)
        assert len(pieces) == (1 if (method, chain) == ("bspline", "line-arc") else 2)
        distance = np.linalg.norm(measured_extremum(pieces) - points[vertex])
        assert distance == pytest.approx(size, rel=1e-7)
        # the fillet's end points are farther from the corner than its extremum
        assert np.linalg.norm(pieces[-1].poles[-1] - points[vertex]) > 1.05 * size


def neighbour_state(points, curves, edge, s):
    """(point, unit tangent, curvature) at arc length s from the start of chain edge ``edge``."""
    if edge in curves:
        return curves[edge].frame(s)
    a, b = points[edge], points[(edge + 1) % len(points)]
    unit = (b - a) / np.linalg.norm(b - a)
    return a + s * unit, unit, 0.0


def assert_joint(state, expected):
    (p, t, k), (q, u, c) = state, expected
    assert np.allclose(p, q, atol=1e-11) and np.linalg.norm(t - u) <= 1e-9 and abs(k - c) <= 1e-8 * (1 + abs(c))


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("chain", sorted(CHAINS))
@pytest.mark.parametrize("pair", [(1.0, 1.4), (1.3, 0.9), (0.8, 1.1)])
def test_setback_pairs_next_to_curves(method, chain, pair):
    """(L_in, L_out) per corner: the fillet leaves the incoming neighbour L_in before the
    corner and joins the outgoing one L_out after it (arc lengths), G2 at both joints, one
    curvature extremum."""
    points, curves = CHAINS[chain]()
    lengths = {k: curves[k].length if k in curves else 10.0 for k in (0, 1)}
    result = fillet_path(points, curves, closed=True, method=method, setback=[pair, pair])
    assert result.column("setback") == pytest.approx({0: pair[0], 1: pair[0]})
    assert result.column("setback_out") == pytest.approx({0: pair[1], 1: pair[1]})
    kept = {p.edge: (p.start, p.end) for p in result.segments if isinstance(p, CurveStretch)}
    for edge, (start, end) in kept.items():
        assert start == pytest.approx(pair[1], rel=1e-12) and end == pytest.approx(lengths[edge] - pair[0], rel=1e-12)
    for vertex in (0, 1):
        pieces = fillet_of(result, vertex)
        k_in, k_out = (vertex - 1) % 2, vertex
        first, last = pieces[0], pieces[-1]
        assert_joint(end_state(first, first.domain[0]), neighbour_state(points, curves, k_in, lengths[k_in] - pair[0]))
        assert_joint(end_state(last, last.domain[1]), neighbour_state(points, curves, k_out, pair[1]))
        assert extrema(pieces) == 1


@pytest.mark.parametrize("method", METHODS)
def test_unreachable_setback_pair_next_to_a_curve_is_refused(method):
    points, curves = d_chain()
    with pytest.raises(EulerFilletError, match=r"corner 1: setbacks \(L_in, L_out\) = \(0\.2, 4\), ratio L_out/L_in = "
                                               r"20, cannot be met"):
        fillet_path(points, curves, closed=True, method=method, setback=[(1.0, 1.0), (0.2, 4.0)])


def test_setback_pairs_next_to_curves_are_setbacks_only():
    points, curves = d_chain()
    with pytest.raises(EulerFilletError, match="corner 0: deviation: expected one number; only setback takes"):
        fillet_path(points, curves, closed=True, deviation=[(1.0, 1.2), (1.0, 1.2)])
    with pytest.raises(EulerFilletError, match="corner 0: setback must be a finite number > 0"):
        fillet_path(points, curves, closed=True, setback=[(-1.0, 1.2), (1.0, 1.2)])
