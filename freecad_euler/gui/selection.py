"""Reading the GUI selection: what a command works on.

Corners are identified by their position: each selected vertex (or both
ends of a selected edge) is matched to the nearest vertex of the polyline
the command works on (``polyline_source.corners_at``, the App layer's rule).
Shape sub-element names (``Vertex3`` of a sketch's shape, picked in the 3D view) and Sketcher names (``Vertex3`` = the
sketch's own vertex list, picked while the sketch is in edit mode) are
both understood.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Optional

import FreeCADGui

if TYPE_CHECKING:
    import FreeCAD


@dataclass
class Target:
    """An object a command works on, with the 3D-view sub-elements picked on it."""

    obj: object
    subs: list = field(default_factory=list)
    in_edit: bool = False           # a sketch picked while in Sketcher edit mode


def edited_object() -> Optional[FreeCAD.DocumentObject]:
    """The object in edit mode in the active GUI document, or None."""
    gui_doc = FreeCADGui.ActiveDocument
    if gui_doc is None:
        return None
    vobj = gui_doc.getInEdit()
    return vobj.Object if vobj is not None else None


def is_sketch(obj: object) -> bool:
    """Whether ``obj`` is a Sketcher sketch."""
    return getattr(obj, "TypeId", "") == "Sketcher::SketchObject"


def has_edges(obj: object) -> bool:
    """Whether ``obj`` has a readable shape with at least one edge."""
    shape = getattr(obj, "Shape", None)
    try:
        return shape is not None and not shape.isNull() and len(shape.Edges) > 0
    except Exception:      # a shape that cannot be read is no target
        return False


def is_euler_feature(obj: object, type_name: str) -> bool:
    """Whether ``obj`` is one of this workbench's features of the proxy type ``type_name``
    ("EulerFillet", "EulerBlend", "CurvatureComb")."""
    proxy = getattr(obj, "Proxy", None)
    return getattr(proxy, "Type", None) == type_name


def selected_targets() -> list[Target]:
    """[Target] of the current selection (the edited sketch if nothing is selected)."""
    edited = edited_object()
    targets = []
    for sel in FreeCADGui.Selection.getSelectionEx():
        obj = sel.Object
        targets.append(Target(obj, [s for s in sel.SubElementNames if s],
                              in_edit=edited is obj and is_sketch(obj)))
    if not targets and edited is not None and is_sketch(edited):
        targets.append(Target(edited, [], in_edit=True))
    return targets


def polyline_target() -> Optional[Target]:
    """The single selected polyline object (sketch, wire, Part feature), or None."""
    targets = [t for t in selected_targets() if has_edges(t.obj)
               and not is_euler_feature(t.obj, "CurvatureComb")]
    objects = {t.obj.Name for t in targets}
    if len(objects) != 1:
        return None
    subs = [s for t in targets for s in t.subs]
    return Target(targets[0].obj, subs, in_edit=any(t.in_edit for t in targets))


def sketch_target() -> Optional[Target]:
    """The selected sketch or the sketch in edit mode, or None."""
    target = polyline_target()
    if target is not None and is_sketch(target.obj):
        return target
    edited = edited_object()
    if edited is not None and is_sketch(edited):
        return Target(edited, [], in_edit=True)
    return None


def comb_targets() -> list[tuple[FreeCAD.DocumentObject, list[str]]]:
    """[(object, [edge names])] of every selected object with edges (no names = all edges)."""
    found = {}
    for target in selected_targets():
        if not has_edges(target.obj) or is_euler_feature(target.obj, "CurvatureComb"):
            continue
        if target.in_edit:
            edges = []      # Sketcher edge names are not shape edge names: comb the whole sketch
        else:
            edges = [s for s in target.subs if s.startswith("Edge")]
        names = found.setdefault(target.obj.Name, (target.obj, []))[1]
        names.extend(e for e in edges if e not in names)
    return list(found.values())


def sub_points(target: Target) -> list[FreeCAD.Vector]:
    """Local (object-frame) points of the vertices picked on ``target``."""
    obj = target.obj
    points = []
    for name in target.subs:
        if target.in_edit:
            points += _sketcher_points(obj, name)
        else:
            points += _shape_points(obj, name)
    return points


def _sketcher_points(sketch: FreeCAD.DocumentObject, name: str) -> list[FreeCAD.Vector]:
    """The points of a Sketcher sub-element name (a vertex, or an edge's two ends)."""
    if name.startswith("Vertex"):
        geo, pos = sketch.getGeoVertexIndex(int(name[6:]) - 1)
        return [sketch.getPoint(geo, pos)] if geo >= 0 else []
    if name.startswith("Edge"):
        geo = int(name[4:]) - 1
        if 0 <= geo < len(sketch.Geometry):
            return [sketch.getPoint(geo, 1), sketch.getPoint(geo, 2)]
    return []


def _shape_points(obj: FreeCAD.DocumentObject, name: str) -> list[FreeCAD.Vector]:
    """The local points of a shape sub-element name (a vertex, or an edge's ends)."""
    shape = obj.Shape
    try:
        element = shape.getElement(name)
    except Exception:
        return []
    inverse = shape.Placement.inverse()
    if name.startswith("Vertex"):
        return [inverse.multVec(element.Point)]
    if name.startswith("Edge"):
        return [inverse.multVec(v.Point) for v in element.Vertexes]
    return []


def blend_edges() -> Optional[list[tuple[FreeCAD.DocumentObject, str]]]:
    """The two edges picked for a blend, in pick order: [(object, "EdgeN")], or None.

    An object with a single edge counts as that edge when picked whole.
    """
    links = []
    for target in selected_targets():
        if target.in_edit or not has_edges(target.obj) \
                or is_euler_feature(target.obj, "CurvatureComb"):
            return None
        edges = [s for s in target.subs if s.startswith("Edge")]
        if not target.subs and len(target.obj.Shape.Edges) == 1:
            edges = ["Edge1"]
        if not edges or len(edges) != len(target.subs):
            return None
        links += [(target.obj, name) for name in edges]
    return links if len(links) == 2 else None
