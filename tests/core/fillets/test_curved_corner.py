"""Corners next to arcs: G2 at both ends and at the join, one curvature extremum; chains of
lines and arcs rounded by fillet_path."""
import ast

import numpy as np
import pytest

from freecad_euler.core import EulerFilletError
from freecad_euler.core import CircularArc, CurveStretch, fillet_path
from freecad_euler.core.curves.bezier import elevate_degree
from freecad_euler.core.fillets.curved_corner import curved_corner, set_start_curvature
from freecad_euler.core.curves.segments import Segment, SegmentKind


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def end_state(segment, t):
    _, d1, _ = segment.derivatives(np.array([t]), 2)
    return segment.points(np.array([t]))[0], unit(d1[0]), float(segment.curvature(np.array([t]))[0])


def extrema(segments, samples=2000):
    kappa = np.concatenate([s.curvature(s.parameters(samples)) for s in segments])
    steps = np.diff(kappa)
    steps = steps[np.abs(steps) > 1e-9 * np.abs(kappa).max()]
    return int(np.count_nonzero(np.diff(np.sign(steps))))


def assert_g2_corner(corner, ps, ts, ks, pe, te, ke):
    first, second = corner.segments
    p, t, k = end_state(first, 0.0)
    assert np.array_equal(p, ps) and np.linalg.norm(t - ts) <= 1e-12 and abs(k - ks) <= 1e-9
    p, t, k = end_state(second, 1.0)
    assert np.array_equal(p, pe) and np.linalg.norm(t - te) <= 1e-12 and abs(k - ke) <= 1e-9
    p1, t1, k1 = end_state(first, 1.0)
    p2, t2, k2 = end_state(second, 0.0)
    assert np.array_equal(p1, p2) and np.linalg.norm(t1 - t2) <= 1e-9
    assert abs(k1 - k2) <= 1e-8 * abs(k1)
    assert extrema(corner.segments) == 1


# a line along +x into the corner at the origin, then an arc leaving upwards (radius, turning
# left = convex neighbour, right = concave), rounded with setback 1 on both
ARCS = [(1.5, 1.0)] + [(r, side) for r in (2.0, 5.0, 20.0, 200.0) for side in (1.0, -1.0)]


def line_then_arc(radius, side, setback=1.0):
    arc = CircularArc((-side * radius, 0.0), radius, 0.0 if side > 0 else np.pi, side * np.pi / 2)
    pe, te, ke = arc.frame(setback)
    return (np.array([-setback, 0.0]), np.array([1.0, 0.0]), 0.0, pe, te, ke)


@pytest.mark.parametrize("radius, side", ARCS)
def test_line_arc_corner_is_g2_with_one_extremum(radius, side):
    data = line_then_arc(radius, side)
    corner = curved_corner(*data)
    assert_g2_corner(corner, *data)
    assert corner.degree >= 5 and corner.polygon_size >= 4


@pytest.mark.parametrize("r1, r2, s1, s2", [(5.0, 5.0, 1, 1), (3.0, 8.0, 1, -1), (4.0, 2.5, -1, -1),
                                            (10.0, 3.0, -1, 1)])
def test_arc_arc_corner_is_g2_with_one_extremum(r1, r2, s1, s2):
    """Two arcs meeting at the origin at 90 deg: the first arrives along +x (curving to side
    s1), the second leaves along +y (curving to side s2)."""
    arrive = CircularArc((0.0, s1 * r1), r1, -s1 * np.pi / 2 - s1 * 1.0 / r1, s1 * 1.0 / r1)
    ps, ts, ks = arrive.frame(0.0)
    p0, t0, _ = arrive.frame(1.0)
    assert np.allclose(p0, 0.0) and np.allclose(t0, [1.0, 0.0])
    leave = CircularArc((-s2 * r2, 0.0), r2, 0.0 if s2 > 0 else np.pi, s2 * 1.0)
    pe, te, ke = leave.frame(1.0)
    corner = curved_corner(ps, ts, ks, pe, te, ke)
    assert_g2_corner(corner, ps, ts, ks, pe, te, ke)
    assert abs(ks) == pytest.approx(1 / r1) and abs(ke) == pytest.approx(1 / r2)


def test_mirror_image_turning_right():
    ps, ts, ks, pe, te, ke = line_then_arc(5.0, 1.0)
    flip = np.array([1.0, -1.0])
    corner = curved_corner(ps * flip, ts * flip, -ks, pe * flip, te * flip, -ke)
    assert_g2_corner(corner, ps * flip, ts * flip, -ks, pe * flip, te * flip, -ke)
    assert corner.split[0] < 0 and corner.split[1] < 0


def test_too_tight_an_arc_leaves_no_fair_fillet():
    with pytest.raises(EulerFilletError, match="corner 7: .*(no fair fillet|above the limit 6)"):
        curved_corner(*line_then_arc(1.05, 1.0), label=7, max_polygon_size=6)


def test_near_reversal_is_refused():
    with pytest.raises(EulerFilletError, match="corner 3: .*reversal"):
        curved_corner([-1, 0], [1, 0], 0.0, [-1, 1e-6], [-1, 1e-5], 0.0, label=3)


def test_elevation_and_curvature_move_are_exact():
    poles = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.5], [3.0, 2.0]])
    raised = elevate_degree(poles, 6)
    t = np.linspace(0, 1, 7)
    assert np.allclose(Segment(SegmentKind.BEZIER, 6, raised).points(t), Segment(SegmentKind.BEZIER, 3, poles).points(t),
                       atol=1e-14)
    moved = set_start_curvature(raised, -0.3)
    assert Segment(SegmentKind.BEZIER, 6, moved).curvature(np.array([0.0]))[0] == pytest.approx(-0.3, abs=1e-12)
    assert np.array_equal(moved[[0, 1, 3, 4, 5, 6]], raised[[0, 1, 3, 4, 5, 6]])


def d_chain():
    """Half a disc: the diameter from (-5, 0) to (5, 0), then the half circle back: two
    line-arc corners at 90 deg."""
    return np.array([[-5.0, 0.0], [5.0, 0.0]]), {1: CircularArc((0.0, 0.0), 5.0, 0.0, np.pi)}


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_chain_rounds_line_arc_corners_and_trims_the_arc(method):
    points, curves = d_chain()
    result = fillet_path(points, curves, closed=True, method=method, setback=1.0)
    assert sorted(result.column("degree")) == [0, 1] and result.skipped == []
    arcs = [p for p in result.segments if isinstance(p, CurveStretch)]
    assert len(arcs) == 1 and arcs[0].start == pytest.approx(1.0) and arcs[0].end == pytest.approx(5 * np.pi - 1)
    lines = [p for p in result.segments if isinstance(p, Segment) and p.kind == SegmentKind.LINE]
    assert len(lines) == 1 and np.allclose(lines[0].poles, [[-4.0, 0.0], [4.0, 0.0]])
    pieces = 2 if method == "bezier" else 1      # two Euler Bezier halves / one cubic B-spline
    fillets = [p for p in result.segments if isinstance(p, Segment) and p.corner is not None]
    assert len(fillets) == 2 * pieces
    assert all(f.kind == ("bezier" if method == "bezier" else "bspline") for f in fillets)
    arc = curves[1]
    by_corner = {v: [f for f in fillets if f.corner == v] for v in (0, 1)}
    assert [len(halves) for halves in by_corner.values()] == [pieces, pieces]
    assert all(extrema(halves) == 1 for halves in by_corner.values())
    # at corner 1 the fillet ends on the arc at arc length 1 from the corner, at corner 0 it
    # starts there, 1 before the arc's end
    last = by_corner[1][-1]
    for (p, t, k), s in ((end_state(last, last.domain[1]), 1.0),
                         (end_state(by_corner[0][0], by_corner[0][0].domain[0]), 5 * np.pi - 1)):
        q, u, c = arc.frame(s)
        assert np.allclose(p, q, atol=1e-12) and np.allclose(t, u, atol=1e-12) and k == pytest.approx(c, abs=1e-9)


def test_chain_mixes_line_line_and_curved_corners():
    points = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]])
    curves = {2: CircularArc((5.0, 10.0), 5.0, 0.0, np.pi)}       # a semicircular top from (10,10) to (0,10)
    result = fillet_path(points, curves, closed=True, setback=1.0)
    assert sorted(result.column("degree")) == [0, 1]        # the line-line corners
    assert sorted(result.tangent) == [2, 3] and sorted(result.skipped) == [2, 3]


def test_setback_longer_than_the_arc_is_refused():
    points, _ = d_chain()
    short = {1: CircularArc((0.0, 0.0), 5.0, 0.0, np.pi)}
    with pytest.raises(EulerFilletError, match="corner 0: setback 20 is longer than the neighbouring line after this corner, of length 10"):
        fillet_path(points, short, closed=True, setback=20.0)
    with pytest.raises(EulerFilletError, match="corner 0: setbacks 6 \\+ 6 overlap on the edge after this corner"):
        fillet_path(points, short, closed=True, setback=6.0)


def test_open_chain_line_arc_line():
    """Line (0,0)-(10,0), an arc bulging up from (10,0) to (20,0), a line to (30,0): the two
    line-arc corners are rounded, the open ends are not corners."""
    points = np.array([[0.0, 0.0], [10.0, 0.0], [20.0, 0.0], [30.0, 0.0]])
    curves = {1: CircularArc((15.0, -5.0), np.hypot(5, 5), 3 * np.pi / 4, -np.pi / 2)}
    assert np.allclose(curves[1].frame(0.0)[0], [10.0, 0.0]) and np.allclose(curves[1].frame(curves[1].length)[0],
                                                                          [20.0, 0.0])
    result = fillet_path(points, curves, closed=False, setback=1.5)
    assert sorted(result.column("degree")) == [1, 2]
    assert np.array_equal(result.segments[0].poles[0], points[0])
    assert np.array_equal(result.segments[-1].poles[-1], points[-1])
    with pytest.raises(EulerFilletError, match="corner 0: cannot be rounded"):
        fillet_path(points, curves, closed=False, setback=1.5, corners=[0])


@pytest.mark.parametrize("sizes, message", [(dict(fraction=0.7), "corner 0: fraction must be in \\(0, 0.5\\]"),
                                            (dict(setback=-1.0), "corner 0: setback must be a finite number > 0"),
                                            (dict(min_radius=80.0), "corner 0: no setback .* gives the min_radius 80")])
def test_sizes_next_to_curves_are_checked(sizes, message):
    points, curves = d_chain()
    with pytest.raises(EulerFilletError, match=message):
        fillet_path(points, curves, closed=True, **sizes)


def test_fraction_next_to_curves_is_of_the_shorter_neighbour():
    points, curves = d_chain()
    result = fillet_path(points, curves, closed=True, fraction=0.25)
    assert result.column("setback") == pytest.approx({0: 2.5, 1: 2.5})      # a quarter of the 10 long diameter


@pytest.mark.parametrize("kind, size", [("min_radius", 0.7), ("deviation", 0.8)])
def test_deviation_and_min_radius_next_to_curves_are_met(kind, size):
    points, curves = d_chain()
    result = fillet_path(points, curves, closed=True, **{kind: size})
    fillets = [p for p in result.segments if isinstance(p, Segment) and p.corner is not None]
    for vertex in (0, 1):
        first = next(f for f in fillets if f.corner == vertex)
        if kind == "min_radius":
            assert 1.0 / result.corners[vertex].max_curvature == pytest.approx(size, rel=1e-9)
        else:
            assert np.linalg.norm(first.poles[-1] - points[vertex]) == pytest.approx(size, rel=1e-9)


@pytest.mark.parametrize("radius, side", [(5.0, 1.0), (2.0, -1.0), (1.5, -1.0)])
def test_bspline_method_next_to_an_arc_is_one_cubic(radius, side):
    from freecad_euler.core.fillets.curved_corner import corner_next_to_curves, curvature_extremum

    data = line_then_arc(radius, side)
    corner = corner_next_to_curves(*data, method="bspline")
    (segment,) = corner.segments
    assert segment.kind == "bspline" and segment.degree == 3 and corner.split is None
    ps, ts, ks, pe, te, ke = data
    for (p, t, k), (q, u, c) in ((end_state(segment, segment.domain[0]), (ps, ts, ks)),
                                 (end_state(segment, segment.domain[1]), (pe, te, ke))):
        assert np.allclose(p, q, atol=1e-12) and np.linalg.norm(t - u) <= 1e-9 and abs(k - c) <= 1e-8
    assert extrema([segment]) == 1
    sampled = np.abs(segment.curvature(segment.parameters(20001))).max()
    # the peak may sit at a knot, where kappa has a kink: 20001 samples miss it by up to ~1e-5
    assert corner.max_curvature == pytest.approx(sampled, rel=1e-4) and corner.max_curvature >= sampled
    assert curvature_extremum(segment)[1] == corner.max_curvature


def test_fillets_next_to_curves_may_meet_exactly():
    """Edge fraction 0.5 on an arched window (10 x 5 under an arc of centre (5, 0)): on each
    5 long side the line-line fillet and the line-arc fillet take 2.5 each and meet at its
    midpoint, no zero-length line is left there."""
    points = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 5.0], [0.0, 5.0]])
    curves = {2: CircularArc((5.0, 0.0), np.hypot(5.0, 5.0), np.pi / 4, np.pi / 2)}
    result = fillet_path(points, curves, closed=True, fraction=0.5)
    assert result.column("setback") == pytest.approx({0: 2.5, 1: 2.5, 2: 2.5, 3: 2.5})
    lines = [p for p in result.segments if isinstance(p, Segment) and p.kind == SegmentKind.LINE]
    assert len(lines) == 1 and np.allclose(lines[0].poles, [[2.5, 0.0], [7.5, 0.0]])      # the bottom's middle
    fillets = [p for p in result.segments if isinstance(p, Segment) and p.corner is not None]
    for side in ([10.0, 2.5], [0.0, 2.5]):       # where the fillets meet on the sides
        assert sum(np.allclose(f.poles[0], side) or np.allclose(f.poles[-1], side) for f in fillets) == 2


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_the_solver_records_what_it_tried_and_takes_the_first_fair_size(method):
    """CurvedCornerSolver: every size tried is an attempt; the Bézier halves are the first
    fair ones in Algorithm 1's order (smallest n first), the B-spline's one cubic the fairest
    (least energy) of those with exactly one curvature extremum."""
    from freecad_euler.core.fairness.order import Outcome, fairest
    from freecad_euler.core.fillets.curved_corner import CurvedCornerSolver

    data = line_then_arc(2.0, 1.0)
    corner = CurvedCornerSolver(method).solve(*data)
    solved = [a for a in corner.attempts if a.outcome is Outcome.SOLVED]
    assert solved and all(a.extrema == 1 for a in solved)
    if len(corner.segments) == 2:
        halves = [a for a in corner.attempts if a.stage == 2]
        assert halves[-1].outcome is Outcome.SOLVED and all(a.outcome is not Outcome.SOLVED for a in halves[:-1])
        assert halves[-1].what.endswith(f"n = {corner.polygon_size}")
        assert_g2_corner(corner, *data)
    else:
        ones = [a for a in corner.attempts if a.stage == 1]
        best = ones[fairest(ones)]
        sizes = ast.literal_eval(best.what.removeprefix("one curve on runs "))
        assert max(sizes) == corner.polygon_size
        assert all(a.energy * a.length >= best.energy * best.length / (1 + 1e-3) for a in ones
                   if a.outcome is Outcome.SOLVED)


def test_a_fillet_does_not_depend_on_the_blends():
    """The corner next to curves shares the one-cubic G2 solve with the G2 blend through
    curves/ (g2_runs, g2_homotopy), not by importing the blend solver."""
    from pathlib import Path

    import freecad_euler.core.fillets.curved_corner as module

    tree = ast.parse(Path(module.__file__).read_text(encoding="utf-8"))
    sources = [node.module or "" for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)]
    assert sources and not any("blends" in source for source in sources)
