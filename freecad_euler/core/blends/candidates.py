"""The candidates of the G1 solvers, all in the frame of the unit chord (docs/method.md §6).

A candidate is one configuration of a plan: its Euler polygons in path order and the curve
points at its joints, in the unit-chord frame (P_S = 0, P_E = e_1; the plane of the chord
for planar data, the middle plane's frame in space), so everything that decides is free of
the data's position, orientation and scale.  choose() picks the fairest valid candidate of
a stage (fairness.judge.select: metrics, sampled and exact extremum counts with the
margin, the fairness order) whose own tests pass: joints G2 (records.joints_g2) and, placed
in the world, the end contract (records.meets_ends).
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable, Optional, Sequence

import numpy as np
from numpy.typing import NDArray

from ..checks import MAX_TANGENT_ERROR
from ..curves.segments import Segment
from ..fairness.extrema import MARGIN
from ..fairness.judge import select
from ..fairness.order import Attempt
from ..methods import EulerMethod
from .records import HalfSplit, Kind, chain_segments, joints_g2, meets_ends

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


def choose(candidates: Sequence[Candidate], method: EulerMethod,
           place: Callable[[Candidate, list[Segment]], Optional[object]],
           margin: float = MARGIN) -> tuple[Optional[int], Optional[object], list[Attempt]]:
    """The fairest valid candidate of a stage (fairness.judge.select; module docstring):
    its index, place()'s result and the attempts.  place(candidate, chord-frame segments)
    returns the placed blend or None where it misses the end contract."""
    placed: dict[int, object] = {}

    def accept(k: int) -> Optional[str]:
        segments = chord_segments(candidates[k], method)
        if len(segments) > 1 and not joints_g2(segments):
            return "joint not G2"
        result = place(candidates[k], segments)
        if result is None:
            return f"misses the end tangents by more than {MAX_TANGENT_ERROR:g} rad"
        placed[k] = result
        return None

    if not candidates:
        return None, None, []
    curves = [[piece for polygon in c.polygons for piece in method.bezier_spans(polygon)] for c in candidates]
    best, attempts = select(curves, [c.what for c in candidates], candidates[0].stage, candidates[0].most, accept,
                            margin)
    return best, placed.get(best), attempts


def placer(world: Callable[[FloatArray], FloatArray], ps: FloatArray, ts: FloatArray, pe: FloatArray,
           te: FloatArray) -> Callable[[Candidate, list[Segment]], Optional[tuple[list[Segment], list[FloatArray]]]]:
    """place() for choose(): the chord-frame segments mapped to the world (world: points of
    the unit-chord frame to world points), ends set to P_S and P_E exactly, None where they
    miss the end contract (records.meets_ends); else the world segments and Euler polygons."""
    def place(candidate: Candidate, segments: list[Segment]) -> Optional[tuple[list[Segment], list[FloatArray]]]:
        placed = [Segment(s.kind, s.degree, world(s.poles), s.knots) for s in segments]
        placed[0].poles[0], placed[-1].poles[-1] = ps, pe
        if not meets_ends(placed, ps, ts, pe, te):
            return None
        return placed, [world(p) for p in candidate.polygons]

    return place
