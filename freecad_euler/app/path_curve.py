"""A curved edge of a profile, as the core's ``CurvedEdge``: point, tangent and signed curvature by arc length.

The edge is evaluated in numpy from its poles, knots and weights or its conic's frame
(``edge_geometry.EdgeCurve``; a hyperbola or a parabola exactly, ``OpenConic``), in the
profile's local frame (the edge of a copy of the shape without its placement), along the
path (which may run against the edge's parameter).  Arc
length along it is a table of 6-point Gauss-Legendre integrals of |P'| over ARC_PIECES
pieces of each polynomial span, pieces halved where the rule and its halves disagree
(adaptive quadrature: an eccentric ellipse's speed varies sharply), inverted by Newton's
method on s(u) - s (safeguarded by the table's bracket): the setback along an arc, an
ellipse or a B-spline is met to ARC_TOLERANCE times the edge's length.  Where P' vanishes
at an end (a B-spline with a doubled end pole, as exported splines have), the tangent and
curvature there are their limits, read just inside the edge.
"""
from __future__ import annotations

import numpy as np

import Part

from freecad_euler.app.edge_geometry import EdgeCurve
from freecad_euler.core.errors import InputError

#: Pieces per span of the arc-length table, halvings at most of a piece whose integral is
#: not within PIECE_TOLERANCE of the edge's length of its halves', Newton steps at most, and
#: the accuracy of s(u), relative to the edge's length (tests/app/test_real_profiles.py
#: checks it against an independent integral on ellipses up to 100:1 and B-splines).
ARC_PIECES = 16
ARC_LEVELS = 10
PIECE_TOLERANCE = 1e-15
NEWTON_STEPS = 30
ARC_TOLERANCE = 1e-12
#: Speed below this fraction of the edge's mean speed counts as zero (a degenerate end).
STALL = 1e-9
_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(6)


class OpenConic:
    """A hyperbola or a parabola evaluated exactly (EdgeCurve evaluates them through their
    B-spline approximation, whose tangents are off by some 1e-9 rad): with centre C, axes X,
    Y, P(u) = C + a cosh(u) X + b sinh(u) Y (radii a, b), or P(u) = C + u^2 / (4 f) X + u Y
    (focal length f).  ``derivatives(u)`` -> (P, P', P'') at the parameters u, (k, 3) each."""

    def __init__(self, curve: Part.Curve) -> None:
        self._centre, x, y = (np.array(tuple(v), dtype=float) for v in (curve.Center, curve.XAxis, curve.YAxis))
        self._hyperbola = isinstance(curve, Part.Hyperbola)
        if self._hyperbola:
            self._x, self._y = curve.MajorRadius * x, curve.MinorRadius * y
        else:
            self._x, self._y = x / (4.0 * curve.Focal), y

    def derivatives(self, u) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        u = np.asarray(u, dtype=float).reshape(-1, 1)
        if self._hyperbola:
            cosh, sinh = np.cosh(u), np.sinh(u)
            return self._centre + cosh * self._x + sinh * self._y, sinh * self._x + cosh * self._y, \
                cosh * self._x + sinh * self._y
        ones = np.ones_like(u)
        return self._centre + u * u * self._x + u * self._y, 2.0 * u * self._x + ones * self._y, 2.0 * ones * self._x


class PathCurve:
    """A curved edge of a path, in path direction, in the profile's local frame.

    ``length``; ``frame(s)`` -> (point, unit tangent, signed curvature kappa =
    (x' y'' - y' x'') / |P'|^3, its sign flipped where the path runs against the edge's
    parameter); ``parameter(s)``: the edge parameter at arc length s from the path start;
    ``piece(start, end)``: the stretch as a ``Part.Edge`` of the same curve."""

    def __init__(self, edge: Part.Edge, forward: bool) -> None:
        self.edge = edge
        self.forward = bool(forward)
        self.sign = 1.0 if forward else -1.0
        self.curve = OpenConic(edge.Curve) if isinstance(edge.Curve, (Part.Hyperbola, Part.Parabola)) \
            else EdgeCurve(edge)
        self.first, self.last = float(edge.FirstParameter), float(edge.LastParameter)
        self._u, steps = self._table()
        self._s = np.concatenate([[0.0], np.cumsum(steps)])
        self.length = float(self._s[-1])
        if not self.length > 0.0:
            raise InputError(f"a curved edge ({type(edge.Curve).__name__}) has zero length", argument="base")

    def _breaks(self) -> np.ndarray:
        """The table's parameters: each polynomial span (the B-spline's knots in range) cut in ARC_PIECES."""
        knots = [self.first, self.last]
        curve = self.edge.Curve
        if isinstance(curve, Part.BSplineCurve) and not curve.isPeriodic():
            knots = sorted(set([self.first, self.last] + [k for k in curve.getKnots() if self.first < k < self.last]))
        pieces = [np.linspace(a, b, ARC_PIECES + 1)[:-1] for a, b in zip(knots[:-1], knots[1:])]
        return np.concatenate(pieces + [[self.last]])

    def _integrals(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """The 6-point Gauss-Legendre integral of |P'| over each [a, b]."""
        nodes = 0.5 * (a + b)[:, None] + 0.5 * (b - a)[:, None] * _NODES
        speed = np.linalg.norm(self.curve.derivatives(nodes.ravel())[1], axis=1).reshape(nodes.shape)
        return (0.5 * (b - a)[:, None] * speed * _WEIGHTS).sum(axis=1)

    def _table(self) -> tuple[np.ndarray, np.ndarray]:
        """(breaks, arc length of each piece between them): the pieces of ``_breaks``, each
        halved (up to ARC_LEVELS times) where its integral and its halves' differ by more
        than PIECE_TOLERANCE times the edge's length (the halves' sum is kept)."""
        breaks = self._breaks()
        for level in range(ARC_LEVELS + 1):
            a, b = breaks[:-1], breaks[1:]
            middle = 0.5 * (a + b)
            whole, halves = self._integrals(a, b), self._integrals(a, middle) + self._integrals(middle, b)
            rough = np.abs(whole - halves) > PIECE_TOLERANCE * max(float(halves.sum()), 1e-300)
            if not rough.any() or level == ARC_LEVELS:
                return breaks, halves
            breaks = np.sort(np.concatenate([breaks, middle[rough]]))
        raise AssertionError("unreachable")

    def _arc(self, u: float) -> float:
        """Arc length from the edge's first parameter to u."""
        i = int(np.clip(np.searchsorted(self._u, u, side="right") - 1, 0, len(self._u) - 2))
        a = self._u[i]
        nodes = 0.5 * (a + u) + 0.5 * (u - a) * _NODES
        speed = np.linalg.norm(self.curve.derivatives(nodes)[1], axis=1)
        return float(self._s[i] + (0.5 * (u - a) * speed * _WEIGHTS).sum())

    def parameter(self, s: float) -> float:
        """The edge parameter at arc length s from the path start (clamped to the edge)."""
        distance = s if self.forward else self.length - s
        if distance <= 0.0:
            return self.first
        if distance >= self.length:
            return self.last
        i = int(np.searchsorted(self._s, distance, side="right") - 1)
        lo, hi = float(self._u[i]), float(self._u[i + 1])
        u = lo + (hi - lo) * (distance - self._s[i]) / (self._s[i + 1] - self._s[i])
        for _ in range(NEWTON_STEPS):
            error = self._arc(u) - distance
            if abs(error) <= ARC_TOLERANCE * self.length:
                break
            if error > 0.0:
                hi = u
            else:
                lo = u
            speed = float(np.linalg.norm(self.curve.derivatives([u])[1][0]))
            step = u - error / speed if speed > 0.0 else 0.5 * (lo + hi)
            u = step if lo < step < hi else 0.5 * (lo + hi)
        return u

    def frame(self, s: float) -> tuple[np.ndarray, np.ndarray, float]:
        u = self.parameter(s)
        p, d1, d2 = self.curve.derivatives([u])
        mean = self.length / (self.last - self.first)
        if np.linalg.norm(d1[0]) <= STALL * mean:       # a degenerate end: the limit from inside
            inside = u + (1e-7 if u <= 0.5 * (self.first + self.last) else -1e-7) * (self.last - self.first)
            _, d1, d2 = self.curve.derivatives([inside])
        p, d1, d2 = p[0][:2], d1[0][:2], d2[0][:2]
        speed = float(np.hypot(*d1))
        kappa = float(d1[0] * d2[1] - d1[1] * d2[0]) / speed ** 3
        return p, self.sign * d1 / speed, self.sign * kappa

    def piece(self, start: float, end: float) -> Part.Edge:
        """The stretch [start, end] (arc lengths from the path start) as a ``Part.Edge`` of the
        same curve (an arc stays an arc of its circle)."""
        low, high = sorted((self.parameter(start), self.parameter(end)))
        return Part.Edge(self.edge.Curve, low, high)
