"""Corner frames and the world-space poles of groups of fillets (eqs. 4, 9, 13).

Every fillet is solved in its corner's local frame (origin P_S, first axis T_in, second
axis e2 in the corner's plane, unit edge) from the canonical half shape (half.py), then
scaled by the Euler polygon edge l and placed.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np
from numpy.typing import NDArray

from ..checks import check_resolved
from .half import HalfShape
from ..methods import EulerMethod
from ..curves.segments import Segment

FloatArray = NDArray[np.float64]


def corner_frames(a: FloatArray, b: FloatArray, c: FloatArray) -> tuple[FloatArray, ...]:
    """Unit T_in = AB/|AB|, T_out = BC/|BC|, unsigned turning |alpha|, sign, in-plane normal.

    The normal e2 is perpendicular to T_in, in the corner's plane, on the side BC turns to.
    2D: e2 = sign(alpha) R(90) T_in exactly.  3D: the normalised rejection of T_out from T_in.
    """
    t_in = b - a
    t_out = c - b
    if a.shape[-1] == 2:
        t_in /= np.hypot(t_in[..., 0], t_in[..., 1])[..., None]
        t_out /= np.hypot(t_out[..., 0], t_out[..., 1])[..., None]
        dot = t_in[..., 0] * t_out[..., 0] + t_in[..., 1] * t_out[..., 1]
        cross = t_in[..., 0] * t_out[..., 1] - t_in[..., 1] * t_out[..., 0]
        sign = np.where(cross < 0.0, -1.0, 1.0)
        e2 = t_in[..., ::-1] * (sign[..., None] * np.array([-1.0, 1.0]))
        return t_in, t_out, np.arctan2(np.abs(cross), dot), sign, e2
    t_in /= np.sqrt(np.einsum("...i,...i->...", t_in, t_in))[..., None]
    t_out /= np.sqrt(np.einsum("...i,...i->...", t_out, t_out))[..., None]
    dot = np.einsum("...i,...i->...", t_in, t_out)
    normal = np.cross(t_in, t_out)
    cross = np.sqrt(np.einsum("...i,...i->...", normal, normal))
    reject = t_out - dot[..., None] * t_in
    norm = np.sqrt(np.einsum("...i,...i->...", reject, reject))[..., None]
    e2 = reject / np.where(norm > 0.0, norm, 1.0)
    return t_in, t_out, np.arctan2(cross, dot), np.ones_like(dot), e2


def to_world(local: NDArray[np.complex128], origin: FloatArray, t_in: FloatArray, e2: FloatArray,
             scale: FloatArray) -> FloatArray:
    """World points (K, m, d) of local complex coordinates z (K, m): origin + scale (Re z T_in
    + Im z e2).  2D: e2 = +-i T_in, so z is conjugated where the corner turns clockwise."""
    if origin.shape[-1] == 2:
        clockwise = (t_in[:, 0] * e2[:, 1] - t_in[:, 1] * e2[:, 0]) < 0.0
        if clockwise.any():
            local = local.copy()
            local[clockwise] = np.conj(local[clockwise])
        rotate = scale * (t_in[:, 0] + 1j * t_in[:, 1])
        world = (origin[:, 0] + 1j * origin[:, 1])[:, None] + local * rotate[:, None]
        return world.view(float).reshape(world.shape + (2,))
    frame = np.empty((len(scale), 2, 3))
    frame[:, 0] = t_in
    frame[:, 1] = e2
    frame *= scale[:, None, None]
    return origin[:, None, :] + np.ascontiguousarray(local).view(float).reshape(local.shape + (2,)) @ frame


@dataclass(slots=True)
class FilletPoles:
    """World-space poles of a group of fillets of one n.

    curves: the poles of each curve of the fillets, (K, m, d) each (two Bézier halves of
    n + 1 poles, or one clamped cubic B-spline of 2n - 1 poles with knots); edge: l;
    apex: P_E; kappa: kappa_max (unsigned).
    """

    method: EulerMethod
    curves: tuple[FloatArray, ...]
    knots: Optional[FloatArray]
    edge: FloatArray
    apex: FloatArray
    kappa: FloatArray

    def segment(self, k: int, curve: int, corner: int) -> Segment:
        """The Segment record of curve `curve` of fillet k."""
        return self.method.segment(self.curves[curve][k], self.knots, corner)

    def segments(self, k: int, corner: int) -> list[Segment]:
        """The Segment records of fillet k, in path order."""
        return [self.segment(k, curve, corner) for curve in range(len(self.curves))]


def build_fillets(
    corner: FloatArray,
    t_in: FloatArray,
    t_out: FloatArray,
    e2: FloatArray,
    alpha: FloatArray,
    shape: HalfShape,
    setback: FloatArray,
    n: int,
    method: EulerMethod,
    labels: Sequence[int],
) -> FilletPoles:
    """Place the fillets of K corners sharing one n, with their half shape (eqs. 4, 9, 13).

    Work in the corner's local complex coordinate z (origin P_S, real axis T_in, imaginary
    axis e2, unit edge): the second half is the mirror image in the bisector, the line
    through B = L_S with direction w = i exp(i alpha/2) (method.fillet_local).  The world
    poles are P_S + l (Re z T_in + Im z e2).  Fillets that floating point cannot resolve
    at their corner's coordinates are refused first (checks.check_resolved).
    """
    edge = setback / shape.setback
    magnitude = np.abs(corner).max(axis=-1) + setback
    check_resolved(method.first_edge * edge, magnitude, setback, labels)
    unit, knots = method.fillet_local(shape.polygon - shape.start[:, None], shape.setback[:, None], alpha[:, None], n)
    apex = shape.apex - shape.start
    p_start = corner - setback[:, None] * t_in
    world = to_world(unit, p_start, t_in, e2, edge)
    apex_world = to_world(apex[:, None], p_start, t_in, e2, edge)[:, 0]
    world[:, 0] = p_start
    world[:, -1] = corner + setback[:, None] * t_out
    return FilletPoles(method, method.fillet_pieces(world, n), knots, edge, apex_world, shape.curvature / edge)
