"""The edges of a solid to round, as picked ("Edge3"), and what the round of each needs from the
B-rep: its two faces, its vertices, the legs of its wedge and whether it is convex.

Sub-shapes are numbered as FreeCAD names them (``Edge1`` is ``shape.Edges[0]``); the maps
between them are built once per shape by hash (isSame shapes hash alike: their TShape and
location), in linear time.  A straight edge between two planes gives its ``Dihedral``: the end
points (in the edge's parameter order), the outward normals of the faces, the unit legs a_1, a_2
(normal to the edge, in each face's plane, pointing into the face: the side on which the face
lies next to the edge's middle) and its convexity (the second face leaves the edge into the
first face's material side: a_2 . n_1 < 0).  The faces are taken in the order of their numbers.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np

import Part

from freecad_euler.core.errors import InputError

EDGE_NAME = re.compile(r"^Edge([1-9][0-9]*)$")
#: The step from the edge's middle, relative to its length, at which a face's side is tested.
SIDE_STEP = 1e-3


def vector_array(vector) -> np.ndarray:
    return np.array([vector.x, vector.y, vector.z], dtype=float)


class Names:
    """Indices of sub-shapes by identity (``isSame``), found by hash."""

    def __init__(self, elements):
        self.elements = elements
        self.by_hash: dict = {}
        for k, element in enumerate(elements):
            self.by_hash.setdefault(element.hashCode(), []).append(k)

    def index(self, element) -> int:
        for k in self.by_hash.get(element.hashCode(), ()):
            if self.elements[k].isSame(element):
                return k
        return -1


@dataclass
class SolidTopology:
    """A shape's faces, edges and vertices with the maps edge -> faces, edge -> (start, end)
    vertex and vertex -> edges."""

    shape: object
    faces: list
    edges: list
    vertexes: list
    edge_faces: list = field(default_factory=list)
    edge_ends: list = field(default_factory=list)
    vertex_edges: list = field(default_factory=list)
    face_edges: list = field(default_factory=list)

    def point(self, vertex: int) -> np.ndarray:
        return vector_array(self.vertexes[vertex].Point)

    def other_faces(self, vertex: int, edges) -> set:
        """The faces at a vertex (of its edges)."""
        return {f for e in self.vertex_edges[vertex] for f in self.edge_faces[e]}


def read_topology(shape) -> SolidTopology:
    """The ``SolidTopology`` of a shape."""
    topo = SolidTopology(shape, shape.Faces, shape.Edges, shape.Vertexes)
    edge_names, vertex_names = Names(topo.edges), Names(topo.vertexes)
    topo.edge_faces = [[] for _ in topo.edges]
    topo.face_edges = []
    for f, face in enumerate(topo.faces):
        own = []
        for edge in face.Edges:
            k = edge_names.index(edge)
            if k >= 0 and f not in topo.edge_faces[k]:
                topo.edge_faces[k].append(f)
            if k >= 0 and k not in own:
                own.append(k)
        topo.face_edges.append(own)
    topo.vertex_edges = [[] for _ in topo.vertexes]
    for k, edge in enumerate(topo.edges):
        first = vector_array(edge.valueAt(edge.FirstParameter))
        ends = sorted((vertex_names.index(v) for v in edge.Vertexes),
                      key=lambda v: float(np.linalg.norm(topo.point(v) - first)))
        ends = ends if len(ends) == 2 else ends * 2
        topo.edge_ends.append((ends[0], ends[-1]))
        for v in set(ends):
            topo.vertex_edges[v].append(k)
    return topo


def edge_indices(names, topology: SolidTopology) -> list[int]:
    """The picked edge names ("Edge3", ...) -> indices into ``topology.edges`` (sorted, unique);
    InputError for anything else than names of the shape's edges."""
    if isinstance(names, str) or not hasattr(names, "__iter__"):
        raise InputError(f"edges must be a list of edge names such as ['Edge3'], got {names!r}", argument="edges")
    picked = []
    for name in names:
        match = EDGE_NAME.match(name) if isinstance(name, str) else None
        if match is None:
            raise InputError(f"edges: {name!r} is not an edge name such as 'Edge3'", argument="edges")
        k = int(match.group(1)) - 1
        if k >= len(topology.edges):
            raise InputError(f"edges: the shape has no {name} (it has {len(topology.edges)} edges)", argument="edges")
        picked.append(k)
    if not picked:
        raise InputError("edges: no edge to round", argument="edges")
    return sorted(set(picked))


def edge_label(k: int) -> str:
    return f"Edge{k + 1}"


def face_label(f: int) -> str:
    return f"Face{f + 1}"


def vertex_label(v: int) -> str:
    return f"Vertex{v + 1}"


def is_plane(face) -> bool:
    return isinstance(face.Surface, Part.Plane)


def is_line(edge) -> bool:
    return isinstance(edge.Curve, (Part.Line, Part.LineSegment))


@dataclass
class Dihedral:
    """A straight edge between two planar faces (see the module docstring)."""

    edge: int
    faces: tuple[int, int]
    start: np.ndarray
    end: np.ndarray
    vertices: tuple[int, int]
    normals: tuple[np.ndarray, np.ndarray]
    legs: tuple[np.ndarray, np.ndarray]
    convex: bool

    @property
    def direction(self) -> np.ndarray:
        chord = self.end - self.start
        return chord / np.linalg.norm(chord)


def face_normal(face) -> np.ndarray:
    """The outward unit normal of a planar face (its orientation in the solid)."""
    u0, u1, v0, v1 = face.ParameterRange
    return vector_array(face.normalAt(0.5 * (u0 + u1), 0.5 * (v0 + v1)))


def _leg(face, normal, direction, middle, step) -> np.ndarray:
    """The unit vector normal to the edge in the face's plane that points into the face."""
    leg = np.cross(normal, direction)
    leg /= np.linalg.norm(leg)
    for candidate in (leg, -leg):
        u, v = face.Surface.parameter(Part.Vertex(*(middle + step * candidate)).Point)
        if face.isPartOfDomain(u, v):
            return candidate
    raise InputError("the face does not lie on either side of the edge", argument="edges")


def dihedral(topology: SolidTopology, k: int) -> Dihedral:
    """The ``Dihedral`` of edge k; InputError naming the edge when it is not a straight edge
    between two planar faces (what is not rounded yet)."""
    edge = topology.edges[k]
    faces = tuple(sorted(topology.edge_faces[k]))
    label = edge_label(k)
    if len(faces) != 2:
        raise InputError(f"{label} is not shared by two faces ({len(faces)}): only edges between two faces of a "
                         "solid are rounded", argument="edges")
    if not is_line(edge):
        raise InputError(f"{label} is a {type(edge.Curve).__name__}: the edges rounded so far are straight edges "
                         "between two planar faces", argument="edges")
    kinds = [type(topology.faces[f].Surface).__name__ for f in faces]
    if not all(is_plane(topology.faces[f]) for f in faces):
        raise InputError(f"{label} lies between a {kinds[0]} and a {kinds[1]} face: the edges rounded so far are "
                         "straight edges between two planar faces", argument="edges")
    start_vertex, end_vertex = topology.edge_ends[k]
    start, end = topology.point(start_vertex), topology.point(end_vertex)
    chord = end - start
    length = float(np.linalg.norm(chord))
    direction = chord / length
    middle = 0.5 * (start + end)
    normals = tuple(face_normal(topology.faces[f]) for f in faces)
    legs = tuple(_leg(topology.faces[f], n, direction, middle, SIDE_STEP * length) for f, n in zip(faces, normals))
    convex = float(legs[1] @ normals[0]) < 0.0
    return Dihedral(k, faces, start, end, (start_vertex, end_vertex), normals, legs, convex)
