"""Task panel of the Euler fillet: options, live preview, OK / Cancel.

One panel serves three uses:

* a new parametric ``EulerFillet`` of a polyline (commands
  ``EulerFillet_Bezier`` / ``EulerFillet_BSpline``);
* editing an existing one (double click in the tree);
* writing the fillets into a sketch (``EulerFillet_InSketch``).

While the panel is open nothing in the document changes: the preview is
drawn with temporary Coin nodes in the 3D view.  OK makes the whole change
in one undo step; Cancel removes the preview and leaves the document as it
was.  Errors are shown in the panel (and in the report view), never as a
traceback.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Iterable, NamedTuple, Optional, Sequence, Union

import FreeCAD
from PySide import QtCore, QtGui

from freecad_euler.app.feature_proxy import transaction
from freecad_euler.app.profile import corners_at
from freecad_euler.core.curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from freecad_euler.core.methods import BEZIER, BSPLINE
from freecad_euler.core.sizes import SIZE_KINDS, SizeKind, size_kind_of
from freecad_euler.gui import console, selection
from freecad_euler.gui.messages import CONTEXT, QT_TRANSLATE_NOOP, translate
from freecad_euler.gui.task_panel import TaskPanel

if TYPE_CHECKING:
    import Part

    from freecad_euler.core.methods import MethodLike

#: A corner_sizes entry: one size, or the (in, out) pair of an asymmetric setback.
CornerSize = Union[float, tuple[float, float]]


class CornerTexts(NamedTuple):
    """How the panel describes a method's rounded corners: ``note`` after a corner in the
    list, ``kind`` and ``value`` (the number per corner) in the result line; the fields are
    the corner's curve degree and Euler polygon size n."""

    note: str
    kind: str
    value: str


#: The texts per method: an Euler Bézier fillet's degree is chosen per corner, an Euler
#: B-spline fillet is always cubic, on a polygon of n chosen per corner.
CORNER_TEXTS = {
    BEZIER: CornerTexts(QT_TRANSLATE_NOOP("EulerFillet", "degree {degree}"),
                        QT_TRANSLATE_NOOP("EulerFillet", "degrees"), "{degree}"),
    BSPLINE: CornerTexts(QT_TRANSLATE_NOOP("EulerFillet", "cubic, n = {n}"),
                         QT_TRANSLATE_NOOP("EulerFillet", "cubic, polygon sizes n"), "{n}"),
}
TANGENT_TEXT = QT_TRANSLATE_NOOP("EulerFillet", "tangent joint, left as is")
DEFAULT_FRACTION = 0.25
#: Columns of the corner list: the checkable corner, its size and its outgoing setback.
CORNER_COLUMN, SIZE_COLUMN, OUT_COLUMN = range(3)


def combs_of(fillet: FreeCAD.DocumentObject) -> list[FreeCAD.DocumentObject]:
    """The CurvatureComb objects that show ``fillet``."""
    combs = []
    for parent in fillet.InList:
        if selection.is_euler_feature(parent, "CurvatureComb"):
            source = parent.Source
            if source is not None and source[0] is fillet:
                combs.append(parent)
    return combs


def display_decimals() -> int:
    """The number of decimals FreeCAD shows lengths with (Preferences, General, Units)."""
    return FreeCAD.ParamGet("User parameter:BaseApp/Preferences/Units").GetInt("Decimals", 2)


#: A size cell's text that the Size and Out columns show whole even while empty.
SIZE_SAMPLE = "000.000 mm"


def text_width(widget: QtGui.QWidget, text: str) -> int:
    """Pixels the widget's font needs for text, with a cell's margins (Qt 5 and 6)."""
    metrics = widget.fontMetrics()
    advance = metrics.horizontalAdvance(text) if hasattr(metrics, "horizontalAdvance") else metrics.width(text)
    return advance + 2 * metrics.averageCharWidth()


def size_text(value: float, is_length: bool) -> str:
    """A per-corner size cell: empty for 0 (the common size), a length with its unit or a number."""
    if not value:
        return ""
    return f"{float(value)!r} mm" if is_length else repr(float(value))   # exact: read back unchanged


def size_value(text: str, is_length: bool, vertex: int) -> float:
    """The number in a size cell (empty = 0): a length in mm (units allowed, a plain number is mm)
    or a plain number (fraction); ValueError naming the corner if it is neither."""
    text = text.strip()
    if not text:
        return 0.0
    try:
        quantity = FreeCAD.Units.Quantity(text)
    except (ValueError, RuntimeError):
        quantity = None
    unit = None if quantity is None else quantity.Unit
    if unit is not None and (unit == FreeCAD.Units.Unit() or (is_length and unit == FreeCAD.Units.Length)):
        return float(quantity.Value)
    wanted = translate(CONTEXT, "a length") if is_length else translate(CONTEXT, "a number")
    raise ValueError(translate(CONTEXT, "corner {}: size {!r} is not {}").format(vertex, text, wanted))


class FilletTaskPanel(TaskPanel):
    """The options form with its preview; ``accept`` / ``reject`` as FreeCAD expects."""

    def __init__(self, *, base: Optional[FreeCAD.DocumentObject] = None,
                 fillet: Optional[FreeCAD.DocumentObject] = None, corners: Optional[Sequence[int]] = None,
                 picked: Iterable[FreeCAD.Vector] = (), method: MethodLike = BEZIER, in_sketch: bool = False) -> None:
        """A new fillet of ``base`` (or fillets written into it, ``in_sketch``), or the edit of
        ``fillet``.  ``corners``: vertex indices to round; ``picked``: points (in the base's
        frame) of the vertices picked in the view, matched to the polyline's corners."""
        from freecad_euler.gui.view_fillet import base_object

        self.fillet = fillet
        self.in_sketch = bool(in_sketch)
        self.base = base_object(fillet) if fillet is not None else base
        if self.base is None:
            raise ValueError("no polyline to round")
        super().__init__(self.base.Document)
        from freecad_euler.app.profile import read_profile, tangent_corners

        if self.in_sketch:
            from freecad_euler.app.sketch_fillet import sketch_profile

            self.profile = sketch_profile(self.base)
        else:
            self.profile = read_profile(fillet.Base if fillet is not None else self.base)
        self.profile.check_has_corners()
        self.tangent = set(tangent_corners(self.profile))   # listed, not selectable
        self.base_corners = self.profile.picked    # named by the edited fillet's Base sub-elements
        if picked:
            corners = sorted({i for i in corners_at(picked, self.profile) if i is not None})

        options = self._initial_options(method, corners)
        self._build_form(options)
        if self.fillet is not None:     # the edited fillet and its combs are previewed instead
            self._hide([self.fillet] + combs_of(self.fillet))
        self.update_preview()

    # -- initial values ------------------------------------------------------
    def _initial_options(self, method: MethodLike, corners: Optional[Sequence[int]]) -> dict[str, Any]:
        """The form's first values: the edited fillet's, or the defaults (a fraction of 0.25,
        lengths a fifth of the shortest edge) for ``method`` and ``corners``."""
        shortest = self.profile.shortest_edge()
        values = {kind: 0.2 * shortest if kind.is_length else DEFAULT_FRACTION for kind in SIZE_KINDS}
        options = dict(method=method, size_mode=SizeKind.FRACTION, values=values,
                       corners=list(corners or []), corner_sizes={}, max_polygon_size=DEFAULT_MAX_POLYGON_SIZE,
                       polygon_size=0, comb=not self.in_sketch, comb_scale=0.0)
        fillet = self.fillet
        if fillet is not None:
            from freecad_euler.app.fillet_feature import corner_sizes_of

            picked = set(fillet.Corners) | set(self.base_corners)
            combs = combs_of(fillet)
            # the stored sizes follow Corners, or with Corners empty the corners picked on Base
            options["corner_sizes"] = corner_sizes_of(fillet, self.profile)
            options.update(method=fillet.Method, size_mode=size_kind_of(fillet.SizeMode),
                           corners=sorted(picked), max_polygon_size=fillet.MaxPolygonSize,
                           polygon_size=fillet.PolygonSize, comb=bool(combs),
                           comb_scale=combs[0].Scale if combs else 0.0)
            values[options["size_mode"]] = fillet.Size
        return options

    def interior_vertices(self) -> list[int]:
        """The vertices that can be corners, numbered across the wires (an open wire's ends
        and closed curves have none)."""
        return self.profile.corners

    def _base_text(self) -> str:
        """What the panel rounds: the polyline (its vertex count, open or closed) or the
        profile of several wires."""
        wires = self.profile.wires
        if len(wires) == 1:
            shape = translate(CONTEXT, "closed") if wires[0].closed else translate(CONTEXT, "open")
            return translate(CONTEXT, "Polyline: <b>{}</b> ({} vertices, {})").format(
                self.base.Label, len(wires[0].points), shape)
        return translate(CONTEXT, "Profile: <b>{}</b> ({} wires, {} vertices)").format(
            self.base.Label, len(wires), len(self.profile.names))

    # -- the form ------------------------------------------------------------
    def _build_form(self, options: dict[str, Any]) -> QtGui.QWidget:
        """The form of ``fillet.ui`` with the initial ``options``, wired to the preview."""
        form = self._load_form("fillet", translate(CONTEXT, "Euler fillet in sketch") if self.in_sketch
                               else translate(CONTEXT, "Euler fillet"),
                               "EulerFillet_InSketch" if self.in_sketch else "EulerFillet_Feature")
        self._widget("baseLabel").setText(self._base_text())
        self.method = self._widget("methodCombo")
        self._fill_method_combo(self.method, options["method"])
        self.size_mode = self._widget("sizeModeCombo")
        for kind in SIZE_KINDS:
            self.size_mode.addItem(translate(CONTEXT, kind.label), kind.enum_value)
        self.size_mode.setCurrentIndex(max(self.size_mode.findData(options["size_mode"].enum_value), 0))
        self.values = dict(options["values"])
        self.length, self.fraction = self._widget("sizeLength"), self._widget("sizeFraction")
        self._value_labels = (self._widget("sizeLengthLabel"), self._widget("sizeFractionLabel"))
        self.max_polygon_size = self._widget("maxPolygonSizeSpin")
        self._init_max_polygon_size(self.max_polygon_size, options["max_polygon_size"])
        self.polygon_size = int(options["polygon_size"])
        self.corner_list = self._widget("cornerList")
        self._fill_corner_list(options)
        self.all_button, self.none_button = self._widget("allCornersButton"), self._widget("noCornersButton")
        self.comb, self.comb_scale = self._widget("combCheck"), self._widget("combScale")
        self.comb.setChecked(bool(options["comb"]) and not self.in_sketch)
        self.comb_scale.setValue(float(options["comb_scale"]))
        self._widget("combBox").setVisible(not self.in_sketch)
        self._show_value_widget()
        self._connect()
        return form

    def _fill_corner_list(self, options: dict[str, Any]) -> None:
        """One row per interior vertex: the checkable corner (a tangent joint listed, not
        selectable), its size and its out size; the size columns keep room for a size."""
        vertices = self.interior_vertices()
        table = self.corner_list
        table.setRowCount(len(vertices))
        header = table.horizontalHeader()
        header.setSectionResizeMode(CORNER_COLUMN, QtGui.QHeaderView.Stretch)
        header.setMinimumSectionSize(text_width(table, SIZE_SAMPLE))   # empty cells stay wide enough
        for column in (SIZE_COLUMN, OUT_COLUMN):
            header.setSectionResizeMode(column, QtGui.QHeaderView.ResizeToContents)
        picked = set(options["corners"])
        is_length = options["size_mode"].is_length
        for row, vertex in enumerate(vertices):
            item = QtGui.QTableWidgetItem(self._corner_text(vertex, None))
            item.setData(QtCore.Qt.UserRole, vertex)
            if vertex in self.tangent:      # a tangent joint: listed, not selectable
                item.setFlags(QtCore.Qt.ItemIsSelectable)
                item.setText(self._corner_text(vertex, translate(CONTEXT, TANGENT_TEXT)))
            else:
                item.setFlags(QtCore.Qt.ItemIsEnabled | QtCore.Qt.ItemIsSelectable | QtCore.Qt.ItemIsUserCheckable)
                item.setCheckState(QtCore.Qt.Checked if not picked or vertex in picked
                                   else QtCore.Qt.Unchecked)
            table.setItem(row, CORNER_COLUMN, item)
            inner, outer = options["corner_sizes"].get(vertex, (0.0, 0.0))
            table.setItem(row, SIZE_COLUMN, QtGui.QTableWidgetItem(size_text(inner, is_length)))
            table.setItem(row, OUT_COLUMN, QtGui.QTableWidgetItem(size_text(outer, True)))

    def _connect(self) -> None:
        """Every field's change recomputes the preview."""
        self.method.currentIndexChanged.connect(self._changed)
        self.size_mode.currentIndexChanged.connect(self._mode_changed)
        QtCore.QObject.connect(self.length, QtCore.SIGNAL("valueChanged(double)"), self._size_changed)
        self.fraction.valueChanged.connect(self._size_changed)
        self.max_polygon_size.valueChanged.connect(self._changed)
        self.corner_list.itemChanged.connect(self._changed)
        self.all_button.clicked.connect(lambda: self._check_all(True))
        self.none_button.clicked.connect(lambda: self._check_all(False))
        self.comb.toggled.connect(self._changed)
        self.comb_scale.valueChanged.connect(self._changed)

    def _corner_text(self, vertex: int, info: Optional[str]) -> str:
        """A corner's cell text: "Vertex 2  (x, y)", then ``info`` if any."""
        decimals = display_decimals()
        x, y = (round(float(c), decimals) + 0.0 for c in self.profile.point(vertex)[:2])   # no "-0.00"
        text = translate(CONTEXT, "Vertex {}").format(vertex) + f"  ({x:.{decimals}f}, {y:.{decimals}f})"
        return text + (f"  —  {info}" if info else "")

    def _show_value_widget(self) -> None:
        """Show the length or the fraction field (and the Out column) for the chosen size kind,
        with its value."""
        kind = self.current_size_kind()
        is_length = kind.is_length
        self.length.blockSignals(True)
        self.fraction.blockSignals(True)
        if is_length:
            self.length.setProperty("rawValue", float(self.values[kind]))
        else:
            self.fraction.setValue(float(self.values[kind]))
        self.length.blockSignals(False)
        self.fraction.blockSignals(False)
        for widget, visible in ((self.length, is_length), (self.fraction, not is_length)):
            widget.setVisible(visible)
        for label, visible in zip(self._value_labels, (is_length, not is_length)):
            if label is not None:
                label.setVisible(visible)
        self.corner_list.setColumnHidden(OUT_COLUMN, not kind.takes_pairs)

    # -- current options -----------------------------------------------------
    def current_size_kind(self) -> SizeKind:
        """The size kind chosen in the panel."""
        return size_kind_of(self.size_mode.itemData(self.size_mode.currentIndex()))

    def current_size(self) -> float:
        """The common size of the chosen kind."""
        return float(self.values[self.current_size_kind()])

    def corner_items(self) -> list[QtGui.QTableWidgetItem]:
        """The corner column's items, one per interior vertex."""
        return [self.corner_list.item(row, CORNER_COLUMN) for row in range(self.corner_list.rowCount())]

    def selectable_items(self) -> list[QtGui.QTableWidgetItem]:
        """The corner column's items that can be checked (tangent joints cannot)."""
        return [item for item in self.corner_items() if item.data(QtCore.Qt.UserRole) not in self.tangent]

    def checked_corners(self) -> list[int]:
        """The vertex indices of the checked corners."""
        return [item.data(QtCore.Qt.UserRole) for item in self.selectable_items()
                if item.checkState() == QtCore.Qt.Checked]

    def corner_sizes(self) -> dict[int, tuple[float, float]]:
        """{vertex: (size, out size)} of the checked corners with a size of their own (0 = common)."""
        kind = self.current_size_kind()
        sizes = {}
        for row, item in enumerate(self.corner_items()):
            vertex = item.data(QtCore.Qt.UserRole)
            if vertex in self.tangent or item.checkState() != QtCore.Qt.Checked:
                continue
            inner = size_value(self.corner_list.item(row, SIZE_COLUMN).text(), kind.is_length, vertex)
            outer = (size_value(self.corner_list.item(row, OUT_COLUMN).text(), True, vertex)
                     if kind.takes_pairs else 0.0)
            if inner or outer:
                sizes[vertex] = (inner, outer)
        return sizes

    def corners_option(self) -> list[int]:
        """[] for all corners, else the checked vertex indices."""
        checked = self.checked_corners()
        return [] if len(checked) == len(self.selectable_items()) else checked

    def options(self) -> dict[str, Any]:
        """The options of make_fillet / fillet_sketch; corner_sizes (one number, or an (in, out)
        pair, per entry of corners) only where a corner has a size of its own."""
        options = dict(method=self.current_method().value, size_mode=self.current_size_kind().enum_value,
                       size=self.current_size(), corners=self.corners_option(),
                       polygon_size=self.polygon_size, max_polygon_size=int(self.max_polygon_size.value()))
        sizes = self.corner_sizes()
        if sizes:
            options["corners"] = self.checked_corners()
            options["corner_sizes"] = [self._corner_size_literal(*sizes.get(v, (0.0, 0.0)))
                                       for v in options["corners"]]
        return options

    @staticmethod
    def _corner_size_literal(inner: float, outer: float) -> CornerSize:
        """A corner_sizes entry: the number, or the (in, out) pair when the out size is given."""
        return (inner, outer) if outer else inner

    # -- reacting to the widgets ---------------------------------------------
    def _mode_changed(self, *_: Any) -> None:
        """Another size kind: its field and value, and a new preview."""
        self._show_value_widget()
        self._changed()

    def _size_changed(self, value: float) -> None:
        """The common size typed into the field of the chosen kind (length or fraction)."""
        self.values[self.current_size_kind()] = float(value)
        self._changed()

    def _check_all(self, state: bool) -> None:
        """Check (All) or uncheck (None) every selectable corner, then one new preview."""
        self.corner_list.blockSignals(True)
        for item in self.selectable_items():
            item.setCheckState(QtCore.Qt.Checked if state else QtCore.Qt.Unchecked)
        self.corner_list.blockSignals(False)
        self._changed()

    # -- computing and drawing -----------------------------------------------
    def compute(self) -> tuple[Part.Wire, Any]:
        """-> (placed Part.Wire, core result) for the current options; raises ValueError."""
        options = self.options()
        if self.selectable_items() and not self.checked_corners():
            raise ValueError(translate(CONTEXT, "no corner is selected; check at least one corner"))
        from freecad_euler.app.fillet_feature import build_fillet
        from freecad_euler.app.fillet_options import fillet_options
        from freecad_euler.app.profile import read_profile

        profile = self.profile if self.in_sketch else read_profile((self.base, []))
        return build_fillet(profile, fillet_options(**options))

    def _show_result(self, result: Any) -> None:
        """The degree (or polygon size) of each rounded corner, in the list and below it."""
        rounded = [r for r in result.corners.values() if r.status == "rounded"] if result is not None else []
        degrees = {r.vertex: r.degree for r in rounded}
        sizes = {r.vertex: r.polygon_size for r in rounded}
        skipped = set(result.skipped) if result is not None else set()
        refused = dict(result.refused) if result is not None else {}
        texts = CORNER_TEXTS[self.current_method()]
        self.corner_list.blockSignals(True)
        for item in self.corner_items():
            vertex = item.data(QtCore.Qt.UserRole)
            if vertex in degrees:
                info = translate(CONTEXT, texts.note).format(degree=degrees[vertex], n=sizes[vertex])
            elif vertex in refused:
                info = translate(CONTEXT, "left sharp: {}").format(refused[vertex].reason)
            elif vertex in self.tangent:
                info = translate(CONTEXT, TANGENT_TEXT)
            elif vertex in skipped:
                info = translate(CONTEXT, "nearly straight, left as is")
            else:
                info = None
            item.setText(self._corner_text(vertex, info))
        self.corner_list.blockSignals(False)
        if result is None:
            self.result_label.setText("")
            return
        values = ", ".join(f"{v}: " + texts.value.format(degree=degrees[v], n=sizes[v]) for v in sorted(degrees))
        self.result_label.setText(translate(CONTEXT, "{} corner(s) rounded; {} per corner: {}").format(
            len(degrees), translate(CONTEXT, texts.kind), values))

    def _draw(self, wire: Part.Wire) -> None:
        """Preview the rounded wire (and its comb if checked)."""
        self.preview.show(wire, comb=self.comb.isChecked(), comb_scale=self._comb_scale())

    def _closes_by_reset_edit(self) -> bool:
        """An edit (the fillet in edit mode) closes by leaving edit mode."""
        return self.fillet is not None

    # -- the document change -------------------------------------------------
    def apply(self) -> None:
        """Make the change in the document, as one undo step, through console lines."""
        options = self.options()
        if self.in_sketch:     # fillet_sketch is one undo step of its own
            console.run(self.doc, [console.call("fillet_sketch", self.base, **options),
                                   console.recompute()])
            return
        if self.fillet is None:
            name, lines = translate(CONTEXT, "Euler fillet"), self._create_lines(options)
        else:
            name, lines = translate(CONTEXT, "Edit Euler fillet"), self._update_lines(options)
        with transaction(self.doc, name):
            added = console.new_objects(self.doc, lines + [console.recompute()])
        if self.fillet is None:
            self.fillet = next(o for o in added if selection.is_euler_feature(o, "EulerFillet"))

    def _comb_scale(self) -> float:
        """The comb's tooth length per unit curvature (0 = automatic)."""
        return float(self.comb_scale.value())

    def _create_lines(self, options: dict[str, Any]) -> list[str]:
        """The console lines making the fillet (and its comb)."""
        where = console.container_keywords()
        lines = ["fillet = " + console.call("make_fillet", self.base, **options, comb=False, **where)]
        if self.comb.isChecked():
            lines.append(console.call("make_comb", console.Name("fillet"), scale=self._comb_scale(),
                                      **where))
        return lines

    def _update_lines(self, options: dict[str, Any]) -> list[str]:
        """The console lines setting the edited fillet's properties (and adding, updating or
        removing its combs)."""
        from freecad_euler.app.comb_feature import PROPERTIES as COMB_PROPERTIES
        from freecad_euler.app.fillet_options import fillet_options

        fillet = self.fillet
        lines = console.assign(fillet, {"Base": (self.base, [])})
        lines += console.assign(fillet, fillet_options(**options).properties())
        combs = combs_of(fillet)
        if not self.comb.isChecked():
            return lines + [f"App.ActiveDocument.removeObject({console.literal(c.Name)})" for c in combs]
        for comb in combs:
            lines += console.assign(comb, {COMB_PROPERTIES["scale"]: self._comb_scale()})
        if not combs:
            group = fillet.getParentGeoFeatureGroup()
            where = {"container": group} if group is not None else {}
            lines.append(console.call("make_comb", fillet, scale=self._comb_scale(), **where))
        return lines
