"""Independent checks of a rounded corner, shared by the core tests."""
from __future__ import annotations

import numpy as np

from freecad_euler.core import Segment

SAMPLES = 801
GAUSS_X, GAUSS_W = np.polynomial.legendre.leggauss(30)


def quadrature(function, a, b, panels=64):
    """Composite 30-point Gauss-Legendre rule on `panels` equal panels (independent of the core)."""
    edges = np.linspace(a, b, panels + 1)
    lo, hi = edges[:-1, None], edges[1:, None]
    t = 0.5 * (lo + hi) + 0.5 * (hi - lo) * GAUSS_X
    return float((0.5 * (hi - lo) * GAUSS_W * function(t)).sum())


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def angle_between(u, v) -> float:
    u, v = unit(u), unit(v)
    if len(u) == 2:
        return abs(np.arctan2(u[0] * v[1] - u[1] * v[0], u @ v))
    return np.arctan2(np.linalg.norm(np.cross(u, v)), u @ v)


def mirror(points, corner, normal):
    """Reflection in the bisector: the line (plane) through the corner normal to `normal`."""
    offset = (np.asarray(points) - corner) @ normal
    return points - 2.0 * np.multiply.outer(offset, normal)


def sampled(segment: Segment, count: int = SAMPLES):
    t = segment.parameters(count)
    p, d1, d2 = segment.derivatives(t, 2)
    return t, p, d1, segment.curvature(t)


def check_fillet(pieces: list[Segment], a, b, c, setback: float) -> dict:
    """Assert the properties of one G2 corner fillet checked below; return the measured figures."""
    a, b, c = (np.asarray(x, dtype=float) for x in (a, b, c))
    t_in, t_out = unit(b - a), unit(c - b)
    size = setback
    first, last = pieces[0], pieces[-1]
    figures = {}
    # float floor: coordinates of magnitude |B| carry an absolute rounding of eps |B|
    eps_abs = 4.0 * np.finfo(float).eps * max(np.abs(b).max(), size)
    edge = np.linalg.norm(first.poles[1] - first.poles[0])
    angle_tol = 1e-12 + eps_abs / edge
    length_tol = 1e-12 * size + eps_abs

    # ends on the edges, at the setback from the corner
    for point, direction in ((first.start, -t_in), (last.end, t_out)):
        along = (point - b) @ direction
        off = np.linalg.norm(point - b - along * direction)
        assert off <= length_tol, f"end off its edge by {off / size:.3g} x size"
        assert abs(along - setback) <= length_tol
    figures["end_offset"] = 0.0

    # tangent continuity with the edges
    _, d_start = first.derivatives([first.domain[0]], 1)
    _, d_end = last.derivatives([last.domain[1]], 1)
    tangent_err = max(angle_between(d_start[0], t_in), angle_between(d_end[0], t_out))
    assert tangent_err <= angle_tol, f"tangent error {tangent_err:.3g} rad"

    # zero curvature where the fillet meets the lines
    k0 = abs(first.curvature([first.domain[0]])[0])
    k1 = abs(last.curvature([last.domain[1]])[0])
    curvature_tol = 1e-9 + 4.0 * eps_abs * size / edge**2
    assert k0 * size <= curvature_tol and k1 * size <= curvature_tol, (k0 * size, k1 * size)

    # joints inside the fillet (Bézier halves): G2
    joint_jump = 0.0
    for left, right in zip(pieces, pieces[1:]):
        assert np.array_equal(left.end, right.start)
        dl = left.derivatives([left.domain[1]], 1)[1][0]
        dr = right.derivatives([right.domain[0]], 1)[1][0]
        assert angle_between(dl, dr) <= angle_tol
        jump = abs(left.curvature([left.domain[1]])[0] - right.curvature([right.domain[0]])[0])
        joint_jump = max(joint_jump, jump * size)
    assert joint_jump <= curvature_tol, joint_jump
    figures["joint_jump"] = joint_jump

    # |curvature| rises to one maximum at the bisector, then falls (sampled densely)
    curv = []
    pts = []
    for piece in pieces:
        _, p, _, k = sampled(piece)
        curv.append(np.abs(k))
        pts.append(p)
    k = np.concatenate(curv)
    p = np.concatenate(pts)
    top = np.argmax(k)
    scale = k.max()
    rise, fall = np.diff(k[: top + 1]), np.diff(k[top:])
    assert rise.min(initial=0.0) >= -1e-9 * scale, "curvature not monotone on the first half"
    assert fall.max(initial=0.0) <= 1e-9 * scale, "curvature not monotone on the second half"
    bisector_normal = unit(t_in + t_out)
    if len(pieces) == 2:
        apex = pieces[0].end
        middle = (SAMPLES - 1, SAMPLES)
    else:
        lo, hi = pieces[0].domain
        apex = pieces[0].points([0.5 * (lo + hi)])[0]
        middle = ((SAMPLES - 1) // 2,)
    assert abs((apex - b) @ bisector_normal) <= length_tol, "apex off the bisector"
    assert top in middle or np.isclose(k[top], k[middle[0]], rtol=1e-12, atol=0.0), "extremum not on the bisector"
    figures["deviation"] = float(np.linalg.norm(apex - b))

    # mirror symmetry in the bisector
    if len(pieces) == 2:
        mirrored = mirror(pieces[0].poles[::-1], b, bisector_normal)
        sym = np.abs(mirrored - pieces[1].poles).max()
    else:
        mirrored = mirror(pieces[0].poles[::-1], b, bisector_normal)
        sym = np.abs(mirrored - pieces[0].poles).max()
    assert sym <= 1e-12 * size + eps_abs, f"asymmetry {sym:.3g}"
    figures["symmetry"] = sym / size
    figures["tangent"] = tangent_err
    figures["kappa_max"] = scale
    return figures


def corner_pieces(result, vertex: int) -> list[Segment]:
    return [s for s in result.segments if s.corner == vertex]
