"""App-layer benchmarks: EulerFillet recompute vs Part.Wire, CurvatureComb recompute vs the comb
sampled with one OpenCASCADE call per sample, the comb's Shape with one edge per tooth (before) vs
one polyline edge of teeth per curved edge, make_comb.  (fillet_sketch against the Sketcher's arc
fillet: bench/sketch_bench.py, which takes the star sketch from here.)

``rows()`` returns one dict per figure: benchmark, value, unit, target, ok.
The recompute and its Part.Wire floor are timed interleaved, best of
``REPEATS`` runs each, so that load from other processes affects both alike.
Run with ``/usr/bin/python3`` (FreeCAD's modules are put on ``sys.path`` by
``freecad_euler.app.freecad_path``) or FreeCADCmd; ``bench/run.py`` prints the table.
"""
import math
import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from freecad_euler.app.freecad_path import add_freecad  # noqa: E402

add_freecad()

import FreeCAD  # noqa: E402
import Part  # noqa: E402
import Sketcher  # noqa: E402

import freecad_euler  # noqa: E402
from freecad_euler.app.comb_feature import CombDrawing, comb_drawing  # noqa: E402

SKETCH_CORNERS = 40
POLYLINE_CORNERS = 1000
RECOMPUTE_TARGET = 3.0
REPEATS = 7
COMB_SAMPLES = (10**2, 10**4)
COMB_REPEATS = 3
MAKE_COMB_TARGET = 0.5


def star_points(corners, outer=100.0, inner=80.0):
    """A closed star with ``corners`` vertices (alternately convex and reflex)."""
    return [FreeCAD.Vector((outer if i % 2 == 0 else inner) * math.cos(2 * math.pi * i / corners),
                           (outer if i % 2 == 0 else inner) * math.sin(2 * math.pi * i / corners), 0)
            for i in range(corners)]


def star_sketch(doc, corners, name="Star"):
    """The closed star of ``corners`` line segments joined by coincident constraints, recomputed."""
    points = star_points(corners)
    sketch = doc.addObject("Sketcher::SketchObject", name)
    sketch.addGeometry([Part.LineSegment(points[i], points[(i + 1) % corners])
                        for i in range(corners)], False)
    sketch.addConstraint([Sketcher.Constraint("Coincident", i, 2, (i + 1) % corners, 1)
                          for i in range(corners)])
    doc.recompute()
    return sketch


def _timed(action):
    start = time.perf_counter()
    action()
    return time.perf_counter() - start


def wire_floor(corners):
    """Building ``corners`` line edges and ``Part.Wire`` from them."""
    points = star_points(corners)
    def build():
        edges = [Part.LineSegment(points[i], points[(i + 1) % corners]).toShape()
                 for i in range(corners)]
        Part.Wire(edges)
    return build


def fillet_recompute(doc, corners, method):
    """A touched-and-recomputed EulerFillet of a ``corners``-vertex closed polyline."""
    points = star_points(corners)
    base = doc.addObject("Part::Feature", "Polyline")
    base.Shape = Part.makePolygon(points + [points[0]])
    fillet = freecad_euler.make_fillet(base, method=method, size_mode="EdgeFraction",
                                       size=0.3, comb=False)
    assert len(fillet.Degrees) == corners
    def recompute():
        fillet.touch()
        doc.recompute()
        assert "Invalid" not in fillet.State
    return recompute


def recompute_and_floor_seconds(corners, methods=("Bezier", "BSpline")):
    """Best of REPEATS interleaved runs (the machine may be shared): floor, then each method."""
    doc = FreeCAD.newDocument("Recompute")
    try:
        actions = {"floor": wire_floor(corners)}
        actions.update({method: fillet_recompute(doc, corners, method) for method in methods})
        best = {name: math.inf for name in actions}
        for _ in range(REPEATS):
            for name, action in actions.items():
                best[name] = min(best[name], _timed(action))
        return best
    finally:
        FreeCAD.closeDocument(doc.Name)


def occ_comb_shape(edges, samples):
    """The baseline: the comb as built before the numpy evaluation, one OCC call per sample
    (valueAt, derivative1At, derivative2At) and one Part.LineSegment per tooth."""
    from freecad_euler.app.comb_feature import AUTO_SCALE_FRACTION
    from freecad_euler.app.edge_geometry import is_line

    def curvature_vector(edge, u):
        d1, d2 = edge.derivative1At(u), edge.derivative2At(u)
        speed2 = d1.dot(d1)
        return d1.cross(d2).cross(d1) * (1.0 / (speed2 * speed2)) if speed2 else FreeCAD.Vector()

    sampled = []
    for edge in (e for e in edges if not is_line(e)):
        first, last = edge.FirstParameter, edge.LastParameter
        params = [first + (last - first) * i / (samples - 1) for i in range(samples)]
        sampled.append([(edge.valueAt(u), curvature_vector(edge, u)) for u in params])
    kmax = max(k.Length for row in sampled for _, k in row)
    scale = AUTO_SCALE_FRACTION * Part.Compound(list(edges)).BoundBox.DiagonalLength / kmax
    shapes = []
    for row in sampled:
        tips = []
        for point, kvec in row:
            tip = point - kvec * scale
            if (tip - point).Length > 1e-9:
                shapes.append(Part.LineSegment(point, tip).toShape())
            if not tips or (tip - tips[-1]).Length > 1e-9:
                tips.append(tip)
        shapes.append(Part.makePolygon(tips))
    return Part.Compound(shapes)


def tooth_edges_shape(drawing):
    """The comb's shape as built before: one line edge per tooth, and each envelope from
    poles, multiplicities and knots."""
    shapes = []
    for roots, tips, envelope in zip(drawing.roots, drawing.tips, drawing.envelopes):
        shapes += list(map(Part.makeLine, map(tuple, roots.tolist()), map(tuple, tips.tolist())))
        if len(envelope) > 1:
            curve = Part.BSplineCurve()
            count = len(envelope)
            curve.buildFromPolesMultsKnots(list(map(FreeCAD.Vector, *envelope.T.tolist())),
                                           [2] + [1] * (count - 2) + [2], list(range(count)), False, 1)
            shapes.append(Part.Wire([curve.toShape()]))
    return Part.Compound(shapes)


def comb_seconds(samples_list=COMB_SAMPLES):
    """Best of COMB_REPEATS interleaved runs: CurvatureComb recompute and the OCC-per-sample
    baseline, on a hexagon's Euler Bezier fillet (12 curved edges); and make_comb."""
    doc = FreeCAD.newDocument("Comb")
    try:
        points = star_points(6, 10.0, 10.0)
        base = doc.addObject("Part::Feature", "Hexagon")
        base.Shape = Part.makePolygon(points + [points[0]])
        fillet = freecad_euler.make_fillet(base, size_mode="EdgeFraction", size=1 / 3, comb=False)
        edges = fillet.Shape.Edges
        holder = doc.addObject("Part::Feature", "Baseline")
        result = {}
        for samples in samples_list:
            comb = freecad_euler.make_comb(fillet, samples=samples)
            def recompute():
                comb.touch()
                doc.recompute()
            def baseline():
                holder.Shape = occ_comb_shape(edges, samples)
            made = []
            def make():
                made.append(freecad_euler.make_comb(fillet, samples=samples))
            drawing = comb_drawing(edges, samples=samples)
            def tooth_edges():
                tooth_edges_shape(drawing)
            def polylines():
                drawing.shape()
            best = {"numpy": math.inf, "occ": math.inf, "make": math.inf, "tooth edges": math.inf,
                    "polylines": math.inf}
            for _ in range(COMB_REPEATS):
                for name, action in (("numpy", recompute), ("occ", baseline), ("make", make),
                                     ("tooth edges", tooth_edges), ("polylines", polylines)):
                    best[name] = min(best[name], _timed(action))
                doc.removeObject(made.pop().Name)
            # the baseline's edges are its envelopes' (in wires) and its teeth (hash codes
            # collide among 10^5 edges on FreeCAD 1.x, so they are counted, not compared)
            baseline_teeth = len(holder.Shape.Edges) - sum(len(w.Edges) for w in holder.Shape.Wires)
            assert CombDrawing.from_shape(comb.Shape).tooth_count == baseline_teeth
            assert len(comb.Shape.Wires) == len(holder.Shape.Wires)
            result[samples] = best
            doc.removeObject(comb.Name)
        return result, sum(1 for e in edges if "BSpline" in type(e.Curve).__name__)
    finally:
        FreeCAD.closeDocument(doc.Name)


def _row(benchmark, value, unit, target, ok):
    return {"benchmark": benchmark, "value": value, "unit": unit, "target": target, "ok": ok}


def rows():
    table = []
    best = recompute_and_floor_seconds(POLYLINE_CORNERS)
    floor = best.pop("floor")
    table.append(_row(f"Part.Wire from {POLYLINE_CORNERS} line edges", floor, "s", None, None))
    for method, seconds in best.items():
        ratio = seconds / floor
        table.append(_row(f"EulerFillet recompute, {POLYLINE_CORNERS} corners, {method}",
                          seconds, "s", None, None))
        table.append(_row(f"EulerFillet {method} recompute / Part.Wire floor", ratio, "x",
                          f"<= {RECOMPUTE_TARGET:g}", ratio <= RECOMPUTE_TARGET))
    combs, curved = comb_seconds()
    for samples, best in combs.items():
        what = f"hexagon fillet, {curved} curved edges x {samples:g} samples"
        table += [
            _row(f"CurvatureComb recompute, {what}", best["numpy"], "s", None, None),
            _row(f"  comb sampled by OCC per sample (before), {what}", best["occ"], "s", None, None),
            _row(f"  comb speed-up, numpy over OCC per sample, {samples:g} samples",
                 best["occ"] / best["numpy"], "x", None, None),
            _row(f"comb Shape, one edge per tooth (before), {what}", best["tooth edges"], "s",
                 None, None),
            _row(f"comb Shape, one polyline edge of teeth per curved edge, {what}",
                 best["polylines"], "s", None, None),
            _row(f"make_comb(samples={samples:g}), {curved} curved edges", best["make"], "s",
                 f"<= {MAKE_COMB_TARGET:g}" if samples == 10**4 else None,
                 best["make"] <= MAKE_COMB_TARGET if samples == 10**4 else None),
        ]
    return table


if __name__ == "__main__":
    for row in rows():
        met = {True: "yes", False: "NO", None: ""}[row["ok"]]
        print(f"{row['benchmark']:<55} {row['value']:>10.4g} {row['unit']:<2} "
              f"{row['target'] or '-':>10} {met}")
