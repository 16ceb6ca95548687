"""Solids of the edge-fillet tests (App and GUI): triangular prisms, an L-section, boxes; the edges
picked by where they lie; the checks of a rounded solid."""
import math

import FreeCAD
import Part

from pad_helpers import classes

V = FreeCAD.Vector


def prism_shape(degrees, leg=20.0, height=15.0):
    """A triangle with the angle ``degrees`` at the origin (legs along x and at that angle),
    extruded by ``height`` along z."""
    a = math.radians(degrees)
    points = [V(0, 0, 0), V(leg, 0, 0), V(leg * math.cos(a), leg * math.sin(a), 0)]
    return Part.Face(Part.makePolygon(points + points[:1])).extrude(V(0, 0, height))


def prism_volume(degrees, leg=20.0, height=15.0):
    return 0.5 * leg * leg * math.sin(math.radians(degrees)) * height


def l_section_shape(height=12.0):
    """An L: a 30 x 8 foot and an 8 x 25 upright, extruded along z; its inner edge is at (8, 8)."""
    points = [V(0, 0, 0), V(30, 0, 0), V(30, 8, 0), V(8, 8, 0), V(8, 25, 0), V(0, 25, 0)]
    return Part.Face(Part.makePolygon(points + points[:1])).extrude(V(0, 0, height))


def vertical_edge_at(shape, x, y):
    """The name of the edge along z through (x, y)."""
    for k, edge in enumerate(shape.Edges):
        box = edge.BoundBox
        if box.XLength < 1e-9 and box.YLength < 1e-9 and abs(box.XMin - x) < 1e-9 and abs(box.YMin - y) < 1e-9:
            return f"Edge{k + 1}"
    raise LookupError(f"no vertical edge at ({x}, {y})")


def feature(doc, shape, name="Solid"):
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = shape
    doc.recompute()
    return obj


def continuity_classes(shape):
    """{class: count} of every edge shared by two faces."""
    return classes(shape)[0]
