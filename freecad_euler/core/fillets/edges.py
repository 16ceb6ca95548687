"""The edges of a path: straight lines between its vertices, or curved edges.

A path is its vertices P_0, P_1, ... and, per edge k from P_k to P_(k+1) (a closed path's
last edge back to P_0), either a straight line (the chord) or a curved edge: anything with
an arc length ``length`` and a ``frame(s)`` giving point, unit tangent and signed curvature
at arc length s from P_k (``CurvedEdge``; ``CircularArc`` is the exact one for arcs of
circles).  What a rounded path keeps of a curved edge is a ``CurveStretch``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Optional, Protocol

import numpy as np
from numpy.typing import NDArray

from .. import checks
from ..errors import InputError

FloatArray = NDArray[np.float64]


class CurvedEdge(Protocol):
    """A curved edge of a path, in path direction."""

    length: float

    def frame(self, s: float) -> tuple[FloatArray, FloatArray, float]:
        """(point, unit tangent, signed curvature) at arc length s in [0, length] from the start."""
        ...


@dataclass(frozen=True)
class CircularArc:
    """An arc of a circle in path direction: centre, radius r > 0, start angle phi_0 and
    signed sweep (> 0 counter-clockwise).  At arc length s: phi = phi_0 + s / r * sign,
    P = C + r (cos phi, sin phi), T = sign (-sin phi, cos phi), kappa = sign / r."""

    center: tuple[float, float]
    radius: float
    start_angle: float
    sweep: float

    @property
    def length(self) -> float:
        return abs(self.sweep) * self.radius

    def frame(self, s: float) -> tuple[FloatArray, FloatArray, float]:
        sign = 1.0 if self.sweep > 0 else -1.0
        phi = self.start_angle + sign * s / self.radius
        c, d = np.cos(phi), np.sin(phi)
        point = np.asarray(self.center, dtype=float) + self.radius * np.array([c, d])
        return point, sign * np.array([-d, c]), sign / self.radius


@dataclass(slots=True, eq=False)
class CurveStretch:
    """The kept stretch [start, end] (arc lengths from the edge's start) of curved edge ``edge``."""

    edge: int
    start: float
    end: float
    corner: Optional[int] = None


class PathEdges:
    """The checked vertices and edges of a path: ``points`` (m, 2|3), ``closed``, ``curves``
    {edge index: CurvedEdge} (planar paths only), ``lengths`` per edge (chord or arc length)."""

    def __init__(self, points: object, curves: Optional[Mapping[int, CurvedEdge]], closed: bool) -> None:
        pts = checks.as_points(points, "polyline")
        if closed and len(pts) > 1 and np.array_equal(pts[0], pts[-1]):
            pts = pts[:-1]
        self.points = pts
        self.closed = closed
        self.vertex_count = m = len(pts)
        self.edge_count = m if closed else m - 1
        self.curves = self._curves(curves or {})
        if m < (3 if not self.curves else 2) or self.edge_count < 2:
            raise InputError(f"polyline: at least {3 if not self.curves else 2} points and two edges are needed, "
                             f"got {m} points", argument="points")
        ends = np.roll(pts, -1, axis=0)[: self.edge_count]
        self.chords = ends - pts[: self.edge_count]
        straight = np.ones(self.edge_count, dtype=bool)
        straight[list(self.curves)] = False
        zero = np.flatnonzero(straight & ~self.chords.any(axis=1))
        if zero.size:
            i = int(zero[0])
            raise InputError(f"repeated point, the edge {i}-{(i + 1) % m} has zero length", argument="points",
                             corner=(i + 1) % m)
        lines = np.flatnonzero(straight)
        checks.check_lengths(self.chords[lines], lambda j: f"polyline: the edge {lines[j]}-{(lines[j] + 1) % m}")
        self.straight = straight
        self.lengths = np.sqrt(np.einsum("ij,ij->i", self.chords, self.chords))
        for k, curve in self.curves.items():
            self.lengths[k] = curve.length

    def _curves(self, curves: Mapping[int, CurvedEdge]) -> dict[int, CurvedEdge]:
        if not curves:
            return {}
        if self.points.shape[1] != 2:
            raise InputError("a path with curved edges must be planar (2D points)", argument="curves")
        checked = {}
        for key, curve in curves.items():
            if isinstance(key, (bool, np.bool_)) or not isinstance(key, (int, np.integer)) or \
                    not 0 <= int(key) < self.edge_count:
                raise InputError(f"curved edge {key!r} is not an edge of the path (0 to {self.edge_count - 1})",
                                 argument="curves")
            checked[int(key)] = curve
        return checked

    def edges_at(self, vertex: NDArray[np.int_]) -> tuple[NDArray[np.int_], NDArray[np.int_]]:
        """The edges into and out of each vertex."""
        return (vertex - 1) % self.edge_count, vertex % self.edge_count

    def tangents(self, vertex: int) -> tuple[FloatArray, FloatArray]:
        """Unit tangents of the edges into and out of a vertex."""
        k_in, k_out = (vertex - 1) % self.edge_count, vertex % self.edge_count
        t_in = self.curves[k_in].frame(self.curves[k_in].length)[1] if k_in in self.curves else self.chords[k_in]
        t_out = self.curves[k_out].frame(0.0)[1] if k_out in self.curves else self.chords[k_out]
        return t_in / np.linalg.norm(t_in), t_out / np.linalg.norm(t_out)

    def state(self, edge: int, s: float) -> tuple[FloatArray, FloatArray, float]:
        """(point, unit tangent, signed curvature) on ``edge`` at arc length s from its start."""
        if edge in self.curves:
            return self.curves[edge].frame(s)
        t = self.chords[edge] / self.lengths[edge]
        start = self.points[edge]
        return start + s * t, t, 0.0
