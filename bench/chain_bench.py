"""Chain benchmarks: a fillet next to an arc (curved_corner), and a chain of lines and arcs."""
from __future__ import annotations

import numpy as np

from core_bench import best, row
from freecad_euler.core import CircularArc, fillet_path
from freecad_euler.core.fillets.curved_corner import curved_corner


def line_then_arc(radius: float) -> tuple:
    """A line along +x into the corner at the origin, an arc of radius ``radius`` leaving upwards,
    the fillet's ends 1 from the corner along both."""
    arc = CircularArc((-radius, 0.0), radius, 0.0, np.pi / 2)
    pe, te, ke = arc.frame(1.0)
    return (np.array([-1.0, 0.0]), np.array([1.0, 0.0]), 0.0, pe, te, ke)


def rows() -> list[dict]:
    out = []
    for radius in (5.0, 2.0):
        data = line_then_arc(radius)
        n = curved_corner(*data).polygon_size
        one = best(lambda: curved_corner(*data), 3, 3)
        out.append(row(f"curved_corner, line-arc at 90 deg, radius {radius:g} (n = {n})", one * 1e3, "ms", 100.0))
    points = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 5.0], [0.0, 5.0]])
    curves = {2: CircularArc((5.0, 0.0), np.hypot(5.0, 5.0), np.pi / 4, np.pi / 2)}
    chain = best(lambda: fillet_path(points, curves, closed=True, setback=1.0), 3, 3)
    out.append(row("fillet_path, arched window (2 line-line, 2 line-arc corners)", chain * 1e3, "ms", 200.0))
    return out
