"""The parametric ``EulerPad`` feature: a profile padded with G2 Euler rounds on its top and
bottom outlines (``core.surfaces.pad``), built face by face and sewn (``solid_faces``).

In a PartDesign Body it is a ``PartDesign::FeatureAdditivePython``: the Body puts it after its
tip (``BaseFeature``) and makes it the tip; its ``AddSubShape`` is the rounded pad and its
``Shape`` the base solid fused with it (no base: the pad itself), so later pads and pockets work
on it as on a PartDesign Pad.  Elsewhere it is a ``Part::FeaturePython`` whose shape is the pad.

Every recompute checks the rounded solid (``isValid`` and OpenCASCADE's BRepCheck; with
``ThoroughCheck`` also its argument analyser, ``check(True)``, which costs seconds on large
profiles) before it is stored; a failure is the feature's error, never a shape written silently.
"""

from contextlib import contextmanager
from dataclasses import dataclass

import FreeCAD

from freecad_euler.app.containers import is_body, place
from freecad_euler.app.feature_proxy import NEW_OBJECT_HOOKS, QT_TRANSLATE_NOOP, PlainDataProxy, linked
from freecad_euler.core.curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from freecad_euler.core.methods import METHOD_VALUES, method_of
from freecad_euler.app.pad_profile import read_profile
from freecad_euler.app.solid_faces import pad_solid
from freecad_euler.core.errors import EulerFilletError, InputError
from freecad_euler.core.surfaces.pad import check_length, rounded_pad
from freecad_euler.core.surfaces.section import check_round_size

PART_TYPE = "Part::FeaturePython"
BODY_TYPE = "PartDesign::FeatureAdditivePython"

INPUTS = (
    ("App::PropertyLinkGlobal", "Profile", QT_TRANSLATE_NOOP("App::Property", "Closed planar outline to pad: a sketch "
                                            "(every wire, holes included), a wire or face feature, or an EulerFillet"), None),
    ("App::PropertyEnumeration", "Method", QT_TRANSLATE_NOOP("App::Property", "Section of the rounds: Bezier, two Euler "
                                            "Bezier halves; BSpline, one cubic Euler B-spline"), METHOD_VALUES),
    ("App::PropertyLength", "Length", QT_TRANSLATE_NOOP("App::Property", "Height of the pad along the profile's normal"), 10.0),
    ("App::PropertyLength", "Top", QT_TRANSLATE_NOOP("App::Property", "Setback of the top round across the top face "
                                                      "(0: a sharp edge)"), 0.0),
    ("App::PropertyLength", "TopDown", QT_TRANSLATE_NOOP("App::Property", "Setback of the top round down the wall "
                                                          "(0: the same as Top)"), 0.0),
    ("App::PropertyLength", "Bottom", QT_TRANSLATE_NOOP("App::Property", "Setback of the bottom round across the bottom "
                                                         "face (0: a sharp edge)"), 0.0),
    ("App::PropertyLength", "BottomDown", QT_TRANSLATE_NOOP("App::Property", "Setback of the bottom round up the wall "
                                                             "(0: the same as Bottom)"), 0.0),
    ("App::PropertyBool", "ThoroughCheck", QT_TRANSLATE_NOOP("App::Property", "Also run OpenCASCADE's argument "
                                                "analyser (self-intersections, check(True)) at every recompute: "
                                                "seconds on large profiles"), False),
)

OUTPUTS = (
    ("App::PropertyFloat", "ExactVolume", QT_TRANSLATE_NOOP("App::Property", "Volume of the rounded pad from the exact "
                                           "integral of its section along the outline, in mm^3")),
    ("App::PropertyFloat", "FitError", QT_TRANSLATE_NOOP("App::Property", "Largest distance of the rounds along curved "
                                        "edges from the exact sweep of the section, in mm (0: all exact)")),
    ("App::PropertyIntegerList", "PolygonSizes", QT_TRANSLATE_NOOP("App::Property", "Euler polygon sizes of the top and the "
                                                  "bottom section's halves (0: no round)")),
)


@dataclass
class PadBuild:
    """A computed rounded pad: the checked solid (placed in the profile's plane) and the core's
    surfaces (exact volume, fit error, sections)."""

    solid: object
    surfaces: object


def _value(quantity):
    return float(getattr(quantity, "Value", quantity))


def round_pair(across, down):
    """The core's round size from the properties: 0, or (across, down) with down 0 = across."""
    return 0.0 if across == 0.0 else (across, down or across)


def check_pad_options(*, length, top, bottom, method):
    """The options checked, as the core and the properties take them: a dict with the core's
    ``length``, ``top``, ``bottom`` (0 or (across, down)) and the enumeration ``method``."""
    method = method_of(method).value
    length = check_length(length)
    sizes = {name: check_round_size(value, name) for name, value in (("top", top), ("bottom", bottom))}
    return dict(length=length, method=method, **{name: size or 0.0 for name, size in sizes.items()})


def build_pad(profile, *, length, top, bottom, method, max_polygon_size=DEFAULT_MAX_POLYGON_SIZE, thorough=False):
    """The ``PadBuild`` of a profile object for checked options; ``EulerFilletError`` (with the
    profile's label) when it cannot be padded."""
    loops = read_profile(profile)
    try:
        surfaces = rounded_pad(loops.loops, length, top=top, bottom=bottom, method=method,
                               max_polygon_size=max_polygon_size)
        solid = pad_solid(surfaces, thorough)
    except EulerFilletError as exc:
        raise exc.within(loops.label) from None
    solid.Placement = loops.frame
    return PadBuild(solid, surfaces)


def feature_options(obj):
    """The options stored on a feature, as ``build_pad`` takes them."""
    return dict(length=_value(obj.Length), method=obj.Method,
                top=round_pair(_value(obj.Top), _value(obj.TopDown)),
                bottom=round_pair(_value(obj.Bottom), _value(obj.BottomDown)))


def option_properties(options):
    """{property: value} of checked options (``check_pad_options``)."""
    props = {"Length": options["length"], "Method": options["method"]}
    for side, key in (("Top", "top"), ("Bottom", "bottom")):
        size = options[key]
        across, down = size if size else (0.0, 0.0)
        props[side] = across
        props[side + "Down"] = 0.0 if down == across else down
    return props


class EulerPad(PlainDataProxy):
    """Proxy of a rounded pad (a Part feature, or an additive PartDesign feature in a Body)."""

    Type = "EulerPad"
    GROUP = "Rounded pad"
    INPUTS = INPUTS
    OUTPUTS = OUTPUTS

    def build(self, obj):
        profile = linked(obj, "Profile")
        return build_pad(profile, **check_pad_options(**feature_options(obj)),
                         thorough=bool(getattr(obj, "ThoroughCheck", False)))

    def store(self, obj, built):
        solid = built.solid
        if obj.isDerivedFrom("PartDesign::Feature"):
            obj.AddSubShape = solid
            solid = _fused(obj, solid)
        obj.Placement = solid.Placement      # a recomputing Part feature imposes its Placement
        obj.Shape = solid
        surfaces = built.surfaces
        obj.ExactVolume = surfaces.volume
        obj.FitError = surfaces.fit_error
        obj.PolygonSizes = [side.section.polygon_size if side.section is not None else 0
                            for side in (surfaces.top, surfaces.bottom)]


def _fused(obj, tool):
    """The Body's base solid (``BaseFeature``) fused with the pad, or the pad if there is none."""
    base = getattr(obj, "BaseFeature", None)
    if base is None or base.Shape.isNull() or not base.Shape.Solids:
        return tool
    fused = base.Shape.fuse(tool)
    if getattr(obj, "Refine", False):
        fused = fused.removeSplitter()
    solids = fused.Solids
    if len(solids) != 1:
        raise InputError(f"{obj.Label}: the rounded pad does not touch the Body's solid ({len(solids)} solids)",
                         argument="profile")
    return solids[0]


def body_of(obj):
    """The PartDesign Body ``obj`` is in, or None."""
    parent = obj.getParentGeoFeatureGroup() if hasattr(obj, "getParentGeoFeatureGroup") else None
    return parent if is_body(parent) else None


@contextmanager
def adding_pad(doc, name, container, proxy_class=None, body_type=BODY_TYPE):
    """``add(built, **properties)`` for the block: the new pad (``body_type`` in a Body, which
    takes it as its tip, else ``PART_TYPE`` placed in ``container``; its proxy a ``proxy_class``,
    by default ``EulerPad``), recomputed once with the ``built`` result; an invalid one raises.
    On any failure the new pad is taken out of its Body and removed: the document is as it was."""
    if not isinstance(name, str) or not name:
        raise InputError(f"name must be a non-empty string, got {name!r}", argument="name")
    before = {obj.Name for obj in doc.Objects}
    body = container if is_body(container) else None
    added = []

    def add(built, **properties):
        obj = doc.addObject(body_type if body is not None else PART_TYPE, name)
        added.append(obj)
        proxy = (proxy_class or EulerPad)(obj)
        for prop, value in properties.items():
            setattr(obj, prop, value)
        proxy.prebuilt = built
        if body is not None:
            body.addObject(obj)
        doc.recompute([obj] + ([body] if body is not None else []))
        if "Invalid" in obj.State:
            raise EulerFilletError(f"{obj.Label}: {obj.getStatusString()}")
        return obj

    tip = body.Tip if body is not None else None
    try:
        yield add
    except Exception:
        if body is not None:
            for obj in added:
                if obj in body.Group:
                    body.removeObject(obj)
            body.Tip = tip
        for obj in reversed([o for o in doc.Objects if o.Name not in before]):
            doc.removeObject(obj.Name)
        if body is not None:
            doc.recompute([body])
        raise
    for obj in added:
        if body is None:
            place(obj, container, bind=False)
        for hook in NEW_OBJECT_HOOKS:
            hook(obj)


def make_pad(profile, *, length, top=0.0, bottom=0.0, method="Bezier", container=None, name="EulerPad"):
    """``freecad_euler.make_rounded_pad`` (see its docstring)."""
    options = check_pad_options(length=length, top=top, bottom=bottom, method=method)
    if container is None and isinstance(profile, FreeCAD.DocumentObject):
        container = body_of(profile)
    built = build_pad(profile, **options)
    with adding_pad(profile.Document, name, container) as add:
        return add(built, Profile=profile, **option_properties(options))


__all__ = ["EulerPad", "make_pad", "build_pad", "check_pad_options"]
