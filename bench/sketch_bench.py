"""In-sketch fillet benchmarks: fillet_sketch against the Sketcher's own arc fillet.

* Creating: every corner of the 40-corner star rounded by the Sketcher's trimming arc fillet
  (one ``fillet`` call per corner, as its tool does) and by ``fillet_sketch`` (median of
  REPEATS runs); the speed-up must reach SPEEDUP_TARGET.
* Editing: the same star with one dimension (the distance from the origin to line 0, which
  both keep), rounded both ways; one edit is ``setDatum`` (1 % more or back) and the recompute
  that follows.  The three sketches are edited in turn, REPEATS times, and the median per
  edit compared: ``fillet_sketch``'s at most EDIT_TARGET times the arc fillet's.
* Large profiles: a 780-corner gear outline, a 132-corner star and a ring of 74 line-arc
  corners, rounded by ``fillet_sketch``; its own work (the call less one recompute of the
  rounded sketch, which the Sketcher spends on any sketch of that size, measured after it)
  must stay within PROFILE_TARGET.

Run through ``bench/run.py``; ``rows()`` returns one dict per figure.
"""
import statistics
import time

from app_bench import REPEATS, SKETCH_CORNERS, star_points, star_sketch

import FreeCAD
import Part
import Sketcher

import freecad_euler

SPEEDUP_TARGET = 10.0
EDIT_TARGET = 1.5
PROFILE_TARGET = 1.0
SETBACK = 3.0
METHODS = ("Bezier", "BSpline")


def _timed(action):
    start = time.perf_counter()
    action()
    return time.perf_counter() - start


def arc_fillets(sketch, radius, lines):
    """The Sketcher's own trimming arc fillet at the end of each of ``lines``, one call each."""
    for line in lines:
        sketch.fillet(line, 2, radius, True)


def native_fillet_seconds(corners, radius):
    """The Sketcher's arc fillet at every corner of the star."""
    doc = FreeCAD.newDocument("NativeFillet")
    try:
        sketch = star_sketch(doc, corners)
        seconds = _timed(lambda: arc_fillets(sketch, radius, range(corners)))
        assert sketch.solve() == 0
        return seconds
    finally:
        FreeCAD.closeDocument(doc.Name)


def euler_sketch_seconds(corners, setback, method):
    """Median of REPEATS runs of fillet_sketch at every corner of the star."""
    times = []
    for _ in range(REPEATS):
        doc = FreeCAD.newDocument("EulerSketch")
        try:
            sketch = star_sketch(doc, corners)
            times.append(_timed(lambda: freecad_euler.fillet_sketch(sketch, method=method, size=setback)))
            assert sketch.solve() == 0 and len(sketch.Shape.Wires) == 1
        finally:
            FreeCAD.closeDocument(doc.Name)
    return statistics.median(times)


def dimensioned_star(doc, name):
    """The star with the distance from the origin to line 0 dimensioned -> (sketch, its index, value)."""
    sketch = star_sketch(doc, SKETCH_CORNERS, name)
    distance = sketch.Geometry[0].toShape().distToShape(Part.Vertex(FreeCAD.Vector()))[0]
    sketch.addConstraint(Sketcher.Constraint("Distance", -1, 1, 0, distance))
    doc.recompute()
    return sketch, len(sketch.Constraints) - 1, distance


def edit_seconds():
    """{"arc" / method: median seconds per edit} of the dimensioned star rounded each way,
    edited in turn."""
    doc = FreeCAD.newDocument("SketchEdits")
    try:
        edited = {}
        sketch, index, distance = dimensioned_star(doc, "ArcFillets")
        arc_fillets(sketch, SETBACK, range(SKETCH_CORNERS))
        edited["arc"] = (sketch, index, distance)
        for method in METHODS:
            sketch, index, distance = dimensioned_star(doc, method)
            freecad_euler.fillet_sketch(sketch, method=method, size=SETBACK)
            edited[method] = (sketch, index, distance)
        doc.recompute()
        times = {name: [] for name in edited}
        for k in range(2 * REPEATS):
            for name, (sketch, index, distance) in edited.items():
                value = distance * (1.01 if k % 2 == 0 else 1.0)

                def edit():
                    sketch.setDatum(index, FreeCAD.Units.Quantity(f"{value} mm"))
                    doc.recompute()
                times[name].append(_timed(edit))
                assert "Invalid" not in sketch.State and sketch.solve() == 0
        return {name: statistics.median(values) for name, values in times.items()}
    finally:
        FreeCAD.closeDocument(doc.Name)


def polygon_sketch(doc, name, points):
    sketch = doc.addObject("Sketcher::SketchObject", name)
    count = len(points)
    sketch.addGeometry([Part.LineSegment(points[i], points[(i + 1) % count]) for i in range(count)], False)
    sketch.addConstraint([Sketcher.Constraint("Coincident", i, 2, (i + 1) % count, 1) for i in range(count)])
    return sketch


def gear(doc):
    """780 corners: teeth 3 deep on a circle of radius 100."""
    return polygon_sketch(doc, "Gear", star_points(780, 100.0, 97.0)), 0.1


def star_132(doc):
    return polygon_sketch(doc, "Star132", star_points(132, 100.0, 80.0)), 1.0


def arc_ring(doc):
    """74 line-arc corners: a 74-gon whose sides are lines and arcs bulging out by 2, in turn."""
    points = star_points(74, 100.0, 100.0)
    geometry = []
    for i, (a, b) in enumerate(zip(points, points[1:] + points[:1])):
        if i % 2 == 0:
            geometry.append(Part.LineSegment(a, b))
            continue
        middle = (a + b) * 0.5
        geometry.append(Part.ArcOfCircle(a, middle + middle * (2.0 / middle.Length), b))
    sketch = doc.addObject("Sketcher::SketchObject", "ArcRing")
    sketch.addGeometry(geometry, False)
    sketch.addConstraint([Sketcher.Constraint("Coincident", i, 2, (i + 1) % 74, 1) for i in range(74)])
    return sketch, 1.0


PROFILES = (("780-corner gear", gear), ("132-corner star", star_132), ("74 line-arc corners", arc_ring))


def profile_seconds(build, method):
    """(fillet_sketch's seconds, the rounded sketch's recompute, corners rounded)."""
    doc = FreeCAD.newDocument("Profile")
    try:
        sketch, size = build(doc)
        doc.recompute()
        done = []
        total = _timed(lambda: done.append(freecad_euler.fillet_sketch(sketch, method=method, size=size)))
        sketch.touch()
        recompute = _timed(doc.recompute)
        assert "Invalid" not in sketch.State and not done[0].result.refused
        return total, recompute, len(done[0].fillet_geometry)
    finally:
        FreeCAD.closeDocument(doc.Name)


def _row(benchmark, value, unit, target, ok):
    return {"benchmark": benchmark, "value": value, "unit": unit, "target": target, "ok": ok}


def rows():
    native = native_fillet_seconds(SKETCH_CORNERS, radius=SETBACK)
    table = [_row(f"Sketcher arc fillet, {SKETCH_CORNERS} corners", native, "s", None, None)]
    for method in METHODS:
        euler = euler_sketch_seconds(SKETCH_CORNERS, SETBACK, method)
        table += [_row(f"fillet_sketch {method}, {SKETCH_CORNERS} corners", euler, "s", None, None),
                  _row(f"fillet_sketch {method} speed-up over the arc fillet", native / euler, "x",
                       f">= {SPEEDUP_TARGET:g}", native / euler >= SPEEDUP_TARGET)]
    edits = edit_seconds()
    table.append(_row(f"edit + recompute, {SKETCH_CORNERS}-corner star, arc fillets", edits["arc"] * 1e3, "ms",
                      None, None))
    for method in METHODS:
        ratio = edits[method] / edits["arc"]
        table += [_row(f"edit + recompute, {SKETCH_CORNERS}-corner star, fillet_sketch {method}", edits[method] * 1e3,
                       "ms", None, None),
                  _row(f"  per edit, fillet_sketch {method} / arc fillets", ratio, "x", f"<= {EDIT_TARGET:g}",
                       ratio <= EDIT_TARGET)]
    for name, build in PROFILES:
        for method in METHODS:
            total, recompute, corners = profile_seconds(build, method)
            own = total - recompute
            table += [_row(f"fillet_sketch {method}, {name} ({corners} rounded)", total, "s", None, None),
                      _row(f"  of it fillet_sketch's own (less the sketch's recompute, {recompute:.2f} s)", own, "s",
                           f"<= {PROFILE_TARGET:g}", own <= PROFILE_TARGET)]
    return table


if __name__ == "__main__":
    for row in rows():
        met = {True: "yes", False: "NO", None: ""}[row["ok"]]
        print(f"{row['benchmark']:<70} {row['value']:>10.4g} {row['unit']:<2} {row['target'] or '-':>10} {met}")
