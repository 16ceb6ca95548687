"""Scripting API: ``make_fillet``, ``make_comb``, ``fillet_sketch``, ``make_blend``,
``curvature_profile``, ``make_rounded_pad``, ``make_edge_fillet`` and ``edge_continuity``.

Each ``make_*`` checks all its arguments and computes its result once, before it adds
anything; the new feature's recompute stores that result.  If adding or recomputing fails
anyway, what it added is removed again: a failed call leaves the document as it was and
raises ``EulerFilletError`` (a ``ValueError``) for bad input.  ``container`` is the
App::Part or PartDesign Body the new feature goes into (see ``containers.place``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Optional

if TYPE_CHECKING:
    import FreeCAD

    from freecad_euler.app.comb_feature import CombDrawing
    from freecad_euler.app.polyline_source import Base
    from freecad_euler.core.methods import MethodLike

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
from freecad_euler.app import continuity as _continuity
from freecad_euler.app.pad_feature import make_pad
from freecad_euler.app.edge_fillet_feature import make_edge_fillet as _make_edge_fillet

__all__ = ["make_fillet", "make_comb", "fillet_sketch", "make_blend", "curvature_profile", "make_rounded_pad",
           "edge_continuity", "make_edge_fillet"]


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


def make_comb(source: Base, *, samples: int = DEFAULT_SAMPLES, scale: float = 0.0, reverse: bool = False,
              container: Optional[FreeCAD.DocumentObject] = None,
              name: str = "CurvatureComb") -> FreeCAD.DocumentObject:
    """Add a parametric curvature comb of an object's (or some of its) edges.

    In a PartDesign Body the comb goes beside the body, unbound (it is a display aid).
    """
    link = split_base(source)
    built, properties = _comb(link, samples, scale, reverse)
    with adding(link[0].Document, name) as add:
        return add(name, CurvatureComb, built, container, bind=False, **properties)


def make_blend(edge_a: Base, edge_b: Base, *, method: MethodLike = "Bezier", reverse_a: bool = False,
               reverse_b: bool = False, max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE, continuity: str = "G1",
               comb: bool = False, container: Optional[FreeCAD.DocumentObject] = None,
               name: str = "EulerBlend") -> FreeCAD.DocumentObject:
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


def _comb(link: Base, samples: int = DEFAULT_SAMPLES, scale: float = 0.0,
          reverse: bool = False) -> tuple[CombDrawing, dict[str, Any]]:
    """A comb's shape, built once, and its properties (``EulerFilletError`` for bad input)."""
    samples, scale = check_comb_options(samples, scale)
    built = comb_drawing(source_edges(link), samples=samples, scale=scale, reverse=reverse)
    return built, dict(Source=link, Samples=samples, Scale=scale, Reverse=bool(reverse))


def make_rounded_pad(profile, *, length, top=0.0, bottom=0.0, method="Bezier", container=None, name="EulerPad"):
    """Add a parametric pad of ``profile`` with G2 Euler rounds on its top and bottom outlines
    (the construction: docs/method.md §5).

    Parameters
    ----------
    profile : DocumentObject
        A sketch (every wire: holes are rounded too), a feature whose shape is a closed planar
        wire or face, or an ``EulerFillet`` (its rounded outline).  The outline must be
        tangent-continuous: a sharp corner is refused, naming its vertex (round it first).
    length : float
        The pad's height along the profile's normal, > 0.
    top, bottom : float or (float, float)
        The round of the top / bottom outline: 0 for a sharp edge, a setback s (the Euler
        fillet of the right angle between wall and cap with setback s on both), or a pair
        (across, down): s across the cap and down the wall (asymmetric, within the reachable
        range of the 2D corner).  ``down_top + down_bottom`` must not exceed ``length``, and
        ``across`` must stay below the outline's tightest convex radius of curvature.
    method : {"Bezier", "BSpline"}
        The section: two Euler Bézier halves or one cubic Euler B-spline.
    container : PartDesign Body or App::Part, optional
        In a Body (also the Body of a profile inside one) the pad is an additive PartDesign
        feature and becomes the Body's tip; elsewhere it is a ``Part::FeaturePython``.
    name : str
        The new object's name.

    Returns
    -------
    DocumentObject
        The ``EulerPad`` feature.  Its recompute checks the solid (``isValid`` and BRepCheck,
        ``check()``; with its property ``ThoroughCheck`` also the argument analyser,
        ``check(True)``); ``ExactVolume`` is the exact integral of the swept section (eq. 42).

    Raises
    ------
    EulerFilletError
        ``InputError`` for bad arguments (a sharp profile, rounds longer than the pad),
        ``NoSolutionError`` for a round that does not fit; the document is left as it was.

    Examples
    --------
    >>> import FreeCAD, Part, freecad_euler
    >>> doc = FreeCAD.newDocument()
    >>> square = doc.addObject("Part::Feature", "Square")
    >>> square.Shape = Part.makePolygon([FreeCAD.Vector(x, y, 0) for x, y in
    ...                                  [(0, 0), (40, 0), (40, 30), (0, 30), (0, 0)]])
    >>> outline = freecad_euler.make_fillet(square, size=6.0, comb=False)
    >>> pad = freecad_euler.make_rounded_pad(outline, length=10.0, top=2.0, bottom=1.0)
    >>> pad.Shape.isValid(), abs(pad.Shape.Volume - pad.ExactVolume) < 1e-3 * pad.ExactVolume
    (True, True)
    """
    return make_pad(profile, length=length, top=top, bottom=bottom, method=method, container=container, name=name)


def edge_continuity(shape, **tolerances):
    """The continuity across every edge of ``shape`` shared by two faces, measured from the faces.

    Parameters
    ----------
    shape : Part.Shape or DocumentObject
        Any solid or shell (an object: its ``Shape``), PartDesign's fillets included.
    **tolerances
        ``samples`` (9 points per edge), ``angle_tolerance`` (1e-7 rad),
        ``curvature_tolerance`` (1e-5: the curvature jump times the shape's size),
        ``gap_tolerance`` (1e-7 times the size).

    Returns
    -------
    list of EdgeContinuity
        Per edge: ``edge`` ("Edge5"), ``faces``, ``continuity`` ("G2", "G1", "G0" or "gap"),
        ``gap``, ``angle`` (rad), ``jump_across`` and ``jump_along`` (the jumps of the normal
        curvature across and along the edge, 1/mm).  See ``freecad_euler.app.continuity``
        (docs/method.md §5.7).

    Examples
    --------
    >>> import Part, freecad_euler
    >>> box = Part.makeBox(10, 10, 10)
    >>> rounded = box.makeFillet(2.0, [e for e in box.Edges if e.BoundBox.ZMin > 9.9])
    >>> record = max(freecad_euler.edge_continuity(rounded), key=lambda r: r.jump_across)
    >>> record.continuity, round(record.jump_across, 9)
    ('G1', 0.5)
    """
    return _continuity.edge_continuity(getattr(shape, "Shape", shape), **tolerances)


def make_edge_fillet(base, edges, *, size, method="Bezier", container=None, name="EulerEdgeFillet"):
    """Add a parametric G2 fillet of edges of a solid: each edge rounded with the 2D Euler fillet of
    its dihedral corner as its cross-section.

    Parameters
    ----------
    base : DocumentObject
        A Part feature with one solid, or the tip of a PartDesign Body.
    edges : list of str
        The edges to round, as picked in the 3D view (``["Edge3", "Edge7"]``).  Rounded so far:
        straight edges between two planar faces, convex or concave, at any angle the 2D corner
        takes (a turning from 0 to pi - 1e-3 rad), ending on a planar face that is not rounded (its
        corner is replaced by the round's section on it, also where it is oblique), two rounds
        mitered at a symmetric corner with a sharp third edge, three rounds at a box corner
        (convex, at right angles, one symmetric size) joined by a G2 corner patch, and closed
        tangent chains (a picked edge takes its whole chain): the outline of a planar face whose
        edges (lines, arcs, curves) meet tangentially, between it and walls normal to it (planes,
        cylinders, extrusions: the edges of padded profiles), rounded as the rounded pad's top.
        Anything else is refused, naming the edge or the vertex.
    size : float or (float, float)
        The setback of the round on both faces, or a pair (on the first face, on the second face)
        for an asymmetric round within the range the 2D corner reaches (§2.5); an edge's faces are
        taken in the order of their numbers (``Face2`` before ``Face5``).
    method : {"Bezier", "BSpline"}
        The section: two Euler Bézier halves or one cubic Euler B-spline.
    container : PartDesign Body, optional
        The Body of ``base`` (found from ``base`` when not given): the fillet is a PartDesign
        feature after the Body's tip and becomes the tip, like PartDesign's Fillet.
    name : str
        The new object's name.

    Returns
    -------
    DocumentObject
        The ``EulerEdgeFillet`` feature; its recompute checks the solid (``isValid`` and BRepCheck,
        with its property ``ThoroughCheck`` also ``check(True)``); ``ExactVolume`` is the base's volume changed by the exact integrals of the
        rounds' sections (and of the corner patches).

    Raises
    ------
    EulerFilletError
        ``InputError`` for bad arguments and edges or vertices that are not rounded yet,
        ``NoSolutionError`` for a round that does not fit (larger than its faces allow); the
        document is left as it was.

    Examples
    --------
    >>> import FreeCAD, Part, freecad_euler
    >>> doc = FreeCAD.newDocument()
    >>> block = doc.addObject("Part::Feature", "Block")
    >>> block.Shape = Part.makeBox(20, 10, 5)
    >>> rounded = freecad_euler.make_edge_fillet(block, ["Edge2"], size=2.0)
    >>> rounded.Shape.isValid(), abs(rounded.Shape.Volume - rounded.ExactVolume) < 1e-3 * rounded.ExactVolume
    (True, True)
    >>> [r.continuity for r in freecad_euler.edge_continuity(rounded) if r.continuity != "G0"]
    ['G2', 'G2']
    >>> FreeCAD.closeDocument(doc.Name)
    """
    return _make_edge_fillet(base, edges, size=size, method=method, container=container, name=name)
