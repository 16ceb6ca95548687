"""``fillet_sketch``: write G2 Euler fillets into a sketch, like the Sketcher's own fillet.

The lines are trimmed in place (their geometry indices are kept), each
corner's fillet is added as one B-spline geometry and joined to the lines
(and, across a line two fillets consume, to each other) by coincident
constraints.  A Bezier-method fillet is written as its two degree-n
halves joined into one clamped B-spline of degree n: the 2n + 1 poles of
the halves (their shared pole once), knots 0, 1, 2 with multiplicities
n + 1, n, n + 1.  The representation is exact; the knot at the join is C0
by its multiplicity, the curve is G2 there by the halves' construction
(and stays so on edits, see below).  (The EulerFillet
feature keeps one single-span B-spline per half in its shape.)

Each fillet is held in its corner through its control polygon: every
inner pole carries a construction circle (tied by the Sketcher's internal
alignment, as its B-spline tool does) kept at its distances from the
corner's two lines, and poles 1, 2 (and their mirror images) sit on the
line the fillet leaves along; each joint on a trimmed line keeps its
distance from the other line, with a construction segment along its line
to the corner at a signed angle 0 so that the line piece between two
fillets cannot flip past them.  Distances from two lines are affine
coordinates of the corner, so an edit maps each fillet by the affine map of
its corner (a translation when the corner keeps its angle); affine maps
keep G2 continuity, so the joints stay tangent and curvature-continuous
(three collinear poles at a clamped end: the line's tangent, zero
curvature) and so does the join of Bezier halves.  What an edit that
changes a corner's angle does not keep is the exact Euler shape.  The same
constraints hold on FreeCAD 0.20, 1.0 and 1.1 (0.20's endpoint "Tangent" to
a B-spline turns conflicting after an edit, and no version has a curvature
constraint).  The holding constraints go into the Sketcher's virtual space.

The sketch's other constraints stay valid:

* the coincidence of the two lines at a rounded corner is replaced by the
  fillet's joints;
* a constraint that needs a line's original extent (one on a trimmed end
  point, or a length / Equal on a trimmed line) is moved to a construction
  copy of the original line, which is tied collinear to the trimmed line and
  keeps the corner on the neighbouring line;
* a line that the two fillets at its ends consume completely becomes
  construction geometry, unchanged.

The trimming and the constraint changes are computed before the sketch is
touched; the change is one undoable transaction, and on any error the
sketch is restored exactly.
"""

from dataclasses import dataclass, field

import numpy as np

import FreeCAD
import Part
import Sketcher

from freecad_euler.app.feature_proxy import transaction
from freecad_euler.app.fillet_options import DEFAULT_MAX_POLYGON_SIZE, fillet_points, per_corner
from freecad_euler.app.part_curves import segment_curve, to_vectors
from freecad_euler.app.polyline_source import empty_shape_message, object_label, polyline_from_shape
from freecad_euler.core.errors import EulerFilletError
from freecad_euler.core.segments import SegmentKind

UNDEF = -2000           # Sketcher's GeoUndef
START, END, MID = 1, 2, 3        # Sketcher point positions (MID: a circle's centre)
LENGTH_TYPES = ("Distance", "DistanceX", "DistanceY")
TRANSACTION = "Euler fillet"
#: Bezier halves are written at least at this degree (exact degree elevation), so that
#: the poles held on the lines (1, 2 and their mirror images) are not among the poles
#: that set the curvature at the join of the halves (n - 2 ... n + 2).
HELD_DEGREE = 5
#: pole distances from a line below this fraction of the fillet's length are held on their side
SIGNED_BELOW = 0.1


@dataclass
class SketchFillet:
    """What ``fillet_sketch`` wrote: the core result, the degree per rounded corner and
    the new geometry indices (fillet: one B-spline per rounded corner, in corner order --
    for the Bezier method its two halves joined at knot 1; construction: consumed lines
    and extent copies; control: the pole circles, and the segments that hold poles near
    a line on their side; setback: the segment from each joint on a trimmed line along
    the line to its corner)."""

    result: object
    degrees: list
    fillet_geometry: list = field(default_factory=list)
    construction_geometry: list = field(default_factory=list)
    control_geometry: list = field(default_factory=list)
    setback_geometry: list = field(default_factory=list)


@dataclass
class _Corner:
    vertex: int
    line_in: int
    pos_in: int
    line_out: int
    pos_out: int
    segments: list
    point: np.ndarray          # the corner vertex (x, y)


def _snapshot(sketch):
    return list(sketch.Geometry), list(sketch.Constraints)


def _restore(sketch, snapshot):
    geometry, constraints = snapshot
    sketch.Constraints = []
    sketch.Geometry = geometry
    sketch.Constraints = constraints


def state_of(geometry, constraints):
    """Comparable text of geometry (with its construction flags) and constraints."""
    return [g.Content for g in geometry], [c.Content for c in constraints]


def sketch_state(sketch):
    """Comparable text of a sketch's geometry and constraints."""
    return state_of(sketch.Geometry, sketch.Constraints)


def _polyline_lines(sketch):
    """Sketch -> (polyline, owner line per edge, True where the line starts at the edge start)."""
    label = object_label(sketch)
    geometry = sketch.Geometry
    lines = []
    for index, geo in enumerate(geometry):
        if sketch.getConstruction(index) or isinstance(geo, Part.Point):
            continue
        if not isinstance(geo, Part.LineSegment):
            raise EulerFilletError(
                f"{label}: geometry {index} ({type(geo).__name__}) is not a straight line; "
                "the sketch must be a polyline")
        lines.append(index)
    if not lines:
        raise EulerFilletError(empty_shape_message(sketch, label))
    shape = Part.Compound([geometry[i].toShape() for i in lines])
    polyline = polyline_from_shape(shape, label)
    pts = polyline.points[:, :2]
    starts = np.array([tuple(geometry[i].StartPoint)[:2] for i in lines])
    ends = np.array([tuple(geometry[i].EndPoint)[:2] for i in lines])
    edge_ends = np.roll(pts, -1, axis=0)[: len(lines)]
    mids = 0.5 * (pts[: len(lines)] + edge_ends)
    gaps = np.linalg.norm(mids[:, None, :] - 0.5 * (starts + ends)[None, :, :], axis=2)
    owner_local = np.argmin(gaps, axis=1)
    forward = (np.linalg.norm(starts[owner_local] - pts[: len(lines)], axis=1)
               <= np.linalg.norm(ends[owner_local] - pts[: len(lines)], axis=1))
    owners = [lines[i] for i in owner_local.tolist()]
    return polyline, owners, forward.tolist()


def sketch_polyline(sketch):
    """The sketch's ``Polyline``, its vertices numbered as ``fillet_sketch`` numbers the corners."""
    return _polyline_lines(sketch)[0]


def _corners(result, polyline, owners, forward):
    m = len(polyline.points)
    by_corner = {}
    for segment in result.segments:
        if segment.corner is not None:
            by_corner.setdefault(segment.corner, []).append(segment)
    corners = []
    for vertex in sorted(by_corner):
        k_in, k_out = (vertex - 1) % m, vertex
        corners.append(_Corner(vertex, owners[k_in], END if forward[k_in] else START,
                               owners[k_out], START if forward[k_out] else END,
                               by_corner[vertex], polyline.points[vertex, :2]))
    return corners


def _vector(point):
    return FreeCAD.Vector(float(point[0]), float(point[1]), 0.0)


def corner_curve(segments):
    """A corner's fillet as one ``Part.BSplineCurve``: the B-spline method's cubic as it
    is; the two degree-n Bezier halves joined exactly into one clamped B-spline of
    degree n with 2n + 1 poles and knots 0, 1, 2 of multiplicities n + 1, n, n + 1
    (the join at parameter 1), raised to degree HELD_DEGREE where n is lower."""
    if len(segments) == 1:
        return segment_curve(segments[0])
    first, second = segments
    if first.kind != SegmentKind.BEZIER or second.kind != SegmentKind.BEZIER or first.degree != second.degree:
        raise ValueError("a corner of two segments must be two Bezier halves of one degree")
    n = int(first.degree)
    poles = to_vectors(np.vstack([first.poles, second.poles[1:]]))
    curve = Part.BSplineCurve()
    curve.buildFromPolesMultsKnots(poles, [n + 1, n, n + 1], [0.0, 1.0, 2.0], False, n)
    if n < HELD_DEGREE:
        curve.increaseDegree(HELD_DEGREE)
    return curve


class _Plan:
    """The complete change to a sketch, computed without touching it."""

    def __init__(self, sketch, corners, hold_joints=True):
        self.hold_joints = hold_joints
        self.geometry = list(sketch.Geometry)
        self.originals = list(sketch.Geometry)
        self.constraints = list(sketch.Constraints)
        self.corners = corners
        self.moved = {}            # (line, pos) -> new end point
        self.corner_of = {}        # (line, pos) -> corner
        for corner in corners:
            self.moved[(corner.line_in, corner.pos_in)] = corner.segments[0].poles[0]
            self.moved[(corner.line_out, corner.pos_out)] = corner.segments[-1].poles[-1]
            self.corner_of[(corner.line_in, corner.pos_in)] = corner
            self.corner_of[(corner.line_out, corner.pos_out)] = corner
        self.consumed = self._consumed_lines()
        self.joints = []           # (fillet geometry, end, line it leaves along)
        self.trimmed = {line for line, _ in self.moved} - self.consumed
        self._check_blocks(sketch)

    def _end_point(self, line, pos):
        if (line, pos) in self.moved:
            return np.asarray(self.moved[(line, pos)], dtype=float)[:2]
        geo = self.geometry[line]
        return np.array(tuple(geo.StartPoint if pos == START else geo.EndPoint)[:2])

    def _consumed_lines(self):
        consumed = set()
        for line, _ in self.moved:
            geo = self.geometry[line]
            length = geo.length()
            if np.linalg.norm(self._end_point(line, START) - self._end_point(line, END)) <= 1e-9 * length:
                consumed.add(line)
        return consumed

    def _check_blocks(self, sketch):
        for constraint in self.constraints:
            if constraint.Type == "Block" and constraint.First in self.trimmed | self.consumed:
                raise EulerFilletError(
                    f"{object_label(sketch)}: line {constraint.First} is blocked and cannot be trimmed")

    def _is_corner_joint(self, c):
        if c.Type != "Coincident":
            return False
        a, b = (c.First, c.FirstPos), (c.Second, c.SecondPos)
        return a in self.corner_of and self.corner_of.get(b) is self.corner_of[a]

    def _needs_extent(self, c):
        """Lines of ``c`` whose original extent it refers to."""
        refs = [(c.First, c.FirstPos), (c.Second, c.SecondPos), (c.Third, c.ThirdPos)]
        lines = {geo for geo, pos in refs if (geo, pos) in self.moved and geo in self.trimmed}
        if c.Type in LENGTH_TYPES and c.First in self.trimmed and c.FirstPos == 0 and c.Second == UNDEF:
            lines.add(c.First)
        if c.Type == "Equal":
            lines |= {geo for geo in (c.First, c.Second) if geo in self.trimmed}
        return lines

    def build(self):
        """-> (trimmed geometry, fillet curves, extent copies and setback segments,
        constraints, {corner: fillet geometry index}, construction geometry indices,
        setback segment indices)."""
        geometry = self.geometry
        for (line, pos), point in self.moved.items():
            if line in self.trimmed:
                if pos == START:
                    geometry[line].StartPoint = _vector(point)
                else:
                    geometry[line].EndPoint = _vector(point)
        kept, dependent, extent_lines = [], [], set()
        for c in self.constraints:
            if self._is_corner_joint(c):
                continue
            lines = self._needs_extent(c)
            if lines:
                dependent.append(c)
                extent_lines |= lines
            else:
                kept.append(c)
        first_new = len(geometry)
        fillets, fillet_index = [], {}
        for corner in self.corners:
            fillet_index[corner.vertex] = first_new + len(fillets)
            fillets.append(corner_curve(corner.segments))
        extents = {}
        for line in sorted(extent_lines):
            extents[line] = first_new + len(fillets) + len(extents)
        extent_geometry = [self.originals[line] for line in sorted(extent_lines)]
        constraints = kept
        for c in dependent:
            for slot in ("First", "Second", "Third"):
                if getattr(c, slot) in extents:
                    setattr(c, slot, extents[getattr(c, slot)])
            constraints.append(c)
        constraints += self._extent_ties(extents)
        constraints += self._corner_relations(extents)
        constraints += self._fillet_joints(fillet_index)
        first_setback = first_new + len(fillets) + len(extents)
        setback_geometry, setback_constraints = self._setbacks(first_setback)
        self.first_holding = len(constraints)
        constraints += setback_constraints
        construction = sorted(self.consumed) + list(extents.values())
        setbacks = list(range(first_setback, first_setback + len(setback_geometry)))
        return (geometry, fillets, extent_geometry + setback_geometry, constraints, fillet_index,
                construction, setbacks)

    def _setbacks(self, first):
        """Hold where each fillet meets a trimmed line: the joint at its distance from the
        corner's other line, and a construction segment from the joint along the line to
        the other line, at a signed Angle 0 to the line (it points the line's way, so that
        the line piece left between two fillets cannot flip past them: an edit that leaves
        it no room fails in the solver).  Joints on consumed lines, where two fillets
        meet, stay free.  -> (segments, constraints)"""
        segments, constraints = [], []
        for corner in self.corners:
            for line, pos, other in ((corner.line_in, corner.pos_in, corner.line_out),
                                     (corner.line_out, corner.pos_out, corner.line_in)):
                if line not in self.trimmed:
                    continue
                index = first + len(segments)
                joint = self._end_point(line, pos)
                # along the line: the corner at the same end as the line's end at this corner
                ends = (corner.point, joint) if pos == START else (joint, corner.point)
                segments.append(Part.LineSegment(_vector(ends[0]), _vector(ends[1])))
                constraints += [
                    Sketcher.Constraint("Coincident", index, START + END - pos, line, pos),
                    Sketcher.Constraint("PointOnObject", index, pos, other),
                    Sketcher.Constraint("Angle", line, index, 0.0),
                    Sketcher.Constraint("Distance", line, pos, other,
                                        line_distance(joint, self.originals[other]))]
        return segments, constraints

    def _extent_ties(self, extents):
        ties = []
        for line, extent in extents.items():
            for pos in (START, END):
                if (line, pos) in self.moved:
                    ties.append(Sketcher.Constraint("PointOnObject", line, pos, extent))
                else:
                    ties.append(Sketcher.Constraint("Coincident", extent, pos, line, pos))
        return ties

    def _stand_in(self, line, extents):
        """The untrimmed geometry standing for a line's original extent, if any."""
        if line in extents:
            return extents[line]
        return line if line in self.consumed else None

    def _corner_relations(self, extents):
        """Keep each corner point of an extent copy or consumed line on the other line."""
        relations = []
        for corner in self.corners:
            a = self._stand_in(corner.line_in, extents)
            b = self._stand_in(corner.line_out, extents)
            if a is not None and b is not None:
                relations.append(Sketcher.Constraint("Coincident", a, corner.pos_in, b, corner.pos_out))
            elif a is not None:
                relations.append(Sketcher.Constraint("PointOnObject", a, corner.pos_in, corner.line_out))
            elif b is not None:
                relations.append(Sketcher.Constraint("PointOnObject", b, corner.pos_out, corner.line_in))
        return relations

    def _fillet_joints(self, fillet_index):
        joints = []
        ends_on_line = {}
        for corner in self.corners:
            fillet = fillet_index[corner.vertex]
            for line, pos, geo, geo_pos in ((corner.line_in, corner.pos_in, fillet, START),
                                            (corner.line_out, corner.pos_out, fillet, END)):
                self.joints.append((geo, geo_pos, line))
                if line in self.consumed:
                    ends_on_line.setdefault(line, []).append((geo, geo_pos))
                else:
                    pair = (line, pos, geo, geo_pos) if geo_pos == START else (geo, geo_pos, line, pos)
                    joints.append(Sketcher.Constraint("Coincident", *pair))
        for line, ends in ends_on_line.items():
            if len(ends) == 1:     # the end line of an open polyline: the fillet reaches its end
                (geo, geo_pos), = ends
                free = END if (line, START) in self.moved else START
                joints.append(Sketcher.Constraint("Coincident", geo, geo_pos, line, free))
                continue
            (g1, p1), (g2, p2) = sorted(ends, key=lambda end: end[1] == START)
            joints.append(Sketcher.Constraint("Coincident", g1, p1, g2, p2))
            joints.append(Sketcher.Constraint("PointOnObject", g1, p1, line))
        return joints


def _apply(sketch, plan):
    geometry, fillets, extras, constraints, fillet_index, construction, setbacks = plan.build()
    sketch.Constraints = []
    sketch.Geometry = geometry + fillets + extras
    for index in construction + setbacks:
        if not sketch.getConstruction(index):
            sketch.toggleConstruction(index)
    sketch.Constraints = constraints
    control = _hold_poles(sketch, plan.joints) if plan.hold_joints else []
    # the holding constraints in the virtual space: dozens of datum labels would hide the sketch
    sketch.setVirtualSpace(list(range(plan.first_holding, len(sketch.Constraints))), True)
    return fillet_index, construction, setbacks, control


def line_distance(point, line):
    """Distance of a point (x, y) from the infinite line through a ``Part.LineSegment``."""
    a = np.array(tuple(line.StartPoint)[:2])
    d = np.array(tuple(line.EndPoint)[:2]) - a
    p = np.asarray(point, dtype=float)[:2] - a
    return float(abs(d[0] * p[1] - d[1] * p[0]) / np.linalg.norm(d))


def _foot(point, line):
    """The foot of the perpendicular from a point onto a ``Part.LineSegment``'s line."""
    a, b = line.StartPoint, line.EndPoint
    d = b - a
    return a + d * ((FreeCAD.Vector(point) - a).dot(d) / d.dot(d))


def _offset_segment(point, line):
    return Part.LineSegment(_foot(point, line), FreeCAD.Vector(point))


def _signed_distance(segment, circle, line, line_geometry, point):
    """A pole circle's centre at its distance from a line, on its side: a construction
    segment from the line to the centre, at a signed Angle of +-90 degrees to the line and
    of that length.  (The Sketcher's point-to-line Distance has no side, and the solver
    may mirror a pole close to a line across it.)"""
    d = line_geometry.EndPoint - line_geometry.StartPoint
    offset = FreeCAD.Vector(point) - _foot(point, line_geometry)
    side = 1.0 if d.x * offset.y - d.y * offset.x > 0 else -1.0
    return [Sketcher.Constraint("Coincident", segment, END, circle, MID),
            Sketcher.Constraint("PointOnObject", segment, START, line),
            Sketcher.Constraint("Angle", line, segment, side * np.pi / 2),
            Sketcher.Constraint("Distance", segment, offset.Length)]


def _hold_poles(sketch, joints):
    """Each fillet held in its corner by its control polygon.  Every inner pole gets a
    construction circle tied to it by the Sketcher's internal alignment (as its B-spline
    tool does) and keeps its distances from the corner's two lines; the poles 1, 2 next to
    each end (and their mirror images) sit on the line the fillet leaves along.

    Distances from two lines are affine coordinates of the corner: an edit moves each
    fillet by the affine map that takes the old corner to the new one (a translation
    with the corner when its angle stays), and affine maps keep G2 continuity, so the
    fillet stays G2 inside (where Bezier halves meet) and, with three poles on each line,
    at its joints: the line's tangent and zero curvature, whatever the solver does to
    the rest of the sketch.  A distance below ``1e-9`` of the fillet's size is held as a
    point on that line instead, one below ``SIGNED_BELOW`` of it on its side of the line
    (``_signed_distance``).  -> indices of the added construction geometry."""
    geometry = sketch.Geometry
    first = len(geometry)
    lines = {}
    for geo, pos, line in joints:
        lines.setdefault(geo, {})[pos] = line
    added, constraints = [], []
    for geo, ends in lines.items():
        poles = geometry[geo].getPoles()
        weights = geometry[geo].getWeights()
        count = len(poles)
        on_line = {1: ends[START], 2: ends[START], count - 2: ends[END], count - 3: ends[END]}
        size = geometry[geo].length()
        for index in range(1, count - 1):
            circle = first + len(added)
            # the Sketcher ties a pole circle's radius to the pole's weight
            added.append(Part.Circle(poles[index], FreeCAD.Vector(0, 0, 1), weights[index]))
            constraints.append(Sketcher.Constraint("InternalAlignment:Sketcher::BSplineControlPoint",
                                                   circle, MID, geo, index))
            for line in (ends[START], ends[END]):
                distance = line_distance(tuple(poles[index]), geometry[line])
                if on_line.get(index) == line or distance <= 1e-9 * size:
                    constraints.append(Sketcher.Constraint("PointOnObject", circle, MID, line))
                elif distance >= SIGNED_BELOW * size:
                    constraints.append(Sketcher.Constraint("Distance", circle, MID, line, distance))
                else:
                    offset = first + len(added)
                    added.append(_offset_segment(poles[index], geometry[line]))
                    constraints += _signed_distance(offset, circle, line, geometry[line], poles[index])
    sketch.addGeometry(added, True)
    sketch.addConstraint(constraints)
    return list(range(first, first + len(added)))


def fillet_sketch(sketch, *, method="Bezier", size_mode="Setback", size, corners=None,
                  polygon_size=0, max_polygon_size=DEFAULT_MAX_POLYGON_SIZE, hold_joints=True):
    """Round the corners of a polyline sketch in place with G2 Euler fillets.

    ``hold_joints=False`` joins the fillets by coincidence only, without the
    pole constraints that keep the joints tangent and curvature-continuous
    when the sketch is edited (a smaller system for the solver).
    Returns a ``SketchFillet``.  Raises ``EulerFilletError`` (a ``ValueError``)
    for a sketch that is not one polyline or sizes that do not fit; the
    sketch is then left exactly as it was.
    """
    if getattr(sketch, "TypeId", None) != "Sketcher::SketchObject":
        raise EulerFilletError(f"{object_label(sketch)}: not a sketch; fillet_sketch rounds a Sketcher sketch")
    polyline, owners, forward = _polyline_lines(sketch)
    result = fillet_points(polyline.points, polyline.closed, method=method, size_mode=size_mode,
                           size=size, corners=corners, polygon_size=polygon_size,
                           max_polygon_size=max_polygon_size)
    corner_list = _corners(result, polyline, owners, forward)
    if not corner_list:
        raise EulerFilletError(f"{object_label(sketch)}: no corner to round (all nearly straight)")
    snapshot = _snapshot(sketch)
    try:
        with transaction(sketch.Document, TRANSACTION):
            fillet_index, construction, setbacks, control = _apply(
                sketch, _Plan(sketch, corner_list, hold_joints))
            sketch.recompute()        # solves; a failure marks the sketch invalid
            if "Invalid" in sketch.State:
                raise EulerFilletError(f"{object_label(sketch)}: the sketch solver rejected the fillets")
    except Exception:
        if sketch_state(sketch) != state_of(*snapshot):
            _restore(sketch, snapshot)
        raise
    ids = [fillet_index[vertex] for vertex in sorted(fillet_index)]
    degrees = [int(d) for d in per_corner(result.degrees)]
    return SketchFillet(result, degrees, ids, construction, control, setbacks)

