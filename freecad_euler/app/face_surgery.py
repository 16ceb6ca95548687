"""The planar faces of a solid with their edges rounded: each face's boundary walked and rebuilt
with the rounds' boundary lines, the neighbouring edges shortened to them and, on a face where a
round ends, the round's end section in place of the corner.

A ``Surgery`` says what changes: per rounded edge and face side the boundary line (its two end
points), per vertex the new points of the unrounded edges that end there (``moved``), and per
(face, vertex) the curves inserted between two edges (the end section of a round ending on that
face).  Every point is computed once and used by every face that has it, so the faces meet edge to
edge exactly and sewing joins them (``solid_faces.sew_solid``).  An unrounded edge whose end moves
must be straight (between two planes it is) and keep its direction: a round that runs past the far
end of a neighbouring edge does not fit on that face and is refused, naming both edges.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

import FreeCAD
import Part

from freecad_euler.app.edge_selection import Names, SolidTopology, edge_label, face_label, is_line
from freecad_euler.app.solid_faces import spline_curve
from freecad_euler.core.errors import NoSolutionError

#: A shortened edge must keep at least this length, relative to the solid's size.
MIN_EDGE = 1e-9


def _vector(point) -> FreeCAD.Vector:
    return FreeCAD.Vector(*(float(x) for x in point))


def line_edge(start, end):
    return Part.LineSegment(_vector(start), _vector(end)).toShape()


@dataclass
class Surgery:
    """What the rounds change on the faces (module docstring).

    ``lines[(edge, face)]``: the boundary line of the round of ``edge`` on ``face`` as (point at the
    edge's start vertex, point at its end vertex); ``moved[(edge, vertex)]``: the new end point at
    ``vertex`` of an unrounded edge; ``inserted[(face, vertex)]``: (first edge, curves): the
    curves (core ``Spline``s) put into ``face`` at ``vertex``, running from the end of ``first edge``
    (an edge of ``face`` at ``vertex``) to the other edge of ``face`` there; ``who[(edge, vertex)]``: the rounded edge that
    moved it (for messages)."""

    topology: SolidTopology
    lines: dict = field(default_factory=dict)
    moved: dict = field(default_factory=dict)
    inserted: dict = field(default_factory=dict)
    who: dict = field(default_factory=dict)

    def changed_faces(self) -> set:
        faces = {face for _, face in self.lines} | {face for face, _ in self.inserted}
        for (edge, _vertex) in self.moved:
            faces.update(self.topology.edge_faces[edge])
        return faces


def walk(topology: SolidTopology, wire, names: Names) -> list[tuple[int, int, int]]:
    """The wire's edges in walking order as (edge, vertex walked from, vertex walked to)."""
    ordered = [names.index(e) for e in wire.OrderedEdges]
    ends = [topology.edge_ends[k] for k in ordered]
    if len(ordered) == 1:
        return [(ordered[0], *ends[0])]
    first = ends[0]
    following = set(ends[1])
    start, end = (first[0], first[1]) if first[1] in following else (first[1], first[0])
    steps = [(ordered[0], start, end)]
    for k, pair in zip(ordered[1:], ends[1:]):
        start = steps[-1][2]
        end = pair[1] if pair[0] == start else pair[0]
        steps.append((k, start, end))
    return steps


def _shortened(surgery: Surgery, edge: int, start: int, end: int, size: float):
    """The unrounded ``edge`` walked from vertex ``start`` to ``end`` with its moved ends, or the
    edge itself when neither moved."""
    topo = surgery.topology
    a, b = surgery.moved.get((edge, start)), surgery.moved.get((edge, end))
    if a is None and b is None:
        return topo.edges[edge]
    original = topo.point(end) - topo.point(start)
    a = topo.point(start) if a is None else a
    b = topo.point(end) if b is None else b
    if not is_line(topo.edges[edge]):
        raise NoSolutionError(f"{edge_label(edge)} is not straight: a round cannot end on it")
    chord = b - a
    if float(chord @ original) <= MIN_EDGE * size * float(np.linalg.norm(original)):
        rounds = sorted({surgery.who[(edge, v)] for v in (start, end) if (edge, v) in surgery.who})
        names = " and ".join(edge_label(k) for k in rounds)
        raise NoSolutionError(f"{names}: the round does not fit: it runs past the end of {edge_label(edge)} "
                              f"({float(np.linalg.norm(original)):.6g} long); a smaller size")
    return line_edge(a, b)


def rebuilt_face(surgery: Surgery, face_index: int, size: float, names: Names):
    """The planar face ``face_index`` with its boundary rebuilt (module docstring)."""
    topo = surgery.topology
    face = topo.faces[face_index]
    wires = []
    for wire in face.Wires:
        steps = walk(topo, wire, names)
        touched = any((k, face_index) in surgery.lines or (face_index, b) in surgery.inserted
                      or (k, a) in surgery.moved or (k, b) in surgery.moved for k, a, b in steps)
        if not touched:
            wires.append(wire)
            continue
        edges = []
        for index, (k, a, b) in enumerate(steps):
            if (k, face_index) in surgery.lines:
                ends = surgery.lines[(k, face_index)]
                start, end = (ends[0], ends[1]) if topo.edge_ends[k][0] == a else (ends[1], ends[0])
                edges.append(line_edge(start, end))
            else:
                edges.append(_shortened(surgery, k, a, b, size))
            insert = surgery.inserted.get((face_index, b))
            if insert is not None:
                first, curves = insert
                pieces = [spline_curve(c).toShape() for c in curves]
                edges += pieces if k == first else [p.reversed() for p in reversed(pieces)]
        wires.append(Part.Wire(edges))
    made = Part.makeFace(wires, "Part::FaceMakerBullseye").Faces
    if len(made) != 1:
        raise NoSolutionError(f"{face_label(face_index)}: its rounded boundary does not bound one face")
    return made[0]


def rebuilt_faces(surgery: Surgery, size: float) -> tuple[list, set]:
    """(new faces, indices of the faces they replace)."""
    names = Names(surgery.topology.edges)
    changed = surgery.changed_faces()
    return [rebuilt_face(surgery, f, size, names) for f in sorted(changed)], changed
