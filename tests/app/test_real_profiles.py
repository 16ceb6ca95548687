"""What real profiles brought (tests/corpus found them), each on a small profile of its own.

* a B-spline with a doubled first pole, as exported splines have, meeting a line;
* hyperbola edges (the flats of a chamfered nut), whose arc length OpenCASCADE's
  parameterAtDistance could not give;
* arc-length setbacks along ellipses and B-splines, met to path_curve.ARC_TOLERANCE of the
  edge's length (checked against an independent integral of |P'| from FreeCAD's own
  derivatives);
* several corners asked for, one of which no fillet fits: it is left sharp and reported, the
  others are rounded; asked for alone, it refuses the fillet;
* a branched base is refused naming the vertex and its edges;
* a base with arcs that lies in another plane than its own XY one (a Draft object on a
  vertical working plane) is rounded in its plane.
"""
import math
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import FreeCAD
import Part

import freecad_euler
from freecad_euler.app.path_curve import ARC_TOLERANCE, PathCurve
from freecad_euler.core.errors import EulerFilletError, InputError
from helpers import V, edge_ends, is_line

NODES, WEIGHTS = np.polynomial.legendre.leggauss(20)


def part(doc, edges, name="Profile"):
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = Part.Wire(edges) if len(edges) > 1 else edges[0]
    doc.recompute()
    return obj


def fillet_joints(fillet, base):
    """(point gap, tangent angle, curvature jump) at each joint of the fillet's wire that is
    not a vertex of the base (the joints the fillets made), on the FreeCAD edges."""
    vertices = [v.Point for v in base.Shape.Vertexes]
    wire = fillet.Shape.Wires[0]
    edges = wire.OrderedEdges
    found = []
    for left, right in zip(edges, edges[1:] + (edges[:1] if wire.isClosed() else [])):
        _, (p1, t1, k1) = edge_ends(left)
        (p2, t2, k2), _ = edge_ends(right)
        if min((p1 - v).Length for v in vertices) > 1e-9:
            found.append(((p1 - p2).Length, t1.getAngle(t2), abs(k1 - k2)))
    return found


def assert_g2(fillet, base, setback, count):
    joints = fillet_joints(fillet, base)
    assert len(joints) == count
    assert max(j[0] for j in joints) < 1e-9 and max(j[1] for j in joints) < 1e-9
    assert max(j[2] for j in joints) * setback < 1e-6


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_a_spline_with_a_doubled_first_pole_meeting_a_line_is_rounded(doc, method):
    spline = Part.BSplineCurve()
    spline.buildFromPolesMultsKnots([V(0, 0, 0), V(0, 0, 0), V(3, 5, 0), V(10, 6, 0)], [4, 4], [0, 1], False, 3)
    base = part(doc, [Part.LineSegment(V(-10, 0, 0), V(0, 0, 0)).toShape(), spline.toShape()])
    fillet = freecad_euler.make_fillet(base, method=method, size_mode="Setback", size=1.0, comb=False)
    assert list(fillet.RoundedCorners) == [1]
    assert_g2(fillet, base, 1.0, 3 if method == "Bezier" else 2)


def nut_flat():
    """A line, an arc of a hyperbola (a chamfered nut's flat seen from the side) and a line."""
    hyperbola = Part.Hyperbola(V(0, 0, 0), 2.0, 1.0)
    arc = Part.ArcOfHyperbola(hyperbola, -1.5, 1.5)
    start, end = arc.value(-1.5), arc.value(1.5)
    return [Part.LineSegment(start - V(0, 6, 0), start).toShape(), arc.toShape(),
            Part.LineSegment(end, end + V(0, 6, 0)).toShape()]


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_hyperbola_edges_are_rounded(doc, method):
    base = part(doc, nut_flat())
    fillet = freecad_euler.make_fillet(base, method=method, size_mode="Setback", size=0.5, comb=False)
    assert list(fillet.RoundedCorners) == [1, 2]
    assert_g2(fillet, base, 0.5, 6 if method == "Bezier" else 4)


def arc_length(curve, a, b):
    """The integral of |P'| from a to b by 20-point Gauss-Legendre on 400 pieces (split at
    the curve's knots), P' from FreeCAD's ``Curve.getD1``: independent of path_curve."""
    breaks = sorted({a, b} | ({k for k in curve.getKnots() if a < k < b} if hasattr(curve, "getKnots") else set()))
    total = 0.0
    for lo, hi in zip(breaks[:-1], breaks[1:]):
        cuts = np.linspace(lo, hi, 400 // (len(breaks) - 1) + 1)
        for x, y in zip(cuts[:-1], cuts[1:]):
            us = 0.5 * (x + y) + 0.5 * (y - x) * NODES
            total += 0.5 * (y - x) * sum(w * curve.getD1(float(u))[1].Length for u, w in zip(us, WEIGHTS))
    return total


def assert_arc_lengths(edge, fractions):
    """PathCurve's parameter at each arc length (both directions) is that arc length away
    from the start, to ARC_TOLERANCE of the edge's length."""
    total = arc_length(edge.Curve, edge.FirstParameter, edge.LastParameter)
    for forward in (True, False):
        curve = PathCurve(edge, forward)
        assert abs(curve.length - total) <= ARC_TOLERANCE * total
        for fraction in fractions:
            u = curve.parameter(fraction * curve.length)
            along = arc_length(edge.Curve, edge.FirstParameter, u)
            expected = fraction * total if forward else (1.0 - fraction) * total
            assert abs(along - expected) <= ARC_TOLERANCE * total, (fraction, along - expected)


def per_mille(low, high):
    """Numbers from low / 1000 to high / 1000 (integers drawn: quick to draw and to shrink)."""
    return st.integers(low, high).map(lambda k: k / 1000.0)


FRACTIONS = st.lists(per_mille(1, 999), min_size=1, max_size=3)


@settings(max_examples=12)
@given(ratio=per_mille(1000, 100000), start=per_mille(-3141, 3141), sweep=per_mille(100, 6000), fractions=FRACTIONS)
def test_setbacks_along_an_ellipse_are_met_to_the_stated_precision(ratio, start, sweep, fractions):
    ellipse = Part.Ellipse(V(0, 0, 0), 10.0, 10.0 / ratio)
    assert_arc_lengths(Part.Edge(ellipse, start, start + sweep), fractions)


@settings(max_examples=12)
@given(heights=st.lists(per_mille(-5000, 5000), min_size=4, max_size=9), doubled=st.booleans(), fractions=FRACTIONS)
def test_setbacks_along_a_bspline_are_met_to_the_stated_precision(heights, doubled, fractions):
    poles = [V(2.0 * k, h, 0) for k, h in enumerate(heights)]
    if doubled:                               # an exported spline's doubled first pole
        poles = [poles[0]] + poles
    count = len(poles)
    degree = min(3, count - 1)
    spans = count - degree
    spline = Part.BSplineCurve()
    spline.buildFromPolesMultsKnots(poles, [degree + 1] + [1] * (spans - 1) + [degree + 1],
                                    [float(k) for k in range(spans + 1)], False, degree)
    assert_arc_lengths(spline.toShape(), fractions)


def short_arc_triangle(doc):
    """A triangle whose corner at (10, 0) is followed by an arc shorter than a setback of 1."""
    return part(doc, [Part.LineSegment(V(0, 0, 0), V(10, 0, 0)).toShape(),
                      Part.ArcOfCircle(V(10, 0, 0), V(10.2, 0.3, 0), V(10, 0.6, 0)).toShape(),
                      Part.LineSegment(V(10, 0.6, 0), V(0, 0, 0)).toShape()], "Short")


def test_corners_asked_for_that_no_fillet_fits_are_left_sharp_while_the_others_are_rounded(doc):
    base = short_arc_triangle(doc)
    fillet = freecad_euler.make_fillet(base, size_mode="Setback", size=1.0, corners=[0, 1, 2],
                                       corner_sizes=[0.5, 1.0, 1.0], comb=False)
    assert list(fillet.RoundedCorners) == [0] and list(fillet.RefusedCorners) == [1, 2]
    reasons = list(fillet.RefusedReasons)
    assert len(reasons) == 2 and all(re.search(r"Short: corner [12] \(Vertex\d\): .*fits", r) for r in reasons)
    with pytest.raises(EulerFilletError, match=r"Short: corner 1 \(Vertex\d\): setback 1 is longer than the "
                                               r"neighbouring curved edge .* fits"):
        freecad_euler.make_fillet(base, size_mode="Setback", size=1.0, corners=[1], comb=False)


def test_a_branched_base_is_refused_naming_the_vertex_and_its_edges(doc):
    base = part(doc, [Part.LineSegment(V(0, 0, 0), V(10, 0, 0)).toShape()], "Branched")
    base.Shape = Part.Compound([Part.LineSegment(V(0, 0, 0), V(10, 0, 0)).toShape(),
                                Part.LineSegment(V(10, 0, 0), V(10, 10, 0)).toShape(),
                                Part.LineSegment(V(10, 0, 0), V(20, -5, 0)).toShape()])
    with pytest.raises(InputError, match=r"Branched: Vertex\d at \(10, 0, 0\) joins 3 edge ends \(Edge1, Edge2, "
                                         r"Edge3\): the edges are branched; .*construction geometry"):
        freecad_euler.make_fillet(base, size=1.0, comb=False)


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_a_profile_with_arcs_in_a_vertical_plane_is_rounded_in_that_plane(doc, method):
    """A slot-like profile in the plane y = 3 (its shape's own placement is the identity): a
    line, an arc and two lines; the corners are rounded G2 and the fillet stays in y = 3."""
    y = 3.0
    arc = Part.ArcOfCircle(V(10, y, 0), V(13, y, 3), V(10, y, 6))
    base = part(doc, [Part.LineSegment(V(0, y, 0), V(10, y, 0)).toShape(), arc.toShape(),
                      Part.LineSegment(V(10, y, 6), V(0, y, 6)).toShape(),
                      Part.LineSegment(V(0, y, 6), V(0, y, 0)).toShape()], "Upright")
    fillet = freecad_euler.make_fillet(base, method=method, size_mode="Setback", size=1.0, comb=False)
    assert sorted(fillet.RoundedCorners) == [0, 3] and sorted(fillet.SkippedCorners) == [1, 2]
    assert max(abs(v.Point.y - y) for v in fillet.Shape.Vertexes) < 1e-9
    assert max(abs(p.y - y) for e in fillet.Shape.Edges for p in e.discretize(9)) < 1e-9
    assert_g2(fillet, base, 1.0, 6 if method == "Bezier" else 4)
