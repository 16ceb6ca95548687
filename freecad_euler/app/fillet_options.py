"""The option names users see (features, scripting API, task panels) and their checks,
mapped to the core's call.

Every entry point passes its options through the checks here before it changes the
document, so a bad argument gives one ``EulerFilletError`` naming it, whatever the entry.
"""

import math
import numbers
from dataclasses import dataclass

from freecad_euler.core import (BEZIER, BSPLINE, DEFAULT_MAX_POLYGON_SIZE, FIRST_POLYGON_SIZE,  # noqa: F401
                                MAX_POLYGON_SIZE, MIN_POLYGON_SIZE)
from freecad_euler.core.errors import EulerFilletError


@dataclass(frozen=True)
class Method:
    """One fillet / blend method: its enumeration value, its label in the panels, its core key."""

    value: str
    label: str
    key: str


METHODS = (Method(BEZIER.value, BEZIER.label, BEZIER.name), Method(BSPLINE.value, BSPLINE.label, BSPLINE.name))
METHOD_VALUES = [m.value for m in METHODS]

SIZE_MODES = {
    "Setback": "setback",
    "Deviation": "deviation",
    "EdgeFraction": "fraction",
    "MinRadius": "min_radius",
}


def method_of(method):
    """The ``Method`` named ``method``: an enumeration value or a core key, any case."""
    if isinstance(method, str):
        for entry in METHODS:
            if method.lower() in (entry.value.lower(), entry.key):
                return entry
    raise EulerFilletError(f"unknown method {method!r}; use one of {METHOD_VALUES}")


def whole_number(value, name, low, high, automatic=False):
    """``value`` as an int in [low, high]; with ``automatic``, None or 0 (automatic) -> 0."""
    integral = isinstance(value, numbers.Integral) and not isinstance(value, bool)
    if automatic and (value is None or (integral and value == 0)):
        return 0
    if not (integral and low <= value <= high):
        allowed = f"{'0 (automatic) or ' if automatic else ''}a whole number from {low} to {high}"
        raise EulerFilletError(f"{name} must be {allowed}, got {value!r}")
    return int(value)


def check_polygon_sizes(polygon_size=0, max_polygon_size=DEFAULT_MAX_POLYGON_SIZE):
    """(n, limit): ``polygon_size`` 0/None (automatic) or MIN..MAX, ``max_polygon_size`` FIRST..MAX."""
    size = whole_number(polygon_size, "polygon_size", MIN_POLYGON_SIZE, MAX_POLYGON_SIZE, automatic=True)
    limit = whole_number(max_polygon_size, "max_polygon_size", FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE)
    return size, limit


def positive_number(value, name):
    """``value`` as a finite float > 0."""
    if not isinstance(value, numbers.Real) or isinstance(value, bool):
        raise EulerFilletError(f"{name} must be a number, got {value!r}")
    if not (value > 0 and math.isfinite(value)):
        raise EulerFilletError(f"{name} must be > 0 and finite, got {value!r}")
    return float(value)


def check_corners(corners):
    """Vertex indices: None or an iterable of whole numbers >= 0 -> list of int ([] = all)."""
    if corners is None:
        return []
    if isinstance(corners, (str, bytes)) or not hasattr(corners, "__iter__"):
        raise EulerFilletError(f"corners must be a list of vertex indices, got {corners!r}")
    picked = list(corners)
    for index in picked:
        if not isinstance(index, numbers.Integral) or isinstance(index, bool) or index < 0:
            raise EulerFilletError(f"corners must be vertex indices (whole numbers >= 0), got {index!r}")
    return [int(index) for index in picked]


def size_or_zero(value, what):
    """A per-corner size: 0 (the common one) or a finite number > 0."""
    if isinstance(value, numbers.Real) and not isinstance(value, bool) and value == 0:
        return 0.0
    return positive_number(value, what)


def size_corners(corners, base_corners=()):
    """The corners that per-corner sizes follow: ``corners`` when it lists any, else the
    vertices picked by the base's sub-elements (``Polyline.corners``, sorted)."""
    return list(corners) if corners else list(base_corners)


def check_corner_sizes(corner_sizes, corners, size_mode):
    """Per-corner sizes, one per entry of ``corners``: each a number or an ``(in, out)`` pair
    (0 = the common size; out 0 = the same as in) -> list of ``(in, out)`` floats.  Pairs
    with an out size are setbacks only (Setback mode)."""
    if corner_sizes is None:
        return []
    if isinstance(corner_sizes, (str, bytes)) or not hasattr(corner_sizes, "__iter__"):
        raise EulerFilletError(f"corner_sizes must be a list with one size or (in, out) pair per corner, "
                               f"got {corner_sizes!r}")
    entries = list(corner_sizes)
    if entries and len(entries) != len(corners):
        raise EulerFilletError(f"corner_sizes: {len(entries)} values for {len(corners)} corners; give one "
                               f"per entry of corners (0 = the common size)")
    pairs = []
    seen = {}
    for corner, entry in zip(corners, entries):
        what = f"corner {corner}: size"
        if isinstance(entry, numbers.Real) and not isinstance(entry, bool):
            pair = (size_or_zero(entry, what), 0.0)
        elif not isinstance(entry, (str, bytes)) and hasattr(entry, "__len__") and len(entry) == 2:
            pair = (size_or_zero(entry[0], what), size_or_zero(entry[1], f"corner {corner}: out size"))
        else:
            raise EulerFilletError(f"{what} must be a number or an (in, out) pair, got {entry!r}")
        if pair[1] and size_mode != "Setback":
            raise EulerFilletError(f"corner {corner}: an (in, out) pair of sizes needs the size mode Setback "
                                   f"(got {size_mode})")
        if seen.setdefault(corner, pair) != pair:
            raise EulerFilletError(f"corner {corner}: listed twice in corners with different sizes")
        pairs.append(pair)
    return pairs


def check_options(method, size_mode, size, corners=None, polygon_size=0,
                  max_polygon_size=DEFAULT_MAX_POLYGON_SIZE, corner_sizes=None, base_corners=()):
    """The fillet options checked and normalised (method as its enumeration value, size a float,
    corners a list, corner sizes a list of (in, out) pairs (see ``check_corner_sizes``), one per
    entry of ``size_corners(corners, base_corners)``, polygon sizes ints, 0 = automatic);
    ``EulerFilletError`` names a bad one.  The one check of an entry point's options: what
    takes its result (``round_checked``) checks them no more."""
    entry = method_of(method)
    if size_mode not in SIZE_MODES:
        raise EulerFilletError(f"unknown size mode {size_mode!r}; use one of {sorted(SIZE_MODES)}")
    size = positive_number(size, "the fillet size")
    n, limit = check_polygon_sizes(polygon_size, max_polygon_size)
    corners = check_corners(corners)
    return dict(method=entry.value, size_mode=size_mode, size=size, corners=corners,
                corner_sizes=check_corner_sizes(corner_sizes, size_corners(corners, base_corners), size_mode),
                polygon_size=n, max_polygon_size=limit)


def aligned_corner_sizes(corners, corner_sizes, picked):
    """The (in, out) pairs of ``corners`` for the vertices ``picked`` (0, 0 where none is given)."""
    given = dict(zip(corners, corner_sizes))
    return [given.get(vertex, (0.0, 0.0)) for vertex in picked]


def corner_values(size, corner_sizes):
    """The core's size argument for per-corner (in, out) pairs over the common ``size``: one
    value per corner, or (in, out) rows when some corner is asymmetric."""
    pairs = [(inner or size, outer or inner or size) for inner, outer in corner_sizes]
    if all(inner == outer for inner, outer in pairs):
        return [inner for inner, _ in pairs]
    return [list(pair) for pair in pairs]


def fillet_points(points, closed, curves=None, **options):
    """Run ``core.chain.fillet_chain`` (for a pure polyline: ``core.fillet_polyline``) with the
    document-level options (checked by ``check_options``); ``curves``: {edge index: curved edge}."""
    return round_checked(points, closed, curves, check_options(**options))


def round_checked(points, closed, curves, options, base_corners=()):
    """``fillet_points`` for options ``check_options`` returned (with the same ``base_corners``):
    the corners listed and those picked on the base are rounded, each per-corner size going to
    its entry of ``size_corners``."""
    from freecad_euler.core.fillets.path import fillet_chain

    size, corners = options["size"], options["corners"]
    if base_corners or options["corner_sizes"]:
        # sorted, so that a list of every vertex reads the same as one value per vertex
        corners = sorted(set(corners) | set(base_corners))
    if options["corner_sizes"]:
        listed = size_corners(options["corners"], base_corners)
        size = corner_values(size, aligned_corner_sizes(listed, options["corner_sizes"], corners))
    return fillet_chain(
        points,
        curves or {},
        closed=closed,
        method=method_of(options["method"]).key,
        corners=corners or None,
        polygon_size=options["polygon_size"] or None,
        max_polygon_size=options["max_polygon_size"],
        **{SIZE_MODES[options["size_mode"]]: size},
    )


def per_corner(mapping):
    """{vertex: value} -> values in vertex order."""
    return [mapping[vertex] for vertex in sorted(mapping)]
