"""The space JOINT split (splits.py, in space): two planar halves, each in the plane of the
joint tangent T_J and its end tangent, meeting at J with curvature 0 (so G2 in space for any
two planes), |kappa| falling to 0 at J and rising after it.

With unit chord d (the frame of the unit chord: d = e_1) and the halves' unit-edge chords
H_1(T_J) (the half from J along -T_J ending along -T_S, reversed) and H_2(T_J) (from J along
T_J ending along T_E),

    d = l_2 H_2(T_J) - l_1 H_1(T_J),   l_1, l_2 > 0,

so d . (H_1 x H_2) = 0: sign changes on a grid of T_J (JOINT_POLAR polar angles from d,
JOINT_AZIMUTH azimuths about it), each refined in the azimuth by regula falsi
(numerics.roots.illinois), then l_1, l_2 by least squares and the residual checked.  Each
half may be a chain half of several Euler pieces (euler_chain.py, piece k stepping its
turning angles by rate^k dtheta, which turns about `pieces` times as far with the same
per-vertex turning), and may turn the long way round (more than pi, for tangents both
nearly against the chord).
"""
from __future__ import annotations

from typing import Iterator

import numpy as np
from numpy.typing import NDArray

from ..methods import EulerMethod
from ..numerics.roots import illinois
from ..numerics.vectors import perpendicular
from .euler_chain import chain_turnings, half_step
from .records import HalfSplit, Kind
from .splits import half_ends, half_polygons_signed

FloatArray = NDArray[np.float64]

#: Grid of the joint tangent T_J: polar angles from the chord and azimuths about it.
JOINT_POLAR = 36
JOINT_AZIMUTH = 72
#: Relative residual of the chord equation accepted after refinement.
JOINT_RESIDUAL = 1e-12
#: Width (rad) of the azimuth's bracket at which its refinement stops.
AZIMUTH_XTOL = 1e-14


def _space_halves(u: FloatArray, t_s: FloatArray, t_e: FloatArray, n: int, method: EulerMethod, pieces: int,
                  rate: float, long: tuple[bool, bool] = (False, False)) -> list:
    """For joint tangents u (..., 3): per half, its unit-edge chord H (the reversed half from
    J along -u ending along -T_S, the half from J along u ending along T_E), its signed
    turning beta (towards the in-plane axis f: acos(u . t) in [0, pi], or, the long way
    round, that angle - 2 pi, which ends along the same tangent) and the axis f."""
    out = []
    for t, sign, way in ((t_s, -1.0, long[0]), (t_e, 1.0, long[1])):
        cos = np.clip(u @ t, -1.0, 1.0)
        beta = np.arccos(cos) - (2.0 * np.pi if way else 0.0)
        side = t - cos[..., None] * u
        length = np.linalg.norm(side, axis=-1, keepdims=True)
        axis = sign * side / np.where(length > 0.0, length, 1.0)
        h, _ = half_ends(beta, n, method, pieces, rate)
        out.append((h.real[..., None] * (sign * u) + h.imag[..., None] * axis, beta, axis))
    return out


def space_joint_splits(t_s: FloatArray, t_e: FloatArray, d: FloatArray, n: int, method: EulerMethod,
                       pieces: int = 1, rate: float = 1.0,
                       long: tuple[bool, bool] = (False, False)) -> Iterator[HalfSplit]:
    """The space joint splits of polygon size n (module docstring), in plan order (the grid's
    order of polar angle, then azimuth)."""
    e2 = perpendicular(d)
    e3 = np.cross(d, e2)
    polar = (np.arange(JOINT_POLAR) + 0.5) * np.pi / JOINT_POLAR
    step = 2.0 * np.pi / JOINT_AZIMUTH
    azimuth = np.arange(JOINT_AZIMUTH) * step

    def tangents(p: FloatArray, a: FloatArray) -> FloatArray:
        p, a = np.broadcast_arrays(p, a)
        return (np.cos(p)[..., None] * d + (np.sin(p) * np.cos(a))[..., None] * e2
                + (np.sin(p) * np.sin(a))[..., None] * e3)

    def residual(u: FloatArray) -> FloatArray:
        (h1, _, _), (h2, _, _) = _space_halves(u, t_s, t_e, n, method, pieces, rate, long)
        cross = np.cross(h1, h2)
        return (cross @ d) / np.maximum(np.linalg.norm(cross, axis=-1), np.finfo(float).tiny)

    value = residual(tangents(polar[:, None], azimuth[None, :]))
    following = np.roll(value, -1, axis=1)
    rows, cols = np.nonzero((np.sign(value) != np.sign(following)) & (np.abs(value - following) < 1.0))
    if rows.size == 0:
        return
    p = polar[rows]
    root = illinois(lambda a, i: residual(tangents(p[i], a)), azimuth[cols], azimuth[cols] + step, value[rows, cols],
                    following[rows, cols], xtol=AZIMUTH_XTOL)
    u = tangents(p, root)
    (h1, b1, f1), (h2, b2, f2) = _space_halves(u, t_s, t_e, n, method, pieces, rate, long)
    matrix = np.stack([-h1, h2], axis=-1)
    gram = np.einsum("kij,kil->kjl", matrix, matrix)
    rhs = np.einsum("kij,i->kj", matrix, d)
    det = gram[:, 0, 0] * gram[:, 1, 1] - gram[:, 0, 1] ** 2
    safe = np.where(det > 0.0, det, np.nan)
    with np.errstate(invalid="ignore"):
        l1 = (gram[:, 1, 1] * rhs[:, 0] - gram[:, 0, 1] * rhs[:, 1]) / safe
        l2 = (gram[:, 0, 0] * rhs[:, 1] - gram[:, 0, 1] * rhs[:, 0]) / safe
        error = np.linalg.norm(l2[:, None] * h2 - l1[:, None] * h1 - d, axis=-1)
        good = (l1 > 0.0) & (l2 > 0.0) & (error <= JOINT_RESIDUAL)
    for k in np.flatnonzero(good):
        joint = -l1[k] * h1[k]
        sides = []
        for beta, edge, axis, direction in ((b1[k], l1[k], f1[k], -u[k]), (b2[k], l2[k], f2[k], u[k])):
            half = half_polygons_signed(beta, n, method, pieces, rate)
            inner = method.curve_ends(half)[1][:-1]
            sides.append(([joint + edge * (z.real[:, None] * direction + z.imag[:, None] * axis) for z in half],
                          [joint + edge * (z.real * direction + z.imag * axis) for z in inner]))
        (first, first_joints), (second, second_joints) = sides
        turnings = [chain_turnings(n, pieces, 0.0, beta * half_step(n, pieces, method, rate), method, rate)
                    for beta in (b1[k], b2[k])]
        yield HalfSplit(Kind.JOINT, n, tuple(-turnings[0][::-1]) + tuple(turnings[1]),
                        (float(l1[k]),) * pieces + (float(l2[k]),) * pieces, joint,
                        tuple(polygon[::-1] for polygon in first[::-1]) + tuple(second),
                        tuple(first_joints[::-1]) + (joint,) + tuple(second_joints))
