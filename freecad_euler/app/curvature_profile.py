"""Curvature against arc length along a chain of Part edges: the data of the curvature graph.

The edges are chained end to start (``edge_geometry.chains``) and sampled
along the travel; s is the arc length from the chain's start, kappa the
curvature: signed in the chain's plane when the chain is planar (positive
where the chain turns counter-clockwise about the plane's normal n,
n taken towards the source's own z axis: a sketch's normal), unsigned in
space.  A joint is sampled on both sides (end of one edge, start of the
next), so that a jump of curvature at a joint (an arc fillet's step) shows.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Optional, Sequence, Union

import numpy as np

import FreeCAD
import Part

from freecad_euler.app.comb_feature import MAX_SAMPLES, source_edges
from freecad_euler.app.edge_geometry import JOIN_TOLERANCE, EdgeCurve, arc_lengths, chains, is_line, sample_edge
from freecad_euler.app.polyline_source import Base, object_label
from freecad_euler.core.checks import integer_in
from freecad_euler.core.errors import InputError

PROFILE_SAMPLES = 201       # samples per curved edge (a straight edge: its two ends)
PLANE_TOLERANCE = 1e-9      # relative to the chain's size

#: What a curvature profile follows: a base (``polyline_source.Base``), a Part shape, or a list of these.
ProfileSource = Union[Base, Part.Shape, Sequence[Union[Base, Part.Shape]]]


@dataclass(frozen=True)
class CurvatureProfile:
    """Curvature along one chain of edges (lengths in mm, curvature in 1/mm)."""

    arc_length: np.ndarray      # (k,) from the chain's start, non-decreasing
    curvature: np.ndarray       # (k,) signed in the plane (planar chains), else unsigned
    points: np.ndarray          # (k, 3) global points of the samples
    joints: np.ndarray          # arc length of each joint between consecutive edges
    closed: bool
    normal: Optional[np.ndarray]   # the plane's unit normal the sign refers to; None in space

    @property
    def planar(self) -> bool:
        """Whether the chain lies in a plane (the curvature is then signed)."""
        return self.normal is not None

    @property
    def length(self) -> float:
        """The chain's length (mm)."""
        return float(self.arc_length[-1])

    @property
    def max_curvature(self) -> float:
        """The largest curvature (1/mm; signed on a planar chain)."""
        return float(self.curvature.max())

    @property
    def min_curvature(self) -> float:
        """The smallest curvature (1/mm; signed on a planar chain)."""
        return float(self.curvature.min())

    @property
    def smallest_radius(self) -> float:
        """1 / max |kappa| (infinite on a straight chain)."""
        peak = float(np.abs(self.curvature).max())
        return 1.0 / peak if peak > 0 else float("inf")

    def point_at(self, s: float) -> np.ndarray:
        """The point at arc length s (clipped to the chain), between the nearest samples."""
        s = min(max(float(s), 0.0), self.length)
        i = int(np.clip(np.searchsorted(self.arc_length, s, side="right"), 1, len(self.arc_length) - 1))
        s0, s1 = self.arc_length[i - 1], self.arc_length[i]
        w = 0.0 if s1 <= s0 else (s - s0) / (s1 - s0)
        return (1.0 - w) * self.points[i - 1] + w * self.points[i]


SOURCES = "an object with a shape, (object, [\"Edge1\", ...]), a Part shape, or a list of these"


def _has_shape(obj: Any) -> bool:
    """Whether obj is a live document object (or anything) with a Shape; a deleted object is not."""
    try:
        return hasattr(obj, "Shape")
    except ReferenceError:
        return False


def _shown(source: Any) -> str:
    """repr(source), or what it is when it cannot be shown (a deleted document object)."""
    try:
        return repr(source)
    except ReferenceError:
        return "a deleted object"


def _is_link(source: Any) -> bool:
    """Whether ``source`` is ``(object with a shape, sub-element names)``."""
    return isinstance(source, tuple) and len(source) == 2 and _has_shape(source[0])


def profile_edges(source: ProfileSource, depth: int = 0) -> tuple[list[Part.Edge], str, np.ndarray]:
    """The edges of a curvature profile's source, how to name them, and the source's z axis.

    Parameters
    ----------
    source : object, (object, list of str), Part.Shape, or a list of these
        An object (all its edges), ``(object, ["Edge1", ...])``, a Part edge or shape, or a
        list of any of these (not nested further).
    depth : int
        0 for the source itself, 1 inside its list (where no further list is taken).

    Returns
    -------
    (list of Part.Edge, str, ndarray of shape (3,))
        The edges; their name in messages; the z axis of the (first) object's placement,
        (0, 0, 1) for a Part shape, towards which a planar chain's normal is taken.

    Raises
    ------
    InputError
        For anything else, or an empty list.
    """
    if isinstance(source, Part.Shape):
        return list(source.Edges), "the edges", np.array([0.0, 0.0, 1.0])
    if _has_shape(source) or _is_link(source):
        obj = source[0] if _is_link(source) else source
        axis = obj.Placement.Rotation.multVec(FreeCAD.Vector(0, 0, 1))
        return source_edges(source), object_label(obj), np.array(tuple(axis))
    if depth > 0 or isinstance(source, (str, bytes)) or not isinstance(source, (list, tuple)):
        raise InputError(f"curvature profile: the source must be {SOURCES}, got {_shown(source)}", argument="source")
    parts = [profile_edges(item, depth + 1) for item in source]
    if not parts:
        raise InputError("curvature profile: no source given", argument="source")
    return ([e for edges, _, _ in parts for e in edges], ", ".join(p[1] for p in parts), parts[0][2])


def plane_normal(points: np.ndarray, axis: np.ndarray) -> Optional[np.ndarray]:
    """Unit normal of the plane through ``points`` (k, 3), oriented towards ``axis``.

    The plane is the points' least-squares plane (the smallest singular direction of the
    centred points); points on a line or at one point take ``axis`` itself (as a unit vector).

    Parameters
    ----------
    points : ndarray, shape (k, 3)
    axis : ndarray, shape (3,)
        The direction the normal is taken towards (a normal perpendicular to it: the one
        whose largest component is positive).

    Returns
    -------
    ndarray of shape (3,), or None
        None if the points leave the plane by more than PLANE_TOLERANCE times their largest
        extent along an axis (and more than JOIN_TOLERANCE).
    """
    centred = points - points.mean(axis=0)
    _, spread, rows = np.linalg.svd(centred, full_matrices=False)
    size = float(spread[0]) if len(spread) else 0.0
    if size == 0.0 or spread[1] <= PLANE_TOLERANCE * size:      # a point or a straight chain
        normal = axis / np.linalg.norm(axis)
    else:
        normal = rows[2]
        gap = np.abs(centred @ normal).max()
        if gap > max(PLANE_TOLERANCE * np.ptp(points, axis=0).max(), JOIN_TOLERANCE):
            return None
    dot = float(normal @ axis)
    if dot < 0 or (abs(dot) <= PLANE_TOLERANCE and normal[np.argmax(np.abs(normal))] < 0):
        normal = -normal
    return normal


def curvature_profile(source: ProfileSource, samples: int = PROFILE_SAMPLES) -> CurvatureProfile:
    """Curvature against arc length along the chain of ``source``'s edges -> CurvatureProfile.

    Parameters
    ----------
    source : object, (object, list of str), Part.Shape, or a list of these
        An object (all its edges), ``(object, ["Edge1", ...])``, a Part edge or shape, or a
        list of these.  The edges must form one chain (open or closed).
    samples : int
        Samples per curved edge, 2 to ``comb_feature.MAX_SAMPLES`` (a straight edge: its
        two ends).

    Returns
    -------
    CurvatureProfile
        Signed curvature if the chain is planar (module docstring), else unsigned.

    Raises
    ------
    InputError
        For a source that is none of these, no edges, edges forming several chains, or bad
        ``samples``.
    """
    samples = integer_in(samples, "samples", 2, MAX_SAMPLES)
    edges, label, axis = profile_edges(source)
    if not edges:
        raise InputError(f"{label}: no edges to show the curvature of", argument="source")
    found = chains(edges)
    if len(found) != 1:
        raise InputError(f"{label}: the edges form {len(found)} separate chains; the curvature profile follows one "
                         "chain", argument="source")
    closed, chain = found[0]
    rows = []
    for edge, forward in chain:
        curve = EdgeCurve(edge)
        row = sample_edge(edge, 2 if is_line(edge) else samples, forward, curve)
        rows.append((row, arc_lengths(curve, row.parameters)))
    points = np.concatenate([row.points for row, _ in rows])
    normal = plane_normal(points, axis)
    starts = np.concatenate([[0.0], np.cumsum([s[-1] for _, s in rows])])
    arc = np.concatenate([start + s for start, (_, s) in zip(starts, rows)])
    kappa = np.concatenate([row.curvature if normal is None else row.signed_curvature(normal)
                            for row, _ in rows])
    joints = starts[1:-1] if not closed else np.concatenate([[0.0], starts[1:-1]])
    return CurvatureProfile(arc, kappa, points, joints, closed, normal)
