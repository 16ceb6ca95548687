"""Solid benchmarks: the EulerPad's recompute against PartDesign's Pad + Fillet of the same
outline at the same setback.

The profile is a 40-corner star (radii 30 and 25 mm) whose corners are rounded by an Euler fillet
(setback 3 mm, each method in turn).  The EulerPad pads it by 10 mm with a top round of setback
1 mm; PartDesign pads the same rounded outline (through its SubShapeBinder in a Body) by 10 mm and
fillets the top outline's edges with r = 1 mm.  Both are recomputed interleaved, best of
``REPEATS`` runs each (load from other processes affects both alike).  The EulerPad's recompute
includes what every recompute of it does: building the faces, sewing them and checking the solid
with ``isValid`` and BRepCheck; OpenCASCADE's argument analyser with its self-intersection test
(``check(True)``, the pad's ``ThoroughCheck``) is timed apart on the finished solid, and so is the
PartDesign result's own ``check(True)`` (PartDesign runs neither at a recompute).

``rows()`` returns one dict per figure: benchmark, value, unit, target, ok.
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

import freecad_euler  # noqa: E402

CORNERS = 40
OUTLINE_SETBACK = 3.0
LENGTH = 10.0
TOP = 1.0
REPEATS = 3
SPEEDUP_TARGET = 2.0


def star_feature(doc, corners=CORNERS, outer=30.0, inner=25.0):
    points = [FreeCAD.Vector((outer if i % 2 == 0 else inner) * math.cos(2 * math.pi * i / corners),
                             (outer if i % 2 == 0 else inner) * math.sin(2 * math.pi * i / corners), 0)
              for i in range(corners)]
    star = doc.addObject("Part::Feature", "Star")
    star.Shape = Part.makePolygon(points + points[:1])
    return star


def top_edges(shape, height):
    return [f"Edge{k + 1}" for k, e in enumerate(shape.Edges)
            if abs(e.BoundBox.ZMin - height) < 1e-9 and abs(e.BoundBox.ZMax - height) < 1e-9]


def partdesign_pair(doc, outline):
    """A Body with PartDesign Pad of the outline's binder and PartDesign Fillet of its top edges."""
    body = doc.addObject("PartDesign::Body", "Body")
    binder = doc.addObject("PartDesign::SubShapeBinder", "OutlineBinder")
    body.addObject(binder)
    binder.Support = [(outline, ("",))]
    doc.recompute()
    pad = doc.addObject("PartDesign::Pad", "Pad")
    body.addObject(pad)
    pad.Profile = binder
    pad.Length = LENGTH
    doc.recompute()
    fillet = doc.addObject("PartDesign::Fillet", "Fillet")
    body.addObject(fillet)
    fillet.Base = (pad, top_edges(pad.Shape, LENGTH))
    fillet.Radius = TOP
    doc.recompute()
    return pad, fillet


def unchecked_build(outline, method):
    """What the EulerPad's recompute does before its check: read the profile, the core's surfaces,
    the faces, sewing, the solid (``pad_feature.build_pad`` without ``solid_faces.check_solid``)."""
    from freecad_euler.app.pad_profile import read_profile
    from freecad_euler.app.solid_faces import SEWING_TOLERANCE, pad_faces
    from freecad_euler.core.surfaces.pad import rounded_pad

    profile = read_profile(outline)
    surfaces = rounded_pad(profile.loops, LENGTH, top=TOP, method=method)
    shell = Part.Compound(pad_faces(surfaces))
    shell.sewShape(SEWING_TOLERANCE * max(loop.size for loop in surfaces.loops))
    return Part.Solid(shell.Shells[0])


def _timed(action):
    start = time.perf_counter()
    action()
    return time.perf_counter() - start


def solid_seconds(method):
    """Best recompute times (EulerPad, PartDesign Pad + Fillet), the check's share, the
    PartDesign result's own check, and whether PartDesign's fillet worked."""
    doc = FreeCAD.newDocument("SolidBench")
    try:
        outline = freecad_euler.make_fillet(star_feature(doc), size=OUTLINE_SETBACK, method=method, comb=False)
        pad = freecad_euler.make_rounded_pad(outline, length=LENGTH, top=TOP, method=method)
        pd_pad, pd_fillet = partdesign_pair(doc, outline)
        pd_ok = pd_fillet.Shape.isValid() and "Invalid" not in pd_fillet.State and len(pd_fillet.Shape.Solids) == 1
        best = {"euler": math.inf, "partdesign": math.inf, "unchecked": math.inf}

        def euler():
            pad.touch()
            doc.recompute([pad])

        def partdesign():
            pd_pad.touch()
            doc.recompute([pd_pad, pd_fillet])

        for _ in range(REPEATS):
            best["euler"] = min(best["euler"], _timed(euler))
            best["partdesign"] = min(best["partdesign"], _timed(partdesign))
            best["unchecked"] = min(best["unchecked"], _timed(lambda: unchecked_build(outline, method)))
        check = min(_timed(lambda: pad.Shape.check(True)) for _ in range(REPEATS))
        pd_check = _timed(lambda: pd_fillet.Shape.check(True)) if pd_ok else math.nan
        return best, check, pd_check, pd_ok, len(pad.Shape.Faces)
    finally:
        FreeCAD.closeDocument(doc.Name)


def _row(benchmark, value, unit, target, ok):
    return {"benchmark": benchmark, "value": value, "unit": unit, "target": target, "ok": ok}


def rows():
    table = []
    for method in ("Bezier", "BSpline"):
        best, check, pd_check, pd_ok, faces = solid_seconds(method)
        what = f"{CORNERS}-corner star, {method} outline"
        speedup = best["partdesign"] / best["euler"] if pd_ok else math.nan
        table += [
            _row(f"EulerPad recompute (top round {TOP:g}), {what}, {faces} faces", best["euler"], "s", None, None),
            _row(f"  check(True) of the solid (ThoroughCheck, off by default)", check, "s", None, None),
            _row(f"PartDesign Pad + Fillet r = {TOP:g} recompute, {what}"
                 + ("" if pd_ok else " (fillet FAILED)"), best["partdesign"], "s", None, None),
            _row(f"  check(True) of PartDesign's result (not run by PartDesign)", pd_check, "s", None, None),
            _row(f"EulerPad speed-up over PartDesign Pad + Fillet, {method}", speedup, "x",
                 f">= {SPEEDUP_TARGET:g}", bool(pd_ok and speedup >= SPEEDUP_TARGET)),
            _row(f"  EulerPad build without the check (profile, surfaces, faces, sewing), {method}",
                 best["unchecked"], "s", None, None),
            _row(f"  speed-up of that build over PartDesign Pad + Fillet, {method}",
                 best["partdesign"] / best["unchecked"] if pd_ok else math.nan, "x", None, None),
        ]
    return table


if __name__ == "__main__":
    for row in rows():
        print(f"{row['benchmark']:<80} {row['value']:>10.4g} {row['unit']}")
