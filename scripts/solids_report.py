"""Write docs/solids.md and docs/solids_curvature.png: a padded profile rounded by PartDesign's
fillet and by the EulerPad, side by side.

The profile is a 40 x 30 mm rectangle whose corners are rounded by Euler Bézier fillets (setback
6 mm), padded by 10 mm.  Its top outline is rounded with setback 2 mm: by PartDesign (Pad of the
outline's SubShapeBinder, then PartDesign Fillet of the top edges, r = 2: a circular fillet of a
right angle has setback r) and by the EulerPad (top = 2, each method).  Every figure is measured on
the solids' faces: the normal curvature across the round at the middle of the front side
(``app.continuity.face_normal_curvature``), the continuity of every edge
(``app.continuity.edge_continuity``) and the volume (``app.solid_measures.measured_volume``).
The zebra and continuity pictures are the GUI tests' screenshots (tests/gui/test_zebra.py), copied
from out/gui-screenshots/ when they are there.
Run: /usr/bin/python3 scripts/solids_report.py
"""
from __future__ import annotations

import shutil
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
for folder in (ROOT, ROOT / "tests" / "app", ROOT / "bench"):
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))

from freecad_euler.app.freecad_path import add_freecad  # noqa: E402

add_freecad()

import FreeCAD  # noqa: E402

import freecad_euler  # noqa: E402
from freecad_euler.app.continuity import edge_continuity, face_normal_curvature  # noqa: E402
from freecad_euler.app.solid_measures import measured_volume  # noqa: E402

DOCS = ROOT / "docs"
MARKDOWN = DOCS / "solids.md"
CURVATURE_PNG = "solids_curvature.png"
SCREENSHOTS = ("zebra_partdesign_fillet.png", "zebra_euler_pad.png", "continuity_partdesign_fillet.png",
               "continuity_euler_pad.png")
LENGTH, SETBACK = 10.0, 2.0
#: The middle of the front side (the outline's straight edge along y = 0).
MIDDLE_X = 20.0
SAMPLES = 201
#: Printed bound of rounding-level angles (rad): fixed, so that the text does not depend on the
#: last bits of OpenCASCADE's arithmetic.
ANGLE_BOUND = 1e-9
KAPPA_BOUND = 1e-9


def build():
    """The document: the outline, PartDesign's pair, an EulerPad of each method."""
    import solid_bench
    from pad_helpers import rounded_rectangle

    doc = FreeCAD.newDocument("SolidsReport")
    outline = rounded_rectangle(doc, "Bezier")
    solid_bench.LENGTH, solid_bench.TOP = LENGTH, SETBACK
    _, fillet = solid_bench.partdesign_pair(doc, outline)
    pads = {m: freecad_euler.make_rounded_pad(outline, length=LENGTH, top=SETBACK, method=m, name=f"EulerPad{m}")
            for m in ("Bezier", "BSpline")}
    return doc, fillet, pads


def front_round(shape):
    """The face of the round along the front side: it spans x = MIDDLE_X, lies on y < SETBACK + e and
    between the wall's top and the cap (z in [L - setback, L])."""
    for face in shape.Faces:
        box = face.BoundBox
        if (box.XMin < MIDDLE_X < box.XMax and box.YMax < SETBACK + 1e-6 and box.ZMin > LENGTH - SETBACK - 1e-6
                and box.ZMax > LENGTH - 1e-6 and box.ZLength > 1e-6):
            return face
    raise RuntimeError("solids_report: no round along the front side")


def across_profile(shape):
    """(arc length across the round from the wall, normal curvature across) at x = MIDDLE_X.  The
    round is swept along x: one of its parameters runs across, the other along x."""
    face = front_round(shape)
    u0, u1, v0, v1 = face.ParameterRange
    surface = face.Surface
    along_u = abs(surface.getDN(0.5 * (u0 + u1), 0.5 * (v0 + v1), 1, 0).x) > 0.5 * \
        surface.getDN(0.5 * (u0 + u1), 0.5 * (v0 + v1), 1, 0).Length
    across = np.linspace(v0, v1, SAMPLES) if along_u else np.linspace(u0, u1, SAMPLES)
    points, kappa = [], []
    for t in across:
        lo, hi = (u0, u1) if along_u else (v0, v1)
        for _ in range(60):     # the along-x parameter at x = MIDDLE_X (x grows or falls along it)
            mid = 0.5 * (lo + hi)
            x = (surface.value(mid, t) if along_u else surface.value(t, mid)).x
            first = (surface.value(lo, t) if along_u else surface.value(t, lo)).x
            lo, hi = (mid, hi) if (x < MIDDLE_X) == (first < MIDDLE_X) else (lo, mid)
        uv = (0.5 * (lo + hi), t) if along_u else (t, 0.5 * (lo + hi))
        point = surface.value(*uv)
        derivative = surface.getDN(*uv, 0, 1) if along_u else surface.getDN(*uv, 1, 0)
        points.append((point.y, point.z))
        kappa.append(abs(face_normal_curvature(face, *uv, (derivative.x, derivative.y, derivative.z))))
    points = np.array(points)
    order = np.argsort(points[:, 1])            # from the wall (low z) to the cap
    points, kappa = points[order], np.array(kappa)[order]
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    return arc, kappa


def figures(shape, exact=None, fit=0.0):
    """The measured figures of one solid."""
    records = edge_continuity(shape)
    counts = {name: sum(r.continuity == name for r in records) for name in ("G2", "G1", "G0", "gap")}
    smooth = [r for r in records if r.continuity in ("G1", "G2")]
    g1 = [r for r in records if r.continuity == "G1"]
    g2 = [r for r in records if r.continuity == "G2"]
    arc, kappa = across_profile(shape)
    size = shape.BoundBox.DiagonalLength
    return dict(faces=len(shape.Faces), edges=len(records), counts=counts,
                angle=max(r.angle for r in smooth), g1_jumps=(min(r.jump_across for r in g1), max(r.jump_across for r in g1))
                if g1 else None, g2_jump=max(max(r.jump_across, r.jump_along) for r in g2) * size if g2 else 0.0,
                volume=measured_volume(shape), exact=exact, fit=fit, size=size, arc=arc, kappa=kappa,
                kappa_ends=(kappa[0], kappa[-1]), kappa_max=kappa.max(), width=arc[-1])


def angle_text(angle):
    if not angle < ANGLE_BOUND:
        return f"{angle:.2g}"
    return f"< {ANGLE_BOUND:g}"


def row(name, data):
    c = data["counts"]
    jumps = "-" if data["g1_jumps"] is None else f"{data['g1_jumps'][0]:.2g} to {data['g1_jumps'][1]:.4g}"
    return (f"| {name} | {data['faces']} | {c['G2']} | {c['G1']} | {c['G0']} | {angle_text(data['angle'])} | {jumps} | "
            f"{'< 1e-5' if data['g2_jump'] <= 1e-5 else format(data['g2_jump'], '.2g')} |")


def zero(kappa):
    """A curvature that is zero up to rounding, printed as its bound."""
    if not abs(kappa) < KAPPA_BOUND:
        raise AssertionError(f"solids_report: an end curvature {kappa:g} is not below {KAPPA_BOUND:g}")
    return f"0 (< {KAPPA_BOUND:g})"


def relative(measured, exact):
    gap = abs(measured - exact) / exact
    return "< 1e-8" if gap < 1e-8 else f"{gap:.1e}"


def render(data):
    """(markdown, its EulerPad lines: the same on every FreeCAD version)."""
    pd, euler = data["PartDesign"], {m: data[m] for m in ("Bezier", "BSpline")}
    names = {"Bezier": "EulerPad, Euler Bézier section", "BSpline": "EulerPad, Euler B-spline section"}
    euler_rows = [row(names[m], d) for m, d in euler.items()]
    euler_curv = [f"| {names[m]} | {zero(d['kappa_ends'][0])} | {d['kappa_max']:.4g} | {zero(d['kappa_ends'][1])} | "
                  f"{d['width']:.4g} |" for m, d in euler.items()]
    euler_volumes = [f"- {names[m]}: {d['volume']:.8g} mm³ measured from the faces, {d['exact']:.8g} mm³ exact "
                     f"(relative difference {relative(d['volume'], d['exact'])}); its rounds along the Euler corners "
                     f"are within {d['fit']:.2g} mm ({d['fit'] / d['size']:.1g} × its size) of the exact sweep."
                     for m, d in euler.items()]
    version = ".".join(FreeCAD.Version()[:3])
    text = [
        "# Rounded pads: PartDesign's fillet and the EulerPad",
        "",
        f"Generated by `scripts/solids_report.py` with FreeCAD {version}; do not edit by hand",
        "(`tests/report/test_solids_report.py` checks that it is current).",
        "",
        "A 40 × 30 mm rectangle with Euler Bézier corner fillets (setback 6 mm) is padded by 10 mm and its top",
        f"outline rounded with setback {SETBACK:g} mm: by PartDesign (Pad, then PartDesign Fillet of the top edges,",
        f"r = {SETBACK:g}) and by the EulerPad (`make_rounded_pad(outline, length=10, top=2)`, both sections).",
        "Every figure is measured on the solids' faces, not taken from their construction.",
        "",
        "## Curvature across the round",
        "",
        "The normal curvature across the round at the middle of the front side, from the wall to the top:",
        "",
        f"![curvature across the round]({CURVATURE_PNG})",
        "",
        "| solid | curvature at the wall (1/mm) | largest curvature | curvature at the top face | width across (mm) |",
        "|---|---|---|---|---|",
        f"| PartDesign fillet r = {SETBACK:g} | jumps from 0 to {pd['kappa_ends'][0]:.4g} | {pd['kappa_max']:.4g} | "
        f"jumps from {pd['kappa_ends'][1]:.4g} to 0 | {pd['width']:.4g} |",
        *euler_curv,
        "",
        "PartDesign's circular fillet jumps from 0 to 1/r at both of its boundaries; the Euler section starts",
        "and ends with zero curvature, as the wall and the top face have, and rises once to its largest value.",
        "",
        "## Continuity of every edge",
        "",
        "`edge_continuity` classes (normal angle ≤ 1e-7 rad for G1 and G2; G2 also needs every jump of the",
        "normal curvature times the solid's size ≤ 1e-5):",
        "",
        "| solid | faces | G2 edges | G1 edges | G0 edges | largest normal angle on G1/G2 edges (rad) "
        "| curvature jumps on G1 edges (1/mm) | curvature jump × size on G2 edges |",
        "|---|---|---|---|---|---|---|---|",
        row(f"PartDesign Pad + Fillet r = {SETBACK:g}", pd),
        *euler_rows,
        "",
        f"The PartDesign fillet's boundaries with the wall and the top face are G1 with the jump 1/r = {1 / SETBACK:g}",
        "mm⁻¹; its faces along the Euler corners are approximations, and their seams come out G1 with small jumps.",
        "Every edge of the EulerPad is G2 except its sharp bottom outline (G0: there is no bottom round).",
        "",
        "## Zebra stripes",
        "",
        "Reflection stripes (the workbench's zebra view) from the front, a little above. On the PartDesign",
        "fillet the stripes kink where the fillet meets the wall and the top face; on the EulerPad they bend",
        "smoothly from the wall over the round onto the top. Below, the continuity check of the same solids",
        "(green G2, orange G1, red G0).",
        "",
        "| PartDesign Pad + Fillet | EulerPad |",
        "|---|---|",
        f"| ![zebra PartDesign](screenshots/{SCREENSHOTS[0]}) | ![zebra EulerPad](screenshots/{SCREENSHOTS[1]}) |",
        f"| ![continuity PartDesign](screenshots/{SCREENSHOTS[2]}) | ![continuity EulerPad](screenshots/{SCREENSHOTS[3]}) |",
        "",
        "(The pictures are the screenshots of tests/gui/test_zebra.py: a 20 mm box with PartDesign fillets r = 3 on",
        "its top edges, and a 30 × 20 mm rounded rectangle padded by 12 mm, top round 3, bottom round 1.)",
        "",
        "## Volumes",
        "",
        f"- PartDesign Pad + Fillet r = {SETBACK:g}: {pd['volume']:.8g} mm³ measured from the faces.",
        *euler_volumes,
        "",
        "The Euler section removes less than the circular arc of the same setback (it keeps closer to the",
        "corner), so the EulerPad is the larger solid. OpenCASCADE's own `Shape.Volume` integrates every face with",
        "a fixed number of points whatever its knots, and is off by up to about 1e-4 of the volume on faces of",
        "many knot spans; `app.solid_measures.measured_volume` splits its Gauss-Legendre quadrature at the knots.",
        "",
    ]
    return "\n".join(text), euler_rows + euler_curv + euler_volumes


def draw(data, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    styles = {"PartDesign": dict(color="black", linewidth=2.2, label=f"PartDesign fillet r = {SETBACK:g}"),
              "Bezier": dict(color="#d0009a", linewidth=1.8, label="EulerPad, Euler Bézier section"),
              "BSpline": dict(color="#1f77b4", linewidth=1.8, linestyle="-.", label="EulerPad, Euler B-spline section")}
    for name, style in styles.items():
        d = data[name]
        arc = np.concatenate([[-0.5, 0.0], d["arc"], [d["arc"][-1], d["arc"][-1] + 0.5]])   # wall, round, top
        kappa = np.concatenate([[0.0, 0.0], d["kappa"], [0.0, 0.0]])
        ax.plot(arc, kappa, **style)
    ax.set_xlabel("arc length across the round, from the wall (mm)")
    ax.set_ylabel("normal curvature across (1/mm)")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def measure():
    doc, fillet, pads = build()
    try:
        data = {"PartDesign": figures(fillet.Shape)}
        for method, pad in pads.items():
            data[method] = figures(pad.Shape, pad.ExactVolume, pad.FitError)
        return data
    finally:
        FreeCAD.closeDocument(doc.Name)


def main():
    data = measure()
    text, _ = render(data)
    MARKDOWN.write_text(text, encoding="utf-8")
    draw(data, DOCS / CURVATURE_PNG)
    shots = ROOT / "out" / "gui-screenshots"
    for name in SCREENSHOTS:
        if (shots / name).is_file():
            shutil.copy(shots / name, DOCS / "screenshots" / name)
    print(f"solids_report: wrote {MARKDOWN} and {CURVATURE_PNG}")


if __name__ == "__main__":
    main()
