"""Input checks of every core entry point: each refusal is an InputError naming the
argument (and the corner) at fault, or a NoSolutionError where valid data cannot be rounded
(a corner too close to a reversal).

Numbers are real numbers only: booleans, strings, complex values and None are refused,
never converted.  Coordinates lie within +-MAX_COORDINATE; lengths (edges, sizes) are
at least MIN_LENGTH, so that their squares and cubes stay normal floating-point numbers; and a
fillet's first pole edge is at least RESOLUTION times the magnitude of its coordinates, so
that the rounding of the poles (POLE_ROUNDING relative to the coordinates) turns its end
tangent by less than MAX_TANGENT_ERROR.
"""
from __future__ import annotations

import numbers
from typing import Callable, Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .errors import InputError, NoSolutionError
from .curves.polygon import FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE, MIN_POLYGON_SIZE
from .numerics.vectors import unit_vector

FloatArray = NDArray[np.float64]

#: Corners turning less than this (rad) are nearly straight: left as they are, reported.
STRAIGHT_TOLERANCE = 1e-9
#: Corners turning more than pi minus this (rad) are near reversals: refused.
REVERSAL_TOLERANCE = 1e-3
#: Coordinates and sizes beyond this magnitude are refused (their differences could overflow).
MAX_COORDINATE = 1e100
#: Lengths below this are refused where their powers are formed (fillets: squared edge
#: lengths, |P'|^3 in the curvature): those powers would underflow and lose precision.
MIN_LENGTH = 1e-100
#: Chords below this are refused (blends, computed without squares): their poles' edges
#: (a chord over up to a few hundred) would come near the subnormal range.
MIN_CHORD = 1e3 * float(np.finfo(float).tiny)
#: Largest rounding of a computed pole, relative to the magnitude of the coordinates.
POLE_ROUNDING = 4.0 * np.finfo(float).eps
#: Largest end-tangent error (rad) a returned curve may have.
MAX_TANGENT_ERROR = 1e-9
#: Smallest first pole edge, relative to the coordinates' magnitude: the pole rounding over
#: it is at most MAX_TANGENT_ERROR.
RESOLUTION = POLE_ROUNDING / MAX_TANGENT_ERROR


def first_true(mask: NDArray[np.bool_]) -> Optional[int]:
    """Index of the first True in a 1-D mask, or None."""
    return int(np.argmax(mask)) if mask.any() else None


def is_real(value: object) -> bool:
    """A real number that is not a boolean."""
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


def real_array(values: ArrayLike, what: str, noun: str = "an array of numbers") -> FloatArray:
    """values as a float array, refusing anything but real numbers (no bool, str, complex)."""
    if isinstance(values, (str, bytes)):
        raise InputError(f"{what}: not {noun}: got the string {values!r}", argument=what)
    try:
        array = np.asarray(values)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{what}: not {noun} ({exc})", argument=what) from None
    kind = array.dtype.kind
    if kind == "O":
        bad = next((v for v in array.reshape(-1) if not is_real(v)), None)
        if bad is not None:
            raise InputError(f"{what}: not {noun}: got {bad!r}", argument=what)
    elif kind not in "iuf":
        names = {"b": "booleans", "c": "complex numbers", "U": "strings", "S": "strings"}
        raise InputError(f"{what}: not {noun}: got {names.get(kind, array.dtype.name)}", argument=what)
    return array.astype(float)


def as_points(points: ArrayLike, what: str) -> FloatArray:
    """A float (m, 2|3) array of finite points within +-MAX_COORDINATE."""
    array = real_array(points, what)
    if array.ndim != 2 or array.shape[1] not in (2, 3):
        raise InputError(f"{what}: expected points of 2 or 3 coordinates, got shape {array.shape}", argument=what)
    if not (np.abs(array) <= MAX_COORDINATE).all():
        k = first_true(~np.isfinite(array).all(axis=1))
        if k is not None:
            raise InputError(f"{what}: point {k} is not finite (NaN or infinity)", argument=what)
        k = first_true((np.abs(array) > MAX_COORDINATE).any(axis=1))
        raise InputError(f"{what}: point {k} has a coordinate beyond +-{MAX_COORDINATE:g}", argument=what)
    return array


def as_vector(value: ArrayLike, what: str, dim: int, noun: str = "an array of numbers") -> FloatArray:
    """One finite vector of dim coordinates (any magnitude)."""
    array = real_array(value, what, noun)
    if array.shape != (dim,):
        raise InputError(f"{what}: expected {dim} coordinates, got shape {array.shape}", argument=what)
    if not np.isfinite(array).all():
        raise InputError(f"{what}: not finite (NaN or infinity)", argument=what)
    return array


def as_point(value: ArrayLike, what: str, dim: int) -> FloatArray:
    """One finite point of dim coordinates within +-MAX_COORDINATE."""
    return as_points(as_vector(value, what, dim)[None], what)[0]


def check_tangent(value: ArrayLike, what: str, dim: int) -> FloatArray:
    """A finite, non-zero dim-vector, normalised."""
    v = as_vector(value, what, dim, "a vector of numbers")
    if not v.any():
        raise InputError(f"{what}: a tangent must be a non-zero vector", argument=what)
    return unit_vector(v)


def check_lengths(differences: FloatArray, name: Callable[[int], str], minimum: float = MIN_LENGTH) -> None:
    """Refuse differences (k, d) whose largest component is below minimum; name(i) names
    difference i."""
    k = first_true(np.abs(differences).max(axis=-1) < minimum)
    if k is not None:
        length = float(np.abs(differences[k]).max())
        if length == 0.0:
            raise InputError(f"{name(k)} has zero length", argument="points")
        raise InputError(
            f"{name(k)} is {length:.3g} long, below {minimum:.3g}: lengths that small lose precision in "
            f"floating point", argument="points"
        )


def check_chord(ps: ArrayLike, pe: ArrayLike, dim: int) -> tuple[FloatArray, FloatArray]:
    """P_S, P_E as finite dim-vectors within the core's coordinate range, at least
    MIN_CHORD apart."""
    p_s, p_e = as_point(ps, "P_S", dim), as_point(pe, "P_E", dim)
    if np.array_equal(p_s, p_e):
        raise InputError("P_S and P_E coincide: a blend needs a chord of non-zero length", argument="P_E")
    check_lengths((p_e - p_s)[None], lambda _: "the chord P_S P_E", MIN_CHORD)
    return p_s, p_e


def positive_sizes(values: ArrayLike, labels: Sequence[int], what: str,
                   upper: float = MAX_COORDINATE) -> FloatArray:
    """Sizes as floats, each a real number in [MIN_LENGTH, upper]."""
    sizes = real_array(values, what, "a number or a sequence of numbers").reshape(-1)
    k = first_true(~(np.isfinite(sizes) & (sizes > 0.0)))
    if k is not None:
        raise InputError(f"{what} must be a finite number > 0, got {float(sizes[k])!r}", argument=what, corner=labels[k])
    k = first_true(sizes > upper)
    if k is not None:
        range_text = "in (0, 0.5]" if upper == 0.5 else f"at most {upper:g}"
        raise InputError(f"{what} must be {range_text}, got {sizes[k]:g}", argument=what, corner=labels[k])
    k = first_true(sizes < MIN_LENGTH) if upper > 1.0 else None
    if k is not None:
        raise InputError(f"{what} {sizes[k]:.3g} is below {MIN_LENGTH:g}: sizes that small lose precision in "
                         f"floating point", argument=what, corner=labels[k])
    return sizes


def one_size(sizes: dict[str, object]) -> tuple[str, object]:
    """The one size argument given (name, value)."""
    given = [(k, v) for k, v in sizes.items() if v is not None]
    if len(given) != 1:
        names = ", ".join(sizes)
        found = ", ".join(k for k, _ in given) or "none"
        raise InputError(f"give exactly one size argument of {names} (got {found})", argument="size")
    return given[0]


def is_integer(value: object) -> bool:
    """A Python or numpy integer, not a boolean (a float such as 5.0 is not one, as FreeCAD's
    integer properties refuse it)."""
    return isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_))


def integer_in(value: object, what: str, low: int, high: int, automatic: bool = False) -> int:
    """An integer (``is_integer``) from low to high; with ``automatic``, also None or 0 (-> 0)."""
    if automatic and (value is None or (is_integer(value) and value == 0)):
        return 0
    if not (is_integer(value) and low <= value <= high):  # type: ignore[operator]
        allowed = f"{'0 (automatic) or ' if automatic else ''}a whole number from {low} to {high}"
        raise InputError(f"{what} must be {allowed}, got {value!r}", argument=what)
    return int(value)  # type: ignore[call-overload]


def check_max_polygon_size(value: object) -> int:
    """The automatic choice's search limit, in [FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE]."""
    return integer_in(value, "max_polygon_size", FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE)


def check_polygon_size(value: object) -> Optional[int]:
    """A fixed polygon size in [MIN_POLYGON_SIZE, MAX_POLYGON_SIZE], or None (None or 0:
    automatic)."""
    return integer_in(value, "polygon_size", MIN_POLYGON_SIZE, MAX_POLYGON_SIZE, automatic=True) or None


def flag(value: object, what: str) -> bool:
    """A boolean argument: True or False only."""
    if not isinstance(value, (bool, np.bool_)):
        raise InputError(f"{what} must be True or False, got {value!r}", argument=what)
    return bool(value)


def check_turning(alpha: FloatArray, labels: Sequence[int]) -> None:
    """Refuse straight (below STRAIGHT_TOLERANCE) and near-reversal corners."""
    if ((alpha >= STRAIGHT_TOLERANCE) & (alpha <= np.pi - REVERSAL_TOLERANCE)).all():
        return
    k = first_true(alpha < STRAIGHT_TOLERANCE)
    if k is not None:
        raise InputError("the edges are collinear, there is no corner to round", argument="points", corner=labels[k])
    k = first_true(alpha > np.pi - REVERSAL_TOLERANCE)
    if k is not None:
        raise NoSolutionError(f"turning angle {np.degrees(alpha[k]):.6g} deg is too close to a reversal (180 deg) to "
                              f"be rounded; leave the corner out", corner=labels[k])


def resolution_floor(magnitude: FloatArray) -> FloatArray:
    """The smallest first pole edge floating point resolves at coordinates of this magnitude:
    RESOLUTION times it, at least MIN_LENGTH."""
    return np.maximum(RESOLUTION * magnitude, MIN_LENGTH)


def check_resolved(first_edge: FloatArray, magnitude: FloatArray, setback: FloatArray, labels: Sequence[int]) -> None:
    """Refuse fillets whose first pole edge (per corner) floating point cannot resolve: below
    MIN_LENGTH, or below RESOLUTION times the magnitude of the corner's coordinates (valid
    data, no fillet at this size there: NoSolutionError, saying the smallest setback that
    fits, the first pole edge being proportional to the setback)."""
    floor = resolution_floor(magnitude)
    k = first_true(~(first_edge >= floor))
    if k is not None:
        least = setback[k] * floor[k] / first_edge[k] if first_edge[k] > 0 else float("inf")
        raise NoSolutionError(
            f"setback {setback[k]:.3g} is too small for coordinates of magnitude "
            f"{magnitude[k]:.3g}: its first pole edge {first_edge[k]:.3g} is below {floor[k]:.3g}, the "
            f"smallest that floating point resolves to {MAX_TANGENT_ERROR:g} rad of tangent; a setback of at "
            f"least {least * (1.0 + 1e-6):.4g} fits (or move the profile nearer the origin)", corner=labels[k])



#: Sines below this count as zero: parallel vectors (T_S = -T_E along the chord).
PARALLEL_TOLERANCE = 1e-12


def check_reversal(ts: FloatArray, te: FloatArray, chord: FloatArray) -> None:
    """Refuse unit tangents T_S = -T_E along the chord: the blend would have to reverse on
    its own chord (every plane through it, both turning senses, are equally good)."""
    c = unit_vector(chord)
    s = ts + te
    side = ts - (ts @ c) * c
    if np.sqrt(s @ s) <= PARALLEL_TOLERANCE and np.sqrt(side @ side) <= PARALLEL_TOLERANCE:
        raise InputError(
            "T_S = -T_E along the chord: the blend would have to reverse on its own chord, "
            "no plane and no turning sense is defined", argument="T_E"
        )
