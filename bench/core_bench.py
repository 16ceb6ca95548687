"""Core benchmarks: one corner from Python, and corners amortised over a 100 000-corner polyline."""
from __future__ import annotations

import timeit

import numpy as np

from freecad_euler.core import corner_fillet, fillet_polyline

CORNERS = 100_000


def random_polyline(m: int, seed: int = 1) -> np.ndarray:
    """Open 2D polyline with turning angles of 10 ... 150 deg (both signs), edges 1 ... 2."""
    rng = np.random.default_rng(seed)
    turn = rng.uniform(np.radians(10), np.radians(150), m) * rng.choice([-1, 1], m)
    heading = np.cumsum(turn)
    length = rng.uniform(1.0, 2.0, m)
    return np.cumsum(np.c_[length * np.cos(heading), length * np.sin(heading)], axis=0)


def best(function, number: int, repeat: int = 5) -> float:
    """Best mean time per call (s) over `repeat` runs of `number` calls."""
    return min(timeit.repeat(function, number=number, repeat=repeat)) / number


def rows() -> list[dict]:
    out = []
    for method in ("bezier", "bspline"):
        corner_fillet((0, 0), (1, 0), (1, 1), setback=0.5, method=method)
        one = best(lambda: corner_fillet((0, 0), (1, 0), (1, 1), setback=0.5, method=method), 2000)
        out.append(row(f"corner_fillet, one corner ({method})", one * 1e6, "us", 100.0))
    points = random_polyline(CORNERS + 2)
    for method in ("bezier", "bspline"):
        fillet_polyline(points, closed=False, fraction=0.4, method=method)
        solve = best(lambda: fillet_polyline(points, closed=False, fraction=0.4, method=method), 1, 3)
        out.append(row(f"fillet_polyline, per corner of {CORNERS} ({method})", solve / CORNERS * 1e6, "us", 2.0))
        result = fillet_polyline(points, closed=False, fraction=0.4, method=method)
        records = best(lambda: list(result.segments), 1, 3)
        out.append(row(f"  + reading every segment record ({method})", records / CORNERS * 1e6, "us", None))
    return out


def row(name: str, value: float, unit: str, target: float | None) -> dict:
    return {"benchmark": name, "value": value, "unit": unit, "target": target, "ok": None if target is None else value <= target}
