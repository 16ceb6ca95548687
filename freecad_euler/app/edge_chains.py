"""Tangent chains of edges: the closed outline of a planar face whose edges meet tangentially (a
padded profile's top outline: lines, arcs, curves), rounded as the rounded pad rounds its top
(``core.surfaces.pad``, ``app.solid_faces``).

A picked edge whose end joins the next edge of a planar face's wire tangentially belongs to that
wire's chain; the whole wire is rounded (PartDesign's fillet propagates along tangent edges
likewise).  It is rounded where the face is the *cap* of a pad: every other face along the chain
(a *wall*) is a plane, cylinder or extrusion normal to the cap, and a full strip down to one common
height (its area is its top edge's length times that height).  In the frame of the cap (z along its
outward normal, z = 0 at the walls' foot, the cap at z = L) the chain is a pad's outline: the rounds
are the pad's, exact along lines and arcs and within 1e-7 of the size along curves; the walls are
the outline extruded from z = 0 to L - down; the cap's rounded outline is the rounds' last rows.  Its
volume changes by -(A_sec Per - M turning) (the rounded pad's volume, method eq. 42, for one side and one loop).

Refused, naming an edge: open chains (a tangent chain that ends at a sharp corner), chains on a face
that is not planar, walls that are not such strips, concave chains, faces shared with other rounds,
asymmetric sizes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

import FreeCAD
import Part

from freecad_euler.app.edge_selection import (Names, SolidTopology, edge_label, face_label, face_normal, is_line,
                                              is_plane, vector_array)
from freecad_euler.app.pad_profile import wire_outline
from freecad_euler.app.solid_faces import cap_face, round_face, row_curve, wall_face
from freecad_euler.core.errors import EulerFilletError, InputError
from freecad_euler.core.surfaces.outline import oriented, outline_loop
from freecad_euler.core.surfaces.pad import rounded_pad

#: Tangents at a joint within this angle (rad) continue a chain.
TANGENT_TOLERANCE = 1e-7
#: A wall is a full strip when its area is its top edge's length times the height within this.
STRIP_TOLERANCE = 1e-9


@dataclass
class Chain:
    """A closed tangent chain: the cap face, its wire (index into ``cap.Wires``), the chain's edges
    and, once rounded, the Euler polygon sizes of its section's halves."""

    cap: int
    wire: int
    edges: list
    polygon_sizes: tuple = ()


def _tangent_at(edge, vertex_point) -> np.ndarray:
    """The unit tangent of an edge at its end ``vertex_point`` (direction of the parameter)."""
    first, last = edge.FirstParameter, edge.LastParameter
    at_start = edge.valueAt(first).distanceToPoint(vertex_point) <= edge.valueAt(last).distanceToPoint(vertex_point)
    tangent = vector_array(edge.tangentAt(first if at_start else last))
    return tangent / np.linalg.norm(tangent)


def _tangent_joint(topo: SolidTopology, a: int, b: int, vertex: int) -> bool:
    point = topo.vertexes[vertex].Point
    ta, tb = _tangent_at(topo.edges[a], point), _tangent_at(topo.edges[b], point)
    return float(np.linalg.norm(np.cross(ta, tb))) <= TANGENT_TOLERANCE


def chain_of(topo: SolidTopology, edge: int, names: Names):
    """The closed tangent ``Chain`` of a planar face's wire through ``edge``, or None when the edge
    joins no neighbour of either face tangentially (InputError for an open tangent chain)."""
    from freecad_euler.app.face_surgery import walk

    for f in sorted(topo.edge_faces[edge]):
        face = topo.faces[f]
        for w, wire in enumerate(face.Wires):
            steps = walk(topo, wire, names)
            if edge not in [k for k, _, _ in steps]:
                continue
            joints = [_tangent_joint(topo, k, steps[(i + 1) % len(steps)][0], b) if len(steps) > 1 else True
                      for i, (k, _, b) in enumerate(steps)]
            position = [k for k, _, _ in steps].index(edge)
            touching = joints[position] or joints[position - 1]
            if not touching:
                continue
            if not is_plane(face):
                continue
            if not all(joints):
                raise InputError(f"{edge_label(edge)} is part of a tangent chain on {face_label(f)} that ends at a "
                                 "sharp corner: open tangent chains are not rounded yet (round the corner first)",
                                 argument="edges")
            return Chain(f, w, [k for k, _, _ in steps])
    return None


def find_chains(topo: SolidTopology, picked: list) -> tuple[list, list]:
    """(chains, straight edges): the picked edges that belong to closed tangent chains (each chain
    once), and the others."""
    names = Names(topo.edges)
    chains, straight, seen = [], [], set()
    for k in picked:
        if k in seen:
            continue
        chain = chain_of(topo, k, names)
        if chain is None:
            if not is_line(topo.edges[k]):
                raise InputError(f"{edge_label(k)} is a {type(topo.edges[k].Curve).__name__} that joins no tangent "
                                 "chain of a planar face: curved edges are rounded within tangent chains (the outlines "
                                 "of padded profiles) so far", argument="edges")
            straight.append(k)
            continue
        chains.append(chain)
        seen.update(chain.edges)
    return chains, straight


def _cap_frame(topo: SolidTopology, chain: Chain):
    """The cap's frame (z its outward normal, origin on the cap plane), the walls and their height."""
    cap = topo.faces[chain.cap]
    normal = face_normal(cap)
    origin = vector_array(cap.Surface.Position)
    rotation = FreeCAD.Rotation(FreeCAD.Vector(0, 0, 1), FreeCAD.Vector(*normal))
    walls = sorted({f for k in chain.edges for f in topo.edge_faces[k] if f != chain.cap})
    heights = []
    for f in walls:
        wall = topo.faces[f]
        surface = wall.Surface
        axis = (vector_array(surface.Axis) if isinstance(surface, Part.Cylinder)
                else vector_array(surface.Direction) if isinstance(surface, Part.SurfaceOfExtrusion)
                else None)
        upright = (abs(float(face_normal(wall) @ normal)) <= TANGENT_TOLERANCE if is_plane(wall)
                   else axis is not None and float(np.linalg.norm(np.cross(axis / np.linalg.norm(axis), normal)))
                   <= TANGENT_TOLERANCE)
        low = min(float((vector_array(v.Point) - origin) @ normal) for v in wall.Vertexes)
        top = sum(topo.edges[k].Length for k in chain.edges if f in topo.edge_faces[k])
        if low >= 0.0:
            raise InputError(f"{face_label(f)} rises above {face_label(chain.cap)}: the tangent chain between them is "
                             "concave; concave chains are not rounded yet", argument="edges")
        if not upright or abs(wall.Area - top * -low) > STRIP_TOLERANCE * wall.Area:
            raise InputError(f"{face_label(f)} beside the tangent chain on {face_label(chain.cap)} is not a wall "
                             f"normal to it from its outline down to one height: chains are rounded on padded "
                             "profiles so far", argument="edges")
        heights.append(-low)
    height = heights[0]
    if max(heights) - min(heights) > STRIP_TOLERANCE * height:
        raise InputError(f"the walls beside the tangent chain on {face_label(chain.cap)} end at different heights",
                         argument="edges")
    base = FreeCAD.Placement(FreeCAD.Vector(*(origin - height * normal)), rotation)
    return base, walls, height


def chain_faces(topo: SolidTopology, chain: Chain, size: tuple, method, limit: int, label: str):
    """(new faces in the solid's frame, replaced face indices, volume change) of one chain."""
    if size[0] != size[1]:
        raise InputError(f"{edge_label(chain.edges[0])}: a tangent chain takes one size (not a pair) so far",
                         argument="size")
    frame, walls, height = _cap_frame(topo, chain)
    local = topo.shape.copy()
    local.Placement = frame.inverse().multiply(local.Placement)
    cap = local.Faces[chain.cap]
    wire = cap.Wires[chain.wire]
    outer = wire.isSame(cap.OuterWire)
    loop = outline_loop(oriented(wire_outline(wire, local, label), outer=outer), label)
    try:
        pad = rounded_pad([loop], height, top=size[0], method=method, max_polygon_size=limit)
    except EulerFilletError as exc:
        raise exc.within(edge_label(chain.edges[0])) from None
    side = pad.top
    faces = [wall_face(sweep, pad.low, pad.high) for sweep in pad.sweeps[0]]
    faces += [round_face(sweep, side.section, side.height, 1.0, patch)
              for sweep, patch in zip(pad.sweeps[0], side.rounds[0])]
    rounded = [row_curve(sweep.edge.kind, row).toShape() for sweep, row in zip(pad.sweeps[0], side.caps[0])]
    rest = [w for w in cap.Wires if not w.isSame(wire)]
    if outer:
        loops = [rounded] + [list(w.Edges) for w in rest]
    else:
        loops = [list(cap.OuterWire.Edges), rounded] + [list(w.Edges) for w in rest if not w.isSame(cap.OuterWire)]
    faces.append(cap_face(loops))
    for face in faces:
        face.Placement = frame.multiply(face.Placement)
    section = side.section
    chain.polygon_sizes = (section.polygon_size, section.polygon_size_out)
    change = -(section.area * loop.length() - section.moment * loop.turning)
    return faces, {chain.cap, *walls}, change
