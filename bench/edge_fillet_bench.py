"""Edge-fillet benchmarks: the EulerEdgeFillet side by side with OpenCASCADE's circular fillet
(``Part.Shape.makeFillet``, what Part and PartDesign Fillet run) on the same edges and size, and a
corner filled by OpenCASCADE's plate (``Surface::Filling``, BRepFill_Filling with G2 boundary
constraints) instead of the corner patch.

* A triangular prism's 90 deg edge (setback 3: a circular fillet of r = 3 has that setback) and a
  20 mm box with all twelve edges rounded (s = r = 3): build time (the EulerEdgeFillet's includes
  sewing and its checks, ``isValid`` and ``check()``), validity, and the continuity table (``edge_continuity``: the number of
  G2 / G1 edges, the largest normal angle and curvature jump across the rounds' boundaries).
  OpenCASCADE's result is G1 with a jump of 1/r at every boundary; the Euler rounds and the corner
  patches are G2.
* The box in a PartDesign Body: the EulerEdgeFillet's recompute against PartDesign Fillet's, best of
  ``REPEATS`` interleaved runs.
* One corner of the Euler box filled by ``Surface::Filling`` bounded by the six half curves of the
  three rounds with their faces at order G2 (FreeCAD's defaults): the gap,
  normal angle and curvature jump it leaves along its boundary, measured from the faces.

``rows()`` returns one dict per figure: benchmark, value, unit, target, ok.
"""
import math
import os
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from freecad_euler.app.freecad_path import add_freecad  # noqa: E402

add_freecad()

import FreeCAD  # noqa: E402
import Part  # noqa: E402

import freecad_euler  # noqa: E402
from freecad_euler.app.continuity import continuity_counts, edge_continuity, face_normal_curvature  # noqa: E402
from freecad_euler.app.edge_fillet_build import build_edge_fillet  # noqa: E402

SIZE = 3.0
BOX = 20.0
REPEATS = 3
#: Surface::Filling settings tried: FreeCAD's defaults.  (Tighter tolerances with more freedom,
#: Degree 5, 20 segments, 1e-6 mm, met the constraints no better -- normal angle 1.3-1.4 rad on
#: 0.20 and 1.0 -- and took 252 s on FreeCAD 1.1: not run by the bench.)
FILLINGS = (("defaults", {}),)


def _row(benchmark, value, unit, target=None, ok=None):
    return {"benchmark": benchmark, "value": value, "unit": unit, "target": target, "ok": ok}


def _timed(action):
    start = time.perf_counter()
    result = action()
    return time.perf_counter() - start, result


def prism():
    points = [FreeCAD.Vector(0, 0, 0), FreeCAD.Vector(20, 0, 0), FreeCAD.Vector(0, 20, 0)]
    return Part.Face(Part.makePolygon(points + points[:1])).extrude(FreeCAD.Vector(0, 0, 15))


def figures(shape):
    """(G2 edges, G1 edges, edges, largest angle, largest jump) of edge_continuity."""
    records = edge_continuity(shape)
    counts = continuity_counts(records)
    smooth = [r for r in records if r.continuity in ("G1", "G2")]
    angle = max((r.angle for r in smooth), default=0.0)
    jump = max((max(r.jump_across, r.jump_along) for r in smooth), default=0.0)
    return counts["G2"], counts["G1"], len(records), angle, jump


def side_by_side(what, shape, edges):
    """Rows of one solid: the Euler build and makeFillet, validity and continuity."""
    names = [f"Edge{k + 1}" for k in edges]
    best_euler = best_occ = math.inf
    built = rounded = None
    for _ in range(REPEATS):
        seconds, built = _timed(lambda: build_edge_fillet(shape, names, size=SIZE))
        best_euler = min(best_euler, seconds)
        seconds, rounded = _timed(lambda: shape.makeFillet(SIZE, [shape.Edges[k] for k in edges]))
        best_occ = min(best_occ, seconds)
    occ_check, _ = _timed(lambda: rounded.check(True))
    rows = [_row(f"{what}: EulerEdgeFillet build (sewn, checked), s = {SIZE:g}", best_euler, "s"),
            _row(f"{what}: makeFillet r = {SIZE:g} (Part / PartDesign Fillet)", best_occ, "s"),
            _row(f"{what}:   check(True) of makeFillet's result (not run by it)", occ_check, "s")]
    for name, solid in (("Euler", built.solid), ("makeFillet", rounded)):
        g2, g1, total, angle, jump = figures(solid)
        valid = solid.isValid() and len(solid.Solids) == 1
        rows += [_row(f"{what}: {name} valid solid", float(valid), "", "1", bool(valid)),
                 _row(f"{what}: {name} G2 edges of {total} shared", g2, ""),
                 _row(f"{what}: {name} G1 edges", g1, "", "0" if name == "Euler" else None,
                      (g1 == 0) if name == "Euler" else None),
                 _row(f"{what}: {name} largest normal angle at G1/G2 edges", angle, "rad"),
                 _row(f"{what}: {name} largest curvature jump at G1/G2 edges (1/r = {1 / SIZE:.4g})", jump, "1/mm")]
    return rows, built


def body_rows():
    """EulerEdgeFillet and PartDesign Fillet recomputes on a PartDesign box, all twelve edges."""
    doc = FreeCAD.newDocument("EdgeBench")
    try:
        body = doc.addObject("PartDesign::Body", "Body")
        box = doc.addObject("PartDesign::AdditiveBox", "Box")
        body.addObject(box)
        box.Length = box.Width = box.Height = BOX
        doc.recompute()
        edges = [f"Edge{k}" for k in range(1, 13)]
        euler = freecad_euler.make_edge_fillet(box, edges, size=SIZE)
        fillet = doc.addObject("PartDesign::Fillet", "Fillet")
        body.addObject(fillet)
        fillet.Base = (box, edges)
        fillet.Radius = SIZE
        doc.recompute()
        best = {"euler": math.inf, "partdesign": math.inf}
        for _ in range(REPEATS):
            euler.touch()
            best["euler"] = min(best["euler"], _timed(lambda: doc.recompute([euler]))[0])
            fillet.touch()
            best["partdesign"] = min(best["partdesign"], _timed(lambda: doc.recompute([fillet]))[0])
        ok = fillet.Shape.isValid() and "Invalid" not in fillet.State
        return [_row("PartDesign box, 12 edges: EulerEdgeFillet recompute", best["euler"], "s"),
                _row("PartDesign box, 12 edges: PartDesign Fillet recompute" + ("" if ok else " (FAILED)"),
                     best["partdesign"], "s"),
                _row("  PartDesign Fillet time / EulerEdgeFillet time", best["partdesign"] / best["euler"], "x")]
    finally:
        FreeCAD.closeDocument(doc.Name)


def _corner_boundary(shape):
    """(edge index, round face index) of the six boundary curves of the corner patch at the origin."""
    quads = {k for k, f in enumerate(shape.Faces)
             if max(f.BoundBox.XMax, f.BoundBox.YMax, f.BoundBox.ZMax) < SIZE * (1 + 1e-9)}
    bound = []
    for k, edge in enumerate(shape.Edges):
        owners = [f for f, face in enumerate(shape.Faces) if any(edge.isSame(e) for e in face.Edges)]
        if any(f in quads for f in owners) and any(f not in quads for f in owners):
            bound.append((k, next(f for f in owners if f not in quads)))
    return bound


def _boundary_misfit(shape, bound, face, samples=9):
    """The largest gap, normal angle and across-curvature jump between ``face`` and the rounds
    along the boundary curves (each face evaluated at the point's projection on its surface)."""
    gap = angle = jump = 0.0
    for k, f in bound:
        edge, support = shape.Edges[k], shape.Faces[f]
        for t in np.linspace(edge.FirstParameter, edge.LastParameter, samples + 2)[1:-1]:
            point = edge.valueAt(t)
            u1, v1 = support.Surface.parameter(point)
            u2, v2 = face.Surface.parameter(point)
            gap = max(gap, (face.Surface.value(u2, v2) - point).Length)
            n1, n2 = support.normalAt(u1, v1), face.normalAt(u2, v2)
            angle = max(angle, math.acos(min(1.0, abs(n1.dot(n2)))))
            across = n1.cross(edge.tangentAt(t))
            direction = np.array([across.x, across.y, across.z])
            sign = 1.0 if n1.dot(n2) > 0 else -1.0
            jump = max(jump, abs(face_normal_curvature(support, u1, v1, direction)
                                 - sign * face_normal_curvature(face, u2, v2, direction)))
    return gap, angle, jump


def filling_rows(shape):
    """A corner of the Euler box filled by Surface::Filling at order G2, per setting."""
    doc = FreeCAD.newDocument("FillingBench")
    rows = []
    try:
        holder = doc.addObject("Part::Feature", "Rounded")
        holder.Shape = shape
        bound = _corner_boundary(shape)
        for name, settings in FILLINGS:
            fill = doc.addObject("Surface::Filling", "Filling")
            fill.BoundaryEdges = [(holder, f"Edge{k + 1}") for k, _ in bound]
            fill.BoundaryFaces = [f"Face{f + 1}" for _, f in bound]
            fill.BoundaryOrder = [2] * len(bound)
            for prop, value in settings.items():
                setattr(fill, prop, value)
            seconds, _ = _timed(doc.recompute)
            if "Invalid" in fill.State or fill.Shape.isNull():
                rows.append(_row(f"Surface::Filling corner ({name}): FAILED", math.nan, ""))
                continue
            gap, angle, jump = _boundary_misfit(shape, bound, fill.Shape.Faces[0])
            rows += [_row(f"Surface::Filling corner at G2 ({name}): time", seconds, "s"),
                     _row(f"  its gap to the rounds ({name})", gap, "mm"),
                     _row(f"  its normal angle to the rounds ({name})", angle, "rad"),
                     _row(f"  its curvature jump to the rounds ({name})", jump, "1/mm")]
    finally:
        FreeCAD.closeDocument(doc.Name)
    return rows


def rows():
    solid = prism()
    edge = next(k for k, e in enumerate(solid.Edges) if e.BoundBox.XLength + e.BoundBox.YLength < 1e-9
                and abs(e.BoundBox.XMin) + abs(e.BoundBox.YMin) < 1e-9)
    table, _ = side_by_side("prism 90 deg edge", solid, [edge])
    box = Part.makeBox(BOX, BOX, BOX)
    box_rows, built = side_by_side(f"{BOX:g} mm box, 12 edges", box, list(range(12)))
    table += box_rows + body_rows() + filling_rows(built.solid)
    return table


if __name__ == "__main__":
    for row in rows():
        print(f"{row['benchmark']:<80} {row['value']:>10.4g} {row['unit']}")
