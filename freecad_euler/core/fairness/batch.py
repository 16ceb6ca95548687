"""One function applied to the pieces of many curves, the pieces of one shape in one call."""
from __future__ import annotations

from typing import Callable, Sequence

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
Curve = Sequence[FloatArray]


def batched(curves: Sequence[Curve], fun: Callable[[FloatArray], FloatArray]) -> list[list[FloatArray]]:
    """fun applied to every piece of every curve, the pieces of one shape stacked into one
    call: [[fun(piece) for piece in curve] for curve in curves]."""
    groups: dict[tuple[int, ...], list[tuple[int, int]]] = {}
    pieces = [[np.asarray(p, dtype=float) for p in curve] for curve in curves]
    for i, curve in enumerate(pieces):
        for j, piece in enumerate(curve):
            groups.setdefault(piece.shape, []).append((i, j))
    out: list[list] = [[None] * len(curve) for curve in pieces]
    for members in groups.values():
        values = fun(np.stack([pieces[i][j] for i, j in members]))
        for (i, j), value in zip(members, values):
            out[i][j] = value
    return out
