"""Curvature combs of any Part edges, and the parametric ``CurvatureComb`` feature."""

from dataclasses import dataclass

import numpy as np

import FreeCAD
import Part

from freecad_euler.app.edge_geometry import sample_edge
from freecad_euler.app.feature_proxy import PlainDataProxy, linked, reported_errors
from freecad_euler.app.polyline_source import is_line, split_base
from freecad_euler.core.errors import EulerFilletError

DEFAULT_SAMPLES = 64
AUTO_SCALE_FRACTION = 0.2   # automatic scale: longest tooth = 20 % of the source's size
MIN_TOOTH = 2e-7            # shorter teeth cannot be edges (OpenCASCADE's confusion is 1e-7)


def _vectors(points):
    """(k, 3) array -> list of ``FreeCAD.Vector``."""
    return list(map(FreeCAD.Vector, *np.asarray(points, dtype=float).T.tolist()))


@dataclass(frozen=True)
class CombDrawing:
    """A comb as arrays in global coordinates: per curved edge, its teeth (roots and tips,
    teeth shorter than MIN_TOOTH left out) and its envelope (the tips, repeats dropped)."""

    roots: list
    tips: list
    envelopes: list

    def shape(self):
        """Teeth as line edges, each envelope as a wire of one degree-1 B-spline through the
        tips, in one ``Part.Compound``."""
        shapes = []
        for roots, tips, envelope in zip(self.roots, self.tips, self.envelopes):
            shapes += list(map(Part.makeLine, map(tuple, roots.tolist()), map(tuple, tips.tolist())))
            if len(envelope) > 1:
                curve = Part.BSplineCurve()
                count = len(envelope)
                curve.buildFromPolesMultsKnots(_vectors(envelope), [2] + [1] * (count - 2) + [2],
                                               list(range(count)), False, 1)
                shapes.append(Part.Wire([curve.toShape()]))
        return Part.Compound(shapes)


def comb_drawing(edges, *, samples=DEFAULT_SAMPLES, scale=0.0, reverse=False):
    """The comb of the curved edges as a ``CombDrawing``.

    Each curved edge is sampled at ``samples`` evenly spaced parameters (in
    numpy, ``edge_geometry``); a tooth goes from the curve point P away from
    the centre of curvature (towards it with ``reverse``): P - scale kappa N,
    kappa N the curvature vector.  The envelope of each edge is the polyline
    through its tooth tips.  Straight edges get no teeth.  ``scale <= 0``
    picks one from the geometry.
    """
    curved = [edge for edge in edges if not is_line(edge)]
    sampled = [sample_edge(edge, samples) for edge in curved]
    if scale <= 0:
        kmax = max((float(s.curvature.max()) for s in sampled), default=0.0)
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


def comb_shape(edges, **options):
    """Teeth and envelopes of the curved edges (``comb_drawing`` options), as one
    ``Part.Compound``."""
    return comb_drawing(edges, **options).shape()


def source_edges(source):
    """``obj`` or ``(obj, ["Edge2", ...])`` -> the Part edges (all edges if none named)."""
    obj, subs = split_base(source)
    shape = obj.Shape
    if not subs:
        return list(shape.Edges)
    edges = []
    for name in subs:
        if not name.startswith("Edge"):
            raise EulerFilletError(f"{obj.Label}: {name} is not an edge; a comb needs edges")
        edges.append(shape.getElement(name))
    return edges


class CurvatureComb(PlainDataProxy):
    """Proxy of a curvature comb of another object's edges."""

    Type = "CurvatureComb"
    GROUP = "Comb"
    INPUTS = (
        ("App::PropertyLinkSub", "Source", "Object or edges whose curvature is shown", None),
        ("App::PropertyInteger", "Samples", "Teeth per curved edge", DEFAULT_SAMPLES),
        ("App::PropertyFloat", "Scale", "Tooth length per unit curvature (0 = automatic)", 0.0),
        ("App::PropertyBool", "Reverse", "Draw the teeth towards the centre of curvature", False),
    )

    def execute(self, obj):
        with reported_errors(obj):
            drawing = comb_drawing(source_edges(linked(obj, "Source")), samples=obj.Samples,
                                   scale=obj.Scale, reverse=obj.Reverse)
            obj.Shape = drawing.shape()
        self.drawing = (drawing, obj.Shape.hashCode())

    def last_drawing(self, obj):
        """The ``CombDrawing`` of the comb's current Shape if this session built it, else None
        (a comb read from a file has only its Shape)."""
        drawing, shape_hash = getattr(self, "drawing", (None, None))
        return drawing if drawing is not None and obj.Shape.hashCode() == shape_hash else None
