"""Fresnel integrals and the exact symmetric clothoid (Euler spiral) corner fillet.

Fresnel integrals: C(x) + i S(x) = integral_0^x exp(i pi t^2 / 2) dt, computed with the
power series for |x| < SERIES_LIMIT and with the continued fraction of the complementary
error function (modified Lentz) above; both reach about 1e-15, and the result is within
1e-12 for |x| <= 1e4 (beyond, rounding of pi x^2 / 2 dominates).

Clothoid corner (a corner turning alpha, setback L_S): each half is a clothoid from
curvature 0 with kappa(s) = c s, turning alpha / 2 over its length s1, so c s1^2 = alpha.
With the scale a = sqrt(pi / c), the half is a (C(s / a), S(s / a)) and ends at
t1 = s1 / a = sqrt(alpha / pi).  Its end lies on the bisector, the line through
B = (L_S, 0) normal to u = exp(i alpha / 2):  a (C(t1) cos(alpha/2) + S(t1) sin(alpha/2))
= L_S cos(alpha/2), so a = L_S / (C(t1) + S(t1) tan(alpha / 2)).  The other half is the
mirror image in the bisector.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError, NoSolutionError
from .polygon import as_xy, bisector_mirror

FloatArray = NDArray[np.float64]

#: Below this |x| the power series is used (its terms grow to at most e^(pi x^2 / 2) ~ 34).
SERIES_LIMIT = 1.5
#: Terms of the power series: the last one is below 1e-25 at SERIES_LIMIT.
SERIES_TERMS = 40
#: Convergence threshold and iteration limit of the continued fraction.
FRACTION_EPS = 1e-16
FRACTION_ITERATIONS = 200


def _fresnel_series(x: FloatArray) -> NDArray[np.complex128]:
    """C + iS = sum_k (i pi / 2)^k x^(2k + 1) / (k! (2k + 1))."""
    w = 0.5j * np.pi * x * x
    term = np.ones_like(w)
    total = term.copy()
    for k in range(1, SERIES_TERMS):
        term = term * w / k
        total = total + term / (2 * k + 1)
    return x * total


def _fresnel_fraction(x: FloatArray) -> NDArray[np.complex128]:
    """C + iS for x >= SERIES_LIMIT from the continued fraction of erfc (modified Lentz).

    C + iS = (1 + i)/2 [1 - exp(i pi x^2 / 2) (1 - i) x h] with
    h = 1 / (b0 + a1 / (b1 + a2 / (b2 + ...))), b_k = 1 - i pi x^2 + 4k, a_k = -(2k - 1) 2k.
    """
    b = 1.0 - 1j * np.pi * x * x
    tiny = 1e-300
    f = 1.0 / b
    d = f.copy()
    c = np.full_like(b, 1.0 / tiny)
    for k in range(1, FRACTION_ITERATIONS):
        a = -(2 * k - 1) * (2 * k)
        b = b + 4.0
        d = 1.0 / (a * d + b)
        c = b + a / c
        step = c * d
        f = f * step
        if np.all(np.abs(step - 1.0) < FRACTION_EPS):
            break
    else:
        raise NoSolutionError(f"fresnel: the continued fraction did not converge in {FRACTION_ITERATIONS} steps")
    phase = np.exp(0.5j * np.pi * x * x)
    return (0.5 + 0.5j) * (1.0 - phase * (1.0 - 1.0j) * x * f)


def fresnel(x: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Fresnel integrals (C(x), S(x)) with the pi t^2 / 2 normalisation; odd in x."""
    x = np.asarray(x, dtype=float)
    ax = np.abs(np.atleast_1d(x)).ravel()
    value = np.empty(ax.shape, dtype=complex)
    small = ax < SERIES_LIMIT
    value[small] = _fresnel_series(ax[small])
    if not small.all():
        value[~small] = _fresnel_fraction(ax[~small])
    value = value.reshape(x.shape) * np.where(x < 0.0, -1.0, 1.0)
    return value.real, value.imag


@dataclass(frozen=True, slots=True)
class ClothoidCorner:
    """Symmetric clothoid pair rounding a corner turning |alpha| at setback L_S.

    scale a = sqrt(pi / c); sharpness c = dkappa/ds on the first half; half_length s1;
    the closed-form measures of the whole fillet: kappa_max = c s1, length = 2 s1, bending
    energy = integral of kappa^2 ds = 2 c^2 s1^3 / 3, curvature variation = integral of
    kappa'^2 ds = 2 c^2 s1, deviation = |B - P_E|.  Canonical frame: P_S at the origin,
    T_S along +x, turning left, B = (L_S, 0).
    """

    alpha: float
    setback: float
    scale: float
    sharpness: float
    half_length: float
    kappa_max: float
    length: float
    bending_energy: float
    curvature_variation: float
    deviation: float
    apex: FloatArray

    def curvature(self, s: ArrayLike) -> FloatArray:
        """kappa(s) = c min(s, L - s) for arc length s in [0, L] from P_S."""
        s = np.asarray(s, dtype=float)
        return self.sharpness * np.minimum(s, self.length - s)

    def points(self, s: ArrayLike) -> FloatArray:
        """Points at arc lengths s in [0, L] (rows x, y), the second half mirrored."""
        s = np.asarray(s, dtype=float)
        first = s <= self.half_length
        c, sn = fresnel(np.where(first, s, self.length - s) / self.scale)
        z = self.scale * (c + 1j * sn)
        return as_xy(np.where(first, z, bisector_mirror(z, self.setback, self.alpha)))


def clothoid_corner(alpha: float, setback: float = 1.0) -> ClothoidCorner:
    """The exact symmetric clothoid fillet of a corner turning |alpha| (0 < |alpha| < pi)."""
    alpha = abs(float(alpha))
    if not 0.0 < alpha < np.pi:
        raise InputError(f"clothoid: the turning angle must be in (0, pi), got {alpha!r}", argument="alpha")
    if not (np.isfinite(setback) and setback > 0.0):
        raise InputError(f"clothoid: the setback must be a finite number > 0, got {setback!r}", argument="setback")
    t1 = np.sqrt(alpha / np.pi)
    c1, s1 = fresnel(t1)
    scale = setback / (float(c1) + float(s1) * np.tan(0.5 * alpha))
    sharpness = np.pi / scale**2
    half = scale * t1
    apex = scale * np.array([float(c1), float(s1)])
    return ClothoidCorner(
        alpha=alpha,
        setback=float(setback),
        scale=float(scale),
        sharpness=float(sharpness),
        half_length=float(half),
        kappa_max=float(sharpness * half),
        length=float(2.0 * half),
        bending_energy=float(2.0 * sharpness**2 * half**3 / 3.0),
        curvature_variation=float(2.0 * sharpness**2 * half),
        deviation=float(np.hypot(apex[0] - setback, apex[1])),
        apex=apex,
    )
