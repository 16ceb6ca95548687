"""Where the workbench's SVG icons are."""

import os

ICONS_DIR = os.path.join(
    os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "icons")


def icon_path(name):
    """Absolute path of ``icons/<name>.svg`` (``name`` with or without ``.svg``)."""
    if not name.endswith(".svg"):
        name += ".svg"
    return os.path.join(ICONS_DIR, name)
