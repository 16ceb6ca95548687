"""Independent checks of a G1 Hermite blend, shared by the planar and space blend tests."""
from __future__ import annotations

import numpy as np

from fillet_checks import angle_between

SAMPLES = 4001
#: |kappa| steps below this times max |kappa| are sampling noise, not a change of direction.
NOISE = 1e-9
#: max |kappa| times the chord below this: a straight blend, its sampled curvature is rounding.
STRAIGHT = 1e-9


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
    """Assert the end points (1e-12 of the chord), end tangents (1e-10 rad), finiteness, G2
    joints between the pieces (same point, tangents within 1e-9 rad, curvature jump below
    1e-7 / chord) and a single extremum of the curvature over the whole blend (signed in
    the plane, |kappa| in space); return the measured figures (kappa sampled along all
    pieces in path order, extrema: of |kappa|, signed_extrema: of the signed curvature)."""
    ps, ts, pe, te = (np.asarray(v, dtype=float) for v in (ps, ts, pe, te))
    segments = blend.segments
    assert len(segments) == len(blend.pieces) >= 1
    chord = np.linalg.norm(pe - ps)
    ends, kappas = [], []
    for segment in segments:
        assert np.isfinite(segment.poles).all()
        p, d1, d2 = segment.derivatives(list(segment.domain), 2)
        ends.append((p, d1, d2))
        kappas.append(segment.curvature(segment.parameters(SAMPLES)))
    end_error = max(np.linalg.norm(ends[0][0][0] - ps), np.linalg.norm(ends[-1][0][1] - pe)) / chord
    tangent_error = max(angle_between(ends[0][1][0], ts), angle_between(ends[-1][1][1], te))
    assert end_error <= 1e-12, end_error
    assert tangent_error <= 1e-10, tangent_error
    for (pa, da, _), (pb, db, _), ka, kb in zip(ends, ends[1:], kappas, kappas[1:]):
        assert np.array_equal(pa[1], pb[0])
        assert angle_between(da[1], db[0]) <= 1e-9
        assert abs(ka[-1] - kb[0]) * chord <= 1e-7, (ka[-1], kb[0])
    kappa = np.concatenate(kappas)
    assert np.isfinite(kappa).all()
    straight = np.abs(kappa).max() * chord <= STRAIGHT
    extrema = 0 if straight else extremum_count(kappa)
    signed = signed_extremum_count(kappa) if len(ps) == 2 and not straight else extrema
    # the plane: the signed curvature has at most one extremum; space: |kappa| has
    assert signed <= 1, f"{signed} extrema of the curvature"
    return {"end": end_error, "tangent": tangent_error, "extrema": extrema, "kappa": kappa, "signed_extrema": signed}


def signed_extremum_count(kappa: np.ndarray) -> int:
    """Interior extrema of the sampled signed curvature."""
    steps = np.diff(kappa)
    steps = steps[np.abs(steps) > NOISE * max(np.abs(kappa).max(), 1e-300)]
    return int(np.count_nonzero(np.sign(steps[1:]) != np.sign(steps[:-1])))
