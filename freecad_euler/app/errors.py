"""The App layer's own error: the Sketcher rejecting a change (core.errors holds the others)."""
from __future__ import annotations

from freecad_euler.core.errors import EulerFilletError


class SketchRejectedError(EulerFilletError):
    """The Sketcher refused a change the workbench made to a sketch (its solver failed, or a
    constraint blocks it); the sketch is left as it was."""
