"""Built-in example polylines (pure numpy): the draft's figures and a few typical parts."""
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


def regular_polygon(sides: int = 6, radius: float = 10.0) -> FloatArray:
    """Regular polygon, first vertex on the +x axis, counter-clockwise."""
    a = 2.0 * np.pi * np.arange(sides) / sides
    return radius * np.c_[np.cos(a), np.sin(a)]


def pentagram_outline(radius: float = 10.0) -> FloatArray:
    """Outline of the regular pentagram: 10 vertices, the first a tip (on +y).

    Tips turn by 144 deg, the inner (reflex) vertices by -72 deg; the inner vertices lie on
    the circle of radius r cos 72 / cos 36.
    """
    inner = radius * np.cos(np.radians(72.0)) / np.cos(np.radians(36.0))
    a = np.radians(90.0 + 36.0 * np.arange(10))
    r = np.where(np.arange(10) % 2 == 0, radius, inner)
    return np.c_[r * np.cos(a), r * np.sin(a)]


def slot(length: float = 40.0, width: float = 10.0) -> FloatArray:
    """Rectangle of a slot, to be rounded into a stadium-like slot."""
    return np.array([[0.0, 0.0], [length, 0.0], [length, width], [0.0, width]])


def cam_profile() -> FloatArray:
    """A cam-like closed polyline with convex and reflex corners."""
    return np.array(
        [[0, 0], [30, -4], [46, 6], [40, 18], [28, 14], [18, 26], [4, 22], [8, 10]], dtype=float
    )


def space_polyline() -> FloatArray:
    """A non-planar open 3D polyline (corners in different planes)."""
    return np.array(
        [[0, 0, 0], [20, 0, 0], [20, 20, 0], [20, 20, 20], [0, 30, 30], [-10, 0, 40]], dtype=float
    )
