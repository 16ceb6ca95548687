"""Corners between two straight edges, all at once (§2.1, §2.2, §2.5).

Every such corner of a path is rounded in its own plane from the canonical half of its
turning |alpha| and polygon size n (half.py), scaled and placed (placement.py); corners
sharing an n are solved as one array computation, and a corner with a setback pair
L_in != L_out is the asymmetric pair of halves of asymmetric.py.  The result holds, per
corner, the setbacks on both edges, the polygon sizes, the largest curvature and the point
where it is, and the fillets' poles grouped as they were solved.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np
from numpy.typing import NDArray

from ..checks import check_turning
from ..methods import EulerMethod
from ..sizes import SizeKind
from .asymmetric import asymmetric_fillets
from .half import choose_n, setback_from, shape_groups
from .placement import FilletPoles, build_fillets, corner_frames

FloatArray = NDArray[np.float64]


@dataclass(slots=True)
class LineCorners:
    """The fillets of K line-line corners.

    setbacks: (K, 2) L_in, L_out; polygon_sizes: (K, 2) n_a, n_b (equal when symmetric);
    edges: (K, 2) the halves' Euler polygon edges l_a, l_b; kappa: the largest curvature
    (unsigned); apex: (K, d) where it is (P_E on the bisector, or the halves' joint J of an
    asymmetric corner); alpha: the signed turning; groups: (rows, FilletPoles) of the
    corners solved together.
    """

    setbacks: FloatArray
    polygon_sizes: NDArray[np.int_]
    edges: FloatArray
    kappa: FloatArray
    apex: FloatArray
    alpha: FloatArray
    groups: list[tuple[NDArray[np.int_], FilletPoles]]


def setbacks_of(kind: SizeKind, sizes: FloatArray, alpha: FloatArray, lengths: FloatArray, method: EulerMethod,
                polygon_size: Optional[int], limit: int, labels: Sequence[int]) -> tuple[FloatArray, NDArray[np.int_], list]:
    """(L_in, L_out) per corner from its sizes in the kind's measure, n of the symmetric corners
    (0 for the asymmetric ones) and their shape groups.  fraction: of the shorter adjacent
    edge (``lengths`` (K, 2)); deviation and min_radius: through the corner's half shape."""
    asym = sizes[:, 0] != sizes[:, 1]
    sym = np.flatnonzero(~asym)
    n = np.zeros(len(sizes), dtype=int)
    n[sym] = choose_n(alpha[sym], labels[sym], method, polygon_size, limit)
    groups = shape_groups(alpha[sym], n[sym], method)
    setbacks = sizes.copy()
    if kind is SizeKind.FRACTION:
        setbacks = sizes * lengths.min(axis=1)[:, None]
    elif kind is not SizeKind.SETBACK:
        setbacks[sym] = setback_from(groups, kind, sizes[sym, 0])[:, None]
    return setbacks, n, [(sym[sel], value, shape) for value, sel, shape in groups]


def line_corners(previous: FloatArray, corner: FloatArray, following: FloatArray, kind: SizeKind,
                 sizes: FloatArray, lengths: FloatArray, method: EulerMethod, polygon_size: Optional[int],
                 limit: int, labels: Sequence[int]) -> LineCorners:
    """Round the corners previous-corner-following (each (K, d)) at their sizes (K, 2) in the
    kind's measure; lengths (K, 2): the adjacent edges' lengths (for fractions).  Raises
    NoSolutionError at the first corner that cannot be rounded (its ``corner`` is its label)."""
    labels = np.asarray(labels)      # vertex numbers: indexed by rows, they name corners in errors
    t_in, t_out, alpha, sign, e2 = corner_frames(previous, corner, following)
    check_turning(alpha, labels)
    setbacks, n, groups = setbacks_of(kind, sizes, alpha, lengths, method, polygon_size, limit, labels)
    count, dim = corner.shape
    kappa = np.empty(count)
    apex = np.empty((count, dim))
    polygon_sizes = np.repeat(n[:, None], 2, axis=1)
    edges = np.empty((count, 2))
    placed = []
    for rows, value, shape in groups:
        poles = build_fillets(corner[rows], t_in[rows], t_out[rows], e2[rows], alpha[rows], shape,
                              setbacks[rows, 0], value, method, labels[rows])
        placed.append((rows, poles))
    asym = np.flatnonzero(setbacks[:, 0] != setbacks[:, 1])
    if asym.size:
        for group in asymmetric_fillets(corner[asym], t_in[asym], t_out[asym], e2[asym], alpha[asym],
                                        setbacks[asym, 0], setbacks[asym, 1], method, polygon_size, limit,
                                        labels[asym]):
            rows = asym[group.rows]
            polygon_sizes[rows] = (group.n_a, group.n_b)
            edges[rows, 1] = group.edge_out
            placed.append((rows, group.poles))
    symmetric = setbacks[:, 0] == setbacks[:, 1]
    for rows, poles in placed:
        kappa[rows] = poles.kappa
        apex[rows] = poles.apex
        edges[rows, 0] = poles.edge
    edges[symmetric, 1] = edges[symmetric, 0]
    return LineCorners(setbacks, polygon_sizes, edges, kappa, apex, sign * alpha, placed)
