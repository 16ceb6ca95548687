"""Scripting API: ``make_fillet``, ``make_comb``, ``fillet_sketch``, ``make_blend`` and
``curvature_profile``."""

from freecad_euler.app.blend_feature import EulerBlend, build_blend
from freecad_euler.app.curvature_profile import curvature_profile
from freecad_euler.app.comb_feature import DEFAULT_SAMPLES, CurvatureComb, comb_shape, source_edges
from freecad_euler.app.fillet_feature import EulerFillet, build_fillet
from freecad_euler.app.polyline_source import split_base
from freecad_euler.app.sketch_fillet import fillet_sketch

__all__ = ["make_fillet", "make_comb", "fillet_sketch", "make_blend", "curvature_profile"]


def make_fillet(base, *, method="Bezier", size_mode="Setback", size, corners=None,
                degree=0, max_degree=20, comb=True, name="EulerFillet"):
    """Add a parametric G2 fillet of a polyline; returns the ``Part::FeaturePython``.

    ``base`` is a sketch, a Draft Wire, a Part feature with a polyline shape
    or ``(object, ["Vertex3", "Edge5", ...])``.  Bad input raises a
    ``ValueError`` (``EulerFilletError``) before anything is added.
    """
    link = split_base(base)
    options = dict(method=method, size_mode=size_mode, size=size, corners=list(corners or []),
                   degree=degree, max_degree=max_degree)
    build_fillet(link, **options)
    fillet = _add_feature(link[0].Document, name, EulerFillet, Base=link, Method=method,
                          SizeMode=size_mode, Size=float(size), Corners=options["corners"],
                          Degree=int(degree), MaxDegree=int(max_degree))
    if comb:
        make_comb(fillet)
    return fillet


def make_comb(source, *, samples=DEFAULT_SAMPLES, scale=0.0, reverse=False, name="CurvatureComb"):
    """Add a parametric curvature comb of an object's (or some of its) edges."""
    link = split_base(source)
    comb_shape(source_edges(link), samples=samples, scale=scale, reverse=reverse)
    return _add_feature(link[0].Document, name, CurvatureComb, Source=link, Samples=int(samples),
                        Scale=float(scale), Reverse=bool(reverse))


def _add_feature(doc, name, proxy_class, **properties):
    """A new ``Part::FeaturePython`` with its proxy and properties, recomputed."""
    obj = doc.addObject("Part::FeaturePython", name)
    proxy_class(obj)
    for prop, value in properties.items():
        setattr(obj, prop, value)
    obj.recompute()
    _gui_hook(obj)
    return obj


def _gui_hook(obj):
    """With the GUI up, give a new object its view provider (see freecad_euler.gui.hooks)."""
    import FreeCAD

    if FreeCAD.GuiUp:
        from freecad_euler.gui.hooks import on_new_object

        on_new_object(obj)


def make_blend(edge_a, edge_b, *, method="Bezier", reverse_a=False, reverse_b=False,
               max_degree=20, comb=False, name="EulerBlend"):
    """Add a parametric G1 Euler blend from the end of ``edge_a`` to the start of ``edge_b``.

    Each edge is ``(object, "EdgeN")`` or a single-edge object; ``reverse_a`` leaves
    ``edge_a`` from its start, ``reverse_b`` joins ``edge_b`` at its end.  Bad input raises
    a ``ValueError`` (``EulerFilletError``) before anything is added.
    """
    links = [split_base(edge) for edge in (edge_a, edge_b)]
    build_blend(*links, method=method, reverse_a=reverse_a, reverse_b=reverse_b, max_degree=max_degree)
    blend = _add_feature(links[0][0].Document, name, EulerBlend, EdgeA=links[0], EdgeB=links[1], Method=method,
                         ReverseA=bool(reverse_a), ReverseB=bool(reverse_b), MaxDegree=int(max_degree))
    if comb:
        make_comb(blend)
    return blend
