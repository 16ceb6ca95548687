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

from .. import checks
from .asymmetric import asymmetric_fillets
from ..checks import STRAIGHT_TOLERANCE, first_true
from ..errors import EulerFilletError
from .half import choose_n, setback_from, shape_groups
from ..methods import BEZIER, EulerMethod, MethodLike, method_of
from .placement import build_fillets, corner_frames
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from ..curves.segments import Segment, SegmentKind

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
        for g, (vertices, poles) in enumerate(self._groups):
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
        _, poles = self._groups[group[v]]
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
    degrees: {vertex: the highest curve degree of its fillet}; polygon_sizes: {vertex: Euler
    polygon size n of the first half}; polygon_sizes_out: of the second half (§2.5; the same
    n for a symmetric corner); setbacks: {vertex: L_S = L_in}; setbacks_out: {vertex: L_out};
    max_curvature: {vertex: unsigned kappa_max}; skipped: nearly straight vertices left as
    they are; closed: whether the path is closed.
    """

    closed: bool
    method: EulerMethod
    skipped: list[int]
    vertices: NDArray[np.int_] = field(repr=False)
    size_values: NDArray[np.int_] = field(repr=False)
    size_out_values: NDArray[np.int_] = field(repr=False)
    setback_values: FloatArray = field(repr=False)
    setback_out_values: FloatArray = field(repr=False)
    curvature_values: FloatArray = field(repr=False)
    segments: SegmentList = field(repr=False)

    def _by_vertex(self, values) -> dict:
        return dict(zip(self.vertices.tolist(), np.asarray(values).tolist()))

    @cached_property
    def degrees(self) -> dict[int, int]:
        largest = np.maximum(self.size_values, self.size_out_values)
        return self._by_vertex(np.broadcast_to(self.method.curve_degree(largest), largest.shape))

    @cached_property
    def polygon_sizes(self) -> dict[int, int]:
        return self._by_vertex(self.size_values)

    @cached_property
    def polygon_sizes_out(self) -> dict[int, int]:
        return self._by_vertex(self.size_out_values)

    @cached_property
    def setbacks(self) -> dict[int, float]:
        return self._by_vertex(self.setback_values)

    @cached_property
    def setbacks_out(self) -> dict[int, float]:
        return self._by_vertex(self.setback_out_values)

    @cached_property
    def max_curvature(self) -> dict[int, float]:
        return self._by_vertex(self.curvature_values)


def _size_per_corner(value: object, corners: NDArray[np.int_], order: Sequence[int], m: int, what: str) -> FloatArray:
    """A scalar, one value per vertex (length m) or one per listed corner, for each corner;
    for setback also one (L_in, L_out) pair per vertex or per listed corner ((K, 2) result)."""
    upper = 0.5 if what == "fraction" else checks.MAX_COORDINATE
    labels = corners.tolist()
    if np.ndim(value) == 0:
        scalar = checks.real_array(value, what, "a number or a sequence of numbers")
        return checks.positive_sizes(np.full(len(corners), scalar), labels, what, upper)
    values = list(value)  # type: ignore[arg-type]
    pairs = np.ndim(value) == 2
    if pairs and (what != "setback" or np.shape(value)[1] != 2):
        raise EulerFilletError(
            f"{what}: expected a number or one per corner; only setback takes (L_in, L_out) pairs, "
            f"as an array of shape (corners, 2), got shape {np.shape(value)}"
        )
    if len(values) == m:
        picked = [values[i] for i in corners]
    elif len(values) == len(order):
        by_corner = dict(zip(order, values))
        picked = [by_corner[i] for i in corners]
    else:
        raise EulerFilletError(
            f"{what}: expected one value, one per vertex ({m}) or one per rounded corner ({len(order)}), "
            f"got {len(values)}"
        )
    if pairs:
        return checks.positive_sizes(picked, np.repeat(labels, 2).tolist(), what, upper).reshape(-1, 2)
    return checks.positive_sizes(picked, labels, what, upper)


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
    each a scalar, one value per vertex or one per entry of `corners`.  setback also takes
    one (L_in, L_out) pair per vertex or per entry of `corners` (shape (K, 2)): a pair
    with L_in != L_out gives an asymmetric corner (§2.5, eqs. 19-23; its ratio L_out / L_in
    must lie in the range asymmetric.reachable_range gives, else it is refused).  `corners`
    limits the rounding to those vertices (default: all, interior ones for an open polyline).
    Corners turning less than STRAIGHT_TOLERANCE are left as they are and listed in `skipped`.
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
    pair = sizes.reshape(len(idx), -1) if len(idx) else np.zeros((0, 1))   # (L_in, L_out) or L per corner
    asym = pair[:, 0] != pair[:, -1]
    sym = np.flatnonzero(~asym)
    n = np.zeros(len(idx), dtype=int)
    n[sym] = choose_n(alpha[sym], idx[sym], method, fixed, limit)
    groups = shape_groups(alpha[sym], n[sym], method)
    setbacks = np.empty(len(idx))
    if size_kind == "fraction":
        setbacks[:] = sizes * np.minimum(lengths[(idx - 1) % n_edges], lengths[idx % n_edges])
    elif size_kind == "setback":
        setbacks[:] = pair[:, 0]
    else:
        setbacks[:] = setback_from(groups, size_kind, sizes)
    setbacks_out = np.where(asym, pair[:, -1], setbacks)

    at_in = np.zeros(m)
    at_out = np.zeros(m)
    at_in[idx] = setbacks
    at_out[idx] = setbacks_out
    after = at_in[(np.arange(n_edges) + 1) % m]
    used = at_out[:n_edges] + after
    i = first_true(used > lengths * (1.0 + MEET_TOLERANCE))
    if i is not None:
        j = (i + 1) % m
        raise EulerFilletError(
            f"corner {i if at_out[i] else j}: setbacks {at_out[i]:.6g} + {after[i]:.6g} "
            f"overlap on the edge {i}-{j} of length {lengths[i]:.6g}"
        )
    keep_line = used < lengths * (1.0 - MEET_TOLERANCE)

    unit = edges / lengths[:, None]
    lines = np.empty((n_edges, 2, pts.shape[1]))
    lines[:, 0] = pts[:n_edges] + at_out[:n_edges, None] * unit
    lines[:, 1] = ends - after[:, None] * unit
    lines[~keep_line, 1] = lines[~keep_line, 0]

    placed = []
    for value_n, sel, shape in groups:
        rows = sym[sel]
        vertices = idx[rows]
        placed.append((rows, build_fillets(pts[vertices], t_in[rows], t_out[rows], e2[rows], alpha[rows], shape,
                                           setbacks[rows], value_n, method, vertices.tolist())))
    n_out = n.copy()
    rows = np.flatnonzero(asym)
    if rows.size:
        for group in asymmetric_fillets(pts[idx[rows]], t_in[rows], t_out[rows], e2[rows], alpha[rows],
                                        setbacks[rows], setbacks_out[rows], method, fixed, limit, idx[rows].tolist()):
            n[rows[group.rows]] = group.n_a
            n_out[rows[group.rows]] = group.n_b
            placed.append((rows[group.rows], group.poles))
    fillets = []
    kappa = np.empty(len(idx))
    for rows, poles in placed:
        vertices = idx[rows]
        # the fillets end exactly where the straight pieces (or the neighbouring fillets) do
        poles.pieces[0][:, 0] = lines[(vertices - 1) % m, 1]
        poles.pieces[-1][:, -1] = lines[vertices, 0]
        kappa[rows] = poles.kappa
        fillets.append((vertices, poles))

    return FilletResult(
        closed=closed,
        method=method,
        skipped=skipped,
        vertices=idx,
        size_values=n,
        size_out_values=n_out,
        setback_values=setbacks,
        setback_out_values=setbacks_out,
        curvature_values=kappa,
        segments=SegmentList(lines, keep_line, fillets, m, closed),
    )
