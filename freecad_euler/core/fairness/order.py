"""The fairness order of the searching solvers and the record of what they tried
(docs/method.md §5).

A solver's plan lists its candidate configurations in a fixed order (their *position*).
Every candidate it tries becomes an Attempt: what it was, its outcome and, where it was
built, its metrics -- the proved number of interior curvature extrema, the bending energy
times the chord and kappa_max times the chord (fairness.energy, in the unit-chord frame).
Of the solved ones the solver returns the first by the key

    (stage, extrema, energy rounded to ENERGY_DIGITS significant digits, position):

fewest Euler pieces (the plan's stage), then fewest interior curvature extrema, then the
least bending energy, then the earliest in the plan.  Energies that agree to
ENERGY_DIGITS digits (far below what the solvers' own precision separates, far above the
rounding of the metric) are a tie, broken by the position, which rounding cannot change.
Fillets, whose candidates all have one extremum and two halves, use the key with the
energy left out (their plan's order is Algorithm 1's: the smallest polygon sizes first).

>>> attempts = [Attempt("n = 4", Outcome.TOO_MANY_EXTREMA, extrema=2),
...             Attempt("n = 5", Outcome.SOLVED, 1, 0, 12.000000001, 3.1),
...             Attempt("n = 6", Outcome.SOLVED, 1, 0, 12.0, 3.0)]
>>> fairest(attempts)          # 12.000000001 and 12.0 tie: the earlier one
1
>>> str(attempts[0])
'n = 4: too-many-extrema (2 extrema)'
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from typing import Optional, Sequence

import numpy as np

#: Significant digits of the energy in the fairness key.
ENERGY_DIGITS = 8


class Outcome(StrEnum):
    """How an attempt ended: solved (a valid candidate), unsolved (its equations have no
    solution the solver found), refused-by-test (solved, but an acceptance test refused
    it: ends, joints, an undecided sign test, a half too small), too-many-extrema (solved,
    with more interior curvature extrema than the stage allows)."""

    SOLVED = "solved"
    UNSOLVED = "unsolved"
    REFUSED = "refused-by-test"
    TOO_MANY_EXTREMA = "too-many-extrema"


@dataclass(frozen=True, slots=True)
class Attempt:
    """One configuration a solver tried: what (in words), outcome, its stage in the plan
    (fewest Euler pieces first), the proved interior curvature extrema, the bending energy
    times the chord (integral kappa^2 ds . chord), kappa_max times the chord, and why an
    acceptance test refused it (detail)."""

    what: str
    outcome: Outcome
    stage: int = 0
    extrema: Optional[int] = None
    energy: Optional[float] = None
    kappa_max: Optional[float] = None
    detail: str = ""

    def __str__(self) -> str:
        metrics = []
        if self.extrema is not None:
            metrics.append(f"{self.extrema} extrema")
        if self.energy is not None:
            metrics.append(f"integral kappa^2 ds . chord {self.energy:.6g}")
        if self.kappa_max is not None:
            metrics.append(f"kappa_max . chord {self.kappa_max:.6g}")
        if self.detail:
            metrics.append(self.detail)
        return f"{self.what}: {self.outcome}" + (f" ({', '.join(metrics)})" if metrics else "")


def rounded(energy: float, digits: int = ENERGY_DIGITS) -> float:
    """The energy to `digits` significant digits (the fairness key's grid)."""
    return float(f"{energy:.{digits - 1}e}") if np.isfinite(energy) else float("inf")


def fairness_key(attempt: Attempt, position: int, with_energy: bool = True) -> tuple:
    """(stage, extrema, rounded energy, position) of a solved attempt (module docstring)."""
    energy = rounded(attempt.energy) if with_energy and attempt.energy is not None else 0.0
    return attempt.stage, attempt.extrema if attempt.extrema is not None else 0, energy, position


def fairest(attempts: Sequence[Attempt], with_energy: bool = True) -> Optional[int]:
    """Index of the solved attempt the fairness order puts first, or None."""
    keys = [(fairness_key(a, k, with_energy), k) for k, a in enumerate(attempts) if a.outcome is Outcome.SOLVED]
    return min(keys)[1] if keys else None


def summary(attempts: Sequence[Attempt], last: int = 3) -> str:
    """The attempts in words for a refusal: the count per outcome and the last ones."""
    counts: dict[str, int] = {}
    for attempt in attempts:
        counts[str(attempt.outcome)] = counts.get(str(attempt.outcome), 0) + 1
    tally = ", ".join(f"{count} {outcome}" for outcome, count in counts.items())
    tail = "; ".join(str(a) for a in attempts[-last:])
    return f"{len(attempts)} configurations tried ({tally})" + (f"; the last: {tail}" if tail else "")
