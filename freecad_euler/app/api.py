"""Scripting API: ``make_fillet``, ``make_comb``, ``fillet_sketch``, ``make_blend`` and
``curvature_profile``.

Each ``make_*`` checks all its arguments and computes its result once, before it adds
anything; the new feature's recompute stores that result.  If adding or recomputing fails
anyway, what it added is removed again: a failed call leaves the document as it was and
raises ``EulerFilletError`` (a ``ValueError``) for bad input.  ``container`` is the
App::Part or PartDesign Body the new feature goes into (see ``containers.place``).
"""

from freecad_euler.app.blend_feature import EulerBlend, build_blend, check_continuity
from freecad_euler.app.comb_feature import (DEFAULT_SAMPLES, CurvatureComb, check_comb_options, comb_drawing,
                                            source_edges)
from freecad_euler.app.curvature_profile import curvature_profile
from freecad_euler.app.feature_proxy import adding
from freecad_euler.app.fillet_feature import EulerFillet, build_fillet, fillet_input
from freecad_euler.core.checks import check_max_polygon_size
from freecad_euler.core.curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from freecad_euler.core.methods import method_of
from freecad_euler.app.polyline_source import split_base
from freecad_euler.app.sketch_fillet import fillet_sketch

__all__ = ["make_fillet", "make_comb", "fillet_sketch", "make_blend", "curvature_profile"]


def make_fillet(base, *, method="Bezier", size_mode="Setback", size, corners=None, corner_sizes=None,
                polygon_size=0, max_polygon_size=DEFAULT_MAX_POLYGON_SIZE, comb=True, container=None,
                name="EulerFillet"):
    """Add a parametric G2 fillet of a profile's corners; returns the ``Part::FeaturePython``.

    Parameters
    ----------
    base : object or (object, list of str)
        A sketch (every wire of it: outer profile and holes, open wires too; construction
        geometry ignored, circles kept as they are), a Draft Wire, a face or a Part feature,
        or ``(object, ["Vertex3", "Edge5", ...])`` to round only the corners at those
        vertices (an edge: both its ends).
    method : {"Bezier", "BSpline"}
        Euler Bézier (two halves per corner, of the degree each corner needs) or Euler
        B-spline (one cubic per corner).
    size_mode : {"Setback", "Deviation", "EdgeFraction", "MinRadius"}
        How ``size`` is measured (``core.sizes.SizeKind``).
    size : float
        The common size of the corners.
    corners : list of int or str, optional
        The corners to round: numbers (across the wires, as ``RoundedCorners`` reports them)
        or vertex names (``"Vertex7"``).  Default: every corner (or those picked on ``base``).
        A corner no fillet of its size fits is left sharp and reported (``RefusedCorners``,
        ``RefusedReasons``) while the others are rounded; a corner asked for alone that
        cannot be rounded refuses the call, and so does a call where none can be.
    corner_sizes : list, optional
        One entry per entry of ``corners`` (none listed: per corner picked on ``base``, in
        vertex order): a number or, in the Setback mode, an ``(in, out)`` pair of setbacks on
        the incoming and outgoing edge (an asymmetric corner; next to an arc or curve, arc
        lengths along it).  0 (in either slot) is the common ``size``.
    polygon_size : int
        The Euler polygon size n; 0 picks the smallest passing n per corner, up to
        ``max_polygon_size`` (4 to 60).
    comb : bool
        Also add a CurvatureComb of the fillet.
    container : App::Part or PartDesign::Body, optional
        Where the fillet goes (in a Body: beside it, with a SubShapeBinder in it).

    Returns
    -------
    Part::FeaturePython
        The EulerFillet; its shape is the rounded wire (a compound of wires for a profile of
        several).

    Raises
    ------
    InputError, NoSolutionError
        (``ValueError``s) naming the argument or the corner; the document is left as it was.

    Examples
    --------
    >>> import FreeCAD, Part, freecad_euler
    >>> doc = FreeCAD.newDocument("MakeFilletExample")
    >>> square = doc.addObject("Part::Feature", "Square")
    >>> square.Shape = Part.makePolygon([FreeCAD.Vector(*p) for p in
    ...                                  ((0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0), (0, 0, 0))])
    >>> fillet = freecad_euler.make_fillet(square, size=2.0, comb=False)
    >>> list(fillet.RoundedCorners), list(fillet.Degrees)
    ([0, 1, 2, 3], [5, 5, 5, 5])
    >>> FreeCAD.closeDocument(doc.Name)
    """
    link = split_base(base)
    profile, options = fillet_input(link, method=method, size_mode=size_mode, size=size, corners=corners,
                                    polygon_size=polygon_size, max_polygon_size=max_polygon_size,
                                    corner_sizes=corner_sizes)
    built = build_fillet(profile, options)
    with adding(link[0].Document, name) as add:
        fillet = add(name, EulerFillet, built, container, Base=link, **options.properties())
        if comb:
            comb_built, comb_properties = _comb((fillet, []))
            add("CurvatureComb", CurvatureComb, comb_built, container, bind=False, **comb_properties)
    return fillet


def make_comb(source, *, samples=DEFAULT_SAMPLES, scale=0.0, reverse=False, container=None,
              name="CurvatureComb"):
    """Add a parametric curvature comb of an object's (or some of its) edges.

    In a PartDesign Body the comb goes beside the body, unbound (it is a display aid).
    """
    link = split_base(source)
    built, properties = _comb(link, samples, scale, reverse)
    with adding(link[0].Document, name) as add:
        return add(name, CurvatureComb, built, container, bind=False, **properties)


def make_blend(edge_a, edge_b, *, method="Bezier", reverse_a=False, reverse_b=False,
               max_polygon_size=DEFAULT_MAX_POLYGON_SIZE, continuity="G1", comb=False, container=None,
               name="EulerBlend"):
    """Add a parametric Euler blend from the end of ``edge_a`` to the start of ``edge_b``.

    Each edge is ``(object, "EdgeN")`` or a single-edge object; ``reverse_a`` leaves
    ``edge_a`` from its start, ``reverse_b`` joins ``edge_b`` at its end.  ``continuity``
    "G1" matches the tangents (space edges too), "G2" the curvatures as well (edges whose
    ends lie in one plane).
    """
    links = [split_base(edge) for edge in (edge_a, edge_b)]
    method = method_of(method).value
    limit = check_max_polygon_size(max_polygon_size)
    continuity = check_continuity(continuity)
    built = build_blend(*links, method=method, reverse_a=reverse_a, reverse_b=reverse_b,
                        max_polygon_size=limit, continuity=continuity)
    with adding(links[0][0].Document, name) as add:
        blend = add(name, EulerBlend, built, container, EdgeA=links[0], EdgeB=links[1], Method=method,
                    ReverseA=bool(reverse_a), ReverseB=bool(reverse_b), MaxPolygonSize=limit,
                    Continuity=continuity)
        if comb:
            comb_built, comb_properties = _comb((blend, []))
            add("CurvatureComb", CurvatureComb, comb_built, container, bind=False, **comb_properties)
    return blend


def _comb(link, samples=DEFAULT_SAMPLES, scale=0.0, reverse=False):
    """A comb's shape, built once, and its properties (``EulerFilletError`` for bad input)."""
    samples, scale = check_comb_options(samples, scale)
    built = comb_drawing(source_edges(link), samples=samples, scale=scale, reverse=reverse)
    return built, dict(Source=link, Samples=samples, Scale=scale, Reverse=bool(reverse))
