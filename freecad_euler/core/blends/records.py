"""The records of G1 blends and the contract every returned blend is checked against.

A blend is one Euler curve or K >= 2 Euler pieces joined G2 (splits.py, spirals.py,
euler_chain.py).  The solvers build and judge their candidates in the frame of the unit
chord (P_S = 0, P_E = 1 along +x; in space, the middle plane's frame, hermite.py,
space.py) and place the one they return by the similarity that takes the chord to the
data's: the returned record's end points are the data's exactly, its end tangents within
MAX_TANGENT_ERROR (meets_ends), its joints G2 (joint_errors).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum
from typing import Optional, Sequence

import numpy as np
from numpy.typing import NDArray

from ..checks import MAX_TANGENT_ERROR
from ..curves.segments import Segment
from ..fairness.order import Attempt
from ..methods import EulerMethod
from ..numerics.vectors import angle_between

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

#: Largest curvature jump at a joint, times the chord.
MAX_CURVATURE_GAP = 1e-7


class Kind(StrEnum):
    """How a blend is built: one Euler curve, two halves with the extremum (or 0) at J, two
    principal Euler curves, or a chain of Euler pieces."""

    SINGLE = "single"
    CORNER = "corner"
    JOINT = "joint"
    SPIRALS = "spirals"
    CHAIN = "chain"


@dataclass(slots=True)
class Piece:
    """One Euler piece of a blend, in path order: its polygon size n, its Euler polygon
    (world coordinates, (n + 1, d)), edge l, theta_1 and dtheta read in path order."""

    polygon_size: int
    polygon: FloatArray
    edge: float
    theta1: float
    dtheta: float


@dataclass(slots=True)
class HalfSplit:
    """A solved split in the chord frame: kind, n, the pieces' signed turnings (beta_1
    from P_S, ..., beta_K to P_E), their edges (per chord), the (first) joint J (complex in
    the plane, a 3-vector in space), the pieces' Euler polygons in path order (complex,
    chord frame, or (k, 3) in space) and all K - 1 joints in path order (joints; (J,) for
    two pieces)."""

    kind: Kind
    n: int
    beta: tuple[float, ...]
    edge: tuple[float, ...]
    joint: complex
    polygons: tuple = ()
    joints: tuple = ()

    def __post_init__(self) -> None:
        if not self.joints:
            self.joints = (self.joint,)


@dataclass(slots=True)
class Blend:
    """A G1 Hermite Euler blend: one Euler curve, or two or more Euler pieces joined G2.

    method; kind: Kind.SINGLE | CORNER | JOINT | SPIRALS | CHAIN; pieces: one Piece record
    per Euler curve, in path order (n, polygon, l, theta_1, dtheta of each); segments: their
    Segment records, one per piece.  polygon_size: the largest n of the pieces; degree: the
    curve degree of that n (n for Bézier, 3 for the B-spline); polygon, edge, theta1,
    dtheta: those of the first piece (the whole blend's for a single curve); turning: Theta
    (signed, from T_S to T_E in the plane, the total over the pieces); elevation: gamma
    (space blends, 0 for planar data); normal: the middle plane's unit normal (space
    blends); attempts: every configuration the solver tried (fairness.order.Attempt), the
    one returned among them; extrema, energy, kappa_max: its proved interior curvature
    extrema, integral kappa^2 ds times the chord and kappa_max times the chord.
    """

    method: EulerMethod
    polygon_size: int
    degree: int
    segments: tuple[Segment, ...]
    polygon: FloatArray
    edge: float
    theta1: float
    dtheta: float
    turning: float
    elevation: float = 0.0
    normal: Optional[FloatArray] = None
    kind: Kind = Kind.SINGLE
    pieces: tuple[Piece, ...] = ()
    attempts: tuple[Attempt, ...] = field(default=())
    extrema: int = 0
    energy: float = float("nan")
    kappa_max: float = float("nan")


def euler_angles(polygon: FloatArray) -> tuple[float, float, float]:
    """(l, theta_1, dtheta) of an Euler polygon (k, 2|3) read in path order (planar turning
    angles; unsigned in 3D)."""
    edges = np.diff(polygon, axis=0)
    lengths = np.linalg.norm(edges, axis=-1)
    if polygon.shape[-1] == 2:
        z = edges[:, 0] + 1j * edges[:, 1]
        theta = np.angle(z[1:] / z[:-1])
    else:
        cos = np.einsum("ij,ij->i", edges[1:], edges[:-1]) / (lengths[1:] * lengths[:-1])
        theta = np.arccos(np.clip(cos, -1.0, 1.0))
    return float(lengths.mean()), float(theta[0]), float(theta[1] - theta[0]) if len(theta) > 1 else 0.0


def joint_errors(segments: Sequence[Segment]) -> tuple[float, float, float]:
    """At the joints of consecutive segments: the largest point gap, tangent angle (rad)
    and curvature jump (|kappa_a - kappa_b|, signed curvature in 2D, the curvature vectors
    in 3D)."""
    gap = angle = jump = 0.0
    for a, b in zip(segments, segments[1:]):
        _, da1, da2 = (v[0] for v in a.derivatives([a.domain[1]], 2))
        _, db1, db2 = (v[0] for v in b.derivatives([b.domain[0]], 2))
        gap = max(gap, float(np.linalg.norm(a.end - b.start)))
        ua, ub = da1 / np.linalg.norm(da1), db1 / np.linalg.norm(db1)
        angle = max(angle, angle_between(ua, ub))
        ka = (da2 - (da2 @ ua) * ua) / (da1 @ da1)
        kb = (db2 - (db2 @ ub) * ub) / (db1 @ db1)
        jump = max(jump, float(np.linalg.norm(ka - kb)))
    return gap, angle, jump


def chain_segments(polygons: Sequence[FloatArray], method: EulerMethod, ends: Sequence[FloatArray]) -> list[Segment]:
    """The segments of consecutive Euler polygons, their curves' ends set exactly to ends
    (the blend's start, the joints in path order, its end): each joint shared exactly."""
    segments = []
    for k, polygon in enumerate(polygons):
        curve, knots = method.clamped(np.asarray(polygon, dtype=float))
        curve[0], curve[-1] = ends[k], ends[k + 1]
        segments.append(method.segment(curve, knots))
    return segments


def joints_g2(segments: Sequence[Segment]) -> bool:
    """The joints of segments in the unit-chord frame are G2: tangents within
    MAX_TANGENT_ERROR, curvature jumps below MAX_CURVATURE_GAP."""
    _, angle, jump = joint_errors(segments)
    return bool(angle <= MAX_TANGENT_ERROR and jump <= MAX_CURVATURE_GAP)


def meets_ends(segments: Sequence[Segment], ps: FloatArray, ts: FloatArray, pe: FloatArray, te: FloatArray) -> bool:
    """The blend's contract at its ends: it starts at P_S and ends at P_E exactly, and its
    end tangents (P_1 - P_0 and P_m - P_(m-1) of its poles) are within MAX_TANGENT_ERROR
    of the unit tangents T_S and T_E."""
    first, last = segments[0].poles, segments[-1].poles
    if not (np.array_equal(first[0], ps) and np.array_equal(last[-1], pe)):
        return False
    error = max(angle_between(first[1] - first[0], ts), angle_between(last[-1] - last[-2], te))
    return bool(error <= MAX_TANGENT_ERROR)
