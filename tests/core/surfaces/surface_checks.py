"""Outlines and independent measures for the swept-surface tests: the exact round (method eq. 33 of
``sweep``) evaluated directly, normal curvatures of a patch, and a pad's volume by the
divergence theorem over its faces (independent of the Pappus-Guldin formula, eq. 42)."""
import math

import numpy as np

from freecad_euler.core import fillet_polyline
from freecad_euler.core.surfaces.outline import arc_edges, line_edge, oriented, outline_loop, segment_edges

GAUSS = np.polynomial.legendre.leggauss(16)


def rounded_rectangle(method, width=40.0, height=30.0, setback=6.0):
    """The rectangle's loop with Euler-filleted corners (lines and fillet curves)."""
    points = np.array([[0.0, 0.0], [width, 0.0], [width, height], [0.0, height]])
    result = fillet_polyline(points, closed=True, setback=setback, method=method)
    return outline_loop(oriented(segment_edges(result.segments, "Edge"), True), "rectangle")


def stadium(length=30.0, radius=8.0, outer=True, center=(0.0, 0.0)):
    """A line-arc slot: two lines, two half circles (G1 at the four seams)."""
    cx, cy = center
    edges = [line_edge((cx, cy - radius), (cx + length, cy - radius), "Edge1"),
             *arc_edges((cx + length, cy), radius, -0.5 * math.pi, math.pi, "Edge2"),
             line_edge((cx + length, cy + radius), (cx, cy + radius), "Edge3"),
             *arc_edges((cx, cy), radius, 0.5 * math.pi, math.pi, "Edge4")]
    return outline_loop(oriented(edges, outer), "slot")


def circle(center, radius, outer):
    edges = arc_edges(center, radius, 0.0, 2 * math.pi, "Edge1")
    return outline_loop(oriented(edges, outer), "circle")


def gauss_grid(lo, hi, breaks, count=1):
    """Gauss-Legendre nodes and weights on [lo, hi], count sub-pieces per piece of breaks."""
    edges = np.unique(np.concatenate([np.linspace(a, b, count + 1) for a, b in zip(breaks[:-1], breaks[1:])]))
    edges = edges[(edges >= lo) & (edges <= hi)]
    a, b = edges[:-1, None], edges[1:, None]
    return ((0.5 * (a + b) + 0.5 * (b - a) * GAUSS[0]).ravel(), (0.5 * (b - a) * GAUSS[1]).ravel())


def curve_area(curve):
    """1/2 int (x y' - y x') of a (3D) spline's xy projection, by Gauss-Legendre."""
    t, w = gauss_grid(*curve.domain, curve.breaks)
    p, d = curve.derivatives(t, 1)
    return 0.5 * float(np.sum(w * (p[:, 0] * d[:, 1] - p[:, 1] * d[:, 0])))


def patch_z_flux(patch):
    """int int z (S_u x S_s)_z du ds over a patch."""
    (ulo, uhi), (slo, shi) = patch.domain
    tu, wu = gauss_grid(ulo, uhi, np.unique(patch.knots_u))
    ts, ws = gauss_grid(slo, shi, np.unique(patch.knots_s))
    d = patch.derivatives(tu, ts, grid=True)
    flux = d["S"][:, 2] * (d["Su"][:, 0] * d["Ss"][:, 1] - d["Su"][:, 1] * d["Ss"][:, 0])
    return float(np.sum(np.outer(wu, ws).ravel() * flux))


def divergence_volume(pad):
    """V = closed integral of z n_z dA: the top cap (z = L, n_z = 1), the rounds (walls and the
    bottom cap contribute nothing); a top round's outward normal is S_u x S_s, a bottom
    round's -(S_u x S_s) (u along the loop, s from the wall to the cap)."""
    top_area = sum(curve_area(c) for row in pad.top.caps for c in row)
    volume = pad.length * top_area
    for side, sign in ((pad.top, 1.0), (pad.bottom, -1.0)):
        for row in side.rounds:
            volume += sign * sum(patch_z_flux(p) for p in row if p is not None)
    return volume


def exact_round_points(edge, section, corner, sense, u, s):
    """S(u, s) = P(u) + d(s) N(u) + z(s) z evaluated from the edge's own frames (eq. 32)."""
    p, n, _ = edge.frames(u)
    d, e = section.curve.points(s).T
    return np.column_stack([p + d[:, None] * n, corner + sense * e])


def normal_and_form(patch, u, s):
    """Unit normal n = S_u x S_s / |.| and the normal curvatures (L, M, N) / first form at (u, s):
    returns n, first form (E, F, G), second form (L, M, N)."""
    d = patch.derivatives(u, s)
    n = np.cross(d["Su"], d["Ss"])
    n /= np.linalg.norm(n, axis=1)[:, None]
    first = [np.sum(d[a] * d[b], axis=1) for a, b in (("Su", "Su"), ("Su", "Ss"), ("Ss", "Ss"))]
    second = [np.sum(d[k] * n, axis=1) for k in ("Suu", "Sus", "Sss")]
    return n, d, first, second


def normal_curvature(first, second, a, b):
    """kappa_n in the direction a S_u + b S_s."""
    e, f, g = first
    l, m, n = second
    return (a * a * l + 2 * a * b * m + b * b * n) / (a * a * e + 2 * a * b * f + b * b * g)
