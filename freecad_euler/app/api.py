"""Scripting API: ``make_fillet``, ``make_comb``, ``fillet_sketch`` (and ``make_blend``).

Each call checks all its arguments and builds its result before it adds anything; if adding
or recomputing fails anyway, what it added is removed again: a failed call leaves the
document as it was and raises ``EulerFilletError`` (a ``ValueError``) for bad input.
"""

from contextlib import contextmanager

from freecad_euler.app.blend_feature import EulerBlend, build_blend
from freecad_euler.app.comb_feature import (DEFAULT_SAMPLES, CurvatureComb, check_comb_options, comb_shape,
                                            source_edges)
from freecad_euler.app.fillet_feature import EulerFillet, build_fillet
from freecad_euler.app.fillet_options import (DEFAULT_MAX_POLYGON_SIZE, check_options, check_polygon_sizes,
                                              method_of)
from freecad_euler.app.polyline_source import split_base
from freecad_euler.app.sketch_fillet import fillet_sketch
from freecad_euler.core.errors import EulerFilletError

__all__ = ["make_fillet", "make_comb", "fillet_sketch", "make_blend"]


def make_fillet(base, *, method="Bezier", size_mode="Setback", size, corners=None,
                polygon_size=0, max_polygon_size=DEFAULT_MAX_POLYGON_SIZE, comb=True, name="EulerFillet"):
    """Add a parametric G2 fillet of a polyline; returns the ``Part::FeaturePython``.

    ``base`` is a sketch, a Draft Wire, a Part feature with a polyline shape
    or ``(object, ["Vertex3", "Edge5", ...])``; ``polygon_size`` 0 (or None) picks the
    Euler polygon size n per corner, up to ``max_polygon_size``.
    """
    link = split_base(base)
    options = check_options(method, size_mode, size, corners, polygon_size, max_polygon_size)
    build_fillet(link, **options)
    with _adding(link[0].Document, name) as add:
        fillet = add(name, EulerFillet, Base=link, Method=options["method"], SizeMode=options["size_mode"],
                     Size=options["size"], Corners=options["corners"], PolygonSize=options["polygon_size"],
                     MaxPolygonSize=options["max_polygon_size"])
        if comb:
            add("CurvatureComb", CurvatureComb, **_comb_properties((fillet, [])))
    return fillet


def make_comb(source, *, samples=DEFAULT_SAMPLES, scale=0.0, reverse=False, name="CurvatureComb"):
    """Add a parametric curvature comb of an object's (or some of its) edges."""
    link = split_base(source)
    properties = _comb_properties(link, samples, scale, reverse)
    with _adding(link[0].Document, name) as add:
        return add(name, CurvatureComb, **properties)


def make_blend(edge_a, edge_b, *, method="Bezier", reverse_a=False, reverse_b=False,
               max_polygon_size=DEFAULT_MAX_POLYGON_SIZE, comb=False, name="EulerBlend"):
    """Add a parametric G1 Euler blend from the end of ``edge_a`` to the start of ``edge_b``.

    Each edge is ``(object, "EdgeN")`` or a single-edge object; ``reverse_a`` leaves
    ``edge_a`` from its start, ``reverse_b`` joins ``edge_b`` at its end.
    """
    links = [split_base(edge) for edge in (edge_a, edge_b)]
    method = method_of(method).value
    _, limit = check_polygon_sizes(max_polygon_size=max_polygon_size)
    build_blend(*links, method=method, reverse_a=reverse_a, reverse_b=reverse_b, max_polygon_size=limit)
    with _adding(links[0][0].Document, name) as add:
        blend = add(name, EulerBlend, EdgeA=links[0], EdgeB=links[1], Method=method,
                    ReverseA=bool(reverse_a), ReverseB=bool(reverse_b), MaxPolygonSize=limit)
        if comb:
            add("CurvatureComb", CurvatureComb, **_comb_properties((blend, [])))
    return blend


def _comb_properties(link, samples=DEFAULT_SAMPLES, scale=0.0, reverse=False):
    """A comb's properties, checked and its shape built once (``EulerFilletError`` for bad input)."""
    samples, scale = check_comb_options(samples, scale)
    comb_shape(source_edges(link), samples=samples, scale=scale, reverse=reverse)
    return dict(Source=link, Samples=samples, Scale=scale, Reverse=bool(reverse))


@contextmanager
def _adding(doc, name):
    """``add(name, proxy_class, **properties)`` for the block: each new ``Part::FeaturePython``
    recomputed, an invalid one raised as ``EulerFilletError``.  On any failure every object the
    block added is removed; on success each gets its view provider (with the GUI up)."""
    if not isinstance(name, str) or not name:
        raise EulerFilletError(f"name must be a non-empty string, got {name!r}")
    before = {obj.Name for obj in doc.Objects}

    def add(name, proxy_class, **properties):
        obj = doc.addObject("Part::FeaturePython", name)
        proxy_class(obj)
        for prop, value in properties.items():
            setattr(obj, prop, value)
        obj.recompute()
        if "Invalid" in obj.State:
            raise EulerFilletError(f"{obj.Label}: {obj.getStatusString()}")
        return obj

    try:
        yield add
    except Exception:
        for obj in reversed([o for o in doc.Objects if o.Name not in before]):
            doc.removeObject(obj.Name)
        raise
    for obj in [o for o in doc.Objects if o.Name not in before]:
        _gui_hook(obj)


def _gui_hook(obj):
    """With the GUI up, give a new object its view provider (see freecad_euler.gui.hooks)."""
    import FreeCAD

    if FreeCAD.GuiUp:
        from freecad_euler.gui.hooks import on_new_object

        on_new_object(obj)
