"""What the workbench's task panels share.

A panel draws a live preview while it is open (temporary Coin nodes, no
document change), shows failures as a red line in the panel (and in the
report view), makes its whole change in one undo step on OK and leaves the
document as it was on Cancel.  It is shown in the task view, or in a
floating window while another workbench's task dialog is open.
"""

from __future__ import annotations

import gc
import os
from typing import TYPE_CHECKING, Any, Iterable, Optional

import FreeCADGui
from PySide import QtCore, QtGui

from freecad_euler.core.curves.polygon import FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE
from freecad_euler.core.methods import METHODS, method_of
from freecad_euler.gui import messages, preview
from freecad_euler.gui.icons import icon_path
from freecad_euler.gui.messages import CONTEXT, translate

if TYPE_CHECKING:
    import FreeCAD

    from freecad_euler.core.methods import EulerMethod, MethodLike

ERROR_STYLE = "color: #b00020;"
#: Milliseconds after the last edit before a panel with costly previews (solids) redraws.
PREVIEW_DELAY = 250
#: The Qt Designer files of the task panels.
UI_DIR = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                      "resources", "ui")
#: The object name of every task panel's form (the GUI tests find the open panel by it).
FORM_NAME = "EulerFilletTaskPanel"


def ui_path(name: str) -> str:
    """Absolute path of ``resources/ui/<name>.ui``."""
    return os.path.join(UI_DIR, name + ".ui")


def load_form(name: str) -> QtGui.QWidget:
    """A task panel's form: the widgets of ``resources/ui/<name>.ui``, loaded by FreeCAD's
    loader (``FreeCADGui.PySideUic.loadUi``, which also makes FreeCAD's own widgets such as
    ``Gui::QuantitySpinBox``), in a frame made here.

    The loader makes the widgets in C++, where PySide does not see the top one deleted: a
    Python reference to it that outlives the panel (a script's, a test's) would be handed out
    again, stale, for a new widget at the same address.  The frame is made in Python, as the
    hand-made forms were: when it is deleted, PySide marks the wrappers of every widget in it
    deleted.  The widgets are found by object name (``findChild``), not as the attributes the
    loader adds to its form (it sets them only where the form's wrapper has none yet)."""
    # Wrappers of an earlier panel's widgets that only reference cycles keep alive (a closed
    # panel, its signal slots) go first: PySide hands such a wrapper, already marked deleted,
    # out again for a new widget made at the same address ("Internal C++ object already
    # deleted" while the panel is built, seen once in a run of the GUI suite).
    gc.collect()
    frame = QtGui.QWidget()
    frame.setObjectName(FORM_NAME)
    layout = QtGui.QVBoxLayout(frame)
    layout.setContentsMargins(0, 0, 0, 0)
    layout.addWidget(FreeCADGui.PySideUic.loadUi(ui_path(name)))
    return frame


class TaskPanel:
    """Preview, error line and OK / Cancel of a task panel.

    A subclass loads ``self.form`` from its Qt Designer file (``_load_form``),
    connects its widgets and provides:

    * ``compute()`` -> (shape, result) for the current options, raising on
      bad input;
    * ``_show_result(result)`` to describe a result in the form (``None``
      after a failure) and ``_draw(shape)`` to preview it;
    * ``apply()``, the document change made by OK.
    """

    def __init__(self, doc: FreeCAD.Document) -> None:
        self.doc = doc
        self.preview = preview.Preview(doc)
        self.result = None
        self.error = ""
        self._reported = ""
        self._hidden = []
        self.dialog = None      # the FloatingTaskDialog showing the panel, if any
        self.closed_with = None
        self.timer: Optional[QtCore.QTimer] = None   # the delayed preview's (_preview_after_edits)

    # -- the form -----------------------------------------------------------
    def _load_form(self, name: str, title: str, icon: str) -> QtGui.QWidget:
        """``self.form``: the form of ``resources/ui/<name>.ui`` (``load_form``) with the window
        title and icon, the result line and the (hidden, red) error line."""
        form = load_form(name)
        form.setWindowTitle(title)
        form.setWindowIcon(QtGui.QIcon(icon_path(icon)))
        self.form = form
        self.result_label = self._widget("resultLabel")
        self.error_label = self._widget("errorLabel")
        self.error_label.setStyleSheet(ERROR_STYLE)
        self.error_label.setVisible(False)
        return form

    def _preview_after_edits(self, spins: Iterable[QtGui.QWidget], combos: Iterable[QtGui.QComboBox]) -> None:
        """Redraw the preview PREVIEW_DELAY ms after the last change of these quantity spin
        boxes and combos (``self.timer``, which ``_changed`` restarts), so that typing a value
        builds one preview, not one per keystroke."""
        self.timer = QtCore.QTimer()
        self.timer.setSingleShot(True)
        self.timer.setInterval(PREVIEW_DELAY)
        self.timer.timeout.connect(self.update_preview)
        for spin in spins:
            QtCore.QObject.connect(spin, QtCore.SIGNAL("valueChanged(double)"), self._changed)
        for combo in combos:
            combo.currentIndexChanged.connect(self._changed)

    def _widget(self, name: str) -> QtCore.QObject:
        """The widget or layout of the form named ``name`` in its ``.ui`` file."""
        found = self.form.findChild(QtCore.QObject, name)
        if found is None:
            raise LookupError(f"the task panel's form has no widget {name!r}")
        return found

    @staticmethod
    def _fill_method_combo(combo: QtGui.QComboBox, method: MethodLike) -> None:
        """The methods as the combo's items (label, enumeration value), ``method`` (a method
        object, its key or its enumeration value) current."""
        for entry in METHODS:
            combo.addItem(translate(CONTEXT, entry.label), entry.value)
        combo.setCurrentIndex(max(combo.findData(method_of(method).value), 0))

    def current_method(self) -> EulerMethod:
        """The method chosen in the panel's method combo (``self.method``)."""
        return method_of(self.method.itemData(self.method.currentIndex()))

    @staticmethod
    def _init_max_polygon_size(spin: QtGui.QSpinBox, value: int) -> None:
        """The range of polygon sizes the core tries, and ``value``."""
        spin.setRange(FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE)
        spin.setValue(int(value))

    # -- the preview ---------------------------------------------------------
    def _changed(self, *_: Any) -> None:
        """A field changed: recompute the preview (a slot taking any signal's arguments), at
        once or, in a panel that delays it (``_preview_after_edits``), once the edits pause."""
        if self.timer is None:
            self.update_preview()
        else:
            self.timer.start()

    def update_preview(self) -> bool:
        """Recompute for the current values and redraw the preview; False after a failure."""
        self.clear_preview()
        try:
            shape, result = self.compute()
        except Exception as exc:        # every failure is shown as text, never raised
            self.result = None
            self._set_error(messages.error_text(exc))
            self._show_result(None)
            return False
        self.result = result
        self._set_error("")
        self._show_result(result)
        self._draw(shape)
        return True

    def clear_preview(self) -> None:
        """Remove the preview's drawing."""
        self.preview.clear()

    def _set_error(self, text: str) -> None:
        """Show ``text`` in the red error line (hidden when empty), in the report view once."""
        self.error = text
        self.error_label.setText(text)
        self.error_label.setVisible(bool(text))
        if text and text != self._reported:
            messages.report_error(text)
        self._reported = text

    def _hide(self, objects: Iterable[FreeCAD.DocumentObject]) -> None:
        """While the panel is open, hide the objects' drawings (Coin only, no document change)."""
        self._hidden = preview.hide_drawings(objects)

    def _restore_hidden(self) -> None:
        """Show again what ``_hide`` hid."""
        preview.restore_drawings(self._hidden)
        self._hidden = []

    # -- FreeCAD task dialog interface ---------------------------------------
    def getStandardButtons(self) -> QtGui.QDialogButtonBox.StandardButtons:
        """OK and Cancel (FreeCAD's task dialog interface)."""
        return QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel   # the flags, never int()

    def accept(self) -> bool:
        """Make the previewed change (``apply``); the preview is current, it is not computed again
        (a delayed preview still pending is computed now)."""
        if self.timer is not None and self.timer.isActive():
            self.timer.stop()
            self.update_preview()
        if self.result is None:
            messages.report_error(translate(CONTEXT, "nothing was changed: {}").format(self.error))
            return False
        try:
            self.apply()
        except Exception as exc:
            self._set_error(messages.error_text(exc))
            return False
        self._finish("accepted")
        return True

    def reject(self) -> bool:
        """Close the panel; the document stays as it was."""
        if self.timer is not None:
            self.timer.stop()
        self._finish("rejected")
        return True

    def _closes_by_reset_edit(self) -> bool:
        """Whether the panel may be closed by leaving the document's edit mode."""
        return True

    def _finish(self, how: str) -> None:
        """Remove the preview, show what was hidden and close the panel (``how``: "accepted" or
        "rejected", kept in ``closed_with``)."""
        self.clear_preview()
        self._restore_hidden()
        self.closed_with = how
        if self.dialog is not None:
            dialog, self.dialog = self.dialog, None
            dialog.done(0)
            return
        gui_doc = FreeCADGui.getDocument(self.doc.Name)
        if self._closes_by_reset_edit() and gui_doc is not None \
                and gui_doc.getInEdit() is not None:
            gui_doc.resetEdit()       # unsetEdit closes the dialog
        else:
            FreeCADGui.Control.closeDialog()


class FloatingTaskDialog(QtGui.QDialog):
    """A non-modal window with a task panel and OK / Cancel, for use while a
    task dialog of another workbench (the Sketcher's edit mode) is open."""

    def __init__(self, panel: TaskPanel) -> None:
        super().__init__(FreeCADGui.getMainWindow())
        self.setObjectName("EulerFilletFloatingDialog")
        self.setWindowTitle(panel.form.windowTitle())
        self.setWindowIcon(panel.form.windowIcon())
        self.setModal(False)
        self.setWindowModality(QtCore.Qt.NonModal)
        self.setAttribute(QtCore.Qt.WA_DeleteOnClose, True)
        self.panel = panel
        panel.dialog = self
        layout = QtGui.QVBoxLayout(self)
        layout.addWidget(panel.form)
        self.buttons = QtGui.QDialogButtonBox(QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel)
        layout.addWidget(self.buttons)
        self.buttons.accepted.connect(panel.accept)
        self.buttons.rejected.connect(panel.reject)

    def reject(self) -> None:
        """Esc or the window's close button: the panel's Cancel."""
        if self.panel.dialog is self:
            self.panel.reject()
        else:
            super().reject()


def floating_panel_open() -> bool:
    """True while a floating Euler Fillet panel is shown."""
    return any(w.isVisible() for w in FreeCADGui.getMainWindow().findChildren(
        QtGui.QDialog, "EulerFilletFloatingDialog"))


def open_panel(panel: TaskPanel) -> Optional[FloatingTaskDialog]:
    """Show ``panel`` in the task view, or floating if another task dialog is open."""
    if FreeCADGui.Control.activeDialog():
        dialog = FloatingTaskDialog(panel)
        dialog.show()
        return dialog
    FreeCADGui.Control.showDialog(panel)
    return None
