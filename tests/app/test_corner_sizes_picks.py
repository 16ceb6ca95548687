"""Per-corner sizes for the corners picked as sub-elements of the base, (in, out) setback
pairs at corners next to arcs, and the per-corner sizes checked once per call (measured on
the FreeCAD edges)."""
import math

import pytest

import FreeCAD
import Part

import freecad_euler
from freecad_euler.app import profile_fillet
from freecad_euler.app.profile import read_profile
from freecad_euler.core.errors import EulerFilletError
from helpers import (V, curvature_samples, extremum_count, is_line, joint_gaps, polyline_sketch,
                     reopened, vertex_points)
from test_corner_sizes import SQUARE, edges, line_ends
from test_mixed_chain import half_disc, profile_sketch

METHODS = ("Bezier", "BSpline")


def vertex_name(shape, x, y):
    """The shape's sub-element name of its vertex at (x, y)."""
    for i, vertex in enumerate(shape.Vertexes, start=1):
        if (vertex.Point - V(x, y, 0)).Length < 1e-9:
            return f"Vertex{i}"
    raise AssertionError(f"no vertex at {(x, y)}")


def assert_g2_with_one_extremum(wire, pieces, count):
    gaps = joint_gaps(wire, curved_only=True)
    size = max(e.Length for e in wire.Edges if not is_line(e))
    assert max(g[0] for g in gaps) <= 1e-9 * size
    assert max(g[1] for g in gaps) <= 1e-9
    assert max(g[2] for g in gaps) * size <= 1e-7
    edges_ = wire.OrderedEdges
    first = next(i for i, e in enumerate(edges_) if not isinstance(e.Curve, Part.BSplineCurve))
    fillets, run = [], []
    for edge in edges_[first:] + edges_[:first] + [None]:      # runs of fillet pieces, cyclically
        if edge is not None and isinstance(edge.Curve, Part.BSplineCurve):
            run.append(edge)
            continue
        fillets += [run[i:i + pieces] for i in range(0, len(run), pieces)]
        run = []
    assert len(fillets) == count and all(len(f) == pieces for f in fillets)
    assert all(extremum_count(curvature_samples(f)) == 1 for f in fillets)


@pytest.fixture
def square(doc):
    return polyline_sketch(doc, SQUARE)


@pytest.mark.parametrize("method", METHODS)
def test_sizes_follow_the_corners_picked_on_the_base(method, tmp_path):
    doc = FreeCAD.newDocument("PickedSizes")
    square = polyline_sketch(doc, SQUARE)
    # picked in the order (0, 30), (40, 0): the sizes follow the picked corners in vertex order
    picks = [vertex_name(square.Shape, 0, 30), vertex_name(square.Shape, 40, 0)]
    assert read_profile((square, picks)).picked == [1, 3]
    fillet = freecad_euler.make_fillet((square, picks), method=method, size=4.0, corner_sizes=[2.0, (3.0, 5.0)])
    assert list(fillet.Corners) == [] and list(fillet.RoundedCorners) == [1, 3]
    assert list(fillet.CornerSizes) == [2.0, 3.0] and list(fillet.CornerSizesOut) == [2.0, 5.0]
    # corner 1 at (40, 0): 2 on both edges; corner 3 at (0, 30): 3 on the top edge, 5 on the left one
    expected = edges(((0, 0), (38, 0)), ((40, 2), (40, 30)), ((40, 30), (3, 30)), ((0, 25), (0, 0)))
    assert line_ends(fillet.Shape) == expected
    assert_g2_with_one_extremum(fillet.Shape.Wires[0], 2 if method == "Bezier" else 1, 2)
    name, shape = fillet.Name, vertex_points(fillet.Shape)
    with reopened(doc, tmp_path, "picked_sizes.FCStd") as again:
        restored = again.getObject(name)
        assert list(restored.CornerSizes) == [2.0, 3.0] and list(restored.Corners) == []
        restored.touch()
        again.recompute()
        assert "Invalid" not in restored.State
        assert vertex_points(restored.Shape) == pytest.approx(shape, abs=1e-9)
        restored.CornerSizes = [1.0]
        again.recompute()
        assert "Invalid" in restored.State
        assert "CornerSizes: 1 values for 2 corners" in restored.getStatusString()


def test_listed_corners_keep_their_sizes_beside_base_picks(doc, square):
    fillet = freecad_euler.make_fillet((square, [vertex_name(square.Shape, 40, 30)]), size=4.0, corners=[1],
                                       corner_sizes=[2.0])
    assert list(fillet.RoundedCorners) == [1, 2] and list(fillet.CornerSizes) == [2.0]
    assert edges(((40, 2), (40, 26)))[0] in line_ends(fillet.Shape)


def test_picked_corners_with_the_wrong_number_of_sizes(doc, square):
    picks = [vertex_name(square.Shape, 0, 30), vertex_name(square.Shape, 40, 0)]
    names = [o.Name for o in doc.Objects]
    with pytest.raises(EulerFilletError, match="corner_sizes: 1 values for 2 corners"):
        freecad_euler.make_fillet((square, picks), size=4.0, corner_sizes=[1.0])
    assert [o.Name for o in doc.Objects] == names


def test_per_corner_sizes_are_checked_once(doc, square, monkeypatch):
    """One make_fillet / fillet_sketch rounds (and so checks) its profile once."""
    calls = []
    rounding = profile_fillet.fillet_path
    monkeypatch.setattr(profile_fillet, "fillet_path", lambda *a, **k: (calls.append(a), rounding(*a, **k))[1])
    freecad_euler.make_fillet((square, [vertex_name(square.Shape, 0, 30)]), size=4.0, corners=[0, 2],
                              corner_sizes=[(3.0, 5.0), 2.0])
    assert len(calls) == 1
    freecad_euler.fillet_sketch(polyline_sketch(doc, SQUARE, name="Other"), size=4.0, corners=[0], corner_sizes=[3.0])
    assert len(calls) == 2
    with pytest.raises(EulerFilletError, match="corner 2 \\(Vertex.*\\): deviation: expected one number; only setback "
                                               "takes \\(L_in, L_out\\) pairs"):
        freecad_euler.make_fillet(square, size_mode="Deviation", size=1.0, corners=[2], corner_sizes=[(1.0, 2.0)])
    assert len(calls) == 3


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("entry", ("make_fillet", "fillet_sketch"))
def test_setback_pairs_at_corners_next_to_an_arc(doc, method, entry):
    """(L_in, L_out) at line-arc corners: the line and the arc (still an arc of its circle)
    keep what the pairs leave of them, G2 at every fillet joint, one extremum per fillet."""
    sketch = profile_sketch(doc, half_disc())
    polyline = read_profile(sketch).wires[0]
    points = [V(float(p[0]), float(p[1]), 0) for p in polyline.points]
    pairs = {0: (1.0, 1.4), 1: (1.3, 0.9)}
    options = dict(method=method, size=1.0, corners=[0, 1], corner_sizes=[pairs[0], pairs[1]])
    if entry == "make_fillet":
        fillet = freecad_euler.make_fillet(sketch, **options)
        assert list(fillet.RoundedCorners) == [0, 1]
        wire, pieces = fillet.Shape.Wires[0], 2 if method == "Bezier" else 1
    else:
        freecad_euler.fillet_sketch(sketch, **options)
        doc.recompute()
        assert sketch.solve() == 0 and "Invalid" not in sketch.State
        wire, pieces = sketch.Shape.Wires[0], 1      # a fillet is one B-spline in the sketch
    (line,) = [e for e in wire.Edges if is_line(e)]
    (kept,) = [e for e in wire.Edges if isinstance(e.Curve, Part.Circle)]
    assert kept.Curve.Radius == pytest.approx(5.0, abs=1e-12) and kept.Curve.Center.Length <= 1e-12
    line_edge = 0 if 0 not in polyline.curves else 1          # the straight chain edge
    start, end = line_edge, (line_edge + 1) % 2             # its start and end vertex
    ends = sorted((v.Point for v in line.Vertexes), key=lambda p: (p - points[start]).Length)
    assert (ends[0] - points[start]).Length == pytest.approx(pairs[start][1], abs=1e-9)
    assert (ends[1] - points[end]).Length == pytest.approx(pairs[end][0], abs=1e-9)
    # the arc keeps 5 pi less L_in of the corner it runs into and L_out of the one it leaves
    assert kept.Length == pytest.approx(5 * math.pi - pairs[start][0] - pairs[end][1], abs=1e-9)
    assert_g2_with_one_extremum(wire, pieces, 2)
