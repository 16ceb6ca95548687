"""Task panel of the rounded pad (``resources/ui/pad.ui``): profile, length, top and bottom
rounds with units, method, live preview, OK / Cancel.

Nothing in the document changes while the panel is open: the preview is the rounded solid's
edges, drawn with temporary Coin nodes, computed (and checked) a moment after the last change of
a field.  OK makes the pad, or changes the edited one, in one undo step through console lines
(``Gui.doCommand``); Cancel leaves the document as it was.
"""

import os

import FreeCADGui
from PySide import QtGui

from freecad_euler.app.feature_proxy import transaction
from freecad_euler.core.methods import METHODS
from freecad_euler.gui import console
from freecad_euler.gui.messages import CONTEXT, translate
from freecad_euler.gui.selection import is_euler_feature
from freecad_euler.gui.task_panel import ERROR_STYLE, TaskPanel

UI_FILE = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                       "resources", "ui", "pad.ui")
#: Milliseconds after the last change of a field before the preview is computed again.
SPINS = {"length": "lengthSpin", "top": "topSpin", "top_down": "topDownSpin", "bottom": "bottomSpin",
         "bottom_down": "bottomDownSpin"}


def load_form():
    """The panel's form from the Qt Designer file (FreeCAD's loader knows its Gui widgets)."""
    return FreeCADGui.PySideUic.loadUi(UI_FILE)


def default_sizes(profile):
    """Length and top round for a new pad: a quarter of the profile's larger extent, a fifth of that."""
    box = profile.Shape.BoundBox
    length = round(max(box.XLength, box.YLength, box.ZLength) / 4.0, 1) or 1.0
    return length, round(length / 5.0, 2)


class PadTaskPanel(TaskPanel):
    """A new rounded pad of ``profile``, or the edit of ``pad``."""

    def __init__(self, *, profile=None, pad=None):
        self.pad = pad
        self.profile = pad.Profile if pad is not None else profile
        if self.profile is None:
            raise ValueError(translate(CONTEXT, "no profile to pad"))
        super().__init__(self.profile.Document)
        self.form = load_form()
        self.form.setWindowTitle(translate(CONTEXT, "Rounded pad"))
        from freecad_euler.gui.icons import icon_path

        self.form.setWindowIcon(QtGui.QIcon(icon_path("EulerFillet_PadFeature")))
        self.result_label = self.form.findChild(QtGui.QLabel, "resultLabel")
        self.error_label = self.form.findChild(QtGui.QLabel, "errorLabel")
        self.error_label.setStyleSheet(ERROR_STYLE)
        self.error_label.setVisible(False)
        self.spins = {key: self.form.findChild(QtGui.QWidget, name) for key, name in SPINS.items()}
        self.method = self.form.findChild(QtGui.QComboBox, "methodCombo")
        self._fill(pad)
        self._preview_after_edits(self.spins.values(), [self.method])
        if pad is not None:
            self._hide([pad])
        self.update_preview()

    def _fill(self, pad):
        self.form.findChild(QtGui.QLabel, "profileLabel").setText(
            translate(CONTEXT, "Profile: <b>{}</b>").format(self.profile.Label))
        for entry in METHODS:
            self.method.addItem(translate(CONTEXT, entry.label), entry.value)
        if pad is not None:
            values = {key: float(getattr(pad, prop).Value) for key, prop in
                      (("length", "Length"), ("top", "Top"), ("top_down", "TopDown"), ("bottom", "Bottom"),
                       ("bottom_down", "BottomDown"))}
            method = pad.Method
        else:
            length, top = default_sizes(self.profile)
            values = dict(length=length, top=top, top_down=0.0, bottom=0.0, bottom_down=0.0)
            method = METHODS[0].value
        for key, value in values.items():
            self.spins[key].setProperty("rawValue", value)
        self.method.setCurrentIndex(max(self.method.findData(method), 0))

    # -- options ---------------------------------------------------------------
    def value(self, key):
        return float(self.spins[key].property("rawValue"))

    def options(self):
        """The arguments of make_rounded_pad for the current fields (a round: 0, s or (across, down))."""
        def side(across, down):
            across, down = self.value(across), self.value(down)
            return across if across == 0.0 or down in (0.0, across) else (across, down)

        return dict(length=self.value("length"), top=side("top", "top_down"), bottom=side("bottom", "bottom_down"),
                    method=self.method.itemData(self.method.currentIndex()))

    # -- preview ---------------------------------------------------------------
    def compute(self):
        from freecad_euler.app.pad_feature import build_pad, check_pad_options

        built = build_pad(self.profile, **check_pad_options(**self.options()))
        return built.solid, built

    def _show_result(self, built):
        if built is None:
            self.result_label.setText("")
            return
        surfaces = built.surfaces
        sizes = ", ".join(str(side.section.polygon_size) if side.section is not None else "-"
                          for side in (surfaces.top, surfaces.bottom))
        self.result_label.setText(translate(CONTEXT, "A valid G2 solid of {} faces; exact volume {} mm³; "
                                            "Euler polygon sizes (top, bottom): {}").format(
            len(built.solid.Faces), f"{surfaces.volume:.6g}", sizes))

    def _draw(self, solid):
        self.preview.show(solid)

    # -- the document change ---------------------------------------------------
    def apply(self):
        """Make the pad, or change the edited one, as one undo step, through console lines."""
        from freecad_euler.app.pad_feature import check_pad_options, option_properties

        options = self.options()
        if self.pad is None:
            name = translate(CONTEXT, "Rounded pad")
            lines = [console.call("make_rounded_pad", self.profile, **options, **console.container_keywords())]
        else:
            name = translate(CONTEXT, "Edit rounded pad")
            lines = console.assign(self.pad, option_properties(check_pad_options(**options)))
        with transaction(self.doc, name):
            added = console.new_objects(self.doc, lines + [console.recompute()])
        if self.pad is None:
            self.pad = next(o for o in added if is_euler_feature(o, "EulerPad"))
