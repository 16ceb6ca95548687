"""The reduced chord equation of planar G1 Hermite Euler polygons (method §3.1), vectorised
over data and polygon sizes.

Data P_S, T_S, P_E, T_E in the plane.  The curve is a Bézier curve (degree n) or a uniform
cubic B-spline on an Euler polygon P_0 ... P_n whose first turning angle theta_1 is free:
theta_i = theta_1 + (i - 1) dtheta, edge directions phi_i = i theta_1 + i (i - 1)/2 dtheta
(Definition 1.1, polygon.edge_directions).  In the polygon's own frame the curve's tangent
angles at its ends are

    Bézier:   tau_S = phi_0 = 0,                     tau_E = phi_(n-1)
    B-spline: tau_S = (phi_0 + phi_1)/2 = theta_1/2,  tau_E = (phi_(n-2) + phi_(n-1))/2  (eqs. 7, 10)

so the turning Theta = tau_E - tau_S = sum_i nu_i theta_i is linear in (theta_1, dtheta),
with nu_i = 1 (Bézier) or 1/2 at i = 1, n - 1 and 1 else (B-spline, eq. 11):
Theta = k_1 theta_1 + k_2 dtheta.  Eliminating theta_1 leaves the edge angles measured
from the chord P_S P_E affine in dtheta,

    psi_i = a_S + u_i Theta + v_i dtheta,

with a_S the angle from the chord to T_S (u_i, v_i: the coefficients of the elimination).
The chord condition (eqs. 5, 15: the curve's end-point difference, a weighted sum of the
edges with weights omega_i, lies along the chord) is the single equation

    g(dtheta) = sum_i omega_i sin(psi_i) = 0,   with sum_i omega_i cos(psi_i) > 0,

and then l = |P_S P_E| / |sum_i omega_i exp(i psi_i)|.  Theta = a_E - a_S with both angles
principal (in (-pi, pi]) from the chord.  Of the roots, the principal solution is the one
with the least total turning sum_i nu_i |theta_i|: a convex function of dtheta, smallest at
dtheta = 0 (it is |Theta| wherever all theta_i have one sign), so only the nearest root on
either side of 0 can win; where both turn alike the one nearer 0 is taken (principal).  Both
are bracketed on a grid around 0 and refined by safeguarded Halley steps
(numerics.roots.halley); a search takes both as candidates (hermite.py).  A chain of K Euler polygons (euler_chain.py) has the same
reduced equation with the chain's edges.  Compare the G1 Hermite clothoid fit, whose angle
psi(s) = a_S + Theta s - A s(1 - s) is the continuous counterpart.

Rows of a TermStack are independent equations (of several n, or chains): solve_stack
solves one datum per row, so one call solves every polygon size of a search.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..checks import check_polygon_size
from ..errors import InputError
from ..methods import EulerMethod, MethodLike, method_of
from ..curves.polygon import edge_directions
from ..numerics.roots import halley
from .euler_chain import chain_forms

FloatArray = NDArray[np.float64]

#: Grid step of the root bracketing: the largest change of any psi_i between grid points (rad).
SCAN_PHASE = 0.5
#: Grid half-widths (steps) of the two bracketing passes; the second only where needed.
SCAN_STEPS = (8, 40)
#: Safeguarded Halley iterations at most.
REFINE_ITERATIONS = 60


@dataclass(frozen=True)
class HermiteTerms:
    """Per (n, method, pieces) constants: psi = a_S + u Theta + v dtheta over the edges,
    theta_1 = (Theta - k2 dtheta) / k1, tau_S = sigma theta_1, chord weights omega,
    turning weights nu (of the distinct turning angles theta_1 + m dtheta, m = 0, 1, ...),
    grid step; n: the polygon size (a chain's: its number of distinct angles plus one)."""

    n: int
    u: FloatArray
    v: FloatArray
    k1: float
    k2: float
    sigma: float
    omega: FloatArray
    nu: FloatArray
    step: float


@lru_cache(maxsize=None)
def hermite_terms(n: int, method: EulerMethod, pieces: int = 1) -> HermiteTerms:
    """The constants of the reduced equation for an n-polygon (module docstring), or for a
    chain of `pieces` n-polygons (euler_chain.py: phi = A theta_1 + B dtheta over its
    edges, the same elimination of theta_1)."""
    if pieces == 1:
        nu, sigma, omega = method.hermite_weights(n)
        a, b = edge_directions(n, 1.0, 0.0), edge_directions(n, 0.0, 1.0)
    else:
        a, b, nu, sigma, omega = chain_forms(n, pieces, method)
    k1 = float(nu.sum())
    k2 = float(nu @ np.arange(len(nu)))
    u = (a - sigma) / k1
    v = b - (a - sigma) * k2 / k1
    return HermiteTerms(len(nu) + 1, u, v, k1, k2, sigma, omega, nu, SCAN_PHASE / np.abs(v).max())


@dataclass(frozen=True)
class TermStack:
    """HermiteTerms of several equations, a row each, padded with edges of chord weight 0
    and angles of turning weight 0: u, v, omega (R, E), nu (R, A), k1, k2, step (R,)."""

    u: FloatArray
    v: FloatArray
    omega: FloatArray
    nu: FloatArray
    k1: FloatArray
    k2: FloatArray
    step: FloatArray

    @classmethod
    def of(cls, terms: Sequence[HermiteTerms]) -> "TermStack":
        edges = max(len(t.omega) for t in terms)
        angles = max(len(t.nu) for t in terms)
        u, v, omega, nu = (np.zeros((len(terms), size)) for size in (edges, edges, edges, angles))
        for row, t in enumerate(terms):
            u[row, :len(t.u)], v[row, :len(t.v)], omega[row, :len(t.omega)] = t.u, t.v, t.omega
            nu[row, :len(t.nu)] = t.nu
        return cls(u, v, omega, nu, *(np.array([getattr(t, name) for t in terms]) for name in ("k1", "k2", "step")))

    def take(self, rows: NDArray[np.int_]) -> "TermStack":
        return TermStack(*(getattr(self, name)[rows] for name in ("u", "v", "omega", "nu", "k1", "k2", "step")))


def total_turning(turning: ArrayLike, dtheta: ArrayLike, stack: TermStack) -> FloatArray:
    """sum_i nu_i |theta_i| per row (turning, dtheta: (R,) or (R, G)), the principal-solution
    criterion."""
    turning, dtheta = np.asarray(turning, dtype=float), np.asarray(dtheta, dtype=float)
    extra = (None,) * (dtheta.ndim - 1)
    k1, k2 = stack.k1[(slice(None),) + extra], stack.k2[(slice(None),) + extra]
    theta1 = (turning - k2 * dtheta) / k1
    theta = theta1[..., None] + dtheta[..., None] * np.arange(stack.nu.shape[1])
    return np.einsum("r...a,ra->r...", np.abs(theta), stack.nu)


def _brackets(base: FloatArray, stack: TermStack, steps: int) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """The sign-change brackets of g nearest to dtheta = 0 on either side, per row, on the
    grid j h, |j| <= steps: lo, hi (R, 2) (column 0: the bracket ending at or below 0,
    column 1: the one starting at or above 0) and a found mask (R, 2); a bracket is one
    whose chord sum omega_i cos(psi_i) points forwards at an end."""
    j = np.arange(-steps, steps + 1)
    grid = j[None, :] * stack.step[:, None]
    psi = base[:, None, :] + grid[..., None] * stack.v[:, None, :]
    g = np.einsum("rge,re->rg", np.sin(psi), stack.omega)
    along = np.einsum("rge,re->rg", np.cos(psi), stack.omega)
    change = (g[:, :-1] * g[:, 1:] <= 0.0) & (g[:, :-1] != g[:, 1:]) & (along[:, :-1] + along[:, 1:] > 0.0)
    left = change & (j[None, 1:] <= 0)
    right = change & (j[None, :-1] >= 0)
    k_left = np.where(left.any(axis=1), left.shape[1] - 1 - np.argmax(left[:, ::-1], axis=1), 0)
    k_right = np.argmax(right, axis=1)
    k = np.stack([k_left, k_right], axis=1)
    rows = np.arange(len(grid))[:, None]
    return grid[rows, k], grid[rows, k + 1], np.stack([left.any(axis=1), right.any(axis=1)], axis=1)


def _refine(base: FloatArray, lo: FloatArray, hi: FloatArray, stack: TermStack) -> tuple[FloatArray, FloatArray]:
    """Root of g in [lo, hi] (a sign change) by safeguarded Halley steps until |g| is at
    rounding level.  Returns the root and sum omega_i cos(psi_i) there (the chord must
    point forwards; NaN where unsolved)."""
    tol = 8.0 * np.finfo(float).eps * np.abs(stack.omega).sum(axis=1)
    w1 = stack.omega * stack.v
    w2 = w1 * stack.v

    def g(x: FloatArray) -> FloatArray:
        return (np.sin(base + x[:, None] * stack.v) * stack.omega).sum(axis=1)

    def derivatives(x: FloatArray, k: NDArray[np.int_]) -> tuple[FloatArray, FloatArray, FloatArray]:
        psi = base[k] + x[:, None] * stack.v[k]
        sin, cos = np.sin(psi), np.cos(psi)
        return (sin * stack.omega[k]).sum(axis=1), (cos * w1[k]).sum(axis=1), -(sin * w2[k]).sum(axis=1)

    g_lo, g_hi = g(lo), g(hi)
    # a grid point that is a root to rounding (the signs need not agree with _brackets' sums)
    on_grid = ((g_lo > 0.0) == (g_hi > 0.0)) | (g_lo == 0.0) | (g_hi == 0.0)
    start = np.where(on_grid, np.where(np.abs(g_lo) <= np.abs(g_hi), lo, hi), 0.5 * (lo + hi))
    x, done = halley(derivatives, lo, hi, start, tol, REFINE_ITERATIONS)
    along = (np.cos(base + x[:, None] * stack.v) * stack.omega).sum(axis=1)
    return x, np.where(done, along, np.nan)


#: Significant digits of the total turning when the principal root is chosen: roots whose
#: turnings agree to them (all turning angles of one sign: every such root turns |Theta|)
#: are a tie, taken by the smaller |dtheta|.
TURNING_DIGITS = 10


def solve_roots(a_s: ArrayLike, a_e: ArrayLike, stack: TermStack,
                both: bool = True) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """The roots of each row's equation nearest to dtheta = 0 on either side (module
    docstring: only they can be principal): theta_1, dtheta (R, 2) and where solved (R, 2);
    a root found from both sides (dtheta = 0) is kept in column 0 only.  The wider grid is
    scanned for the rows missing a side (both) or, for the principal root only, for those
    whose nearest bracket is not proven to turn least (the total turning at the grid's ends
    is not more than at the bracket)."""
    a_s, a_e = (np.asarray(v, dtype=float) for v in np.broadcast_arrays(a_s, a_e))
    turning = a_e - a_s
    base = a_s[:, None] + turning[:, None] * stack.u
    lo, hi, found = _brackets(base, stack, SCAN_STEPS[0])
    if both:
        retry = np.flatnonzero(~found.all(axis=1))
    else:
        mid = np.where(found, 0.5 * (lo + hi), 0.0)
        cost = np.where(found, total_turning(turning[:, None] + 0.0 * mid, mid, stack), np.inf).min(axis=1)
        ends = SCAN_STEPS[0] * stack.step[:, None] * np.array([-1.0, 1.0])
        retry = np.flatnonzero(~(cost <= total_turning(turning[:, None] + 0.0 * ends, ends, stack).min(axis=1)))
    if retry.size:
        lo[retry], hi[retry], found[retry] = _brackets(base[retry], stack.take(retry), SCAN_STEPS[1])
    dtheta, along = np.full(lo.shape, np.nan), np.full(lo.shape, np.nan)
    rows, side = np.nonzero(found)
    if rows.size:
        dtheta[rows, side], along[rows, side] = _refine(base[rows], lo[rows, side], hi[rows, side],
                                                        stack.take(rows))
    solved = along > 0.0
    solved[:, 1] &= ~(solved[:, 0] & (dtheta[:, 1] == dtheta[:, 0]))
    dtheta[~solved] = np.nan
    theta1 = (turning[:, None] - stack.k2[:, None] * dtheta) / stack.k1[:, None]
    return theta1, dtheta, solved


def principal(turning: ArrayLike, theta1: FloatArray, dtheta: FloatArray, solved: NDArray[np.bool_],
              stack: TermStack) -> NDArray[np.int_]:
    """Per row, the column of the principal root of solve_roots: the least total turning
    (to TURNING_DIGITS), then the smaller |dtheta|, then the root below 0."""
    cost = total_turning(np.asarray(turning, dtype=float)[:, None] + 0.0 * dtheta, np.where(solved, dtheta, 0.0),
                         stack)
    scale = np.maximum(np.abs(cost).max(axis=1, keepdims=True), np.finfo(float).tiny)
    grid = np.round(cost / scale * 10.0 ** TURNING_DIGITS)
    key_cost = np.where(solved, grid, np.inf)
    second = (key_cost[:, 1] < key_cost[:, 0]) | (
        (key_cost[:, 1] == key_cost[:, 0]) & (np.abs(dtheta[:, 1]) < np.abs(dtheta[:, 0])))
    return np.where(solved[:, 0] & ~solved[:, 1], 0, np.where(solved[:, 1] & ~solved[:, 0], 1, second.astype(int)))


def solve_stack(a_s: ArrayLike, a_e: ArrayLike, stack: TermStack) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """The principal (theta_1, dtheta) of each row's equation for its datum (a_S, a_E)
    (R,): theta_1, dtheta (NaN where unsolved) and a mask of the rows solved."""
    a_s, a_e = (np.asarray(v, dtype=float) for v in np.broadcast_arrays(a_s, a_e))
    theta1, dtheta, solved = solve_roots(a_s, a_e, stack, both=False)
    column = principal(a_e - a_s, theta1, dtheta, solved, stack)
    rows = np.arange(len(column))
    return theta1[rows, column], dtheta[rows, column], solved[rows, column]


def solve_terms(a_s: ArrayLike, a_e: ArrayLike,
                terms: HermiteTerms) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """The principal root of one equation (terms) for many data (any shape)."""
    a_s, a_e = np.broadcast_arrays(np.asarray(a_s, dtype=float), np.asarray(a_e, dtype=float))
    shape = a_s.shape
    stack = _repeated(terms, int(np.prod(shape, dtype=int)))
    theta1, dtheta, solved = solve_stack(a_s.ravel(), a_e.ravel(), stack)
    return theta1.reshape(shape), dtheta.reshape(shape), solved.reshape(shape)


def _repeated(terms: HermiteTerms, rows: int) -> TermStack:
    """The stack of one equation repeated (views, no copies)."""
    one = TermStack.of([terms])
    return TermStack(*(np.broadcast_to(getattr(one, name), (rows,) + getattr(one, name).shape[1:])
                       for name in ("u", "v", "omega", "nu", "k1", "k2", "step")))


def solve_hermite(a_s: ArrayLike, a_e: ArrayLike, n: int,
                  method: MethodLike) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """Principal (theta_1, dtheta) of the planar Hermite Euler polygon of size n,
    vectorised over the data.

    a_s, a_e: angles from the chord to T_S and T_E, in (-pi, pi].  Returns theta_1,
    dtheta and a mask of the data solved (NaN elsewhere).

    >>> import numpy as np
    >>> theta1, dtheta, ok = solve_hermite(0.3, -0.3, 6, "bezier")     # symmetric data
    >>> bool(ok), round(float(dtheta), 12)
    (True, 0.0)
    """
    n = check_polygon_size(n)
    if n is None:
        raise InputError("solve_hermite needs a fixed polygon size", argument="polygon_size")
    return solve_terms(a_s, a_e, hermite_terms(n, method_of(method)))
