"""Part edges evaluated in numpy agree with OpenCASCADE's own evaluation, edge by edge."""
import math

import numpy as np
import pytest

import FreeCAD
import Part

import freecad_euler
from freecad_euler.app.edge_geometry import (EdgeCurve, arc_lengths, chains, curvature_maxima,
                                             sample_edge)
from helpers import V, hexagon_sketch  # noqa: F401

PLACED = FreeCAD.Placement(V(5, -3, 2), FreeCAD.Rotation(V(1, 2, 3), 40))


def bspline(poles, weights=None, periodic=False, degree=3):
    curve = Part.BSplineCurve()
    count = len(poles)
    if periodic:
        mults, knots = [1] * (count + 1), list(range(count + 1))
    else:
        inner = count - degree - 1
        mults, knots = [degree + 1] + [1] * inner + [degree + 1], list(range(inner + 2))
    curve.buildFromPolesMultsKnots(poles, mults, knots, periodic, degree, weights)
    return curve


def rational_bezier():
    curve = Part.BezierCurve()
    curve.setPoles([V(0, 0, 0), V(1, 2, 0.5), V(3, 2, -0.5), V(4, 0, 1)])
    curve.setWeight(2, 2.5)
    curve.setWeight(3, 0.7)
    return curve


def one_span_bspline_piece():
    """A rational B-spline of one span on knots 2 .. 5 (evaluated as a Bezier curve), trimmed
    to 2.5 .. 4.2."""
    curve = Part.BSplineCurve()
    curve.buildFromPolesMultsKnots([V(0, 0, 0), V(1, 3, 0), V(3, -1, 1), V(5, 2, 0), V(7, 0, 0)],
                                   [5, 5], [2.0, 5.0], False, 4, [1, 2, 0.5, 1.5, 1])
    return curve.toShape(2.5, 4.2)


def offset_edge():
    basis = bspline([V(0, 0, 0), V(2, 3, 0), V(5, 3, 0), V(7, 0, 0)])
    return Part.OffsetCurve(basis, 0.5, V(0, 0, 1)).toShape()


def placed(edge):
    shape = edge.copy()
    shape.Placement = PLACED
    return shape


def reversed_edge(edge):
    shape = edge.copy()
    shape.reverse()
    return shape


EDGES = {
    "line": lambda: Part.LineSegment(V(1, 2, 3), V(4, -2, 5)).toShape(),
    "arc": lambda: Part.makeCircle(2.5, V(1, 1, 0), V(0, 0, 1), 20, 250),
    "circle": lambda: Part.makeCircle(1.5),
    "ellipse arc": lambda: Part.Ellipse(V(1, 0, 0), 4, 1.5).toShape(0.3, 2.9),
    "bspline": lambda: bspline([V(0, 0, 0), V(1, 3, 0), V(3, -1, 1), V(5, 2, 0), V(7, 0, 0)]),
    "rational bspline": lambda: bspline([V(0, 0, 0), V(1, 3, 0), V(3, -1, 1), V(5, 2, 0)],
                                        weights=[1, 3, 0.5, 1]),
    "periodic bspline": lambda: bspline([V(0, 0, 0), V(4, 0, 0), V(5, 3, 0), V(1, 4, 1)],
                                        periodic=True),
    "rational bezier": rational_bezier,
    "one-span bspline piece": one_span_bspline_piece,
    "offset curve": offset_edge,
}

APPROXIMATED = {"offset curve": (1e-7, 1e-4)}   # (position, curvature), relative


def make_edge(name):
    made = EDGES[name]()
    return made if isinstance(made, Part.Shape) else made.toShape()


def occ_reference(edge, u):
    """Points, unit tangents along the edge's parameter, curvature and centres from OCC."""
    points = np.array([tuple(edge.valueAt(x)) for x in u])
    tangents = np.array([tuple(edge.tangentAt(x)) for x in u])
    kappa = np.array([edge.curvatureAt(x) for x in u])
    return points, tangents, kappa


@pytest.mark.parametrize("kind", list(EDGES))
@pytest.mark.parametrize("where", ["as built", "placed", "reversed"])
def test_samples_match_occ(kind, where):
    edge = {"as built": lambda e: e, "placed": placed, "reversed": reversed_edge}[where](make_edge(kind))
    samples = sample_edge(edge, 41)
    points, tangents, kappa = occ_reference(edge, samples.parameters)
    size = max(edge.BoundBox.DiagonalLength, 1.0)
    tol, rtol = APPROXIMATED.get(kind, (1e-9, 1e-7))   # an offset curve: through its B-spline form
    assert np.abs(samples.points - points).max() < tol * size
    assert np.abs(samples.tangents - tangents).max() < 10 * tol
    assert np.allclose(samples.curvature, kappa, rtol=rtol, atol=1e-9)
    curved = kappa > 1e-9
    if curved.any():
        vectors = samples.curvature_vectors[curved]
        centres = np.array([tuple(edge.centerOfCurvatureAt(x)) for x in samples.parameters[curved]])
        towards = centres - samples.points[curved]
        assert np.allclose(np.linalg.norm(vectors, axis=1), kappa[curved], rtol=rtol)
        assert np.allclose(vectors / np.linalg.norm(vectors, axis=1)[:, None],
                           towards / np.linalg.norm(towards, axis=1)[:, None], atol=1e-6)
    else:
        assert kind == "line"
    length = arc_lengths(EdgeCurve(edge), samples.parameters)
    assert length[-1] == pytest.approx(edge.Length, rel=rtol)
    assert np.all(np.diff(length) > 0)


def test_backward_travel_flips_tangent_and_signed_curvature():
    arc = Part.makeCircle(2.0, V(0, 0, 0), V(0, 0, 1), 0, 90)     # counter-clockwise about +z
    ahead, back = sample_edge(arc, 9), sample_edge(arc, 9, forward=False)
    normal = [0, 0, 1]
    assert np.allclose(ahead.signed_curvature(normal), 0.5)
    assert np.allclose(back.signed_curvature(normal), -0.5)
    assert np.allclose(back.points, ahead.points[::-1])
    assert np.allclose(back.tangents, -ahead.tangents[::-1])
    assert np.allclose(back.curvature_vectors, ahead.curvature_vectors[::-1])


def test_periodic_edge_past_its_seam():
    curve = EDGES["periodic bspline"]()
    start = curve.FirstParameter
    period = curve.LastParameter - start
    edge = curve.toShape(start + 0.6 * period, start + 1.4 * period)    # across the seam
    samples = sample_edge(edge, 33)
    points, _, kappa = occ_reference(edge, samples.parameters)
    assert np.abs(samples.points - points).max() < 1e-9
    assert np.allclose(samples.curvature, kappa, rtol=1e-7)


def test_chains_follow_the_edges_either_way_round():
    a = Part.LineSegment(V(0, 0, 0), V(2, 0, 0)).toShape()
    b = Part.makeCircle(1.0, V(2, 1, 0), V(0, 0, 1), -90, 0)          # (2,0) -> (3,1)
    c = Part.LineSegment(V(3, 3, 0), V(3, 1, 0)).toShape()              # drawn backwards
    loose = Part.LineSegment(V(10, 0, 0), V(11, 0, 0)).toShape()
    (closed, chain), (_, single) = chains([b, c, a, loose])
    assert not closed
    assert [edge.isSame(e) for (edge, _), e in zip(chain, (a, b, c))] == [True] * 3
    assert [forward for _, forward in chain] == [True, True, False]
    assert len(single) == 1


def test_curvature_maxima_of_a_hexagon_fillet(doc, hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="EdgeFraction", size=1 / 3,
                                       comb=False)
    marks = curvature_maxima(fillet.Shape.Edges)
    assert len(marks) == 6
    for point, kappa in marks:
        angle = math.degrees(math.atan2(point.y, point.x)) % 60.0
        assert min(angle, 60.0 - angle) < 1e-4, "on the corner's bisector"
        assert kappa == pytest.approx(max(fillet.MaxCurvature), rel=1e-6)
        assert fillet.Shape.distToShape(Part.Vertex(point))[0] < 1e-9


def test_curvature_maxima_refined_inside_an_edge():
    curve = bspline([V(0, 0, 0), V(2, 0, 0), V(3, 1, 0), V(3, 3, 0)])
    edge = curve.toShape()
    (point, kappa), = curvature_maxima([edge])
    u = edge.Curve.parameter(point)
    dense = np.linspace(edge.FirstParameter, edge.LastParameter, 20001)
    best = max(edge.curvatureAt(x) for x in dense)
    assert kappa == pytest.approx(edge.curvatureAt(u), rel=1e-9)
    assert kappa >= best * (1 - 1e-9)


def test_no_maxima_on_circles_and_lines():
    assert curvature_maxima([Part.makeCircle(3.0), Part.LineSegment(V(0, 0, 0), V(1, 0, 0)).toShape()]) == []
