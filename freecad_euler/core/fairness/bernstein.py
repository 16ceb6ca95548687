"""Signs of polynomials in Bernstein form on [0, 1], decided exactly by subdivision.

A scalar polynomial p(t) = sum_i c_i B_(i,d)(t) whose coefficients have at most one sign
change has at most one root in (0, 1) (Descartes' rule of signs in Bernstein form, Farin,
Curves and Surfaces for CAGD, §5.9), so its signs at both ends are read off the first and
the last coefficient that counts; otherwise the interval is split in halves by de Casteljau
(exactly the same polynomial on each half) and each half is decided the same way, down to
SUBDIVISION_DEPTH levels.  A piece still undecided there leaves the whole row undecided
(None): the test never answers without a proof.

Coefficients with |c| <= tol count as zero (no sign): the *margin* of a test.  A polynomial
that is within the margin of zero on a stretch has no sign there, so rounding of size below
the margin never changes the answer -- what makes the answers the same on every machine
(docs/method.md §6).  All rows of a batch are subdivided together, one matrix product per
level (the de Casteljau halves of degree d are fixed linear maps).

>>> import numpy as np
>>> bernstein_signs(np.array([1.0, -1.0, 1.0]))          # (2t - 1)^2: touches zero, no change
[1, 1, 1, 1]
>>> bernstein_signs(np.array([1.0, -1.0, 1.0]) - 0.5)     # (2t - 1)^2 - 1/2: two roots
[1, -1, -1, 1]
>>> bernstein_signs(np.array([1.0, -1.0, 1.0]) + 1.0)     # (2t - 1)^2 + 1 > 0
[1, 1]
>>> sign_changes([np.array([-1.0, 2.0]), np.array([2.0, 1.0, -1.0])])
2
"""
from __future__ import annotations

from functools import lru_cache
from typing import Iterable, Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..curves.bezier import binomials

FloatArray = NDArray[np.float64]

#: de Casteljau subdivision depth after which a sign test gives up (undecided).
SUBDIVISION_DEPTH = 30
#: Relative size (of a row's largest |c|, or of the scale given) below which a coefficient
#: counts as zero in sign_changes.
SIGN_TOLERANCE = 1e-12


@lru_cache(maxsize=None)
def halving_maps(degree: int) -> tuple[FloatArray, FloatArray]:
    """(L, R): the Bernstein coefficients of p on [0, 1/2] and [1/2, 1] are L c and R c
    (de Casteljau at 1/2: L_ij = C(i, j) / 2^i, R_ij = C(d - i, j - i) / 2^(d - i))."""
    left = np.zeros((degree + 1, degree + 1))
    right = np.zeros((degree + 1, degree + 1))
    for i in range(degree + 1):
        left[i, : i + 1] = binomials(i) / 2.0 ** i
        right[i, i:] = binomials(degree - i) / 2.0 ** (degree - i)
    for matrix in (left, right):
        matrix.setflags(write=False)
    return left, right


def _signs(coefs: FloatArray, tol: FloatArray) -> tuple[NDArray[np.int_], NDArray[np.int_], NDArray[np.int_],
                                                         NDArray[np.bool_]]:
    """Per row: sign changes among the coefficients that count (|c| > tol, per coefficient),
    their first and last sign (0 if none counts), and whether any counts."""
    signs = np.where(np.abs(coefs) > tol, np.sign(coefs), 0.0).astype(int)
    counts = signs != 0
    index = np.where(counts, np.arange(signs.shape[1]), 0)
    filled = np.take_along_axis(signs, np.maximum.accumulate(index, axis=1), axis=1)
    changes = np.count_nonzero((filled[:, 1:] != filled[:, :-1]) & (filled[:, :-1] != 0), axis=1)
    first = np.take_along_axis(signs, np.argmax(counts, axis=1)[:, None], axis=1)[:, 0]
    return changes, first, filled[:, -1], counts.any(axis=1)


def sign_sequences(coefs: ArrayLike, tol: ArrayLike = 0.0) -> list[Optional[list[int]]]:
    """The sign sequence of each row of Bernstein coefficients (K, d + 1) on [0, 1], or None
    where undecided (module docstring): the end signs of its pieces in order ([] for a row
    within tol of zero).  tol: one for all, per row (K,), or per coefficient (K, d + 1) --
    then the Bernstein coefficients of a non-negative bound, subdivided with the row."""
    coefs = np.atleast_2d(np.asarray(coefs, dtype=float))
    rows = len(coefs)
    tol = np.asarray(tol, dtype=float)
    tol = np.array(np.broadcast_to(tol[:, None] if tol.ndim == 1 else tol, coefs.shape))
    left, right = halving_maps(coefs.shape[1] - 1)
    found: list[list[tuple[float, int, int]]] = [[] for _ in range(rows)]
    undecided = np.zeros(rows, dtype=bool)
    pieces, bounds, owner, position = coefs, tol, np.arange(rows), np.zeros(rows)
    for depth in range(SUBDIVISION_DEPTH + 1):
        changes, first, last, any_sign = _signs(pieces, bounds)
        settled = changes <= 1
        for k in np.flatnonzero(settled & any_sign):
            found[owner[k]].append((float(position[k]), int(first[k]), int(last[k])))
        split = ~settled
        if not split.any():
            break
        if depth == SUBDIVISION_DEPTH:
            undecided[owner[split]] = True
            break
        pieces, bounds = pieces[split], bounds[split]
        pieces = np.concatenate([pieces @ left.T, pieces @ right.T])
        bounds = np.concatenate([bounds @ left.T, bounds @ right.T])
        owner = np.concatenate([owner[split], owner[split]])
        step = 0.5 ** (depth + 1)
        position = np.concatenate([position[split], position[split] + step])
    out: list[Optional[list[int]]] = []
    for k in range(rows):
        if undecided[k]:
            out.append(None)
            continue
        out.append([sign for _, a, b in sorted(found[k]) for sign in (a, b)])
    return out


def bernstein_signs(coefs: FloatArray, tol: float = 0.0) -> Optional[list[int]]:
    """The sign sequence of one scalar Bernstein polynomial on [0, 1] (sign_sequences), or
    None if undecided; [] for a polynomial within tol of zero."""
    return sign_sequences(np.asarray(coefs, dtype=float)[None], tol)[0]


def count_changes(sequence: Sequence[int]) -> int:
    """Sign changes along a sequence of signs (+1, -1)."""
    return sum(1 for a, b in zip(sequence, sequence[1:]) if a != b)


def sign_changes(rows: Iterable[FloatArray], scale: Optional[float] = None,
                 tolerance: float = SIGN_TOLERANCE) -> Optional[int]:
    """The sign changes along a piecewise polynomial given as Bernstein coefficient rows,
    one per piece in order: each piece's end signs (sign_sequences), coefficients of
    |c| <= tolerance * scale (default: the piece's largest |c|) counted as zero.  Of a
    curvature derivative's numerator along pieces joined with continuous curvature, these
    are the interior curvature extrema.  None if a piece is undecided."""
    rows = [np.asarray(row, dtype=float) for row in rows]
    sequence: list[int] = []
    groups: dict[int, list[int]] = {}
    for k, row in enumerate(rows):
        groups.setdefault(len(row), []).append(k)
    signs: list[Optional[list[int]]] = [None] * len(rows)
    for members in groups.values():
        block = np.stack([rows[k] for k in members])
        size = np.abs(block).max(axis=1) if scale is None else np.full(len(members), float(scale))
        for k, row_signs in zip(members, sign_sequences(block, tolerance * size)):
            signs[k] = row_signs
    for row_signs in signs:
        if row_signs is None:
            return None
        sequence += row_signs
    return count_changes(sequence)
