"""Curvature combs of any Part edges, and the parametric ``CurvatureComb`` feature."""

import math
import numbers

import FreeCAD
import Part

from freecad_euler.app.feature_proxy import PlainDataProxy, linked
from freecad_euler.app.fillet_options import whole_number
from freecad_euler.app.polyline_source import is_line, object_label, shape_of, split_base, sub_element
from freecad_euler.core.checks import MAX_COORDINATE
from freecad_euler.core.errors import EulerFilletError

DEFAULT_SAMPLES = 64
MIN_SAMPLES = 2
MAX_SAMPLES = 10_000        # teeth per curved edge; keeps a comb quick to draw and recompute
MAX_TOOTH = MAX_COORDINATE  # longest tooth (the core's largest coordinate)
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


def check_comb_options(samples, scale):
    """(samples, scale) as (int in MIN_SAMPLES..MAX_SAMPLES, finite float); else ``EulerFilletError``."""
    samples = whole_number(samples, "samples", MIN_SAMPLES, MAX_SAMPLES)
    if not isinstance(scale, numbers.Real) or isinstance(scale, bool) or not math.isfinite(scale):
        raise EulerFilletError(f"scale must be a finite number (0 = automatic), got {scale!r}")
    return samples, float(scale)


def comb_shape(edges, *, samples=DEFAULT_SAMPLES, scale=0.0, reverse=False):
    """Teeth and envelopes of the curved edges, as one ``Part.Compound``.

    A tooth goes from the curve point away from the centre of curvature
    (towards it with ``reverse``), with length curvature * scale; the
    envelope of each edge is the polyline through its tooth tips.  Straight
    edges get no teeth.  ``scale <= 0`` picks one from the geometry.
    """
    samples, scale = check_comb_options(samples, scale)
    curved = [edge for edge in edges if not is_line(edge)]
    sampled = [sample_edge(edge, samples) for edge in curved]
    kmax = max((k.Length for row in sampled for _, k in row), default=0.0)
    if kmax * scale > MAX_TOOTH:
        raise EulerFilletError(f"scale {scale:g} makes teeth {kmax * scale:.3g} long; "
                               f"the longest tooth must stay below {MAX_TOOTH:g}")
    if scale <= 0:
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
    """``obj`` or ``(obj, ["Edge2", ...])`` -> copies of the Part edges (all edges if none named);
    copies, so that building the comb never marks the source's own edges as used (FreeCAD 1.x
    saves that flag with the source's shape)."""
    obj, subs = split_base(source)
    shape = shape_of(obj, object_label(obj), "a shape with edges").copy()
    if not subs:
        return list(shape.Edges)
    return [sub_element(shape, name, object_label(obj), kinds=("Edge",)) for name in subs]


PROPERTIES = {"samples": "Samples", "scale": "Scale", "reverse": "Reverse"}   # comb_shape keyword -> property


class CurvatureComb(PlainDataProxy):
    """Proxy of a curvature comb of another object's edges."""

    Type = "CurvatureComb"
    GROUP = "Comb"
    INPUTS = (
        ("App::PropertyLinkSubGlobal", "Source", "Object or edges whose curvature is shown", None),
        ("App::PropertyIntegerConstraint", "Samples", "Teeth per curved edge",
         (DEFAULT_SAMPLES, MIN_SAMPLES, MAX_SAMPLES, 1)),
        ("App::PropertyFloat", "Scale", "Tooth length per unit curvature (0 = automatic)", 0.0),
        ("App::PropertyBool", "Reverse", "Draw the teeth towards the centre of curvature", False),
    )

    def build(self, obj):
        return comb_shape(source_edges(linked(obj, "Source")),
                          **{key: getattr(obj, prop) for key, prop in PROPERTIES.items()})

    def store(self, obj, built):
        obj.Shape = built
