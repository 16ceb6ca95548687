"""Per-corner sizes: CornerSizes / CornerSizesOut on the feature, corner_sizes in the API,
measured on the FreeCAD edges (setbacks, G2 joints, one extremum per fillet)."""

import pytest

import FreeCAD

import freecad_euler
from freecad_euler.core.errors import EulerFilletError
from helpers import (curvature_samples, extremum_count, fillets_of, is_line, joint_gaps, polyline_sketch,  # noqa: F401
                     reopened, vertex_points)

SQUARE = [FreeCAD.Vector(x, y, 0) for x, y in [(0, 0), (40, 0), (40, 30), (0, 30)]]
PIECES = {"Bezier": 2, "BSpline": 1}


@pytest.fixture
def square(doc):
    return polyline_sketch(doc, SQUARE)


def line_ends(wire):
    """The straight edges' end points, each edge as its sorted pair of (x, y) rounded to 1e-9."""
    return sorted(tuple(sorted(tuple(round(c, 9) + 0.0 for c in (v.Point.x, v.Point.y)) for v in e.Vertexes))
                  for e in wire.Edges if is_line(e))


def edges(*pairs):
    """Expected line_ends of edges given as ((x0, y0), (x1, y1))."""
    return sorted(tuple(sorted((tuple(map(float, a)), tuple(map(float, b))))) for a, b in pairs)


def assert_g2(wire, pieces, curved_only=False):
    gaps = joint_gaps(wire, curved_only)
    size = max(e.Length for e in wire.Edges if not is_line(e))
    assert max(g[0] for g in gaps) <= 1e-9 * size
    assert max(g[1] for g in gaps) <= 1e-9
    assert max(g[2] for g in gaps) * size <= 1e-7
    fillets = fillets_of(wire, pieces)
    for fillet in fillets:
        assert extremum_count(curvature_samples(fillet)) == 1
    return fillets


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_pairs_and_numbers_per_corner(square, method):
    fillet = freecad_euler.make_fillet(square, method=method, size=4.0, corners=[0, 1, 2, 3],
                                       corner_sizes=[(3.0, 5.0), 0, 6.0, (0, 2.5)])
    assert list(fillet.CornerSizes) == [3.0, 0.0, 6.0, 0.0]
    assert list(fillet.CornerSizesOut) == [5.0, 0.0, 6.0, 2.5]     # a number x is (x, x); 0 the common size
    # corner 0 at (0, 0): in along 3-0 (from (0, 30)), out along 0-1; setbacks per edge
    assert line_ends(fillet.Shape) == edges(((5, 0), (36, 0)), ((40, 4), (40, 24)), ((34, 30), (4, 30)),
                                            ((0, 27.5), (0, 3)))
    if method == "BSpline":
        # the asymmetric corners are one cubic with a triple knot at the halves' joint
        curves = [e.Curve for e in fillet.Shape.Edges if not is_line(e)]
        assert sorted(max(c.getMultiplicities()[1:-1], default=1) for c in curves) == [1, 1, 3, 3]
    assert len(assert_g2(fillet.Shape, PIECES[method])) == 4
    sizes = list(zip(fillet.PolygonSizes, fillet.PolygonSizesOut))
    assert sizes[1][0] == sizes[1][1] and sizes[2][0] == sizes[2][1] and min(min(sizes)) >= 4
    assert list(fillet.Degrees) == ([max(pair) for pair in sizes] if method == "Bezier" else [3] * 4)


def test_corner_sizes_as_an_array(doc, square):
    import numpy as np

    fillet = freecad_euler.make_fillet(square, size=4.0, corners=[0, 2], corner_sizes=np.array([[3.0, 5.0], [4.0, 0]]),
                                       comb=False)
    assert list(fillet.CornerSizes) == [3.0, 4.0] and list(fillet.CornerSizesOut) == [5.0, 0.0]


def test_default_size_and_base_picks(doc, square):
    fillet = freecad_euler.make_fillet((square, ["Vertex3"]), size=4.0, corners=[1], corner_sizes=[2.0])
    assert list(fillet.RoundedCorners) == [1, 2]
    assert list(fillet.CornerSizes) == [2.0] and list(fillet.CornerSizesOut) == []
    ends = line_ends(fillet.Shape)
    assert edges(((40, 2), (40, 26)))[0] in ends     # corner 1 at 2, corner 2 (picked on the base) at 4


def test_feature_recomputes_with_edited_sizes(doc, square):
    fillet = freecad_euler.make_fillet(square, size=4.0, corners=[0, 2])
    before = vertex_points(fillet.Shape)
    fillet.CornerSizes = [0.0, 7.0]
    fillet.CornerSizesOut = [6.0, 0.0]        # corner 0: (common 4, 6); corner 2: (7, common 4)
    doc.recompute()
    assert "Invalid" not in fillet.State
    assert vertex_points(fillet.Shape) != before
    ends = line_ends(fillet.Shape)
    assert edges(((6, 0), (40, 0)), ((40, 0), (40, 23)), ((36, 30), (0, 30)), ((0, 30), (0, 4))) == ends
    fillet.CornerSizes = [1.0]
    doc.recompute()
    assert "Invalid" in fillet.State
    assert "CornerSizes: 1 values for 2 corners" in fillet.getStatusString()


def test_saved_and_reopened(tmp_path):
    doc = FreeCAD.newDocument("CornerSizes")
    square = polyline_sketch(doc, SQUARE)
    fillet = freecad_euler.make_fillet(square, method="BSpline", size=4.0, corners=[0, 1, 2, 3],
                                       corner_sizes=[(3.0, 5.0), 2.0, 0, (6.0, 4.5)])
    name, shape = fillet.Name, vertex_points(fillet.Shape)
    with reopened(doc, tmp_path, "corner_sizes.FCStd") as again:
        restored = again.getObject(name)
        assert list(restored.CornerSizes) == [3.0, 2.0, 0.0, 6.0]
        assert list(restored.CornerSizesOut) == [5.0, 2.0, 0.0, 4.5]
        restored.touch()
        again.recompute()
        assert "Invalid" not in restored.State
        assert vertex_points(restored.Shape) == pytest.approx(shape, abs=1e-9)


def test_document_without_corner_sizes_restores(tmp_path):
    doc = FreeCAD.newDocument("NoCornerSizes")
    square = polyline_sketch(doc, SQUARE)
    fillet = freecad_euler.make_fillet(square, size=4.0)
    name, shape = fillet.Name, vertex_points(fillet.Shape)
    fillet.removeProperty("CornerSizes")
    fillet.removeProperty("CornerSizesOut")
    with reopened(doc, tmp_path, "old.FCStd") as again:
        restored = again.getObject(name)
        assert list(restored.CornerSizes) == [] and list(restored.CornerSizesOut) == []
        restored.touch()
        again.recompute()
        assert "Invalid" not in restored.State
        assert vertex_points(restored.Shape) == pytest.approx(shape, abs=1e-9)


@pytest.mark.parametrize("kwargs, message", [
    (dict(corners=[0, 1], corner_sizes=[1.0]), "corner_sizes: 1 values for 2 corners"),
    (dict(corners=None, corner_sizes=[1.0]), "corner_sizes: 1 values for 0 corners"),
    (dict(corners=[0, 1], corner_sizes=[1.0, -2.0]), r"corner 1 \(Vertex2\): setback must be a finite number > 0"),
    (dict(corners=[0, 1], corner_sizes=[1.0, (2.0, "x")]), r"corner 1 \(Vertex2\): setback: not a number"),
    (dict(corners=[0, 1], corner_sizes=[1.0, (2.0, 3.0, 4.0)]),
     r"corner 1 \(Vertex2\): setback: expected a number or an \(L_in, L_out\) pair"),
    (dict(corners=[0, 0], corner_sizes=[1.0, 2.0]), r"corner 0 \(Vertex1\): listed twice"),
    (dict(corners=[0], corner_sizes=[(1.0, 2.0)], size_mode="Deviation"),
     r"corner 0 \(Vertex1\): deviation: expected one number; only setback takes \(L_in, L_out\) pairs"),
    (dict(corners=[0], corner_sizes=[(2.0, 9.0)]), r"corner 0 \(Vertex1\): setback ratio L_out/L_in = 4.5"),
    (dict(corners=[0], corner_sizes="4"), "corner_sizes must be a list"),
])
def test_bad_corner_sizes_leave_the_document_unchanged(doc, square, kwargs, message):
    names = [o.Name for o in doc.Objects]
    with pytest.raises(EulerFilletError, match=message):
        freecad_euler.make_fillet(square, size=4.0, **{"size_mode": "Setback", **kwargs})
    assert [o.Name for o in doc.Objects] == names


@pytest.mark.parametrize("mode, size, sizes", [("Deviation", 1.0, [2.0, 0]), ("EdgeFraction", 0.2, [0.4, 0]),
                                               ("MinRadius", 3.0, [6.0, 0])])
def test_per_corner_sizes_in_other_modes(doc, square, mode, size, sizes):
    fillet = freecad_euler.make_fillet(square, size_mode=mode, size=size, corners=[0, 1], corner_sizes=sizes)
    radii = list(fillet.MinRadii)
    plain = freecad_euler.make_fillet(square, size_mode=mode, size=size, corners=[0, 1], comb=False)
    assert radii[1] == pytest.approx(plain.MinRadii[1], rel=1e-12)
    assert radii[0] > 1.5 * plain.MinRadii[0]
    if mode == "MinRadius":
        assert radii[0] == pytest.approx(6.0, rel=1e-12)


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_fillet_sketch_with_corner_sizes(doc, method):
    sketch = polyline_sketch(doc, SQUARE)
    done = freecad_euler.fillet_sketch(sketch, method=method, size=4.0, corners=[2, 0],
                                       corner_sizes=[(5.0, 4.48), 0])
    if method == "Bezier":   # halves of different degrees, joined into one B-spline in the sketch
        assert (done.result.corners[2].polygon_size, done.result.corners[2].polygon_size_out) == (5, 4)
    doc.recompute()
    assert "Invalid" not in sketch.State
    assert sketch.solve() == 0
    wire = sketch.Shape.Wires[0]
    assert line_ends(wire) == edges(((4, 0), (40, 0)), ((40, 0), (40, 25)), ((35.52, 30), (0, 30)),
                                    ((0, 30), (0, 4)))
    assert len(assert_g2(wire, 1, curved_only=True)) == 2
