"""The corner patch where three rounds meet at a box corner: three tensor-product B-spline quads,
G2 to the three rounds and G2 to each other, exactly (to rounding) by construction.

**The hole.**  In the corner's frame the vertex is the origin, the three edges run along +x, +y, +z
and the material fills the positive octant.  Each edge is rounded with the same symmetric section
of setback s (``dihedral``, the wedge of pi / 2), and each round ends on the plane normal to its
edge at distance s (``edge_round``, E1): the x-round's end curve C_x lies in x = s and runs from
P_xy = (s, s, 0) on the face z = 0 to P_zx = (s, 0, s) on y = 0; C_y, C_z likewise.  These three
curves bound the hole; its corners are flat points of both rounds there.  The corner is symmetric
under the mirrors x <-> y, y <-> z, z <-> x and the turn rho (x, y, z) -> (z, x, y).

**Three quads.**  Each curve is cut at its middle M (the section's joint, on a mirror plane) and the
hole into three quads meeting at Q on the axis x = y = z.  The quad Phi(u, w) at P_xy has the sides
w = 0: A, the half of C_x from P_xy to M_x; u = 0: B = sigma A (sigma the mirror x <-> y), the half
of C_y; u = 1: gamma, a curve from M_x to Q in the mirror plane y = z; w = 1: sigma gamma, in x = z.
Its poles P_ij are sigma-symmetric (P_ji = sigma P_ij); the other quads are its turns rho Phi,
rho^2 Phi.

* **G2 to the rounds.**  The rows j = 0, 1, 2 are P_ij = A_i - h_j e_x with h_j = (P_xy - B_j) . e_x
  (B's first three poles lie on the line P_xy - h e_x: the section's zero end curvature).  So
  Phi(u, w) = A(u) - h(w) e_x + O(w^3): across w = 0 the quad has the 2-jet of the x-round, the
  extrusion of C_x along x, whatever the rest.  Its columns i = 0, 1, 2 are likewise the y-round's
  (P_ij = B_j - k_i e_y); the two agree on the 3 x 3 corner block (k = h by the symmetry).
* **G2 to the next quads.**  The quad at P_zx is the mirror image of this one in y = z.  A surface
  and its mirror image join G2 along the mirror plane as soon as the surface's normal lies in the
  plane along the curve: then both tangent planes are the same, the normal's derivative along the
  curve stays in the plane, so the mixed form II(t, c) is 0 on both sides, and II(t, t), II(c, c)
  are mirror-equal.  The normal lies in the plane y = z (normal n_1 = (0, 1, -1) / sqrt 2) where
  Phi_u(1, w) = lambda(w) n_1 + mu(w) gamma'(w), linear in the poles of column m - 1 once gamma is
  chosen.  Near M_x the rows 0-2 fix Phi_u(1, w) along n_1 (A's tangent at its middle is normal to
  the mirror), so mu = O((w - w_0)^3); at Q, Phi_u(1, w_1) is the tangent of the side w = 1, 120 deg
  from gamma's, so mu(w_1) != 0.  Hence mu(w) = mu_3 (w - w_0)^3 and gamma a single quintic
  polynomial: mu gamma' is then of degree 7, in the quad's space at degree 7, and mu_3 (with
  lambda(w_1)) follows from the corner Q.  The tangent plane at Q is normal to the axis (gamma and
  sigma gamma arrive normal to it), so the three quads share it.
* **gamma** is the quintic Hermite curve from M_x with the 2-jet the rows fix (along -x, no
  curvature) to Q with the tangent normal to the axis and the curvature of the Euler Bézier half
  that leaves M_x along -x and meets the axis at right angles (the half of the 2D corner fillet at
  the corner where the line from M_x meets the axis), and Q, the curvature and the end speed its.
* The remaining poles (the inner block and lambda's inner coefficients) minimise the thin-plate
  energy int int |Phi_uu|^2 + 2 |Phi_uw|^2 + |Phi_ww|^2 du dw under the symmetry.

**Volume.**  Within the cube [0, s]^3 the solid is bounded by the three quads and the planes x = s,
y = s, z = s, on each of which it covers the square minus the section's region R.  By the divergence
theorem with the field X / 3 its volume is V_in = s (s^2 - A) + 1/3 int_patch X . n_out dA (n_out
towards the vertex); the integrand X . (Phi_u x Phi_w) is a polynomial, integrated exactly by
Gauss-Legendre.  The corner removes s^3 - V_in.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..curves.bezier import bernstein_basis
from ..curves.bspline import bspline_basis
from ..errors import InputError, NoSolutionError
from ..fillets.corner import corner_fillet
from ..methods import BEZIER
from .dihedral import DihedralSection
from .splines import Patch, Spline, basis_derivatives, elevated, gauss_legendre

FloatArray = NDArray[np.float64]

#: The quads' degree in both directions (gamma is a quintic, mu a cubic: 5 - 1 + 3 = 7).
DEGREE = 7
SQRT2, SQRT3, SQRT6 = math.sqrt(2.0), math.sqrt(3.0), math.sqrt(6.0)
#: The mirror plane y = z (normal), the axis, gamma's tangent and normal at Q.
N1 = np.array([0.0, 1.0, -1.0]) / SQRT2
AXIS = np.ones(3) / SQRT3
T_Q = np.array([-2.0, 1.0, 1.0]) / SQRT6
#: The turn rho (x, y, z) -> (z, x, y) and the mirror sigma (x <-> y) as index maps.
TURN = [2, 0, 1]
MIRROR = [1, 0, 2]


@dataclass(slots=True, eq=False)
class CornerPatch:
    """The three quads of a box corner in its frame (module docstring), the setback s, the
    curve gamma's poles, the volume removed within the cube [0, s]^3 and the largest residual of
    the G1 condition along gamma (|N . n_1| / |N|, sampled)."""

    quads: tuple[Patch, Patch, Patch]
    setback: float
    gamma: FloatArray
    removed: float
    residual: float

    def placed(self, origin: FloatArray, axes: FloatArray) -> list[Patch]:
        """The quads in the world: X = origin + x a_x + y a_y + z a_z (``axes`` rows a_x, a_y, a_z)."""
        return [Patch(q.degree_u, q.knots_u, q.degree_s, q.knots_s, origin + q.poles @ axes) for q in self.quads]


def _sigma(points: FloatArray) -> FloatArray:
    return points[..., MIRROR]


def _half(section: DihedralSection) -> Spline:
    """The section's first half (from the first leg to the joint) at DEGREE, in the 2D frame of the
    right-angled wedge, its poles put exactly where the symmetry says (on the leg, the middle on the
    diagonal, its last edge normal to it)."""
    if abs(section.angle - math.pi / 2) > 1e-12 or section.setbacks[0] != section.setbacks[1]:
        raise InputError("a corner patch needs the symmetric section of a right-angled edge", argument="size")
    curve = Spline(section.curve.degree, section.curve.knots, section.curve.poles.copy())
    curve.poles[-3:, 0] = 0.0
    first, _ = curve.split(section.joint)
    half = elevated(first, max(DEGREE, first.degree))
    poles = half.poles
    poles[:3, 1] = 0.0
    poles[0, 0] = section.setbacks[0]
    middle = poles[-1].mean()
    poles[-1] = middle
    along = np.array([1.0, -1.0]) / SQRT2
    poles[-2] = poles[-1] + ((poles[-2] - poles[-1]) @ along) * along
    return half


def _in_space(values_at, knots: FloatArray, degree: int) -> FloatArray:
    """The poles on (knots, degree) of a curve given by ``values_at(t)`` that lies in that spline
    space (least squares at degree + 1 Gauss-Legendre nodes per span: exact, to rounding)."""
    breaks = np.unique(knots)
    nodes = gauss_legendre(degree + 1)[0]
    a, b = breaks[:-1, None], breaks[1:, None]
    t = (0.5 * (a + b) + 0.5 * (b - a) * nodes).ravel()
    return np.linalg.lstsq(bspline_basis(knots, degree, t), values_at(t), rcond=None)[0]


def _gamma(half: Spline, start: FloatArray, s: float) -> tuple[FloatArray, float, float]:
    """gamma's quintic Bézier poles on [w_0, w_1] (module docstring)."""
    w0, w1 = half.domain
    span = w1 - w0
    _, d1, d2 = half.derivatives(np.array([w0]), 2)
    # B(w) = (c1(w), s, c2(w)): gamma's 2-jet at M_x is B's along x
    g1 = np.array([d1[0, 0], 0.0, 0.0])
    g2 = np.array([d2[0, 0], 0.0, 0.0])
    m = start[1]
    # the Euler half in the plane y = z, coordinates (x, r), r along (0, 1, 1) / sqrt 2
    incoming = (s, SQRT2 * m)
    corner = (m, SQRT2 * m)
    turn = math.pi - 2.0 * math.atan(SQRT2)        # 70.53 deg: the tangent turns to the normal of the axis
    outgoing = (m + math.cos(math.pi - turn), SQRT2 * m + math.sin(math.pi - turn))
    fillet = corner_fillet(incoming, corner, outgoing, method=BEZIER, setback=s - m)
    first = fillet.segments[0]
    apex = first.poles[-1]
    q = 0.5 * (apex[0] + apex[1] / SQRT2)
    speed = first.degree * float(np.linalg.norm(first.poles[-1] - first.poles[-2])) / span
    kappa = abs(fillet.max_curvature)
    end = np.full(3, q)
    e1 = speed * T_Q
    e2 = speed * speed * kappa * AXIS
    poles = np.array([start, start + span * g1 / 5.0, np.zeros(3), np.zeros(3), end - span * e1 / 5.0, end])
    poles[2] = 2.0 * poles[1] - poles[0] + span * span * g2 / 20.0
    poles[3] = 2.0 * poles[4] - poles[5] + span * span * e2 / 20.0
    poles[:, 2] = poles[:, 1]
    return poles, w0, w1


def _column_m(half: Spline, gamma: FloatArray, w0: float, w1: float, fixed: FloatArray) -> FloatArray:
    """gamma on the quad's w-space, its first three poles the rows' and its last Q exactly."""
    column = _in_space(lambda t: bernstein_basis(5, (t - w0) / (w1 - w0)) @ gamma, half.knots, half.degree)
    column[:3] = fixed
    column[-1] = gamma[-1]
    column[:, 2] = column[:, 1]
    return column


def box_corner(section: DihedralSection) -> CornerPatch:
    """The ``CornerPatch`` of three rounds of ``section`` meeting at a right-angled box corner."""
    half = _half(section)
    s = section.setbacks[0]
    d, knots = half.degree, half.knots
    count = len(half.poles)
    m = count - 1
    if m < 5:
        raise NoSolutionError("the corner patch needs at least six poles across each quad")
    a = np.column_stack([np.full(count, s), half.poles[:, 0], half.poles[:, 1]])       # A: in x = s
    b = _sigma(a)
    h = s - a[:3, 1]                    # B_j = P_xy - h_j e_x (j <= 2), and k = h
    ex, ey = np.eye(3)[0], np.eye(3)[1]
    fixed = np.full((count, count, 3), np.nan)
    fixed[:, :3] = a[:, None, :] - h[None, :, None] * ex
    fixed[:3, :] = b[None, :, :] - h[:, None, None] * ey
    gamma, w0, w1 = _gamma(half, a[-1], s)
    fixed[m] = _column_m(half, gamma, w0, w1, fixed[m, :3])
    fixed[:, m] = _sigma(fixed[m])
    # column m - 1: Phi_u(1, w) = lambda(w) n_1 + mu_3 (w - w0)^3 gamma'(w)
    c_u = float(basis_derivatives(knots, d, np.array([w1]), 1)[1][0, -1])
    column = fixed[m]
    tangent = lambda t: bspline_basis_derivative(knots, d, t) @ column          # noqa: E731
    g = _in_space(lambda t: (t - w0)[:, None] ** 3 * tangent(t), knots, d)
    rhs = c_u * (column[-1] - _sigma(column[-2]))
    (lam_m, mu), residual = _solve_corner(N1, g[-1], rhs)
    base = column - mu * g / c_u
    lam = np.full(count, np.nan)
    lam[:3] = (c_u * (column[:3] - fixed[m - 1, :3])) @ N1
    lam[m] = lam_m
    f = base[m - 1]
    lam[m - 1] = (f[1] - f[0]) * c_u / N1[1]
    free_lambda = list(range(3, m - 1))
    poles = _solve_inner(fixed, base, lam, free_lambda, c_u, knots, d)
    quad = Patch(d, knots, d, knots, poles)
    residual = max(residual, _g1_residual(quad))
    quads = (quad, _turned(quad, 1), _turned(quad, 2))
    removed = s ** 3 - (s * (s * s - section.area) + sum(_flux(q) for q in quads) / 3.0)
    return CornerPatch(quads, s, gamma, removed, residual)


def bspline_basis_derivative(knots: FloatArray, degree: int, t: FloatArray) -> FloatArray:
    return basis_derivatives(knots, degree, t, 1)[1]


def _solve_corner(n1: FloatArray, g_end: FloatArray, rhs: FloatArray) -> tuple[tuple[float, float], float]:
    """lambda(w_1), mu_3 from lambda n_1 + mu_3 G(w_1) = Phi_u(1, w_1) (three equations, consistent:
    all in the tangent plane at Q) and the relative residual."""
    matrix = np.column_stack([n1, g_end])
    solution = np.linalg.lstsq(matrix, rhs, rcond=None)[0]
    residual = float(np.linalg.norm(matrix @ solution - rhs) / np.linalg.norm(rhs))
    return (float(solution[0]), float(solution[1])), residual


def _solve_inner(fixed: FloatArray, base: FloatArray, lam: FloatArray, free_lambda: list, c_u: float,
                 knots: FloatArray, d: int) -> FloatArray:
    """All poles: the fixed ones, column m - 1 (and its mirror row) from lambda, and the free inner
    block and lambda's free coefficients that minimise the thin-plate energy under the symmetry."""
    count = fixed.shape[0]
    m = count - 1
    parts: list[FloatArray] = []          # each free scalar: its pole array per unit value
    offset = fixed.copy()
    offset[m - 1, m - 1] = base[m - 1] - lam[m - 1] * N1 / c_u        # on the diagonal: x = y
    for j in free_lambda:
        unit = np.zeros_like(fixed)
        unit[m - 1, j] = -N1 / c_u
        unit[j, m - 1] = _sigma(-N1 / c_u)
        parts.append(unit)
        offset[m - 1, j] = base[j]
        offset[j, m - 1] = _sigma(base[j])
    inner = range(3, m - 1)
    for i in inner:
        for j in inner:
            if j < i:
                continue
            offset[i, j] = offset[j, i] = 0.0
            directions = ([np.array([1.0, 1.0, 0.0]), np.eye(3)[2]] if i == j else list(np.eye(3)))
            for direction in directions:
                unit = np.zeros_like(fixed)
                unit[i, j] = direction
                unit[j, i] = _sigma(direction)
                parts.append(unit)
    if np.isnan(offset).any():
        raise NoSolutionError("the corner patch's poles are not all set (too few poles across a quad)")
    energy = _energy_matrix(knots, d)
    columns = np.column_stack([energy @ p.reshape(-1) for p in parts]) if parts else np.zeros((energy.shape[0], 0))
    z = np.linalg.lstsq(columns, -(energy @ offset.reshape(-1)), rcond=None)[0] if parts else np.zeros(0)
    return offset + sum(value * p for value, p in zip(z, parts))


def _energy_matrix(knots: FloatArray, d: int) -> FloatArray:
    """The map from the poles (flattened (m+1, m+1, 3)) to the weighted second derivatives at the
    Gauss-Legendre grid: its squared norm is the thin-plate energy."""
    breaks = np.unique(knots)
    nodes, weights = gauss_legendre(d + 1)
    a, b = breaks[:-1, None], breaks[1:, None]
    t = (0.5 * (a + b) + 0.5 * (b - a) * nodes).ravel()
    w = (0.5 * (b - a) * weights).ravel()
    n0, n1, n2 = basis_derivatives(knots, d, t, 2)
    root = np.sqrt(np.outer(w, w)).ravel()
    rows = []
    for left, right, factor in ((n2, n0, 1.0), (n1, n1, math.sqrt(2.0)), (n0, n2, 1.0)):
        block = np.einsum("ki,lj->klij", left, right).reshape(len(t) ** 2, -1) * (factor * root[:, None])
        rows.append(np.kron(block, np.eye(3)))
    return np.vstack(rows)


def _turned(quad: Patch, times: int) -> Patch:
    poles = quad.poles
    for _ in range(times):
        poles = poles[..., TURN]
    return Patch(quad.degree_u, quad.knots_u, quad.degree_s, quad.knots_s, poles)


def _flux(quad: Patch) -> float:
    """int int X . n_out dA over a quad, n_out pointing to the vertex (away from the material)."""
    (u0, u1), (w0, w1) = quad.domain
    breaks = np.unique(quad.knots_u)
    nodes, weights = gauss_legendre(3 * quad.degree_u)
    a, b = breaks[:-1, None], breaks[1:, None]
    t = (0.5 * (a + b) + 0.5 * (b - a) * nodes).ravel()
    w = (0.5 * (b - a) * weights).ravel()
    values = quad.derivatives(t, t, grid=True)
    integrand = np.einsum("kd,kd->k", values["S"], np.cross(values["Su"], values["Ss"]))
    total = float(np.outer(w, w).ravel() @ integrand)
    middle = quad.derivatives(np.array([0.5 * (u0 + u1)]), np.array([0.5 * (w0 + w1)]))
    outward = float(np.cross(middle["Su"], middle["Ss"])[0] @ AXIS) < 0.0
    return total if outward else -total


def _g1_residual(quad: Patch, samples: int = 33) -> float:
    """The largest |N . n_1| / |N| along the side u = 1 (0: the normal lies in the mirror plane)."""
    (_, u1), (w0, w1) = quad.domain
    w = np.linspace(w0, w1, samples)
    values = quad.derivatives(np.full(samples, u1), w)
    normal = np.cross(values["Su"], values["Ss"])
    return float(np.max(np.abs(normal @ N1) / np.linalg.norm(normal, axis=1)))
