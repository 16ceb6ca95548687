"""Rounding every corner of an open or closed 2D / 3D polyline (vectorised per degree).

Each corner is rounded in its own plane by corner.py's solver; neighbouring fillets meet
through straight pieces of zero curvature, so the rounded path is G2.  Corners sharing an
Euler polygon size n are solved together as one array computation.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Optional, Sequence, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .corner import (
    FilletPoles,
    REVERSAL_TOLERANCE,
    STRAIGHT_TOLERANCE,
    as_points,
    build_fillets,
    check_degree,
    check_method,
    choose_n,
    corner_frames,
    fillet_segments,
    one_size,
    positive_sizes,
    setback_from,
)
from .errors import EulerFilletError
from .polygon import BEZIER, BSPLINE
from .segments import LINE, Segment

FloatArray = NDArray[np.float64]
Sizes = Union[float, Sequence[float], NDArray[np.float64], None]

#: Relative tolerance on an edge length within which two setbacks "meet exactly".
MEET_TOLERANCE = 1e-12


@dataclass(eq=False)
class FilletResult:
    """A rounded polyline.

    segments: the path in order (closed: from corner 0's fillet to the line back into it);
    degrees: {vertex: curve degree}; n: {vertex: Euler polygon n}; setbacks: {vertex: L_S};
    max_curvature: {vertex: unsigned kappa_max}; skipped: nearly straight vertices left as
    they are; closed: whether the path is closed.
    """

    closed: bool
    degrees: dict[int, int]
    n: dict[int, int]
    setbacks: dict[int, float]
    max_curvature: dict[int, float]
    skipped: list[int]
    _lines: FloatArray = field(repr=False)
    _keep_line: NDArray[np.bool_] = field(repr=False)
    _groups: list[tuple[NDArray[np.int_], int, FilletPoles]] = field(repr=False)
    _m: int = field(repr=False)

    @cached_property
    def segments(self) -> tuple[Segment, ...]:
        """The Segment records of the path, built on first access."""
        fillets: dict[int, list[Segment]] = {}
        for vertices, n, poles in self._groups:
            for k, vertex in enumerate(vertices.tolist()):
                fillets[vertex] = fillet_segments(poles, k, vertex, n)
        lines = self._lines
        keep = self._keep_line.tolist()
        path: list[Segment] = []
        first = 0 if self.closed else 1
        if not self.closed and keep[0]:
            path.append(Segment(LINE, 1, lines[0]))
        for i in range(first, len(keep) + (0 if self.closed else 1)):
            path.extend(fillets.get(i, ()))
            if i < len(keep) and keep[i]:
                path.append(Segment(LINE, 1, lines[i]))
        return tuple(path)


def _size_per_corner(value: object, corners: NDArray[np.int_], order: Sequence[int], m: int, what: str) -> FloatArray:
    """A scalar, one value per vertex (length m) or one per listed corner, for each corner."""
    array = np.asarray(value, dtype=object)
    if array.ndim == 0:
        return positive_sizes(np.full(len(corners), value), corners, what)
    values = list(value)  # type: ignore[arg-type]
    if len(values) == m:
        return positive_sizes([values[i] for i in corners], corners, what)
    if len(values) == len(order):
        by_corner = dict(zip(order, values))
        return positive_sizes([by_corner[i] for i in corners], corners, what)
    raise EulerFilletError(
        f"{what}: expected one value, one per vertex ({m}) or one per rounded corner ({len(order)}), got {len(values)}"
    )


def _corner_indices(corners: Optional[Sequence[int]], m: int, closed: bool) -> tuple[NDArray[np.int_], list[int]]:
    """Sorted unique corner vertex indices, and the order the caller gave them in."""
    eligible = range(m) if closed else range(1, m - 1)
    if corners is None:
        order = list(eligible)
    else:
        order = []
        for c in corners:
            if isinstance(c, (bool, np.bool_)) or int(c) != c:
                raise EulerFilletError(f"corner {c!r}: corner indices must be integers")
            order.append(int(c))
        for c in order:
            if c not in eligible:
                where = "an end point of the open polyline" if 0 <= c < m else f"out of range 0..{m - 1}"
                raise EulerFilletError(f"corner {c}: cannot be rounded, it is {where}")
    return np.unique(np.array(order, dtype=int)), order


def fillet_polyline(
    points: ArrayLike,
    *,
    closed: bool,
    method: str = BEZIER,
    setback: Sizes = None,
    deviation: Sizes = None,
    fraction: Sizes = None,
    min_radius: Sizes = None,
    corners: Optional[Sequence[int]] = None,
    degree: Optional[int] = None,
    max_degree: int = 20,
) -> FilletResult:
    """Round the corners of a polyline with G2 Euler fillets; exactly one size argument.

    setback = L_S, deviation = L_E (distance from the corner to the fillet), fraction =
    L_S / shorter adjacent edge in (0, 0.5], min_radius = smallest radius of curvature;
    each a scalar, one value per vertex or one per entry of `corners`.  `corners` limits the
    rounding to those vertices (default: all, interior ones for an open polyline).  Corners
    turning less than STRAIGHT_TOLERANCE are left as they are and listed in `skipped`.
    A closed polyline may repeat its first point at the end.
    """
    method = check_method(method)
    check_degree(degree, max_degree)
    size_kind, value = one_size(
        {"setback": setback, "deviation": deviation, "fraction": fraction, "min_radius": min_radius}
    )
    pts = as_points(points, "polyline")
    if closed and len(pts) > 1 and np.array_equal(pts[0], pts[-1]):
        pts = pts[:-1]
    m = len(pts)
    if m < 3:
        raise EulerFilletError(f"polyline: at least 3 points are needed, got {m}")
    ends = np.roll(pts, -1, axis=0) if closed else pts[1:]
    edges = ends - pts[: len(ends)]
    lengths = np.linalg.norm(edges, axis=1)
    zero = np.flatnonzero(~(lengths > 0.0))
    if zero.size:
        i = zero[0]
        raise EulerFilletError(f"corner {(i + 1) % m}: repeated point, the edge {i}-{(i + 1) % m} has zero length")

    wanted, order = _corner_indices(corners, m, closed)
    sizes = _size_per_corner(value, wanted, order, m, size_kind)
    prev_idx = (wanted - 1) % m
    _, _, alpha_all, _, _ = corner_frames(pts[prev_idx], pts[wanted], pts[(wanted + 1) % m])
    straight = alpha_all < STRAIGHT_TOLERANCE
    skipped = wanted[straight].tolist()
    idx = wanted[~straight]
    sizes = sizes[~straight]
    a, b, c = pts[(idx - 1) % m], pts[idx], pts[(idx + 1) % m]
    t_in, t_out, alpha, sign, e2 = corner_frames(a, b, c)
    labels = idx.tolist()
    reverse = np.flatnonzero(alpha > np.pi - REVERSAL_TOLERANCE)
    if reverse.size:
        k = reverse[0]
        raise EulerFilletError(
            f"corner {labels[k]}: turning angle {np.degrees(alpha[k]):.6g} deg is too close to a "
            f"reversal (180 deg) to be rounded"
        )
    n = choose_n(alpha, labels, method, degree, max_degree)
    len_in = lengths[(idx - 1) % len(lengths)]
    len_out = lengths[idx % len(lengths)]
    if size_kind == "fraction":
        bad = np.flatnonzero(sizes > 0.5)
        if bad.size:
            raise EulerFilletError(f"corner {labels[bad[0]]}: fraction must be in (0, 0.5], got {sizes[bad[0]]:g}")
        setbacks = sizes * np.minimum(len_in, len_out)
    else:
        setbacks = setback_from(alpha, n, method, size_kind, sizes)

    # setbacks on both ends of every edge, and the overlap check
    at_vertex = np.zeros(m)
    at_vertex[idx] = setbacks
    used = at_vertex[: len(lengths)] + at_vertex[(np.arange(len(lengths)) + 1) % m]
    over = np.flatnonzero(used > lengths * (1.0 + MEET_TOLERANCE))
    if over.size:
        i = over[0]
        j = (i + 1) % m
        raise EulerFilletError(
            f"corner {i if at_vertex[i] else j}: setbacks {at_vertex[i]:.6g} + {at_vertex[j]:.6g} "
            f"overlap on the edge {i}-{j} of length {lengths[i]:.6g}"
        )
    keep_line = used < lengths * (1.0 - MEET_TOLERANCE)

    # path points: where each edge's straight piece starts and ends
    unit = edges / lengths[:, None]
    lines = np.empty((len(lengths), 2, pts.shape[1]))
    lines[:, 0] = pts[: len(lengths)] + at_vertex[: len(lengths), None] * unit
    lines[:, 1] = ends - at_vertex[(np.arange(len(lengths)) + 1) % m, None] * unit
    lines[~keep_line, 1] = lines[~keep_line, 0]

    groups = []
    for value_n in np.unique(n).tolist():
        sel = np.flatnonzero(n == value_n)
        poles = build_fillets(b[sel], t_in[sel], t_out[sel], e2[sel], alpha[sel], setbacks[sel], value_n, method)
        _snap_ends(poles, idx[sel], lines, m)
        groups.append((idx[sel], value_n, poles))

    kappa = np.empty(len(idx))
    for vertices, value_n, poles in groups:
        kappa[np.searchsorted(idx, vertices)] = poles.kappa
    degrees = [3] * len(labels) if method == BSPLINE else n.tolist()
    return FilletResult(
        closed=bool(closed),
        degrees=dict(zip(labels, degrees)),
        n=dict(zip(labels, n.tolist())),
        setbacks=dict(zip(labels, setbacks.tolist())),
        max_curvature=dict(zip(labels, kappa.tolist())),
        skipped=skipped,
        _lines=lines,
        _keep_line=keep_line,
        _groups=groups,
        _m=m,
    )


def _snap_ends(poles: FilletPoles, vertices: NDArray[np.int_], lines: FloatArray, m: int) -> None:
    """Make each fillet start where the straight piece before it ends, and end where the next begins."""
    last = poles.first if poles.second is None else poles.second
    poles.first[:, 0] = lines[(vertices - 1) % m, 1]
    last[:, -1] = lines[vertices, 0]
