"""Write docs/blend_table.md: how often the space blend is solved, and with which degree.

Table 1, over a grid of elevation angles gamma and turning angles Theta: the chord is
P_S = 0, P_E = (1, 0, 0); in the middle plane (z = 0) T_S and T_E make the angles
-Theta/2 + delta and Theta/2 + delta with the chord, delta in ASYMMETRY (delta = 0: the
symmetric, arc-like case); T_S rises and T_E falls by gamma.  A cell gives the share of the
delta samples solved within max_polygon_size 20, the median Euler polygon size n of those and,
marked "+k", how many of them are k Euler pieces joined G2.
Table 2: random G1 data (tangents uniform on the circle / sphere, seeded), both methods, 2D
(hermite_2d) and 3D (blend_3d): share solved, median n, how many blends are one Euler curve,
two, three or more pieces, how many of each split kind, largest end-point and end-tangent
errors.  The slowest solve of each row is printed on stderr (it depends on the machine, so it
is not in the table).

Run: /usr/bin/python3 scripts/blend_table.py
"""
from __future__ import annotations

import os
import sys
import time
from collections import Counter

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from freecad_euler.core import EulerFilletError, blend_3d, hermite_2d  # noqa: E402
from freecad_euler.core.blends.records import Kind  # noqa: E402

ELEVATIONS = (0, 10, 20, 30, 45, 60, 75)
TURNINGS = (15, 30, 60, 90, 120, 150, 180)
ASYMMETRY = np.linspace(-40.0, 40.0, 9)
RANDOM_CASES = 200
METHODS = (("bezier", "Bézier"), ("bspline", "B-spline"))
OUTPUT = os.path.join(ROOT, "docs", "blend_table.md")
KIND_NAMES = {
    Kind.SINGLE: "one Euler curve",
    Kind.CORNER: "two halves meeting at the curvature extremum (corner split)",
    Kind.JOINT: "two halves meeting at zero curvature (joint split)",
    Kind.SPIRALS: "two Euler spirals joined G2 (spiral split)",
    Kind.CHAIN: "a chain of Euler pieces with one turning-angle sequence (chain split)",
}
#: Piece-count columns: 1, 2, 3 and PIECE_COLUMNS or more.
PIECE_COLUMNS = 4


def tangents(gamma: float, a_s: float, a_e: float) -> tuple[np.ndarray, np.ndarray]:
    g, s, e = np.radians([gamma, a_s, a_e])
    ts = np.array([np.cos(g) * np.cos(s), np.cos(g) * np.sin(s), np.sin(g)])
    te = np.array([np.cos(g) * np.cos(e), np.cos(g) * np.sin(e), -np.sin(g)])
    return ts, te


def multi(counts: Counter) -> str:
    """' (+k: m, ...)' for the m blends of k > 1 pieces, or ''."""
    parts = [f"+{k}: {counts[k]}" for k in sorted(counts) if k > 1]
    return f" ({', '.join(parts)})" if parts else ""


def cell(method: str, gamma: float, turning: float) -> str:
    ns, split = [], Counter()
    for delta in ASYMMETRY:
        ts, te = tangents(gamma, -turning / 2 + delta, turning / 2 + delta)
        try:
            blend = blend_3d([0, 0, 0], ts, [1, 0, 0], te, method=method)
        except EulerFilletError:
            continue
        ns.append(blend.polygon_size)
        split[len(blend.segments)] += 1
    share = len(ns) / len(ASYMMETRY)
    return f"{share:.0%}" + (f" / {int(np.median(ns))}" if ns else "") + multi(split)


def grid_table(method: str, label: str) -> list[str]:
    head = "| γ \\ Θ | " + " | ".join(f"{t}°" for t in TURNINGS) + " |"
    lines = [f"**{label}** (share solved / median n)", "", head, "|" + "---|" * (len(TURNINGS) + 1)]
    for gamma in ELEVATIONS:
        lines.append(f"| {gamma}° | " + " | ".join(cell(method, gamma, t) for t in TURNINGS) + " |")
    return lines + [""]


def angle(u: np.ndarray, v: np.ndarray) -> float:
    if len(u) == 2:
        return abs(float(np.arctan2(u[0] * v[1] - u[1] * v[0], u @ v)))
    return float(np.arctan2(np.linalg.norm(np.cross(u, v)), u @ v))


def random_row(method: str, label: str, dim: int) -> str:
    rng = np.random.default_rng(2026 + dim)
    solver = hermite_2d if dim == 2 else blend_3d
    solved, end_error, tangent_error, ns, kinds, counts, slowest = 0, 0.0, 0.0, [], Counter(), Counter(), 0.0
    for _ in range(RANDOM_CASES):
        ps, pe = rng.normal(size=(2, dim))
        ts, te = rng.normal(size=(2, dim))
        ts, te = ts / np.linalg.norm(ts), te / np.linalg.norm(te)
        start = time.perf_counter()
        try:
            blend = solver(ps, ts, pe, te, method=method)
        except EulerFilletError:
            continue
        slowest = max(slowest, time.perf_counter() - start)
        solved += 1
        ns.append(blend.polygon_size)
        kinds[blend.kind] += 1
        counts[min(len(blend.segments), PIECE_COLUMNS)] += 1
        first, last = blend.segments[0], blend.segments[-1]
        p0, d0 = first.derivatives([first.domain[0]], 1)
        p1, d1 = last.derivatives([last.domain[1]], 1)
        chord = np.linalg.norm(pe - ps)
        end_error = max(end_error, np.linalg.norm(p0[0] - ps) / chord, np.linalg.norm(p1[0] - pe) / chord)
        tangent_error = max(tangent_error, angle(d0[0], ts), angle(d1[0], te))
    print(f"{dim}D {label}: slowest solve {slowest:.2f} s", file=sys.stderr)
    splits = " / ".join(str(kinds[kind]) for kind in Kind)
    pieces = " | ".join(str(counts[k]) for k in range(1, PIECE_COLUMNS + 1))
    return (f"| {dim}D | {label} | {solved / RANDOM_CASES:.1%} | {int(np.median(ns)) if ns else '-'} | {pieces} | "
            f"{splits} | {below(end_error, END_BOUND)} | {below(tangent_error, TANGENT_BOUND)} |")


#: Printed bounds of the rounding-level errors: fixed, well above what any numpy version
#: computes, so the table does not depend on the last bits of the arithmetic.
END_BOUND = 1e-12
TANGENT_BOUND = 1e-10


def below(x: float, limit: float) -> str:
    """'0' for an exact 0, else '< limit' for a rounding-level error that must stay below it."""
    if not x < limit:
        raise AssertionError(f"a rounding-level error {x:g} is not below its printed bound {limit:g}")
    return "0" if x == 0.0 else f"< {limit:g}"


def main() -> None:
    lines = [
        "<!-- generated by scripts/blend_table.py; do not edit -->",
        "## Space blends: share solved and degree needed",
        "",
        "Chord P_S P_E of unit length; in the middle plane T_S and T_E make the angles "
        "-Θ/2 + δ and Θ/2 + δ with the chord, δ = -40° ... 40° in 9 steps (δ = 0 is the "
        "symmetric, arc-like case); T_S rises and T_E falls by the elevation γ. Each cell: the "
        "share of the 9 cases solved within max_polygon_size 20, the median Euler polygon size n "
        "(of the largest piece) and, as \"+k: m\", how many of them are k Euler pieces joined G2.",
        "",
    ]
    for method, label in METHODS:
        lines += grid_table(method, label)
    lines += [
        f"### Random G1 data ({RANDOM_CASES} cases each, tangents uniform on the circle / sphere)",
        "",
        "Pieces: how many blends are one Euler curve, two, three, four or more Euler pieces joined G2. "
        "Splits: how many blends are " + " / ".join(KIND_NAMES[kind] for kind in Kind) + ".",
        "",
        "| data | method | solved | median n | one piece | two pieces | three pieces | four or more | splits | "
        "max end error / chord | max tangent error (rad) |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for dim in (2, 3):
        lines += [random_row(method, label, dim) for method, label in METHODS]
    os.makedirs(os.path.dirname(OUTPUT), exist_ok=True)
    with open(OUTPUT, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
