"""Rounding edges of a solid with G2 Euler rounds: read the picked edges, plan where each round
ends, build the rounds, the corner patches and the trimmed faces, sew and check the solid, and
add up its exact volume.

Where a round ends depends on its end vertex (each vertex of a rounded edge must join three
edges and three faces):

* **one rounded edge** at the vertex: the round ends on the third face, which must be planar
  and is not rounded; the end plane is that face's plane, and the face's corner is replaced by
  the round's section on it (``core.surfaces.edge_round``, E1: an affine image of the section);
* **two rounded edges** and a sharp one (a box's top corner with its vertical edge sharp): the
  rounds meet in a miter, the plane through the vertex that bisects the two rounded edges; this is
  done where that plane is a plane of symmetry of the corner (it holds the sharp edge, the two
  rounds have the same size), so that both rounds cut the same curve there;
* **three rounded edges**: the corner patch (``core.surfaces.corner_patch``), where the three edges
  are at right angles, convex and rounded alike; each round ends on the plane normal to its edge
  at its setback from the vertex.

Anything else is refused with an ``InputError`` naming the vertex.  Picked edges on closed tangent
chains are rounded as a rounded pad's top outline (``edge_chains``), on faces of their own.  The rounds are built and
checked (``straight_round``) before any face is made; the faces are sewn and the solid is checked
(``isValid`` and ``check()``; ``check(True)`` too with ``thorough``).  The exact volume is the base's (``measured_volume``: exact on
planar faces) plus every round's (E2) and every corner's change (``corner_patch``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

import FreeCAD
import Part

from freecad_euler.app.edge_chains import chain_faces, find_chains
from freecad_euler.app.edge_selection import (Dihedral, SolidTopology, dihedral, edge_indices, edge_label,
                                              face_label, face_normal, is_plane, read_topology, vertex_label)
from freecad_euler.app.face_surgery import Surgery, rebuilt_faces
from freecad_euler.app.solid_faces import patch_face, sew_solid, spline_curve
from freecad_euler.app.solid_measures import measured_volume
from freecad_euler.core.checks import is_real
from freecad_euler.core.curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from freecad_euler.core.errors import EulerFilletError, InputError
from freecad_euler.core.methods import method_of
from freecad_euler.core.surfaces.corner_patch import CornerPatch, box_corner
from freecad_euler.core.surfaces.dihedral import DihedralSection, dihedral_section
from freecad_euler.core.surfaces.edge_round import EndPlane, straight_round, wedge_angle

#: Directions within this (rad) are taken as equal or as at right angles in the corner tests.
ANGLE_TOLERANCE = 1e-9


def check_edge_size(size: object) -> tuple[float, float]:
    """The round's size -> (setback on the first face, on the second); InputError for anything
    but a length > 0 or a pair of lengths > 0."""
    if is_real(size) and math.isfinite(size) and size > 0.0:
        return float(size), float(size)
    if isinstance(size, (tuple, list)) and len(size) == 2 and all(is_real(v) and math.isfinite(v) and v > 0.0
                                                                for v in size):
        return float(size[0]), float(size[1])
    raise InputError(f"size must be a length > 0 or a pair (on the first face, on the second) of lengths > 0, "
                     f"got {size!r}", argument="size")


@dataclass
class VertexPlan:
    """How the rounds end at one vertex: ``kind`` "end", "miter" or "corner" (module docstring)."""

    vertex: int
    kind: str
    rounds: list[int]
    sharp: list[int]


@dataclass
class EdgeFilletBuild:
    """A computed edge fillet: the checked solid, the rounds by edge, the corner patches, the
    exact volume, and the vertex plans."""

    solid: object
    rounds: dict
    corners: list
    volume: float
    vertices: dict = field(default_factory=dict)
    chains: list = field(default_factory=list)

    @property
    def polygon_sizes(self) -> list[int]:
        """The Euler polygon sizes of the sections' halves: per straight edge, then per chain."""
        return ([n for k in sorted(self.rounds) for n in self.rounds[k].section.polygon_sizes]
                + [n for chain in self.chains for n in chain.polygon_sizes])


def _away(topo: SolidTopology, edge: int, vertex: int) -> np.ndarray:
    """The unit direction of a straight edge leaving ``vertex``."""
    a, b = topo.edge_ends[edge]
    other = b if a == vertex else a
    chord = topo.point(other) - topo.point(vertex)
    return chord / np.linalg.norm(chord)


def plan_vertex(topo: SolidTopology, vertex: int, rounded: set, dihedrals: dict, sizes: dict) -> VertexPlan:
    """The ``VertexPlan`` of a vertex at the end of a rounded edge; InputError naming it for what
    is not rounded yet."""
    edges = topo.vertex_edges[vertex]
    label = vertex_label(vertex)
    faces = {f for e in edges for f in topo.edge_faces[e]}
    if len(edges) != 3 or len(faces) != 3:
        raise InputError(f"a round can end only at a vertex of three edges and three faces (it has "
                         f"{len(edges)} edges and {len(faces)} faces)", argument="edges", corner=label)
    here = sorted(e for e in edges if e in rounded)
    sharp = sorted(e for e in edges if e not in rounded)
    if len(here) == 1:
        (k,) = here
        (end_face,) = faces - set(dihedrals[k].faces)
        if not is_plane(topo.faces[end_face]):
            kind = type(topo.faces[end_face].Surface).__name__
            raise InputError(f"{edge_label(k)} ends on {face_label(end_face)}, a {kind}: a round ends "
                             "only on a planar face so far", argument="edges", corner=label)
        return VertexPlan(vertex, "end", here, sharp)
    directions = {e: _away(topo, e, vertex) for e in edges}
    if len(here) == 2:
        first, second = (dihedrals[k] for k in here)
        bisector = directions[here[0]] - directions[here[1]]
        symmetric = (abs(float(bisector @ directions[sharp[0]])) <= ANGLE_TOLERANCE * np.linalg.norm(bisector)
                     and first.convex == second.convex and _mirror_sizes(first, second, sizes))
        if not symmetric:
            raise InputError(f"two rounded edges ({edge_label(here[0])}, {edge_label(here[1])}) meet a "
                             f"sharp one ({edge_label(sharp[0])}) there; they are mitered only where the corner is "
                             "symmetric about the plane bisecting them (the sharp edge in it, the same size on "
                             "mirrored faces): round the sharp edge too, or change the sizes", argument="edges",
                             corner=label)
        return VertexPlan(vertex, "miter", here, sharp)
    units = [directions[e] for e in here]
    right = all(abs(float(units[i] @ units[j])) <= ANGLE_TOLERANCE for i in range(3) for j in range(i + 1, 3))
    same = len({sizes[k] for k in here}) == 1 and sizes[here[0]][0] == sizes[here[0]][1]
    if not (right and same and all(dihedrals[k].convex for k in here)):
        raise InputError("three rounded edges meet there; a corner patch is made where they are convex, "
                         "at right angles to each other and rounded with one symmetric size", argument="edges",
                         corner=label)
    return VertexPlan(vertex, "corner", here, sharp)


def _mirror_sizes(first: Dihedral, second: Dihedral, sizes: dict) -> bool:
    """Whether two rounds meeting at a miter have the same setback on their shared face and the
    same on their other faces."""
    (shared,) = set(first.faces) & set(second.faces)
    a, b = sizes[first.edge], sizes[second.edge]
    i, j = first.faces.index(shared), second.faces.index(shared)
    return a[i] == b[j] and a[1 - i] == b[1 - j]


def end_plane(topo: SolidTopology, plan: VertexPlan, edge: int, dihedrals: dict, sizes: dict) -> EndPlane:
    """Where the round of ``edge`` ends at the plan's vertex."""
    point = topo.point(plan.vertex)
    if plan.kind == "end":
        faces = {f for e in topo.vertex_edges[plan.vertex] for f in topo.edge_faces[e]}
        (end_face,) = faces - set(dihedrals[edge].faces)
        return EndPlane.of(point, face_normal(topo.faces[end_face]))
    if plan.kind == "miter":
        a, b = plan.rounds
        return EndPlane.of(point, _away(topo, a, plan.vertex) - _away(topo, b, plan.vertex))
    direction = _away(topo, edge, plan.vertex)
    return EndPlane.of(point + sizes[edge][0] * direction, direction)


def _section(cache: dict, method, angle: float, size: tuple, limit: int, label: str) -> DihedralSection:
    key = (round(angle, 12), size)
    if key not in cache:
        setback = size[0] if size[0] == size[1] else size
        try:
            cache[key] = dihedral_section(method, angle, setback, max_polygon_size=limit)
        except EulerFilletError as exc:       # the 2D corner's refusal, said of this edge
            raise exc.within(label) from None
    return cache[key]


def plan_rounds(topo: SolidTopology, picked: list[int], size: tuple, method, limit: int):
    """The dihedrals, vertex plans and rounds of the picked edges (checked)."""
    dihedrals = {k: dihedral(topo, k) for k in picked}
    sizes = {k: size for k in picked}
    rounded = set(picked)
    plans = {}
    for k in picked:
        for v in dihedrals[k].vertices:
            if v not in plans:
                plans[v] = plan_vertex(topo, v, rounded, dihedrals, sizes)
    cache: dict = {}
    rounds = {}
    for k in picked:
        d = dihedrals[k]
        section = _section(cache, method, wedge_angle(*d.legs), sizes[k], limit, edge_label(k))
        ends = tuple(end_plane(topo, plans[v], k, dihedrals, sizes) for v in d.vertices)
        rounds[k] = straight_round(d.start, d.end, d.legs, section, d.convex, ends, edge_label(k))
    return dihedrals, plans, rounds


def surgery_of(topo: SolidTopology, dihedrals: dict, plans: dict, rounds: dict, split: bool) -> Surgery:
    """The face changes of the rounds (``face_surgery.Surgery``): every new point once."""
    surgery = Surgery(topo)
    for k, rnd in rounds.items():
        corners = rnd.corners()
        for side, face in enumerate(dihedrals[k].faces):
            surgery.lines[(k, face)] = (corners[side][0], corners[side][1])
        for end, v in enumerate(dihedrals[k].vertices):
            for side, face in enumerate(dihedrals[k].faces):
                for e in plans[v].sharp:
                    if face in topo.edge_faces[e] and (e, v) not in surgery.moved:
                        surgery.moved[(e, v)] = corners[side][end]
                        surgery.who[(e, v)] = k
            if plans[v].kind == "end":
                faces = {f for e in topo.vertex_edges[v] for f in topo.edge_faces[e]}
                (end_face,) = faces - set(dihedrals[k].faces)
                first = next(e for e in plans[v].sharp if dihedrals[k].faces[0] in topo.edge_faces[e])
                curves = rnd.end_halves(end) if split else (rnd.end_curve(end),)
                surgery.inserted[(end_face, v)] = (first, curves)
    _share_points(surgery, dihedrals, plans)
    return surgery


def _share_points(surgery: Surgery, dihedrals: dict, plans: dict) -> None:
    """Make the boundary lines end exactly at the moved points of the edges they meet, and two
    boundary lines on one face meet exactly (at a miter or a corner)."""
    topo = surgery.topology
    crossings: dict = {}
    for (k, face), (p, q) in list(surgery.lines.items()):
        ends = []
        for point, v in zip((p, q), dihedrals[k].vertices):
            sharp = [e for e in plans[v].sharp if face in topo.edge_faces[e]]
            if sharp:
                ends.append(surgery.moved[(sharp[0], v)])
            else:
                ends.append(crossings.setdefault((face, v), point))
        surgery.lines[(k, face)] = tuple(ends)


def round_faces(rounds: dict, split: bool) -> list:
    """The rounds' faces: where both end planes are normal to the edge, the extrusion of the end
    section (``Part.SurfaceOfExtrusion``: OpenCASCADE's own sweep, which its checks and its volume
    handle better than the equal NURBS), else the ruled patch between the end sections
    (``edge_round``); cut at the section's joint where a corner patch needs the halves."""
    faces = []
    for rnd in rounds.values():
        if all(abs(abs(float(plane.normal @ rnd.direction)) - 1.0) <= ANGLE_TOLERANCE for plane in rnd.ends):
            run = float(rnd.runs(rnd.start[None], 1)[0] - rnd.runs(rnd.start[None], 0)[0])
            curves = rnd.end_halves(0) if split else (rnd.end_curve(0),)
            for curve in curves:
                surface = Part.SurfaceOfExtrusion(spline_curve(curve), FreeCAD.Vector(*rnd.direction))
                faces.append(surface.toShape(*curve.domain, 0.0, run))
            continue
        patches = rnd.half_patches() if split else (rnd.patch(),)
        faces += [patch_face(p) for p in patches]
    return faces


def build_edge_fillet(shape, edges, *, size, method="Bezier", max_polygon_size=DEFAULT_MAX_POLYGON_SIZE,
                      label: Optional[str] = None, thorough: bool = False) -> EdgeFilletBuild:
    """The ``EdgeFilletBuild`` of a solid ``shape`` (in its own frame) with the named ``edges``
    rounded (module docstring); ``EulerFilletError`` (with ``label`` in front) when they cannot be.
    The solid is checked by ``solid_faces.check_solid`` (``thorough``: ``check(True)`` too)."""
    method = method_of(method)
    size = check_edge_size(size)
    if shape.isNull() or len(shape.Solids) != 1:
        raise InputError("the base must be one solid", argument="base", context=label)
    topo = read_topology(shape.Solids[0])
    try:
        picked = edge_indices(edges, topo)
        chains, straight = find_chains(topo, picked)
        dihedrals, plans, rounds = plan_rounds(topo, straight, size, method, max_polygon_size)
        corners = corner_patches(topo, plans, rounds)
        split = bool(corners)
        extent = shape.BoundBox.DiagonalLength
        surgery = surgery_of(topo, dihedrals, plans, rounds, split)
        new_faces, replaced = rebuilt_faces(surgery, extent)
        changes = []
        for chain in chains:
            faces, chain_replaced, change = chain_faces(topo, chain, size, method, max_polygon_size, label or "solid")
            shared = chain_replaced & (replaced | {f for d in dihedrals.values() for f in d.faces})
            if shared:
                raise InputError(f"{edge_label(chain.edges[0])}: the tangent chain shares {face_label(min(shared))} "
                                 "with other rounded edges: round them in a fillet of their own", argument="edges")
            new_faces += faces
            replaced = replaced | chain_replaced
            changes.append(change)
        kept = [face for f, face in enumerate(topo.faces) if f not in replaced]
        patches = [patch_face(quad) for corner in corners for quad in corner.world]
        solid = sew_solid(kept + new_faces + round_faces(rounds, split) + patches, extent, thorough, what="rounded solid")
    except EulerFilletError as exc:
        raise (exc.within(label) if label else exc) from None
    volume = (measured_volume(topo.shape) + sum(r.signed_volume() for r in rounds.values())
              - sum(corner.patch.removed for corner in corners) + sum(changes))
    return EdgeFilletBuild(solid, rounds, corners, volume, plans, chains)


@dataclass
class PlacedCorner:
    """A corner patch (``core.surfaces.corner_patch``) at a vertex, its quads in the world."""

    vertex: int
    patch: CornerPatch
    world: list


def corner_patches(topo: SolidTopology, plans: dict, rounds: dict) -> list[PlacedCorner]:
    """The corner patch of every "corner" vertex, in the frame of its three edges (once per
    section: the patch depends on the section only)."""
    cache: dict = {}
    placed = []
    for plan in plans.values():
        if plan.kind != "corner":
            continue
        section = rounds[plan.rounds[0]].section
        if id(section) not in cache:
            cache[id(section)] = box_corner(section)
        patch = cache[id(section)]
        axes = np.array([_away(topo, e, plan.vertex) for e in plan.rounds])
        placed.append(PlacedCorner(plan.vertex, patch, patch.placed(topo.point(plan.vertex), axes)))
    return placed
