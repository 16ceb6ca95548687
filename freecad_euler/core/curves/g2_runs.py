"""The equations of planar G2 Hermite Euler runs (the blend of blends/hermite_g2.py, and the
one cubic of a corner next to curved edges, fillets/curved_corner.py).

The curve's N = n_A + n_B + n_C edges, end to end, have turning angles that run linearly in
three runs (an Euler polygon each, Definition 1.1, of edge l in the middle run and eta l in
the outer runs: eta, the outer runs' edge ratio): theta_S -> theta_a-, theta_a+ -> theta_b-,
theta_b+ -> theta_E, tau = M g (g2_map).  Two layouts (EulerMethod.g2_layouts): a curve per
run, each on its run's own polygon and joined G2 to the next (Euler Bézier: Bézier curves of
degrees n_A, n_B, n_C sharing the joint vertices; Euler B-spline: three clamped uniform
cubics, the joint edge turned by -sigma (theta_- + theta_+) so the tangent is continuous),
or one curve on the whole polygon (the uniform cubic B-spline, C2; eta = 1).  In the first
layout a run may also be a chain of m_j Euler polygons of n_j edges each (euler_chain.py):
the turning angles continue one linear sequence across the chain's joints, so the curves
there meet G2 as at the run joints.  The curvature next to an end of a curve of edge l_j is
kappa l_j = u = EulerMethod.end_curvature_unit(theta, n)

    Bézier:    u = (n - 1)/n sin(theta)     (kappa_0 = (n - 1)/n |d_1 x d_2| / |d_1|^3)
    B-spline:  u = sin(theta) / cos^3(theta / 2)   (from eq. 9's P', P'')

and its inverse end_turning gives every turning angle from u: theta_S from k_S eta l,
theta_E from k_E eta l (the end curvatures exact), theta_a- from eta u_a, theta_a+ from
u_a = kappa_a l, alike at the second joint (so both curves at a joint have the same
curvature: G2).  In the frame of the unit chord along +x with a_S, a_E the angles from the
chord to T_S, T_E, the edges point along phi_k = a_S - sigma theta_S + sum_(j<=k) tau_j
(sigma of method.hermite_weights: a curve's start tangent is sigma theta_1 off its first
edge), and the three unknowns x = (l, u_a, u_b) solve

    sum_k tau_k - sigma (theta_S + theta_E) = a_E - a_S     (the turning, eq. 11 per curve)
    l sum_k omega_k r_k exp(i phi_k) = 1         (the blend's end minus start, eqs. 5, 15:
                                                  omega of each curve on its own edges,
                                                  r_k = eta on the outer runs, 1 else)

(residual, with the exact Jacobian; solved by g2_homotopy.py).  It is the discrete
counterpart of three clothoid arcs (Bertolazzi-Frego's G2solve3arc).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray

from ..checks import check_max_polygon_size, check_polygon_size
from ..methods import EulerMethod
from .polygon import FIRST_POLYGON_SIZE, MIN_POLYGON_SIZE

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class G2Terms:
    """Per (sizes, pieces, ratio, layout, method): turning map M ((N - 1, 6), g2_map), phi = phi_0 +
    Phi g with the column of theta_S including -sigma ((N, 6)), the turning weights nu of
    Theta = nu g ((6,)); the outer runs' edge ratio l_A / l = l_C / l = eta (ratio), each edge's
    length over l ((N,)) and the chord weights omega times them; curves: the edge ranges
    [a, b) of the curves (one, or one per piece)."""

    sizes: tuple[int, int, int]
    pieces: tuple[int, int, int]
    ratio: float
    joined: bool
    curves: tuple[tuple[int, int], ...]
    turning_map: FloatArray
    phi: FloatArray
    nu: FloatArray
    sigma: float
    lengths: FloatArray
    omega: FloatArray


@lru_cache(maxsize=None)
def g2_terms(sizes: tuple[int, int, int], method: EulerMethod, ratio: float = 1.0,
             joined: bool = False, pieces: tuple[int, int, int] = (1, 1, 1)) -> G2Terms:
    """The constants of the G2 equations for runs of these sizes, pieces and this layout
    (module docstring): the total turning Theta = sum_k tau_k - sigma (theta_S + theta_E)
    (eq. 11 per curve, the joints' tau included), the chord weights omega of each curve
    (eqs. 9, 14) on its own edges."""
    sigma = method.hermite_weights(MIN_POLYGON_SIZE)[1]
    matrix = g2_map(tuple(sizes), joined, sigma, tuple(pieces))
    curve_sizes = [sum(sizes)] if joined else [n for n, m in zip(sizes, pieces) for _ in range(m)]
    cuts = np.concatenate([[0], np.cumsum(curve_sizes)])
    curves = tuple((int(a), int(b)) for a, b in zip(cuts[:-1], cuts[1:]))
    omega = np.concatenate([method.hermite_weights(b - a)[2] for a, b in curves])
    nu = matrix.sum(axis=0)
    nu[[0, 5]] -= sigma
    phi = np.vstack([np.zeros((1, 6)), np.cumsum(matrix, axis=0)])
    phi[:, 0] -= sigma
    lengths = np.repeat([ratio, 1.0, ratio], [n * m for n, m in zip(sizes, pieces)])
    for array in (phi, lengths, nu):
        array.setflags(write=False)
    return G2Terms(sizes, pieces, ratio, joined, curves, matrix, phi, nu, sigma, lengths, omega * lengths)


@lru_cache(maxsize=None)
def g2_map(sizes: tuple[int, int, int], joined: bool, sigma: float,
           pieces: tuple[int, int, int] = (1, 1, 1)) -> FloatArray:
    """(N - 1, 6) matrix M, tau = M g: the turning angles at the vertices 1 ... N - 1 of the
    N edges end to end, linear over each run from g = (theta_S, theta_a-, theta_a+, theta_b-,
    theta_b+, theta_E).  joined (one curve on the whole polygon, one piece per run): the
    runs meet at the joint vertices, which take the earlier run's value.  Else (a curve per
    piece): run j is a chain of m_j = pieces[j] Euler polygons of n_j edges whose turning
    angles continue one sequence (euler_chain.py): piece k's inner vertices i = 0 ... n_j - 2
    take w = (k (n_j - 2) + i) / (m_j (n_j - 2)) of the way.  Between two curves the last
    edge of one turns to the first of the next by -sigma (theta_- + theta_+): the first curve
    ends along its last edge turned by -sigma theta_-, the next starts along its first edge
    turned by sigma theta_+ (eq. 7), so the tangent is continuous (0 for Bézier pieces,
    whose polygons share the joint vertex); within a run theta_- = theta_+."""
    if joined:
        cuts = np.concatenate([[0], np.cumsum(sizes)])
        edges = int(cuts[-1])
        matrix = np.zeros((edges - 1, 6))
        for j in range(3):
            first, last = max(cuts[j], 1), min(cuts[j + 1], edges - 1)
            run = np.arange(first, last + 1)
            w = (run - first) / (last - first)
            if j > 0:
                run, w = run[1:], w[1:]
            matrix[run - 1, 2 * j] = 1.0 - w
            matrix[run - 1, 2 * j + 1] = w
        matrix.setflags(write=False)
        return matrix
    matrix = np.zeros((sum(m * n for m, n in zip(pieces, sizes)) - 1, 6))
    start = 0
    for j, (n, m) in enumerate(zip(sizes, pieces)):
        for k in range(m):
            w = (k * (n - 2) + np.arange(n - 1)) / (m * (n - 2))
            rows = start + np.arange(n - 1)
            matrix[rows, 2 * j] = 1.0 - w
            matrix[rows, 2 * j + 1] = w
            start += n
            if k + 1 < m:                     # the joint vertex inside the run
                matrix[start - 1, 2 * j:2 * j + 2] = -2.0 * sigma * np.array([1.0 - w[-1], w[-1]])
            elif j < 2:                       # the joint vertex between runs j and j + 1
                matrix[start - 1, [2 * j + 1, 2 * j + 2]] = -sigma
    matrix.setflags(write=False)
    return matrix


@dataclass(frozen=True)
class G2Stack:
    """The G2 equations' terms of several configurations, a row each (so that one homotopy
    solves them all at once): sizes (K, 3), ratio (K,), phi (K, N, 6), nu (K, 6) and omega
    (K, N) of G2Terms, padded to the longest polygon with edges of chord weight 0."""

    sizes: NDArray[np.int_]
    ratio: FloatArray
    phi: FloatArray
    nu: FloatArray
    omega: FloatArray

    def take(self, rows: NDArray[np.int_]) -> "G2Stack":
        """The rows' terms."""
        return G2Stack(self.sizes[rows], self.ratio[rows], self.phi[rows], self.nu[rows], self.omega[rows])


def stack_terms(configurations: list[G2Terms]) -> G2Stack:
    """G2Stack of the configurations, in order."""
    edges = max(len(terms.omega) for terms in configurations)
    phi = np.zeros((len(configurations), edges, 6))
    omega = np.zeros((len(configurations), edges))
    for row, terms in enumerate(configurations):
        phi[row, :len(terms.omega)] = terms.phi
        omega[row, :len(terms.omega)] = terms.omega
    return G2Stack(np.array([terms.sizes for terms in configurations]),
                   np.array([terms.ratio for terms in configurations]), phi,
                   np.array([terms.nu for terms in configurations]), omega)


def turning_angles(x: FloatArray, data: FloatArray, stack: G2Stack,
                   method: EulerMethod) -> tuple[FloatArray, FloatArray]:
    """g (K, 6) at x = (l, u_a, u_b) (u = kappa l at the joints) and dg/dx (K, 6, 3): the
    end angles from k_S l and k_E l, the joint angles of each run from u_a, u_b."""
    l = x[:, 0]
    n_a, n_b, n_c = stack.sizes.T
    eta = stack.ratio
    one = np.ones(len(x))
    # the six turning angles' curvatures u, polygon sizes, unknown they depend on, du / dx
    u = np.stack([data[:, 2] * l * eta, x[:, 1] * eta, x[:, 1], x[:, 2], x[:, 2] * eta, data[:, 3] * l * eta], axis=1)
    n = np.stack([n_a, n_a, n_b, n_b, n_c, n_c], axis=1)
    factor = np.stack([data[:, 2] * eta, eta, one, one, eta, data[:, 3] * eta], axis=1)
    g, slope = method.end_turning(u, n)          # all six at once
    dg = np.zeros((len(x), 6, 3))
    dg[:, np.arange(6), [0, 1, 1, 2, 2, 0]] = slope * factor
    return g, dg


def residual(x: FloatArray, data: FloatArray, stack: G2Stack, method: EulerMethod):
    """Residuals (K, 3) of (turning, Re, Im of the chord equation) and their Jacobian (K, 3, 3)
    at x = (l, u_a, u_b) for data (a_S, a_E, k_S, k_E) (K, 4), unit chord, row k solving
    the equations of the stack's row k."""
    l = x[:, 0]
    g, dg = turning_angles(x, data, stack, method)
    e = np.exp(1j * (data[:, :1] + (stack.phi @ g[:, :, None])[:, :, 0]))
    weighted = e * stack.omega
    chord = weighted.sum(axis=1)
    moments = (weighted.real[:, None, :] @ stack.phi)[:, 0] + 1j * (weighted.imag[:, None, :] @ stack.phi)[:, 0]
    slopes = (1j * l[:, None] * moments)[:, None, :]
    dchord = (slopes.real @ dg)[:, 0] + 1j * (slopes.imag @ dg)[:, 0]
    dchord[:, 0] += chord
    turn = (g * stack.nu).sum(axis=1)
    residual = np.stack([turn - (data[:, 1] - data[:, 0]), (l * chord).real - 1.0, (l * chord).imag], axis=-1)
    jac = np.stack([(stack.nu[:, None, :] @ dg)[:, 0], dchord.real, dchord.imag], axis=1)
    return residual, jac


def arc_data(data: FloatArray) -> FloatArray:
    """The circular-arc data of the same turning Theta = a_E - a_S on the unit chord:
    a_S = -Theta / 2, a_E = Theta / 2, k_S = k_E = 2 sin(Theta / 2)."""
    turn = data[:, 1] - data[:, 0]
    k = 2.0 * np.sin(0.5 * turn)
    return np.column_stack([-0.5 * turn, 0.5 * turn, k, k])


def canonical_polygons(x: FloatArray, datum: FloatArray, terms: G2Terms,
                       method: EulerMethod) -> tuple[list[NDArray[np.complex128]], FloatArray]:
    """The solved curves' polygons (complex) in the unit-chord frame, the first from 0, each
    next one placed so that its curve starts where the previous curve ends (method.curve_ends;
    Bézier pieces share the joint vertex exactly), and g."""
    g = turning_angles(x[None], datum[None], stack_terms([terms]), method)[0][0]
    edges = x[0] * terms.lengths * np.exp(1j * (datum[0] + terms.phi @ g))
    polygons: list[NDArray[np.complex128]] = []
    for a, b in terms.curves:
        polygon = np.concatenate([[0.0], np.cumsum(edges[a:b])])
        if polygons:
            polygon += method.curve_ends(polygons[-1])[1] - method.curve_ends(polygon)[0]
        polygons.append(polygon)
    return polygons, g


RunEntry = tuple[tuple[int, int, int], tuple[int, int, int], float, bool]


def run_sizes(search: range, method: EulerMethod, shares: tuple[tuple[float, ...], ...],
              chained: tuple[tuple[int, int, int], ...] = (), step: int = 2) -> list[RunEntry]:
    """The run sizes, pieces per run, outer edge ratios and layouts of a stage, in plan order:
    for each layout of the method, each polygon size n of the search (an automatic search
    takes every n up to 6, then every step-th and its limit), (first, middle, last, eta) of
    the shares (shares of n, at least MIN_POLYGON_SIZE each); ratios other than 1 only where
    the runs are curves of their own.  chained: instead, a curve per piece, runs of those
    pieces at the search's largest n."""
    out: list[RunEntry] = []
    sizes = [n for n in search if n <= 6 or n % step == 0 or n == search[-1]]
    layouts = ([(False, search[-1], pieces) for pieces in chained] if chained
               else [(joined, n, (1, 1, 1)) for joined in method.g2_layouts for n in sizes])
    for joined, n, pieces in layouts:
        for *share, ratio in shares:
            if ratio != 1.0 and joined:
                continue
            run = tuple(max(MIN_POLYGON_SIZE, int(round(part * n))) for part in share)
            entry = (run, pieces, ratio, joined)
            if entry not in out:
                out.append(entry)
    return out


def search_sizes(polygon_size: object, max_polygon_size: object) -> range:
    """The polygon sizes a blend tries: the fixed one, or FIRST_POLYGON_SIZE ... the limit."""
    limit = check_max_polygon_size(max_polygon_size)
    fixed = check_polygon_size(polygon_size)
    return range(fixed, fixed + 1) if fixed is not None else range(FIRST_POLYGON_SIZE, limit + 1)
