"""Hypothesis strategies the core's property tests share.  The values themselves are drawn
(angles, unit vectors, points, lengths, perturbations), never a seed, so that hypothesis
shrinks a failing case to a small one."""
import numpy as np
from hypothesis import assume
from hypothesis import strategies as st


def reals(low: float, high: float) -> st.SearchStrategy:
    """Finite floats in [low, high]."""
    return st.floats(low, high, allow_nan=False, allow_infinity=False)


#: An angle uniform on the circle.
ANGLES = reals(-np.pi, np.pi)


def direction(angle: float) -> np.ndarray:
    """The unit vector at `angle` in the plane."""
    return np.array([np.cos(angle), np.sin(angle)])


def _on_sphere(height_longitude) -> np.ndarray:
    z, phi = height_longitude
    r = np.sqrt(max(1.0 - z * z, 0.0))
    return np.array([r * np.cos(phi), r * np.sin(phi), z])


def unit_vectors(dim: int) -> st.SearchStrategy:
    """Unit vectors uniform on the circle (an angle) or on the sphere (Archimedes: the
    height uniform on [-1, 1], the longitude uniform)."""
    if dim == 2:
        return ANGLES.map(direction)
    return st.tuples(reals(-1.0, 1.0), ANGLES).map(_on_sphere)


def points(dim: int, low: float = -1.0, high: float = 1.0) -> st.SearchStrategy:
    """Points uniform in the box [low, high]^dim."""
    return st.tuples(*[reals(low, high)] * dim).map(np.array)


def vectors(dim: int, shortest: float = 0.1, longest: float = 3.0) -> st.SearchStrategy:
    """Vectors in a direction uniform on the circle / sphere, of length shortest ... longest
    (what a normal random vector is, without its rare tiny ones)."""
    return st.tuples(unit_vectors(dim), reals(shortest, longest)).map(lambda u_l: u_l[0] * u_l[1])


def noise(shape, amplitude: float = 3.0) -> st.SearchStrategy:
    """Factors in [-amplitude, amplitude] of the given shape (a relative perturbation's
    pattern; the tests scale it)."""
    count = int(np.prod(shape))
    return st.tuples(*[reals(-amplitude, amplitude)] * count).map(lambda v: np.reshape(np.array(v), shape))


def reverses_on_the_chord(ts, te, chord, tolerance: float = 1e-9) -> bool:
    """Unit tangents within `tolerance` of T_S = -T_E along the chord: the one G1 datum with
    no blend (core/checks.py refuses it), and its ill-posed neighbourhood."""
    c = np.asarray(chord, dtype=float) / np.linalg.norm(chord)
    s = np.asarray(ts) + np.asarray(te)
    side = np.asarray(ts) - (np.asarray(ts) @ c) * c
    return bool(np.linalg.norm(s) <= tolerance and np.linalg.norm(side) <= tolerance)


def assume_no_reversal(ts, te, chord) -> None:
    """Leave out the data of reverses_on_the_chord (invalid by definition)."""
    assume(not reverses_on_the_chord(ts, te, chord))


def along_the_chord_backwards(ts, te, chord, tolerance: float = 1e-9) -> bool:
    """A unit tangent within ``tolerance`` of pointing back along the chord: its angle to
    the chord is +pi or -pi, and the last bit decides which -- the blend turning one way
    round or the mirror image turning the other, equally fair.  Data there have two
    answers, which rotating the data may swap."""
    c = np.asarray(chord, dtype=float) / np.linalg.norm(chord)
    return any(float(np.linalg.norm(np.asarray(t) + c)) <= tolerance for t in (ts, te))


def assume_one_answer(ts, te, chord) -> None:
    """Leave out the data of along_the_chord_backwards (two mirror-image answers)."""
    assume(not along_the_chord_backwards(ts, te, chord))
