"""The result of the rounding pipeline (path.fillet_path): a RoundedPath, its segments in
path order (PathSegments, made from the solvers' arrays as they are read) and a CornerRecord
per corner asked for (CornerTable), with its CornerStatus."""
from __future__ import annotations

from collections.abc import Mapping as MappingABC
from collections.abc import Sequence as SequenceABC
from dataclasses import dataclass, field
from enum import Enum
from functools import cached_property
from typing import Iterator, Mapping, Optional, Sequence, Union

import numpy as np
from numpy.typing import NDArray

from ..curves.segments import Segment, SegmentKind
from ..errors import EulerFilletError
from ..methods import EulerMethod
from .curved_corner import CurvedCorner
from .edges import CurveStretch, PathEdges
from .lines import LineCorners

FloatArray = NDArray[np.float64]
PathSegment = Union[Segment, CurveStretch]


class CornerStatus(str, Enum):
    """What became of a corner asked for."""

    ROUNDED = "rounded"
    STRAIGHT = "straight"        # turning below STRAIGHT_TOLERANCE: left as it is
    TANGENT = "tangent"          # next to a curve, the edges meet tangentially: left as it is
    REFUSED = "refused"          # no fillet fits (skip_refused): left sharp, ``reason`` says why


@dataclass(frozen=True, slots=True)
class CornerRecord:
    """One corner of a rounded path.

    vertex; status; setback, setback_out: L_in and L_out (arc lengths along curved
    neighbours); polygon_size, polygon_size_out: the Euler polygon sizes n of the halves from
    the incoming and to the outgoing edge (equal when symmetric); degree: of the fillet's
    curves; max_curvature: the largest curvature (unsigned); extremum: where it is (P_E on the
    bisector, the halves' joint J, or the cubic's extremum); reason: why a REFUSED corner was
    left sharp.  A corner that is not ROUNDED has 0 / NaN / None in the fillet fields.
    """

    vertex: int
    status: CornerStatus
    setback: float = 0.0
    setback_out: float = 0.0
    polygon_size: int = 0
    polygon_size_out: int = 0
    degree: int = 0
    max_curvature: float = float("nan")
    extremum: Optional[FloatArray] = None
    reason: Optional[EulerFilletError] = None


class CornerTable(MappingABC):
    """{vertex: CornerRecord} of every corner asked for, in vertex order, the records of the
    line-line corners made from the solver's arrays as they are read."""

    def __init__(self, method: EulerMethod, lines: Optional[tuple[NDArray[np.int_], LineCorners]],
                 others: dict[int, CornerRecord]) -> None:
        self._method = method
        self._lines = lines
        self._others = others
        self._row = {} if lines is None else dict(zip(lines[0].tolist(), range(len(lines[0]))))
        self._order = sorted(set(self._row) | set(others))

    def __getitem__(self, vertex: int) -> CornerRecord:
        if vertex in self._others:
            return self._others[vertex]
        row = self._row[vertex]
        solved = self._lines[1]  # type: ignore[index]
        n, n_out = (int(v) for v in solved.polygon_sizes[row])
        return CornerRecord(vertex, CornerStatus.ROUNDED, float(solved.setbacks[row, 0]), float(solved.setbacks[row, 1]),
                            n, n_out, self._method.curve_degree(max(n, n_out)), float(solved.kappa[row]),
                            solved.apex[row])

    def __iter__(self) -> Iterator[int]:
        return iter(self._order)

    def __len__(self) -> int:
        return len(self._order)


class CornerStatuses:
    """The queries of a result with ``corners``, {corner: CornerRecord} in corner order
    (RoundedPath here, the App layer's ProfileFillet)."""

    corners: Mapping[int, CornerRecord]

    def with_status(self, *statuses: CornerStatus) -> list[int]:
        """The corners (vertices, in order) whose status is one of these."""
        return [v for v, record in self.corners.items() if record.status in statuses]

    @property
    def rounded(self) -> list[int]:
        """The rounded corners' vertices, in order."""
        return self.with_status(CornerStatus.ROUNDED)

    @property
    def skipped(self) -> list[int]:
        """Corners left as they are: nearly straight, or tangent joints."""
        return self.with_status(CornerStatus.STRAIGHT, CornerStatus.TANGENT)

    @property
    def tangent(self) -> list[int]:
        """Corners next to a curved edge whose edges meet tangentially."""
        return self.with_status(CornerStatus.TANGENT)

    @property
    def refused(self) -> dict[int, EulerFilletError]:
        """{vertex: reason} of the corners left sharp (skip_refused)."""
        return {v: r.reason for v, r in self.corners.items() if r.status is CornerStatus.REFUSED}  # type: ignore[misc]

    def column(self, name: str) -> dict[int, object]:
        """{vertex: that field of its record} over the rounded corners, e.g. column("setback")."""
        return {v: getattr(r, name) for v, r in self.corners.items() if r.status is CornerStatus.ROUNDED}


@dataclass(eq=False)
class RoundedPath(CornerStatuses):
    """A rounded path: ``segments`` in path order (fillet and line Segments, CurveStretches
    of the curved edges; a closed path from corner 0's fillet to the segment back into it) and
    ``corners``, a CornerRecord per corner asked for."""

    closed: bool
    method: EulerMethod
    segments: Sequence[PathSegment] = field(repr=False)
    corners: Mapping[int, CornerRecord] = field(repr=False)


class PathSegments(SequenceABC):
    """The path's segments in order, made from the solver's results as they are read.

    Position j is segment r of vertex v: its fillet's curves first, then what is kept of the
    edge leaving v (if anything is).
    """

    def __init__(self, edges: PathEdges, trims: FloatArray, keep: NDArray[np.bool_], ends: FloatArray,
                 lines: Optional[tuple[NDArray[np.int_], LineCorners]], curved: dict[int, CurvedCorner]) -> None:
        self._edges = edges
        self._trims = trims
        self._keep = keep
        self._ends = ends
        self._lines = lines
        self._curved = curved

    @cached_property
    def _index(self) -> tuple[list[int], list[int], NDArray[np.int_], NDArray[np.int_], NDArray[np.int_]]:
        """Per position: vertex and the segment's place at it; per vertex: fillet curve count, line group, row."""
        m = self._edges.vertex_count
        curves = np.zeros(m, dtype=int)
        group = np.full(m, -1)
        row = np.zeros(m, dtype=int)
        if self._lines is not None:
            vertices, solved = self._lines
            for g, (rows, poles) in enumerate(solved.groups):
                curves[vertices[rows]] = len(poles.curves)
                group[vertices[rows]] = g
                row[vertices[rows]] = np.arange(len(rows))
        for vertex, corner in self._curved.items():
            curves[vertex] = len(corner.segments)
        counts = curves.copy()
        counts[: self._edges.edge_count] += self._keep
        order = np.arange(self._edges.edge_count if self._edges.closed else m)
        counts = counts[order]
        starts = np.repeat(np.cumsum(counts) - counts, counts)
        vertex = np.repeat(order, counts)
        return vertex.tolist(), (np.arange(len(starts)) - starts).tolist(), curves, group, row

    def __len__(self) -> int:
        return len(self._index[0])

    def _make(self, j: int) -> PathSegment:
        vertex, place, curves, group, row = self._index
        v, r = vertex[j], place[j]
        if r < curves[v]:
            if v in self._curved:
                source = self._curved[v].segments[r]
                return Segment(source.kind, source.degree, source.poles, source.knots, v)
            _, solved = self._lines  # type: ignore[misc]
            return solved.groups[group[v]][1].segment(int(row[v]), r, v)
        return self._kept(v)

    def _kept(self, k: int) -> PathSegment:
        """What is kept of edge k: a line between the trims, or the curved edge's stretch."""
        if k in self._edges.curves:
            start, cut = self._trims[k]
            return CurveStretch(k, float(start), float(self._edges.lengths[k] - cut))
        return Segment(SegmentKind.LINE, 1, self._ends[k].copy())

    def __getitem__(self, j):
        if isinstance(j, slice):
            return [self._make(k) for k in range(*j.indices(len(self)))]
        if j < 0:
            j += len(self)
        if not 0 <= j < len(self):
            raise IndexError("segment index out of range")
        return self._make(j)

    def __iter__(self) -> Iterator[PathSegment]:
        return (self._make(j) for j in range(len(self)))
