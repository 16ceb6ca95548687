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

``fun(x, index)`` maps the abscissae x of the problems ``index`` (indices into the batch)
to their values, one independent problem per element: each step evaluates only the
problems still active, so a batch costs what its slowest members need, not that times its
size.

>>> import numpy as np
>>> lo, hi = np.array([0.0, 1.0]), np.array([2.0, 3.0])
>>> target = np.array([2.0, 5.0])
>>> roots = illinois(lambda x, k: x * x - target[k], lo, hi)
>>> bool(np.allclose(roots, np.sqrt([2.0, 5.0]), rtol=1e-15))
True
"""
from __future__ import annotations

from typing import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]
Function = Callable[[FloatArray, NDArray[np.int_]], FloatArray]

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
    lo, hi, lo_positive = (np.array(v, ndmin=1) for v in np.broadcast_arrays(
        np.asarray(lo, dtype=float), np.asarray(hi, dtype=float), np.asarray(lo_positive, dtype=bool)))
    failed = np.zeros(lo.shape, dtype=bool)
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        index = np.flatnonzero((mid != lo) & (mid != hi) & ~failed)
        if not index.size:
            break
        value = np.asarray(fun(mid[index], index), dtype=float)
        failed[index] |= np.isnan(value)
        up = (value > 0.0) == lo_positive[index]
        lo[index] = np.where(up, mid[index], lo[index])
        hi[index] = np.where(up, hi[index], mid[index])
    return lo, hi, failed


def bisect(fun: Function, lo: ArrayLike, hi: ArrayLike, lo_positive: ArrayLike,
           steps: int = BISECTION_STEPS) -> FloatArray:
    """The midpoints of the brackets bisection narrows; NaN where fun gives NaN on the way."""
    lo, hi, failed = bisection(fun, lo, hi, lo_positive, steps)
    return np.where(failed, np.nan, 0.5 * (lo + hi))


def illinois(fun: Function, lo: ArrayLike, hi: ArrayLike, f_lo: ArrayLike | None = None,
             f_hi: ArrayLike | None = None, steps: int = ILLINOIS_STEPS, xtol: ArrayLike = 0.0,
             slope: float = np.inf) -> FloatArray:
    """Roots of fun in the brackets [lo, hi] (the signs of fun at the ends differ): regula
    falsi with the Illinois step (the value kept at an end twice in a row is halved), the
    secant point replaced by the midpoint where it falls outside, until fun is 0, the
    bracket is within 4 ulp (or xtol) or the iterate moves by 4 ulp at most.  f_lo, f_hi: fun at the ends, if known.  A
    bracket of a jump ends at the jump, or sooner with a bound on the slope: where
    |fun| at an iterate exceeds slope times the bracket's width, no root of |fun'| <= slope
    is in the bracket (a Lipschitz bound), and the element stops there."""
    lo, hi = (np.array(v, ndmin=1) for v in np.broadcast_arrays(np.asarray(lo, dtype=float),
                                                                 np.asarray(hi, dtype=float)))
    every = np.arange(lo.size)
    f_lo = np.array(np.broadcast_to(fun(lo, every) if f_lo is None else np.asarray(f_lo, dtype=float), lo.shape))
    f_hi = np.array(np.broadcast_to(fun(hi, every) if f_hi is None else np.asarray(f_hi, dtype=float), lo.shape))
    xtol = np.broadcast_to(np.asarray(xtol, dtype=float), lo.shape)
    side = np.zeros(lo.shape, dtype=int)
    x = np.full(lo.shape, np.nan)
    index = every
    with np.errstate(invalid="ignore", divide="ignore"):
        for _ in range(steps):
            a, b, fa, fb = lo[index], hi[index], f_lo[index], f_hi[index]
            previous = x[index]
            secant = (a * fb - b * fa) / (fb - fa)
            resolution = 4.0 * EPS * np.maximum(np.abs(a), np.abs(b))
            # a secant point within rounding of an end: that end is the root to rounding
            at_end = np.minimum(np.abs(secant - a), np.abs(secant - b)) <= resolution
            new = np.where((a < secant) & (secant < b), secant, 0.5 * (a + b))
            new = np.where(at_end, np.where(np.abs(secant - a) <= np.abs(secant - b), a, b), new)
            x[index] = new
            value = np.asarray(fun(new, index), dtype=float)
            stop = ((value == 0.0) | at_end | (b - a <= np.maximum(resolution, xtol[index]))
                    | (np.abs(new - previous) <= resolution) | np.isnan(value) | (np.abs(value) > slope * (b - a)))
            low = ~stop & ((value > 0.0) == (fa > 0.0))
            high = ~stop & ~low
            f_hi[index] = np.where(low & (side[index] == -1), 0.5 * fb, fb)
            f_lo[index] = np.where(high & (side[index] == 1), 0.5 * fa, fa)
            lo[index] = np.where(low, new, a)
            f_lo[index] = np.where(low, value, f_lo[index])
            hi[index] = np.where(high, new, b)
            f_hi[index] = np.where(high, value, f_hi[index])
            side[index] = np.where(low, -1, np.where(high, 1, side[index]))
            index = index[~stop]
            if not index.size:
                break
    return x


def halley(fun: Callable[[FloatArray, NDArray[np.int_]], tuple[FloatArray, FloatArray, FloatArray]], lo: ArrayLike,
           hi: ArrayLike, x: ArrayLike, tol: ArrayLike, steps: int = HALLEY_STEPS) -> tuple[FloatArray, BoolArray]:
    """Roots of g in the brackets [lo, hi] from x: Halley steps
    x - 2 g g' / (2 g'^2 - g g''), replaced by bisection where they leave the bracket, until
    |g| <= tol.  fun(x, index) -> (g, g', g'').  Returns the iterates and where |g| <= tol."""
    lo, hi, x = (np.array(v, ndmin=1) for v in np.broadcast_arrays(np.asarray(lo, dtype=float),
                                                                    np.asarray(hi, dtype=float),
                                                                    np.asarray(x, dtype=float)))
    tol = np.broadcast_to(np.asarray(tol, dtype=float), x.shape)
    every = np.arange(x.size)
    lo_positive = np.asarray(fun(lo, every)[0]) > 0.0
    done = np.zeros(x.shape, dtype=bool)
    index = every
    for _ in range(steps):
        g, slope, curve = fun(x[index], index)
        finished = np.abs(g) <= tol[index]
        done[index] = finished
        index, g, slope, curve = index[~finished], g[~finished], slope[~finished], curve[~finished]
        if not index.size:
            break
        a, b, xi = lo[index], hi[index], x[index]
        same = (g > 0.0) == lo_positive[index]
        a, b = np.where(same, xi, a), np.where(same, b, xi)
        lo[index], hi[index] = a, b
        denominator = 2.0 * slope * slope - g * curve
        new = xi - np.divide(2.0 * g * slope, denominator, out=np.full_like(xi, np.inf), where=denominator != 0.0)
        x[index] = np.where((new - a) * (new - b) < 0.0, new, 0.5 * (a + b))
    return x, done


def multisection(fun: Function, lo: ArrayLike, width: ArrayLike, lo_positive: ArrayLike, sections: int,
                 steps: int) -> tuple[FloatArray, FloatArray]:
    """Narrow the brackets [lo, lo + width] of sign changes of fun (fun(lo) > 0 where
    lo_positive): each step evaluates fun at sections + 1 even points of every bracket at
    once (fun(points (K, sections + 1), index) -> values) and keeps the first sub-interval
    whose end has left lo's sign.  Returns the narrowed lo and width (width / sections^steps)."""
    lo, width, lo_positive = (np.array(v, ndmin=1) for v in np.broadcast_arrays(
        np.asarray(lo, dtype=float), np.asarray(width, dtype=float), np.asarray(lo_positive, dtype=bool)))
    fractions = np.arange(sections + 1) / sections
    every = np.arange(lo.size)
    for _ in range(steps):
        points = lo[:, None] + width[:, None] * fractions
        same = (np.asarray(fun(points, every)) > 0.0) == lo_positive[:, None]
        first = np.clip(np.argmin(same, axis=1) - 1, 0, sections - 1)
        lo, width = points[every, first], width / sections
    return lo, width
