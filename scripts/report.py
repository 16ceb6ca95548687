"""Write docs/comparison.md and docs/comparison_*.png: arc vs clothoid vs Euler fillets.

Every number comes from freecad_euler.report.measures.comparison(), and those of the last
section (planar blends side by side) from docs/comparison_blend.json (scripts/blend_comparison.py,
`make report-blend`); this script only formats them and draws the pictures (matplotlib, Agg
backend; a report-only dependency).
Run: /usr/bin/python3 scripts/report.py  (or `make report`).
"""
from __future__ import annotations

import sys
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
for folder in (ROOT, ROOT / "scripts"):
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))

import blend_comparison  # noqa: E402

from freecad_euler.core import clothoid_corner  # noqa: E402
from freecad_euler.report.measures import (  # noqa: E402
    LARGER_N,
    REPORT_ANGLES,
    ComparisonRow,
    canonical_corner,
    comparison,
    curvature_profile,
)

DOCS = ROOT / "docs"
MARKDOWN = DOCS / "comparison.md"
CURVATURE_PNG = "comparison_curvature.png"
RATIOS_PNG = "comparison_ratios.png"
SHAPES_PNG = "comparison_shapes.png"
#: Angles (degrees) of the curvature and shape plots.
PLOT_ANGLES = (30.0, 90.0, 144.0)
SHAPE_ANGLES = (90.0, 144.0)
#: The angle the reading quotes first.
FOCUS = 90.0

Data = dict[float, list[ComparisonRow]]
#: Row order of compare_corner: arc, clothoid, Bézier minimal, Bézier larger n, B-spline minimal, larger n.
ARC, CLOTHOID, BEZIER_MIN, BEZIER_N, BSPLINE_MIN, BSPLINE_N = range(6)
EULER = (BEZIER_MIN, BEZIER_N, BSPLINE_MIN, BSPLINE_N)
NAMES = ("circular arc", "clothoid", "Euler Bézier, minimal n", f"Euler Bézier, n = {LARGER_N}",
         "Euler B-spline, minimal n", f"Euler B-spline, n = {LARGER_N}")
STYLES = (
    dict(color="black", linestyle="-", linewidth=2.2),
    dict(color="0.45", linestyle="--", linewidth=2.2),
    dict(color="#d0009a", linestyle="-", linewidth=1.6),
    dict(color="#7b2cbf", linestyle=":", linewidth=2.2),
    dict(color="#1f77b4", linestyle="-.", linewidth=1.6),
    dict(color="#2ca02c", linestyle=(0, (5, 1.5, 1, 1.5, 1, 1.5)), linewidth=1.6),
)


def num(x: float) -> str:
    """Five significant digits."""
    return f"{x:.5g}"


#: Printed bounds of rounding-level figures: fixed, well above what any numpy version
#: computes, so the text does not depend on the last bits of the arithmetic.
JUMP_BOUND = 1e-10
KAPPA_BOUND = 1e-11


def bound(x: float, limit: float) -> str:
    """limit, printed, for a rounding-level figure x that must stay below it."""
    if not x < limit:
        raise AssertionError(f"a rounding-level figure {x:g} is not below its printed bound {limit:g}")
    return f"{limit:g}"


def pct(x: float, ref: float) -> str:
    """Signed relative difference in percent."""
    return f"{100.0 * (x / ref - 1.0):+.2f} %"


def column(data: Data, row: int, name: str) -> np.ndarray:
    """One measure of one curve type over the angles, in angle order."""
    return np.array([getattr(rows[row].measures, name) for rows in data.values()])


def angle_list(angles: Iterable[float]) -> str:
    return ", ".join(f"{a:g}°" for a in angles) or "none"


def corner_table(rows: Sequence[ComparisonRow]) -> list[str]:
    """The per-angle table: one row per curve type."""
    lines = [
        "| curve | n | κmax | length | ∫κ² ds | ∫κ'² ds | deviation | extrema | jump at joints |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for row in rows:
        m = row.measures
        n = "—" if row.polygon_size is None else str(row.polygon_size)
        variation = num(m.curvature_variation) if m.is_g2 else "∞ (0 inside)"
        extrema = "0 (κ constant)" if row.kind == "arc" else str(m.extrema)
        jump = "0" if m.is_g2 else num(m.joint_jump)
        lines.append(f"| {row.label} | {n} | {num(m.kappa_max)} | {num(m.length)} | {num(m.bending_energy)} "
                     f"| {variation} | {num(m.deviation)} | {extrema} | {jump} |")
    return lines


def against_clothoid(data: Data, name: str, title: str) -> list[str]:
    """Summary over the angles: the arc, the clothoid, and each Euler curve relative to the clothoid."""
    header = "| angle | arc | clothoid | " + " | ".join(NAMES[i] for i in EULER) + " |"
    lines = [f"**{title}** (Euler curves: value, and difference from the clothoid)", "", header,
             "|---:|" + "---:|" * (2 + len(EULER))]
    for angle, rows in data.items():
        ref = getattr(rows[CLOTHOID].measures, name)
        cells = [num(getattr(rows[ARC].measures, name)), num(ref)]
        for i in EULER:
            value = getattr(rows[i].measures, name)
            cells.append(f"{num(value)} (n = {rows[i].polygon_size}, {pct(value, ref)})")
        lines.append(f"| {angle:g}° | " + " | ".join(cells) + " |")
    return lines


def largest_spread(data: Data, rows: Sequence[int], names: Sequence[str]) -> tuple[float, str, float]:
    """Largest |relative difference| from the clothoid over rows and measures: (value, measure, angle)."""
    angles = list(data)
    spreads = []
    for i in rows:
        for name in names:
            gap = np.abs(column(data, i, name) / column(data, CLOTHOID, name) - 1.0)
            spreads.append((float(gap.max()), name, angles[int(np.argmax(gap))]))
    return max(spreads)


def reading(data: Data) -> list[str]:
    """The plain-words reading, with the numbers (all from data)."""
    angles = np.array(list(data))
    focus = data[FOCUS]
    fm = [r.measures for r in focus]
    others = (CLOTHOID,) + EULER
    kappa_ratio = np.array([column(data, i, "kappa_max") / column(data, ARC, "kappa_max") for i in others])
    longer = all((column(data, i, "length") > column(data, ARC, "length")).all() for i in others)
    less_energy = {i: angles[column(data, i, "bending_energy") < column(data, ARC, "bending_energy")] for i in others}
    closer = all((column(data, i, "deviation") < column(data, ARC, "deviation")).all() for i in others)
    euler_jumps = max(float(column(data, i, "joint_jump").max()) for i in EULER)
    single = all((column(data, i, "extrema") == 1).all() for i in others)
    measures = ("kappa_max", "length", "bending_energy", "deviation", "variation_inside")
    bez_k = column(data, BEZIER_MIN, "kappa_max") / column(data, CLOTHOID, "kappa_max") - 1.0
    bsp_k = column(data, BSPLINE_MIN, "kappa_max") / column(data, CLOTHOID, "kappa_max") - 1.0
    bez_e = column(data, BEZIER_MIN, "bending_energy") / column(data, CLOTHOID, "bending_energy") - 1.0
    bsp_e = column(data, BSPLINE_MIN, "bending_energy") / column(data, CLOTHOID, "bending_energy") - 1.0
    bez_v = column(data, BEZIER_MIN, "variation_inside") / column(data, CLOTHOID, "variation_inside") - 1.0
    large, large_name, large_angle = largest_spread(data, (BEZIER_N, BSPLINE_N), measures)
    symbols = dict(kappa_max="κmax", length="length", bending_energy="∫κ² ds", deviation="deviation",
                   variation_inside="∫κ'² ds")
    arc_lowest = angles[np.all([column(data, ARC, "bending_energy") <= column(data, i, "bending_energy")
                                for i in others], axis=0)]

    out = ["## Reading the results", ""]
    out.append(
        f"**Where the Euler curves beat the arc: continuity.** The arc's curvature jumps from 0 to "
        f"1/R where it meets the straight edges (at {FOCUS:g}° and setback 1: a jump of "
        f"{num(fm[ARC].joint_jump)} at each end), so its ∫κ'² ds over the rounded path is infinite. "
        f"The clothoid and every Euler curve start and end with curvature 0 (every computed "
        f"jump of an Euler curve, at all angles, is below {bound(euler_jumps, JUMP_BOUND)}: rounding), and "
        + ("each has exactly one curvature extremum, on the bisector, at every angle."
           if single else "not all of them have a single curvature extremum (see the tables).")
    )
    out.append("")
    out.append(
        "**Where the arc beats them, at the same setback: smaller maximum curvature"
        + (", shorter" if longer else "")
        + ".** "
        f"The Euler curves and the clothoid reach {kappa_ratio.min():.2f}× to {kappa_ratio.max():.2f}× "
        f"the arc's κmax (at {FOCUS:g}°: arc {num(fm[ARC].kappa_max)}, clothoid {num(fm[CLOTHOID].kappa_max)}, "
        f"Euler Bézier n = {focus[BEZIER_MIN].polygon_size} {num(fm[BEZIER_MIN].kappa_max)}, Euler B-spline n = "
        f"{focus[BSPLINE_MIN].polygon_size} {num(fm[BSPLINE_MIN].kappa_max)}): a G2 fillet has to build its "
        f"curvature up from 0, so it peaks higher. "
        + (f"They are also longer at every angle (at {FOCUS:g}°: {num(fm[ARC].length)} for the arc, "
           f"{num(fm[CLOTHOID].length)} for the clothoid). " if longer else "")
        + f"To keep the arc's smallest radius, scale the setback by the κmax ratio: at {FOCUS:g}°, "
        f"{num(fm[BEZIER_MIN].kappa_max / fm[ARC].kappa_max)} for the minimal Euler Bézier."
    )
    out.append("")
    energy_text = "; ".join(
        f"{NAMES[i]}: {angle_list(less_energy[i])}" for i in others
    )
    out.append(
        f"**Bending energy ∫κ² ds.** The arc has the lowest energy of all six at "
        f"{len(arc_lowest)} of the {len(angles)} angles (at {FOCUS:g}°: {num(fm[ARC].bending_energy)} "
        f"against {num(fm[CLOTHOID].bending_energy)} for the clothoid). A G2 curve has less energy "
        f"than the arc at — {energy_text}."
    )
    out.append("")
    out.append(
        "**Deviation.** "
        + ("At every angle the G2 curves pass closer to the corner than the arc "
           if closer else "The G2 curves do not always pass closer to the corner than the arc ")
        + f"(at {FOCUS:g}°: {num(fm[ARC].deviation)} for the arc, {num(fm[CLOTHOID].deviation)} for the "
        f"clothoid, {num(fm[BEZIER_MIN].deviation)} for the minimal Euler Bézier): they cut less of "
        "the corner away for the same setback."
    )
    out.append("")
    out.append(
        f"**Against the exact clothoid.** At its minimal degree the Euler Bézier's κmax is "
        f"{100 * abs(bez_k).min():.1f} % to {100 * abs(bez_k).max():.1f} % "
        f"{'below' if (bez_k < 0).all() else 'away from'} the clothoid's, its bending energy "
        f"{100 * bez_e.min():+.2f} % to {100 * bez_e.max():+.2f} % and its ∫κ'² ds "
        f"{100 * bez_v.min():+.1f} % to {100 * bez_v.max():+.1f} % from the clothoid's (its curvature "
        f"is rounded off at the peak, see the plot); the Euler B-spline at its "
        f"minimal n has κmax {100 * bsp_k.min():+.1f} % to {100 * bsp_k.max():+.1f} % and bending "
        f"energy {100 * bsp_e.min():+.2f} % to {100 * bsp_e.max():+.2f} % from the clothoid. At n = "
        f"{LARGER_N} both sit within {100 * large:.2f} % of the clothoid on κmax, length, ∫κ² ds, "
        f"∫κ'² ds and deviation at every angle (the largest gap: {symbols[large_name]} at "
        f"{large_angle:g}°): they converge to it as n grows, while staying "
        f"polynomial curves that every CAD kernel reads exactly."
    )
    return out


def markdown(data: Data, blends: dict | None = None) -> str:
    """The whole of docs/comparison.md; blends: the blend comparison's data (default: read
    from its data file)."""
    euler = [r for rows in data.values() for r in rows if r.kind in ("bezier", "bspline")]
    kappa_error = max(abs(r.measures.kappa_max / r.closed_form_kappa - 1.0) for r in euler)
    out = [
        "# Fillet comparison: circular arc, clothoid, Euler Bézier, Euler B-spline",
        "",
        "Generated by `make report` (`scripts/report.py`) from `freecad_euler.report.measures.comparison()`;",
        "do not edit by hand.",
        "",
        "Each corner turns by the angle α between two straight edges and is rounded at setback",
        "L_S = 1 (the fillet starts and ends at distance 1 from the corner B). The curve types:",
        "",
        "- **circular arc** — radius R = L_S / tan(α/2); tangent-continuous (G1) only; closed form.",
        "- **clothoid** — the exact symmetric pair of Euler spirals, κ(s) = c·s up to the bisector;",
        "  closed form in Fresnel integrals (`freecad_euler/core/curves/clothoid.py`).",
        "- **Euler Bézier** — two mirrored Euler Bézier halves, at the smallest degree whose curvature",
        f"  is monotone (Algorithm 1) and at degree {LARGER_N}.",
        "- **Euler B-spline** — one uniform cubic B-spline on the mirrored Euler polygon, at the",
        f"  smallest n whose curvature is monotone and at n = {LARGER_N}.",
        "",
        "Columns: κmax, the largest curvature (1 / smallest radius); the arc length; the bending",
        "energy ∫κ² ds; the curvature variation ∫κ'² ds (κ' = dκ/ds) over the rounded path — infinite",
        "where κ jumps at a joint, the arc's value inside itself is 0; the deviation, the distance",
        "from the corner B to the curve; the number of strict curvature extrema; the curvature jump",
        "where the fillet meets the straight edges (0: G2). The Euler curves are measured on their",
        "Bézier / B-spline segments (Gauss–Legendre quadrature, sampled extrema, Newton for the",
        f"deviation); their sampled κmax agrees with the closed form to a relative {bound(kappa_error, KAPPA_BOUND)}.",
        "κ' itself jumps where the two Bézier halves meet and at the B-spline's knots (κ stays",
        "continuous there), so ∫κ'² ds is integrated piece by piece between those joints; the",
        "clothoid's κ' is ±c, its ∫κ'² ds = 2c²·s₁ in closed form.",
        "",
    ]
    out += reading(data)
    out += ["", "## Curvature along the fillet", "",
            f"![curvature versus arc length]({CURVATURE_PNG})", "",
            f"Curvature against arc length measured from the bisector, at {angle_list(PLOT_ANGLES)}; the",
            "straight edges (κ = 0) continue on both sides. The arc's plateau and its jumps at the joints",
            "are the G1 defect; the clothoid is the straight-sided tent, and the Euler curves follow it.",
            "", f"![ratios to the clothoid]({RATIOS_PNG})", "",
            "κmax and ∫κ² ds of each curve divided by the clothoid's, against the turning angle.",
            "", f"![shapes]({SHAPES_PNG})", "",
            f"The fillets themselves at {angle_list(SHAPE_ANGLES)} (setback 1; the thin lines are the edges).",
            "", "## Summary against the clothoid", ""]
    out += against_clothoid(data, "kappa_max", "Maximum curvature κmax")
    out += [""]
    out += against_clothoid(data, "bending_energy", "Bending energy ∫κ² ds")
    out += ["", "## Every corner", ""]
    for angle, rows in data.items():
        out += [f"### α = {angle:g}°", ""] + corner_table(rows) + [""]
    out += blend_comparison.section(blend_comparison.load() if blends is None else blends)
    return "\n".join(out)


def finish(fig, axes, path: Path) -> None:
    """One legend below the panels (from the first panel), then save and close."""
    import matplotlib.pyplot as plt

    handles, labels = np.atleast_1d(axes)[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=9, frameon=False)
    fig.tight_layout(rect=(0.0, 0.12, 1.0, 1.0))
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_curvature(data: Data, path: Path) -> None:
    """Curvature versus arc length from the bisector, one panel per angle, all curve types."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(PLOT_ANGLES), figsize=(5.4 * len(PLOT_ANGLES), 5.0))
    for ax, angle in zip(np.atleast_1d(axes), PLOT_ANGLES):
        rows = data[angle]
        pair = clothoid_corner(np.radians(angle), 1.0)
        reach = 0.6 * max(r.measures.length for r in rows)
        profiles: list[tuple[np.ndarray, np.ndarray]] = []
        arc = rows[ARC].measures
        half = 0.5 * arc.length
        profiles.append((np.array([-half, -half, half, half]), np.full(4, arc.kappa_max) * [0, 1, 1, 0]))
        s = np.linspace(0.0, pair.length, 401)
        profiles.append((s - 0.5 * pair.length, pair.curvature(s)))
        for i in EULER:
            s, kappa = curvature_profile(rows[i].segments)
            profiles.append((s - 0.5 * s[-1], np.abs(kappa)))
        for i, (s, kappa) in enumerate(profiles):
            s = np.concatenate([[-reach], s, [reach]])
            kappa = np.concatenate([[0.0], kappa, [0.0]])
            ax.plot(s, kappa, label=NAMES[i], **STYLES[i])
        ax.set_title(f"corner turning {angle:g}°, setback 1 (minimal n: Bézier {rows[BEZIER_MIN].polygon_size}, "
                     f"B-spline {rows[BSPLINE_MIN].polygon_size})", fontsize=10)
        ax.set_xlabel("arc length from the bisector, s")
        ax.set_ylabel("curvature κ")
        ax.set_xlim(-reach, reach)
        ax.set_ylim(bottom=0.0)
        ax.grid(alpha=0.3)
    finish(fig, axes, path)


def plot_ratios(data: Data, path: Path) -> None:
    """kappa_max and bending energy relative to the clothoid, against the angle."""
    import matplotlib.pyplot as plt

    angles = np.array(list(data))
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.0))
    for ax, name, title in zip(axes, ("kappa_max", "bending_energy"), ("κmax", "∫κ² ds")):
        ref = column(data, CLOTHOID, name)
        for i in (ARC, CLOTHOID) + EULER:
            ax.plot(angles, column(data, i, name) / ref, marker="o", markersize=3, label=NAMES[i], **STYLES[i])
        ax.set_xlabel("turning angle α (degrees)")
        ax.set_ylabel(f"{title} / clothoid's {title}")
        ax.set_title(f"{title} relative to the clothoid, setback 1")
        ax.grid(alpha=0.3)
    finish(fig, axes, path)


def arc_points(alpha: float, setback: float, count: int = 200) -> np.ndarray:
    """The arc fillet of the canonical corner (B at the origin, incoming edge along +x)."""
    radius = setback / np.tan(0.5 * alpha)
    phi = np.linspace(-0.5 * np.pi, -0.5 * np.pi + alpha, count)
    return np.stack([-setback + radius * np.cos(phi), radius + radius * np.sin(phi)], axis=-1)


def plot_shapes(data: Data, path: Path) -> None:
    """The fillets of a few corners in one frame each."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(SHAPE_ANGLES), figsize=(5.5 * len(SHAPE_ANGLES), 5.6))
    for ax, angle in zip(np.atleast_1d(axes), SHAPE_ANGLES):
        alpha = np.radians(angle)
        a, b, c = canonical_corner(alpha)
        edges = np.array([0.75 * a, b, 0.75 * c])
        ax.plot(edges[:, 0], edges[:, 1], color="0.6", linewidth=0.8)
        pair = clothoid_corner(alpha, 1.0)
        closed_forms = (arc_points(alpha, 1.0), pair.points(np.linspace(0.0, pair.length, 400)) - [1.0, 0.0])
        for i, xy in zip((ARC, CLOTHOID), closed_forms):
            ax.plot(xy[:, 0], xy[:, 1], label=NAMES[i], **STYLES[i])
        for i in EULER:
            segments = data[angle][i].segments
            xy = np.concatenate([seg.points(seg.parameters(200)) for seg in segments])
            ax.plot(xy[:, 0], xy[:, 1], label=NAMES[i], **STYLES[i])
        ax.plot(*b, marker="+", color="black", markersize=10)
        ax.set_aspect("equal")
        ax.set_title(f"corner turning {angle:g}°, setback 1")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.grid(alpha=0.3)
    finish(fig, axes, path)


def main() -> None:
    import matplotlib

    matplotlib.use("Agg")
    data = comparison(REPORT_ANGLES)
    blends = blend_comparison.load()
    DOCS.mkdir(exist_ok=True)
    MARKDOWN.write_text(markdown(data, blends) + "\n", encoding="utf-8")
    pictures = {CURVATURE_PNG: plot_curvature, RATIOS_PNG: plot_ratios, SHAPES_PNG: plot_shapes}
    for name, plot in pictures.items():
        plot(data, DOCS / name)
    blend_comparison.plot(blends, DOCS / blend_comparison.PICTURE)
    print(f"report: wrote {MARKDOWN.relative_to(ROOT)}, {', '.join(pictures)} and {blend_comparison.PICTURE}")


if __name__ == "__main__":
    main()
