"""The parametric ``EulerFillet`` feature (Part::FeaturePython proxy)."""

import FreeCAD

from freecad_euler.app.fillet_options import METHODS, SIZE_MODES, fillet_points, per_corner
from freecad_euler.app.part_curves import segments_to_wire
from freecad_euler.app.polyline_source import read_polyline

READ_ONLY_OUTPUT = 1 | 8   # Prop_ReadOnly | Prop_Output: shown read-only, never touches

SIZE_DOCS = {
    "Setback": "Distance from the corner to where the fillet leaves each edge",
    "Deviation": "Distance from the corner to the fillet's midpoint on the bisector",
    "EdgeFraction": "Fraction of each adjacent edge taken by the fillet (0 < f <= 0.5 shared)",
    "MinRadius": "Smallest radius of curvature of each fillet",
}

INPUTS = (
    ("App::PropertyLinkSub", "Base", "Polyline to round: sketch, Draft Wire or Part feature, "
                                     "optionally with the vertices/edges to round"),
    ("App::PropertyEnumeration", "Method", "Bezier: two Euler Bezier halves per corner; "
                                           "BSpline: one cubic Euler B-spline per corner"),
    ("App::PropertyEnumeration", "SizeMode", "How Size is measured"),
    ("App::PropertyFloat", "Size", SIZE_DOCS["Setback"]),
    ("App::PropertyIntegerList", "Corners", "Vertex indices to round (empty = all)"),
    ("App::PropertyInteger", "Degree", "0 = smallest degree with monotone curvature, "
                                       "else a fixed Euler polygon size n"),
    ("App::PropertyInteger", "MaxDegree", "Largest degree tried by the automatic choice"),
)

OUTPUTS = (
    ("App::PropertyIntegerList", "RoundedCorners", "Vertex index of each rounded corner"),
    ("App::PropertyIntegerList", "Degrees", "Degree of the fillet curves per rounded corner"),
    ("App::PropertyIntegerList", "PolygonSizes", "Euler polygon size n per rounded corner"),
    ("App::PropertyFloatList", "MaxCurvature", "Largest curvature of each fillet"),
    ("App::PropertyIntegerList", "SkippedCorners", "Nearly straight vertices left unrounded"),
)


def _add_properties(obj):
    """Add any missing property (also on documents saved by older versions)."""
    for type_name, name, doc in INPUTS:
        if name not in obj.PropertiesList:
            obj.addProperty(type_name, name, "Fillet", doc)
            if name == "Method":
                obj.Method = list(METHODS)
            elif name == "SizeMode":
                obj.SizeMode = list(SIZE_MODES)
            elif name == "Size":
                obj.Size = 1.0
            elif name == "MaxDegree":
                obj.MaxDegree = 20
    for type_name, name, doc in OUTPUTS:
        if name not in obj.PropertiesList:
            obj.addProperty(type_name, name, "Result", doc, READ_ONLY_OUTPUT)


def build_fillet(base, *, method, size_mode, size, corners=(), degree=0, max_degree=20):
    """Compute the rounded wire of a base -> (placed ``Part.Wire``, core result)."""
    polyline = read_polyline(base)
    picked = sorted(set(corners) | set(polyline.corners))
    result = fillet_points(polyline.points, polyline.closed, method=method,
                           size_mode=size_mode, size=size, corners=picked,
                           degree=degree, max_degree=max_degree)
    wire = segments_to_wire(result.segments)
    wire.Placement = polyline.placement
    return wire, result


def feature_options(obj):
    """The fillet options stored on a feature, as ``build_fillet`` keywords."""
    return dict(method=obj.Method, size_mode=obj.SizeMode, size=obj.Size,
                corners=list(obj.Corners), degree=obj.Degree, max_degree=obj.MaxDegree)


class EulerFillet:
    """Proxy of a G2-rounded copy of a polyline; keeps only plain data."""

    Type = "EulerFillet"

    def __init__(self, obj):
        _add_properties(obj)
        obj.Proxy = self

    def execute(self, obj):
        if obj.Base is None:
            message = f"{obj.Label}: no Base polyline is set"
            FreeCAD.Console.PrintError(message + "\n")
            raise ValueError(message)
        try:
            wire, result = build_fillet(obj.Base, **feature_options(obj))
        except ValueError as exc:
            FreeCAD.Console.PrintError(f"{obj.Label}: {exc}\n")
            raise
        obj.Placement = wire.Placement   # a recomputing Part feature imposes its Placement
        obj.Shape = wire
        polygon_sizes = getattr(result, "n", None) or result.degrees
        obj.RoundedCorners = sorted(result.degrees)
        obj.Degrees = [int(d) for d in per_corner(result.degrees)]
        obj.PolygonSizes = [int(n) for n in per_corner(polygon_sizes)]
        obj.MaxCurvature = [float(k) for k in per_corner(result.max_curvature)]
        obj.SkippedCorners = sorted(int(v) for v in result.skipped)

    def onChanged(self, obj, prop):
        if prop == "SizeMode" and "Size" in obj.PropertiesList:
            obj.setDocumentationOfProperty("Size", SIZE_DOCS[obj.SizeMode])

    def onDocumentRestored(self, obj):
        _add_properties(obj)

    def dumps(self):
        return {"Type": self.Type}

    def loads(self, state):
        self.Type = (state or {}).get("Type", "EulerFillet")

    def __getstate__(self):
        return self.dumps()

    def __setstate__(self, state):
        self.loads(state)
