"""``fillet_sketch``: round the corners of a sketch in place with G2 Euler fillets that stay exact.

The sketch keeps its sharp profile for the solver.  Each edge next to a rounded corner
becomes construction geometry -- its *defining edge*, unchanged, with every constraint the
user put on it (the corner's coincidence too) -- and two kinds of geometry are added:
per defining edge the *piece* of it that the sketch shows, per corner the fillet's curve
(one B-spline: the B-spline method's cubic, or the Bezier method's two halves joined exactly,
knots 0, 1, 2).  The added geometry is blocked (``Block`` constraints, kept in the
constraints' virtual space so that they are not drawn): it counts no degree of freedom,
cannot be dragged, and no constraint of the user is changed, moved or added to.  What each
fillet is (its corner, method, size, polygon size) is recorded on the sketch
(``sketch_records``); after every solve the fillets and pieces are laid again from their
corners (``sketch_relay``), so each is the exact Euler fillet of its corner for its size.

The corners are those of the sketch's sharp profile (``sketch_profile``): every wire of its
normal geometry, with each in-sketch Euler fillet's corner sharp; numbered across the wires
as ``make_fillet`` numbers them, named by the vertices of the sketch's shape
(``"Vertex7"``).  A corner rounded again takes its new options.

The change is one undoable transaction; on any error the sketch is restored exactly
(geometry with every construction flag, constraints, records).
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

import Part
import Sketcher

from freecad_euler.app import sketch_relay
from freecad_euler.app.errors import SketchRejectedError
from freecad_euler.app.feature_proxy import transaction
from freecad_euler.app.fillet_feature import report
from freecad_euler.app.fillet_options import fillet_options
from freecad_euler.app.part_curves import joined_curve
from freecad_euler.app.polyline_source import empty_shape_message, object_label
from freecad_euler.app.profile import MATCH_TOLERANCE, Profile, profile_from_shape
from freecad_euler.app.profile_fillet import corner_sizes as sizes_of_corners, round_profile
from freecad_euler.app.sketch_lay import LaidFillet
from freecad_euler.app.sketch_records import (END, NAMES, START, FilletRecord, SketchRecords, read_records,
                                              remove_properties, write_records)
from freecad_euler.core.curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from freecad_euler.core.errors import InputError, NoSolutionError

TRANSACTION = "Euler fillet"
EXTENSION = sketch_relay.EXTENSION


@dataclass
class SketchFillet:
    """What ``fillet_sketch`` did: the core result (``ProfileFillet`` of the sharp profile),
    the degree per rounded corner, and geometry indices: the fillet curve of each rounded
    corner (in corner order), the edges that became defining (construction) edges and the
    pieces of them the sketch now shows (both added by this call)."""

    result: object
    degrees: list
    fillet_geometry: list = field(default_factory=list)
    construction_geometry: list = field(default_factory=list)
    piece_geometry: list = field(default_factory=list)


@dataclass
class _Corner:
    """A rounded corner of the sharp profile: its number, its defining edges and their points
    at it, and its fillet's segments (the core's, for the curve written first)."""

    vertex: int
    edge_in: int
    pos_in: int
    edge_out: int
    pos_out: int
    segments: list
    setbacks: tuple = (0.0, 0.0)


def state_of(facades, constraints):
    """Comparable text of geometry facades (with their construction flags) and constraints."""
    return ([f.Geometry.Content for f in facades] + [[f.Construction for f in facades]],
            [c.Content for c in constraints])


def sketch_state(sketch):
    """Comparable text of a sketch's geometry (with every construction flag) and constraints."""
    return state_of(sketch.GeometryFacadeList, sketch.Constraints)


def _midpoint(edge):
    """The point halfway along a ``Part.Edge``."""
    return np.array(tuple(edge.valueAt(edge.getParameterByLength(0.5 * edge.Length))))[:2]


def _sharp_geometry(sketch, records: SketchRecords) -> list[int]:
    """The geometry of the sharp profile: normal geometry (no points, none of the in-sketch
    fillets' pieces and curves) and the defining edges."""
    derived, defining = records.derived, records.defining
    return [i for i, facade in enumerate(sketch.GeometryFacadeList)
            if i in defining or not (facade.Construction or i in derived or isinstance(facade.Geometry, Part.Point))]


def _shape_names(sketch, profile: Profile) -> None:
    """Name the profile's vertices after the sketch's shape: ``VertexN`` where the shape has a
    vertex at the corner, ``CornerK`` (its number) where it has none (a corner rounded in the
    sketch)."""
    shape = sketch.Shape
    vertices = np.zeros((0, 3))
    if not shape.isNull() and shape.Vertexes:
        inverse = shape.Placement.inverse()
        vertices = np.array([tuple(inverse.multVec(v.Point)) for v in shape.Vertexes])
    points = np.vstack([np.pad(w.points, ((0, 0), (0, 3 - w.points.shape[1]))) for w in profile.wires])
    reach = MATCH_TOLERANCE * (float(np.ptp(points, axis=0).max()) or 1.0)
    for wire in profile.wires:
        names = []
        for k, point in enumerate(np.pad(wire.points, ((0, 0), (0, 3 - wire.points.shape[1])))):
            gaps = np.linalg.norm(vertices - point, axis=1) if len(vertices) else np.array([np.inf])
            nearest = int(np.argmin(gaps))
            names.append(f"Vertex{nearest + 1}" if gaps[nearest] <= reach else f"Corner{wire.first + k}")
        wire.names = names


def _sketch_profile(sketch, records: SketchRecords):
    """Sketch -> (sharp profile, owner geometry per edge of each wire, True where the geometry
    runs along the edge).  Each edge's owner is the geometry with the same midpoint."""
    label = object_label(sketch)
    geometry = sketch.Geometry
    sharp = _sharp_geometry(sketch, records)
    if not sharp:
        raise InputError(empty_shape_message(sketch, label), argument="sketch")
    shapes = [geometry[i].toShape() for i in sharp]
    profile = profile_from_shape(Part.Compound(shapes), label)
    _shape_names(sketch, profile)
    midpoints = np.array([_midpoint(e) for e in shapes])
    owners, forward = [], []
    for wire in profile.wires:
        if wire.loop is not None:
            owners.append([sharp[int(np.argmin(np.linalg.norm(midpoints - _midpoint(wire.loop), axis=1)))]])
            forward.append([True])
            continue
        pts = wire.points[:, :2]
        count = len(pts) if wire.closed else len(pts) - 1
        edge_ends = np.roll(pts, -1, axis=0)[:count]
        mids = np.array([wire.curves[k].frame(0.5 * wire.curves[k].length)[0] if k in wire.curves
                         else 0.5 * (pts[k] + edge_ends[k]) for k in range(count)])
        gaps = np.linalg.norm(mids[:, None, :] - midpoints[None, :, :], axis=2)
        owner_local = np.argmin(gaps, axis=1)
        starts = np.array([tuple(shapes[i].valueAt(shapes[i].FirstParameter))[:2] for i in owner_local])
        ends = np.array([tuple(shapes[i].valueAt(shapes[i].LastParameter))[:2] for i in owner_local])
        runs = np.linalg.norm(starts - pts[:count], axis=1) <= np.linalg.norm(ends - pts[:count], axis=1)
        owners.append([sharp[i] for i in owner_local.tolist()])
        forward.append(runs.tolist())
    return profile, owners, forward


def sketch_profile(sketch) -> Profile:
    """The sketch's sharp ``Profile`` (each in-sketch Euler fillet's corner sharp), its corners
    numbered as ``fillet_sketch`` numbers them."""
    return _sketch_profile(sketch, read_records(sketch))[0]


def _corners(result, owners, forward) -> list[_Corner]:
    """The rounded corners of every wire, with the geometry and end each of its edges is."""
    corners = []
    for wire, path, wire_owners, wire_forward in zip(result.profile.wires, result.paths, owners, forward):
        if path is None:
            continue
        m = len(wire.points)
        by_corner = {}
        for segment in path.segments:
            if getattr(segment, "kind", None) is not None and segment.corner is not None:
                by_corner.setdefault(segment.corner, []).append(segment)
        for vertex in sorted(by_corner):
            k_in, k_out = (vertex - 1) % m, vertex
            record = result.corners[wire.first + vertex]
            corners.append(_Corner(wire.first + vertex, wire_owners[k_in], END if wire_forward[k_in] else START,
                                   wire_owners[k_out], START if wire_forward[k_out] else END, by_corner[vertex],
                                   (record.setback, record.setback_out)))
    return corners


def _bare(curve):
    """A copy of a sketch curve without its Sketcher extension (a new geometry gets its own)."""
    copy = curve.copy()
    if copy.hasExtensionOfType(EXTENSION):
        copy.deleteExtensionOfType(EXTENSION)
    return copy


class _Plan:
    """The complete change to a sketch, computed without touching it: the records after the
    call, the edges that become defining, and the pieces and fillet curves to add (curves as
    first written; every solve lays them again).  They are added in path order (each corner's
    fillet between the pieces of its edges): the Sketcher joins a sketch's edges into wires by
    looking for the next edge from the start of the list, which is then at its start."""

    def __init__(self, sketch, records: SketchRecords, corners: list[_Corner], options, per_corner) -> None:
        geometry = sketch.Geometry
        self.first = len(geometry)
        self.records = SketchRecords(list(records.fillets), dict(records.pieces))
        at = {frozenset(f.ends): k for k, f in enumerate(self.records.fillets)}
        self.defining = []             # edges that become defining edges
        self.added = []                # (kind, key, curve): pieces (key: edge), fillets (key: corner)
        self.fillet_index = {}
        self.setbacks = {}
        for corner in corners:
            self._piece(corner.edge_in, geometry)
            entry = per_corner.get(corner.vertex, options.size)
            size, size_out = (entry if isinstance(entry, tuple) else (entry, entry))
            record = FilletRecord(corner.edge_in, corner.pos_in, corner.edge_out, corner.pos_out, -1,
                                  options.method.value, options.size_kind.enum_value, float(size), float(size_out),
                                  int(options.polygon_size or 0), int(options.max_polygon_size))
            existing = at.get(frozenset(record.ends))
            if existing is not None:
                record = replace(record, geometry=self.records.fillets[existing].geometry)
                self.records.fillets[existing] = record
            else:
                record = replace(record, geometry=self.first + len(self.added))
                self.records.fillets.append(record)
                self.added.append(("fillet", corner.vertex, joined_curve(corner.segments)))
            self.fillet_index[corner.vertex] = record.geometry
            self.setbacks[corner.vertex] = corner.setbacks
            self._piece(corner.edge_out, geometry)
        index = {f.geometry: k for k, f in enumerate(self.records.fillets)}
        #: {fillet index: LaidFillet} of the corners as the profile's rounding gave them (the
        #: first laying takes them instead of rounding the corners again)
        self.known = {index[self.fillet_index[c.vertex]]: LaidFillet.of(c.segments, self.setbacks[c.vertex])
                      for c in corners}

    def _piece(self, edge: int, geometry: list) -> None:
        """Make ``edge`` a defining edge with a piece, unless it is one."""
        if edge not in self.records.pieces:
            self.defining.append(edge)
            self.records.pieces[edge] = self.first + len(self.added)
            self.added.append(("piece", edge, _bare(geometry[edge])))


def _apply(sketch, plan: _Plan) -> None:
    """Write the plan: the records, the pieces and curves added in one call, their Block
    constraints in one call (in the virtual space).  The first laying -- the pieces trimmed, the
    defining edges made construction geometry, in one write that keeps every other geometry's
    construction flag -- is made by the relay when ``addGeometry`` changes the geometry: inside
    that Sketcher operation the write is cheap (written from outside one, FreeCAD 1.x sets its
    solver up again).  It takes the fillets as the profile's rounding gave them."""
    relay = sketch_relay.RELAY
    key = sketch_relay._key(sketch)
    with relay.writing(sketch):
        write_records(sketch, plan.records)
    relay.pending[key] = plan.known
    try:
        if plan.added:
            sketch.addGeometry([curve for _, _, curve in plan.added], False)
    finally:
        known = relay.pending.pop(key, None)
    with relay.writing(sketch):
        if plan.added:
            count = len(sketch.Constraints)
            sketch.addConstraint([Sketcher.Constraint("Block", plan.first + k) for k in range(len(plan.added))])
            sketch.setVirtualSpace(list(range(count, count + len(plan.added))), True)
    if known is not None:          # nothing added (corners rounded again), or the relay did not run
        relay.relay(sketch, force=True, known=known)


#: What the Sketcher's ``solve()`` returns where it fails (SketchObject::solve).
SOLVE_CODES = {-1: "the solver does not converge", -2: "redundant constraints", -3: "conflicting constraints",
               -4: "over-constrained", -5: "malformed constraints"}


def _own_solve(sketch, snapshot) -> int:
    """What ``solve()`` returns for the sketch as it was (``snapshot``), which the solver rejected
    with the fillets: nonzero where it does not solve on its own (saved unsolved, or needing
    what it no longer has); the sketch is then restored again (the solve may move it)."""
    code = sketch.solve()
    if code != 0 and sketch_state(sketch) != state_of(*snapshot[:2]):
        _restore(sketch, snapshot)
    return code


def _snapshot(sketch):
    return sketch.GeometryFacadeList, list(sketch.Constraints), {n: list(getattr(sketch, n)) for n in NAMES
                                                                 if hasattr(sketch, n)}


def _restore(sketch, snapshot) -> None:
    facades, constraints, records = snapshot
    sketch.Constraints = []
    sketch.GeometryFacadeList = facades
    sketch.Constraints = constraints
    remove_properties(sketch, [n for n in NAMES if n not in records])
    for name, value in records.items():
        setattr(sketch, name, value)


def fillet_sketch(sketch, *, method="Bezier", size_mode="Setback", size, corners=None, corner_sizes=None,
                  polygon_size=0, max_polygon_size=DEFAULT_MAX_POLYGON_SIZE, hold_joints=True):
    """Round the corners of a sketch in place with G2 Euler fillets that stay exact through edits.

    Parameters
    ----------
    sketch : Sketcher::SketchObject
        Every wire of its sharp profile is rounded (construction geometry is ignored, circles
        are kept as they are).
    method, size_mode, size, corners, corner_sizes, polygon_size, max_polygon_size
        As in ``make_fillet`` (corners numbered across the wires of the sharp profile, or
        named ``"Vertex7"`` by the sketch's shape).  A corner already rounded in the sketch
        takes the new options.
    hold_joints : bool
        Accepted for older scripts; it has no effect.  (It used to choose between constraints
        on the fillets' control points and coincident joints only; the fillets are now laid
        again, exact and G2, after every solve.)

    Returns
    -------
    SketchFillet

    Raises
    ------
    InputError, NoSolutionError
        For a sketch that has nothing to round or sizes that do not fit; the sketch is then
        left exactly as it was.

    Examples
    --------
    >>> import FreeCAD, Part, Sketcher, freecad_euler
    >>> doc = FreeCAD.newDocument("FilletSketchExample")
    >>> sketch = doc.addObject("Sketcher::SketchObject", "Sketch")
    >>> corners = [FreeCAD.Vector(*p) for p in ((0, 0, 0), (20, 0, 0), (20, 12, 0), (0, 12, 0))]
    >>> lines = [Part.LineSegment(a, b) for a, b in zip(corners, corners[1:] + corners[:1])]
    >>> _ = sketch.addGeometry(lines)
    >>> _ = sketch.addConstraint([Sketcher.Constraint("Coincident", i, 2, (i + 1) % 4, 1) for i in range(4)])
    >>> done = freecad_euler.fillet_sketch(sketch, size=2.0)
    >>> done.fillet_geometry, done.piece_geometry, done.degrees, done.construction_geometry
    ([5, 7, 9, 11], [4, 6, 8, 10], [5, 5, 5, 5], [0, 1, 2, 3])
    >>> FreeCAD.closeDocument(doc.Name)
    """
    del hold_joints                 # no effect (docstring)
    if getattr(sketch, "TypeId", None) != "Sketcher::SketchObject":
        raise InputError(f"{object_label(sketch)}: not a sketch; fillet_sketch rounds a Sketcher sketch",
                         argument="sketch")
    relay = sketch_relay.install()
    records = read_records(sketch)
    if "Touched" in sketch.State or sketch.Shape.isNull():
        sketch.recompute()          # the shape whose vertices name the corners
    profile, owners, forward = _sketch_profile(sketch, records)
    options = fillet_options(method=method, size_mode=size_mode, size=size, corners=corners,
                             corner_sizes=corner_sizes, polygon_size=polygon_size, max_polygon_size=max_polygon_size)
    result = round_profile(profile, options)
    report(profile.label, result)
    corner_list = _corners(result, owners, forward)
    if not corner_list:
        raise NoSolutionError("no corner to round (all nearly straight, tangent or refused)",
                              context=object_label(sketch))
    plan = _Plan(sketch, records, corner_list, options, sizes_of_corners(profile, options)[1])
    snapshot = _snapshot(sketch)
    try:
        with transaction(sketch.Document, TRANSACTION):
            _apply(sketch, plan)
            sketch.recompute()        # solves and builds the shape; a failure marks the sketch invalid
            if "Invalid" in sketch.State:
                raise SketchRejectedError("the sketch solver rejected the fillets", context=object_label(sketch))
    except Exception as error:
        with relay.writing(sketch):
            if sketch_state(sketch) != state_of(*snapshot[:2]) or records.key() != read_records(sketch).key():
                _restore(sketch, snapshot)
            code = _own_solve(sketch, snapshot) if isinstance(error, SketchRejectedError) else 0
        relay.laid.pop(sketch_relay._key(sketch), None)
        if code != 0:
            raise SketchRejectedError(
                f"the sketch does not solve without the fillets either (solve() returns {code}: "
                f"{SOLVE_CODES.get(code, 'the solver fails')}); fix its constraints, then round it",
                context=object_label(sketch)) from error
        raise
    rounded = sorted(plan.fillet_index)
    degrees = [int(result.corners[vertex].degree) for vertex in rounded]
    pieces = [plan.first + k for k, (kind, _, _) in enumerate(plan.added) if kind == "piece"]
    return SketchFillet(result, degrees, [plan.fillet_index[v] for v in rounded], sorted(plan.defining), pieces)

