"""User-visible strings of the App layer are marked for translation, as FreeCAD's modules do:
every property description in the feature tables is QT_TRANSLATE_NOOP("App::Property", ...),
the context in which FreeCAD's property view translates descriptions."""
import ast
from pathlib import Path

import pytest

import FreeCAD
import Part

import freecad_euler
from freecad_euler.app import fillet_feature

APP = Path(fillet_feature.__file__).parent
SIZES = APP.parent / "core" / "sizes.py"
FEATURES = ("fillet_feature.py", "blend_feature.py", "comb_feature.py", "pad_feature.py", "edge_fillet_feature.py")


def property_docs(path):
    """(property name, description node) of every ("App::Property...", name, doc, ...) tuple."""
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if (isinstance(node, ast.Tuple) and len(node.elts) >= 3 and isinstance(node.elts[0], ast.Constant)
                and str(node.elts[0].value).startswith("App::Property")):
            yield node.elts[1].value, node.elts[2]


def is_marked(node):
    return (isinstance(node, ast.Call) and getattr(node.func, "id", None) == "QT_TRANSLATE_NOOP"
            and isinstance(node.args[0], ast.Constant) and node.args[0].value == "App::Property")


@pytest.mark.parametrize("name", FEATURES)
def test_property_descriptions_are_marked(name):
    docs = list(property_docs(APP / name))
    assert len(docs) >= 4
    unmarked = [prop for prop, node in docs if not is_marked(node) and not is_size_description(node)]
    assert unmarked == []


def is_size_description(node):
    """``size_kind_of(...).description``: a size kind's description, marked in core/sizes.py."""
    return isinstance(node, ast.Attribute) and node.attr == "description"


def test_size_kind_texts_are_marked():
    """The size kinds' panel labels ("EulerFillet") and property descriptions ("App::Property")
    are QT_TRANSLATE_NOOP calls in core/sizes.py (the core's own no-op marker, found by lupdate)."""
    tree = ast.parse(SIZES.read_text())
    table, = [n.value for n in ast.walk(tree) if isinstance(n, ast.Assign)
              and any(getattr(t, "id", None) == "_TEXTS" for t in n.targets)]
    assert len(table.values) == 4
    for row in table.values:
        label, description = row.elts[1], row.elts[2]
        assert is_marked(description)
        assert getattr(label.func, "id", None) == "QT_TRANSLATE_NOOP" and label.args[0].value == "EulerFillet"


def test_the_marks_leave_the_text_as_it_is(doc):
    """QT_TRANSLATE_NOOP only marks: the stored descriptions are the English texts."""
    wire = doc.addObject("Part::Feature", "Wire")
    wire.Shape = Part.makePolygon([FreeCAD.Vector(*p) for p in ((0, 0, 0), (10, 0, 0), (10, 8, 0), (0, 0, 0))])
    fillet = freecad_euler.make_fillet(wire, size_mode="Setback", size=1.0)
    assert fillet.getDocumentationOfProperty("Corners") == "Corner numbers to round, across the wires (empty = all)"
