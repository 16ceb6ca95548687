"""Small Coin (pivy) builders shared by the view providers and the previews."""

from __future__ import annotations

from typing import TYPE_CHECKING, Iterable, Optional, Sequence, Union

import numpy as np

from pivy import coin

from freecad_euler.app.edge_geometry import is_line

if TYPE_CHECKING:
    import FreeCAD
    import Part

#: A run of 3D points: vectors, tuples or a (m, 3) array (a (k, m, 3) array is k runs).
PointRun = Union[np.ndarray, Sequence[Sequence[float]]]
#: An RGB colour, 0 to 1 (a fourth entry is ignored).
Color = Sequence[float]


def _unlit_node(color: Color, style: coin.SoNode, shape: coin.SoNode, *, overlay: bool,
                name: str) -> tuple[coin.SoSeparator, coin.SoCoordinate3]:
    """A separator (an ``SoAnnotation`` if ``overlay``) drawing ``shape`` in one flat colour.

    Returns the node and its (empty) ``SoCoordinate3``.
    """
    root = coin.SoAnnotation() if overlay else coin.SoSeparator()
    if name:
        root.setName(name)
    light = coin.SoLightModel()
    light.model = coin.SoLightModel.BASE_COLOR
    material = coin.SoBaseColor()
    material.rgb = tuple(color[:3])
    coords = coin.SoCoordinate3()
    for child in (style, light, material, coords, shape):
        root.addChild(child)
    return root, coords


def polylines_node(polylines: Iterable[PointRun], color: Color, width: float, *, overlay: bool = False,
                   name: str = "") -> coin.SoSeparator:
    """A separator drawing ``polylines`` (lists of 3D points) in one colour.

    ``overlay`` wraps it in an ``SoAnnotation`` so that it is drawn after,
    and on top of, everything else in the scene (solids do not hide it).
    """
    style = coin.SoDrawStyle()
    style.lineWidth = float(width)
    lines = coin.SoLineSet()
    root, coords = _unlit_node(color, style, lines, overlay=overlay, name=name)
    set_polylines(coords, lines, polylines)
    return root


def as_array(run: PointRun) -> np.ndarray:
    """A run of points (vectors, tuples or an array) -> float array; a (k, m, 3) array is k runs."""
    if isinstance(run, np.ndarray):
        return run
    return np.array([tuple(p)[:3] for p in run], dtype=float).reshape(-1, 3)


def transformed(runs: Iterable[PointRun], placement: FreeCAD.Placement) -> list[np.ndarray]:
    """Point runs mapped by ``placement`` (arrays, see ``as_array``)."""
    matrix = np.array(placement.toMatrix().A, dtype=float).reshape(4, 4)
    return [as_array(run) @ matrix[:3, :3].T + matrix[:3, 3] for run in runs]


def set_polylines(coords: coin.SoCoordinate3, lines: coin.SoLineSet, polylines: Iterable[PointRun]) -> None:
    """Fill ``coords`` and ``lines`` with the runs (see ``as_array``) of at least two points."""
    blocks = [as_array(run) for run in polylines]
    blocks = [block.reshape(-1, *block.shape[-2:]) for block in blocks
              if block.size and block.shape[-2] >= 2]
    coords.point.setNum(0)
    lines.numVertices.setNum(0)
    if blocks:
        points = np.concatenate([block.reshape(-1, 3) for block in blocks])
        counts = [block.shape[1] for block in blocks for _ in range(len(block))]
        coords.point.setValues(0, len(points), points.tolist())
        lines.numVertices.setValues(0, len(counts), counts)


def points_node(points: Iterable[Sequence[float]], color: Color, size: float, *, overlay: bool = False,
                name: str = "") -> coin.SoSeparator:
    """A separator drawing ``points`` as dots of ``size`` pixels."""
    style = coin.SoDrawStyle()
    style.pointSize = float(size)
    dots = coin.SoPointSet()
    root, coords = _unlit_node(color, style, dots, overlay=overlay, name=name)
    pts = [tuple(p)[:3] for p in points]
    if pts:
        coords.point.setValues(0, len(pts), pts)
    dots.numPoints = len(pts)
    return root


def labels_node(points: Iterable[Sequence[float]], texts: Iterable[str], color: Color, *,
                name: str = "") -> coin.SoAnnotation:
    """An overlay of screen-aligned texts, one beside each point."""
    root = coin.SoAnnotation()
    if name:
        root.setName(name)
    material = coin.SoBaseColor()
    material.rgb = tuple(color[:3])
    root.addChild(material)
    for point, text in zip(points, texts):
        group = coin.SoSeparator()
        move = coin.SoTranslation()
        move.translation = tuple(point)[:3]
        label = coin.SoText2()
        label.string = "  " + text
        group.addChild(move)
        group.addChild(label)
        root.addChild(group)
    return root


def edge_polyline(edge: Part.Edge, count: int = 48) -> list[FreeCAD.Vector]:
    """Points along an edge (straight edges: their two ends)."""
    if is_line(edge):
        return [edge.Vertexes[0].Point, edge.Vertexes[-1].Point]
    return edge.discretize(Number=max(int(count), 2))


def shape_polylines(shape: Optional[Part.Shape], count: int = 48) -> list[list[FreeCAD.Vector]]:
    """Every edge of a shape as a list of points."""
    if shape is None or shape.isNull():
        return []
    return [edge_polyline(edge, count) for edge in shape.Edges]
