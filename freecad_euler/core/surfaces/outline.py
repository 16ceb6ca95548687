"""The outline of a pad: closed planar loops of lines, circle arcs and polynomial B-splines
(method §5, the outline).

Every loop runs with the material on its left: the outer loop counter-clockwise, a hole's
loop clockwise.  The unit normal N = J T (T the unit tangent, J the quarter turn
(x, y) -> (-y, x)) then points into the material everywhere, and the signed curvature kappa
(positive turning left) is positive where the outline is convex (eq. 29).  Each edge is a ``Spline``
(``splines``) in path direction: a line is the degree-1 curve on its end points, an arc of a
circle the rational quadratic of ``arc_spline`` (exact), any other edge a polynomial
B-spline (the Euler fillets of an outline are: Bézier halves or cubic B-splines).

``outline_loop`` checks a loop: closed, and tangent at every joint (a sharp corner is
refused, naming the vertex: the outline must be rounded first).  The continuity class of
each joint (G1, or G2 where the curvatures meet) is what the pad's seams inherit (eq. 39).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError
from .splines import Spline, gauss_legendre

FloatArray = NDArray[np.float64]

#: Joints whose tangents turn by more than this (rad) are sharp corners: refused.
TANGENT_TOLERANCE = 1e-7
#: Joints whose end points are further apart than this, relative to the loop's size: refused.
GAP_TOLERANCE = 1e-7
#: A joint is G2 when its curvature jump times the loop's size is at most this.
CURVATURE_TOLERANCE = 1e-5
#: The largest turning of one arc span (rad): longer arcs are split (``arc_edges``).
MAX_ARC_SWEEP = 2.0 * math.pi / 3.0
#: Curvature samples per polynomial piece when the largest curvature of a curve is searched.
CURVATURE_SAMPLES = 64


class EdgeKind(StrEnum):
    """How an outline edge is swept: exactly (lines, arcs) or by the fitted normal (curves)."""

    LINE = "line"
    ARC = "arc"
    CURVE = "curve"


@dataclass(slots=True, eq=False)
class OutlineEdge:
    """One edge of a loop, in path direction: kind, its curve, its name in messages (the
    profile's ``EdgeN``), for an arc the circle's centre and radius, and the name of the vertex
    at its end (the profile's ``VertexN``)."""

    kind: EdgeKind
    curve: Spline
    label: str = ""
    center: Optional[FloatArray] = None
    radius: float = 0.0
    end_label: str = ""

    def frames(self, t: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """(points, unit normals N = J T, signed curvatures) at the parameters t."""
        p, d1, d2 = self.curve.derivatives(t, 2)
        speed = np.linalg.norm(d1, axis=1)
        tangent = d1 / speed[:, None]
        kappa = (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / speed ** 3
        return p, np.column_stack([-tangent[:, 1], tangent[:, 0]]), kappa

    def end_frames(self) -> tuple[FloatArray, FloatArray, FloatArray]:
        return self.frames(np.array(self.curve.domain))

    def max_convex_curvature(self) -> float:
        """The largest signed curvature on the edge (0 if it is nowhere convex), for the bound
        1 - kappa across > 0 of eq. 40: exact for lines and arcs; for curves the largest of
        CURVATURE_SAMPLES samples per piece, then of CURVATURE_SAMPLES samples between the
        neighbours of the largest, twice (the curvature is smooth at its maximum, so the error
        falls with the square of the step)."""
        if self.kind == EdgeKind.LINE:
            return 0.0
        if self.kind == EdgeKind.ARC:
            return max(float(self.frames(np.array(self.curve.domain[:1]))[2][0]), 0.0)
        breaks = self.curve.breaks
        t = np.concatenate([np.linspace(a, b, CURVATURE_SAMPLES, endpoint=False)
                            for a, b in zip(breaks[:-1], breaks[1:])] + [breaks[-1:]])
        best = -np.inf
        for _ in range(3):
            kappa = self.frames(t)[2]
            k = int(np.argmax(kappa))
            best = max(best, float(kappa[k]))
            t = np.linspace(t[max(k - 1, 0)], t[min(k + 1, len(t) - 1)], CURVATURE_SAMPLES)
        return max(best, 0.0)


def line_edge(start: ArrayLike, end: ArrayLike, label: str = "") -> OutlineEdge:
    """A straight edge from start to end (the degree-1 curve on [0, 1])."""
    poles = np.array([start, end], dtype=float)
    return OutlineEdge(EdgeKind.LINE, Spline(1, np.array([0.0, 0.0, 1.0, 1.0]), poles), label)


def arc_spline(center: ArrayLike, radius: float, start_angle: float, sweep: float) -> Spline:
    """The arc of the circle (center, radius) from start_angle turning by sweep (signed, rad,
    0 < |sweep| <= MAX_ARC_SWEEP) as one rational quadratic span, exactly: the middle pole at
    radius / cos(sweep/2) on the bisecting ray with weight cos(sweep/2); the parameter runs over
    [0, |sweep|].  One span: a curve with inner knots of multiplicity 2 would be flagged C0."""
    if not 0.0 < abs(sweep) <= MAX_ARC_SWEEP * (1.0 + 1e-12):
        raise InputError(f"an arc span turns by 0 < |sweep| <= {MAX_ARC_SWEEP:.6g}, got {sweep!r}", argument="sweep")
    half = 0.5 * sweep
    angles = start_angle + np.array([0.0, half, sweep])
    scale = np.array([1.0, 1.0 / math.cos(half), 1.0])
    poles = np.asarray(center, dtype=float) + radius * scale[:, None] * np.column_stack([np.cos(angles),
                                                                                         np.sin(angles)])
    knots = np.array([0.0] * 3 + [abs(sweep)] * 3)
    return Spline(2, knots, poles, np.array([1.0, math.cos(half), 1.0]))


def arc_edges(center: ArrayLike, radius: float, start_angle: float, sweep: float, label: str = "") -> list[OutlineEdge]:
    """An arc (counter-clockwise for sweep > 0; |sweep| <= 2 pi) as edges of equal turning, each
    one span of arc_spline (k = ceil(|sweep| / MAX_ARC_SWEEP) of them, all named ``label``)."""
    count = max(1, math.ceil(abs(sweep) / MAX_ARC_SWEEP - 1e-12))
    step = sweep / count
    return [OutlineEdge(EdgeKind.ARC, arc_spline(center, radius, start_angle + k * step, step), label,
                        np.asarray(center, dtype=float), float(radius)) for k in range(count)]


def curve_edges(poles: ArrayLike, knots: ArrayLike, degree: int, label: str = "") -> list[OutlineEdge]:
    """A polynomial B-spline edge (clamped knots; a Bézier curve has knots [0]*(p+1) + [1]*(p+1))
    as edges split at its inner knots of full multiplicity p (C0 in the parameter, such as the
    triple knot of an asymmetric Euler B-spline fillet): each piece is C1 or better inside, what
    OpenCASCADE's checks and the normal fit need; the joints are checked as the loop's."""
    curve = Spline(int(degree), np.asarray(knots, dtype=float), np.asarray(poles, dtype=float))
    pieces = []
    lo, hi = curve.domain
    while True:
        values, counts = np.unique(curve.knots, return_counts=True)
        inner = [u for u, c in zip(values, counts) if lo < u < hi and c >= curve.degree]
        if not inner:
            break
        p = curve.degree
        k = int(np.searchsorted(curve.knots, inner[0], side="left")) - 1     # the joint's pole
        pieces.append(Spline(p, np.append(curve.knots[:k + p + 1], inner[0]), curve.poles[:k + 1].copy()))
        curve = Spline(p, np.insert(curve.knots[k + 1:], 0, inner[0]), curve.poles[k:].copy())
        lo = inner[0]
    pieces.append(curve)
    return [OutlineEdge(EdgeKind.CURVE, piece, label) for piece in pieces]


def segment_edges(segments: Sequence[object], label: str = "") -> list[OutlineEdge]:
    """The core's Segment records of a rounded path (lines, Bézier halves, B-splines) as edges."""
    edges = []
    for k, segment in enumerate(segments):
        name = f"{label}{k + 1}" if label else ""
        if segment.kind == "line":
            edges.append(line_edge(segment.poles[0], segment.poles[-1], name))
        elif segment.knots is None:
            degree = len(segment.poles) - 1
            edges += curve_edges(segment.poles, [0.0] * (degree + 1) + [1.0] * (degree + 1), degree, name)
        else:
            edges += curve_edges(segment.poles, segment.knots, segment.degree, name)
    return edges


class Continuity(StrEnum):
    """The continuity of a joint of the outline (and so of the seams swept from it)."""

    G1 = "G1"
    G2 = "G2"


@dataclass(slots=True, eq=False)
class Loop:
    """A checked closed loop: edges in path order (material on the left), the continuity of
    the joint at the end of each edge, its signed area (> 0: the outer loop), its size (the
    diagonal of its bounding box)."""

    edges: list[OutlineEdge]
    joints: list[Continuity] = field(default_factory=list)
    area: float = 0.0
    size: float = 0.0

    @property
    def turning(self) -> float:
        """The loop's total turning, int kappa ds = 2 pi (outer loop) or -2 pi (a hole): the
        tangent of a closed simple G1 curve turns once (Hopf's Umlaufsatz; eq. 41)."""
        return math.copysign(2.0 * math.pi, self.area)

    def length(self) -> float:
        """The perimeter Per of eq. 41: 24-point Gauss-Legendre per polynomial piece, on 8
        sub-pieces each."""
        total = 0.0
        nodes, weights = gauss_legendre(24)
        for edge in self.edges:
            breaks = edge.curve.breaks
            fine = np.concatenate([np.linspace(a, b, 9)[:-1] for a, b in zip(breaks[:-1], breaks[1:])]
                                  + [breaks[-1:]])
            a, b = fine[:-1, None], fine[1:, None]
            t = (0.5 * (a + b) + 0.5 * (b - a) * nodes).ravel()
            speed = np.linalg.norm(edge.curve.derivatives(t, 1)[1], axis=1)
            total += float(np.sum((0.5 * (b - a) * weights).ravel() * speed))
        return total


def signed_area(edges: Sequence[OutlineEdge]) -> float:
    """1/2 of the closed integral of (x y' - y x') along the edges (Green's theorem; A of eq. 42):
    exact for lines and polynomial curves (Gauss-Legendre of degree 2p - 1 integrands), and for arcs, whose
    integrand is constant along the circle's parameter angle (computed from the centre)."""
    total = 0.0
    for edge in edges:
        curve = edge.curve
        if edge.kind == EdgeKind.ARC:
            p0, p1 = curve.points(np.array(curve.domain))
            sweep = _arc_sweep(edge)
            c = edge.center
            # x dy - y dx around the centre: r^2 dtheta, plus the centre's terms c x dP
            total += edge.radius ** 2 * sweep + _cross(c, p1 - p0)
            continue
        nodes, weights = gauss_legendre(curve.degree + 1)
        breaks = curve.breaks
        a, b = breaks[:-1, None], breaks[1:, None]
        t = (0.5 * (a + b) + 0.5 * (b - a) * nodes).ravel()
        p, d = curve.derivatives(t, 1)
        total += float(np.sum((0.5 * (b - a) * weights).ravel() * (p[:, 0] * d[:, 1] - p[:, 1] * d[:, 0])))
    return 0.5 * total


def _cross(a: FloatArray, b: FloatArray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def _arc_sweep(edge: OutlineEdge) -> float:
    """The signed turning of an arc edge: its parameter span, signed by the turning direction."""
    lo, hi = edge.curve.domain
    kappa = edge.frames(np.array([lo]))[2][0]
    return math.copysign(hi - lo, kappa)


def outline_loop(edges: Sequence[OutlineEdge], name: str = "") -> Loop:
    """Check a closed loop of edges, already in path order with the material on the left
    (``oriented``); returns the ``Loop`` with the continuity of its joints.

    Refused (InputError naming the vertex between two edges): a gap at a joint (more than
    GAP_TOLERANCE times the loop's size) and a sharp corner (tangents turning by more than
    TANGENT_TOLERANCE): the outline is to be rounded first.
    """
    edges = list(edges)
    if not edges:
        raise InputError("the loop has no edges", argument="profile", context=name or None)
    points = np.vstack([e.curve.poles for e in edges])
    size = float(np.linalg.norm(np.ptp(points, axis=0)))
    joints = []
    for k, edge in enumerate(edges):
        after = edges[(k + 1) % len(edges)]
        p, n, kappa = edge.end_frames()
        q, m, lam = after.end_frames()
        between = f"between {edge.label or f'edge {k}'} and {after.label or f'edge {(k + 1) % len(edges)}'}"
        vertex = edge.end_label or f"vertex {(k + 1) % len(edges)}"
        gap = float(np.linalg.norm(p[1] - q[0]))
        if gap > GAP_TOLERANCE * size:
            raise InputError(f"the outline is not closed {between} (gap {gap:.3g})", argument="profile",
                             corner=vertex, context=name or None)
        turn = math.atan2(_cross(n[1], m[0]), float(n[1] @ m[0]))
        if abs(turn) > TANGENT_TOLERANCE:
            raise InputError(f"the outline has a sharp corner {between} (turning {math.degrees(turn):.4g} deg): "
                             "round it first (an Euler fillet, make_fillet): a rounded pad needs a tangent-continuous "
                             "outline", argument="profile", corner=vertex, context=name or None)
        joints.append(Continuity.G2 if abs(kappa[1] - lam[0]) * size <= CURVATURE_TOLERANCE else Continuity.G1)
    return Loop(edges, joints, signed_area(edges), size)


def reversed_edges(edges: Sequence[OutlineEdge]) -> list[OutlineEdge]:
    """The loop run the other way: the edges in reverse order, each reversed."""
    edges = list(edges)
    ends = [e.end_label for e in edges]          # the vertex at the end of edge k-1 ends reversed edge k
    return [OutlineEdge(e.kind, e.curve.reversed(), e.label, e.center, e.radius, ends[k - 1])
            for k, e in reversed(list(enumerate(edges)))]


def oriented(edges: Sequence[OutlineEdge], outer: bool) -> list[OutlineEdge]:
    """The edges run so that the material is on the left: counter-clockwise for the outer loop,
    clockwise for a hole."""
    edges = list(edges)
    return edges if (signed_area(edges) > 0.0) == bool(outer) else reversed_edges(edges)
