"""What an EulerFillet wrote, measured on its FreeCAD edges (never on the core's numbers).

Each edge of the fillet's shape is read once (``EdgeData``): a line (its end points), a kept
piece of a curved edge of the base (the same curve: an arc, an ellipse, or a B-spline with
the base's poles; evaluated with ``Curve.getD2``), or a fillet curve (a single-span half or
a cubic B-spline of several spans, split by ``toBezier`` into Bézier pieces evaluated from
their own poles with Bernstein derivatives).  ``measure_wire`` then walks each wire: the
fillets are the runs of fillet curves between kept pieces (halves in pairs, a cubic alone),
and for each it records the joints it made (point gap and curvature jump times its corner's
setback, tangent angle), its interior curvature extrema (SAMPLES per piece) and whether it
is flipped (``Fillet.flipped``).
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

import Part

#: Samples of the curvature per Bézier piece of a fillet, and the relative change below
#: which two samples count as equal (flat stretches are no extrema).
SAMPLES = 21
FLAT = 1e-9
#: Relative distance (to the profile's size) within which poles are the base's own.
SAME_POLES = 1e-9


@dataclass
class Corner:
    """A corner of the base, in its local frame: point, unit tangents in and out (3D),
    setback, and whether both its edges are straight."""

    number: int
    point: np.ndarray
    t_in: np.ndarray
    t_out: np.ndarray
    setback: float
    lines: bool


@dataclass
class Measures:
    """The worst joint measures, the fillets counted, and the fillets with several curvature
    extrema ((corner, count)) or flipped (corner)."""

    fillets: int = 0
    joints: int = 0
    worst_gap: float = 0.0
    worst_tangent: float = 0.0
    worst_curvature: float = 0.0
    many_extrema: list = field(default_factory=list)
    flipped: list = field(default_factory=list)


@functools.lru_cache(maxsize=None)
def _basis(degree: int) -> np.ndarray:
    """The Bernstein basis of ``degree`` at SAMPLES equal steps of t in [0, 1]."""
    t = np.linspace(0.0, 1.0, SAMPLES)[:, None]
    i = np.arange(degree + 1)
    coefficients = np.array([math.comb(degree, j) for j in i], dtype=float)
    return coefficients * t ** i * (1.0 - t) ** (degree - i)


def _triple(a: np.ndarray, b: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """(a x b) . normal, row by row."""
    return ((a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]) * normal[0]
            + (a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]) * normal[1]
            + (a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]) * normal[2])


def _unit(v: np.ndarray) -> np.ndarray:
    return v / math.sqrt(float(v @ v))


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b of two 3-vectors (numpy's cross is slow on single vectors)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


class EdgeData:
    """An edge of a rounded wire, read once (module docstring): ``fillet`` (a fillet curve),
    ``whole`` (a cubic fillet of several spans), ``start`` and ``end``: (point, unit tangent,
    signed curvature) along the edge; for a fillet, ``kappa`` and ``rate`` (kappa |P'|) per
    Bézier piece in order along the edge, and its ``middle`` point."""

    def __init__(self, edge: Part.Edge, normal: np.ndarray, base_poles: dict, scale: float) -> None:
        curve = edge.Curve
        self.edge = edge
        reverse = edge.Orientation == "Reversed"
        self.whole = False
        self.fillet = False
        if isinstance(curve, (Part.Line, Part.LineSegment)):
            a, b = (np.array(tuple(edge.valueAt(u))) for u in (edge.FirstParameter, edge.LastParameter))
            if reverse:
                a, b = b, a
            t = _unit(b - a)
            self.start, self.end = (a, t, 0.0), (b, t, 0.0)
            return
        if isinstance(curve, (Part.BSplineCurve, Part.BezierCurve)):
            poles = np.array([tuple(p) for p in curve.getPoles()], dtype=float)
            same = base_poles.get((curve.Degree, len(poles)), ())
            self.fillet = not any(np.abs(poles - other).max() <= SAME_POLES * scale for other in same)
        if not self.fillet:
            first, last = (self._state(edge, u, normal) for u in (edge.FirstParameter, edge.LastParameter))
            self.start, self.end = (last, first) if reverse else (first, last)
            if reverse:
                self.start, self.end = ((p, -t, -k) for p, t, k in (self.start, self.end))
            return
        self.whole = isinstance(curve, Part.BSplineCurve) and len(curve.getKnots()) > 2
        pieces = curve.toBezier() if isinstance(curve, Part.BSplineCurve) else [curve]
        self.kappa, self.rate, ends = [], [], []
        for piece in pieces:
            poles = np.array([tuple(p) for p in piece.getPoles()], dtype=float)
            d1p = (len(poles) - 1) * np.diff(poles, axis=0)
            d2p = (len(d1p) - 1) * np.diff(d1p, axis=0)
            d1, d2 = _basis(len(d1p) - 1) @ d1p, _basis(len(d2p) - 1) @ d2p
            speed = np.linalg.norm(d1, axis=1)
            kappa = _triple(d1, d2, normal) / speed ** 3
            self.kappa.append(kappa)
            self.rate.append(kappa * speed)
            ends.append(((poles[0], _unit(d1[0]), kappa[0]), (poles[-1], _unit(d1[-1]), kappa[-1])))
        self.start, self.end = ends[0][0], ends[-1][1]
        middle = 0.5 * (edge.FirstParameter + edge.LastParameter)
        self.middle = np.array(tuple(edge.valueAt(middle)))
        if reverse:
            self.kappa = [-k[::-1] for k in reversed(self.kappa)]
            self.rate = [-r[::-1] for r in reversed(self.rate)]
            self.start, self.end = ((p, -t, -k) for p, t, k in (ends[-1][1], ends[0][0]))

    @staticmethod
    def _state(edge: Part.Edge, u: float, normal: np.ndarray) -> tuple:
        """(point, unit tangent, signed curvature) at u along the curve; where the speed
        vanishes (a doubled end pole), the tangent and curvature are their limits from inside."""
        point, d1, d2 = edge.Curve.getD2(u)
        u0, u1 = edge.FirstParameter, edge.LastParameter
        if d1.Length <= 1e-12 * max(edge.Length, 1e-300) / max(u1 - u0, 1e-300):
            inside = u + (1e-7 if u <= 0.5 * (u0 + u1) else -1e-7) * (u1 - u0)
            _, d1, d2 = edge.Curve.getD2(inside)
        a, b = np.array(tuple(d1)), np.array(tuple(d2))
        speed = float(np.linalg.norm(a))
        return np.array(tuple(point)), a / speed, float(_triple(a, b, normal)) / speed ** 3


def base_poles(shape: Part.Shape) -> dict:
    """{(degree, pole count): [poles]} of the base's B-spline and Bézier edges (global): a
    kept piece of one has the same curve."""
    found: dict = {}
    for edge in shape.Edges:
        curve = edge.Curve
        if isinstance(curve, (Part.BSplineCurve, Part.BezierCurve)):
            poles = np.array([tuple(p) for p in curve.getPoles()], dtype=float)
            found.setdefault((curve.Degree, len(poles)), []).append(poles)
    return found


def fillets_of(data: list[EdgeData], closed: bool) -> list[list[int]]:
    """The fillets, as indices into ``data``: runs of fillet curves between kept pieces,
    cut into fillets (a cubic of several spans alone, single-span halves in pairs)."""
    count = len(data)
    start = next((i for i in range(count) if not data[i].fillet), None)
    order = [(start + 1 + j) % count for j in range(count)] if closed and start is not None else list(range(count))
    groups, run = [], []
    for i in order + [None]:
        if i is not None and data[i].fillet:
            run.append(i)
            continue
        while run:
            take = 1 if data[run[0]].whole or len(run) == 1 else 2
            groups.append(run[:take])
            run = run[take:]
    return groups


def measure_wire(wire: Part.Wire, normal: np.ndarray, poles: dict, scale: float, to_local,
                 nearest, measures: Measures) -> None:
    """Measure one wire of a fillet's shape into ``measures`` (module docstring);
    ``to_local`` maps global points into the base's frame, ``nearest(point)`` gives the
    rounded Corner nearest to a local point (None if there is none); ``to_local(v,
    vector=True)`` maps a direction."""
    edges, closed = wire.OrderedEdges, wire.isClosed()
    count = len(edges)
    data = [EdgeData(e, normal, poles, scale) for e in edges]
    for group in fillets_of(data, closed):
        (start, t_start, _), (end, t_end, _) = data[group[0]].start, data[group[-1]].end
        corner = nearest(to_local(_apex(start, t_start, end, t_end)))
        size = corner.setback if corner is not None else 1.0
        joints = list(zip(group[:-1], group[1:]))
        if closed or group[0] > 0:
            joints.append(((group[0] - 1) % count, group[0]))
        if closed or group[-1] < count - 1:
            joints.append((group[-1], (group[-1] + 1) % count))
        for left, right in joints:
            (p1, t1, k1), (p2, t2, k2) = data[left].end, data[right].start
            measures.joints += 1
            gap = p1 - p2
            measures.worst_gap = max(measures.worst_gap, math.sqrt(float(gap @ gap)) / size)
            measures.worst_tangent = max(measures.worst_tangent, _angle(t1, t2))
            measures.worst_curvature = max(measures.worst_curvature, abs(k1 - k2) * size)
        measures.fillets += 1
        fillet = Fillet([data[i] for i in group], normal)
        label = corner.number if corner is not None else -1
        if fillet.extrema > 1:
            measures.many_extrema.append((label, fillet.extrema))
        if corner is not None and fillet.flipped(corner, to_local, normal):
            measures.flipped.append(label)


class Fillet:
    """One fillet: its edges' curvature samples in order (``kappa``), its turning (the
    integral of its curvature), its interior curvature extrema."""

    def __init__(self, edges: list[EdgeData], normal: np.ndarray) -> None:
        self.edges = edges
        kappa: list = []
        self.turning = 0.0
        for edge in edges:
            for values, rate in zip(edge.kappa, edge.rate):
                kappa += values.tolist() if not kappa else values[1:].tolist()
                self.turning += 0.5 / (SAMPLES - 1) * float((rate[:-1] + rate[1:]).sum())
        self.kappa = np.array(kappa)
        self.extrema = _extrema(self.kappa)

    def flipped(self, corner: Corner, to_local, normal: np.ndarray) -> bool:
        """Whether the fillet's turning is not the angle between its end tangents (it loops
        or turns around) or, at a corner between two lines, it turns against the corner or
        bulges out of it (the corner taken in the direction the wire runs; next to a curved edge the fillet may turn either way: the
        neighbour turns too along the setback)."""
        t_start, t_end = self.edges[0].start[1], self.edges[-1].end[1]
        ends = math.atan2(float(_triple(t_start, t_end, normal)), float(t_start @ t_end))
        if abs(self.turning - ends) > 0.5:
            return True
        if not corner.lines:
            return False
        t_in, t_out = corner.t_in, corner.t_out
        along = to_local(t_start, vector=True)
        if float(along @ t_in) < float(along @ -t_out):      # the wire runs the corner the other way
            t_in, t_out = -t_out, -t_in
        middle = self.edges[0].end[0] if len(self.edges) > 1 else self.edges[0].middle
        inward = float(np.dot(to_local(middle) - corner.point, t_out - t_in))
        turn = float(_cross(t_in, t_out) @ to_local(normal, vector=True))
        return self.turning * turn < 0 or inward < 0


def _angle(a: np.ndarray, b: np.ndarray) -> float:
    c = _cross(a, b)
    return math.atan2(math.sqrt(float(c @ c)), float(a @ b))


def _apex(start: np.ndarray, t_start: np.ndarray, end: np.ndarray, t_end: np.ndarray) -> np.ndarray:
    """Where the tangent lines at a fillet's ends meet (the corner it rounds); the chord's
    middle where they are nearly parallel."""
    chord = end - start
    cross = _cross(t_start, t_end)
    if float(cross @ cross) <= 1e-18:
        return start + 0.5 * chord
    return start + t_start * float(_cross(chord, t_end) @ cross / (cross @ cross))


def _extrema(values: np.ndarray) -> int:
    """Interior strict local extrema of a sampled function (steps below FLAT of its size
    are flat)."""
    tol = FLAT * max(float(np.abs(values).max()), 1e-300) if len(values) else 0.0
    steps = np.diff(values)
    steps = steps[np.abs(steps) > tol]
    return int(np.count_nonzero(np.sign(steps[1:]) != np.sign(steps[:-1])))
