"""Curvature combs of any Part edges, and the parametric ``CurvatureComb`` feature."""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import Any, Iterable, Optional, Sequence

import numpy as np

import FreeCAD
import Part

from freecad_euler.app.edge_geometry import is_line, sample_edge
from freecad_euler.app.feature_proxy import QT_TRANSLATE_NOOP, PlainDataProxy, linked
from freecad_euler.app.polyline_source import Base, object_label, shape_of, split_base, sub_element
from freecad_euler.core.checks import MAX_COORDINATE, integer_in
from freecad_euler.core.errors import InputError

DEFAULT_SAMPLES = 64
MIN_SAMPLES = 2
MAX_SAMPLES = 10_000        # teeth per curved edge; keeps a comb quick to draw and recompute
MAX_TOOTH = MAX_COORDINATE  # longest tooth (the core's largest coordinate)
AUTO_SCALE_FRACTION = 0.2   # automatic scale: longest tooth = 20 % of the source's size
MIN_TOOTH = 2e-7            # shorter teeth cannot be edges (OpenCASCADE's confusion is 1e-7)


def _vectors(points: np.ndarray) -> list[FreeCAD.Vector]:
    """(k, 3) array -> list of ``FreeCAD.Vector``."""
    return list(map(FreeCAD.Vector, *np.asarray(points, dtype=float).T.tolist()))


def _polyline_edge(points: np.ndarray) -> Part.Edge:
    """A (k, 3) array, k >= 2 -> one edge: the degree-1 B-spline through the points
    (uniform knots)."""
    curve = Part.BSplineCurve()
    curve.buildFromPoles(_vectors(points), False, 1)
    return curve.toShape()


def _polyline_points(edge: Part.Edge) -> np.ndarray:
    """The corner points of a polyline edge: the poles of a degree-1 B-spline, else its ends."""
    curve = edge.Curve
    if isinstance(curve, Part.BSplineCurve) and curve.Degree == 1:
        points = curve.getPoles()
    else:
        points = [v.Point for v in edge.Vertexes]
    return np.array([tuple(p) for p in points], dtype=float)


def teeth_polyline(roots: np.ndarray, tips: np.ndarray) -> np.ndarray:
    """The teeth of one edge as one polyline: r0 t0 t1 r1 r2 t2 t3 r3 ...

    Each tooth, then a step along the tips or along the curve to the next tooth, so that
    the polyline draws the teeth, chords of the envelope and chords of the curve, and
    nothing else.

    Parameters
    ----------
    roots, tips : ndarray, shape (k, 3)
        The teeth's points on the curve and their tips.

    Returns
    -------
    ndarray, shape (2k, 3)
        The polyline's points (``polyline_teeth`` reads them back).
    """
    pairs = np.stack([roots, tips], axis=1)
    pairs[1::2] = pairs[1::2, ::-1]
    return pairs.reshape(-1, 3)


def polyline_teeth(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Inverse of ``teeth_polyline``: the (2k, 3) points -> (roots, tips), each (k, 3)."""
    pairs = np.array(points, dtype=float).reshape(-1, 2, 3)
    pairs[1::2] = pairs[1::2, ::-1]
    return pairs[:, 0], pairs[:, 1]


@dataclass(frozen=True)
class CombDrawing:
    """A comb as arrays in global coordinates: per curved edge, its teeth (roots and tips,
    teeth shorter than MIN_TOOTH left out) and its envelope (the tips, repeats dropped)."""

    roots: list[np.ndarray]         # per curved edge, (k, 3)
    tips: list[np.ndarray]          # per curved edge, (k, 3)
    envelopes: list[np.ndarray]     # per curved edge, (m, 3)

    def shape(self) -> Part.Compound:
        """One ``Part.Compound``: per curved edge with teeth, the teeth as one edge (the
        degree-1 B-spline of ``teeth_polyline``; one OpenCASCADE edge per tooth would cost
        a millisecond per hundred teeth) and the envelope as a wire of one degree-1
        B-spline through the tips."""
        shapes = []
        for roots, tips, envelope in zip(self.roots, self.tips, self.envelopes):
            if len(roots):
                shapes.append(_polyline_edge(teeth_polyline(roots, tips)))
            if len(envelope) > 1:
                shapes.append(Part.Wire([_polyline_edge(envelope)]))
        return Part.Compound(shapes)

    @classmethod
    def from_shape(cls, shape: Part.Shape) -> CombDrawing:
        """The drawing read back from a comb's ``shape()`` (a comb restored from a file);
        an edge of one segment is one tooth (as in the shapes of earlier versions, one
        edge per tooth)."""
        roots, tips, envelopes = [], [], []
        for child in shape.childShapes() if not shape.isNull() else []:
            if child.ShapeType == "Wire":
                runs = [_polyline_points(e) for e in child.OrderedEdges]
                envelopes.append(np.vstack([runs[0]] + [run[1:] for run in runs[1:]]))
            elif child.ShapeType == "Edge":
                root, tip = polyline_teeth(_polyline_points(child))
                roots.append(root)
                tips.append(tip)
        return cls(roots, tips, envelopes)

    def runs(self) -> tuple[list[np.ndarray], list[np.ndarray]]:
        """(teeth, envelopes) as point runs to draw: per curved edge its teeth as a (k, 2, 3)
        array (k runs of two points), and each envelope of more than one point."""
        teeth = [np.stack([roots, tips], axis=1) for roots, tips in zip(self.roots, self.tips)]
        return teeth, [e for e in self.envelopes if len(e) > 1]

    @property
    def tooth_count(self) -> int:
        """The number of teeth of all edges."""
        return sum(len(roots) for roots in self.roots)


def check_comb_options(samples: int, scale: float) -> tuple[int, float]:
    """The comb options, checked.

    Parameters
    ----------
    samples : int
        Teeth per curved edge, MIN_SAMPLES to MAX_SAMPLES.
    scale : float
        Tooth length per unit curvature, finite (0 or less: automatic).

    Returns
    -------
    (int, float)

    Raises
    ------
    InputError
        Naming the argument that is not as above.
    """
    samples = integer_in(samples, "samples", MIN_SAMPLES, MAX_SAMPLES)
    if not isinstance(scale, numbers.Real) or isinstance(scale, bool) or not math.isfinite(scale):
        raise InputError(f"scale must be a finite number (0 = automatic), got {scale!r}", argument="scale")
    return samples, float(scale)


def comb_drawing(edges: Sequence[Part.Edge], *, samples: int = DEFAULT_SAMPLES, scale: float = 0.0,
                 reverse: bool = False) -> CombDrawing:
    """The comb of the curved edges as a ``CombDrawing``.

    Each curved edge is sampled at ``samples`` evenly spaced parameters (in
    numpy, ``edge_geometry``); a tooth goes from the curve point P away from
    the centre of curvature (towards it with ``reverse``): P - scale kappa N,
    kappa N the curvature vector.  The envelope of each edge is the polyline
    through its tooth tips.  Straight edges get no teeth.  ``scale <= 0``
    picks one from the geometry; a scale whose longest tooth passes MAX_TOOTH is
    refused (``EulerFilletError``), as are bad samples or scales.

    Parameters
    ----------
    edges : sequence of Part.Edge
        The edges in global coordinates (straight ones get no teeth).
    samples : int
        Teeth per curved edge (``check_comb_options``).
    scale : float
        Tooth length per unit curvature; 0 or less: the longest tooth is
        AUTO_SCALE_FRACTION of the edges' bounding-box diagonal.
    reverse : bool
        Teeth towards the centre of curvature.

    Returns
    -------
    CombDrawing

    Raises
    ------
    InputError
        For bad samples or scales, or teeth longer than MAX_TOOTH.
    """
    samples, scale = check_comb_options(samples, scale)
    curved = [edge for edge in edges if not is_line(edge)]
    sampled = [sample_edge(edge, samples) for edge in curved]
    kmax = max((float(s.curvature.max()) for s in sampled), default=0.0)
    if kmax * scale > MAX_TOOTH:
        raise InputError(f"scale {scale:g} makes teeth {kmax * scale:.3g} long; "
                               f"the longest tooth must stay below {MAX_TOOTH:g}")
    if scale <= 0:
        size = Part.Compound(list(edges)).BoundBox.DiagonalLength if edges else 0.0
        scale = AUTO_SCALE_FRACTION * size / kmax if kmax > 0 else 0.0
    direction = scale if reverse else -scale
    roots, tips, envelopes = [], [], []
    for row in sampled:
        ends = row.points + row.curvature_vectors * direction
        keep = np.linalg.norm(ends - row.points, axis=1) > MIN_TOOTH
        steps = np.linalg.norm(np.diff(ends, axis=0), axis=1) > MIN_TOOTH
        roots.append(row.points[keep])
        tips.append(ends[keep])
        envelopes.append(ends[np.concatenate([[True], steps])] if keep.any() else ends[:0])
    return CombDrawing(roots, tips, envelopes)


def comb_shape(edges: Sequence[Part.Edge], **options: Any) -> Part.Compound:
    """Teeth and envelopes of the curved edges (``comb_drawing`` options), as one
    ``Part.Compound``."""
    return comb_drawing(edges, **options).shape()


def source_edges(source: Base) -> list[Part.Edge]:
    """The edges of a comb's source, as copies.

    Copies, so that building the comb never marks the source's own edges as used (FreeCAD
    1.x saves that flag with the source's shape).

    Parameters
    ----------
    source : object or (object, list of str)
        ``obj`` (all its edges) or ``(obj, ["Edge2", ...])``.

    Returns
    -------
    list of Part.Edge
        In the order of the shape's edges, or of the names.

    Raises
    ------
    InputError
        For an object without a shape, or a name that is no edge of it.
    """
    obj, subs = split_base(source)
    shape = shape_of(obj, object_label(obj), "a shape with edges").copy()
    if not subs:
        return list(shape.Edges)
    return [sub_element(shape, name, object_label(obj), kinds=("Edge",)) for name in subs]


PROPERTIES = {"samples": "Samples", "scale": "Scale", "reverse": "Reverse"}   # comb_shape keyword -> property


def comb_options(obj: FreeCAD.DocumentObject) -> dict[str, Any]:
    """The ``comb_drawing`` keywords of a CurvatureComb, from its properties."""
    return {key: getattr(obj, prop) for key, prop in PROPERTIES.items()}


def _edge_points(edge: Part.Edge) -> list[FreeCAD.Vector]:
    """Start, middle (by parameter) and end of an edge."""
    first, last = edge.FirstParameter, edge.LastParameter
    return [edge.valueAt(u) for u in (first, 0.5 * (first + last), last)]


def _same_edge(a: Part.Edge, b: Part.Edge, tolerance: float) -> bool:
    """Whether two edges have the same ends and middle (either way round), within ``tolerance``."""
    p, q = _edge_points(a), _edge_points(b)
    return any(all((x - y).Length <= tolerance for x, y in zip(p, run)) for run in (q, q[::-1]))


def _geometry_edge(sketch: FreeCAD.DocumentObject, index: int) -> Part.Edge:
    """The edge of the sketch's geometry ``index``, placed like the sketch's Shape."""
    edge = sketch.Geometry[index].toShape()
    edge.Placement = sketch.Placement
    return edge


def sketch_comb_geometry(comb: FreeCAD.DocumentObject) -> list[int]:
    """The geometry indices of the sketch a comb shows: all its normal (not construction)
    geometry for a comb of the whole sketch, else the geometry of each named edge of the
    sketch's Shape (matched by its ends and middle point; edges matching none are left out)."""
    sketch, subs = split_base(linked(comb, "Source"))
    normal = [i for i in range(len(sketch.Geometry)) if not sketch.getConstruction(i)]
    if not subs:
        return normal
    tolerance = 1e-7 * max(sketch.Shape.BoundBox.DiagonalLength, 1.0)
    indices = []
    for edge in source_edges((sketch, subs)):
        found = [i for i in normal if _same_edge(edge, _geometry_edge(sketch, i), tolerance)]
        indices += found[:1]
    return indices


def sketch_edges(sketch: FreeCAD.DocumentObject, indices: Iterable[int]) -> list[Part.Edge]:
    """Edges of the sketch's geometry ``indices`` as it stands now, placed like its Shape.
    ``Geometry`` holds each solve of the Sketcher at once; the Shape only after the sketch's
    next recompute."""
    return [_geometry_edge(sketch, i) for i in indices if i < len(sketch.Geometry)]


class CurvatureComb(PlainDataProxy):
    """Proxy of a curvature comb of another object's edges."""

    Type = "CurvatureComb"
    GROUP = "Comb"
    INPUTS = (
        ("App::PropertyLinkSubGlobal", "Source", QT_TRANSLATE_NOOP("App::Property", "Object or edges whose curvature is shown"), None),
        ("App::PropertyIntegerConstraint", "Samples", QT_TRANSLATE_NOOP("App::Property", "Teeth per curved edge"),
         (DEFAULT_SAMPLES, MIN_SAMPLES, MAX_SAMPLES, 1)),
        ("App::PropertyFloat", "Scale", QT_TRANSLATE_NOOP("App::Property", "Tooth length per unit curvature (0 = automatic)"), 0.0),
        ("App::PropertyBool", "Reverse", QT_TRANSLATE_NOOP("App::Property", "Draw the teeth towards the centre of curvature"), False),
    )

    def build(self, obj: FreeCAD.DocumentObject) -> CombDrawing:
        """The comb of the Source's edges with the comb's options."""
        return comb_drawing(source_edges(linked(obj, "Source")), **comb_options(obj))

    def store(self, obj: FreeCAD.DocumentObject, built: CombDrawing) -> None:
        """The drawing as the comb's Shape, and kept (``last_drawing``)."""
        obj.Shape = built.shape()
        self.drawing = (built, obj.Shape.hashCode())

    def last_drawing(self, obj: FreeCAD.DocumentObject) -> Optional[CombDrawing]:
        """The ``CombDrawing`` of the comb's current Shape if this session built it, else None
        (a comb read from a file has only its Shape)."""
        drawing, shape_hash = getattr(self, "drawing", (None, None))
        return drawing if drawing is not None and obj.Shape.hashCode() == shape_hash else None
