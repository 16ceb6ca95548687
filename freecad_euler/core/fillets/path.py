"""Rounding the corners of a path of lines and curved edges: the one rounding pipeline.

``fillet_path`` rounds an open or closed path (edges.py: vertices, straight edges, curved
edges in the plane) in one way for every caller:

1. the request is checked once (request.fillet_request: method, corners, sizes);
2. each corner is classified: between two lines (rounded all at once, lines.py), next to a
   curved edge at an angle (next_to_curves.py), nearly straight (turning below
   STRAIGHT_TOLERANCE) or a tangent joint next to a curve (below TANGENT_TOLERANCE): the last
   two are left as they are;
3. the setbacks trim every edge from both ends (a line keeps its middle part, a curved
   edge its CurveStretch), and setbacks that overlap on an edge are refused;
4. the result is a RoundedPath: the segments in path order and a CornerRecord per corner.

A corner that cannot be rounded refuses the whole call (NoSolutionError naming it) or, with
``skip_refused``, is left sharp and recorded as REFUSED with its reason while the others are
rounded.  The result's classes are in rounded.py.
"""
from __future__ import annotations

from typing import Mapping, Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..checks import STRAIGHT_TOLERANCE
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from ..errors import EulerFilletError, NoSolutionError
from ..methods import BEZIER, MethodLike
from .curved_corner import CurvedCorner
from .edges import CurvedEdge, PathEdges
from .lines import LineCorners, line_corners
from .fits import refusal, size_refusal
from .next_to_curves import SizeMiss, fillet_at, is_tangent, setbacks_at
from .request import FilletRequest, fillet_request
from .rounded import CornerRecord, CornerStatus, CornerTable, PathSegments, RoundedPath

FloatArray = NDArray[np.float64]

#: Relative tolerance on an edge length within which two setbacks "meet exactly".
MEET_TOLERANCE = 1e-12


def turning_angles(before: FloatArray, after: FloatArray) -> FloatArray:
    """|alpha| between the edge vectors before and after each corner: atan2(|b x a|, b . a),
    accurate at small angles (no normalisation needed)."""
    dot = np.einsum("ij,ij->i", before, after)
    if before.shape[1] == 2:
        cross = np.abs(before[:, 0] * after[:, 1] - before[:, 1] * after[:, 0])
    else:
        cross = np.linalg.norm(np.cross(before, after), axis=1)
    return np.arctan2(cross, dot)


def fillet_path(
    points: ArrayLike,
    curves: Optional[Mapping[int, CurvedEdge]] = None,
    *,
    closed: bool,
    method: MethodLike = BEZIER,
    setback: object = None,
    deviation: object = None,
    fraction: object = None,
    min_radius: object = None,
    corners: Optional[Sequence[int]] = None,
    polygon_size: Optional[int] = None,
    max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
    skip_refused: bool = False,
) -> RoundedPath:
    """Round the corners of a path of lines and curved edges with G2 Euler fillets.

    Parameters
    ----------
    points : array_like, (m, 2) or (m, 3)
        The vertices; a closed path may repeat its first point at the end.
    curves : mapping, optional
        {edge index: CurvedEdge}: the edges that are curved (edge k runs from vertex k to
        k + 1; planar paths only).  The others are straight.
    closed : bool
        Whether the last vertex joins the first.
    method : {"bezier", "bspline"} or EulerMethod
        Euler Bézier (two halves of degree n per corner) or Euler B-spline (one cubic).
    setback, deviation, fraction, min_radius : float or sequence
        Exactly one: the size of every corner, or one per vertex, or one per entry of
        ``corners`` (request.py).  setback = L_S, the distance from the corner to where the
        fillet leaves each edge (an (L_in, L_out) pair: asymmetric, §2.5); deviation = L_E,
        from the corner to the fillet; fraction = L_S / the shorter adjacent edge, in
        (0, 0.5]; min_radius = the smallest radius of curvature.  Next to a curved edge,
        setbacks are arc lengths along it and the deviation is measured to the fillet's
        curvature extremum.
    corners : sequence of int, optional
        The vertices to round (default: all; an open path's end points cannot be).
    polygon_size : int, optional
        A fixed Euler polygon size n (None or 0: the smallest n >= 4 whose half passes the
        exact monotone-curvature test, Algorithm 1, up to ``max_polygon_size``).
    skip_refused : bool
        Leave a corner no fillet fits sharp (recorded REFUSED with its reason) and round the
        others, instead of refusing the call.

    Returns
    -------
    RoundedPath

    Raises
    ------
    InputError
        Invalid arguments (named, with the corner where there is one).
    NoSolutionError
        A corner that cannot be rounded (without skip_refused): overlapping setbacks, a
        turning too close to a reversal, a polygon size above the limit, a setback ratio out
        of the reachable range.

    Examples
    --------
    >>> square = [(0, 0), (10, 0), (10, 10), (0, 10)]
    >>> path = fillet_path(square, closed=True, setback=2.0)
    >>> path.rounded, path.corners[1].polygon_size, round(path.corners[1].setback, 9)
    ([0, 1, 2, 3], 5, 2.0)
    >>> [s.kind.value for s in path.segments][:3]
    ['bezier', 'bezier', 'line']
    """
    from .. import checks

    closed = checks.flag(closed, "closed")
    edges = PathEdges(points, curves, closed)
    request = fillet_request(edges.vertex_count, closed, method,
                             {"setback": setback, "deviation": deviation, "fraction": fraction,
                              "min_radius": min_radius},
                             corners=corners, polygon_size=polygon_size, max_polygon_size=max_polygon_size,
                             skip_refused=skip_refused)
    return _Rounding(edges, request).run()


class _SizeTable(dict):
    """{vertex: (size in, size out)}, each entry made from the request's arrays when first
    read (only the corners next to curves read them, so a long polyline makes none)."""

    def __init__(self, vertices: NDArray[np.int_], sizes: FloatArray) -> None:
        super().__init__()
        self._vertices, self._sizes = vertices, sizes

    def __missing__(self, vertex: int) -> tuple[float, float]:
        k = int(np.searchsorted(self._vertices, vertex))
        value = (float(self._sizes[k, 0]), float(self._sizes[k, 1]))
        self[vertex] = value
        return value


class _Rounding:
    """The state of one fillet_path call: the corners' classification, solutions and trims."""

    def __init__(self, edges: PathEdges, request: FilletRequest) -> None:
        self.edges = edges
        self.request = request
        self.others: dict[int, CornerRecord] = {}
        self.curved: dict[int, CurvedCorner] = {}
        self.pending: list[int] = []          # corners next to curves whose setbacks are known
        self.sizes = _SizeTable(request.vertices, request.sizes)

    def refuse(self, error: EulerFilletError) -> None:
        """Record a corner's refusal (skip_refused), or raise it."""
        if not self.request.skip_refused or not isinstance(error, NoSolutionError) or error.corner is None:
            raise error
        vertex = int(error.corner)  # type: ignore[call-overload]
        self.others[vertex] = CornerRecord(vertex, CornerStatus.REFUSED, reason=error)
        self.curved.pop(vertex, None)
        if vertex in self.pending:
            self.pending.remove(vertex)

    def run(self) -> RoundedPath:
        edges, vertices = self.edges, self.request.vertices
        k_in, k_out = edges.edges_at(vertices)
        both_lines = edges.straight[k_in] & edges.straight[k_out]
        line_vertices = vertices[both_lines]
        for vertex in vertices[~both_lines].tolist():
            if is_tangent(edges, vertex):
                self.others[vertex] = CornerRecord(vertex, CornerStatus.TANGENT)
        lines = self.solve_lines(line_vertices)
        self.curved_setbacks([v for v in vertices[~both_lines].tolist() if v not in self.others])
        while True:
            trims = self.trims(lines)
            overlap = self.overlaps(trims)
            if overlap is None and not self.solve_curved():
                break
            for error in overlap or ():
                self.refuse(error)
            if lines is not None:
                kept = ~np.isin(lines[0], list(self.others))
                lines = self.solve_lines(lines[0][kept]) if kept.any() else None
        keep = trims.sum(axis=1) < edges.lengths * (1.0 - MEET_TOLERANCE)
        ends = self.kept_ends(trims, keep, lines)
        records = {**self.others, **{v: self.curved_record(v, c) for v, c in self.curved.items()}}
        table = CornerTable(self.request.method, lines, records)
        return RoundedPath(edges.closed, self.request.method,
                           PathSegments(edges, trims, keep, ends, lines, self.curved), table)

    def kept_ends(self, trims: FloatArray, keep: NDArray[np.bool_],
                   lines: Optional[tuple[NDArray[np.int_], LineCorners]]) -> FloatArray:
        """(E, 2, d): where what is kept of each straight edge starts and ends (P_k + cut_0 u,
        P_(k+1) - cut_1 u; both at the first where nothing is kept); the fillets next to
        lines are made to end exactly there."""
        edges = self.edges
        count, m = edges.edge_count, edges.vertex_count
        unit = edges.chords / np.where(edges.straight, edges.lengths, 1.0)[:, None]
        ends = np.empty((count, 2, edges.points.shape[1]))
        ends[:, 0] = edges.points[:count] + trims[:, :1] * unit
        ends[:, 1] = edges.points[(np.arange(count) + 1) % m] - trims[:, 1:] * unit
        ends[~keep, 1] = ends[~keep, 0]
        if lines is not None:
            vertices, solved = lines
            k_in, k_out = edges.edges_at(vertices)
            for rows, poles in solved.groups:
                poles.curves[0][:, 0] = ends[k_in[rows], 1]
                poles.curves[-1][:, -1] = ends[k_out[rows], 0]
        for vertex, corner in self.curved.items():
            k_in, k_out = (int(k) for k in edges.edges_at(np.array(vertex)))
            if edges.straight[k_in]:
                corner.segments[0].poles[0] = ends[k_in, 1]
            if edges.straight[k_out]:
                corner.segments[-1].poles[-1] = ends[k_out, 0]
        return ends

    def solve_lines(self, vertices: NDArray[np.int_]) -> Optional[tuple[NDArray[np.int_], LineCorners]]:
        """The line-line corners at ``vertices`` (those nearly straight left out), rounded at
        once; refusals recorded (skip_refused) and the rest solved again."""
        edges, request = self.edges, self.request
        while True:
            if self.others:
                vertices = vertices[~np.isin(vertices, np.fromiter(self.others, dtype=int, count=len(self.others)))]
            if vertices.size == 0:
                return None
            m = edges.vertex_count
            previous, corner, following = (edges.points[(vertices + d) % m] for d in (-1, 0, 1))
            straight = turning_angles(corner - previous, following - corner) < STRAIGHT_TOLERANCE
            for vertex in vertices[straight].tolist():
                self.others[vertex] = CornerRecord(vertex, CornerStatus.STRAIGHT)
            if straight.any():
                continue
            k_in, k_out = edges.edges_at(vertices)
            sizes = self.request.sizes[np.searchsorted(self.request.vertices, vertices)]
            try:
                solved = line_corners(previous, corner, following, request.size_kind, sizes,
                                      np.column_stack([edges.lengths[k_in], edges.lengths[k_out]]), request.method,
                                      request.polygon_size, request.max_polygon_size, vertices)
            except EulerFilletError as error:
                self.refuse(error)
                continue
            return vertices, solved

    def curved_setbacks(self, vertices: list[int]) -> None:
        """The setbacks of the corners next to a curved edge (and their fillets, where finding
        the setbacks needed them), one by one."""
        request = self.request
        for vertex in vertices:
            try:
                solved = setbacks_at(self.edges, vertex, request.size_kind, self.sizes[vertex], request.method,
                                     request.polygon_size, request.max_polygon_size)
                if isinstance(solved, SizeMiss):
                    raise size_refusal(solved, self.edges, vertex, request.size_kind, request.method,
                                       request.polygon_size, request.max_polygon_size)
                setbacks, corner = solved
                self.check_fits(vertex, setbacks)
            except EulerFilletError as error:
                self.refuse(error)
                continue
            self.sizes[vertex] = setbacks
            self.pending.append(vertex)
            if corner is not None:
                self.curved[vertex] = corner

    def solve_curved(self) -> bool:
        """The fillets of the corners next to a curved edge whose setbacks fit; whether one
        was refused (skip_refused: the trims change)."""
        request, refused = self.request, False
        for vertex in self.pending:
            if vertex in self.curved or vertex in self.others:
                continue
            try:
                self.curved[vertex] = fillet_at(self.edges, vertex, self.sizes[vertex], request.method,
                                                request.polygon_size, request.max_polygon_size)
            except NoSolutionError as error:
                self.refuse(refusal(error, self.edges, vertex, request.size_kind, self.sizes[vertex], request.method,
                                    request.polygon_size, request.max_polygon_size))
                refused = True
            except EulerFilletError as error:
                self.refuse(error)
                refused = True
        self.pending = [v for v in self.pending if v in self.curved]
        return refused

    def check_fits(self, vertex: int, setbacks: tuple[float, float]) -> None:
        """Refuse a setback longer than its neighbouring edge."""
        for k, s in sorted(zip((int(k) for k in self.edges.edges_at(np.array(vertex))), setbacks)):
            length = float(self.edges.lengths[k])
            if s > length * (1.0 + MEET_TOLERANCE):
                what = "line" if self.edges.straight[k] else "curved edge"
                where = "before" if k == (vertex - 1) % self.edges.edge_count else "after"
                raise NoSolutionError(f"setback {s:.6g} is longer than the neighbouring {what} {where} this corner, "
                                      f"of length {length:.6g}; a setback of at most {length:.6g} fits", corner=vertex)

    def curved_record(self, vertex: int, corner: CurvedCorner) -> CornerRecord:
        setback_in, setback_out = self.sizes[vertex]
        return CornerRecord(vertex, CornerStatus.ROUNDED, float(setback_in), float(setback_out),
                            corner.polygon_size, corner.polygon_size, corner.degree, float(corner.max_curvature),
                            corner.extremum)

    def trims(self, lines: Optional[tuple[NDArray[np.int_], LineCorners]]) -> FloatArray:
        """Per edge: the length cut at its start (the fillet at its start vertex, L_out) and at
        its end (the fillet at its end vertex, L_in)."""
        edges = self.edges
        trims = np.zeros((edges.edge_count, 2))
        if lines is not None:
            vertices, solved = lines
            k_in, k_out = edges.edges_at(vertices)
            trims[k_out, 0] = solved.setbacks[:, 1]
            trims[k_in, 1] = solved.setbacks[:, 0]
        for vertex in self.pending:
            if vertex in self.others:
                continue
            k_in, k_out = (int(k) for k in edges.edges_at(np.array(vertex)))
            trims[k_in, 1], trims[k_out, 0] = self.sizes[vertex][0], self.sizes[vertex][1]
        return trims

    def overlaps(self, trims: FloatArray) -> Optional[list[NoSolutionError]]:
        """The refusals of setbacks that overlap on an edge (both corners of the edge), or None."""
        edges = self.edges
        used = trims.sum(axis=1)
        over = np.flatnonzero(used > edges.lengths * (1.0 + MEET_TOLERANCE))
        if over.size == 0:
            return None
        errors = []
        m = edges.vertex_count
        for k in over.tolist() if self.request.skip_refused else over[:1].tolist():
            a, b = k, (k + 1) % m
            what = "edge" if edges.straight[k] else "curved edge"
            length = float(edges.lengths[k])
            ends = [(v, where) for v, cut, where in ((a, trims[k, 0], "after"), (b, trims[k, 1], "before"))
                    if cut > 0.0]
            for vertex, where in ends[: None if self.request.skip_refused else 1]:
                errors.append(NoSolutionError(
                    f"setbacks {trims[k, 0]:.6g} + {trims[k, 1]:.6g} overlap on the {what} {where} this corner, of "
                    f"length {length:.6g} (together at most {length:.6g} fit; or leave one of the corners out)",
                    corner=vertex))
        return errors
