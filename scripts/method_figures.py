"""Write the figures of docs/method.md from the core itself:

- docs/method_bezier.png: a corner's Euler polygon with its Bézier half (eqs. 2-6) and the
  mirrored second half;
- docs/method_bspline.png: the same corner with the Euler B-spline (eqs. 7-16);
- docs/method_curvature.png: the curvature along both fillets, and the circular arc's.
"""
from __future__ import annotations

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from freecad_euler.core import corner_fillet  # noqa: E402
from freecad_euler.report.measures import curvature_profile  # noqa: E402

DOCS = os.path.join(ROOT, "docs")
TURN = np.radians(100.0)
A, B = np.array([-2.0, 0.0]), np.array([0.0, 0.0])
C = 2.0 * np.array([np.cos(TURN), np.sin(TURN)])
SETBACK = 1.5


def corner_axes(title: str):
    figure, ax = plt.subplots(figsize=(8.0, 4.6))
    ax.plot(*np.array([A, B, C]).T, color="0.6", lw=1.0, label="corner A-B-C")
    bisector = C / np.linalg.norm(C) + A / np.linalg.norm(A)  # inwards, between BA and BC
    ax.plot(*np.array([B, B + 0.9 * bisector / np.linalg.norm(bisector)]).T, color="0.6", lw=0.8, ls=":",
            label="bisector")
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=10)
    return figure, ax


def draw_curves(ax, segments, colour):
    for k, segment in enumerate(segments):
        points = segment.points(segment.parameters(200))
        ax.plot(*points.T, color=colour, lw=2.0, label="fillet" if k == 0 else None)


def mark_points(ax, fillet) -> None:
    for point, text in ((fillet.start, "P_S"), (fillet.apex, "P_E"), (B, "B")):
        ax.annotate(text, point, textcoords="offset points", xytext=(6, -12), fontsize=9)


def finish(figure, ax, name: str) -> None:
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    figure.tight_layout()
    figure.savefig(os.path.join(DOCS, name), dpi=110)
    plt.close(figure)


def bezier_figure() -> None:
    fillet = corner_fillet(A, B, C, method="bezier", setback=SETBACK)
    n = fillet.polygon_size
    figure, ax = corner_axes(f"Euler Bézier, turning 100°, n = {n}: two mirrored degree-{n} halves")
    first, second = fillet.segments
    ax.plot(*first.poles.T, "o-", color="tab:blue", ms=4, lw=0.8, label="Euler polygon P0 … Pn (first half)")
    ax.plot(*second.poles.T, "o--", color="tab:cyan", ms=4, lw=0.8, label="mirror image (second half)")
    draw_curves(ax, fillet.segments, "tab:red")
    mark_points(ax, fillet)
    finish(figure, ax, "method_bezier.png")


def bspline_figure() -> None:
    fillet = corner_fillet(A, B, C, method="bspline", setback=SETBACK)
    n = fillet.polygon_size
    (segment,) = fillet.segments
    figure, ax = corner_axes(f"Euler B-spline, turning 100°, n = {n}: one cubic on 2n - 1 = {2 * n - 1} poles")
    ax.plot(*segment.poles.T, "s-", color="tab:green", ms=4, lw=0.8, label="clamped poles")
    draw_curves(ax, fillet.segments, "tab:red")
    mark_points(ax, fillet)
    finish(figure, ax, "method_bspline.png")


def curvature_figure() -> None:
    figure, ax = plt.subplots(figsize=(6.0, 3.4))
    radius = SETBACK / np.tan(TURN / 2)
    arc_length = radius * TURN
    ax.plot([0, 0, arc_length, arc_length], [0, 1 / radius, 1 / radius, 0], color="0.5", lw=1.2,
            label="circular arc (G1: jumps at the ends)")
    for method, colour in (("bezier", "tab:blue"), ("bspline", "tab:green")):
        fillet = corner_fillet(A, B, C, method=method, setback=SETBACK)
        s, kappa = curvature_profile(fillet.segments)
        label = f"Euler {'Bézier' if method == 'bezier' else 'B-spline'}, n = {fillet.polygon_size}"
        ax.plot(s, np.abs(kappa), color=colour, lw=1.8, label=label)
    ax.set_xlabel("arc length s from P_S")
    ax.set_ylabel("|κ|")
    ax.set_title("Curvature along the fillets of the 100° corner, setback 1.5", fontsize=10)
    ax.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(os.path.join(DOCS, "method_curvature.png"), dpi=110)
    plt.close(figure)


def main() -> None:
    os.makedirs(DOCS, exist_ok=True)
    bezier_figure()
    bspline_figure()
    curvature_figure()


if __name__ == "__main__":
    main()
