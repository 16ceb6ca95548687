"""The parametric ``EulerFillet`` feature (Part::FeaturePython proxy)."""

import FreeCAD

from freecad_euler.app.feature_proxy import QT_TRANSLATE_NOOP, PlainDataProxy, linked
from freecad_euler.app.fillet_options import (DEFAULT_MAX_POLYGON_SIZE, FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE,
                                              METHOD_VALUES, SIZE_MODES, check_options, per_corner, round_checked,
                                              size_corners)
from freecad_euler.app.part_curves import edges_to_wire, segment_curve, segments_to_wire
from freecad_euler.app.polyline_source import named_errors, object_label, read_polyline, split_base
from freecad_euler.core.fillets.path import CurvedPiece
from freecad_euler.core.errors import EulerFilletError

SIZE_DOCS = {
    "Setback": QT_TRANSLATE_NOOP("App::Property", "Distance from the corner to where the fillet leaves each edge"),
    "Deviation": QT_TRANSLATE_NOOP("App::Property", "Distance from the corner to the fillet's midpoint on the bisector (next to a curve: "
                 "to its curvature extremum)"),
    "EdgeFraction": QT_TRANSLATE_NOOP("App::Property", "Fraction of each adjacent edge taken by the fillet (0 < f <= 0.5 shared)"),
    "MinRadius": QT_TRANSLATE_NOOP("App::Property", "Smallest radius of curvature of each fillet"),
}

INPUTS = (
    ("App::PropertyLinkSubGlobal", "Base", QT_TRANSLATE_NOOP("App::Property", "Polyline to round: sketch, Draft Wire or Part feature, "
                                     "optionally with the vertices/edges to round"), None),
    ("App::PropertyEnumeration", "Method", QT_TRANSLATE_NOOP("App::Property", "Bezier: two Euler Bezier halves per corner; "
                                           "BSpline: one cubic Euler B-spline per corner"), METHOD_VALUES),
    ("App::PropertyEnumeration", "SizeMode", QT_TRANSLATE_NOOP("App::Property", "How Size is measured"), list(SIZE_MODES)),
    ("App::PropertyFloat", "Size", SIZE_DOCS["Setback"], 1.0),
    ("App::PropertyIntegerList", "Corners", QT_TRANSLATE_NOOP("App::Property", "Vertex indices to round (empty = all)"), None),
    ("App::PropertyFloatList", "CornerSizes", QT_TRANSLATE_NOOP("App::Property", "Size per entry of Corners (Corners empty: per corner "
                                              "picked on Base), measured as SizeMode says (0 = the common Size; empty = all common)"), None),
    ("App::PropertyFloatList", "CornerSizesOut", QT_TRANSLATE_NOOP("App::Property", "Setback on the outgoing edge per entry of CornerSizes "
                                                 "(0 = the same as in: symmetric; Setback mode only)"), None),
    ("App::PropertyIntegerConstraint", "PolygonSize", QT_TRANSLATE_NOOP("App::Property", "Euler polygon size n: 0 = the smallest with "
                                                      "monotone curvature, else a fixed n"),
     (0, 0, MAX_POLYGON_SIZE, 1)),
    ("App::PropertyIntegerConstraint", "MaxPolygonSize", QT_TRANSLATE_NOOP("App::Property", "Largest Euler polygon size n tried by the "
                                                         "automatic choice"),
     (DEFAULT_MAX_POLYGON_SIZE, FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE, 1)),
)

OUTPUTS = (
    ("App::PropertyIntegerList", "RoundedCorners", QT_TRANSLATE_NOOP("App::Property", "Vertex index of each rounded corner")),
    ("App::PropertyIntegerList", "Degrees", QT_TRANSLATE_NOOP("App::Property", "Degree of the fillet curves per rounded corner")),
    ("App::PropertyIntegerList", "PolygonSizes", QT_TRANSLATE_NOOP("App::Property", "Euler polygon size n per rounded corner")),
    ("App::PropertyIntegerList", "PolygonSizesOut", QT_TRANSLATE_NOOP("App::Property", "Euler polygon size n of the second half per rounded "
                                                    "corner (differs from PolygonSizes only where asymmetric)")),
    ("App::PropertyFloatList", "MaxCurvature", QT_TRANSLATE_NOOP("App::Property", "Largest curvature of each fillet")),
    ("App::PropertyFloatList", "MinRadii", QT_TRANSLATE_NOOP("App::Property", "Smallest radius of curvature of each fillet "
                                           "(1 / MaxCurvature), in mm")),
    ("App::PropertyIntegerList", "SkippedCorners", QT_TRANSLATE_NOOP("App::Property", "Nearly straight vertices and tangent joints left unrounded")),
)


def chain_wire(result, curves=None):
    """The pieces of a rounded chain -> one ``Part.Wire``: fillets and lines from their
    records, the kept stretches of curved edges cut from the base's own curves."""
    if not curves:
        return segments_to_wire(result.segments)
    return edges_to_wire([curves[piece.edge].piece(piece.start, piece.end) if isinstance(piece, CurvedPiece)
                          else segment_curve(piece).toShape() for piece in result.pieces])


def rounded_wire(points, closed, placement, curves, options, base_corners=()):
    """Round a chain's points (and curved edges ``curves``; options checked by
    ``check_options``, ``round_checked``) -> (``Part.Wire`` placed at ``placement``, core result)."""
    result = round_checked(points, closed, curves, options, base_corners)
    wire = chain_wire(result, curves)
    wire.Placement = placement
    return wire, result


def report_tangent(label, picked, result):
    """Tell which of the picked corners were left as they are because their edges are tangent."""
    for vertex in sorted(set(picked) & set(result.tangent)):
        FreeCAD.Console.PrintWarning(f"{label}: corner {vertex}: the edges meet tangentially; "
                                     "there is no corner to round, it is left as it is\n")


def fillet_input(base, **options):
    """(``Polyline`` of the base, its options checked once by ``check_options``): ``options``
    as ``check_options`` takes them, the per-corner sizes one per entry of ``corners`` or,
    with no corners listed, one per corner picked by the base's sub-elements."""
    polyline = read_polyline(base)
    return polyline, check_options(**options, base_corners=polyline.corners)


def round_base(base, polyline, options):
    """The rounded wire of a base read as ``polyline`` with checked ``options`` (``fillet_input``)
    -> (placed ``Part.Wire``, core result); ``corners`` joined with the base's picks."""
    label = object_label(split_base(base)[0])
    with named_errors(label):
        built = rounded_wire(polyline.points, polyline.closed, polyline.placement, polyline.curves, options,
                             polyline.corners)
    report_tangent(label, sorted(set(options["corners"]) | set(polyline.corners)), built[1])
    return built


def build_fillet(base, **options):
    """Compute the rounded wire of a base -> (placed ``Part.Wire``, core result); ``options``
    as ``fillet_input`` takes them."""
    return round_base(base, *fillet_input(base, **options))


PROPERTIES = {"method": "Method", "size_mode": "SizeMode", "size": "Size", "corners": "Corners",
              "polygon_size": "PolygonSize", "max_polygon_size": "MaxPolygonSize"}  # build_fillet keyword -> property


def corner_size_properties(pairs):
    """(CornerSizes, CornerSizesOut) of per-corner (in, out) pairs: empty lists where all are 0."""
    inner = [p[0] for p in pairs] if any(p[0] for p in pairs) else []
    outer = [p[1] for p in pairs] if any(p[1] for p in pairs) else []
    return inner, outer


def stored_corner_sizes(obj, base_corners=()):
    """The per-corner (in, out) pairs stored on a feature (CornerSizes / CornerSizesOut, either
    empty = all 0; a document saved without them has none), one per entry of Corners or, with
    Corners empty, per corner picked on Base (``base_corners``)."""
    inner = list(getattr(obj, "CornerSizes", []) or [])
    outer = list(getattr(obj, "CornerSizesOut", []) or [])
    if not inner and not outer:
        return None
    count = len(size_corners(obj.Corners, base_corners))
    entries = "entries of Corners" if obj.Corners or not base_corners else "corners picked on Base"
    for name, values in (("CornerSizes", inner), ("CornerSizesOut", outer)):
        if values and len(values) != count:
            raise EulerFilletError(f"{name}: {len(values)} values for {count} {entries}")
    return list(zip(inner or [0.0] * count, outer or [0.0] * count))


def feature_options(obj, base_corners=()):
    """The fillet options stored on a feature, as ``check_options`` keywords (``base_corners``:
    the corners picked on its Base)."""
    options = {key: getattr(obj, prop) for key, prop in PROPERTIES.items()}
    options["corner_sizes"] = stored_corner_sizes(obj, base_corners)
    return options


class EulerFillet(PlainDataProxy):
    """Proxy of a G2-rounded copy of a polyline."""

    Type = "EulerFillet"
    GROUP = "Fillet"
    INPUTS = INPUTS
    OUTPUTS = OUTPUTS
    RENAMED = (("Degree", "PolygonSize"), ("MaxDegree", "MaxPolygonSize"))

    def build(self, obj):
        base = linked(obj, "Base")
        polyline = read_polyline(base)
        options = check_options(**feature_options(obj, polyline.corners), base_corners=polyline.corners)
        return round_base(base, polyline, options)

    def store(self, obj, built):
        wire, result = built
        obj.Placement = wire.Placement   # a recomputing Part feature imposes its Placement
        obj.Shape = wire
        obj.RoundedCorners = sorted(result.degrees)
        obj.Degrees = per_corner(result.degrees)
        obj.PolygonSizes = per_corner(result.polygon_sizes)
        obj.PolygonSizesOut = per_corner(result.polygon_sizes_out)
        obj.MaxCurvature = per_corner(result.max_curvature)
        obj.MinRadii = [1.0 / k for k in obj.MaxCurvature]
        obj.SkippedCorners = sorted(result.skipped)

    def onChanged(self, obj, prop):
        if prop == "SizeMode" and "Size" in obj.PropertiesList:
            obj.setDocumentationOfProperty("Size", SIZE_DOCS[obj.SizeMode])

    def onDocumentRestored(self, obj):
        super().onDocumentRestored(obj)
        self.onChanged(obj, "SizeMode")
