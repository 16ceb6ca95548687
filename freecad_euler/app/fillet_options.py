"""A fillet's options as the features, the scripting API and the task panel take them.

The core checks every value it is given (``core.fillets.request``, ``core.methods``,
``core.sizes``, ``core.checks``); this module maps the FreeCAD names onto the core's and adds
only what is FreeCAD's own: corners named by the base shape's vertices (``"Vertex7"``) as
well as by number, per-corner sizes that list the corners in the order given (0 = the common
size, in either slot of an ``(in, out)`` pair), and the feature's properties.
"""
from __future__ import annotations

import numbers
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from freecad_euler.core import checks
from freecad_euler.core.curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from freecad_euler.core.errors import InputError
from freecad_euler.core.methods import EulerMethod, method_of
from freecad_euler.core.sizes import SizeKind, size_kind_of

#: Per-corner size entry: a number, or an (in, out) pair of setbacks; 0 = the common size.
SizeEntry = object


@dataclass(frozen=True)
class FilletOptions:
    """The options of one fillet (one user action).

    method, size_kind, size (the common size); corners: the corners listed, as given (profile
    numbers or vertex names; empty = every corner, or the ones picked on the base);
    corner_sizes: one entry per corner that per-corner sizes follow (``size_corners``);
    polygon_size (None: automatic), max_polygon_size."""

    method: EulerMethod
    size_kind: SizeKind
    size: float
    corners: tuple = ()
    corner_sizes: tuple = ()
    polygon_size: Optional[int] = None
    max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE

    def properties(self) -> dict:
        """The EulerFillet feature's properties of these options."""
        inner, outer = corner_size_properties(self.corner_sizes)
        return dict(Method=self.method.value, SizeMode=self.size_kind.enum_value, Size=self.size,
                    Corners=[int(c) for c in self.corners], CornerSizes=inner, CornerSizesOut=outer,
                    PolygonSize=self.polygon_size or 0, MaxPolygonSize=self.max_polygon_size)

    def resolved(self, entry: SizeEntry) -> object:
        """A per-corner entry for the core: 0 (in either slot) replaced by the common size, a
        pair of equal sizes as one number."""
        def common(value: object) -> object:
            zero = isinstance(value, numbers.Real) and not isinstance(value, bool) and value == 0
            return self.size if zero else value

        if isinstance(entry, (list, tuple, np.ndarray)) and len(entry) == 2:
            pair = (common(entry[0]), common(entry[1]))
            return pair[0] if pair[0] == pair[1] else pair
        return common(entry)


def fillet_options(method: object = "Bezier", size_mode: object = "Setback", size: object = 1.0,
                   corners: Optional[Sequence] = None, corner_sizes: Optional[Sequence] = None,
                   polygon_size: object = 0, max_polygon_size: object = DEFAULT_MAX_POLYGON_SIZE) -> FilletOptions:
    """The options of the API's keywords (make_fillet, fillet_sketch, the panel), each through
    the core's check of its kind; corners and per-corner sizes are checked against the base
    when it is rounded (``profile_fillet.round_profile``)."""
    method = method_of(method)
    kind = size_kind_of(size_mode)
    upper = 0.5 if kind is SizeKind.FRACTION else checks.MAX_COORDINATE
    common = float(checks.positive_sizes([size], [None], kind.value, upper)[0])
    fixed = checks.check_polygon_size(polygon_size)
    limit = checks.check_max_polygon_size(max_polygon_size)
    listed = _sequence(corners, "corners", "vertex indices")
    sizes = _sequence(corner_sizes, "corner_sizes", "one size or (in, out) pair per corner")
    return FilletOptions(method, kind, common, listed, sizes, fixed, limit)


def _sequence(value: Optional[Sequence], name: str, what: str) -> tuple:
    if value is None:
        return ()
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        raise InputError(f"{name} must be a list of {what}, got {value!r}", argument=name)
    return tuple(value)


def corner_size_properties(entries: Sequence[SizeEntry]) -> tuple[list[float], list[float]]:
    """(CornerSizes, CornerSizesOut) of per-corner entries: a number x is (x, x), a pair
    (in, out) as it is (0 = the common size in both); CornerSizesOut is empty where every
    corner is symmetric, CornerSizes where every entry is 0 (all common)."""
    pairs = [tuple(e) if isinstance(e, (list, tuple, np.ndarray)) else (e, e) for e in entries]
    for pair in pairs:
        if len(pair) != 2 or not all(checks.is_real(v) for v in pair):
            raise InputError(f"corner_sizes: each entry is a number or an (in, out) pair of numbers, got {pair!r}",
                             argument="corner_sizes")
    inner = [float(p[0]) for p in pairs]
    outer = [float(p[1]) for p in pairs]
    return (inner if any(inner) or any(outer) else []), (outer if inner != outer else [])


def stored_corner_sizes(inner: Sequence[float], outer: Sequence[float], count: int) -> tuple:
    """The per-corner entries of stored CornerSizes / CornerSizesOut (either may be empty) for
    ``count`` corners: InputError where a non-empty list has another length."""
    for name, values in (("CornerSizes", inner), ("CornerSizesOut", outer)):
        if values and len(values) != count:
            raise InputError(f"{name}: {len(values)} values for {count} corners", argument=name)
    if not inner and not outer:
        return ()
    inner = list(inner) or [0.0] * count
    outer = list(outer) or inner
    return tuple(a if a == b else (a, b) for a, b in zip(inner, outer))
