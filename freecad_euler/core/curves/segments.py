"""Segment records of a rounded path, with their evaluation.

Every piece of a fillet result is a Segment: kind "line" (degree 1, two poles),
"bezier" (degree n, n + 1 poles, t in [0, 1]) or "bspline" (clamped knots, t over the
knot domain).  A straight line is evaluated as a degree-1 Bézier curve.
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from typing import Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .bezier import bezier_derivatives
from .bspline import bspline_derivatives
from .curvature import curvature, integrate

FloatArray = NDArray[np.float64]



class SegmentKind(StrEnum):
    """What a Segment record is; the values compare equal to the plain strings."""

    LINE = "line"
    BEZIER = "bezier"
    BSPLINE = "bspline"


@dataclass(slots=True, eq=False)
class Segment:
    """One piece of a path: kind, degree, poles (k x 2 or k x 3), knots, corner index."""

    kind: SegmentKind
    degree: int
    poles: FloatArray
    knots: Optional[FloatArray] = None
    corner: Optional[int] = None

    @property
    def domain(self) -> tuple[float, float]:
        """Parameter interval: [0, 1] for lines and Bézier curves, the knot domain else."""
        if self.knots is None:
            return 0.0, 1.0
        return float(self.knots[self.degree]), float(self.knots[-self.degree - 1])

    @property
    def breaks(self) -> FloatArray:
        """Parameters of the polynomial pieces' ends (distinct knots in the domain)."""
        if self.knots is None:
            return np.array([0.0, 1.0])
        lo, hi = self.domain
        k = np.unique(self.knots)
        return k[(k >= lo) & (k <= hi)]

    @property
    def start(self) -> FloatArray:
        return self.poles[0]

    @property
    def end(self) -> FloatArray:
        return self.poles[-1]

    def parameters(self, count: int) -> FloatArray:
        """count parameters spread evenly over the domain."""
        lo, hi = self.domain
        return np.linspace(lo, hi, count)

    def derivatives(self, t: ArrayLike, order: int = 2) -> list[FloatArray]:
        """[P(t), P'(t), ..., P^(order)(t)]."""
        if self.knots is None:
            return bezier_derivatives(self.poles, t, order)
        return bspline_derivatives(self.poles, self.knots, self.degree, t, order)

    def points(self, t: ArrayLike) -> FloatArray:
        return self.derivatives(t, 0)[0]

    def curvature(self, t: ArrayLike) -> FloatArray:
        """Signed curvature (2D) or unsigned curvature (3D) at t."""
        _, d1, d2 = self.derivatives(t, 2)
        return curvature(d1, d2)

    def speed(self, t: ArrayLike) -> FloatArray:
        """|P'(t)|."""
        return np.linalg.norm(self.derivatives(t, 1)[1], axis=-1)

    def length(self) -> float:
        """Arc length: integral of |P'(t)| over the domain."""
        return integrate(self.speed, self.breaks)
