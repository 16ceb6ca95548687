"""What the in-sketch fillet tests measure: each fillet against a fresh make_fillet of its corner,
its curvature extrema, the G2 joints on the sketch's own edges, a clean solve."""
import FreeCAD
import Part

import freecad_euler
from freecad_euler.app.sketch_fillet import _sharp_geometry
from freecad_euler.app.sketch_records import read_records
from helpers import curvature_samples, extremum_count, is_line, joint_gaps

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


def shown_fillets(sketch):
    """(record, curve) of each fillet the sketch shows."""
    records = read_records(sketch)
    return [(f, sketch.Geometry[f.geometry]) for f in records.fillets if not sketch.getConstruction(f.geometry)]


def sharp_base(sketch, name="Sharp"):
    """A Part feature of the sketch's sharp profile (each in-sketch fillet's corner sharp)."""
    geometry = sketch.Geometry
    base = sketch.Document.addObject("Part::Feature", name)
    base.Shape = Part.Compound([geometry[i].toShape() for i in _sharp_geometry(sketch, read_records(sketch))])
    return base


def _oriented(poles, start):
    return poles if (poles[0] - start).Length <= (poles[-1] - start).Length else poles[::-1]


def _expected_poles(edges, start, end):
    """The poles of make_fillet's fillet from ``start`` to ``end`` (its halves joined at the
    higher degree, as fillet_sketch writes it), or None."""
    first = [e for e in edges if min((v.Point - start).Length for v in e.Vertexes) <= MATCH]
    last = [e for e in edges if min((v.Point - end).Length for v in e.Vertexes) <= MATCH]
    if not first or not last:
        return None
    curves = [first[0].Curve.copy()] if first[0].isSame(last[0]) else [first[0].Curve.copy(), last[0].Curve.copy()]
    degree = max(c.Degree for c in curves)
    for curve in curves:
        curve.increaseDegree(degree)
    poles = _oriented(curves[0].getPoles(), start)
    if len(curves) == 2:
        poles += _oriented(curves[1].getPoles(), poles[-1])[1:]
    return poles


def fresh_fillet_gap(sketch, **options):
    """The largest distance between the poles of each fillet the sketch shows and those of a
    fresh ``make_fillet`` (``options``) of its sharp profile at the same corners, relative to
    the fillet's size (its chord) -> (gap, fillets compared)."""
    doc = sketch.Document
    base = sharp_base(sketch)
    try:
        fillet = freecad_euler.make_fillet(base, comb=False, **options)
        doc.recompute()
        edges = [e for e in fillet.Shape.Edges if isinstance(e.Curve, Part.BSplineCurve)]
        worst, compared = 0.0, 0
        for _, curve in shown_fillets(sketch):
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


def fillet_extrema(sketch):
    """The number of curvature extrema of each fillet the sketch shows."""
    return [extremum_count(curvature_samples([curve.toShape()], 401)) for _, curve in shown_fillets(sketch)]


def joint_bar(sketch):
    """(largest tangent gap, largest |delta kappa| times the size) at the joints of the sketch
    shape's curved edges, every wire."""
    tangents, jumps = [0.0], [0.0]
    for wire in sketch.Shape.Wires:
        curved = [e for e in wire.Edges if not is_line(e)]
        if not curved:
            continue
        size = max(e.Length for e in curved)
        for _, tangent, jump in joint_gaps(wire, curved_only=True):
            tangents.append(tangent)
            jumps.append(jump * size)
    return max(tangents), max(jumps)


def set_dimension(sketch, index, value):
    sketch.setDatum(index, FreeCAD.Units.Quantity(f"{value} mm"))
