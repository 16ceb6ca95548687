"""Curvature combs of any Part edges, and the parametric ``CurvatureComb`` feature."""

import FreeCAD
import Part

from freecad_euler.app.feature_proxy import PlainDataProxy, linked
from freecad_euler.app.polyline_source import is_line, split_base
from freecad_euler.core.errors import EulerFilletError

DEFAULT_SAMPLES = 64
AUTO_SCALE_FRACTION = 0.2   # automatic scale: longest tooth = 20 % of the source's size
MIN_TOOTH = 1e-9


def curvature_vector(edge, u):
    """Curvature vector at parameter u: towards the centre, length = curvature."""
    d1 = edge.derivative1At(u)
    d2 = edge.derivative2At(u)
    speed2 = d1.dot(d1)
    if speed2 == 0.0:
        return FreeCAD.Vector()
    return d1.cross(d2).cross(d1) * (1.0 / (speed2 * speed2))


def sample_edge(edge, samples):
    """[(point, curvature vector)] at ``samples`` evenly spaced parameters."""
    first, last = edge.FirstParameter, edge.LastParameter
    count = max(int(samples), 2)
    params = [first + (last - first) * i / (count - 1) for i in range(count)]
    return [(edge.valueAt(u), curvature_vector(edge, u)) for u in params]


def comb_shape(edges, *, samples=DEFAULT_SAMPLES, scale=0.0, reverse=False):
    """Teeth and envelopes of the curved edges, as one ``Part.Compound``.

    A tooth goes from the curve point away from the centre of curvature
    (towards it with ``reverse``), with length curvature * scale; the
    envelope of each edge is the polyline through its tooth tips.  Straight
    edges get no teeth.  ``scale <= 0`` picks one from the geometry.
    """
    curved = [edge for edge in edges if not is_line(edge)]
    sampled = [sample_edge(edge, samples) for edge in curved]
    if scale <= 0:
        kmax = max((k.Length for row in sampled for _, k in row), default=0.0)
        size = Part.Compound(list(edges)).BoundBox.DiagonalLength if edges else 0.0
        scale = AUTO_SCALE_FRACTION * size / kmax if kmax > 0 else 0.0
    direction = scale if reverse else -scale
    shapes = []
    for row in sampled:
        tips = []
        for point, kvec in row:
            tip = point + kvec * direction
            if (tip - point).Length > MIN_TOOTH:
                shapes.append(Part.LineSegment(point, tip).toShape())
            if not tips or (tip - tips[-1]).Length > MIN_TOOTH:
                tips.append(tip)
        if len(tips) > 1 and len(shapes) > 0:
            shapes.append(Part.makePolygon(tips))
    return Part.Compound(shapes)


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


PROPERTIES = {"samples": "Samples", "scale": "Scale", "reverse": "Reverse"}   # comb_shape keyword -> property


class CurvatureComb(PlainDataProxy):
    """Proxy of a curvature comb of another object's edges."""

    Type = "CurvatureComb"
    GROUP = "Comb"
    INPUTS = (
        ("App::PropertyLinkSubGlobal", "Source", "Object or edges whose curvature is shown", None),
        ("App::PropertyInteger", "Samples", "Teeth per curved edge", DEFAULT_SAMPLES),
        ("App::PropertyFloat", "Scale", "Tooth length per unit curvature (0 = automatic)", 0.0),
        ("App::PropertyBool", "Reverse", "Draw the teeth towards the centre of curvature", False),
    )

    def build(self, obj):
        return comb_shape(source_edges(linked(obj, "Source")),
                          **{key: getattr(obj, prop) for key, prop in PROPERTIES.items()})

    def store(self, obj, built):
        obj.Shape = built
