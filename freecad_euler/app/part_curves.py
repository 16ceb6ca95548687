"""Segment records of the core -> FreeCAD Part edges and wires.

A fillet half of the Bezier method becomes a single-span clamped
``Part.BSplineCurve`` of degree n (its Bernstein poles are the B-spline
poles); a fillet of the B-spline method becomes one cubic
``Part.BSplineCurve`` with the core's clamped knot vector; straight pieces
become ``Part.LineSegment`` edges.  The conversion is exact.
"""

import numpy as np

import FreeCAD
import Part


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


def segment_curve(segment):
    """One core segment record -> ``Part.LineSegment`` or ``Part.BSplineCurve``."""
    poles = to_vectors(segment.poles)
    if segment.kind == "line":
        return Part.LineSegment(poles[0], poles[-1])
    curve = Part.BSplineCurve()
    degree = int(segment.degree)
    if segment.kind == "bezier":
        knots, mults = [0.0, 1.0], [degree + 1, degree + 1]
    elif segment.kind == "bspline":
        knots, mults = knots_and_mults(segment.knots)
    else:
        raise ValueError(f"unknown segment kind {segment.kind!r}")
    curve.buildFromPolesMultsKnots(poles, mults, knots, False, degree)
    return curve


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


def segments_to_wire(segments):
    """Core segment records -> one ``Part.Wire``."""
    return edges_to_wire(segments_to_edges(segments))
