"""The parametric ``EulerFillet`` feature (Part::FeaturePython proxy)."""

from freecad_euler.app.feature_proxy import PlainDataProxy, linked, reported_errors
from freecad_euler.app.fillet_options import METHODS, SIZE_MODES, fillet_points, per_corner
from freecad_euler.app.part_curves import segments_to_wire
from freecad_euler.app.polyline_source import read_polyline

SIZE_DOCS = {
    "Setback": "Distance from the corner to where the fillet leaves each edge",
    "Deviation": "Distance from the corner to the fillet's midpoint on the bisector",
    "EdgeFraction": "Fraction of each adjacent edge taken by the fillet (0 < f <= 0.5 shared)",
    "MinRadius": "Smallest radius of curvature of each fillet",
}

INPUTS = (
    ("App::PropertyLinkSub", "Base", "Polyline to round: sketch, Draft Wire or Part feature, "
                                     "optionally with the vertices/edges to round", None),
    ("App::PropertyEnumeration", "Method", "Bezier: two Euler Bezier halves per corner; "
                                           "BSpline: one cubic Euler B-spline per corner", list(METHODS)),
    ("App::PropertyEnumeration", "SizeMode", "How Size is measured", list(SIZE_MODES)),
    ("App::PropertyFloat", "Size", SIZE_DOCS["Setback"], 1.0),
    ("App::PropertyIntegerList", "Corners", "Vertex indices to round (empty = all)", None),
    ("App::PropertyInteger", "Degree", "0 = smallest degree with monotone curvature, "
                                       "else a fixed Euler polygon size n", None),
    ("App::PropertyInteger", "MaxDegree", "Largest degree tried by the automatic choice", 20),
)

OUTPUTS = (
    ("App::PropertyIntegerList", "RoundedCorners", "Vertex index of each rounded corner"),
    ("App::PropertyIntegerList", "Degrees", "Degree of the fillet curves per rounded corner"),
    ("App::PropertyIntegerList", "PolygonSizes", "Euler polygon size n per rounded corner"),
    ("App::PropertyFloatList", "MaxCurvature", "Largest curvature of each fillet"),
    ("App::PropertyFloatList", "MinRadii", "Smallest radius of curvature of each fillet "
                                           "(1 / MaxCurvature), in mm"),
    ("App::PropertyIntegerList", "SkippedCorners", "Nearly straight vertices left unrounded"),
)


def rounded_wire(points, closed, placement, **options):
    """Round a polyline's points (``fillet_points`` options) -> (``Part.Wire`` placed at
    ``placement``, core result)."""
    result = fillet_points(points, closed, **options)
    wire = segments_to_wire(result.segments)
    wire.Placement = placement
    return wire, result


def build_fillet(base, *, method, size_mode, size, corners=(), degree=0, max_degree=20):
    """Compute the rounded wire of a base -> (placed ``Part.Wire``, core result)."""
    polyline = read_polyline(base)
    picked = sorted(set(corners) | set(polyline.corners))
    return rounded_wire(polyline.points, polyline.closed, polyline.placement, method=method,
                        size_mode=size_mode, size=size, corners=picked,
                        degree=degree, max_degree=max_degree)


def feature_options(obj):
    """The fillet options stored on a feature, as ``build_fillet`` keywords."""
    return dict(method=obj.Method, size_mode=obj.SizeMode, size=obj.Size,
                corners=list(obj.Corners), degree=obj.Degree, max_degree=obj.MaxDegree)


class EulerFillet(PlainDataProxy):
    """Proxy of a G2-rounded copy of a polyline."""

    Type = "EulerFillet"
    GROUP = "Fillet"
    INPUTS = INPUTS
    OUTPUTS = OUTPUTS

    def execute(self, obj):
        with reported_errors(obj):
            wire, result = build_fillet(linked(obj, "Base"), **feature_options(obj))
        obj.Placement = wire.Placement   # a recomputing Part feature imposes its Placement
        obj.Shape = wire
        obj.RoundedCorners = sorted(result.degrees)
        obj.Degrees = per_corner(result.degrees)
        obj.PolygonSizes = per_corner(result.n)
        obj.MaxCurvature = per_corner(result.max_curvature)
        obj.MinRadii = [1.0 / k for k in obj.MaxCurvature]
        obj.SkippedCorners = sorted(result.skipped)

    def onChanged(self, obj, prop):
        if prop == "SizeMode" and "Size" in obj.PropertiesList:
            obj.setDocumentationOfProperty("Size", SIZE_DOCS[obj.SizeMode])

    def onDocumentRestored(self, obj):
        super().onDocumentRestored(obj)
        self.onChanged(obj, "SizeMode")
