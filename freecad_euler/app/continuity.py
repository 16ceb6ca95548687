"""The continuity of a solid across its edges, measured from its faces (docs/method.md §5.7).

For every edge shared by two different faces, at ``samples`` points of the edge (at the middles
of equal parameter steps, so never on a vertex), each face is evaluated at the point through its
own parameters (the edge's curve on that face, its pcurve): the surface point, the first and
second partial derivatives and the face's outward normal (``Face.normalAt``, which follows the
face's orientation).  Per point and face:

* the normal curvature in a tangent direction w = a S_u + b S_v is the ratio of the second and
  first fundamental forms (eq. 44), (a^2 L + 2ab M + b^2 N) / (a^2 E + 2ab F + b^2 G), with L, M, N the
  second derivatives dotted with the outward normal;
* "along" is the edge's tangent t, "across" the direction c = n x t of the first face's normal
  n (projected on the second face's tangent plane for that face).

The edge's figures are the largest over its points: ``gap`` (the distance between the two faces'
points and the edge's), ``angle`` (between the two normals, rad), ``jump_across`` and
``jump_along`` (|kappa_1 - kappa_2| of the normal curvatures, 1/mm).  Its class:

* ``"G2"``: angle <= ``angle_tolerance`` and both jumps times the solid's size (the diagonal of
  its bounding box) <= ``curvature_tolerance``;
* ``"G1"``: angle <= ``angle_tolerance``, a curvature jump above that;
* ``"G0"``: the faces meet (gap <= ``gap_tolerance`` times the size, or the edge's own
  tolerance) at an angle;
* ``"gap"``: they do not meet.

The defaults are the bar of the rounded pad: ``angle_tolerance`` 1e-7 rad,
``curvature_tolerance`` 1e-5, ``gap_tolerance`` 1e-7.  A seam edge that a periodic face shares
with itself is not listed (it lies inside that face's surface).
"""

import math
from dataclasses import dataclass

import numpy as np


ANGLE_TOLERANCE = 1e-7
CURVATURE_TOLERANCE = 1e-5
GAP_TOLERANCE = 1e-7
SAMPLES = 9
CLASSES = ("gap", "G0", "G1", "G2")


@dataclass
class EdgeContinuity:
    """The measured continuity across one edge (see the module docstring)."""

    edge: str
    faces: tuple
    continuity: str
    gap: float
    angle: float
    jump_across: float
    jump_along: float


def _array(vector):
    return np.array([vector.x, vector.y, vector.z])


def _uv(face, edge, t):
    """(u, v) of the edge's point at t on the face: its pcurve, else the surface's projection."""
    try:
        pcurve, _, _ = face.curveOnSurface(edge)
        point = pcurve.value(t)
        return float(point.x), float(point.y)
    except Exception:       # no pcurve for this face and edge: project the point
        u, v = face.Surface.parameter(edge.valueAt(t))
        return float(u), float(v)


def _face_state(face, u, v):
    """Point, outward normal and the fundamental forms ((E, F, G), (L, M, N)) of a face at (u, v)."""
    surface = face.Surface
    point = _array(surface.value(u, v))
    su, sv = (_array(surface.getDN(u, v, a, b)) for a, b in ((1, 0), (0, 1)))
    suu, suv, svv = (_array(surface.getDN(u, v, a, b)) for a, b in ((2, 0), (1, 1), (0, 2)))
    normal = _array(face.normalAt(u, v))
    first = (su @ su, su @ sv, sv @ sv)
    second = (suu @ normal, suv @ normal, svv @ normal)
    return point, normal, su, sv, first, second


def _normal_curvature(su, sv, first, second, direction):
    """kappa_n of the face in the tangent direction (3D) ``direction``."""
    matrix = np.array([[first[0], first[1]], [first[1], first[2]]])
    a, b = np.linalg.solve(matrix, np.array([direction @ su, direction @ sv]))
    e, f, g = first
    l, m, n = second
    return (a * a * l + 2 * a * b * m + b * b * n) / (a * a * e + 2 * a * b * f + b * b * g)


def face_normal_curvature(face, u, v, direction):
    """The normal curvature (1/mm) of a face at (u, v) in the tangent direction ``direction`` (a
    3D vector; its part along the normal is ignored), signed with the face's outward normal."""
    _, _, su, sv, first, second = _face_state(face, u, v)
    return float(_normal_curvature(su, sv, first, second, np.asarray(direction, dtype=float)))


def _classify(gap, angle, across, along, size, edge_tolerance, tolerances):
    angle_tol, curvature_tol, gap_tol = tolerances
    if gap > max(gap_tol * size, edge_tolerance):
        return "gap"
    if angle > angle_tol:
        return "G0"
    if max(across, along) * size > curvature_tol:
        return "G1"
    return "G2"


def edge_continuity(shape, *, samples=SAMPLES, angle_tolerance=ANGLE_TOLERANCE,
                    curvature_tolerance=CURVATURE_TOLERANCE, gap_tolerance=GAP_TOLERANCE):
    """The ``EdgeContinuity`` of every edge of ``shape`` shared by two faces, in edge order."""
    size = shape.BoundBox.DiagonalLength
    faces = shape.Faces
    edges = shape.Edges
    owners = {k: [] for k in range(len(edges))}
    by_hash = {}
    for k, edge in enumerate(edges):      # isSame shapes hash alike (their TShape and location)
        by_hash.setdefault(edge.hashCode(), []).append(k)
    for index, face in enumerate(faces):
        for edge in face.Edges:
            for k in by_hash.get(edge.hashCode(), ()):
                if edges[k].isSame(edge):
                    if index not in owners[k]:
                        owners[k].append(index)
                    break
    results = []
    tolerances = (angle_tolerance, curvature_tolerance, gap_tolerance)
    for k, edge in enumerate(edges):
        pair = owners[k]
        if len(pair) != 2:
            continue
        first, second = faces[pair[0]], faces[pair[1]]
        lo, hi = edge.FirstParameter, edge.LastParameter
        gap = angle = across = along = 0.0
        for t in lo + (hi - lo) * (np.arange(samples) + 0.5) / samples:
            target = _array(edge.valueAt(t))
            tangent = _array(edge.tangentAt(t))
            states = [_face_state(face, *_uv(face, edge, t)) for face in (first, second)]
            (p1, n1, su1, sv1, f1, s1), (p2, n2, su2, sv2, f2, s2) = states
            gap = max(gap, float(np.linalg.norm(p1 - target)), float(np.linalg.norm(p2 - target)))
            angle = max(angle, math.atan2(float(np.linalg.norm(np.cross(n1, n2))), float(n1 @ n2)))
            cross_dir = np.cross(n1, tangent)
            cross_dir /= np.linalg.norm(cross_dir)
            second_dir = cross_dir - (cross_dir @ n2) * n2        # on face 2's tangent plane
            if np.linalg.norm(second_dir) < 1e-9:                 # faces at a right angle: its own across
                second_dir = np.cross(n2, tangent)
            second_dir /= np.linalg.norm(second_dir)
            across = max(across, abs(_normal_curvature(su1, sv1, f1, s1, cross_dir)
                                     - _normal_curvature(su2, sv2, f2, s2, second_dir)))
            along = max(along, abs(_normal_curvature(su1, sv1, f1, s1, tangent)
                                   - _normal_curvature(su2, sv2, f2, s2, tangent)))
        figures = [float(x) for x in (gap, angle, across, along)]
        results.append(EdgeContinuity(f"Edge{k + 1}", (f"Face{pair[0] + 1}", f"Face{pair[1] + 1}"),
                                      _classify(*figures, size, edge.Tolerance, tolerances), *figures))
    return results


def continuity_counts(records):
    """{class: number of edges} of ``edge_continuity`` records, every class listed."""
    counts = {name: 0 for name in CLASSES}
    for record in records:
        counts[record.continuity] += 1
    return counts
