"""G1 blends of two principal Euler curves (Kind.SPIRALS) and of chains of Euler pieces
(Kind.CHAIN), in the chord frame (P_S = 0, P_E = 1; a_S, a_E the tangents' angles from the
chord), for all polygon sizes of a search at once.

* spirals: the principal Euler curves of size n (reduced.py) on the sub-chords P_S J and
  J P_E, leaving P_S along T_S, passing J along the tangent angle tau and arriving along
  T_E; G2 at J where their curvatures there agree,
      m(tau) = (k_1(J) - k_2(J)) / (|k_1| + |k_2|) = 0.
  Joints J on the grid SPIRAL_JOINTS (chord frame) and tau on SPIRAL_TANGENTS angles of a
  full turn: every sign change of m along tau is refined by regula falsi
  (numerics.roots.illinois; a bracket of a jump, where a sub-problem's principal root
  changes, ends at the jump and is dropped by SPIRAL_MATCH).  Each root is a candidate.
* chains (euler_chain.py): K Euler polygons of size n whose turning angles continue one
  arithmetic sequence across the joints, G2 there; the chain's reduced equation for the
  turning Theta = a_E - a_S and Theta -+ 2 pi, both roots nearest dtheta = 0 of each
  (reduced.solve_roots), each a candidate.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Sequence

import numpy as np
from numpy.typing import NDArray

from ..curves.polygon import edge_directions, polygon_from_directions
from ..methods import EulerMethod
from ..numerics.roots import illinois
from .euler_chain import chain_end_angles, chain_polygons, chain_turnings
from .records import HalfSplit, Kind
from .reduced import TermStack, hermite_terms, solve_roots, solve_stack

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

#: Joint grid of the two-spiral split, in the chord frame (P_S = 0, P_E = 1).
SPIRAL_JOINTS = (np.linspace(-0.5, 1.5, 5), np.linspace(-1.0, 1.0, 5))
#: Tangent angles at the joint tried by the two-spiral split (a full turn).
SPIRAL_TANGENTS = 24
#: Largest relative curvature mismatch accepted after refinement.
SPIRAL_MATCH = 1e-9
#: Width (rad) of tau's bracket at which its refinement stops: a root whose mismatch changes
#: by less than SPIRAL_MATCH over it is met (steeper ones, and jumps, are dropped).
SPIRAL_XTOL = 1e-11


@lru_cache(maxsize=None)
def size_stack(sizes: tuple[int, ...], method: EulerMethod, pieces: int = 1) -> TermStack:
    """The reduced equations of the polygon sizes (chains of `pieces`), a row each."""
    return TermStack.of([hermite_terms(n, method, pieces) for n in sizes])


@dataclass(slots=True)
class SpiralRows:
    """Both sub-problems solved per row (joint J, tangent angle tau, size n): per side
    theta_1, dtheta and the placement scale (complex: the unit polygon's curve ends to the
    sub-chord's); mismatch m; solved mask."""

    theta1: tuple[FloatArray, FloatArray]
    dtheta: tuple[FloatArray, FloatArray]
    scales: tuple[ComplexArray, ComplexArray]
    mismatch: FloatArray
    ok: NDArray[np.bool_]


def spiral_rows(a_s: float, a_e: float, joint: ComplexArray, tau: FloatArray, size: NDArray[np.int_],
                sizes: tuple[int, ...], method: EulerMethod) -> SpiralRows:
    """Solve both sub-problems for the rows (joint, tau, index of n in sizes), flat arrays."""
    stack = size_stack(sizes, method).take(size)
    ns = np.asarray(sizes)[size]
    edges = np.arange(stack.omega.shape[1])
    theta1s, dthetas, scales, curvatures = [], [], [], []
    ok = np.ones(joint.shape, dtype=bool)
    for chord, start, end in ((joint, a_s, tau), (1.0 - joint, tau, a_e)):
        direction = np.angle(chord)
        theta1, dtheta, solved = solve_stack(np.angle(np.exp(1j * (start - direction))),
                                             np.angle(np.exp(1j * (end - direction))), stack)
        theta1, dtheta = np.where(solved, theta1, 0.0), np.where(solved, dtheta, 0.0)
        last = theta1 + (ns - 2) * dtheta
        phi = edges * theta1[:, None] + 0.5 * edges * (edges - 1) * dtheta[:, None]
        span = (np.exp(1j * phi) * stack.omega).sum(axis=1)
        scale = chord / np.where(span != 0.0, span, 1.0)
        ok &= solved & method.ends_forward(theta1, last) & (span != 0.0)
        edge = np.abs(scale)
        theta1s.append(theta1)
        dthetas.append(dtheta)
        scales.append(scale)
        curvatures.append((method.end_curvature_unit(theta1, ns) / edge, method.end_curvature_unit(last, ns) / edge))
    k1, k2 = curvatures[0][1], curvatures[1][0]
    mismatch = (k1 - k2) / np.maximum(np.abs(k1) + np.abs(k2), np.finfo(float).tiny)
    return SpiralRows(tuple(theta1s), tuple(dthetas), tuple(scales), mismatch, ok)


def spiral_splits(a_s: float, a_e: float, sizes: Sequence[int], method: EulerMethod) -> list[HalfSplit]:
    """The two-spiral splits (module docstring) of every polygon size: all roots in tau of
    the curvature mismatch on the joint grid, in plan order (n, joint, tau)."""
    sizes = tuple(int(n) for n in sizes)
    if not sizes:
        return []
    x, y = np.meshgrid(*SPIRAL_JOINTS)
    joints = (x + 1j * y).ravel()
    joints = joints[(np.abs(joints) > 1e-9) & (np.abs(1.0 - joints) > 1e-9)]
    step = 2.0 * np.pi / SPIRAL_TANGENTS
    tau = np.arange(SPIRAL_TANGENTS) * step - np.pi
    size, joint, angle = (v.ravel() for v in np.meshgrid(np.arange(len(sizes)), joints, tau, indexing="ij"))
    grid = spiral_rows(a_s, a_e, joint, angle, size, sizes, method)
    shape = (len(sizes), len(joints), SPIRAL_TANGENTS)
    f, ok = grid.mismatch.reshape(shape), grid.ok.reshape(shape)
    f_next, ok_next = np.roll(f, -1, axis=2), np.roll(ok, -1, axis=2)
    change = ok & ok_next & (np.sign(f) != np.sign(f_next)) & (np.abs(f - f_next) < 1.0)
    rows = np.flatnonzero(change.ravel())
    if not rows.size:
        return []
    b_size, b_joint = size[rows], joint[rows]

    def mismatch(t: FloatArray, index: NDArray[np.int_]) -> FloatArray:
        return spiral_rows(a_s, a_e, b_joint[index], t, b_size[index], sizes, method).mismatch

    lo = angle[rows]
    root = illinois(mismatch, lo, lo + step, f.ravel()[rows], f_next.ravel()[rows], xtol=SPIRAL_XTOL,
                    slope=SPIRAL_MATCH / SPIRAL_XTOL)
    pieces = spiral_rows(a_s, a_e, b_joint, root, b_size, sizes, method)
    out = []
    for k in np.flatnonzero(pieces.ok & (np.abs(pieces.mismatch) <= SPIRAL_MATCH)):
        n = sizes[b_size[k]]
        polygons, turnings = [], []
        for side, origin in ((0, 0.0), (1, b_joint[k])):
            theta1, dtheta = pieces.theta1[side][k], pieces.dtheta[side][k]
            unit = polygon_from_directions(edge_directions(n, theta1, dtheta))
            first = method.curve_ends(unit)[0]
            polygons.append(origin + pieces.scales[side][k] * (unit - first))
            turnings.append(float((n - 1) * theta1 + 0.5 * (n - 1) * (n - 2) * dtheta))
        out.append(HalfSplit(Kind.SPIRALS, n, tuple(turnings), tuple(float(abs(s[k])) for s in pieces.scales),
                             complex(b_joint[k]), tuple(polygons)))
    return out


def chain_splits(a_s: float, a_e: float, sizes: Sequence[int], pieces: int, method: EulerMethod) -> list[HalfSplit]:
    """Chains of `pieces` Euler polygons of the polygon sizes (module docstring), in plan
    order (n, turning Theta then Theta -+ 2 pi, root below then above dtheta = 0), each
    placed by the similarity taking its curve's ends to P_S = 0 and P_E = 1."""
    sizes = tuple(int(n) for n in sizes)
    if not sizes:
        return []
    turning = a_e - a_s
    targets = np.array([a_e, a_s + turning - np.copysign(2.0 * np.pi, turning)])
    stack = size_stack(sizes, method, pieces)
    rows = np.repeat(np.arange(len(sizes)), 2)
    theta1, dtheta, solved = solve_roots(np.full(len(rows), a_s), np.tile(targets, len(sizes)), stack.take(rows))
    out = []
    for row, column in zip(*np.nonzero(solved)):
        n = sizes[rows[row]]
        t1, dt = float(theta1[row, column]), float(dtheta[row, column])
        first, last = chain_end_angles(n, pieces, t1, dt)
        if not method.ends_forward(first, last).all():
            continue
        units = chain_polygons(n, pieces, t1, dt, method)
        starts, ends = method.curve_ends(units)
        span = ends[-1] - starts[0]
        if span == 0.0:
            continue
        scale = 1.0 / span
        polygons = tuple((units - starts[0]) * scale)
        joints = tuple((ends[:-1] - starts[0]) * scale)
        out.append(HalfSplit(Kind.CHAIN, n, tuple(float(b) for b in chain_turnings(n, pieces, t1, dt, method)),
                             (float(abs(scale)),) * pieces, complex(joints[0]), polygons, joints))
    return out
