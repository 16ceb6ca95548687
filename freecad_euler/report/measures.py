"""Quality measures of fillets, and the arc / clothoid / Euler comparison they feed.

Measures of a fillet given as Segment records (all integrals by integrate(), split at the
pieces' breaks, so kappa' may jump between pieces):

- kappa_max: the largest |kappa| over the samples (ends included; the Euler fillets'
  maximum is at the apex, an end of a piece);
- length; bending energy E = integral of kappa^2 ds; curvature variation
  V = integral of kappa'^2 ds inside the pieces (kappa' = dkappa/ds);
- deviation: the distance from the corner B to the curve (sampling, then Newton);
- extrema: the number of sign changes of kappa' along the fillet (strict extrema of
  kappa); a constant curvature has none;
- joint_jump: the curvature jump where the fillet meets the straight edges (kappa = 0
  there), the largest |kappa| at the fillet's two ends.  Where it is > 0, kappa' holds a
  Dirac delta and the integral of kappa'^2 over the rounded path is infinite (jumps
  below JUMP_TOLERANCE * kappa_max are rounding).

The circular arc (radius R = L_S / tan(alpha / 2)) and the clothoid are measured in closed
form.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from freecad_euler.core.curves.clothoid import clothoid_corner
from freecad_euler.core.fillets.corner import corner_fillet
from freecad_euler.core.curves.curvature import curvature, integrate
from freecad_euler.core.methods import BEZIER, BSPLINE, EulerMethod
from freecad_euler.core.curves.segments import Segment

FloatArray = NDArray[np.float64]

#: Samples per piece for kappa_max, extrema and the deviation's first guess.
SAMPLES = 513
#: |kappa'| or |kappa| below this fraction of its largest value counts as zero (no sign).
RATE_TOLERANCE = 1e-9
#: A joint jump below this fraction of kappa_max is rounding: the curvature is continuous.
JUMP_TOLERANCE = 1e-9
#: Newton steps refining the nearest point to the corner.
NEWTON_STEPS = 8
#: Turning angles of the report (degrees): 15 ... 165 and the paper's 72 and 144.
REPORT_ANGLES = tuple(sorted(set(range(15, 166, 15)) | {60, 72, 144}))
#: The "larger n" of the report's second Bézier and B-spline rows.
LARGER_N = 20


def curvature_rate(d1: ArrayLike, d2: ArrayLike, d3: ArrayLike) -> FloatArray:
    """dkappa/dt from P', P'', P''' (rows): signed in 2D, of the unsigned curvature in 3D.

    2D: kappa = (P' x P'') / |P'|^3, so kappa_t = (P' x P''') / |P'|^3
    - 3 (P' x P'') (P' . P'') / |P'|^5.  3D: with w = P' x P'', |w|_t = w . (P' x P''') / |w|.
    """
    d1, d2, d3 = (np.asarray(d, dtype=float) for d in (d1, d2, d3))
    speed2 = np.einsum("...i,...i->...", d1, d1)
    dot12 = np.einsum("...i,...i->...", d1, d2)
    if d1.shape[-1] == 2:
        cross = d1[..., 0] * d2[..., 1] - d1[..., 1] * d2[..., 0]
        cross_rate = d1[..., 0] * d3[..., 1] - d1[..., 1] * d3[..., 0]
    else:
        w = np.cross(d1, d2)
        cross = np.linalg.norm(w, axis=-1)
        with np.errstate(divide="ignore", invalid="ignore"):
            cross_rate = np.where(cross > 0.0, np.einsum("...i,...i->...", w, np.cross(d1, d3)) / cross, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        rate = cross_rate / speed2**1.5 - 3.0 * cross * dot12 / speed2**2.5
    return np.where(speed2 > 0.0, rate, 0.0)


def arc_length_rate(segment: Segment, t: ArrayLike) -> FloatArray:
    """dkappa/ds = (dkappa/dt) / |P'| at the parameters t."""
    _, d1, d2, d3 = segment.derivatives(t, 3)
    speed = np.linalg.norm(d1, axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(speed > 0.0, curvature_rate(d1, d2, d3) / speed, 0.0)


def path_integral(segments: Sequence[Segment], density: Callable[[Segment, FloatArray], FloatArray]) -> float:
    """Sum over the pieces of the integral of density(piece, t) dt, split at each piece's breaks."""
    return float(sum(integrate(lambda t, seg=seg: density(seg, t), seg.breaks) for seg in segments))


def bending_energy(segments: Sequence[Segment]) -> float:
    """Integral of kappa^2 ds over the pieces: of kappa^2 |P'| dt."""
    def density(seg: Segment, t: FloatArray) -> FloatArray:
        _, d1, d2 = seg.derivatives(t, 2)
        return curvature(d1, d2) ** 2 * np.linalg.norm(d1, axis=-1)
    return path_integral(segments, density)


def curvature_variation(segments: Sequence[Segment]) -> float:
    """Integral of (dkappa/ds)^2 ds inside the pieces: of (dkappa/dt)^2 / |P'| dt."""
    def density(seg: Segment, t: FloatArray) -> FloatArray:
        _, d1, d2, d3 = seg.derivatives(t, 3)
        speed = np.linalg.norm(d1, axis=-1)
        return curvature_rate(d1, d2, d3) ** 2 / np.where(speed > 0.0, speed, np.inf)
    return path_integral(segments, density)


def path_length(segments: Sequence[Segment]) -> float:
    """Sum of the pieces' arc lengths."""
    return float(sum(seg.length() for seg in segments))


def sampled(segments: Sequence[Segment], samples: int = SAMPLES) -> list[FloatArray]:
    """Parameters of each piece: its breaks and samples - 1 even steps between consecutive ones."""
    return [np.unique(np.concatenate([np.linspace(a, b, samples) for a, b in zip(seg.breaks[:-1], seg.breaks[1:])]))
            for seg in segments]


def max_curvature(segments: Sequence[Segment], samples: int = SAMPLES) -> float:
    """Largest |kappa| over the sampled parameters (piece ends included)."""
    return float(max(np.abs(seg.curvature(t)).max() for seg, t in zip(segments, sampled(segments, samples))))


def curvature_extrema(segments: Sequence[Segment], samples: int = SAMPLES) -> int:
    """Number of strict curvature extrema: sign changes of dkappa/ds along the pieces.

    Samples where kappa' or kappa is zero to RATE_TOLERANCE (relative) carry no sign: the
    unsigned 3D curvature has no defined slope where it vanishes.
    """
    params = sampled(segments, samples)
    rate = np.concatenate([arc_length_rate(seg, t) for seg, t in zip(segments, params)])
    kappa = np.abs(np.concatenate([seg.curvature(t) for seg, t in zip(segments, params)]))
    scale = np.abs(rate).max()
    if not scale > 0.0:
        return 0
    signed = (np.abs(rate) > RATE_TOLERANCE * scale) & (kappa > RATE_TOLERANCE * kappa.max())
    signs = np.sign(rate[signed])
    return int(np.count_nonzero(signs[1:] != signs[:-1]))


def distance_to(segments: Sequence[Segment], point: ArrayLike, samples: int = SAMPLES) -> float:
    """Distance from a point to the curve: the nearest sample, refined by Newton on (P - B) . P'."""
    point = np.asarray(point, dtype=float)
    best = np.inf
    for seg, t in zip(segments, sampled(segments, samples)):
        gaps = np.linalg.norm(seg.points(t) - point, axis=-1)
        k = int(np.argmin(gaps))
        lo, hi = t[max(k - 1, 0)], t[min(k + 1, len(t) - 1)]
        u = t[k]
        for _ in range(NEWTON_STEPS):
            p, d1, d2 = (v[0] for v in seg.derivatives(u, 2))
            slope = d1 @ d1 + (p - point) @ d2
            if not slope > 0.0:
                break
            u = float(np.clip(u - (p - point) @ d1 / slope, lo, hi))
        best = min(best, float(gaps[k]), float(np.linalg.norm(seg.points(u)[0] - point)))
    return best


@dataclass(frozen=True, slots=True)
class FilletMeasures:
    """The comparison's columns for one fillet (see the module notes)."""

    kappa_max: float
    length: float
    bending_energy: float
    variation_inside: float
    deviation: float
    extrema: int
    joint_jump: float

    @property
    def is_g2(self) -> bool:
        """Curvature continuous at the joints (jump below JUMP_TOLERANCE * kappa_max)."""
        return self.joint_jump <= JUMP_TOLERANCE * self.kappa_max

    @property
    def curvature_variation(self) -> float:
        """Integral of kappa'^2 ds over the rounded path: infinite where kappa jumps at a joint."""
        return self.variation_inside if self.is_g2 else np.inf


def measure_fillet(segments: Sequence[Segment], corner: ArrayLike, samples: int = SAMPLES) -> FilletMeasures:
    """Measures of the fillet pieces rounding the corner point B (straight edges around)."""
    first, last = segments[0], segments[-1]
    ends = np.abs([first.curvature(first.domain[0])[0], last.curvature(last.domain[1])[0]])
    return FilletMeasures(
        kappa_max=max_curvature(segments, samples),
        length=path_length(segments),
        bending_energy=bending_energy(segments),
        variation_inside=curvature_variation(segments),
        deviation=distance_to(segments, corner, samples),
        extrema=curvature_extrema(segments, samples),
        joint_jump=float(ends.max()),
    )


def arc_measures(alpha: float, setback: float = 1.0) -> FilletMeasures:
    """The circular-arc fillet (G1) in closed form: R = L_S / tan(alpha / 2).

    kappa = 1/R, length R alpha, E = alpha / R, V = 0 inside (kappa jumps by 1/R at both
    joints), deviation = |B - centre| - R = R (1 / cos(alpha / 2) - 1), no strict extremum.
    """
    alpha = abs(float(alpha))
    radius = setback / np.tan(0.5 * alpha)
    return FilletMeasures(
        kappa_max=float(1.0 / radius),
        length=float(radius * alpha),
        bending_energy=float(alpha / radius),
        variation_inside=0.0,
        deviation=float(radius * (1.0 / np.cos(0.5 * alpha) - 1.0)),
        extrema=0,
        joint_jump=float(1.0 / radius),
    )


def clothoid_measures(alpha: float, setback: float = 1.0) -> FilletMeasures:
    """The symmetric clothoid pair's measures (closed forms of clothoid.py)."""
    pair = clothoid_corner(alpha, setback)
    return FilletMeasures(
        kappa_max=pair.kappa_max,
        length=pair.length,
        bending_energy=pair.bending_energy,
        variation_inside=pair.curvature_variation,
        deviation=pair.deviation,
        extrema=1,
        joint_jump=0.0,
    )


def canonical_corner(alpha: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Corner A, B, C with B at the origin, AB along +x, turning left by |alpha|."""
    alpha = abs(float(alpha))
    return np.array([-2.0, 0.0]), np.zeros(2), 2.0 * np.array([np.cos(alpha), np.sin(alpha)])


@dataclass(frozen=True, slots=True)
class ComparisonRow:
    """One curve type at one corner: label, kind ("arc", "clothoid", "bezier", "bspline"),
    Euler polygon size n (None for arc and clothoid), closed-form kappa_max, and the measures."""

    label: str
    kind: str
    polygon_size: Optional[int]
    closed_form_kappa: float
    measures: FilletMeasures
    segments: tuple[Segment, ...] = ()


def euler_row(alpha: float, setback: float, method: EulerMethod, polygon_size: Optional[int]) -> ComparisonRow:
    """Measure the Euler fillet (minimal n for polygon_size=None) of the canonical corner."""
    a, b, c = canonical_corner(alpha)
    fillet = corner_fillet(a, b, c, method=method, setback=setback, polygon_size=polygon_size)
    which = "minimal" if polygon_size is None else "fixed"
    return ComparisonRow(
        label=f"{method.label}, {which} n = {fillet.polygon_size}",
        kind=method.name,
        polygon_size=fillet.polygon_size,
        closed_form_kappa=abs(fillet.max_curvature),
        measures=measure_fillet(fillet.segments, b),
        segments=fillet.segments,
    )


def compare_corner(alpha: float, setback: float = 1.0, larger_n: int = LARGER_N) -> list[ComparisonRow]:
    """All six curve types at one corner: arc, clothoid, Bézier and B-spline (minimal n, larger_n)."""
    arc = arc_measures(alpha, setback)
    clothoid = clothoid_measures(alpha, setback)
    return [
        ComparisonRow("circular arc (G1)", "arc", None, arc.kappa_max, arc),
        ComparisonRow("clothoid pair", "clothoid", None, clothoid.kappa_max, clothoid),
        euler_row(alpha, setback, BEZIER, None),
        euler_row(alpha, setback, BEZIER, larger_n),
        euler_row(alpha, setback, BSPLINE, None),
        euler_row(alpha, setback, BSPLINE, larger_n),
    ]


def comparison(angles_deg: Sequence[float] = REPORT_ANGLES, setback: float = 1.0,
               larger_n: int = LARGER_N) -> dict[float, list[ComparisonRow]]:
    """compare_corner for each turning angle (degrees)."""
    return {float(angle): compare_corner(np.radians(angle), setback, larger_n) for angle in angles_deg}


def curvature_profile(segments: Sequence[Segment], samples: int = 201) -> tuple[FloatArray, FloatArray]:
    """(s, kappa) at samples even parameters of each piece; s from the first piece's start."""
    lengths, curvatures = [], []
    start = 0.0
    for seg in segments:
        t = seg.parameters(samples)
        steps = np.array([integrate(seg.speed, pair, pieces=1) for pair in zip(t[:-1], t[1:])])
        lengths.append(start + np.concatenate([[0.0], np.cumsum(steps)]))
        curvatures.append(seg.curvature(t))
        start = float(lengths[-1][-1])
    return np.concatenate(lengths), np.concatenate(curvatures)
