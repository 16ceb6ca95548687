"""Segment records of the core -> FreeCAD Part edges and wires.

A fillet half of the Bezier method becomes a single-span clamped
``Part.BSplineCurve`` of degree n (its Bernstein poles are the B-spline
poles); a fillet of the B-spline method becomes one cubic
``Part.BSplineCurve`` with the core's clamped knot vector; straight pieces
become ``Part.LineSegment`` edges.  The conversion is exact.

A whole path is written as one wire in OpenCASCADE's BRep text format and
read back: consecutive edges then share their vertex and the wire is built
in linear time (``Part.Wire(edges)`` is quadratic in the edge count).
Numbers are written as hexadecimal floats, exact and quick to format.
"""

import numpy as np

import FreeCAD
import Part

from freecad_euler.core.curves.segments import SegmentKind


def to_vectors(points):
    """(k, 2) or (k, 3) array -> list of ``FreeCAD.Vector`` (z = 0 for 2D)."""
    pts = np.asarray(points, dtype=float)
    if pts.shape[1] == 2:
        return [FreeCAD.Vector(x, y, 0.0) for x, y in pts.tolist()]
    return [FreeCAD.Vector(x, y, z) for x, y, z in pts.tolist()]


def knots_and_mults(full_knots):
    """Full knot vector -> (distinct knots, multiplicities)."""
    values, mults = [], []
    for knot in np.asarray(full_knots, dtype=float).tolist():
        if values and knot == values[-1]:
            mults[-1] += 1
        else:
            values.append(knot)
            mults.append(1)
    return values, mults


def curve_data(segment):
    """(degree, distinct knots, multiplicities) of a curved segment."""
    degree = int(segment.degree)
    if segment.kind == SegmentKind.BEZIER:
        return degree, [0.0, 1.0], [degree + 1, degree + 1]
    if segment.kind == SegmentKind.BSPLINE:
        return (degree, *knots_and_mults(segment.knots))
    raise TypeError(f"unknown segment kind {segment.kind!r}")


def segment_curve(segment):
    """One core segment record -> ``Part.LineSegment`` or ``Part.BSplineCurve``."""
    poles = to_vectors(segment.poles)
    if segment.kind == SegmentKind.LINE:
        return Part.LineSegment(poles[0], poles[-1])
    curve = Part.BSplineCurve()
    degree, knots, mults = curve_data(segment)
    curve.buildFromPolesMultsKnots(poles, mults, knots, False, degree)
    return curve


def joined_curve(segments):
    """Segments joined end to end -> one ``Part.BSplineCurve`` (the same curves): each raised
    to the highest degree p, their knot vectors laid one after the other, each joint a knot
    of multiplicity p (C0 in the parameter; the pieces' own G2 at the joint is kept)."""
    curves = [segment_curve(segment) for segment in segments]
    curves = [c if isinstance(c, Part.BSplineCurve) else c.toBSpline() for c in curves]
    if len(curves) == 1:
        return curves[0]
    degree = max(c.Degree for c in curves)
    poles, knots, mults = [], [], []
    for curve in curves:
        curve.increaseDegree(degree)
        own = curve.getKnots()
        if not knots:
            poles, knots, mults = curve.getPoles(), list(own), list(curve.getMultiplicities())
            continue
        mults[-1] = degree
        poles += curve.getPoles()[1:]
        knots += [knots[-1] + k - own[0] for k in own[1:]]
        mults += list(curve.getMultiplicities()[1:])
    joined = Part.BSplineCurve()
    joined.buildFromPolesMultsKnots(poles, mults, knots, False, degree)
    return joined


def segments_to_edges(segments):
    """Core segment records -> list of ``Part.Edge`` in the same order."""
    return [segment_curve(segment).toShape() for segment in segments]


def edges_to_wire(edges, group=16):
    """Ordered, end-to-end edges -> one ``Part.Wire``, in the same order.

    ``Part.Wire(edges)`` costs quadratic time in the edge count; joining
    small wires of ``group`` edges, then wires of those, is several times
    faster for long paths and keeps the order (so the vertex order is
    reproducible).
    """
    shapes = list(edges)
    while len(shapes) > group:
        shapes = [Part.Wire(shapes[i:i + group]) for i in range(0, len(shapes), group)]
    return Part.Wire(shapes)


def _point_template(dim, count):
    """%-template of ``count`` points: "x y z" each, z = 0 for 2D points."""
    return " ".join(["%s %s 0" if dim == 2 else "%s %s %s"] * count)


def _hex(values):
    """Floats -> exact hexadecimal text (read back bit for bit by OpenCASCADE)."""
    return tuple(map(float.hex, values))


def _curve_key(segment):
    if segment.kind == SegmentKind.LINE:
        return (SegmentKind.LINE,)
    degree, knots, mults = curve_data(segment)
    return (SegmentKind.BSPLINE, degree, len(segment.poles), tuple(knots), tuple(mults))


def _curve_group(key, members, dim):
    """BRep text of curves sharing a shape of record, and their parameter ranges."""
    if key[0] == SegmentKind.LINE:
        starts = np.array([m.poles[0] for m in members])
        chords = np.array([m.poles[-1] for m in members]) - starts
        lengths = np.linalg.norm(chords, axis=1)
        values = np.hstack([starts, chords / lengths[:, None]])
        template = "1 " + _point_template(dim, 2)
        return ("\n".join([template] * len(members)) % _hex(values.ravel().tolist()),
                [(0.0, length) for length in lengths.tolist()])
    _, degree, pole_count, knots, mults = key
    spans = " ".join(f"{knot.hex()} {mult}" for knot, mult in zip(knots, mults))
    template = f"7 0 0 {degree} {pole_count} {len(knots)} {_point_template(dim, pole_count)} {spans}"
    values = np.array([m.poles for m in members]).ravel().tolist()
    return "\n".join([template] * len(members)) % _hex(values), [(knots[0], knots[-1])] * len(members)


def segments_to_brep(segments, closed, tolerance=1e-7):
    """Core segment records -> BRep text of one wire whose edges share their vertices.

    Curves are grouped by record shape and each group is formatted at once.
    Shapes are written sub-shapes first (vertices, edges, then the wire) and
    referenced by their number counted from the end, as ``BRepTools`` does.
    """
    count = len(segments)
    dim = segments[0].poles.shape[1]
    groups = {}
    for index, segment in enumerate(segments):
        groups.setdefault(_curve_key(segment), []).append(index)
    curve_texts, edge_values = [], [None] * count
    written = 0
    for key, indices in groups.items():
        text, ranges = _curve_group(key, [segments[i] for i in indices], dim)
        curve_texts.append(text)
        for offset, (index, (first, last)) in enumerate(zip(indices, ranges)):
            edge_values[index] = (written + offset + 1, first, last)
        written += len(indices)
    points = [s.poles[0] for s in segments] + ([] if closed else [segments[-1].poles[-1]])
    vertex_count = len(points)
    total = vertex_count + count + 1
    vertex_text = "\n".join([f"Ve\n{tolerance!r}\n{_point_template(dim, 1)}\n0 0\n\n0101101\n*"]
                            * vertex_count) % _hex(np.array(points).ravel().tolist())
    edge_template = f"Ed\n {tolerance!r} 1 1 0\n1  %d 0 %s %s\n0\n\n0101000\n+%d 0 -%d 0 *"
    edge_numbers = []
    for k, (curve, first, last) in enumerate(edge_values):
        edge_numbers += [curve, first.hex(), last.hex(), total - k, total - (k + 1) % vertex_count]
    edge_text = "\n".join([edge_template] * count) % tuple(edge_numbers)
    refs = " ".join(f"+{total - vertex_count - k} 0" for k in range(count))
    wire_text = f"Wi\n\n1101{int(bool(closed))}00\n{refs} *"
    return ("\nCASCADE Topology V1, (c) Matra-Datavision\nLocations 0\nCurve2ds 0\n"
            f"Curves {count}\n" + "\n".join(curve_texts) + "\nPolygon3D 0\n"
            "PolygonOnTriangulations 0\nSurfaces 0\nTriangulations 0\n\n"
            f"TShapes {total}\n{vertex_text}\n{edge_text}\n{wire_text}\n\n+1 0\n")


def segments_to_wire(segments, closed=None):
    """Core segment records -> one ``Part.Wire`` (closed when its ends meet)."""
    segments = list(segments)
    if closed is None:
        closed = bool(np.array_equal(segments[0].poles[0], segments[-1].poles[-1]))
    shape = Part.Shape()
    shape.importBrepFromString(segments_to_brep(segments, closed))
    if (shape.ShapeType == "Wire" and len(shape.Edges) == len(segments)
            and tuple(shape.Vertexes[0].Point)[:2] == tuple(segments[0].poles[0][:2])):
        return shape
    return edges_to_wire(segments_to_edges(segments))
