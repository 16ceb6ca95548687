"""Sketches and wires mixing lines and arcs: make_fillet and fillet_sketch round the
line-line corners, leave tangent joints as they are and keep the arcs arcs (measured on
the FreeCAD edges)."""
import math

import pytest

import FreeCAD
import Part
import Sketcher

import freecad_euler
from freecad_euler.app.sketch_records import read_records
from freecad_euler.core.errors import EulerFilletError
from helpers import (V, console, curvature_samples, edge_ends, extremum_count, max_vertex_gap,  # noqa: F401
                     pad_in_body, reopened, unit)

SOLVER_COMPLAINTS = ("redundant", "conflicting", "malformed", "over-constrained")
METHODS = ("Bezier", "BSpline")


def arc(center, radius, start, end):
    return Part.ArcOfCircle(Part.Circle(V(*center, 0), V(0, 0, 1), radius), start, end)


def d_shape():
    """A rectangle 10 x 10 whose right side is a half circle tangent to the top and bottom
    lines: two tangent line-arc joints, two line-line corners."""
    return [Part.LineSegment(V(10, 5, 0), V(0, 5, 0)), Part.LineSegment(V(0, 5, 0), V(0, -5, 0)),
            Part.LineSegment(V(0, -5, 0), V(10, -5, 0)), arc((10, 0), 5.0, -math.pi / 2, math.pi / 2)]


def notched_slot():
    """A slot (two half circles of radius 5, centres 20 apart, tangent to the straight
    sides) whose bottom side has a V notch: four tangent joints, three line-line corners."""
    return [Part.LineSegment(V(20, 5, 0), V(0, 5, 0)), arc((0, 0), 5.0, math.pi / 2, 3 * math.pi / 2),
            Part.LineSegment(V(0, -5, 0), V(8, -5, 0)), Part.LineSegment(V(8, -5, 0), V(10, -2, 0)),
            Part.LineSegment(V(10, -2, 0), V(12, -5, 0)), Part.LineSegment(V(12, -5, 0), V(20, -5, 0)),
            arc((20, 0), 5.0, -math.pi / 2, math.pi / 2)]


SHAPES = {"d_shape": (d_shape, 2, 2), "slot": (notched_slot, 3, 4)}   # builder, line-line corners, tangent


def tangent_at(geo, end):
    edge = geo.toShape()
    return unit(edge.tangentAt(edge.LastParameter if end else edge.FirstParameter))


def end_point(geo, pos):
    return geo.StartPoint if pos == 1 else geo.EndPoint


def profile_sketch(doc, geometry, name="Sketch"):
    """A sketch of ``geometry`` (a closed chain in order; each piece may run either way) with
    a coincident constraint at every joint, a tangent one where the pieces meet tangentially
    along the walk."""
    sketch = doc.addObject("Sketcher::SketchObject", name)
    sketch.addGeometry(geometry, False)
    count = len(geometry)
    constraints, entry = [], 1
    for i in range(count):
        j, leave = (i + 1) % count, 3 - entry
        here = end_point(geometry[i], leave)
        arrive = 1 if j == 0 or (end_point(geometry[j], 1) - here).Length < 1e-9 else 2
        out_dir = tangent_at(geometry[i], leave == 2) * (1 if leave == 2 else -1)
        in_dir = tangent_at(geometry[j], arrive == 2) * (1 if arrive == 1 else -1)
        tangent = (out_dir - in_dir).Length < 1e-9
        constraints.append(Sketcher.Constraint("Tangent" if tangent else "Coincident", i, leave, j, arrive))
        entry = arrive
    sketch.addConstraint(constraints)
    doc.recompute()
    assert sketch.solve() == 0
    return sketch


def profile_wire(doc, geometry, name="Profile"):
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = Part.Wire(Part.__sortEdges__([g.toShape() for g in geometry]))
    doc.recompute()
    return obj


def circles(shape):
    """(centre, radius) of every arc of circle among the shape's edges."""
    return sorted((tuple(round(c, 9) for c in e.Curve.Center), round(e.Curve.Radius, 9))
                  for e in shape.Edges if isinstance(e.Curve, Part.Circle))


def fillet_joint_gaps(wire):
    """(position gap, tangent gap, |delta kappa|) at every joint of a fillet (a B-spline)
    with its neighbour, along the wire."""
    edges = wire.OrderedEdges
    pairs = list(zip(edges, edges[1:])) + ([(edges[-1], edges[0])] if wire.isClosed() else [])
    gaps = []
    for left, right in pairs:
        if isinstance(left.Curve, Part.BSplineCurve) or isinstance(right.Curve, Part.BSplineCurve):
            (_, _, _), (p1, t1, k1) = edge_ends(left)
            (p2, t2, k2), _ = edge_ends(right)
            gaps.append(((p1 - p2).Length, (t1 - t2).Length, abs(k1 - k2)))
    return gaps


def assert_fillets_g2(wire, fillet_count, meeting=0):
    """G2 at every joint of a fillet: at least two per fillet, less ``meeting`` joints where
    two fillets (one B-spline edge each) meet."""
    fillets = [e for e in wire.Edges if isinstance(e.Curve, Part.BSplineCurve)]
    size = max(e.Length for e in fillets)
    gaps = fillet_joint_gaps(wire)
    assert len(gaps) >= 2 * fillet_count - meeting
    assert max(g[0] for g in gaps) <= 1e-9 * size
    assert max(g[1] for g in gaps) <= 1e-9
    assert max(g[2] for g in gaps) * size <= 1e-7


def assert_pad_valid(doc, wire):
    solid = Part.Face(wire).extrude(V(0, 0, 3))
    assert solid.isValid() and len(solid.Solids) == 1
    # GProp integrates faces bounded by multi-span B-splines only to ~1e-4 (the curves are exact)
    assert solid.Volume == pytest.approx(Part.Face(wire).Area * 3, rel=1e-3)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("shape", sorted(SHAPES))
@pytest.mark.parametrize("entry", ("sketch", "wire"))
def test_make_fillet_rounds_the_line_corners(doc, shape, method, entry):
    build, line_corners, tangent = SHAPES[shape]
    base = profile_sketch(doc, build()) if entry == "sketch" else profile_wire(doc, build())
    arcs = circles(base.Shape)
    fillet = freecad_euler.make_fillet(base, method=method, size=1.0)
    assert len(fillet.RoundedCorners) == line_corners
    assert len(fillet.SkippedCorners) == tangent
    wire = fillet.Shape.Wires[0]
    assert wire.isClosed() and len(wire.Edges) == len(fillet.Shape.Edges)
    assert circles(fillet.Shape) == arcs       # the arcs stay whole arcs: same centre and radius
    assert sum(isinstance(e.Curve, Part.BSplineCurve) for e in wire.Edges) == line_corners * (
        2 if method == "Bezier" else 1)
    assert_fillets_g2(wire, line_corners)
    pieces = 2 if method == "Bezier" else 1
    fillets = [e for e in wire.OrderedEdges if isinstance(e.Curve, Part.BSplineCurve)]
    for k in range(0, len(fillets), pieces):
        assert extremum_count(curvature_samples(fillets[k:k + pieces])) == 1
    assert_pad_valid(doc, wire)


def test_a_picked_tangent_joint_is_left_and_reported(doc, console):
    sketch = profile_sketch(doc, d_shape())
    fillet = freecad_euler.make_fillet(sketch, size=1.0, corners=[0, 1])
    assert list(fillet.RoundedCorners) == [1] and list(fillet.SkippedCorners) == [0]
    assert "Sketch: corner 0 (Vertex1): the edges meet tangentially" in console()
    done = freecad_euler.fillet_sketch(sketch, size=1.0, corners=[0, 1])
    assert done.result.rounded == [1] and done.result.tangent == [0]
    assert "Sketch: corner 0 (Vertex1): the edges meet tangentially" in console()


def test_an_open_sketch_chain_line_arc_line(doc, console):
    sketch = doc.addObject("Sketcher::SketchObject", "Open")
    sketch.addGeometry([Part.LineSegment(V(0, 0, 0), V(10, 0, 0)),
                        Part.ArcOfCircle(Part.Circle(V(15, -5, 0), V(0, 0, 1), math.hypot(5, 5)),
                                         math.pi / 4, 3 * math.pi / 4),
                        Part.LineSegment(V(20, 0, 0), V(30, 0, 0))], False)
    sketch.addConstraint([Sketcher.Constraint("Coincident", 0, 2, 1, 2), Sketcher.Constraint("Coincident", 1, 1, 2, 1)])
    doc.recompute()
    done = freecad_euler.fillet_sketch(sketch, size=1.5)
    assert done.result.rounded == [1, 2]
    assert sketch.solve() == 0
    printed = console().lower()
    assert not [word for word in SOLVER_COMPLAINTS if word in printed], printed
    doc.recompute()
    wire = sketch.Shape.Wires[0]
    assert len(sketch.Shape.Wires) == 1 and not wire.isClosed()
    assert_fillets_g2(wire, 2)


def solved_wire(doc, sketch, console):
    """The sketch solves (0) with no solver complaint on any FreeCAD version (0.20 has no
    Conflicting / Redundant attributes: its complaints are printed), recomputes valid and
    gives one closed wire, returned."""
    assert sketch.solve() == 0
    printed = console().lower()
    assert not [word for word in SOLVER_COMPLAINTS if word in printed], printed
    for attribute in ("Conflicting", "Redundant", "PartiallyRedundant", "MalformedConstraints"):
        assert list(getattr(sketch, attribute, [])) == []
    doc.recompute()
    assert "Invalid" not in sketch.State
    assert len(sketch.Shape.Wires) == 1 and sketch.Shape.Wires[0].isClosed()
    return sketch.Shape.Wires[0]


def geometry_kinds(sketch):
    return [type(g).__name__ for i, g in enumerate(sketch.Geometry) if not sketch.getConstruction(i)]


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_fillet_sketch_keeps_the_arcs_and_solves(doc, console, shape, method):
    build, line_corners, tangent = SHAPES[shape]
    sketch = profile_sketch(doc, build())
    arcs = [(tuple(g.Center), g.Radius, g.FirstParameter, g.LastParameter)
            for g in sketch.Geometry if isinstance(g, Part.ArcOfCircle)]
    done = freecad_euler.fillet_sketch(sketch, method=method, size=1.0)
    assert len(done.fillet_geometry) == line_corners
    assert sorted(done.result.skipped) == sorted(done.result.tangent) and len(done.result.tangent) == tangent
    assert [(tuple(g.Center), g.Radius, g.FirstParameter, g.LastParameter)
            for g in sketch.Geometry if isinstance(g, Part.ArcOfCircle)] == arcs
    wire = solved_wire(doc, sketch, console)
    assert geometry_kinds(sketch).count("BSplineCurve") == line_corners
    assert_fillets_g2(wire, line_corners)
    assert_pad_valid(doc, wire)
    pytest.importorskip("PartDesign")
    padded = profile_sketch(doc, build(), name="BodySketch")
    freecad_euler.fillet_sketch(padded, method=method, size=1.0)
    pad = pad_in_body(doc, padded)
    assert "Invalid" not in pad.State
    assert pad.Shape.isValid() and len(pad.Shape.Solids) == 1


def test_a_profile_of_one_full_circle_is_refused(doc):
    obj = doc.addObject("Part::Feature", "Circle")
    obj.Shape = Part.Wire([Part.Circle(V(0, 0, 0), V(0, 0, 1), 4.0).toShape()])
    with pytest.raises(EulerFilletError, match="Circle: no corner to round: every wire is one edge"):
        freecad_euler.make_fillet(obj, size=1.0)


def half_disc():
    """The diameter from (-5, 0) to (5, 0) and the half circle back: two line-arc corners at 90 deg."""
    return [Part.LineSegment(V(-5, 0, 0), V(5, 0, 0)), arc((0, 0), 5.0, 0.0, math.pi)]


def half_disc_against_the_arc():
    """The half disc walked clockwise: its first line runs from (5, 0) to (-5, 0), so the
    chain runs along the (counter-clockwise) arc against its parameter."""
    return [Part.LineSegment(V(5, 0, 0), V(-5, 0, 0)), arc((0, 0), 5.0, 0.0, math.pi)]


def lens():
    """Two arcs of radius 10 through (-6, 0) and (6, 0): two arc-arc corners at 106 deg."""
    a = math.atan2(8, 6)
    return [arc((0, -8), 10.0, a, math.pi - a), arc((0, 8), 10.0, math.pi + a, 2 * math.pi - a)]


def arched_window():
    """A 10 x 5 rectangle under an arc of centre (5, 0): two line-line corners, two line-arc
    corners at 45 deg."""
    return [Part.LineSegment(V(0, 0, 0), V(10, 0, 0)), Part.LineSegment(V(10, 0, 0), V(10, 5, 0)),
            arc((5, 0), math.hypot(5, 5), math.pi / 4, 3 * math.pi / 4), Part.LineSegment(V(0, 5, 0), V(0, 0, 0))]


CURVED = {"half_disc": (half_disc, 2), "lens": (lens, 2), "arched_window": (arched_window, 4),
          "half_disc_against_the_arc": (half_disc_against_the_arc, 2)}
#: Where the B-spline method's hermite_g2 cubic has one curvature extremum at every corner
#: (at the lens's arc-arc corners it finds none, and the two Bezier halves are used).
ONE_CUBIC = ("half_disc", "arched_window", "half_disc_against_the_arc")


def arc_lengths(shape):
    return sorted(round(e.Length, 9) for e in shape.Edges if isinstance(e.Curve, Part.Circle))


def assert_one_extremum_per_fillet(wire, rounded):
    """Each fillet (a run of B-spline edges) has one curvature extremum."""
    runs, run = [], []
    for edge in wire.OrderedEdges + wire.OrderedEdges[:1]:
        if isinstance(edge.Curve, Part.BSplineCurve):
            run.append(edge)
        elif run:
            runs.append(run)
            run = []
    assert len(runs) == rounded
    for fillet in runs:
        assert extremum_count(curvature_samples(fillet)) == 1


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("shape", sorted(CURVED))
@pytest.mark.parametrize("entry", ("sketch", "wire"))
def test_make_fillet_rounds_corners_next_to_arcs(doc, shape, method, entry):
    build, rounded = CURVED[shape]
    base = profile_sketch(doc, build()) if entry == "sketch" else profile_wire(doc, build())
    arcs, lengths = circles(base.Shape), arc_lengths(base.Shape)
    fillet = freecad_euler.make_fillet(base, method=method, size=1.0)
    assert len(fillet.RoundedCorners) == rounded and list(fillet.SkippedCorners) == []
    bsplines = [e for e in fillet.Shape.Edges if isinstance(e.Curve, Part.BSplineCurve)]
    if method == "BSpline" and shape in ONE_CUBIC:      # one cubic B-spline per corner, next to arcs too
        assert list(fillet.Degrees) == [3] * rounded and len(bsplines) == rounded
    else:                            # two Euler Bezier halves per corner
        assert len(bsplines) == 2 * rounded and min(fillet.Degrees) >= 4
    wire = fillet.Shape.Wires[0]
    assert wire.isClosed() and len(wire.Edges) == len(fillet.Shape.Edges)
    assert circles(fillet.Shape) == arcs          # trimmed arcs of the same circles
    trimmed = arc_lengths(fillet.Shape)
    assert all(t < l for t, l in zip(trimmed, lengths))
    assert_fillets_g2(wire, rounded)
    assert_one_extremum_per_fillet(wire, rounded)
    assert_pad_valid(doc, wire)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("shape", sorted(CURVED))
def test_fillet_sketch_rounds_corners_next_to_arcs(doc, console, shape, method):
    build, rounded = CURVED[shape]
    sketch = profile_sketch(doc, build())
    arcs = circles(sketch.Shape)
    done = freecad_euler.fillet_sketch(sketch, method=method, size=1.0)
    assert len(done.fillet_geometry) == rounded
    wire = solved_wire(doc, sketch, console)
    assert circles(sketch.Shape) == arcs
    assert_fillets_g2(wire, rounded)
    assert_one_extremum_per_fillet(wire, rounded)
    assert_pad_valid(doc, wire)
    pytest.importorskip("PartDesign")
    pad = pad_in_body(doc, sketch)
    assert "Invalid" not in pad.State
    assert pad.Shape.isValid() and len(pad.Shape.Solids) == 1


def fillet_joints(wire):
    """(tangent gap, |delta kappa| * fillet size, True where the neighbour is a line) at each
    fillet joint with a line or an arc."""
    edges = wire.OrderedEdges
    size = max(e.Length for e in edges if isinstance(e.Curve, Part.BSplineCurve))
    joints = []
    for left, right in zip(edges, edges[1:] + edges[:1]):
        kinds = [isinstance(e.Curve, Part.BSplineCurve) for e in (left, right)]
        if kinds.count(True) == 1:
            (_, _, _), (_, t1, k1) = edge_ends(left)
            (_, t2, k2), _ = edge_ends(right)
            line = isinstance((right if kinds[0] else left).Curve, (Part.Line, Part.LineSegment))
            joints.append(((t1 - t2).Length, abs(k1 - k2) * size, line))
    return joints


@pytest.mark.parametrize("method", METHODS)
def test_radius_edits_keep_the_arc_joints_g2(doc, console, method):
    """A half disc with its radius and its centre's place dimensioned: after each edit of the
    radius the sketch solves and every fillet joint stays tangent and curvature-continuous,
    the arc joints too (the fillets are laid again from the edited arc: app/sketch_relay.py)."""
    sketch = profile_sketch(doc, half_disc())
    sketch.addConstraint([Sketcher.Constraint("Radius", 1, 5.0), Sketcher.Constraint("Coincident", 1, 3, -1, 1),
                          Sketcher.Constraint("PointOnObject", 0, 1, -1)])
    assert sketch.solve() == 0
    done = freecad_euler.fillet_sketch(sketch, method=method, size=1.0)
    assert done.construction_geometry == [0, 1] and len(done.piece_geometry) == 2     # the line and the arc
    solved_wire(doc, sketch, console)
    radius = [c.Type for c in sketch.Constraints].index("Radius")
    for value in (5.5, 6.0, 4.5):
        sketch.setDatum(radius, FreeCAD.Units.Quantity(f"{value} mm"))
        wire = solved_wire(doc, sketch, console)
        arcs = [e for e in wire.Edges if isinstance(e.Curve, Part.Circle)]
        assert len(arcs) == 1 and arcs[0].Curve.Radius == pytest.approx(value)
        joints = fillet_joints(wire)
        assert len(joints) == 4 and sum(not g[2] for g in joints) == 2
        assert max(g[0] for g in joints) <= 1e-9
        assert max(g[1] for g in joints) <= 1e-7


def ellipse_and_bspline():
    """A closed chain: a line, a quarter of an ellipse, a B-spline and a line, every joint at
    an angle (line-ellipse, ellipse-B-spline, B-spline-line, line-line)."""
    ellipse = Part.ArcOfEllipse(Part.Ellipse(V(10, 0, 0), 6.0, 3.0), 0.0, math.pi / 2)   # (16, 0) -> (10, 3)
    curve = Part.BSplineCurve()
    curve.buildFromPolesMultsKnots([V(10, 3, 0), V(6, 9, 0), V(2, 6, 0), V(0, 8, 0)], [4, 4], [0, 1], False, 3)
    return [Part.LineSegment(V(0, 0, 0), V(16, 0, 0)), ellipse, curve, Part.LineSegment(V(0, 8, 0), V(0, 0, 0))]


def curve_kinds(shape):
    return sorted(type(e.Curve).__name__ for e in shape.Edges if not isinstance(e.Curve, (Part.Line, Part.LineSegment)))


@pytest.mark.parametrize("entry", ("make_fillet", "fillet_sketch"))
def test_corners_next_to_an_ellipse_and_a_bspline(doc, console, entry):
    sketch = profile_sketch(doc, ellipse_and_bspline())
    before = curve_kinds(sketch.Shape)
    if entry == "make_fillet":
        fillet = freecad_euler.make_fillet(sketch, size=0.8)
        assert list(fillet.RoundedCorners) == [0, 1, 2, 3]
        wire = fillet.Shape.Wires[0]
        assert wire.isClosed()
    else:
        done = freecad_euler.fillet_sketch(sketch, size=0.8)
        assert len(done.fillet_geometry) == 4
        wire = solved_wire(doc, sketch, console)
    def is_base_curve(edge):      # the fillets are B-splines of degree >= 5 or with >= 7 poles
        curve = edge.Curve
        return isinstance(curve, Part.Ellipse) or (isinstance(curve, Part.BSplineCurve) and curve.NbPoles == 4)

    kept = [e for e in wire.Edges if is_base_curve(e)]
    assert sorted(type(e.Curve).__name__ for e in kept) == ["BSplineCurve", "Ellipse"]   # curves stay curves
    ellipse = next(e for e in kept if isinstance(e.Curve, Part.Ellipse))
    assert (ellipse.Curve.MajorRadius, ellipse.Curve.MinorRadius) == pytest.approx((6.0, 3.0))
    assert curve_kinds(sketch.Shape if entry == "fillet_sketch" else wire).count("Ellipse") == before.count("Ellipse")
    assert_fillets_g2(wire, 4)
    assert_pad_valid(doc, wire)


def test_a_placed_sketch_keeps_its_arcs_in_place_and_reopens(tmp_path):
    doc = FreeCAD.newDocument("MixedRoundTrip")       # closed by reopened()
    sketch = profile_sketch(doc, arched_window())
    sketch.Placement = FreeCAD.Placement(V(3, -2, 7), FreeCAD.Rotation(V(1, 1, 0), 35))
    doc.recompute()
    arcs = circles(sketch.Shape)            # global centres of the placed sketch's arcs
    fillet = freecad_euler.make_fillet(sketch, method="Bezier", size=1.0)
    assert circles(fillet.Shape) == arcs
    wire = fillet.Shape.Wires[0]
    assert_fillets_g2(wire, 4)
    vertices = [tuple(v.Point) for v in fillet.Shape.Vertexes]
    name = fillet.Name
    with reopened(doc, tmp_path, "mixed.FCStd") as again:
        restored = again.getObject(name)
        restored.touch()
        again.recompute()
        assert restored.isValid() and list(restored.RoundedCorners) == [0, 1, 2, 3]
        assert max_vertex_gap([tuple(v.Point) for v in restored.Shape.Vertexes], vertices) <= 1e-9


@pytest.mark.parametrize("size_mode, size", [("MinRadius", 0.6), ("Deviation", 0.9), ("EdgeFraction", 0.1)])
def test_every_size_mode_next_to_arcs(doc, size_mode, size):
    fillet = freecad_euler.make_fillet(profile_wire(doc, half_disc()), size_mode=size_mode, size=size)
    assert list(fillet.RoundedCorners) == [0, 1]
    if size_mode == "MinRadius":
        assert list(fillet.MinRadii) == pytest.approx([size, size], rel=1e-9)
    assert_fillets_g2(fillet.Shape.Wires[0], 2)


def test_constraints_on_the_arcs_stay_valid(doc, console):
    """A lens whose arcs are Equal, one with a Radius, its corner points dimensioned: after
    fillet_sketch the sketch solves clean; the arcs keep their circle through a radius edit
    and the fillets stay G2 to them."""
    sketch = profile_sketch(doc, lens())
    sketch.addConstraint([Sketcher.Constraint("Equal", 0, 1), Sketcher.Constraint("Radius", 0, 10.0),
                          Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 6.0),
                          Sketcher.Constraint("PointOnObject", 0, 1, -1),
                          Sketcher.Constraint("DistanceX", 1, 1, -1, 1, 6.0)])
    assert sketch.solve() == 0
    freecad_euler.fillet_sketch(sketch, method="Bezier", size=1.0)
    solved_wire(doc, sketch, console)
    radius = [c.Type for c in sketch.Constraints].index("Radius")
    for value in (10.5, 9.0):
        sketch.setDatum(radius, FreeCAD.Units.Quantity(f"{value} mm"))
        wire = solved_wire(doc, sketch, console)
        arcs = [e for e in wire.Edges if isinstance(e.Curve, Part.Circle)]
        assert len(arcs) == 2 and [a.Curve.Radius for a in arcs] == pytest.approx([value, value])
        joints = fillet_joints(wire)
        assert max(g[0] for g in joints) <= 1e-9 and max(g[1] for g in joints) <= 1e-7   # G2 at the arc joints


def test_a_wire_with_a_reversed_arc_edge(doc):
    """A half disc as a compound whose arc edge is reversed (orientation "Reversed"): the
    reader joins the edges, both corners are rounded G2 and the arc is kept."""
    line = Part.LineSegment(V(-5, 0, 0), V(5, 0, 0)).toShape()
    edge = Part.ArcOfCircle(Part.Circle(V(0, 0, 0), V(0, 0, 1), 5.0), 0.0, math.pi).toShape()
    edge.reverse()
    obj = doc.addObject("Part::Feature", "Reversed")
    obj.Shape = Part.Compound([line, edge])
    assert "Reversed" in [e.Orientation for e in obj.Shape.Edges]
    for method in METHODS:
        fillet = freecad_euler.make_fillet(obj, method=method, size=1.0, comb=False)
        assert list(fillet.RoundedCorners) == [0, 1]
        assert circles(fillet.Shape) == circles(obj.Shape)
        assert_fillets_g2(fillet.Shape.Wires[0], 2)


@pytest.mark.parametrize("entry", ("make_fillet", "fillet_sketch"))
def test_fillets_meeting_on_a_line_next_to_an_arc(doc, console, entry):
    """Edge fraction 0.5 on the arched window: on each 5 long side a line-line fillet and a
    line-arc fillet meet at the midpoint; the side lines are consumed."""
    sketch = profile_sketch(doc, arched_window())
    if entry == "make_fillet":
        wire = freecad_euler.make_fillet(sketch, size_mode="EdgeFraction", size=0.5, comb=False).Shape.Wires[0]
        assert sum(isinstance(e.Curve, (Part.Line, Part.LineSegment)) for e in wire.Edges) == 1
    else:
        done = freecad_euler.fillet_sketch(sketch, size_mode="EdgeFraction", size=0.5)
        pieces = read_records(sketch).pieces
        consumed = [edge for edge in done.construction_geometry if sketch.getConstruction(pieces[edge])]
        assert consumed == [1, 3]      # the two side lines' pieces, consumed
        wire = solved_wire(doc, sketch, console)
    assert wire.isClosed()
    assert_fillets_g2(wire, 4, meeting=2)
    assert_pad_valid(doc, wire)


@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_tangent_joints_are_the_arc_ends(doc, shape):
    """profile.tangent_corners: the vertices where an arc meets a line tangentially (what the
    fillet panel lists without a check box); none on a chain of lines."""
    from freecad_euler.app.profile import read_profile, tangent_corners

    build, _, tangent = SHAPES[shape]
    profile = read_profile(profile_sketch(doc, build()))
    joints = tangent_corners(profile)
    assert len(joints) == tangent and joints == sorted(joints)
    arc_ends = [(round(p.x, 9), round(p.y, 9)) for g in build() if isinstance(g, Part.ArcOfCircle)
                for p in (g.StartPoint, g.EndPoint)]
    points = [profile.point(j) for j in joints]
    assert sorted((round(x, 9) + 0.0, round(y, 9) + 0.0) for x, y in points) == sorted(arc_ends)
    lines = profile_wire(doc, [Part.LineSegment(V(0, 0, 0), V(4, 0, 0)), Part.LineSegment(V(4, 0, 0), V(4, 3, 0)),
                               Part.LineSegment(V(4, 3, 0), V(0, 0, 0))], name="Triangle")
    assert tangent_corners(read_profile(lines)) == []
