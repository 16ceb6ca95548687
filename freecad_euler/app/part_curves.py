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

from __future__ import annotations

from typing import Iterable, Optional, Sequence, Union

import numpy as np
from numpy.typing import ArrayLike

import FreeCAD
import Part

from freecad_euler.core.curves.segments import Segment, SegmentKind

#: What ``_curve_key`` groups curves by: (LINE,) or (BSPLINE, degree, pole count, knots, multiplicities).
CurveKey = tuple


def to_vectors(points: ArrayLike) -> list[FreeCAD.Vector]:
    """(k, 2) or (k, 3) array -> list of ``FreeCAD.Vector`` (z = 0 for 2D)."""
    pts = np.asarray(points, dtype=float)
    if pts.shape[1] == 2:
        return [FreeCAD.Vector(x, y, 0.0) for x, y in pts.tolist()]
    return [FreeCAD.Vector(x, y, z) for x, y, z in pts.tolist()]


def knots_and_mults(full_knots: ArrayLike) -> tuple[list[float], list[int]]:
    """Full knot vector (each knot repeated by its multiplicity) -> (distinct knots,
    multiplicities), as ``Part.BSplineCurve.buildFromPolesMultsKnots`` takes them."""
    values, mults = [], []
    for knot in np.asarray(full_knots, dtype=float).tolist():
        if values and knot == values[-1]:
            mults[-1] += 1
        else:
            values.append(knot)
            mults.append(1)
    return values, mults


def curve_data(segment: Segment) -> tuple[int, list[float], list[int]]:
    """(degree, distinct knots, multiplicities) of a curved segment: a Bezier segment as the
    single span [0, 1] with end knots of multiplicity n + 1, a B-spline by its own knots;
    ``TypeError`` for any other kind."""
    degree = int(segment.degree)
    if segment.kind == SegmentKind.BEZIER:
        return degree, [0.0, 1.0], [degree + 1, degree + 1]
    if segment.kind == SegmentKind.BSPLINE:
        return (degree, *knots_and_mults(segment.knots))
    raise TypeError(f"unknown segment kind {segment.kind!r}")


def segment_curve(segment: Segment) -> Union[Part.LineSegment, Part.BSplineCurve]:
    """One core segment record -> ``Part.LineSegment`` or ``Part.BSplineCurve``."""
    poles = to_vectors(segment.poles)
    if segment.kind == SegmentKind.LINE:
        return Part.LineSegment(poles[0], poles[-1])
    curve = Part.BSplineCurve()
    degree, knots, mults = curve_data(segment)
    curve.buildFromPolesMultsKnots(poles, mults, knots, False, degree)
    return curve


def joined_curve(segments: Sequence[Segment]) -> Part.BSplineCurve:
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


def segments_to_edges(segments: Iterable[Segment]) -> list[Part.Edge]:
    """Core segment records -> list of ``Part.Edge`` in the same order."""
    return [segment_curve(segment).toShape() for segment in segments]


def edges_to_wire(edges: Iterable[Part.Edge], group: int = 16) -> Part.Wire:
    """Ordered, end-to-end edges -> one ``Part.Wire``, in the same order.

    ``Part.Wire(edges)`` costs quadratic time in the edge count; joining
    small wires of ``group`` edges, then wires of those, is several times
    faster for long paths and keeps the order (so the vertex order is
    reproducible).

    Parameters
    ----------
    edges : iterable of Part.Edge
        Each edge starting where the previous one ends.
    group : int
        How many edges (then wires) are joined at a time.

    Returns
    -------
    Part.Wire
    """
    shapes = list(edges)
    while len(shapes) > group:
        shapes = [Part.Wire(shapes[i:i + group]) for i in range(0, len(shapes), group)]
    return Part.Wire(shapes)


def _point_template(dim: int, count: int) -> str:
    """%-template of ``count`` points: "x y z" each, z = 0 for 2D points."""
    return " ".join(["%s %s 0" if dim == 2 else "%s %s %s"] * count)


def _hex(values: Iterable[float]) -> tuple[str, ...]:
    """Floats -> exact hexadecimal text (read back bit for bit by OpenCASCADE)."""
    return tuple(map(float.hex, values))


def _curve_key(segment: Segment) -> CurveKey:
    """The record shape a segment's BRep curve text depends on (see ``CurveKey``)."""
    if segment.kind == SegmentKind.LINE:
        return (SegmentKind.LINE,)
    degree, knots, mults = curve_data(segment)
    return (SegmentKind.BSPLINE, degree, len(segment.poles), tuple(knots), tuple(mults))


def _curve_group(key: CurveKey, members: Sequence[Segment], dim: int) -> tuple[str, list[tuple[float, float]]]:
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


def segments_to_brep(segments: Sequence[Segment], closed: bool, tolerance: float = 1e-7) -> str:
    """Core segment records -> BRep text of one wire whose edges share their vertices.

    Curves are grouped by record shape and each group is formatted at once.
    Shapes are written sub-shapes first (vertices, edges, then the wire) and
    referenced by their number counted from the end, as ``BRepTools`` does.

    Parameters
    ----------
    segments : sequence of Segment
        The path's segments end to end, all of one dimension (2D points get z = 0).
    closed : bool
        Whether the last segment ends at the first one's start (the wire then reuses
        the first vertex).
    tolerance : float
        The vertices' and edges' tolerance written into the text.

    Returns
    -------
    str
        The text for ``Part.Shape.importBrepFromString``.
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


def segments_to_wire(segments: Iterable[Segment], closed: Optional[bool] = None) -> Part.Shape:
    """Core segment records -> one wire, through ``segments_to_brep``.

    Parameters
    ----------
    segments : iterable of Segment
        The path's segments end to end.
    closed : bool, optional
        Whether the wire is closed; None: when the last segment ends exactly at the first
        one's start.

    Returns
    -------
    Part.Shape
        A shape of ``ShapeType`` "Wire" (read from the BRep text, or, if that reading does
        not give the wire of the segments, ``edges_to_wire`` of their edges).
    """
    segments = list(segments)
    if closed is None:
        closed = bool(np.array_equal(segments[0].poles[0], segments[-1].poles[-1]))
    shape = Part.Shape()
    shape.importBrepFromString(segments_to_brep(segments, closed))
    # countElement / getElement: no list of every sub-shape (FreeCAD 1.x builds those slowly)
    if (shape.ShapeType == "Wire" and shape.countElement("Edge") == len(segments)
            and tuple(shape.getElement("Vertex1").Point)[:2] == tuple(segments[0].poles[0][:2])):
        return shape
    return edges_to_wire(segments_to_edges(segments))
