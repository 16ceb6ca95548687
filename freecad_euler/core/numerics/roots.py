"""Bracketing root finders of the core, vectorised over independent problems.

Every solver of the core that refines a root in a bracket uses one of these:

* ``sign_brackets``: the sign changes of sampled values between neighbouring samples;
* ``bisection`` / ``bisect``: bisection to the float resolution of the bracket (or for a
  number of halvings), for predicates and for functions that may jump (a bracket of a
  jump ends at the jump);
* ``illinois``: regula falsi with the Illinois modification (Dowell & Jarratt 1971), for
  continuous functions: superlinear, never leaves its bracket;
* ``halley``: Halley's method (second-order Newton, Traub 1964 §8) safeguarded by a
  bracket: a step that leaves the bracket is replaced by bisection;
* ``multisection``: k-section of brackets (Press et al., Numerical Recipes §9.1, with k
  sub-intervals per step), all brackets of a batch at once, for functions that are costly
  per call but cheap per point of a batch.

``fun`` always maps an array of abscissae to an array of values of the same shape (one
independent problem per element); elements that are done keep their value, so ``fun`` may
be evaluated on all elements at every step.

>>> import numpy as np
>>> lo, hi = np.array([0.0, 1.0]), np.array([2.0, 3.0])
>>> roots = illinois(lambda x: x * x - np.array([2.0, 5.0]), lo, hi)
>>> bool(np.allclose(roots, np.sqrt([2.0, 5.0]), rtol=1e-15))
True
"""
from __future__ import annotations

from typing import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]
Function = Callable[[FloatArray], FloatArray]

#: Steps at most: bisection halves a bracket of any float width below one ulp in 1100 steps,
#: one of relative width 1 in 60.
BISECTION_STEPS = 80
#: Regula falsi steps at most.
ILLINOIS_STEPS = 100
#: Halley steps at most.
HALLEY_STEPS = 60
EPS = float(np.finfo(float).eps)


def sign_brackets(values: ArrayLike, valid: ArrayLike | None = None, axis: int = -1) -> BoolArray:
    """Where the sampled values change sign between neighbours along axis: a mask one shorter
    along axis, True at k for a change between samples k and k + 1 (an exact zero at sample
    k + 1 counts, one at sample k does not: each root is bracketed once).  Samples that are
    not valid (or NaN) bracket nothing."""
    f = np.moveaxis(np.asarray(values, dtype=float), axis, -1)
    ok = np.isfinite(f) if valid is None else np.moveaxis(np.asarray(valid, dtype=bool), axis, -1) & np.isfinite(f)
    a, b = f[..., :-1], f[..., 1:]
    change = ((a > 0.0) & (b <= 0.0)) | ((a < 0.0) & (b >= 0.0))
    return np.moveaxis(change & ok[..., :-1] & ok[..., 1:], -1, axis)


def bisection(fun: Function, lo: ArrayLike, hi: ArrayLike, lo_positive: ArrayLike,
              steps: int = BISECTION_STEPS) -> tuple[FloatArray, FloatArray, BoolArray]:
    """Bisection of the brackets [lo, hi] (fun(lo) > 0 where lo_positive, <= 0 else) for
    `steps` halvings or until the midpoint rounds to an end: the final brackets (lo keeps
    lo's sign) and where fun gave NaN on the way."""
    lo, hi, lo_positive = (np.array(v) for v in np.broadcast_arrays(np.asarray(lo, dtype=float),
                                                                    np.asarray(hi, dtype=float),
                                                                    np.asarray(lo_positive, dtype=bool)))
    failed = np.zeros(lo.shape, dtype=bool)
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        active = (mid != lo) & (mid != hi) & ~failed
        if not active.any():
            break
        value = np.asarray(fun(mid), dtype=float)
        failed |= active & np.isnan(value)
        up = (value > 0.0) == lo_positive
        lo = np.where(active & up, mid, lo)
        hi = np.where(active & ~up, mid, hi)
    return lo, hi, failed


def bisect(fun: Function, lo: ArrayLike, hi: ArrayLike, lo_positive: ArrayLike,
           steps: int = BISECTION_STEPS) -> FloatArray:
    """The midpoints of the brackets bisection narrows; NaN where fun gives NaN on the way."""
    lo, hi, failed = bisection(fun, lo, hi, lo_positive, steps)
    return np.where(failed, np.nan, 0.5 * (lo + hi))


def illinois(fun: Function, lo: ArrayLike, hi: ArrayLike, f_lo: ArrayLike | None = None,
             f_hi: ArrayLike | None = None, steps: int = ILLINOIS_STEPS) -> FloatArray:
    """Roots of fun in the brackets [lo, hi] (the signs of fun at the ends differ): regula
    falsi with the Illinois step (the value kept at an end twice in a row is halved), the
    secant point replaced by the midpoint where it falls outside, until fun is 0, the
    bracket is within 4 ulp or the iterate repeats.  f_lo, f_hi: fun at the ends, if known."""
    lo, hi = (np.array(v) for v in np.broadcast_arrays(np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)))
    f_lo = np.array(np.broadcast_to(fun(lo) if f_lo is None else np.asarray(f_lo, dtype=float), lo.shape))
    f_hi = np.array(np.broadcast_to(fun(hi) if f_hi is None else np.asarray(f_hi, dtype=float), lo.shape))
    side = np.zeros(lo.shape, dtype=int)
    x = lo.copy()
    active = np.ones(lo.shape, dtype=bool)
    with np.errstate(invalid="ignore", divide="ignore"):
        for _ in range(steps):
            previous = x
            secant = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
            inside = (lo < secant) & (secant < hi)
            x = np.where(active, np.where(inside, secant, 0.5 * (lo + hi)), x)
            value = np.asarray(fun(x), dtype=float)
            active &= ~((value == 0.0) | (hi - lo <= 4.0 * EPS * np.maximum(np.abs(lo), np.abs(hi)))
                        | (x == previous) | np.isnan(value))
            if not active.any():
                break
            low = active & ((value > 0.0) == (f_lo > 0.0))
            high = active & ~low
            f_hi = np.where(low & (side == -1), 0.5 * f_hi, f_hi)
            f_lo = np.where(high & (side == 1), 0.5 * f_lo, f_lo)
            lo, f_lo = np.where(low, x, lo), np.where(low, value, f_lo)
            hi, f_hi = np.where(high, x, hi), np.where(high, value, f_hi)
            side = np.where(low, -1, np.where(high, 1, side))
    return x


def halley(fun: Callable[[FloatArray], tuple[FloatArray, FloatArray, FloatArray]], lo: ArrayLike, hi: ArrayLike,
           x: ArrayLike, tol: ArrayLike, steps: int = HALLEY_STEPS) -> tuple[FloatArray, BoolArray]:
    """Roots of g in the brackets [lo, hi] from x: Halley steps
    x - 2 g g' / (2 g'^2 - g g''), replaced by bisection where they leave the bracket, until
    |g| <= tol.  fun(x) -> (g, g', g'').  Returns the iterates and where |g| <= tol."""
    lo, hi, x = (np.array(v) for v in np.broadcast_arrays(np.asarray(lo, dtype=float), np.asarray(hi, dtype=float),
                                                          np.asarray(x, dtype=float)))
    lo_positive = np.asarray(fun(lo)[0]) > 0.0
    done = np.zeros(x.shape, dtype=bool)
    for _ in range(steps):
        g, slope, curve = fun(x)
        done = np.abs(g) <= tol
        if done.all():
            break
        same = (g > 0.0) == lo_positive
        lo = np.where(same, x, lo)
        hi = np.where(same, hi, x)
        denominator = 2.0 * slope * slope - g * curve
        new = x - np.divide(2.0 * g * slope, denominator, out=np.full_like(x, np.inf), where=denominator != 0.0)
        inside = (new - lo) * (new - hi) < 0.0
        x = np.where(done, x, np.where(inside, new, 0.5 * (lo + hi)))
    return x, done


def multisection(fun: Function, lo: ArrayLike, width: ArrayLike, lo_positive: ArrayLike, sections: int,
                 steps: int) -> tuple[FloatArray, FloatArray]:
    """Narrow the brackets [lo, lo + width] of sign changes of fun (fun(lo) > 0 where
    lo_positive): each step evaluates fun at sections + 1 even points of every bracket at
    once (fun((K, sections + 1) points) -> values) and keeps the first sub-interval whose
    end has left lo's sign.  Returns the narrowed lo and width (width / sections^steps)."""
    lo, width, lo_positive = (np.array(v) for v in np.broadcast_arrays(np.asarray(lo, dtype=float),
                                                                       np.asarray(width, dtype=float),
                                                                       np.asarray(lo_positive, dtype=bool)))
    fractions = np.arange(sections + 1) / sections
    for _ in range(steps):
        points = lo[:, None] + width[:, None] * fractions
        same = (np.asarray(fun(points)) > 0.0) == lo_positive[:, None]
        first = np.clip(np.argmin(same, axis=1) - 1, 0, sections - 1)
        lo, width = points[np.arange(len(lo)), first], width / sections
    return lo, width
