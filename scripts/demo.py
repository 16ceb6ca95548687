"""Round the built-in examples with both methods and print, per corner, the turning angle,
the degree chosen and the measured continuity at the fillet's joints."""
from __future__ import annotations

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from freecad_euler.core import fillet_polyline  # noqa: E402
from freecad_euler.core.curves.continuity import joints  # noqa: E402
from freecad_euler.examples import pentagram_outline, regular_polygon  # noqa: E402

EXAMPLES = [
    ("hexagon, fillets between edge trisection points", regular_polygon(6), 1.0 / 3.0),
    ("pentagram outline, fillets between edge midpoints", pentagram_outline(), 0.5),
]


def turning_angle(points: np.ndarray, v: int) -> float:
    a, b, c = points[v - 1], points[v], points[(v + 1) % len(points)]
    u, w = b - a, c - b
    return float(np.degrees(np.arctan2(u[0] * w[1] - u[1] * w[0], u @ w)))


def report(title: str, points: np.ndarray, fraction: float, method: str) -> None:
    result = fillet_polyline(points, closed=True, method=method, fraction=fraction)
    print(f"\n{title} -- {method}")
    print(f"{'corner':>6} {'turn (deg)':>11} {'degree':>6} {'n':>3} {'gap':>9} {'tangent (rad)':>13} {'|dk|*size':>10}")
    all_joints = joints(result.segments, closed=True)
    for v in sorted(result.column("degree")):
        size = result.corners[v].setback
        mine = [j for j in all_joints if v in (j.left.corner, j.right.corner)]
        gap = max(j.gap for j in mine)
        tangent = max(j.tangent for j in mine)
        jump = max(j.curvature for j in mine) * size
        print(
            f"{v:>6} {turning_angle(points, v):>11.3f} {result.corners[v].degree:>6} {result.corners[v].polygon_size:>3} "
            f"{gap:>9.1e} {tangent:>13.1e} {jump:>10.1e}"
        )


def main() -> None:
    for title, points, fraction in EXAMPLES:
        for method in ("bezier", "bspline"):
            report(title, points, fraction, method)


if __name__ == "__main__":
    main()
