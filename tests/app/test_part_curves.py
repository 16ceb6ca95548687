"""Core segment records -> Part curves, edges and wires: exact conversion."""
import numpy as np
import pytest

import Part

from freecad_euler.app.part_curves import (edges_to_wire, knots_and_mults, segment_curve,
                                           segments_to_brep, segments_to_edges, segments_to_wire)
from freecad_euler.core import fillet_polyline
from helpers import regular_polygon

HEXAGON = np.array([tuple(p)[:2] for p in regular_polygon(6)])
OPEN_3D = np.array([[0, 0, 0], [10, 0, 0], [10, 10, 3], [0, 12, 8]], dtype=float)


def result_of(points, closed, method):
    return fillet_polyline(points, closed=closed, method=method, setback=2.0)


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_curves_evaluate_like_the_core(method):
    for segment in result_of(HEXAGON, True, method).segments:
        curve = segment_curve(segment)
        lo, hi = segment.domain
        for t in np.linspace(lo, hi, 7):
            expected = segment.points([t])[0]
            u = curve.FirstParameter + (curve.LastParameter - curve.FirstParameter) * (t - lo) / (hi - lo)
            assert np.allclose(tuple(curve.value(u))[:2], expected, atol=1e-12)
        if segment.kind != "line":
            assert curve.Degree == segment.degree
            assert np.array_equal(np.array([tuple(p)[:2] for p in curve.getPoles()]), segment.poles)


def test_knot_vector_to_knots_and_multiplicities():
    assert knots_and_mults([0, 0, 0, 0, 1, 2, 3, 3, 3, 3]) == ([0.0, 1.0, 2.0, 3.0], [4, 1, 1, 4])


@pytest.mark.parametrize("points, closed", [(HEXAGON, True), (OPEN_3D, False)])
@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_brep_wire_equals_the_edge_built_wire(points, closed, method):
    segments = list(result_of(points, closed, method).segments)
    wire = segments_to_wire(segments, closed)
    reference = edges_to_wire(segments_to_edges(segments))
    assert wire.ShapeType == "Wire" and wire.isValid()
    assert wire.isClosed() == closed
    assert len(wire.Edges) == len(segments)
    for ours, theirs, segment in zip(wire.Edges, reference.Edges, segments):
        assert type(ours.Curve) is type(theirs.Curve)
        for a, b in zip(ours.Vertexes, theirs.Vertexes):
            assert (a.Point - b.Point).Length <= 1e-12
        assert tuple(ours.Vertexes[0].Point)[: points.shape[1]] == tuple(segment.poles[0])
        if segment.kind != "line":
            assert ours.Curve.getPoles() == theirs.Curve.getPoles()
            assert ours.Curve.getKnots() == theirs.Curve.getKnots()
    for joint in range(len(segments) - 1):    # one shared vertex per joint
        assert wire.Edges[joint].Vertexes[-1].isSame(wire.Edges[joint + 1].Vertexes[0])


def test_brep_text_names_every_shape_once():
    segments = list(result_of(HEXAGON, True, "bezier").segments)
    text = segments_to_brep(segments, True)
    assert text.count("\nVe\n") == len(segments)
    assert text.count("\nEd\n") == len(segments)
    assert f"TShapes {2 * len(segments) + 1}" in text


def test_edges_to_wire_keeps_order():
    points = [p for p in regular_polygon(100)]
    edges = [Part.LineSegment(points[i], points[(i + 1) % 100]).toShape() for i in range(100)]
    wire = edges_to_wire(edges)
    assert wire.isClosed()
    assert all((e.Vertexes[0].Point - p).Length <= 1e-12 for e, p in zip(wire.Edges, points))
