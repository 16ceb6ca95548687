"""Where the workbench's SVG icons are."""

from __future__ import annotations

import os

ICONS_DIR = os.path.join(
    os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "icons")


def icon_path(name: str) -> str:
    """Absolute path of ``icons/<name>.svg`` (``name`` with or without ``.svg``)."""
    if not name.endswith(".svg"):
        name += ".svg"
    return os.path.join(ICONS_DIR, name)


def qt_reads_svg() -> bool:
    """Whether Qt has its SVG image plugin: FreeCAD's style sheets draw check marks, and
    FreeCAD the tree icons of this workbench's objects, from SVG images."""
    from PySide import QtGui

    return b"svg" in [bytes(name.data()) for name in QtGui.QImageReader.supportedImageFormats()]


def warn_without_svg() -> None:
    """A report-view warning when Qt cannot read SVG images (check boxes then draw empty)."""
    import FreeCAD

    from .messages import CONTEXT, translate

    if not qt_reads_svg():
        FreeCAD.Console.PrintWarning(translate(
            CONTEXT, "Euler Fillet: Qt cannot read SVG images, so check boxes and icons draw empty; "
            "install Qt's SVG image plugin (Debian: qt6-svg-plugins or libqt5svg5)") + "\n")
