"""Judging a G1 solver's candidates, all in the frame of the unit chord (docs/method.md §5).

A candidate is one configuration of a plan: its Euler polygons in path order and the curve
points at its joints, in the unit-chord frame (P_S = 0, P_E = e_1; the plane of the chord
for planar data, the middle plane's frame in space), so everything that decides is free of
the data's position, orientation and scale.  judge() decides every candidate of a stage at
once:

1. the interior curvature extrema, proved by the exact Bernstein count with its margin
   (fairness.extrema, one batch for all pieces of all candidates): a candidate with more
   than its stage allows is refused (Outcome.TOO_MANY_EXTREMA), an undecided one too;
2. the metrics of the others: integral kappa^2 ds and kappa_max, times the chord
   (fairness.energy), one batch.

choose() then walks the survivors in the fairness order (fairness.order) and returns the
first that passes the tests that need its curve: joints G2 (records.joints_g2) and, placed
in the world, the end contract (records.meets_ends); a candidate that fails one is marked
refused.  The answer is the first valid candidate in the fairness order, as if every test
had been run on every candidate.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable, Optional, Sequence

import numpy as np
from numpy.typing import NDArray

from ..checks import MAX_TANGENT_ERROR
from ..curves.segments import Segment
from ..fairness.energy import curve_metrics
from ..fairness.extrema import MARGIN, count_extrema
from ..fairness.order import Attempt, Outcome, fairest
from ..methods import EulerMethod
from .records import HalfSplit, Kind, chain_segments, joints_g2

FloatArray = NDArray[np.float64]


@dataclass(slots=True)
class Candidate:
    """One configuration: what (in words), stage (its number of Euler pieces), kind, polygon
    size n, the most interior curvature extrema its stage allows, its Euler polygons in path
    order and the curve points at its joints (unit-chord frame, real (k, d)), its signed
    turning; theta1, dtheta, edge: the single curve's (edge in the plane, per chord)."""

    what: str
    stage: int
    kind: Kind
    n: int
    most: int
    polygons: tuple[FloatArray, ...]
    joints: tuple[FloatArray, ...]
    turning: float
    theta1: float = float("nan")
    dtheta: float = float("nan")
    edge: float = float("nan")


def as_real(z: np.ndarray, dim: int = 2) -> FloatArray:
    """Chord-frame points: complex (k,) to (k, 2), or already real (k, dim)."""
    z = np.asarray(z)
    if np.iscomplexobj(z):
        return np.stack([z.real, z.imag], axis=-1)
    return np.asarray(z, dtype=float)


def from_split(split: HalfSplit, most: int, what: str, turning: float) -> Candidate:
    """The candidate of a solved split (its polygons and joints in the chord frame)."""
    polygons = tuple(as_real(p) for p in split.polygons)
    joints = tuple(as_real(np.asarray(j)) for j in split.joints)
    return Candidate(what, len(polygons), split.kind, split.n, most, polygons, joints, turning)


def in_space(candidate: Candidate, most: int) -> Candidate:
    """The planar candidate as a space one in the plane z = 0, accepting `most` extrema of
    the unsigned curvature."""
    return replace(candidate, most=most, polygons=tuple(np.column_stack([p, np.zeros(len(p))]) for p in candidate.polygons),
                   joints=tuple(np.append(j, 0.0) for j in candidate.joints))


def chord_segments(candidate: Candidate, method: EulerMethod) -> list[Segment]:
    """The candidate's curves in the unit-chord frame, ends and joints shared exactly."""
    dim = candidate.polygons[0].shape[-1]
    start, end = np.zeros(dim), np.eye(dim)[0]
    return chain_segments(candidate.polygons, method, (start, *candidate.joints, end))


def judge(candidates: Sequence[Candidate], method: EulerMethod, margin: float = MARGIN) -> list[Attempt]:
    """The attempts of a stage's candidates: extrema counted, metrics of those within their
    stage's bound (module docstring, steps 1 and 2)."""
    curves = [[piece for polygon in c.polygons for piece in method.bezier_pieces(polygon)] for c in candidates]
    counts = count_extrema(curves, margin)
    attempts = []
    keep = []
    for k, (candidate, count) in enumerate(zip(candidates, counts)):
        if count is None:
            attempts.append(Attempt(candidate.what, Outcome.REFUSED, candidate.stage,
                                    detail="curvature extrema undecided"))
        elif count > candidate.most:
            attempts.append(Attempt(candidate.what, Outcome.TOO_MANY_EXTREMA, candidate.stage, count))
        else:
            attempts.append(Attempt(candidate.what, Outcome.SOLVED, candidate.stage, count))
            keep.append(k)
    if keep:
        energy, peak = curve_metrics([curves[k] for k in keep])
        for k, e, p in zip(keep, energy, peak):
            attempts[k] = replace(attempts[k], energy=float(e), kappa_max=float(p))
    return attempts


def choose(candidates: Sequence[Candidate], attempts: list[Attempt], method: EulerMethod,
           place: Callable[[Candidate, list[Segment]], Optional[object]]) -> Optional[tuple[int, object]]:
    """The first candidate in the fairness order that passes the curve's own tests (module
    docstring, steps 3 and 4): (its index, place()'s result); attempts of those that fail
    are marked refused in place.  place(candidate, chord-frame segments) returns the placed
    blend or None where it misses the end contract."""
    while True:
        best = fairest(attempts)
        if best is None:
            return None
        candidate = candidates[best]
        segments = chord_segments(candidate, method)
        if len(segments) > 1 and not joints_g2(segments):
            attempts[best] = replace(attempts[best], outcome=Outcome.REFUSED, detail="joint not G2")
            continue
        placed = place(candidate, segments)
        if placed is None:
            attempts[best] = replace(attempts[best], outcome=Outcome.REFUSED,
                                     detail=f"misses the end tangents by more than {MAX_TANGENT_ERROR:g} rad")
            continue
        return best, placed
