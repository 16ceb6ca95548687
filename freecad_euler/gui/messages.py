"""Readable error messages for the user: the report view plus a non-modal dialog.

Dialogs are never modal (nothing may block the event loop); the last one
shown is kept in ``LAST_DIALOG`` so that it can be inspected and closed.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING, Any, Callable, Optional, TypeVar

import FreeCAD

if TYPE_CHECKING:
    from PySide import QtGui

F = TypeVar("F", bound=Callable[..., Any])

translate = FreeCAD.Qt.translate               # translate(context, text), as FreeCAD's own modules
QT_TRANSLATE_NOOP = FreeCAD.Qt.QT_TRANSLATE_NOOP
CONTEXT = "EulerFillet"

TITLE = translate(CONTEXT, "Euler Fillet")
LAST_DIALOG = None


def report_error(message: str) -> None:
    """Write ``message`` to the report view as an error."""
    FreeCAD.Console.PrintError(f"{TITLE}: {message}\n")


def show_error(message: str, title: str = TITLE) -> Optional[QtGui.QMessageBox]:
    """Report ``message`` and show it in a non-modal warning dialog; returns the dialog."""
    global LAST_DIALOG
    report_error(message)
    if not FreeCAD.GuiUp:
        return None
    import FreeCADGui
    from PySide import QtCore, QtGui

    box = QtGui.QMessageBox(QtGui.QMessageBox.Warning, title, str(message),
                            QtGui.QMessageBox.Ok, FreeCADGui.getMainWindow())
    box.setModal(False)
    box.setWindowModality(QtCore.Qt.NonModal)
    box.setAttribute(QtCore.Qt.WA_DeleteOnClose, True)
    box.show()
    LAST_DIALOG = box
    return box


def close_last_dialog() -> Optional[str]:
    """Close the last error dialog, if one is open; returns its text (or None)."""
    global LAST_DIALOG
    box, LAST_DIALOG = LAST_DIALOG, None
    if box is None:
        return None
    try:
        text = box.text()
        box.close()
    except RuntimeError:    # already deleted by Qt
        return None
    return text


def error_text(exc: BaseException) -> str:
    """A one-line readable text of an exception (no traceback)."""
    text = str(exc).strip() or type(exc).__name__
    if not isinstance(exc, ValueError):
        text = f"{type(exc).__name__}: {text}"
    return text


def guarded(method: F) -> F:
    """Decorator for GUI entry points: any exception becomes a readable message.

    Input errors (``ValueError``) are shown as they are; anything else is shown
    as one line, and its traceback goes to the report view's log only.
    """
    @functools.wraps(method)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        """``method``, its exception shown as a message (then None)."""
        try:
            return method(*args, **kwargs)
        except Exception as exc:
            if not isinstance(exc, ValueError):
                import traceback

                FreeCAD.Console.PrintLog(traceback.format_exc())
            show_error(error_text(exc))
            return None

    return wrapper
