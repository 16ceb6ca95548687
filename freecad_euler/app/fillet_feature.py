"""The parametric ``EulerFillet`` feature (Part::FeaturePython proxy): a G2-rounded copy of a profile."""

import FreeCAD

from freecad_euler.app.feature_proxy import QT_TRANSLATE_NOOP, PlainDataProxy, linked
from freecad_euler.app.fillet_options import FilletOptions, fillet_options, stored_corner_sizes
from freecad_euler.app.profile import Profile, read_profile
from freecad_euler.app.profile_fillet import round_profile
from freecad_euler.core.curves.polygon import DEFAULT_MAX_POLYGON_SIZE, FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE
from freecad_euler.core.methods import METHOD_VALUES
from freecad_euler.core.sizes import SIZE_MODE_VALUES, size_kind_of

INPUTS = (
    ("App::PropertyLinkSubGlobal", "Base", QT_TRANSLATE_NOOP("App::Property", "Profile to round: sketch, Draft Wire, face or Part feature "
                                     "(every wire of it), optionally with the vertices/edges to round"), None),
    ("App::PropertyEnumeration", "Method", QT_TRANSLATE_NOOP("App::Property", "Bezier: two Euler Bezier halves per corner; "
                                           "BSpline: one cubic Euler B-spline per corner"), METHOD_VALUES),
    ("App::PropertyEnumeration", "SizeMode", QT_TRANSLATE_NOOP("App::Property", "How Size is measured"), SIZE_MODE_VALUES),
    ("App::PropertyFloat", "Size", size_kind_of("setback").description, 1.0),
    ("App::PropertyIntegerList", "Corners", QT_TRANSLATE_NOOP("App::Property", "Corner numbers to round, across the wires "
                                            "(empty = all)"), None),
    ("App::PropertyFloatList", "CornerSizes", QT_TRANSLATE_NOOP("App::Property", "Size per entry of Corners (Corners empty: per corner "
                                              "picked on Base), measured as SizeMode says (0 = the common Size; empty = all common)"), None),
    ("App::PropertyFloatList", "CornerSizesOut", QT_TRANSLATE_NOOP("App::Property", "Setback on the outgoing edge per entry of CornerSizes "
                                                 "(0 = the common Size; empty = the same as CornerSizes; Setback mode only)"), None),
    ("App::PropertyIntegerConstraint", "PolygonSize", QT_TRANSLATE_NOOP("App::Property", "Euler polygon size n: 0 = the smallest with "
                                                      "monotone curvature, else a fixed n"),
     (0, 0, MAX_POLYGON_SIZE, 1)),
    ("App::PropertyIntegerConstraint", "MaxPolygonSize", QT_TRANSLATE_NOOP("App::Property", "Largest Euler polygon size n tried by the "
                                                         "automatic choice"),
     (DEFAULT_MAX_POLYGON_SIZE, FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE, 1)),
)

OUTPUTS = (
    ("App::PropertyIntegerList", "RoundedCorners", QT_TRANSLATE_NOOP("App::Property", "Number of each rounded corner")),
    ("App::PropertyIntegerList", "Degrees", QT_TRANSLATE_NOOP("App::Property", "Degree of the fillet curves per rounded corner")),
    ("App::PropertyIntegerList", "PolygonSizes", QT_TRANSLATE_NOOP("App::Property", "Euler polygon size n per rounded corner")),
    ("App::PropertyIntegerList", "PolygonSizesOut", QT_TRANSLATE_NOOP("App::Property", "Euler polygon size n of the second half per rounded "
                                                    "corner (differs from PolygonSizes only where asymmetric)")),
    ("App::PropertyFloatList", "MaxCurvature", QT_TRANSLATE_NOOP("App::Property", "Largest curvature of each fillet")),
    ("App::PropertyFloatList", "MinRadii", QT_TRANSLATE_NOOP("App::Property", "Smallest radius of curvature of each fillet "
                                           "(1 / MaxCurvature), in mm")),
    ("App::PropertyIntegerList", "SkippedCorners", QT_TRANSLATE_NOOP("App::Property", "Nearly straight vertices and tangent joints left unrounded")),
    ("App::PropertyIntegerList", "RefusedCorners", QT_TRANSLATE_NOOP("App::Property", "Corners no fillet of this size fits, left sharp "
                                                   "(RefusedReasons says why)")),
    ("App::PropertyStringList", "RefusedReasons", QT_TRANSLATE_NOOP("App::Property", "Why each corner of RefusedCorners "
                                                  "was left sharp, and what would fit")),
)

#: The version of the feature's properties: 2 reads CornerSizesOut 0 as the common size (1: as the in size).
VERSION = 2


def report(label, result):
    """Tell, in the report view, which corners asked for were left as they are, and why."""
    for corner in sorted(set(result.tangent) & set(result.asked)):
        FreeCAD.Console.PrintWarning(f"{label}: corner {result.profile.corner_name(corner)}: the edges meet "
                                     "tangentially; there is no corner to round, it is left as it is\n")
    for corner, reason in result.refused.items():
        FreeCAD.Console.PrintWarning(f"{reason} -- left sharp\n")


def fillet_input(base, **keywords):
    """(``Profile`` of the base, its ``FilletOptions``): the base read once, the options of
    the API's keywords (``fillet_options``)."""
    return read_profile(base), fillet_options(**keywords)


def build_fillet(profile: Profile, options: FilletOptions):
    """The rounded profile -> (placed shape, ``ProfileFillet``); its refusals reported."""
    result = round_profile(profile, options)
    report(profile.label, result)
    return result.shape(), result


def options_of(obj, profile: Profile) -> FilletOptions:
    """The options stored on a feature (``profile``: its base read, for the corner count of
    per-corner sizes)."""
    count = len(obj.Corners or profile.picked)
    sizes = stored_corner_sizes(list(obj.CornerSizes or []), list(obj.CornerSizesOut or []), count)
    return fillet_options(method=obj.Method, size_mode=obj.SizeMode, size=obj.Size, corners=list(obj.Corners),
                          corner_sizes=sizes, polygon_size=obj.PolygonSize, max_polygon_size=obj.MaxPolygonSize)


def corner_sizes_of(obj, profile: Profile) -> dict:
    """{corner: (size, out size)} of a feature's stored per-corner sizes (0 = the common size;
    out 0 where the corner is symmetric), for the corners they follow."""
    options = options_of(obj, profile)
    follows = list(obj.Corners) or profile.picked
    sizes = {}
    for corner, entry in zip(follows, options.corner_sizes):
        inner, outer = entry if isinstance(entry, tuple) else (entry, entry)
        sizes[corner] = (inner, 0.0 if outer == inner else outer)
    return sizes


class EulerFillet(PlainDataProxy):
    """Proxy of a G2-rounded copy of a profile."""

    Type = "EulerFillet"
    GROUP = "Fillet"
    INPUTS = INPUTS
    OUTPUTS = OUTPUTS
    RENAMED = (("Degree", "PolygonSize"), ("MaxDegree", "MaxPolygonSize"))
    VERSION = VERSION

    def build(self, obj):
        profile = read_profile(linked(obj, "Base"))
        return build_fillet(profile, options_of(obj, profile))

    def store(self, obj, built):
        shape, result = built
        obj.Placement = shape.Placement   # a recomputing Part feature imposes its Placement
        obj.Shape = shape
        obj.RoundedCorners = result.rounded
        obj.Degrees = list(result.column("degree").values())
        obj.PolygonSizes = list(result.column("polygon_size").values())
        obj.PolygonSizesOut = list(result.column("polygon_size_out").values())
        obj.MaxCurvature = list(result.column("max_curvature").values())
        obj.MinRadii = [1.0 / k for k in obj.MaxCurvature]
        obj.SkippedCorners = result.skipped
        obj.RefusedCorners = sorted(result.refused)
        obj.RefusedReasons = [str(result.refused[c]) for c in obj.RefusedCorners]

    def onChanged(self, obj, prop):
        if prop == "SizeMode" and "Size" in obj.PropertiesList:
            obj.setDocumentationOfProperty("Size", size_kind_of(obj.SizeMode).description)

    def migrate(self, obj, version):
        """Documents of version 1 stored CornerSizesOut 0 for 'the same as the in size'."""
        if version < 2 and obj.CornerSizesOut:
            inner = list(obj.CornerSizes) or [0.0] * len(obj.CornerSizesOut)
            obj.CornerSizesOut = [b if b else a for a, b in zip(inner, obj.CornerSizesOut)]

    def onDocumentRestored(self, obj):
        super().onDocumentRestored(obj)
        self.onChanged(obj, "SizeMode")
