"""Pure-numpy core of Euler Fillet: Euler polygons, Euler Bézier / B-spline fillets.

No FreeCAD import anywhere below this package.  Equation numbers refer to the method,
docs/method.md in the project: Definition 1.1 (Euler polygon), eqs. 2-6 (Bézier half),
7-16 (B-spline half), 17-18 (middle plane of space blends).  What differs between the two
methods lives in methods.py (EulerMethod, chosen once by method_of); input checks in
checks.py.
"""
from .curves.bezier import bernstein_basis, bezier_derivative, bezier_derivatives, bezier_points
from .curves.bspline import (
    bspline_basis,
    bspline_derivative,
    bspline_derivatives,
    bspline_points,
    clamp_uniform,
    insert_knot,
    uniform_knots,
)
from .curves.clothoid import ClothoidCorner, clothoid_corner, fresnel
from .checks import MAX_TANGENT_ERROR, REVERSAL_TOLERANCE, STRAIGHT_TOLERANCE
from .fillets.corner import CornerFillet, corner_fillet
from .curves.curvature import curvature, integrate
from .errors import EulerFilletError, InputError, NoSolutionError
from .blends.hermite import Blend, hermite_2d, solve_hermite
from .blends.hermite_g2 import G2Blend, hermite_g2
from .fairness.monotone import critical_angle, curvature_is_monotone, half_is_monotone
from .methods import BEZIER, BSPLINE, METHOD_VALUES, METHODS, EulerMethod, half_polygon, max_curvature_unit, method_of
from .sizes import SIZE_KINDS, SIZE_MODE_VALUES, SizeKind, size_kind_of
from .curves.polygon import (
    DEFAULT_MAX_POLYGON_SIZE,
    FIRST_POLYGON_SIZE,
    MAX_POLYGON_SIZE,
    MIN_POLYGON_SIZE,
    euler_polygon,
)
from .fillets.edges import CircularArc, CurvedEdge, CurveStretch
from .fillets.path import fillet_path
from .fillets.rounded import CornerRecord, CornerStatus, RoundedPath
from .fillets.polyline import fillet_polyline
from .curves.segments import Segment, SegmentKind
from .blends.space import blend_3d, middle_plane

__all__ = [
    "BEZIER",
    "BSPLINE",
    "Blend",
    "DEFAULT_MAX_POLYGON_SIZE",
    "FIRST_POLYGON_SIZE",
    "MAX_POLYGON_SIZE",
    "MAX_TANGENT_ERROR",
    "METHODS",
    "MIN_POLYGON_SIZE",
    "REVERSAL_TOLERANCE",
    "STRAIGHT_TOLERANCE",
    "ClothoidCorner",
    "CornerFillet",
    "EulerFilletError",
    "EulerMethod",
    "RoundedPath",
    "CornerRecord",
    "CornerStatus",
    "CircularArc",
    "CurvedEdge",
    "CurveStretch",
    "InputError",
    "NoSolutionError",
    "METHOD_VALUES",
    "SIZE_KINDS",
    "SIZE_MODE_VALUES",
    "SizeKind",
    "size_kind_of",
    "fillet_path",
    "G2Blend",
    "Segment",
    "SegmentKind",
    "bernstein_basis",
    "bezier_derivative",
    "bezier_derivatives",
    "bezier_points",
    "blend_3d",
    "bspline_basis",
    "bspline_derivative",
    "bspline_derivatives",
    "bspline_points",
    "clamp_uniform",
    "clothoid_corner",
    "corner_fillet",
    "critical_angle",
    "curvature",
    "curvature_is_monotone",
    "euler_polygon",
    "fillet_polyline",
    "fresnel",
    "half_is_monotone",
    "half_polygon",
    "hermite_2d",
    "hermite_g2",
    "insert_knot",
    "integrate",
    "max_curvature_unit",
    "method_of",
    "middle_plane",
    "solve_hermite",
    "uniform_knots",
]
