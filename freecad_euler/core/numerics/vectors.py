"""Small vector helpers of the blends: lengths and directions without underflow or overflow."""
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


def norm(v: FloatArray) -> float:
    """|v| without underflow or overflow in the squares."""
    top = float(np.abs(v).max())
    return top * float(np.sqrt((v / top) @ (v / top))) if top > 0.0 else 0.0


def unit_vector(v: FloatArray) -> FloatArray:
    """v / |v| for a non-zero v, scaled first like norm."""
    w = v / np.abs(v).max()
    return w / np.sqrt(w @ w)


def perpendicular(u: FloatArray) -> FloatArray:
    """A unit vector perpendicular to the unit vector u (3D)."""
    return unit_vector(np.cross(u, np.eye(3)[int(np.argmin(np.abs(u)))]))


def angle_between(u: FloatArray, v: FloatArray) -> float:
    """The angle (rad) between two vectors of 2 or 3 coordinates, from atan2 (pi if one is zero)."""
    if not (u.any() and v.any()):
        return float(np.pi)
    u, v = unit_vector(u), unit_vector(v)
    cross = u[0] * v[1] - u[1] * v[0] if len(u) == 2 else norm(np.cross(u, v))
    return float(np.arctan2(abs(cross), u @ v))
