"""``fillet_sketch``: write G2 Euler fillets into a sketch, like the Sketcher's own fillet.

The lines are trimmed in place (their geometry indices are kept), each
corner's fillet is added as one B-spline geometry and joined to the lines
(and, across a line two fillets consume, to each other) by coincident
constraints.  A Bezier-method fillet is written as its two degree-n
halves joined into one clamped B-spline of degree n: the 2n + 1 poles of
the halves (their shared pole once), knots 0, 1, 2 with multiplicities
n + 1, n, n + 1.  The representation is exact; the knot at the join is C0
by its multiplicity, the curve is G2 there by the halves' construction,
and the poles next to the join are tied to nothing, so the solver leaves
them, and the join's tangent, in place on edits.  (The EulerFillet
feature keeps one single-span B-spline per half in its shape.)

The joints are held through the control polygons: at each end that
meets a line, the fillet's poles 1 and 2 carry construction circles (tied
by the Sketcher's internal alignment, as its B-spline tool does) kept on
that line.  Three collinear poles at a clamped end give the line's tangent
and zero curvature, so the joints stay tangent and curvature-continuous
(G2) through later dimension edits and drags; what an edit does not keep
is the fillet's Euler shape inside (its free poles stay where they were).
At an end on an arc, a construction leg from the joint to pole 1 is tied
tangent to the arc and keeps its length, and pole 2's height h over the
leg is held so that the end curvature c h / |P1 - P0|^2 is the arc's: on
a circle through construction lines to its centre that make h follow the
radius, on an ellipse at its written value (see ``_hold_curve_joints``).  At an end on a
B-spline the joint is kept on the line through the neighbour's and the
fillet's first inner poles (G1).  The same constraints hold on FreeCAD
0.20, 1.0 and 1.1 (0.20's endpoint "Tangent" to a B-spline turns
conflicting after an edit, and no version has a curvature constraint).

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
from freecad_euler.app.errors import SketchRejectedError
from freecad_euler.app.fillet_feature import report
from freecad_euler.app.fillet_options import fillet_options
from freecad_euler.app.part_curves import segment_curve, to_vectors
from freecad_euler.app.polyline_source import empty_shape_message, object_label
from freecad_euler.app.profile import profile_from_shape
from freecad_euler.app.profile_fillet import round_profile
from freecad_euler.core.curves.bezier import elevate_degree
from freecad_euler.core.curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from freecad_euler.core.errors import InputError, NoSolutionError
from freecad_euler.core.curves.segments import SegmentKind

UNDEF = -2000           # Sketcher's GeoUndef
START, END, MID = 1, 2, 3        # Sketcher point positions (MID: a circle's centre)
LENGTH_TYPES = ("Distance", "DistanceX", "DistanceY")
TRANSACTION = "Euler fillet"
#: Bezier halves are written at least at this degree (exact degree elevation), so that
#: the poles held on the lines (1, 2 and their mirror images) are not among the poles
#: that set the curvature at the join of the halves (n - 2 ... n + 2).
HELD_DEGREE = 5


@dataclass
class SketchFillet:
    """What ``fillet_sketch`` wrote: the core result, the degree per rounded corner and
    the new geometry indices (fillet: one B-spline per rounded corner, in corner order --
    for the Bezier method its two halves joined at knot 1; construction: consumed lines
    and extent copies; control: the pole circles and, on curved neighbours, the construction
    lines that hold the joints)."""

    result: object
    degrees: list
    fillet_geometry: list = field(default_factory=list)
    construction_geometry: list = field(default_factory=list)
    control_geometry: list = field(default_factory=list)


@dataclass
class _Corner:
    vertex: int
    line_in: int
    pos_in: int
    line_out: int
    pos_out: int
    segments: list
    wire: object = None
    edge_in: int = 0
    edge_out: int = 0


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


def _midpoint(edge):
    """The point halfway along a ``Part.Edge``."""
    return np.array(tuple(edge.valueAt(edge.getParameterByLength(0.5 * edge.Length))))[:2]


def _sketch_profile(sketch):
    """Sketch -> (profile, owner geometry per edge of each wire, True where the geometry runs
    along the edge).  The profile's edges are the sketch's normal geometry: lines, arcs,
    ellipse arcs, B-splines, circles; each edge's owner is the geometry with the same midpoint."""
    label = object_label(sketch)
    geometry = sketch.Geometry
    normal = [index for index, geo in enumerate(geometry)
              if not (sketch.getConstruction(index) or isinstance(geo, Part.Point))]
    if not normal:
        raise InputError(empty_shape_message(sketch, label), argument="sketch")
    shapes = [geometry[i].toShape() for i in normal]
    profile = profile_from_shape(Part.Compound(shapes), label)
    midpoints = np.array([_midpoint(e) for e in shapes])
    owners, forward = [], []
    for wire in profile.wires:
        if wire.loop is not None:
            owners.append([normal[int(np.argmin(np.linalg.norm(midpoints - _midpoint(wire.loop), axis=1)))]])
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
        owners.append([normal[i] for i in owner_local.tolist()])
        forward.append(runs.tolist())
    return profile, owners, forward


def sketch_profile(sketch):
    """The sketch's ``Profile``, its corners numbered as ``fillet_sketch`` numbers them."""
    return _sketch_profile(sketch)[0]


def _corners(result, owners, forward):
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
            corners.append(_Corner(wire.first + vertex, wire_owners[k_in], END if wire_forward[k_in] else START,
                                   wire_owners[k_out], START if wire_forward[k_out] else END,
                                   by_corner[vertex], wire, k_in, k_out))
    return corners


def _curve_cuts(result, corners):
    """{(geometry, end): parameter} where a fillet next to a curved edge trims it: the
    curve's parameter at the setback (arc length from the corner along it: L_in on the
    incoming neighbour, L_out on the outgoing one)."""
    cuts = {}
    for corner in corners:
        record = result.corners[corner.vertex]
        curves = corner.wire.curves
        if corner.edge_in in curves:
            curve = curves[corner.edge_in]
            cuts[(corner.line_in, corner.pos_in)] = curve.parameter(curve.length - record.setback)
        if corner.edge_out in curves:
            curve = curves[corner.edge_out]
            cuts[(corner.line_out, corner.pos_out)] = curve.parameter(record.setback_out)
    return cuts


def trimmed_curve(geo, cuts):
    """A copy of sketch curve ``geo`` cut at {end (START / END): parameter}: the same circle,
    ellipse or B-spline, on the shorter parameter range."""
    first = cuts.get(START, geo.FirstParameter)
    last = cuts.get(END, geo.LastParameter)
    curve = geo.copy()
    if isinstance(curve, Part.BSplineCurve):
        curve.segment(first, last)
    else:
        curve.setParameterRange(first, last)
    return curve


def _vector(point):
    return FreeCAD.Vector(float(point[0]), float(point[1]), 0.0)


def corner_curve(segments):
    """A corner's fillet as one ``Part.BSplineCurve``: the B-spline method's cubic as it
    is; the two degree-n Bezier halves joined exactly into one clamped B-spline of
    degree n with 2n + 1 poles and knots 0, 1, 2 of multiplicities n + 1, n, n + 1
    (the join at parameter 1), raised to degree HELD_DEGREE where n is lower.  Halves of
    different degrees (an asymmetric corner) are joined at the higher one."""
    if len(segments) == 1:
        return segment_curve(segments[0])
    first, second = segments
    if first.kind != SegmentKind.BEZIER or second.kind != SegmentKind.BEZIER:
        raise TypeError("a corner of two segments must be two Bezier halves")
    n = int(max(first.degree, second.degree))   # an asymmetric corner's lower half is elevated to n
    poles = to_vectors(np.vstack([elevate_degree(first.poles, n), elevate_degree(second.poles, n)[1:]]))
    curve = Part.BSplineCurve()
    curve.buildFromPolesMultsKnots(poles, [n + 1, n, n + 1], [0.0, 1.0, 2.0], False, n)
    if n < HELD_DEGREE:
        curve.increaseDegree(HELD_DEGREE)
    return curve


class _Plan:
    """The complete change to a sketch, computed without touching it."""

    def __init__(self, sketch, corners, hold_joints=True, cuts=None):
        self.hold_joints = hold_joints
        self.cuts = cuts or {}     # (curve, end) -> parameter where a fillet trims a curved edge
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
        self.held = set()          # (line, end) held at its setback from the corner
        self.held_ends = set()     # (fillet geometry, end) of those joints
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
                raise SketchRejectedError(f"line {constraint.First} is blocked and cannot be trimmed",
                                          context=object_label(sketch))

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
        if c.Type == "Equal":      # an Equal radius of a trimmed arc stays valid on it
            lines |= {geo for geo in (c.First, c.Second)
                      if geo in self.trimmed and isinstance(self.originals[geo], Part.LineSegment)}
        return lines

    def build(self):
        """-> (trimmed geometry, fillet curves, extent copies, constraints,
        {corner: fillet geometry index}, construction geometry indices)."""
        geometry = self.geometry
        for (line, pos), point in self.moved.items():
            if line in self.trimmed and (line, pos) not in self.cuts:
                if pos == START:
                    geometry[line].StartPoint = _vector(point)
                else:
                    geometry[line].EndPoint = _vector(point)
        for curve in {geo for geo, _ in self.cuts}:
            geometry[curve] = trimmed_curve(geometry[curve], {pos: u for (geo, pos), u in self.cuts.items()
                                                              if geo == curve})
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
        if extent_lines:
            extent_lines |= self._unanchored_corner_lines(extent_lines)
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
        constraints += self._setbacks(extents)
        constraints += self._fillet_joints(fillet_index)
        construction = sorted(self.consumed) + list(extents.values())
        return geometry, fillets, extent_geometry, constraints, fillet_index, construction

    def _unanchored_corner_lines(self, extent_lines):
        """In a sketch whose dimensions keep construction copies of some lines: one line of
        each corner that would have no untrimmed stand-in, so that every corner's joints can
        be held at their setbacks (a corner left free lets an edit slide its joints past
        the fillet's first control points)."""
        lines = set()
        for corner in self.corners:
            sides = (corner.line_in, corner.line_out)
            if any(line in extent_lines | lines or line in self.consumed for line in sides):
                continue
            line = next((line for line in sides if line in self.trimmed and (line, START) not in self.cuts
                         and (line, END) not in self.cuts and isinstance(self.originals[line], Part.LineSegment)),
                        None)
            if line is not None:
                lines.add(line)
        return lines

    def _extent_ties(self, extents):
        ties = []
        for line, extent in extents.items():
            if isinstance(self.originals[line], Part.ArcOfCircle):    # the copy stays on the arc's circle
                ties += [Sketcher.Constraint("Coincident", extent, MID, line, MID),
                         Sketcher.Constraint("Equal", extent, line)]
                continue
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

    def _reaches_corner(self, geo):
        """Whether (the extension of) ``geo`` passes through its corners: lines, circles and
        ellipses do; a trimmed B-spline ends short of them."""
        return not isinstance(self.originals[geo], Part.BSplineCurve)

    def _corner_relations(self, extents):
        """Keep each corner point of an extent copy or consumed line on the other line (or
        circle, ellipse; next to a B-spline the copy's corner end is left free)."""
        relations = []
        for corner in self.corners:
            a = self._stand_in(corner.line_in, extents)
            b = self._stand_in(corner.line_out, extents)
            if a is not None and b is not None:
                relations.append(Sketcher.Constraint("Coincident", a, corner.pos_in, b, corner.pos_out))
            elif a is not None and self._reaches_corner(corner.line_out):
                relations.append(Sketcher.Constraint("PointOnObject", a, corner.pos_in, corner.line_out))
            elif b is not None and self._reaches_corner(corner.line_in):
                relations.append(Sketcher.Constraint("PointOnObject", b, corner.pos_out, corner.line_in))
        return relations

    def _setbacks(self, extents):
        """Each joint on a trimmed line held at its setback from the corner (a distance from
        the corner point of an untrimmed stand-in, where the corner has one), so that a
        dimension edit cannot slide the joints along their lines and shrink a short piece
        of line between two fillets away."""
        holds = []
        for corner in self.corners:
            stand_ins = [(self._stand_in(corner.line_in, extents), corner.pos_in),
                         (self._stand_in(corner.line_out, extents), corner.pos_out)]
            anchor = next(((geo, pos) for geo, pos in stand_ins if geo is not None), None)
            if anchor is None:
                continue
            for line, pos in ((corner.line_in, corner.pos_in), (corner.line_out, corner.pos_out)):
                if line in self.trimmed and (line, pos) not in self.cuts:
                    original = self.originals[line]
                    end = original.StartPoint if pos == START else original.EndPoint
                    setback = float(np.linalg.norm(self._end_point(line, pos) - np.array(tuple(end)[:2])))
                    holds.append(Sketcher.Constraint("Distance", line, pos, *anchor, setback))
                    self.held.add((line, pos))
        return holds

    def _fillet_joints(self, fillet_index):
        joints = []
        ends_on_line = {}
        for corner in self.corners:
            fillet = fillet_index[corner.vertex]
            for line, pos, geo, geo_pos in ((corner.line_in, corner.pos_in, fillet, START),
                                            (corner.line_out, corner.pos_out, fillet, END)):
                self.joints.append((geo, geo_pos, line))
                if (line, pos) in self.held:
                    self.held_ends.add((geo, geo_pos))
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
    geometry, fillets, extents, constraints, fillet_index, construction = plan.build()
    sketch.Constraints = []
    sketch.Geometry = geometry + fillets + extents
    for index in construction:
        if not sketch.getConstruction(index):
            sketch.toggleConstruction(index)
    sketch.Constraints = constraints
    on_curves = [joint for joint in plan.joints if (joint[2], START) in plan.cuts or (joint[2], END) in plan.cuts]
    on_lines = [joint for joint in plan.joints if joint not in on_curves]
    control = (_hold_joints(sketch, on_lines, plan.held_ends) + _hold_curve_joints(sketch, on_curves)
               if plan.hold_joints else [])
    return fillet_index, construction, control


def _pole_circle(curve, geo, index, circle):
    """A construction circle on pole ``index`` of B-spline ``curve`` (sketch geometry ``geo``)
    and its internal alignment, as the Sketcher's B-spline tool ties them (its radius is
    the pole's weight); ``circle`` is the index the circle will get."""
    return (Part.Circle(curve.getPoles()[index], FreeCAD.Vector(0, 0, 1), curve.getWeights()[index]),
            Sketcher.Constraint("InternalAlignment:Sketcher::BSplineControlPoint", circle, MID, geo, index))


def _add_control(sketch, added, constraints):
    """Add construction ``added`` and ``constraints`` in one call each -> the new indices."""
    first = len(sketch.Geometry)
    if added:
        sketch.addGeometry(added, True)
        sketch.addConstraint(constraints)
    return list(range(first, first + len(added)))


def _hold_joints(sketch, joints, held=()):
    """G2 at the line joints: each fillet's first three poles (and its last three) on the
    line it leaves along.  Pole 0 is the joint itself (coincident); poles 1 and 2 get a
    construction circle tied to them by the Sketcher's internal alignment, as its
    B-spline tool does, and a point-on-line constraint.  With the three poles collinear
    along the line, the B-spline's end tangent is the line's and its end curvature is 0,
    whatever the solver does to the rest of the sketch.  At the ``held`` ends (joints held
    at their setback) poles 1 and 2 also keep their distances from the joint, so that the
    joint cannot pass them (a cusp) when an edit moves the corner."""
    geometry = sketch.Geometry
    first = len(geometry)
    added, constraints = [], []
    for geo, pos, line in joints:
        poles = geometry[geo].getPoles()
        inner = (1, 2) if pos == START else (len(poles) - 2, len(poles) - 3)
        for index in inner:
            circle = first + len(added)
            shape, alignment = _pole_circle(geometry[geo], geo, index, circle)
            added.append(shape)
            constraints += [alignment, Sketcher.Constraint("PointOnObject", circle, MID, line)]
            if (geo, pos) in held:
                leg = (poles[index] - (poles[0] if pos == START else poles[-1])).Length
                constraints.append(Sketcher.Constraint("Distance", circle, MID, geo, pos, leg))
    return _add_control(sketch, added, constraints)


#: Curves a construction line can be tied tangent to (edge to edge) on every FreeCAD version.
TANGENT_CURVES = (Part.ArcOfCircle, Part.ArcOfEllipse)


def end_curvature_factor(curve, pos):
    """c of kappa_0 = c h / |P1 - P0|^2 at end ``pos`` of clamped B-spline ``curve``:
    (p - 1) / p * (u_{p+1} - a) / (u_{p+2} - a) at the start (a = u_p), mirrored at the end."""
    p = curve.Degree
    full = [k for k, m in zip(curve.getKnots(), curve.getMultiplicities()) for _ in range(m)]
    if pos == END:
        full = [-k for k in reversed(full)]
    return (p - 1) / p * (full[p + 1] - full[p]) / (full[p + 2] - full[p])


def _radius_following(fillet, pos, arc, joint, leg_line, pole_circle, first):
    """Construction lines A (joint P0 -> Y), B (Y -> the arc's centre O) and C (Y -> pole 2)
    with |A| = g = |P1 - P0| / sqrt(c), A perpendicular to B and C parallel to the leg:
    Y lies on the circle over the diameter P0 O at g from P0, so its height over the
    tangent is g^2 / R (Euclid's leg theorem), and C gives pole 2 that height,
    h = |P1 - P0|^2 / (c R), the one with kappa_0 = 1 / R.  Y is put behind the joint so
    that C never shrinks to a point.  ``first`` is A's index -> (lines, constraints)."""
    curve = fillet.geometry
    poles = curve.getPoles()
    pole_1, pole_2 = (poles[1], poles[2]) if pos == START else (poles[-2], poles[-3])
    leg = pole_1 - joint
    g = leg.Length / np.sqrt(end_curvature_factor(curve, pos))
    normal = arc.geometry.Center - joint
    height = g * g / normal.Length
    y = joint + normal * (height / normal.Length) - leg * (np.sqrt(max(g * g - height * height, 0.0)) / leg.Length)
    a, b, c = first, first + 1, first + 2
    lines = [Part.LineSegment(joint, y), Part.LineSegment(y, arc.geometry.Center), Part.LineSegment(y, pole_2)]
    return lines, [Sketcher.Constraint("Coincident", a, START, fillet.index, pos),
                   Sketcher.Constraint("Distance", a, float(g)),
                   Sketcher.Constraint("Coincident", b, START, a, END),
                   Sketcher.Constraint("Coincident", b, END, arc.index, MID),
                   Sketcher.Constraint("Perpendicular", a, b),
                   Sketcher.Constraint("Coincident", c, START, a, END),
                   Sketcher.Constraint("Coincident", c, END, pole_circle, MID),
                   Sketcher.Constraint("Parallel", c, leg_line)]


@dataclass
class _Geo:
    """A sketch geometry and its index."""

    index: int
    geometry: object


def _hold_curve_joints(sketch, joints):
    """The joints on curved neighbours.

    On an arc (of a circle or an ellipse): the fillet's poles 1 and 2 carry pole circles;
    a construction leg from the joint P0 to pole P1 is tied tangent to the arc (G1) and
    keeps its length |P1 - P0|.  At a clamped end of degree p whose first knots are
    a = u_0 = ... = u_p < u_{p+1} <= u_{p+2}, C'(a) = p (P1 - P0) / (u_{p+1} - a) and the
    end curvature is

        kappa_0 = c h / |P1 - P0|^2,  c = (p - 1) / p * (u_{p+1} - a) / (u_{p+2} - a),

    with h the height of P2 over the leg: c = (p - 1) / p for the Bezier method's joined
    halves (knots 0, 1, 2 of multiplicities p + 1, p, p + 1), 1 / 3 for the B-spline
    method's cubic (uniform knots at its ends).  On a circle h follows the radius,
    h = |P1 - P0|^2 / (c R) (``_radius_following``), so the joint stays G2 through any edit
    the construction can follow; on an ellipse h is fixed, which keeps kappa_0 as written
    (the ellipse's while it and the joint's place on it stay).  A fillet of fewer than 6
    poles (pole 2 also held by its other end) gets the G1 leg only.

    On a B-spline neighbour, G1: the neighbour's pole next to the joint and the fillet's
    pole 1 carry pole circles, joined by a construction line that the joint is kept on
    (a clamped B-spline leaves its end along its first control leg)."""
    geometry = sketch.Geometry
    first = len(geometry)
    added, constraints = [], []
    for geo, pos, curve in joints:
        fillet, neighbour = _Geo(geo, geometry[geo]), _Geo(curve, geometry[curve])
        poles = fillet.geometry.getPoles()
        joint = poles[0] if pos == START else poles[-1]
        end = min((START, END), key=lambda p: (sketch.getPoint(curve, p) - joint).Length)
        index_1, index_2 = (1, 2) if pos == START else (len(poles) - 2, len(poles) - 3)
        circle = first + len(added)
        if isinstance(neighbour.geometry, TANGENT_CURVES):
            line = circle + 1
            shape, alignment = _pole_circle(fillet.geometry, geo, index_1, circle)
            added += [shape, Part.LineSegment(joint, poles[index_1])]
            # the end-to-end tangency (an angle condition) also puts the line's start on the joint
            constraints += [alignment, Sketcher.Constraint("Coincident", line, END, circle, MID),
                            Sketcher.Constraint("Tangent", line, START, curve, end)]
            if len(poles) < 6:
                continue
            leg = poles[index_1] - joint
            pole_circle = line + 1
            shape, alignment = _pole_circle(fillet.geometry, geo, index_2, pole_circle)
            added.append(shape)
            constraints += [alignment, Sketcher.Constraint("Distance", line, leg.Length)]
            if isinstance(neighbour.geometry, Part.ArcOfCircle):
                lines, ties = _radius_following(fillet, pos, neighbour, joint, line, pole_circle, pole_circle + 1)
                added += lines
                constraints += ties
            else:
                height = abs(leg.cross(poles[index_2] - joint).z) / leg.Length
                constraints.append(Sketcher.Constraint("Distance", pole_circle, MID, line, height))
        elif isinstance(neighbour.geometry, Part.BSplineCurve) and not neighbour.geometry.isPeriodic():
            other = 1 if end == START else neighbour.geometry.NbPoles - 2
            line = circle + 2
            fillet_circle, fillet_alignment = _pole_circle(fillet.geometry, geo, index_1, circle)
            curve_circle, curve_alignment = _pole_circle(neighbour.geometry, curve, other, circle + 1)
            leg = Part.LineSegment(neighbour.geometry.getPoles()[other], poles[index_1])
            added += [fillet_circle, curve_circle, leg]
            constraints += [fillet_alignment, curve_alignment,
                            Sketcher.Constraint("Coincident", line, START, circle + 1, MID),
                            Sketcher.Constraint("Coincident", line, END, circle, MID),
                            Sketcher.Constraint("PointOnObject", geo, pos, line)]
    return _add_control(sketch, added, constraints)


def fillet_sketch(sketch, *, method="Bezier", size_mode="Setback", size, corners=None, corner_sizes=None,
                  polygon_size=0, max_polygon_size=DEFAULT_MAX_POLYGON_SIZE, hold_joints=True):
    """Round the corners of a sketch in place with G2 Euler fillets, like the Sketcher's own fillet.

    Parameters
    ----------
    sketch : Sketcher::SketchObject
        Every wire of its normal geometry is rounded (construction geometry is ignored,
        circles are kept as they are).
    method, size_mode, size, corners, corner_sizes, polygon_size, max_polygon_size
        As in ``make_fillet`` (corners numbered across the wires, or named ``"Vertex7"`` by
        the sketch's shape).
    hold_joints : bool
        Hold the joints G2 through later edits with constraints on the fillets' poles
        (False: coincident joints only, a smaller system for the solver).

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
    >>> len(done.fillet_geometry), done.degrees
    (4, [5, 5, 5, 5])
    >>> FreeCAD.closeDocument(doc.Name)
    """
    if getattr(sketch, "TypeId", None) != "Sketcher::SketchObject":
        raise InputError(f"{object_label(sketch)}: not a sketch; fillet_sketch rounds a Sketcher sketch",
                         argument="sketch")
    profile, owners, forward = _sketch_profile(sketch)
    options = fillet_options(method=method, size_mode=size_mode, size=size, corners=corners,
                             corner_sizes=corner_sizes, polygon_size=polygon_size, max_polygon_size=max_polygon_size)
    result = round_profile(profile, options)
    report(profile.label, result)
    corner_list = _corners(result, owners, forward)
    if not corner_list:
        raise NoSolutionError("no corner to round (all nearly straight, tangent or refused)",
                              context=object_label(sketch))
    snapshot = _snapshot(sketch)
    try:
        with transaction(sketch.Document, TRANSACTION):
            plan = _Plan(sketch, corner_list, hold_joints, _curve_cuts(result, corner_list))
            fillet_index, construction, control = _apply(sketch, plan)
            sketch.recompute()        # solves; a failure marks the sketch invalid
            if "Invalid" in sketch.State:
                raise SketchRejectedError("the sketch solver rejected the fillets", context=object_label(sketch))
    except Exception:
        if sketch_state(sketch) != state_of(*snapshot):
            _restore(sketch, snapshot)
        raise
    ids = [fillet_index[vertex] for vertex in sorted(fillet_index)]
    degrees = [int(result.corners[vertex].degree) for vertex in sorted(fillet_index)]
    return SketchFillet(result, degrees, ids, construction, control)
