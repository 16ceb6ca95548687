"""Build the examples gallery: docs/gallery/<name>.FCStd and <name>.png with its curvature comb.

Headless: FreeCAD's App layer only (Part, Sketcher, PartDesign), through the workbench's
scripting API.  The pictures are drawn with matplotlib (Agg) from the documents' edges in
the look of the paper's figures: black polyline, magenta fillets, light-blue comb teeth
and envelope.  Run: /usr/bin/python3 scripts/gallery.py [output folder]
"""
from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
GALLERY = ROOT / "docs" / "gallery"
POLYLINE_COLOUR, FILLET_COLOUR, COMB_COLOUR, SOLID_COLOUR = "black", "#e0009c", "#7fb8e6", "0.35"
#: Smallest axis of a 3D picture's box, as a fraction of the largest (flat solids stay readable).
MIN_ASPECT = 0.3
#: Points per curved edge in the pictures.
CURVE_POINTS = 120
#: L-shaped plate of the sketch example (mm): one reflex corner.
L_PLATE = ((0.0, 0.0), (40.0, 0.0), (40.0, 12.0), (14.0, 12.0), (14.0, 30.0), (0.0, 30.0))


def load_freecad() -> None:
    """Put the checkout, FreeCAD's modules (FREECAD_LIB overrides) and the bundled Mod folder
    (PartDesign's Python package lives there on Debian) on sys.path."""
    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    from freecad_euler.app.freecad_path import add_freecad

    try:
        add_freecad()
    except RuntimeError as exc:
        raise SystemExit(f"gallery: {exc}") from None


@dataclass
class Example:
    """One gallery entry: the document, what to draw, and a caption."""

    name: str
    title: str
    doc: object
    polyline: list = field(default_factory=list)
    fillets: list = field(default_factory=list)
    combs: list = field(default_factory=list)
    solid: object = None
    space: bool = False
    method: str = ""
    polygon_sizes: list = field(default_factory=list)
    max_curvature: list = field(default_factory=list)

    def facts(self) -> str:
        """One line from the computed result: corners, Euler polygon sizes, curvature range."""
        sizes = ", ".join(str(n) for n in self.polygon_sizes)
        kappa = np.asarray(self.max_curvature)
        return (f"{len(self.polygon_sizes)} corners rounded ({self.method}); Euler polygon n per corner: "
                f"{sizes}; κmax per corner from {kappa.min():.4g} to {kappa.max():.4g} "
                f"(smallest radius {1.0 / kappa.max():.4g} mm).")


def vectors(points) -> list:
    import FreeCAD

    return [FreeCAD.Vector(*(tuple(p) + (0.0,) * (3 - len(p)))) for p in np.asarray(points, dtype=float)]


def polyline_feature(doc, name: str, points, closed: bool):
    """A Part::Feature holding the polyline (closed: back to the first point)."""
    import Part

    corners = vectors(points)
    feature = doc.addObject("Part::Feature", name)
    feature.Shape = Part.makePolygon(corners + corners[:1] if closed else corners)
    return feature


def filleted(name: str, title: str, points, closed: bool, *, space: bool = False, **options) -> Example:
    """A polyline feature, its EulerFillet and the fillet's CurvatureComb in a new document."""
    import FreeCAD

    from freecad_euler import make_comb, make_fillet

    doc = FreeCAD.newDocument(name)
    base = polyline_feature(doc, "Polyline", points, closed)
    fillet = make_fillet(base, comb=False, **options)
    comb = make_comb(fillet)
    doc.recompute()
    return Example(name, title, doc, [base], [fillet], [comb], space=space, method=fillet.Method,
                   polygon_sizes=list(fillet.PolygonSizes), max_curvature=list(fillet.MaxCurvature))


def hexagon() -> Example:
    from freecad_euler.examples import regular_polygon

    return filleted("hexagon", "Regular hexagon, Euler Bézier fillets between edge trisection points",
                    regular_polygon(6), True, method="Bezier", size_mode="EdgeFraction", size=1.0 / 3.0)


def pentagram() -> Example:
    from freecad_euler.examples import pentagram_outline

    return filleted("pentagram", "Pentagram outline, Euler Bézier fillets between edge midpoints",
                    pentagram_outline(), True, method="Bezier", size_mode="EdgeFraction", size=0.5)


def slot() -> Example:
    from freecad_euler.examples import slot as slot_points

    return filleted("slot", "Rounded-rectangle slot, Euler B-spline fillets meeting mid-end",
                    slot_points(), True, method="BSpline", size_mode="EdgeFraction", size=0.5)


def cam() -> Example:
    from freecad_euler.examples import cam_profile

    return filleted("cam", "Cam-like profile, convex and reflex corners, Euler Bézier fillets",
                    cam_profile(), True, method="Bezier", size_mode="EdgeFraction", size=0.4)


def space() -> Example:
    from freecad_euler.examples import space_polyline

    return filleted("space_polyline", "3D polyline, each corner rounded in its own plane (Euler B-spline)",
                    space_polyline(), False, space=True, method="BSpline", size_mode="EdgeFraction", size=0.35)


def padded_sketch() -> Example:
    """A PartDesign sketch rounded in place with fillet_sketch, then padded into a solid."""
    import FreeCAD
    import Part
    import Sketcher

    from freecad_euler import fillet_sketch, make_comb

    doc = FreeCAD.newDocument("padded_sketch")
    body = doc.addObject("PartDesign::Body", "Body")
    sketch = body.newObject("Sketcher::SketchObject", "Profile")
    corners = vectors(L_PLATE)
    count = len(corners)
    for i in range(count):
        sketch.addGeometry(Part.LineSegment(corners[i], corners[(i + 1) % count]))
    for i in range(count):
        sketch.addConstraint(Sketcher.Constraint("Coincident", i, 2, (i + 1) % count, 1))
    for i in range(count):
        kind = "Horizontal" if abs(corners[i].y - corners[(i + 1) % count].y) < 1e-12 else "Vertical"
        sketch.addConstraint(Sketcher.Constraint(kind, i))
    doc.recompute()
    rounded = fillet_sketch(sketch, method="BSpline", size_mode="Setback", size=5.0).result
    pad = body.newObject("PartDesign::Pad", "Pad")
    pad.Profile = sketch
    pad.Length = 8.0
    doc.recompute()
    comb = make_comb(sketch)
    doc.recompute()
    if not pad.Shape.isValid() or pad.Shape.Volume <= 0.0:
        raise RuntimeError("gallery: the padded sketch did not give a valid solid")
    return Example("padded_sketch", "Sketch rounded in place (Euler B-spline), then padded into a solid",
                   doc, [], [sketch], [comb], solid=pad, method="BSpline",
                   polygon_sizes=list(rounded.column("polygon_size").values()),
                   max_curvature=list(rounded.column("max_curvature").values()))


def mixed_profile() -> Example:
    """A sketch of lines and arcs: a bracket with a half-round end (tangent joints, left as they
    are) and an arched top whose ends meet the lines at an angle (line-arc corners)."""
    import math

    import FreeCAD
    import Part
    import Sketcher

    from freecad_euler import make_comb, make_fillet

    doc = FreeCAD.newDocument("mixed_profile")
    sketch = doc.addObject("Sketcher::SketchObject", "Profile")
    axis = FreeCAD.Vector(0, 0, 1)
    top = FreeCAD.Vector(5, 22, 0)
    radius = math.hypot(5, 4)
    geometry = [Part.LineSegment(*vectors([(0, 0), (30, 0)])),
                Part.ArcOfCircle(Part.Circle(FreeCAD.Vector(30, 8, 0), axis, 8.0), -math.pi / 2, math.pi / 2),
                Part.LineSegment(*vectors([(30, 16), (14, 16)])),
                Part.LineSegment(*vectors([(14, 16), (10, 26)])),
                Part.ArcOfCircle(Part.Circle(top, axis, radius), math.atan2(4, 5), math.pi - math.atan2(4, 5)),
                Part.LineSegment(*vectors([(0, 26), (0, 0)]))]
    sketch.addGeometry(geometry, False)
    sketch.addConstraint([Sketcher.Constraint("Tangent" if i in (0, 1) else "Coincident", i, 2, (i + 1) % 6, 1)
                          for i in range(6)])
    doc.recompute()
    # a size per corner: 3 at the bottom corner, an asymmetric (1.5, 2.2) line-line corner,
    # 1.5 and 2 (the common size) where the lines meet the arched top
    fillet = make_fillet(sketch, method="Bezier", size_mode="Setback", size=2.0, corners=[0, 3, 4, 5],
                         corner_sizes=[3.0, (1.5, 2.2), 1.5, 0.0], comb=False)
    comb = make_comb(fillet)
    doc.recompute()
    return Example("mixed_profile", "Lines and arcs: line-line and line-arc corners rounded (Euler Bézier) with "
                   "a size per corner (one asymmetric), tangent joints left, arcs kept", doc, [sketch], [fillet], [comb], method=fillet.Method,
                   polygon_sizes=list(fillet.PolygonSizes), max_curvature=list(fillet.MaxCurvature))


def rounded_pad() -> Example:
    """A rectangle with Euler-filleted corners padded into a solid whose top and bottom outlines
    are rounded by the Euler section too (EulerPad): G2 everywhere."""
    import FreeCAD

    from freecad_euler import make_fillet, make_rounded_pad

    doc = FreeCAD.newDocument("rounded_pad")
    rectangle = polyline_feature(doc, "Rectangle", [(0, 0), (40, 0), (40, 30), (0, 30)], closed=True)
    outline = make_fillet(rectangle, method="Bezier", size=8.0)
    pad = make_rounded_pad(outline, length=12.0, top=3.0, bottom=1.0)
    doc.recompute()
    combs = [o for o in doc.Objects if o.Name.startswith("CurvatureComb")]
    return Example("rounded_pad", "Rounded pad (EulerPad): Euler-filleted outline, G2 Euler rounds on top and bottom",
                   doc, [], [outline], combs, solid=pad, method="Bezier",
                   polygon_sizes=list(outline.PolygonSizes), max_curvature=list(outline.MaxCurvature))


EXAMPLES: tuple[Callable[[], Example], ...] = (hexagon, pentagram, slot, cam, space, padded_sketch, mixed_profile,
                                               rounded_pad)


def edge_points(edge) -> np.ndarray:
    """Points along a Part edge: its ends for a straight edge, CURVE_POINTS otherwise."""
    from freecad_euler.app.edge_geometry import is_line

    return np.array([tuple(p) for p in edge.discretize(Number=2 if is_line(edge) else CURVE_POINTS)])


def is_fillet(edge) -> bool:
    """The fillets are B-spline edges (an arc or other curve of the base is not)."""
    import Part

    return isinstance(edge.Curve, Part.BSplineCurve)


def draw(example: Example, path: Path) -> None:
    """The picture: polyline black, fillets magenta (the straight parts and kept arcs black), comb light blue."""
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(7.5, 6.4))
    ax = fig.add_subplot(projection="3d" if example.space or example.solid else None)
    pick = (lambda p: p.T) if ax.name == "3d" else (lambda p: p[:, :2].T)

    def plot(edges, **style):
        for edge in edges:
            ax.plot(*pick(edge_points(edge)), **style)

    for comb in example.combs:
        plot(comb.Shape.Edges, color=COMB_COLOUR, linewidth=0.7)
    if example.solid is not None:
        plot([e for e in example.solid.Shape.Edges if not is_fillet(e)], color=SOLID_COLOUR, linewidth=0.8)
        plot([e for e in example.solid.Shape.Edges if is_fillet(e)], color=FILLET_COLOUR, linewidth=1.2)
    for base in example.polyline:
        plot(base.Shape.Edges, color=POLYLINE_COLOUR, linewidth=0.8, linestyle=(0, (4, 2)))
    for fillet in example.fillets:
        shape_edges = fillet.Shape.Edges
        plot([e for e in shape_edges if not is_fillet(e)], color=POLYLINE_COLOUR, linewidth=1.4)
        plot([e for e in shape_edges if is_fillet(e)], color=FILLET_COLOUR, linewidth=2.0)
    if ax.name == "3d":
        everything = np.concatenate([edge_points(e) for o in example.fillets + example.combs
                                     + ([example.solid] if example.solid is not None else [])
                                     for e in o.Shape.Edges])
        extent = np.ptp(everything, axis=0)
        ax.set_box_aspect(tuple(np.maximum(extent, MIN_ASPECT * extent.max())))
        ax.view_init(elev=30, azim=-58)
        if example.solid is not None:
            ax.set_zticks([0.0, float(example.solid.Length)])
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.set_zlabel("z")
    else:
        ax.set_aspect("equal")
        ax.axis("off")
    ax.set_title(example.title, fontsize=10)
    fig.savefig(path, dpi=110, bbox_inches="tight", pad_inches=0.15)
    plt.close(fig)


def index(entries: list[tuple[str, str, str]]) -> str:
    """docs/gallery/index.md: each example's picture, document and computed facts."""
    out = ["# Examples gallery", "",
           "Generated by `scripts/gallery.py` (`make pictures`; `make demo` writes into build/); do not edit by hand. Each picture shows",
           "the polyline (dashed black), the rounded path (black lines, magenta Euler fillets) and the",
           "curvature comb (light blue teeth and envelope). Open the `.FCStd` files in FreeCAD to edit",
           "the fillets' parameters.", ""]
    for name, title, facts in entries:
        out += [f"## {title}", "", f"![{name}]({name}.png)", "", f"[`{name}.FCStd`]({name}.FCStd): {facts}", ""]
    return "\n".join(out)


def build(out_dir: Path = GALLERY, pictures: bool = True) -> list[Path]:
    """Build every example, save it (with its picture and the index) in out_dir; return the FCStd paths."""
    load_freecad()
    import FreeCAD

    if pictures:
        import matplotlib

        matplotlib.use("Agg")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    saved, entries = [], []
    for make in EXAMPLES:
        example = make()
        try:
            target = out_dir / f"{example.name}.FCStd"
            example.doc.saveAs(str(target))
            saved.append(target)
            entries.append((example.name, example.title, example.facts()))
            if pictures:
                draw(example, out_dir / f"{example.name}.png")
        finally:
            FreeCAD.closeDocument(example.doc.Name)
    if pictures:
        (out_dir / "index.md").write_text(index(entries) + "\n", encoding="utf-8")
    return saved


def main() -> None:
    out_dir = Path(sys.argv[1]) if len(sys.argv) > 1 else GALLERY
    for path in build(out_dir):
        print(f"gallery: wrote {path} and {path.with_suffix('.png').name}")


if __name__ == "__main__":
    main()
