"""Rounding every corner of an open or closed 2D / 3D polyline (vectorised per degree).

Each corner is rounded in its own plane by corner.py's solver; neighbouring fillets meet
through straight pieces of zero curvature, so the rounded path is G2.  Corners sharing an
Euler polygon size n are solved together as one array computation.
"""
from __future__ import annotations

from collections.abc import Sequence as SequenceABC
from dataclasses import dataclass, field
from functools import cached_property
from typing import Iterator, Optional, Sequence, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import checks
from .checks import STRAIGHT_TOLERANCE, first_true
from .errors import EulerFilletError
from .half import choose_n, setback_from, shape_groups
from .method import BEZIER, EulerMethod, MethodLike, method_of
from .placement import build_fillets, corner_frames
from .polygon import DEFAULT_MAX_POLYGON_SIZE
from .segments import Segment, SegmentKind

FloatArray = NDArray[np.float64]
Sizes = Union[float, Sequence[float], NDArray[np.float64], None]

#: Relative tolerance on an edge length within which two setbacks "meet exactly".
MEET_TOLERANCE = 1e-12


class SegmentList(SequenceABC):
    """The path's Segment records in order, made from the solver's arrays as they are read.

    Position j is piece r of vertex v: its fillet pieces first, then the straight piece of
    the edge leaving v (if any is left).
    """

    def __init__(self, lines: FloatArray, keep: NDArray[np.bool_], groups: list, m: int, closed: bool):
        self._lines = lines
        self._keep = keep
        self._groups = groups
        self._m = m
        self._closed = closed

    @cached_property
    def _index(self) -> tuple[list[int], list[int], list[int], NDArray[np.int_], NDArray[np.int_]]:
        """Per position: vertex and piece; per vertex: fillet piece count, group, row."""
        m = self._m
        pieces = np.zeros(m, dtype=int)
        group = np.full(m, -1)
        row = np.zeros(m, dtype=int)
        for g, (vertices, _, poles) in enumerate(self._groups):
            pieces[vertices] = len(poles.pieces)
            group[vertices] = g
            row[vertices] = np.arange(len(vertices))
        counts = pieces.copy()
        counts[: len(self._keep)] += self._keep
        order = np.arange(m if self._closed else m - 1)
        counts = counts[order]
        starts = np.repeat(np.cumsum(counts) - counts, counts)
        vertex = np.repeat(order, counts)
        return vertex.tolist(), (np.arange(len(starts)) - starts).tolist(), pieces.tolist(), group, row

    def __len__(self) -> int:
        return len(self._index[0])

    def _make(self, j: int) -> Segment:
        vertex, piece, pieces, group, row = self._index
        v = vertex[j]
        r = piece[j]
        if r >= pieces[v]:
            return Segment(SegmentKind.LINE, 1, self._lines[v])
        _, _, poles = self._groups[group[v]]
        return poles.segment(int(row[v]), r, v)

    def __getitem__(self, j):
        if isinstance(j, slice):
            return [self._make(k) for k in range(*j.indices(len(self)))]
        if j < 0:
            j += len(self)
        if not 0 <= j < len(self):
            raise IndexError("segment index out of range")
        return self._make(j)

    def __iter__(self) -> Iterator[Segment]:
        return (self._make(j) for j in range(len(self)))


@dataclass(eq=False)
class FilletResult:
    """A rounded polyline.

    segments: the path in order (closed: from corner 0's fillet to the line back into it);
    degrees: {vertex: curve degree}; polygon_sizes: {vertex: Euler polygon size n};
    setbacks: {vertex: L_S}; max_curvature: {vertex: unsigned kappa_max}; skipped: nearly
    straight vertices left as they are; closed: whether the path is closed.
    """

    closed: bool
    method: EulerMethod
    skipped: list[int]
    vertices: NDArray[np.int_] = field(repr=False)
    size_values: NDArray[np.int_] = field(repr=False)
    setback_values: FloatArray = field(repr=False)
    curvature_values: FloatArray = field(repr=False)
    segments: SegmentList = field(repr=False)

    def _by_vertex(self, values) -> dict:
        return dict(zip(self.vertices.tolist(), np.asarray(values).tolist()))

    @cached_property
    def degrees(self) -> dict[int, int]:
        return self._by_vertex(np.broadcast_to(self.method.curve_degree(self.size_values), self.size_values.shape))

    @cached_property
    def polygon_sizes(self) -> dict[int, int]:
        return self._by_vertex(self.size_values)

    @cached_property
    def setbacks(self) -> dict[int, float]:
        return self._by_vertex(self.setback_values)

    @cached_property
    def max_curvature(self) -> dict[int, float]:
        return self._by_vertex(self.curvature_values)


def _size_per_corner(value: object, corners: NDArray[np.int_], order: Sequence[int], m: int, what: str) -> FloatArray:
    """A scalar, one value per vertex (length m) or one per listed corner, for each corner."""
    upper = 0.5 if what == "fraction" else checks.MAX_COORDINATE
    labels = corners.tolist()
    if np.ndim(value) == 0:
        scalar = checks.real_array(value, what, "a number or a sequence of numbers")
        return checks.positive_sizes(np.full(len(corners), scalar), labels, what, upper)
    values = list(value)  # type: ignore[arg-type]
    if len(values) == m:
        return checks.positive_sizes([values[i] for i in corners], labels, what, upper)
    if len(values) == len(order):
        by_corner = dict(zip(order, values))
        return checks.positive_sizes([by_corner[i] for i in corners], labels, what, upper)
    raise EulerFilletError(
        f"{what}: expected one value, one per vertex ({m}) or one per rounded corner ({len(order)}), got {len(values)}"
    )


def _corner_indices(corners: Optional[Sequence[int]], m: int, closed: bool) -> tuple[NDArray[np.int_], list[int]]:
    """Sorted unique corner vertex indices, and the order the caller gave them in."""
    first, stop = (0, m) if closed else (1, m - 1)
    if corners is None:
        return np.arange(first, stop), list(range(first, stop))
    order = []
    for c in corners:
        if isinstance(c, (bool, np.bool_)) or not isinstance(c, (int, np.integer)):
            raise EulerFilletError(f"corner {c!r}: corner indices must be integers")
        c = int(c)
        if not first <= c < stop:
            where = "an end point of the open polyline" if 0 <= c < m else f"out of range 0..{m - 1}"
            raise EulerFilletError(f"corner {c}: cannot be rounded, it is {where}")
        order.append(c)
    return np.unique(np.array(order, dtype=int)), order


def fillet_polyline(
    points: ArrayLike,
    *,
    closed: bool,
    method: MethodLike = BEZIER,
    setback: Sizes = None,
    deviation: Sizes = None,
    fraction: Sizes = None,
    min_radius: Sizes = None,
    corners: Optional[Sequence[int]] = None,
    polygon_size: Optional[int] = None,
    max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> FilletResult:
    """Round the corners of a polyline with G2 Euler fillets; exactly one size argument.

    setback = L_S, deviation = L_E (distance from the corner to the fillet), fraction =
    L_S / shorter adjacent edge in (0, 0.5], min_radius = smallest radius of curvature;
    each a scalar, one value per vertex or one per entry of `corners`.  `corners` limits the
    rounding to those vertices (default: all, interior ones for an open polyline).  Corners
    turning less than STRAIGHT_TOLERANCE are left as they are and listed in `skipped`.
    polygon_size fixes n (None or 0: the smallest passing n up to max_polygon_size).
    A closed polyline may repeat its first point at the end.
    """
    closed = checks.flag(closed, "closed")
    method = method_of(method)
    limit = checks.check_max_polygon_size(max_polygon_size)
    fixed = checks.check_polygon_size(polygon_size)
    size_kind, value = checks.one_size(
        {"setback": setback, "deviation": deviation, "fraction": fraction, "min_radius": min_radius}
    )
    pts = checks.as_points(points, "polyline")
    if closed and len(pts) > 1 and np.array_equal(pts[0], pts[-1]):
        pts = pts[:-1]
    m = len(pts)
    if m < 3:
        raise EulerFilletError(f"polyline: at least 3 points are needed, got {m}")
    ends = np.roll(pts, -1, axis=0) if closed else pts[1:]
    edges = ends - pts[: len(ends)]
    i = first_true(~edges.any(axis=1))
    if i is not None:
        raise EulerFilletError(f"corner {(i + 1) % m}: repeated point, the edge {i}-{(i + 1) % m} has zero length")
    checks.check_lengths(edges, lambda i: f"polyline: the edge {i}-{(i + 1) % m}")
    lengths = np.sqrt(np.einsum("ij,ij->i", edges, edges))
    n_edges = len(lengths)

    wanted, order = _corner_indices(corners, m, closed)
    sizes = _size_per_corner(value, wanted, order, m, size_kind)
    t_in, t_out, alpha, _, e2 = corner_frames(pts[(wanted - 1) % m], pts[wanted], pts[(wanted + 1) % m])
    turning = alpha >= STRAIGHT_TOLERANCE
    skipped = wanted[~turning].tolist()
    if not turning.all():
        wanted, sizes, t_in, t_out, alpha, e2 = (x[turning] for x in (wanted, sizes, t_in, t_out, alpha, e2))
    idx = wanted
    checks.check_turning(alpha, idx)
    n = choose_n(alpha, idx, method, fixed, limit)
    groups = shape_groups(alpha, n, method)
    if size_kind == "fraction":
        setbacks = sizes * np.minimum(lengths[(idx - 1) % n_edges], lengths[idx % n_edges])
    else:
        setbacks = setback_from(groups, size_kind, sizes)

    at_vertex = np.zeros(m)
    at_vertex[idx] = setbacks
    after = at_vertex[(np.arange(n_edges) + 1) % m]
    used = at_vertex[:n_edges] + after
    i = first_true(used > lengths * (1.0 + MEET_TOLERANCE))
    if i is not None:
        j = (i + 1) % m
        raise EulerFilletError(
            f"corner {i if at_vertex[i] else j}: setbacks {at_vertex[i]:.6g} + {after[i]:.6g} "
            f"overlap on the edge {i}-{j} of length {lengths[i]:.6g}"
        )
    keep_line = used < lengths * (1.0 - MEET_TOLERANCE)

    unit = edges / lengths[:, None]
    lines = np.empty((n_edges, 2, pts.shape[1]))
    lines[:, 0] = pts[:n_edges] + at_vertex[:n_edges, None] * unit
    lines[:, 1] = ends - after[:, None] * unit
    lines[~keep_line, 1] = lines[~keep_line, 0]

    fillets = []
    kappa = np.empty(len(idx))
    for value_n, sel, shape in groups:
        vertices = idx[sel]
        poles = build_fillets(pts[vertices], t_in[sel], t_out[sel], e2[sel], alpha[sel], shape, setbacks[sel],
                              value_n, method, vertices.tolist())
        # the fillets end exactly where the straight pieces (or the neighbouring fillets) do
        poles.pieces[0][:, 0] = lines[(vertices - 1) % m, 1]
        poles.pieces[-1][:, -1] = lines[vertices, 0]
        kappa[sel] = poles.kappa
        fillets.append((vertices, value_n, poles))

    return FilletResult(
        closed=closed,
        method=method,
        skipped=skipped,
        vertices=idx,
        size_values=n,
        setback_values=setbacks,
        curvature_values=kappa,
        segments=SegmentList(lines, keep_line, fillets, m, closed),
    )
