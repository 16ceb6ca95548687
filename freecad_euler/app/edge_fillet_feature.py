"""The parametric ``EulerEdgeFillet`` feature: edges of a solid rounded with G2 Euler rounds
(``edge_fillet_build``).

In a PartDesign Body it is a ``PartDesign::FeaturePython`` that behaves as PartDesign's Fillet
(a dress-up feature): it goes after the Body's tip and becomes the tip, its ``Base`` is the
previous feature with the picked edges and follows the ``BaseFeature`` the Body gives it (a
feature inserted before it becomes its base, with the same edge names), and its ``Shape`` is the
whole rounded solid.  Elsewhere it is a ``Part::FeaturePython`` of a Part feature's solid, in the
base's placement.  Either recomputes when the base changes.

The edges are kept as names of the base's sub-shapes in an ``App::PropertyLinkSub``, the property
PartDesign's Fillet keeps them in, so the toponaming is PartDesign's on each version (the App tests
round the same corner with both and renumber the edges): on FreeCAD 0.20 the names are plain indices
("Edge5"), which refer to another edge once a change of the base renumbers them, for PartDesign's
Fillet as for this feature; FreeCAD 1.0 and 1.1 keep each name's element-map name beside it and
bring the index up to date after the base changes ("Edge5" becomes "Edge2", the same corner), for
both alike.  The rounded solid itself carries no element map of its own: features after this one
name its edges by index.

Every recompute checks the rounded solid (``isValid`` and OpenCASCADE's BRepCheck, with
``ThoroughCheck`` also the argument analyser ``check(True)``) before it is stored; a failure is the
feature's error, never a shape written silently.
"""

from __future__ import annotations

import FreeCAD

from freecad_euler.app.containers import is_body
from freecad_euler.app.edge_fillet_build import build_edge_fillet, check_edge_size
from freecad_euler.app.feature_proxy import QT_TRANSLATE_NOOP, PlainDataProxy, linked
from freecad_euler.app.pad_feature import PART_TYPE, adding_pad, body_of
from freecad_euler.core.curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from freecad_euler.core.errors import InputError
from freecad_euler.core.methods import METHOD_VALUES, method_of

BODY_TYPE = "PartDesign::FeaturePython"

INPUTS = (
    ("App::PropertyLinkSub", "Base", QT_TRANSLATE_NOOP("App::Property", "The solid and its edges to round"), None),
    ("App::PropertyEnumeration", "Method", QT_TRANSLATE_NOOP("App::Property", "Section of the rounds: Bezier, two "
                                            "Euler Bezier halves; BSpline, one cubic Euler B-spline"), METHOD_VALUES),
    ("App::PropertyLength", "Size", QT_TRANSLATE_NOOP("App::Property", "Setback of the rounds on both faces (on the "
                                                       "first face of each edge when Size2 is set)"), 1.0),
    ("App::PropertyLength", "Size2", QT_TRANSLATE_NOOP("App::Property", "Setback on the second face of each edge "
                                                        "(0: the same as Size)"), 0.0),
    ("App::PropertyBool", "ThoroughCheck", QT_TRANSLATE_NOOP("App::Property", "Also run OpenCASCADE's argument "
                                                "analyser (self-intersections, check(True)) at every recompute: "
                                                "seconds on large solids"), False),
)

OUTPUTS = (
    ("App::PropertyFloat", "ExactVolume", QT_TRANSLATE_NOOP("App::Property", "Volume of the rounded solid from the "
                                           "exact integrals of the rounds' sections, in mm^3")),
    ("App::PropertyIntegerList", "PolygonSizes", QT_TRANSLATE_NOOP("App::Property", "Euler polygon sizes of the "
                                                  "halves of each round's section, edge by edge")),
    ("App::PropertyInteger", "CornerPatches", QT_TRANSLATE_NOOP("App::Property", "Number of vertices where three "
                                               "rounds meet in a corner patch")),
)


def _value(quantity) -> float:
    return float(getattr(quantity, "Value", quantity))


def size_pair(size: float, size2: float):
    """The core's size from the properties: a number, or (size, size2) when size2 differs."""
    return size if size2 in (0.0, size) else (size, size2)


def check_edge_fillet_options(*, size, method):
    """The options checked: a dict with ``size`` (number or pair) and the enumeration ``method``."""
    first, second = check_edge_size(size)
    return dict(size=first if first == second else (first, second), method=method_of(method).value)


def option_properties(options) -> dict:
    """{property: value} of checked options."""
    size = options["size"]
    first, second = size if isinstance(size, tuple) else (size, size)
    return {"Method": options["method"], "Size": first, "Size2": 0.0 if second == first else second}


def base_solid(base):
    """The base's shape in its own frame (a copy, placement reset) and that placement."""
    shape = getattr(base, "Shape", None)
    if shape is None or shape.isNull() or len(shape.Solids) != 1:
        raise InputError(f"the base must be a feature with one solid, got {getattr(base, 'Label', base)!r}",
                         argument="base")
    local = shape.copy()
    placement = FreeCAD.Placement(local.Placement)
    local.Placement = FreeCAD.Placement()
    return local, placement


def build(base, edges, *, size, method, max_polygon_size=DEFAULT_MAX_POLYGON_SIZE, thorough=False):
    """The ``EdgeFilletBuild`` of the base's edges, its solid in the base's placement."""
    local, placement = base_solid(base)
    built = build_edge_fillet(local, edges, size=size, method=method, max_polygon_size=max_polygon_size,
                              label=base.Label, thorough=thorough)
    built.solid.Placement = placement
    return built


class EulerEdgeFillet(PlainDataProxy):
    """Proxy of an edge fillet (a Part feature, or a PartDesign dress-up-like feature in a Body)."""

    Type = "EulerEdgeFillet"
    GROUP = "Edge fillet"
    INPUTS = INPUTS
    OUTPUTS = OUTPUTS

    def build(self, obj):
        base = linked(obj, "Base")
        base, edges = (base[0], list(base[1])) if isinstance(base, tuple) else (base, [])
        return build(base, edges, **check_edge_fillet_options(size=size_pair(_value(obj.Size), _value(obj.Size2)),
                                                             method=obj.Method),
                     thorough=bool(getattr(obj, "ThoroughCheck", False)))

    def store(self, obj, built):
        solid = built.solid
        obj.Placement = solid.Placement
        obj.Shape = solid
        obj.ExactVolume = built.volume
        obj.PolygonSizes = built.polygon_sizes
        obj.CornerPatches = len(built.corners)

    def onChanged(self, obj, prop):
        """In a Body, ``Base`` follows the ``BaseFeature`` the Body sets (as PartDesign's dress-up
        features do): a feature inserted before this one becomes its base, with the same edges."""
        if prop != "BaseFeature" or "Base" not in obj.PropertiesList:
            return
        base, feature = obj.Base, obj.BaseFeature
        if feature is not None and base is not None and base[0] != feature:
            obj.Base = (feature, list(base[1]))


def make_edge_fillet(base, edges, *, size, method="Bezier", container=None, name="EulerEdgeFillet"):
    """``freecad_euler.make_edge_fillet`` (see its docstring)."""
    if not isinstance(base, FreeCAD.DocumentObject):
        raise InputError(f"base must be a document object (a Part feature, or a PartDesign Body's tip), got "
                         f"{base!r}", argument="base")
    options = check_edge_fillet_options(size=size, method=method)
    body = body_of(base)
    if container is None:
        container = body
    if is_body(container) and body is None:
        raise InputError(f"{base.Label} is not in {container.Label}: a Body's edge fillet rounds the Body's tip",
                         argument="container")
    if body is not None and (container is not body or body.Tip != base):
        raise InputError(f"{base.Label} is in {body.Label} but not its tip: round the edges of the Body's tip "
                         "(make it the tip first)", argument="base")
    built = build(base, edges, **options)
    with adding_pad(base.Document, name, container, proxy_class=EulerEdgeFillet, body_type=BODY_TYPE) as add:
        return add(built, Base=(base, list(edges)), **option_properties(options))


__all__ = ["EulerEdgeFillet", "make_edge_fillet", "build", "check_edge_fillet_options", "PART_TYPE"]
