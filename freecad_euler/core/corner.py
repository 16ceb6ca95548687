"""G2 corner fillets from two mirrored Euler halves (§2.1 Bézier, §2.2 B-spline).

A corner A-B-C turns by alpha from AB to BC.  The first half starts at P_S on AB, at the
setback L_S before B, with tangent T_S = AB / |AB|, and ends at P_E on the bisector of the
interior angle with its tangent turned by alpha / 2; the second half is its mirror image
in the bisector.  Every size is solved in the canonical frame (P_S-side polygon from the
origin along +x, unit edge, turning |alpha| > 0) and mapped to the corner's plane.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .bspline import clamping_map
from .errors import EulerFilletError
from .monotone import critical_angle
from .polygon import BEZIER, BSPLINE, METHODS, bisector_mirror, half_dtheta, half_end_points, half_polygon
from .segments import BEZIER_SEGMENT, BSPLINE_SEGMENT, Segment

FloatArray = NDArray[np.float64]

#: Smallest Euler polygon n accepted for a fixed degree.
MIN_N = 3
#: First n tried by the automatic degree choice (Algorithm 1).
FIRST_N = 4
#: Largest n (Bézier degree or B-spline half-polygon size) the solver builds.
MAX_N = 60
#: Corners turning less than this (rad) are nearly straight: left as they are, reported.
STRAIGHT_TOLERANCE = 1e-9
#: Corners turning more than pi minus this (rad) are near reversals: refused.
REVERSAL_TOLERANCE = 1e-3
#: Coordinates beyond this magnitude are refused (their differences could overflow).
MAX_COORDINATE = 1e100
#: Euler polygon edges below this are refused (their curvature would overflow).
SMALLEST_EDGE = 1e-290


def first_true(mask: NDArray[np.bool_]) -> Optional[int]:
    """Index of the first True in a 1-D mask, or None."""
    return int(np.argmax(mask)) if mask.any() else None


@dataclass(slots=True)
class HalfShape:
    """Canonical unit-edge half fillets for turning angles |alpha| (arrays over corners).

    polygon: complex (K, n + 1) from the origin along +x; start, apex: P_S and P_E;
    setback, deviation: L_S and L_E per unit edge (eq. 6); curvature: kappa_max per unit
    edge, at P_E.
    """

    polygon: NDArray[np.complex128]
    start: NDArray[np.complex128]
    apex: NDArray[np.complex128]
    setback: FloatArray
    deviation: FloatArray
    curvature: FloatArray


def max_curvature_unit(alpha: ArrayLike, n: int, method: str) -> FloatArray:
    """kappa_max of the unit-edge half, at P_E (closed form, |alpha| > 0).

    Bézier: kappa(1) = (n - 1)/n sin(theta_(n-1)) / l with theta_(n-1) = alpha / (n - 1).
    B-spline: kappa(n + 1) = sin(theta_(n-1)) / (l cos^3(theta_(n-1) / 2)) with
    theta_(n-1) = alpha / (n - 2), from P' = (P_n - P_(n-2))/2, P'' = P_(n-2) - 2P_(n-1) + P_n.
    """
    alpha = np.abs(np.asarray(alpha, dtype=float))
    last = (n - 2) * half_dtheta(alpha, n, method)
    if method == BEZIER:
        return (n - 1) / n * np.sin(last)
    return np.sin(last) / np.cos(0.5 * last) ** 3


def half_shape(alpha: ArrayLike, n: int, method: str) -> HalfShape:
    """Solve the half-fillet triangle B, P_S, P_E (eqs. 5-6, 15) in the canonical frame.

    With P_S at the origin and B at (L_S, 0), P_E lies on the bisector, the line through B
    normal to u = exp(i alpha/2): Re((P_E - P_S) conj(u)) = L_S cos(alpha/2), which gives
    L_S per unit edge; L_E = |P_E - B|.
    """
    alpha = np.abs(np.atleast_1d(np.asarray(alpha, dtype=float)))
    polygon = half_polygon(alpha, n, method)
    start, apex = half_end_points(polygon, method)
    u = np.exp(-0.5j * alpha)
    setback = ((apex - start) * u).real / u.real
    deviation = np.abs(apex - start - setback)
    return HalfShape(polygon, start, apex, setback, deviation, max_curvature_unit(alpha, n, method))


def smallest_passing_n(alpha: ArrayLike, method: str, max_degree: int) -> NDArray[np.int_]:
    """Algorithm 1's degree: the smallest n >= FIRST_N whose half passes the exact test.

    Uses critical_angle(n), the test's own accepted boundary, computed for the n that the
    largest |alpha| needs; the first n whose running maximum of critical angles reaches
    |alpha| is the first n that passes.  0 where no n <= max_degree passes.
    """
    alpha = np.abs(np.asarray(alpha, dtype=float))
    needed = alpha.max(initial=0.0)
    reach = []
    best = -1.0
    for n in range(FIRST_N, max_degree + 1):
        best = max(best, critical_angle(n, method))
        reach.append(best)
        if best >= needed:
            break
    chosen = np.searchsorted(reach, alpha, side="left") + FIRST_N
    if best < needed:
        chosen[alpha > best] = 0
    return chosen


def check_method(method: str) -> str:
    """Normalise a method name ("bezier" | "bspline", any case)."""
    key = str(method).lower().replace("-", "").replace("_", "")
    if key not in METHODS:
        raise EulerFilletError(f"unknown method {method!r}: use 'bezier' or 'bspline'")
    return key


def check_degree(degree: Optional[int], max_degree: int) -> None:
    """Validate the fixed degree and the search limit."""
    if not FIRST_N <= int(max_degree) <= MAX_N:
        raise EulerFilletError(f"max_degree must be between {FIRST_N} and {MAX_N}, got {max_degree}")
    if degree is not None and not MIN_N <= int(degree) <= MAX_N:
        raise EulerFilletError(f"degree must be between {MIN_N} and {MAX_N}, got {degree}")


def choose_n(
    alpha: ArrayLike, labels: Sequence[int], method: str, degree: Optional[int], max_degree: int
) -> NDArray[np.int_]:
    """n per corner: fixed (checked against the test) or the smallest passing one."""
    alpha = np.abs(np.asarray(alpha, dtype=float))
    if degree is None:
        n = smallest_passing_n(alpha, method, max_degree)
        k = first_true(n == 0)
        if k is not None:
            raise EulerFilletError(
                f"corner {labels[k]}: turning angle {np.degrees(alpha[k]):.6g} deg needs a degree "
                f"above the limit {max_degree} for monotone curvature ({method})"
            )
        return n
    n = np.full(alpha.shape, int(degree))
    k = first_true(alpha > critical_angle(int(degree), method))
    if k is not None:
        raise EulerFilletError(
            f"corner {labels[k]}: degree {degree} fails the monotone-curvature test at turning "
            f"angle {np.degrees(alpha[k]):.6g} deg ({method}; it passes up to "
            f"{np.degrees(critical_angle(int(degree), method)):.6g} deg)"
        )
    return n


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


def unit_edge(shape: HalfShape, size_kind: str, size: FloatArray) -> FloatArray:
    """Euler polygon edge l from the size: L_S, L_E, or the smallest radius of curvature."""
    if size_kind == "setback":
        return size / shape.setback
    if size_kind == "deviation":
        return size / shape.deviation
    return size * shape.curvature


ShapeGroups = list[tuple[int, NDArray[np.int_], HalfShape]]


def shape_groups(alpha: FloatArray, n: NDArray[np.int_], method: str) -> ShapeGroups:
    """The corners grouped by n (increasing): n, the corners' indices, their half shape."""
    groups = []
    for value in np.unique(n).tolist():
        sel = np.flatnonzero(n == value)
        groups.append((value, sel, half_shape(alpha[sel], value, method)))
    return groups


def setback_from(groups: ShapeGroups, size_kind: str, size: FloatArray) -> FloatArray:
    """L_S per corner for a size given as L_S, L_E or the smallest radius."""
    if size_kind == "setback":
        return np.asarray(size, dtype=float)
    setback = np.empty(len(size))
    for _, sel, shape in groups:
        setback[sel] = unit_edge(shape, size_kind, size[sel]) * shape.setback
    return setback


@dataclass(slots=True)
class FilletPoles:
    """World-space poles of a group of fillets of one n.

    Bézier: first and second halves, (K, n + 1, d) each.  B-spline: one clamped cubic,
    (K, 2n - 1, d), with knots.  edge: l; apex: P_E; kappa: kappa_max (unsigned).
    """

    first: FloatArray
    second: Optional[FloatArray]
    knots: Optional[FloatArray]
    edge: FloatArray
    apex: FloatArray
    kappa: FloatArray


def build_fillets(
    corner: FloatArray,
    t_in: FloatArray,
    t_out: FloatArray,
    e2: FloatArray,
    alpha: FloatArray,
    shape: HalfShape,
    setback: FloatArray,
    n: int,
    method: str,
) -> FilletPoles:
    """Place the fillets of K corners sharing one n, with their half shape (eqs. 4, 9, 13).

    Work in the corner's local complex coordinate z (origin P_S, real axis T_in, imaginary
    axis e2, unit edge): the second half is the mirror image in the bisector, the line
    through B = L_S with direction w = i exp(i alpha/2): z' = B + w^2 conj(z - B)
    (polygon.bisector_mirror).  The world poles are P_S + l (Re z T_in + Im z e2).
    """
    edge = setback / shape.setback
    unit = shape.polygon - shape.start[:, None]
    b = shape.setback[:, None]
    if method == BEZIER:
        unit = np.concatenate([unit, bisector_mirror(unit[:, ::-1], b, alpha[:, None])], axis=1)
        apex = shape.apex
    else:
        half = unit[:, :n]
        uniform = np.concatenate([half, bisector_mirror(half[:, -2::-1], b, alpha[:, None])], axis=1)
        matrix, knots = clamping_map(2 * n - 1, 3)
        unit = uniform @ matrix.T
        apex = shape.apex - shape.start
    apex = np.ascontiguousarray(apex)
    p_start = corner - setback[:, None] * t_in
    if corner.shape[-1] == 2:
        # e2 = +-i T_in: the local coordinate is mirrored where the corner turns clockwise
        clockwise = (t_in[:, 0] * e2[:, 1] - t_in[:, 1] * e2[:, 0]) < 0.0
        if clockwise.any():
            unit[clockwise] = np.conj(unit[clockwise])
            apex[clockwise] = np.conj(apex[clockwise])
        scale = edge * (t_in[:, 0] + 1j * t_in[:, 1])
        origin = p_start[:, 0] + 1j * p_start[:, 1]
        world_c = origin[:, None] + unit * scale[:, None]
        world = world_c.view(float).reshape(world_c.shape + (2,))
        apex_world = (origin + apex * scale).view(float).reshape(-1, 2)
    else:
        frame = np.empty((len(edge), 2, 3))
        frame[:, 0] = t_in
        frame[:, 1] = e2
        frame *= edge[:, None, None]
        world = p_start[:, None, :] + unit.view(float).reshape(unit.shape + (2,)) @ frame
        apex_world = p_start + (apex.view(float).reshape(-1, 1, 2) @ frame)[:, 0]
    world[:, 0] = p_start
    world[:, -1] = corner + setback[:, None] * t_out
    kappa = np.divide(shape.curvature, edge, out=np.zeros_like(edge), where=edge > SMALLEST_EDGE)
    if method == BEZIER:
        world[:, n + 1] = world[:, n]
        return FilletPoles(world[:, : n + 1], world[:, n + 1 :], None, edge, apex_world, kappa)
    return FilletPoles(world, None, knots, edge, apex_world, kappa)


def check_finite(poles: FilletPoles, labels: Sequence[int]) -> None:
    """Refuse fillets too small for floating point (their curvature is left at 0)."""
    k = first_true(~(poles.kappa > 0.0))
    if k is not None:
        raise EulerFilletError(
            f"corner {labels[k]}: the fillet is too small or too large for floating point "
            f"(edge {poles.edge[k]:.3g})"
        )


def fillet_piece(poles: FilletPoles, k: int, piece: int, corner_index: int, n: int) -> Segment:
    """The Segment record of piece `piece` of fillet k of a group: the B-spline (piece 0),
    or the first (0) or second (1) Bézier half."""
    if poles.second is None:
        return Segment(BSPLINE_SEGMENT, 3, poles.first[k], poles.knots, corner_index)
    return Segment(BEZIER_SEGMENT, n, (poles.first, poles.second)[piece][k], None, corner_index)


def fillet_segments(poles: FilletPoles, k: int, corner_index: int, n: int) -> list[Segment]:
    """The Segment records of fillet k of a group, in path order."""
    return [fillet_piece(poles, k, piece, corner_index, n) for piece in range(1 if poles.second is None else 2)]


@dataclass(slots=True)
class CornerFillet:
    """One rounded corner.

    degree: of the curves (n for Bézier halves, 3 for the B-spline); n: the Euler polygon's
    n; segments: in path order from edge a-b to edge b-c; alpha: turning angle (signed in
    2D); setback L_S, deviation L_E, edge l, max_curvature (signed in 2D, 1/min radius);
    start P_S, apex P_E (on the bisector), end.
    """

    degree: int
    n: int
    segments: tuple[Segment, ...]
    alpha: float
    setback: float
    deviation: float
    edge: float
    max_curvature: float
    start: FloatArray
    apex: FloatArray
    end: FloatArray


def as_points(points: ArrayLike, what: str) -> FloatArray:
    """A float (m, 2|3) array of finite points, or EulerFilletError."""
    try:
        array = np.array(points, dtype=float)
    except (TypeError, ValueError) as exc:
        raise EulerFilletError(f"{what}: not an array of numbers ({exc})") from None
    if array.ndim != 2 or array.shape[1] not in (2, 3):
        raise EulerFilletError(f"{what}: expected points of 2 or 3 coordinates, got shape {array.shape}")
    if not (np.abs(array) <= MAX_COORDINATE).all():
        k = first_true(~np.isfinite(array).all(axis=1))
        if k is not None:
            raise EulerFilletError(f"{what}: point {k} is not finite (NaN or infinity)")
        k = first_true((np.abs(array) > MAX_COORDINATE).any(axis=1))
        raise EulerFilletError(f"{what}: point {k} has a coordinate beyond +-{MAX_COORDINATE:g}")
    return array


def positive_sizes(values: ArrayLike, labels: Sequence[int], what: str) -> FloatArray:
    """Sizes as floats, each finite and > 0."""
    try:
        sizes = np.array(values, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise EulerFilletError(f"{what} must be a number or a sequence of numbers, got {values!r}") from None
    k = first_true(~(np.isfinite(sizes) & (sizes > 0.0)))
    if k is not None:
        raise EulerFilletError(f"corner {labels[k]}: {what} must be a finite number > 0, got {sizes[k]!r}")
    return sizes


def one_size(sizes: dict[str, object]) -> tuple[str, object]:
    """The one size argument given (name, value), or EulerFilletError."""
    given = [(k, v) for k, v in sizes.items() if v is not None]
    if len(given) != 1:
        names = ", ".join(sizes)
        found = ", ".join(k for k, _ in given) or "none"
        raise EulerFilletError(f"give exactly one size argument of {names} (got {found})")
    return given[0]


def corner_fillet(
    a: ArrayLike,
    b: ArrayLike,
    c: ArrayLike,
    *,
    method: str = BEZIER,
    setback: Optional[float] = None,
    deviation: Optional[float] = None,
    min_radius: Optional[float] = None,
    degree: Optional[int] = None,
    max_degree: int = 20,
) -> CornerFillet:
    """Round the corner A-B-C with a G2 Euler fillet; exactly one size argument.

    setback = L_S = |B P_S|; deviation = L_E = |B P_E|; min_radius = the fillet's smallest
    radius of curvature.  degree=None takes the smallest n >= 4 passing the monotone
    curvature test (up to max_degree); an int fixes n.  The setback is not checked against
    the edge lengths: a, b, c only give the directions (see fillet_polyline).
    """
    method = check_method(method)
    check_degree(degree, max_degree)
    size_kind, value = one_size({"setback": setback, "deviation": deviation, "min_radius": min_radius})
    pts = as_points([a, b, c], "corner")
    if (pts[1:] == pts[:-1]).all(axis=1).any():
        raise EulerFilletError("corner: repeated points, the corner has a zero-length edge")
    size = positive_sizes(value, [1], size_kind)
    if size.size != 1:
        raise EulerFilletError(f"{size_kind}: one value expected for a single corner")
    t_in, t_out, alpha, sign, e2 = corner_frames(pts[None, 0], pts[None, 1], pts[None, 2])
    check_turning(alpha, [1])
    groups = shape_groups(alpha, choose_n(alpha, [1], method, degree, max_degree), method)
    setbacks = setback_from(groups, size_kind, size)
    ((n, _, shape),) = groups
    poles = build_fillets(pts[None, 1], t_in, t_out, e2, alpha, shape, setbacks, n, method)
    check_finite(poles, [1])
    segments = tuple(fillet_segments(poles, 0, 1, n))
    return CornerFillet(
        degree=3 if method == BSPLINE else n,
        n=n,
        segments=segments,
        alpha=float(sign[0] * alpha[0]),
        setback=float(setbacks[0]),
        deviation=math.dist(poles.apex[0], pts[1]),
        edge=float(poles.edge[0]),
        max_curvature=float(sign[0] * poles.kappa[0]),
        start=segments[0].start,
        apex=poles.apex[0],
        end=segments[-1].end,
    )


def check_turning(alpha: FloatArray, labels: Sequence[int]) -> None:
    """Refuse straight (below STRAIGHT_TOLERANCE) and near-reversal corners."""
    if ((alpha >= STRAIGHT_TOLERANCE) & (alpha <= np.pi - REVERSAL_TOLERANCE)).all():
        return
    k = first_true(alpha < STRAIGHT_TOLERANCE)
    if k is not None:
        raise EulerFilletError(f"corner {labels[k]}: the edges are collinear, there is no corner to round")
    k = first_true(alpha > np.pi - REVERSAL_TOLERANCE)
    if k is not None:
        raise EulerFilletError(
            f"corner {labels[k]}: turning angle {np.degrees(alpha[k]):.6g} deg is too close to a "
            f"reversal (180 deg) to be rounded"
        )
