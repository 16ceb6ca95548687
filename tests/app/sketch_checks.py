"""What the in-sketch fillet tests measure: each fillet against a fresh make_fillet of its corner,
its curvature extrema, the G2 joints on the sketch's own edges, a clean solve."""
import numpy as np
from hypothesis import strategies as st

import FreeCAD
import Part
import Sketcher

import freecad_euler
from freecad_euler.app.edge_geometry import EdgeCurve
from freecad_euler.app.sketch_fillet import _sharp_geometry, sketch_state
from freecad_euler.app.sketch_records import read_records
from helpers import edge_ends, extremum_count, is_line

SOLVER_COMPLAINTS = ("redundant", "conflicting", "malformed", "over-constrained")
#: Where two end points are taken for the same (the fillets' ends, matched to make_fillet's).
MATCH = 1e-6


def assert_solver_clean(sketch, console):
    """Solved (0), no redundant, conflicting or malformed constraint (reported or printed;
    FreeCAD 0.20 has no Conflicting / Redundant attributes: ``solve()`` returns -2 for
    redundant and -3 for conflicting constraints, partial redundancy only prints)."""
    assert sketch.solve() == 0
    for attribute in ("Conflicting", "Redundant", "PartiallyRedundant", "MalformedConstraints"):
        assert list(getattr(sketch, attribute, [])) == [], attribute
    printed = console().lower()
    assert not [word for word in SOLVER_COMPLAINTS if word in printed], printed


def shown_fillets(sketch, only=None):
    """(record, curve) of each fillet the sketch shows (``only``: of those record indices)."""
    records = read_records(sketch)
    return [(f, sketch.Geometry[f.geometry]) for k, f in enumerate(records.fillets)
            if not sketch.getConstruction(f.geometry) and (only is None or k in only)]


def piece_lengths(sketch):
    """The length of the piece of each defining edge, in edge order."""
    pieces = read_records(sketch).pieces
    return [sketch.Geometry[pieces[edge]].length() for edge in sorted(pieces)]


def sharp_base(sketch, name="Sharp"):
    """A Part feature of the sketch's sharp profile (each in-sketch fillet's corner sharp)."""
    geometry = sketch.Geometry
    base = sketch.Document.addObject("Part::Feature", name)
    base.Shape = Part.Compound([geometry[i].toShape() for i in _sharp_geometry(sketch, read_records(sketch))])
    return base


def _oriented(poles, start):
    return poles if (poles[0] - start).Length <= (poles[-1] - start).Length else poles[::-1]


def _touches(edge, point):
    return min((v.Point - point).Length for v in edge.Vertexes) <= MATCH


def _expected_poles(edges, start, end):
    """The poles of make_fillet's fillet from ``start`` to ``end`` (its halves joined at the
    higher degree, as fillet_sketch writes it), or None: the edge from one to the other, or
    two edges that meet, one at each."""
    first = [e for e in edges if _touches(e, start)]
    last = [e for e in edges if _touches(e, end)]
    pairs = [(a, b) for a in first for b in last
             if a.isSame(b) or any(_touches(b, v.Point) for v in a.Vertexes if (v.Point - start).Length > MATCH)]
    if not pairs:
        return None
    a, b = pairs[0]
    curves = [a.Curve.copy()] if a.isSame(b) else [a.Curve.copy(), b.Curve.copy()]
    degree = max(c.Degree for c in curves)
    for curve in curves:
        curve.increaseDegree(degree)
    poles = _oriented(curves[0].getPoles(), start)
    if len(curves) == 2:
        poles += _oriented(curves[1].getPoles(), poles[-1])[1:]
    return poles


def fresh_fillet_gap(sketch, only=None, **options):
    """The largest distance between the poles of each fillet the sketch shows (``only``: of
    those record indices) and those of a fresh ``make_fillet`` (``options``) of its sharp
    profile at the same corners, relative to the fillet's size (its chord) -> (gap, fillets
    compared)."""
    doc = sketch.Document
    base = sharp_base(sketch)
    try:
        fillet = freecad_euler.make_fillet(base, comb=False, **options)
        doc.recompute()
        edges = [e for e in fillet.Shape.Edges if isinstance(e.Curve, Part.BSplineCurve)]
        worst, compared = 0.0, 0
        for _, curve in shown_fillets(sketch, only):
            start, end = curve.StartPoint, curve.EndPoint
            expected = _expected_poles(edges, start, end)
            assert expected is not None, f"no make_fillet fillet from {start} to {end}"
            poles = curve.getPoles()
            assert len(poles) == len(expected)
            size = (end - start).Length
            worst = max(worst, max((p - q).Length for p, q in zip(poles, expected)) / size)
            compared += 1
        return worst, compared
    finally:
        for obj in [o for o in doc.Objects if o.Name.startswith(("EulerFillet", "Sharp"))]:
            doc.removeObject(obj.Name)


def signed_curvature(curve, count=401):
    """The signed curvature (x' y'' - y' x'') / |P'|^3 of a sketch curve at ``count`` parameters."""
    edge = curve.toShape()
    _, d1, d2 = EdgeCurve(edge).derivatives(np.linspace(edge.FirstParameter, edge.LastParameter, count))
    return (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.hypot(d1[:, 0], d1[:, 1]) ** 3


def fillet_extrema(sketch):
    """The number of extrema of the signed curvature of each fillet the sketch shows (next to a
    concave arc a fillet's curvature changes sign: its unsigned curvature has a zero there)."""
    return [extremum_count(signed_curvature(curve).tolist()) for _, curve in shown_fillets(sketch)]


def joint_bar(sketch):
    """(largest tangent gap, largest |delta kappa| times the fillet's size) at the joints of the
    fillets the sketch shows with their neighbours, measured on the sketch shape's edges."""
    ends = [(curve.StartPoint, curve.EndPoint) for _, curve in shown_fillets(sketch)]
    tangents, jumps = [0.0], [0.0]
    for wire in sketch.Shape.Wires:
        edges = wire.OrderedEdges
        pairs = list(zip(edges, edges[1:])) + ([(edges[-1], edges[0])] if wire.isClosed() else [])
        for left, right in pairs:
            fillet = next(((a, b) for a, b in ends if any(_touches(e, a) and _touches(e, b) and not is_line(e)
                                                           for e in (left, right))), None)
            if fillet is None:
                continue
            (_, _, _), (p1, t1, k1) = edge_ends(left)
            (p2, t2, k2), _ = edge_ends(right)
            tangents.append((t1 - t2).Length)
            jumps.append(abs(k1 - k2) * (fillet[1] - fillet[0]).Length)
    return max(tangents), max(jumps)


def set_dimension(sketch, index, value):
    sketch.setDatum(index, FreeCAD.Units.Quantity(f"{value} mm"))


def constrained_rectangle(doc, width=10.0, height=12.6):
    """A rectangle with Horizontal / Vertical lines, its first corner on the origin
    (DistanceX / DistanceY) and its width and height dimensioned."""
    points = [FreeCAD.Vector(0, 0, 0), FreeCAD.Vector(width, 0, 0), FreeCAD.Vector(width, height, 0),
              FreeCAD.Vector(0, height, 0)]
    sketch = doc.addObject("Sketcher::SketchObject", "Rectangle")
    sketch.addGeometry([Part.LineSegment(points[i], points[(i + 1) % 4]) for i in range(4)], False)
    constraints = [Sketcher.Constraint("Coincident", i, 2, (i + 1) % 4, 1) for i in range(4)]
    constraints += [Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Horizontal", 2),
                    Sketcher.Constraint("Vertical", 1), Sketcher.Constraint("Vertical", 3),
                    Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 0.0),
                    Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0),
                    Sketcher.Constraint("DistanceX", 0, 1, 0, 2, width),
                    Sketcher.Constraint("DistanceY", 1, 1, 1, 2, height)]
    sketch.addConstraint(constraints)
    doc.recompute()
    return sketch


def dimension(sketch, kind, value):
    """The index of the ``kind`` constraint of that value."""
    return [i for i, c in enumerate(sketch.Constraints) if c.Type == kind and c.Value == value][0]


def edit_dimension(sketch, kind, old, new, counts):
    """Set the ``kind`` dimension of value ``old`` to ``new``: True if the Sketcher takes it;
    where it refuses (ValueError) the sketch must be as it was, and the refusal is counted."""
    before = sketch_state(sketch)
    try:
        sketch.setDatum(dimension(sketch, kind, old), FreeCAD.Units.Quantity(f"{new} mm"))
    except ValueError:
        assert sketch_state(sketch) == before
        counts["refused"] += 1
        return False
    return True


#: Smallest edit the property tests draw, as a share of their largest: an edit of about
#: 1e-5 of the setback is within the Sketcher's convergence tolerance (it may report the
#: old geometry as solved), so its result cannot be measured to 1e-7.
MIN_MOVE = 0.01


def edit_moves():
    """Signed edit sizes in [-1, -MIN_MOVE] and [MIN_MOVE, 1], times a test's largest move."""
    return st.one_of(st.floats(-1.0, -MIN_MOVE), st.floats(MIN_MOVE, 1.0))


def assert_edits_solved(counts, solved=30):
    """A property test's tally of edits: at least ``solved`` solved, at most one in ten refused."""
    assert counts["solved"] >= solved, counts
    assert counts["refused"] <= counts["solved"] // 10, counts
