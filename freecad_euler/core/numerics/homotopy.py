"""Newton's method and a homotopy continuation for batches of small square systems.

A batch is K independent systems F_k(x_k; d_k) = 0 of m equations in m unknowns, each with
its own data d_k.  ``residual(x, data, rows)`` returns the residuals (K', m) and Jacobians
(K', m, m) of the systems ``rows`` (indices into the batch) at x (K', m) for their data
(K', q); solving a subset of the batch is how both functions skip what is done.

* ``newton``: Newton steps x - J^-1 F on all rows at once, a row stopping once
  max |F| <= tol (later steps work on the others only); rows whose Jacobian is singular
  or whose values are not finite stop unsolved (Deuflhard, Newton Methods for Nonlinear Problems, 2004, §2.1).
* ``continuation``: the natural-parameter homotopy d(lambda) = start + lambda (end - start),
  lambda: 0 -> 1, each step corrected by ``newton`` from the previous solution, the step
  doubled after a success and halved after a failure, per row (Allgower & Georg,
  Introduction to Numerical Continuation Methods, 1990, ch. 2); a row stops unsolved when
  its step falls below ``min_step`` (a fold of the path).

``project(x)`` maps iterates back to the domain (e.g. NaN where a length turned negative,
which makes the row fail).  No floating-point warning escapes: overflow and invalid values
are detected (non-finite residuals), not reported.

>>> import numpy as np
>>> def square(x, data, rows):            # x^2 = d, one equation per row
...     return x * x - data, 2.0 * x[..., None]
>>> x, ok = continuation(square, np.ones((2, 1)), np.ones((2, 1)), np.array([[4.0], [9.0]]), 8, 1e-14)
>>> bool(ok.all() and np.allclose(x[:, 0], [2.0, 3.0]))
True
"""
from __future__ import annotations

from typing import Callable, Optional

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]
Residual = Callable[[FloatArray, FloatArray, NDArray[np.int_]], tuple[FloatArray, FloatArray]]

#: |det J| below this counts as singular.
SINGULAR = 1e-300
#: Smallest homotopy step before a row gives up.
MIN_STEP = 1.0 / 64.0


def newton(residual: Residual, x: FloatArray, data: FloatArray, rows: NDArray[np.int_], iterations: int, tol: float,
           project: Optional[Callable[[FloatArray], FloatArray]] = None) -> tuple[FloatArray, BoolArray]:
    """Newton steps on the systems rows from x (K', m), each system until max |F| <= tol,
    its values are not finite or its Jacobian is singular (then it stops unsolved); returns
    the iterates and where max |F| <= tol."""
    x = np.array(x, dtype=float)
    done = np.zeros(len(x), dtype=bool)
    active = np.arange(len(x))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        for _ in range(iterations):
            r, jac = residual(x[active], data[active], rows[active])
            size = np.abs(r).max(axis=-1)
            finished = size <= tol
            done[active] = finished
            singular = ~(np.abs(np.linalg.det(np.where(np.isfinite(jac), jac, 0.0))) >= SINGULAR)
            still = ~finished & np.isfinite(size) & np.isfinite(jac).all(axis=(1, 2)) & ~singular
            if not still.any():
                break
            active, r, jac = active[still], r[still], jac[still]
            x[active] = x[active] - np.linalg.solve(jac, r[..., None])[..., 0]
            if project is not None:
                x[active] = project(x[active])
    return x, done


def continuation(residual: Residual, x: FloatArray, start: FloatArray, end: FloatArray, iterations: int, tol: float,
                 rows: Optional[NDArray[np.int_]] = None, min_step: float = MIN_STEP,
                 project: Optional[Callable[[FloatArray], FloatArray]] = None) -> tuple[FloatArray, BoolArray]:
    """Continue the solutions x (K, m) at the data start (K, q) along start + lambda
    (end - start) to lambda = 1 (module docstring); rows: the systems' indices in the batch
    (default 0 ... K - 1).  Returns the iterates and where lambda = 1 was reached."""
    x = np.array(x, dtype=float)
    rows = np.arange(len(x)) if rows is None else np.asarray(rows)
    lam = np.zeros(len(x))
    step = np.ones(len(x))
    active = np.ones(len(x), dtype=bool)
    while active.any():
        idx = np.flatnonzero(active)
        target = np.minimum(lam[idx] + step[idx], 1.0)
        data = start[idx] + (end[idx] - start[idx]) * target[:, None]
        trial, ok = newton(residual, x[idx], data, rows[idx], iterations, tol, project)
        x[idx[ok]] = trial[ok]
        lam[idx[ok]] = target[ok]
        step[idx] = np.where(ok, np.minimum(2.0 * step[idx], 1.0), 0.5 * step[idx])
        active = (lam < 1.0) & (step >= min_step)
    return x, lam >= 1.0
