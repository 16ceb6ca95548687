"""Choosing among candidate curves, the same way in every searching solver (docs/method.md §6).

A candidate is a curve of Bézier pieces in the frame of the unit chord, at a position of its
solver's plan, with the most interior curvature extrema its stage allows.  select() returns
the one the fairness order (fairness.order) puts first among the valid ones and every
candidate's Attempt, deciding no more than that needs:

1. the metrics of every candidate (fairness.energy: integral kappa^2 ds and kappa_max,
   times the chord, the length over it, the curvature at the quadrature nodes), one batch;
2. a lower bound of its extrema from those samples (fairness.extrema.sampled_reversals):
   one that already shows more than allowed is refused without the exact test;
3. the exact count with the margin (fairness.extrema.count_extrema), in batches, in order
   of the normalised energy (fairness.order.fairness: integral kappa^2 ds times the length),
   only for the candidates that can still be the answer: while the fewest extrema found so
   far is c with least normalised energy E, a candidate whose lower bound is at least c and
   whose value exceeds the tie limit of E (fairness.order.tie_limit: E (1 +
   ENERGY_TOLERANCE), at least ENERGY_FLOOR) cannot be (it has at least as many extrema
   and is not within the tolerance of the least), and stays unjudged (Outcome.LESS_FAIR);
4. the answer's own tests (accept(): joints, the end contract in the world); one that fails
   is marked refused and the choice is made again.

The answer is the one the order would pick had every test been run on every candidate.
"""
from __future__ import annotations

from dataclasses import replace
from typing import Callable, Optional, Sequence

import numpy as np
from numpy.typing import NDArray

from .energy import curve_metrics
from .extrema import MARGIN, count_extrema, sampled_reversals
from .order import Attempt, Outcome, fairness, tie_limit

FloatArray = NDArray[np.float64]

#: Candidates counted exactly at a time, in order of energy.
BATCH = 12


def select(curves: Sequence[Sequence[FloatArray]], labels: Sequence[str], stage: int, most: int,
           accept: Callable[[int], Optional[str]], margin: float = MARGIN,
           with_energy: bool = True) -> tuple[Optional[int], list[Attempt]]:
    """(index of the answer or None, the attempts) of a stage's candidates in plan order
    (module docstring).  accept(k) returns None where candidate k passes its own tests, else
    why it fails."""
    energy, peak, length, samples = curve_metrics(curves, samples=True)
    lower = sampled_reversals(samples, peak)
    key = fairness(energy, length) if with_energy else np.zeros(len(curves))
    attempts = []
    for k, label in enumerate(labels):
        metrics = dict(energy=float(energy[k]), kappa_max=float(peak[k]), length=float(length[k]))
        if lower[k] > most:
            attempts.append(Attempt(label, Outcome.TOO_MANY_EXTREMA, stage, int(lower[k]),
                                    detail="at least, in its curvature samples", **metrics))
        else:
            attempts.append(Attempt(label, Outcome.LESS_FAIR, stage, **metrics))
    counted: set[int] = set()
    order = sorted((k for k in range(len(curves)) if lower[k] <= most), key=lambda k: (key[k], k))
    while True:
        valid = [k for k in counted if attempts[k].outcome is Outcome.SOLVED]
        if valid:
            fewest = min(attempts[k].extrema for k in valid)
            least = min(key[k] for k in valid if attempts[k].extrema == fewest)
            limit = tie_limit(least)
            needed = [k for k in order if k not in counted and attempts[k].outcome is Outcome.LESS_FAIR
                      and (lower[k] < fewest or key[k] <= limit)]
        else:
            needed = [k for k in order if k not in counted and attempts[k].outcome is Outcome.LESS_FAIR]
        if needed:
            batch = needed[:BATCH]
            for k, count in zip(batch, count_extrema([curves[k] for k in batch], margin)):
                counted.add(k)
                if count is None:
                    attempts[k] = replace(attempts[k], outcome=Outcome.REFUSED, detail="curvature extrema undecided")
                elif count > most:
                    attempts[k] = replace(attempts[k], outcome=Outcome.TOO_MANY_EXTREMA, extrema=count)
                else:
                    attempts[k] = replace(attempts[k], outcome=Outcome.SOLVED, extrema=count)
            continue
        if not valid:
            return None, attempts
        best = min(k for k in valid if attempts[k].extrema == fewest and key[k] <= limit)
        why = accept(best)
        if why is None:
            return best, attempts
        attempts[best] = replace(attempts[best], outcome=Outcome.REFUSED, detail=why)
