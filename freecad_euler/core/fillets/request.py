"""The one normaliser of a rounding request: which corners, at which sizes, by which method.

Every entry point that rounds a path (``fillet_path``, and ``fillet_polyline`` and
``corner_fillet`` through it; the App layer's features and ``fillet_sketch`` through those)
passes its arguments through ``fillet_request``, so an argument is checked once, in one
way, and a bad one raises one ``InputError`` naming it (and the corner).

The size argument is one of the size kinds (``core.sizes.SizeKind``): a number for every
corner, or a sequence with one entry per vertex of the path or one per entry of
``corners``.  An entry is a number or, for a setback only, an ``(L_in, L_out)`` pair: the
fillet leaves the incoming edge ``L_in`` before the corner and joins the outgoing one
``L_out`` after it (an asymmetric corner, docs/method.md §2.5).

>>> request = fillet_request(4, True, "bezier", {"setback": [1.0, (1.0, 2.0)]}, corners=[3, 1])
>>> request.vertices.tolist(), request.sizes.tolist()
([1, 3], [[1.0, 2.0], [1.0, 1.0]])
"""
from __future__ import annotations

import numbers
from collections.abc import Sequence as SequenceABC
from dataclasses import dataclass
from typing import Mapping, Optional, Sequence

import numpy as np
from numpy.typing import NDArray

from .. import checks
from ..errors import InputError
from ..methods import EulerMethod, MethodLike, method_of
from ..sizes import SizeKind, size_kind_of

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class FilletRequest:
    """A checked rounding request.

    method; size_kind; vertices: the corners to round, sorted, without repeats (K,); sizes:
    (K, 2) the size per corner in the kind's measure, (in, out) (equal where symmetric; only
    setbacks differ); polygon_size: a fixed Euler polygon size n, or None (the smallest
    passing n, up to max_polygon_size); skip_refused: whether a corner that cannot be
    rounded is left sharp and reported (True) or refuses the whole request (False).
    """

    method: EulerMethod
    size_kind: SizeKind
    vertices: NDArray[np.int_]
    sizes: FloatArray
    polygon_size: Optional[int]
    max_polygon_size: int
    skip_refused: bool = False

    @property
    def asymmetric(self) -> NDArray[np.bool_]:
        """Per corner: in and out sizes differ."""
        return self.sizes[:, 0] != self.sizes[:, 1]


def corner_range(vertex_count: int, closed: bool) -> range:
    """The vertices that can be corners: all of a closed path, the inner ones of an open one."""
    return range(vertex_count) if closed else range(1, vertex_count - 1)


def check_corners(corners: Optional[Sequence[int]], vertex_count: int, closed: bool) -> list[int]:
    """The corners in the order given (default: every vertex that can be a corner); each an
    integer (not a boolean) in corner_range."""
    allowed = corner_range(vertex_count, closed)
    if corners is None:
        return list(allowed)
    if isinstance(corners, (str, bytes)) or not isinstance(corners, (SequenceABC, np.ndarray)):
        raise InputError(f"corners must be a list of vertex indices, got {corners!r}", argument="corners")
    order = []
    for corner in corners:
        if isinstance(corner, (bool, np.bool_)) or not isinstance(corner, numbers.Integral):
            raise InputError(f"corner indices must be integers, got {corner!r}", argument="corners",
                             corner=repr(corner))
        corner = int(corner)
        if corner not in allowed:
            where = ("an end point of the open polyline" if 0 <= corner < vertex_count
                     else f"out of range 0..{vertex_count - 1}")
            raise InputError(f"cannot be rounded, it is {where}", argument="corners", corner=corner)
        order.append(corner)
    return order


def _entries(value: object, order: list[int], vertex_count: int, kind: SizeKind) -> list[object]:
    """One size entry per corner of ``order``, from a number or a sequence per vertex / per
    entry of corners (a per-vertex sequence wins where both counts agree)."""
    if _scalar(value):
        return [value] * len(order)
    if isinstance(value, (str, bytes)) or not isinstance(value, (SequenceABC, np.ndarray)):
        raise InputError(f"{kind}: not a number or a sequence of numbers: got {value!r}", argument=str(kind))
    values = list(value)
    if len(values) == vertex_count:
        return [values[c] for c in order]
    if len(values) == len(order):
        return values
    raise InputError(f"{kind}: expected one value, one per vertex ({vertex_count}) or one per rounded corner "
                     f"({len(order)}), got {len(values)}", argument=str(kind))


def _scalar(value: object) -> bool:
    """One value (a number, or anything that is not a sequence: refused later by its check)."""
    if isinstance(value, (list, tuple)):
        return False
    return not isinstance(value, np.ndarray) or value.ndim == 0


def _upper(kind: SizeKind) -> float:
    return 0.5 if kind is SizeKind.FRACTION else checks.MAX_COORDINATE


def _size_pair(entry: object, kind: SizeKind, corner: int) -> tuple[float, float]:
    """One corner's (in, out) from its entry: a number, or an (L_in, L_out) pair of setbacks."""
    if _scalar(entry):
        try:
            size = float(checks.positive_sizes([entry], [corner], str(kind), _upper(kind))[0])
        except InputError as error:
            raise error.at_corner(corner) from None
        return size, size
    if not kind.takes_pairs:
        raise InputError(f"{kind}: expected one number; only setback takes (L_in, L_out) pairs", argument=str(kind),
                         corner=corner)
    if isinstance(entry, (str, bytes)) or np.shape(entry) != (2,):
        raise InputError(f"setback: expected a number or an (L_in, L_out) pair, got {entry!r}", argument="setback",
                         corner=corner)
    try:
        pair = checks.positive_sizes(list(entry), [corner, corner], "setback")  # type: ignore[arg-type]
    except InputError as error:
        raise error.at_corner(corner) from None
    return float(pair[0]), float(pair[1])


def _fast_sizes(value: object, order: list[int], vertex_count: int, kind: SizeKind,
                labels: list[int]) -> Optional[FloatArray]:
    """The (K, 2) sizes of a plain numeric value without a loop over corners (a number, or a
    real array of one number per vertex / per corner), else None."""
    array = np.asarray(value) if isinstance(value, (numbers.Real, np.ndarray)) else None
    if array is None or array.dtype.kind not in "iuf" or isinstance(value, (bool, np.bool_)):
        return None
    pairs = array.ndim == 2 and array.shape[1:] == (2,) and kind.takes_pairs
    if array.ndim > (2 if pairs else 1):
        return None
    if array.ndim >= 1:
        if len(array) == vertex_count:
            array = array[np.asarray(order, dtype=int)]
        elif len(array) != len(order):
            return None
    if not pairs:
        sizes = checks.positive_sizes(np.broadcast_to(array, (len(order),)), labels, str(kind), _upper(kind))
        return np.repeat(sizes[:, None], 2, axis=1)
    return checks.positive_sizes(array.reshape(-1), np.repeat(labels, 2).tolist(), str(kind)).reshape(-1, 2)


def corner_sizes(value: object, order: list[int], vertex_count: int, kind: SizeKind) -> FloatArray:
    """(K, 2) sizes (in, out) per entry of ``order``, each checked (module docstring)."""
    fast = _fast_sizes(value, order, vertex_count, kind, order)
    if fast is not None:
        return fast
    entries = _entries(value, order, vertex_count, kind)
    return np.array([_size_pair(entry, kind, corner) for entry, corner in zip(entries, order)],
                    dtype=float).reshape(len(order), 2)


def merge_repeats(order: list[int], sizes: FloatArray) -> tuple[NDArray[np.int_], FloatArray]:
    """The corners sorted without repeats and their sizes; a corner listed twice with other
    sizes is refused."""
    vertices, first = np.unique(np.asarray(order, dtype=int), return_index=True)
    if len(vertices) != len(order):
        seen: dict[int, tuple[float, float]] = {}
        for corner, pair in zip(order, map(tuple, sizes.tolist())):
            if seen.setdefault(corner, pair) != pair:
                raise InputError("listed twice in corners with different sizes", argument="corners", corner=corner)
    return vertices, sizes[first]


def fillet_request(vertex_count: int, closed: bool, method: MethodLike, sizes: Mapping[str, object], *,
                   corners: Optional[Sequence[int]] = None, polygon_size: object = None,
                   max_polygon_size: object = 20, skip_refused: object = False) -> FilletRequest:
    """The checked request for a path of ``vertex_count`` vertices.

    Parameters
    ----------
    vertex_count : int
        Vertices of the path (a closed path's edge from the last vertex back to the first
        is not repeated).
    closed : bool
        Whether the path is closed (every vertex can be a corner) or open (the inner ones).
    method : str or EulerMethod
        ``"bezier"`` / ``"Bezier"``, ``"bspline"`` / ``"BSpline"`` or a method object.
    sizes : mapping
        The size keywords as given, e.g. ``{"setback": 2.0, "deviation": None}``: exactly one
        of them is not None (see the module docstring for its forms).
    corners : sequence of int, optional
        The corners to round (default: all).
    polygon_size, max_polygon_size : int
        A fixed Euler polygon size n (None or 0: automatic) and the automatic choice's limit.
    skip_refused : bool
        Leave a corner that cannot be rounded sharp and report it, instead of refusing.

    Returns
    -------
    FilletRequest
    """
    method = method_of(method)
    limit = checks.check_max_polygon_size(max_polygon_size)
    fixed = checks.check_polygon_size(polygon_size)
    skip = checks.flag(skip_refused, "skip_refused")
    name, value = checks.one_size(dict(sizes))
    kind = size_kind_of(name)
    order = check_corners(corners, vertex_count, bool(closed))
    vertices, per_corner = merge_repeats(order, corner_sizes(value, order, vertex_count, kind))
    return FilletRequest(method, kind, vertices, per_corner, fixed, limit, skip)
