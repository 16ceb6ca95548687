"""Part edges evaluated in numpy: points, derivatives, tangents, curvature, arc length.

Each edge's curve is read once (its poles, knots and weights, or a conic's
frame) and evaluated at all parameters at once, in global coordinates (an
edge's ``Curve`` carries the placement of its shape):

* lines: P(u) = A + (u - u0) / (u1 - u0) (B - A) between the edge's ends;
* circles and ellipses: P(u) = C + a cos(u) X + b sin(u) Y (a = b = r for a circle);
* B-spline and Bezier curves with the core's evaluation; a rational curve
  through homogeneous coordinates: with Q(u) = sum w_i P_i N_i(u) and
  w(u) = sum w_i N_i(u), P = Q / w, P' = (Q' - w' P) / w and
  P'' = (Q'' - 2 w' P' - w'' P) / w; a periodic B-spline in its
  non-periodic form (the same curve); a B-spline of one span on [k0, k1]
  as the Bezier curve of its poles at t = (u - k0) / (k1 - k0);
* any other curve through its B-spline form (``Curve.toBSpline``).

From P' and P'': the unit tangent T = P' / |P'|, the curvature vector
kappa N = (P' x P'') x P' / |P'|^4 (towards the centre of curvature, of
length kappa = |P' x P''| / |P'|^3) and, in a plane of unit normal n, the
signed curvature (P' x P'') . n / |P'|^3.  Arc length is the integral of
|P'| (Gauss-Legendre between consecutive samples).

``curvature_maxima`` finds the largest-curvature point of each fillet on a
set of edges (what the comb marks).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike

import FreeCAD
import Part

from freecad_euler.core.curves.bezier import bezier_derivatives
from freecad_euler.core.curves.bspline import bspline_derivatives
from freecad_euler.core.curves.segments import SegmentKind

#: How an EdgeCurve evaluates a circle or an ellipse (lines, Bézier and B-spline curves: SegmentKind).
CONIC = "conic"
#: Distance (mm) within which two edge ends join.
JOIN_TOLERANCE = 1e-7
SAMPLES = 64              # samples per curved edge when looking for curvature maxima
REFINE_STEPS = 40
FLAT_TOLERANCE = 1e-3     # relative variation below which curvature counts as constant
GOLDEN = 0.6180339887498949
_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(6)


def is_line(edge: Part.Edge) -> bool:
    """Whether an edge is straight (a line or a line segment)."""
    return isinstance(edge.Curve, (Part.Line, Part.LineSegment))


def _vector(v: FreeCAD.Vector) -> np.ndarray:
    return np.array([v.x, v.y, v.z], dtype=float)


class EdgeCurve:
    """A Part edge's curve, evaluated in numpy: ``derivatives(u)`` -> (P, P', P'') at u."""

    def __init__(self, edge: Part.Edge) -> None:
        """Read ``edge``'s curve once: a line's ends, a conic's frame, or the homogeneous
        poles (and knots) of a Bezier or B-spline curve (any other curve's B-spline form)."""
        self.first, self.last = float(edge.FirstParameter), float(edge.LastParameter)
        curve = edge.Curve
        self._map = None
        if is_line(edge):
            self._line = (_vector(edge.valueAt(self.first)), _vector(edge.valueAt(self.last)))
            self._kind = SegmentKind.LINE
        elif isinstance(curve, (Part.Circle, Part.Ellipse)):
            a, b = ((curve.Radius,) * 2 if isinstance(curve, Part.Circle)
                    else (curve.MajorRadius, curve.MinorRadius))
            self._conic = (_vector(curve.Center), a * _vector(curve.XAxis), b * _vector(curve.YAxis))
            self._kind = CONIC
        elif isinstance(curve, Part.BezierCurve):
            self._homogeneous = _homogeneous(curve.getPoles(), curve.getWeights())
            self._kind = SegmentKind.BEZIER
        else:
            if not isinstance(curve, Part.BSplineCurve):
                curve = curve.toBSpline(self.first, self.last)
                self._map = (curve.FirstParameter, curve.LastParameter)
            self._bspline(curve)

    def _bspline(self, curve: Part.BSplineCurve) -> None:
        """A B-spline of one span (two knots, clamped as every non-periodic OpenCASCADE
        B-spline) is evaluated as the Bezier curve of its poles on t = (u - k0) / (k1 - k0)."""
        self._period = None
        self._kind = SegmentKind.BSPLINE
        if curve.isPeriodic():
            self._period = (curve.FirstParameter, curve.LastParameter - curve.FirstParameter)
            curve = curve.copy()
            curve.setNotPeriodic()
        self._degree = int(curve.Degree)
        knots = curve.getKnots()
        self._knots = np.repeat(knots, curve.getMultiplicities()).astype(float)
        self._homogeneous = _homogeneous(curve.getPoles(), curve.getWeights())
        if self._period is None and len(knots) == 2:
            lo, hi = self._map or (self.first, self.last)
            k0, k1 = knots
            self._map = ((lo - k0) / (k1 - k0), (hi - k0) / (k1 - k0))
            self._kind = SegmentKind.BEZIER

    def _curve_parameters(self, u: np.ndarray) -> np.ndarray:
        """Edge parameters -> parameters of the evaluated curve."""
        if self._map is not None:
            lo, hi = self._map
            u = lo + (u - self.first) * (hi - lo) / (self.last - self.first)
        if self._kind is SegmentKind.BSPLINE and self._period is not None:
            start, period = self._period
            wrapped = start + np.mod(u - start, period)
            u = np.where((wrapped == start) & (u > start), start + period, wrapped)
        return u

    def derivatives(self, u: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(P, P', P'') at the edge parameters u (module docstring).

        Parameters
        ----------
        u : float or array_like, shape (k,)
            Edge parameters, within ``[first, last]``.

        Returns
        -------
        (P, P', P'') : three ndarrays of shape (k, 3)
            Global points and derivatives by the edge parameter.
        """
        u = np.atleast_1d(np.asarray(u, dtype=float))
        if self._kind is SegmentKind.LINE:
            a, b = self._line
            rate = (b - a) / (self.last - self.first)
            return a + (u - self.first)[:, None] * rate, np.tile(rate, (len(u), 1)), np.zeros((len(u), 3))
        if self._kind is CONIC:
            centre, x, y = self._conic
            c, s = np.cos(u)[:, None], np.sin(u)[:, None]
            return centre + c * x + s * y, -s * x + c * y, -c * x - s * y
        t = self._curve_parameters(u)
        if self._kind is SegmentKind.BEZIER:
            q = bezier_derivatives(self._homogeneous, t, 2)
        else:
            q = bspline_derivatives(self._homogeneous, self._knots, self._degree, t, 2)
        derivs = _rational(*q)
        if self._map is not None:
            lo, hi = self._map
            rate = (hi - lo) / (self.last - self.first)
            derivs = (derivs[0], derivs[1] * rate, derivs[2] * rate * rate)
        return derivs

    def parameters(self, count: int, forward: bool = True) -> np.ndarray:
        """``count`` (>= 2) evenly spaced edge parameters, from the edge's start (or its end)."""
        u = np.linspace(self.first, self.last, max(int(count), 2))
        return u if forward else u[::-1]


def _homogeneous(poles: Sequence[FreeCAD.Vector], weights: Sequence[float]) -> np.ndarray:
    """Poles and weights -> rows (w x, w y, w z, w)."""
    w = np.asarray(weights, dtype=float)[:, None]
    return np.hstack([np.array([tuple(p) for p in poles], dtype=float) * w, w])


def _rational(q: np.ndarray, q1: np.ndarray, q2: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Homogeneous (Q, w) and their derivatives -> (P, P', P'')."""
    w, w1, w2 = q[:, 3:], q1[:, 3:], q2[:, 3:]
    p = q[:, :3] / w
    p1 = (q1[:, :3] - w1 * p) / w
    p2 = (q2[:, :3] - 2.0 * w1 * p1 - w2 * p) / w
    return p, p1, p2


@dataclass(frozen=True)
class EdgeSamples:
    """One edge sampled along its direction of travel (global coordinates)."""

    parameters: np.ndarray   # (k,) edge parameters
    points: np.ndarray       # (k, 3)
    d1: np.ndarray           # (k, 3) first derivative along the travel
    d2: np.ndarray           # (k, 3) second derivative

    @property
    def speed(self) -> np.ndarray:
        """|P'| at each sample."""
        return np.linalg.norm(self.d1, axis=1)

    @property
    def tangents(self) -> np.ndarray:
        """Unit tangents along the travel (zero where the speed is zero)."""
        speed = self.speed[:, None]
        return np.divide(self.d1, speed, out=np.zeros_like(self.d1), where=speed > 0)

    @property
    def curvature_vectors(self) -> np.ndarray:
        """kappa N = (P' x P'') x P' / |P'|^4: towards the centre, of length kappa."""
        speed2 = np.einsum("ij,ij->i", self.d1, self.d1)[:, None]
        vectors = np.cross(np.cross(self.d1, self.d2), self.d1)
        return np.divide(vectors, speed2 * speed2, out=np.zeros_like(vectors), where=speed2 > 0)

    @property
    def curvature(self) -> np.ndarray:
        """Unsigned curvature kappa = |P' x P''| / |P'|^3."""
        return _per_speed_cubed(np.linalg.norm(np.cross(self.d1, self.d2), axis=1), self.speed)

    def signed_curvature(self, normal: ArrayLike) -> np.ndarray:
        """Curvature signed in the plane of unit normal n: (P' x P'') . n / |P'|^3."""
        return _per_speed_cubed(np.cross(self.d1, self.d2) @ np.asarray(normal, dtype=float),
                                self.speed)


def _per_speed_cubed(values: np.ndarray, speed: np.ndarray) -> np.ndarray:
    """values / |P'|^3 (zero where the speed is zero)."""
    cube = speed ** 3
    return np.divide(values, cube, out=np.zeros_like(values), where=cube > 0)


def sample_edge(edge: Part.Edge, count: int, forward: bool = True,
                curve: Optional[EdgeCurve] = None) -> EdgeSamples:
    """``EdgeSamples`` of ``edge`` at ``count`` evenly spaced parameters.

    Parameters
    ----------
    edge : Part.Edge
    count : int
        Number of samples (at least 2), the edge's ends included.
    forward : bool
        Sample from the edge's start; else from its end (P' changes sign, P'' does not).
    curve : EdgeCurve, optional
        ``edge``'s curve if already read (else read here).

    Returns
    -------
    EdgeSamples
    """
    curve = curve or EdgeCurve(edge)
    u = curve.parameters(count, forward)
    p, d1, d2 = curve.derivatives(u)
    return EdgeSamples(u, p, d1 if forward else -d1, d2)


def arc_lengths(curve: EdgeCurve, u: ArrayLike) -> np.ndarray:
    """Arc length from u[0] to each parameter of the increasing (or decreasing) array u.

    The integral of |P'| between consecutive parameters by 6-point Gauss-Legendre
    quadrature, summed.

    Parameters
    ----------
    curve : EdgeCurve
    u : array_like, shape (k,)
        Monotone edge parameters.

    Returns
    -------
    ndarray, shape (k,)
        Non-decreasing, starting at 0.
    """
    u = np.asarray(u, dtype=float)
    a, b = u[:-1, None], u[1:, None]
    nodes = 0.5 * (a + b) + 0.5 * (b - a) * _GAUSS_NODES
    speed = np.linalg.norm(curve.derivatives(nodes.ravel())[1], axis=1).reshape(nodes.shape)
    steps = (0.5 * np.abs(b - a) * speed * _GAUSS_WEIGHTS).sum(axis=1)
    return np.concatenate([[0.0], np.cumsum(steps)])


def edge_ends(edge: Part.Edge) -> tuple[FreeCAD.Vector, FreeCAD.Vector]:
    """The points at the edge's first and last parameter (whatever its orientation)."""
    return edge.valueAt(edge.FirstParameter), edge.valueAt(edge.LastParameter)


def _close(p: FreeCAD.Vector, q: FreeCAD.Vector) -> bool:
    return (p - q).Length <= JOIN_TOLERANCE


def chains(edges: Iterable[Part.Edge]) -> list[tuple[bool, list[tuple[Part.Edge, bool]]]]:
    """Edges -> [(closed, [(edge, forward)])] joined end to start, in travel order.

    A chain starts with the first edge left over, along its orientation, and grows at
    either end by any edge with an end within ``JOIN_TOLERANCE`` of it.

    Parameters
    ----------
    edges : iterable of Part.Edge

    Returns
    -------
    list of (bool, list of (Part.Edge, bool))
        Per chain: whether it is closed (its ends meet) and its edges in travel order,
        each with whether it is travelled from its first parameter to its last.
    """
    left = list(edges)
    ends = {id(e): edge_ends(e) for e in left}
    result = []
    while left:
        first = left.pop(0)
        chain = [(first, first.Orientation != "Reversed")]
        grown = True
        while grown:
            grown = False
            tail_edge, tail_forward = chain[-1]
            tail = ends[id(tail_edge)][1 if tail_forward else 0]
            head_edge, head_forward = chain[0]
            head = ends[id(head_edge)][0 if head_forward else 1]
            for i, edge in enumerate(left):
                start, end = ends[id(edge)]
                if _close(start, tail) or _close(end, tail):
                    chain.append((left.pop(i), _close(start, tail)))
                    grown = True
                    break
                if _close(end, head) or _close(start, head):
                    chain.insert(0, (left.pop(i), _close(end, head)))
                    grown = True
                    break
        first_edge, first_forward = chain[0]
        last_edge, last_forward = chain[-1]
        closed = _close(ends[id(first_edge)][0 if first_forward else 1],
                        ends[id(last_edge)][1 if last_forward else 0])
        result.append((closed and (len(chain) > 1 or edge_is_closed(first_edge)), chain))
    return result


def edge_is_closed(edge: Part.Edge) -> bool:
    """Whether the edge's ends meet (within ``JOIN_TOLERANCE``)."""
    start, end = edge_ends(edge)
    return _close(start, end)


def _refine(curve: EdgeCurve, a: float, b: float) -> tuple[float, float]:
    """Golden-section search for the largest curvature between parameters a and b."""
    def kappa(u: float) -> float:
        p, d1, d2 = curve.derivatives([u])
        return float(EdgeSamples(np.array([u]), p, d1, d2).curvature[0])

    if a > b:
        a, b = b, a
    c, d = b - GOLDEN * (b - a), a + GOLDEN * (b - a)
    fc, fd = kappa(c), kappa(d)
    for _ in range(REFINE_STEPS):
        if fc >= fd:
            b, d, fd = d, c, fc
            c = b - GOLDEN * (b - a)
            fc = kappa(c)
        else:
            a, c, fc = c, d, fd
            d = a + GOLDEN * (b - a)
            fd = kappa(d)
    u = 0.5 * (a + b)
    return u, kappa(u)


def _local_maxima(values: Sequence[float], closed: bool, tolerance: float) -> list[int]:
    """Indices of local maxima (a plateau counts once, at its middle)."""
    n = len(values)
    found = []
    i = 0
    while i < n:
        j = i
        while j + 1 < n and abs(values[j + 1] - values[i]) <= tolerance:
            j += 1
        if closed:
            before, after = values[(i - 1) % n], values[(j + 1) % n]
        else:
            before = values[i - 1] if i > 0 else -1.0
            after = values[j + 1] if j + 1 < n else -1.0
        if values[i] > before + tolerance and values[i] > after + tolerance:
            found.append((i + j) // 2)
        i = j + 1
    return found


def curvature_maxima(edges: Iterable[Part.Edge]) -> list[tuple[FreeCAD.Vector, float]]:
    """[(point, curvature)]: the largest-curvature point of each fillet on ``edges``.

    The curved edges are chained; along each chain the unsigned curvature is
    sampled (a joint once) and every local maximum is one fillet's extremum
    (neighbouring fillets without a straight piece between them meet at an
    inflection, a minimum).  A maximum inside an edge is refined by
    golden-section search; one at a joint is exact already.  Curves of
    (nearly) constant curvature, such as circles, give nothing.

    Parameters
    ----------
    edges : iterable of Part.Edge
        Straight edges are left out.

    Returns
    -------
    list of (FreeCAD.Vector, float)
        Per maximum, its global point and its curvature (1/mm).
    """
    marks = []
    for closed, chain in chains([e for e in edges if not is_line(e)]):
        rows_edge, rows_u, values = [], [], []
        curves = {}
        for index, (edge, forward) in enumerate(chain):
            curve = curves[index] = EdgeCurve(edge)
            samples = sample_edge(edge, SAMPLES + 1, forward, curve)
            skip = 1 if rows_u else 0
            rows_edge += [index] * (len(samples.parameters) - skip)
            rows_u += samples.parameters[skip:].tolist()
            values += samples.curvature[skip:].tolist()
        if closed and len(values) > 1:
            rows_edge, rows_u, values = rows_edge[:-1], rows_u[:-1], values[:-1]
        if not values:
            continue
        kmax, kmin = max(values), min(values)
        if kmax <= 0 or kmax - kmin <= FLAT_TOLERANCE * kmax:
            continue
        for i in _local_maxima(values, closed, 1e-9 * kmax):
            if values[i] < FLAT_TOLERANCE * kmax:
                continue
            index, u, k = rows_edge[i], rows_u[i], values[i]
            neighbours = [j for j in (i - 1, i + 1) if 0 <= j < len(values)]
            if len(neighbours) == 2 and all(rows_edge[j] == index for j in neighbours):
                ur, kr = _refine(curves[index], rows_u[neighbours[0]], rows_u[neighbours[1]])
                if kr >= k:
                    u, k = ur, kr
            marks.append((FreeCAD.Vector(*curves[index].derivatives([u])[0][0]), k))
    return marks
