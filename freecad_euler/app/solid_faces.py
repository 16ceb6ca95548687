"""The core's surface records -> OpenCASCADE faces, sewn into one checked solid.

A round along a line is the extrusion of the section (``Part.SurfaceOfExtrusion``), along an arc
its revolution about the circle's axis (``Part.SurfaceOfRevolution``): exactly the round of
``core.surfaces.sweep`` (docs/method.md eqs. 33-34), in OpenCASCADE's own analytic sweeps, which its checks and
intersections handle faster than the equal NURBS.  A round along a curve is its fitted ``Patch``
as a ``Part.BSplineSurface`` with the same degrees, knots, poles and weights.  A wall is the
outline edge extruded (a plane, a cylinder or an extrusion surface).  The caps are planar faces
of the rounds' last rows (the outline's offset: lines, arcs, fitted B-splines), the holes' rows
their inner wires.  The faces meet
edge to edge (the rows are shared exactly by construction); ``BRepBuilderAPI_Sewing``
(``Shape.sewShape``) makes the coincident edges one, and the closed shell becomes the solid.
There is no boolean operation, so no intersection of tangent faces.

A solid is returned only if ``isValid()`` holds and OpenCASCADE's BRepCheck (``check()``) finds
nothing, and with ``thorough`` also its boolean argument analyser with the self-intersection test
(``check(True)``: some 10 s on a 40-corner star, against 0.15 s for the rest; the tests run it on
every solid they make); anything else is a ``NoSolutionError`` saying what failed.
"""

import numpy as np

import FreeCAD
import Part

from freecad_euler.app.part_curves import knots_and_mults
from freecad_euler.core.errors import NoSolutionError
from freecad_euler.core.surfaces.outline import EdgeKind
from freecad_euler.core.surfaces.splines import Spline

#: Sewing tolerance, relative to the pad's size: the shared rows coincide to rounding.
SEWING_TOLERANCE = 1e-9


def _vector(point):
    return FreeCAD.Vector(*(float(x) for x in point))


def spline_curve(spline):
    """A core ``Spline`` (3D poles) -> ``Part.BSplineCurve`` (the same NURBS)."""
    knots, mults = knots_and_mults(spline.knots)
    curve = Part.BSplineCurve()
    weights = None if spline.weights is None else [float(w) for w in spline.weights]
    curve.buildFromPolesMultsKnots([_vector(p) for p in spline.poles], mults, knots, False, spline.degree, weights)
    return curve


def patch_surface(patch):
    """A core ``Patch`` -> ``Part.BSplineSurface`` (the same tensor-product NURBS)."""
    uknots, umults = knots_and_mults(patch.knots_u)
    sknots, smults = knots_and_mults(patch.knots_s)
    poles = [[_vector(p) for p in row] for row in patch.poles]
    weights = None if patch.weights is None else [[float(w) for w in row] for row in patch.weights]
    surface = Part.BSplineSurface()
    surface.buildFromPolesMultsKnots(poles, umults, smults, uknots, sknots, False, False,
                                     patch.degree_u, patch.degree_s, weights)
    return surface


def patch_face(patch):
    """The face of a patch within its natural bounds."""
    return patch_surface(patch).toShape()


def row_curve(kind, row):
    """A row of the sweep (a 3D ``Spline``) as a curve of its own kind: a line segment along a
    line, an arc of a circle along an arc (through its end points and its middle), else the
    B-spline itself."""
    if kind == EdgeKind.LINE:
        return Part.LineSegment(_vector(row.poles[0]), _vector(row.poles[-1]))
    if kind == EdgeKind.ARC:
        lo, hi = row.domain
        points = row.points(np.array([lo, 0.5 * (lo + hi), hi]))
        return Part.Arc(*(_vector(p) for p in points))
    return spline_curve(row)


def wall_face(sweep, low, high):
    """The wall: the outline edge at z = low extruded to z = high (a plane, a cylinder or an
    extrusion surface: the edge's own curve)."""
    curve = row_curve(sweep.edge.kind, Spline(sweep.edge.curve.degree, sweep.edge.curve.knots,
                                              np.column_stack([sweep.edge.curve.poles,
                                                               np.full(len(sweep.edge.curve.poles), low)]),
                                              sweep.edge.curve.weights))
    return curve.toShape().extrude(FreeCAD.Vector(0.0, 0.0, high - low)).Faces[0]


def round_face(sweep, section, corner, sense, patch):
    """The round: along a line the extrusion of the section, along an arc its revolution about
    the circle's axis (both exact, eqs. 33-34), along a curve the fitted B-spline patch (eq. 35)."""
    kind = sweep.edge.kind
    if kind == EdgeKind.CURVE:
        return patch_face(patch)
    start = spline_curve(sweep.section_at_start(section, corner, sense))
    lo, hi = sweep.base.domain
    s0, s1 = section.curve.domain
    if kind == EdgeKind.LINE:
        chord = sweep.base.poles[-1] - sweep.base.poles[0]
        length = float(np.linalg.norm(chord))
        surface = Part.SurfaceOfExtrusion(start, FreeCAD.Vector(*(chord / length), 0.0))
        return surface.toShape(s0, s1, 0.0, length)
    _, _, kappa = sweep.edge.frames(np.array([lo]))
    axis = FreeCAD.Vector(0.0, 0.0, 1.0 if kappa[0] > 0 else -1.0)
    surface = Part.SurfaceOfRevolution(start, FreeCAD.Vector(*sweep.edge.center, 0.0), axis)
    return surface.toShape(0.0, hi - lo, s0, s1)


def cap_face(loops):
    """The planar cap bounded by the closed loops of edges (outer first, then the holes)."""
    wires = [Part.Wire(loop) for loop in loops]
    face = Part.makeFace(wires, "Part::FaceMakerBullseye")
    faces = face.Faces
    if len(faces) != 1 or len(faces[0].Wires) != len(wires):
        raise NoSolutionError("the cap's outline offsets cross each other or a hole's: the round is too large for "
                              "the profile's width there")
    return faces[0]


def sew_solid(faces, size, thorough=False, *, what="rounded pad"):
    """Sew the faces into one closed shell and make it a solid (outward normals); checked
    (``check_solid``; ``what`` names the solid in messages)."""
    shell = Part.Compound(faces)
    shell.sewShape(SEWING_TOLERANCE * size)
    shells = shell.Shells
    if len(shells) != 1 or not shells[0].isClosed():
        raise NoSolutionError(f"the faces of the {what} do not close up ({len(shells)} shells)")
    solid = Part.Solid(shells[0])
    if not _outward(solid):
        solid = Part.Solid(shells[0].reversed())
    check_solid(solid, thorough, what=what)
    return solid


def _outward(solid):
    """Whether the solid's faces face outwards: a horizontal plane face at the top of its bounding
    box faces up then (the top cap of a pad); without one, the sign of its volume says."""
    top = solid.BoundBox.ZMax
    for face in solid.Faces:
        box = face.BoundBox
        if isinstance(face.Surface, Part.Plane) and box.ZMin > top - 1e-9 * max(1.0, abs(top)):
            u0, u1, v0, v1 = face.ParameterRange
            return face.normalAt(0.5 * (u0 + u1), 0.5 * (v0 + v1)).z > 0.0
    return solid.Volume > 0.0


def check_solid(solid, thorough=False, *, what="rounded pad"):
    """``isValid()`` and BRepCheck (``check()``), with ``thorough`` the argument analyser too
    (``check(True)``); NoSolutionError with OpenCASCADE's findings otherwise (``what`` names
    the solid)."""
    if not solid.isValid():
        raise NoSolutionError(f"the {what} is not a valid solid (BRepCheck)")
    try:
        solid.check(bool(thorough))
    except Exception as exc:        # Part.OCCError / ValueError with the analyser's report
        raise NoSolutionError(f"the {what} fails the shape check: {str(exc).strip()}") from None
    return solid


def pad_faces(surfaces):
    """All faces of a core ``PadSurfaces``: walls, rounds and the two caps."""
    faces = []
    if surfaces.high > surfaces.low:
        faces += [wall_face(sweep, surfaces.low, surfaces.high) for row in surfaces.sweeps for sweep in row]
    for side, sense in ((surfaces.top, 1.0), (surfaces.bottom, -1.0)):
        for sweeps, rounds in zip(surfaces.sweeps, side.rounds):
            faces += [round_face(sweep, side.section, side.height, sense, patch)
                      for sweep, patch in zip(sweeps, rounds) if patch is not None]
        faces.append(cap_face([[row_curve(sweep.edge.kind, cap).toShape() for sweep, cap in zip(sweeps, caps)]
                               for sweeps, caps in zip(surfaces.sweeps, side.caps)]))
    return faces


def pad_solid(surfaces, thorough=False):
    """The checked solid of a core ``PadSurfaces`` (in the profile's plane frame)."""
    size = max(loop.size for loop in surfaces.loops)
    return sew_solid(pad_faces(surfaces), max(size, surfaces.length), thorough)
