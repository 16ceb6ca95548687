"""Independent checks of a G1 Hermite blend, shared by the planar and space blend tests."""
from __future__ import annotations

import numpy as np

from fillet_checks import angle_between
from freecad_euler.core import EulerFilletError

SAMPLES = 4001
#: |kappa| steps below this times max |kappa| are sampling noise, not a change of direction.
NOISE = 1e-9


def extremum_count(kappa: np.ndarray) -> int:
    """Interior extrema of the sampled unsigned curvature."""
    k = np.abs(kappa)
    steps = np.diff(k)
    steps = steps[np.abs(steps) > NOISE * max(k.max(), 1e-300)]
    return int(np.count_nonzero(np.sign(steps[1:]) != np.sign(steps[:-1])))


def is_monotone(kappa: np.ndarray) -> bool:
    """Signed curvature non-decreasing or non-increasing (sampled)."""
    steps = np.diff(kappa)
    tol = NOISE * max(np.abs(kappa).max(), 1e-300)
    return bool(steps.min() >= -tol or steps.max() <= tol)


def euler_polygon_errors(points: np.ndarray) -> tuple[float, float]:
    """(relative spread of the edge lengths, largest second difference of the turning angles)
    of a planar polygon (k, 2)."""
    edges = np.diff(points, axis=0)
    lengths = np.hypot(edges[:, 0], edges[:, 1])
    z = edges[:, 0] + 1j * edges[:, 1]
    theta = np.angle(z[1:] / z[:-1])
    spread = float((lengths.max() - lengths.min()) / lengths.mean())
    second = np.angle(np.exp(1j * np.diff(theta, 2)))  # turning angles are taken modulo 2 pi
    return spread, float(np.abs(second).max(initial=0.0))


def check_blend(blend, ps, ts, pe, te) -> dict:
    """Assert the end points (1e-12 of the chord), end tangents (1e-10 rad), finiteness and a
    single extremum of |kappa|; return the measured figures."""
    ps, ts, pe, te = (np.asarray(v, dtype=float) for v in (ps, ts, pe, te))
    (segment,) = blend.segments
    assert np.isfinite(segment.poles).all()
    chord = np.linalg.norm(pe - ps)
    lo, hi = segment.domain
    p, d1 = segment.derivatives([lo, hi], 1)
    end_error = max(np.linalg.norm(p[0] - ps), np.linalg.norm(p[1] - pe)) / chord
    tangent_error = max(angle_between(d1[0], ts), angle_between(d1[1], te))
    assert end_error <= 1e-12, end_error
    assert tangent_error <= 1e-10, tangent_error
    kappa = segment.curvature(segment.parameters(SAMPLES))
    assert np.isfinite(kappa).all()
    extrema = extremum_count(kappa)
    assert extrema <= 1, f"{extrema} extrema of |kappa|"
    return {"end": end_error, "tangent": tangent_error, "extrema": extrema, "kappa": kappa}


def solve_or_none(solver, data, method):
    """solver(*data, method=method), or None when it raises EulerFilletError (with a message);
    any other exception propagates."""
    try:
        return solver(*data, method=method)
    except EulerFilletError as exc:
        assert str(exc)
        return None
