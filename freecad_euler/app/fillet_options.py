"""Document-level fillet options (Method, SizeMode) -> the core's call."""

import numbers

from freecad_euler.core.errors import EulerFilletError

METHODS = {"Bezier": "bezier", "BSpline": "bspline"}

SIZE_MODES = {
    "Setback": "setback",
    "Deviation": "deviation",
    "EdgeFraction": "fraction",
    "MinRadius": "min_radius",
}


def check_options(method, size_mode, size, degree=0, max_degree=20):
    """Raise ``EulerFilletError`` for an unknown option or a size <= 0."""
    if method not in METHODS:
        raise EulerFilletError(f"unknown method {method!r}; use one of {sorted(METHODS)}")
    if size_mode not in SIZE_MODES:
        raise EulerFilletError(f"unknown size mode {size_mode!r}; use one of {sorted(SIZE_MODES)}")
    if not isinstance(size, numbers.Real) or isinstance(size, bool):
        raise EulerFilletError(f"the fillet size must be a number, got {size!r}")
    if not size > 0:
        raise EulerFilletError(f"the fillet size must be > 0, got {size!r}")
    if degree < 0:
        raise EulerFilletError(f"the degree must be 0 (automatic) or a fixed n, got {degree!r}")
    if max_degree < 4:
        raise EulerFilletError(f"the maximum degree must be at least 4, got {max_degree!r}")


def fillet_points(points, closed, *, method, size_mode, size, corners=None,
                  degree=0, max_degree=20):
    """Run ``core.fillet_polyline`` with the document-level option names."""
    from freecad_euler.core import fillet_polyline

    check_options(method, size_mode, size, degree, max_degree)
    return fillet_polyline(
        points,
        closed=closed,
        method=METHODS[method],
        corners=list(corners) if corners else None,
        polygon_size=degree,
        max_polygon_size=max_degree,
        **{SIZE_MODES[size_mode]: float(size)},
    )


def per_corner(mapping):
    """{vertex: value} -> values in vertex order."""
    return [mapping[vertex] for vertex in sorted(mapping)]
