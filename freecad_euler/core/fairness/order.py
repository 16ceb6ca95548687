"""The fairness order of the searching solvers and the record of what they tried
(docs/method.md §6).

A solver's plan lists its candidate configurations in a fixed order (their *position*:
within a stage, the smaller polygon sizes first).  Every candidate it tries becomes an
Attempt: what it was, its outcome and, where it was built, its metrics -- the proved number
of interior curvature extrema, the bending energy times the chord, kappa_max times the chord
and the length over the chord (fairness.energy, in the unit-chord frame).  Of the solved
ones the solver returns

1. those of the fewest Euler pieces (the plan's stage),
2. of those, the ones with the fewest interior curvature extrema,
3. of those, the ones whose normalised bending energy -- integral kappa^2 ds times the
   length, free of scale -- is within ENERGY_TOLERANCE (relative) of the least, or below
   ENERGY_FLOOR (data that hardly turn: rounding would decide),
4. of those, the first in the plan.

Step 3 compares integral kappa^2 ds times the length rather than times the chord: by the
Cauchy-Schwarz inequality it is at least the squared total turning, so a longer detour
cannot lower it, where the energy times the chord falls for any curve that bends more
gently over a longer way (measured on the G2 data of docs/comparison.md: half again as
long, up to 30 chords, against up to 16 chords with the length).  It makes values that
agree to 0.1 % a tie, broken by the position, which rounding cannot change: the energy of
an Euler curve falls by about 1e-4 per unit of n as n grows, so without it the least would
be at the largest polygon size nearly always (degree 20 for an Euler Bézier blend), for a
gain no measure resolves; with it the simplest of the fairest is returned.  A candidate's
membership in the tie can only change where its value lies within rounding (~1e-13) of the
tolerance's edge.  Fillets, whose candidates all have
one extremum and two halves, leave the energy out (with_energy=False: the plan's order is
Algorithm 1's, the smallest polygon sizes first).

>>> attempts = [Attempt("n = 4", Outcome.TOO_MANY_EXTREMA, extrema=2),
...             Attempt("n = 5", Outcome.SOLVED, 1, 0, 12.01, 3.1, length=1.2),
...             Attempt("n = 6", Outcome.SOLVED, 1, 0, 12.0, 3.0, length=1.2)]
>>> fairest(attempts)          # 12.01 and 12.0 (times 1.2) agree to 0.1 %: the earlier one
1
>>> str(attempts[0])
'n = 4: too-many-extrema (2 extrema)'
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from typing import Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

#: Normalised energies within this (relative) of the least count as a tie (module docstring, step 3).
ENERGY_TOLERANCE = 1e-3
#: Normalised energies below this count as a tie too: (STRAIGHT_TOLERANCE)^2 -- the candidates
#: of data that turn by less than about 1e-9 rad are all as fair as a straight line, and their
#: energies (down to 1e-43) are rounding, which moving or rotating the data changes.
ENERGY_FLOOR = 1e-18


def tie_limit(least: float, tolerance: float = ENERGY_TOLERANCE) -> float:
    """The largest normalised energy that ties with the least (step 3): within ``tolerance``
    of it, or below ENERGY_FLOOR."""
    return max(least * (1.0 + tolerance), ENERGY_FLOOR)


class Outcome(StrEnum):
    """How an attempt ended: solved (a valid candidate), unsolved (its equations have no
    solution the solver found), refused-by-test (solved, but an acceptance test refused
    it: ends, joints, an undecided sign test, a half too small), too-many-extrema (solved,
    with more interior curvature extrema than the stage allows), less-fair (solved, its
    metrics already put it after the answer, so its extrema were not counted:
    fairness.judge)."""

    SOLVED = "solved"
    UNSOLVED = "unsolved"
    REFUSED = "refused-by-test"
    TOO_MANY_EXTREMA = "too-many-extrema"
    LESS_FAIR = "less-fair"


@dataclass(frozen=True, slots=True)
class Attempt:
    """One configuration a solver tried: what (in words), outcome, its stage in the plan
    (fewest Euler pieces first), the proved interior curvature extrema, the bending energy
    times the chord (integral kappa^2 ds . chord), kappa_max times the chord, why an
    acceptance test refused it (detail) and its length over the chord."""

    what: str
    outcome: Outcome
    stage: int = 0
    extrema: Optional[int] = None
    energy: Optional[float] = None
    kappa_max: Optional[float] = None
    detail: str = ""
    length: Optional[float] = None

    def __str__(self) -> str:
        metrics = []
        if self.extrema is not None:
            metrics.append(f"{self.extrema} extrema")
        if self.energy is not None:
            metrics.append(f"integral kappa^2 ds . chord {self.energy:.6g}")
        if self.kappa_max is not None:
            metrics.append(f"kappa_max . chord {self.kappa_max:.6g}")
        if self.length is not None:
            metrics.append(f"length / chord {self.length:.6g}")
        if self.detail:
            metrics.append(self.detail)
        return f"{self.what}: {self.outcome}" + (f" ({', '.join(metrics)})" if metrics else "")


def fairness(energy: ArrayLike, length: ArrayLike) -> NDArray[np.float64]:
    """The energy the order compares: integral kappa^2 ds times the length (module
    docstring, step 3)."""
    return np.asarray(energy, dtype=float) * np.asarray(length, dtype=float)


def fairest(attempts: Sequence[Attempt], with_energy: bool = True,
            tolerance: float = ENERGY_TOLERANCE) -> Optional[int]:
    """Index of the solved attempt the fairness order puts first (module docstring), or None."""
    solved = [(k, a) for k, a in enumerate(attempts) if a.outcome is Outcome.SOLVED]
    if not solved:
        return None
    best = min((a.stage, a.extrema or 0) for _, a in solved)
    solved = [(k, a) for k, a in solved if (a.stage, a.extrema or 0) == best]
    if with_energy:
        def key(a: Attempt) -> float:
            return float(fairness(a.energy, a.length if a.length is not None else 1.0))

        limit = tie_limit(min(key(a) for _, a in solved), tolerance)
        solved = [(k, a) for k, a in solved if key(a) <= limit]
    return solved[0][0]


def summary(attempts: Sequence[Attempt], last: int = 3) -> str:
    """The attempts in words for a refusal: the count per outcome and the last ones."""
    counts: dict[str, int] = {}
    for attempt in attempts:
        counts[str(attempt.outcome)] = counts.get(str(attempt.outcome), 0) + 1
    tally = ", ".join(f"{count} {outcome}" for outcome, count in counts.items())
    tail = "; ".join(str(a) for a in attempts[-last:])
    return f"{len(attempts)} configurations tried ({tally})" + (f"; the last: {tail}" if tail else "")
