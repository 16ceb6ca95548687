"""The examples gallery builds headless and every document reopens and recomputes cleanly."""
import importlib.util
import sys

import pytest

import FreeCAD

EXPECTED = ("hexagon", "pentagram", "slot", "cam", "space_polyline", "padded_sketch", "mixed_profile", "rounded_pad")


@pytest.fixture(scope="module")
def gallery(repo_root):
    spec = importlib.util.spec_from_file_location("gallery", repo_root / "scripts" / "gallery.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def built(gallery, tmp_path_factory):
    return gallery.build(tmp_path_factory.mktemp("gallery"), pictures=False)


def test_every_example_is_written(built):
    assert [p.stem for p in built] == list(EXPECTED)
    assert all(p.is_file() and p.stat().st_size > 0 for p in built)


@pytest.mark.parametrize("name", EXPECTED)
def test_document_reopens_and_recomputes(built, name):
    path = next(p for p in built if p.stem == name)
    doc = FreeCAD.openDocument(str(path))
    try:
        doc.recompute()
        broken = [o.Name for o in doc.Objects if {"Invalid", "Error"} & set(o.State)]
        assert not broken
        combs = [o for o in doc.Objects if o.Name.startswith("CurvatureComb")]
        assert combs and all(c.Shape.Edges for c in combs)
        if name == "padded_sketch":
            pad = doc.getObject("Pad")
            assert pad.Shape.isValid() and pad.Shape.Volume > 0.0
            assert any(e.Curve.TypeId == "Part::GeomBSplineCurve" for e in pad.Shape.Edges)
        else:
            fillet = doc.getObject("EulerFillet")
            assert fillet.Shape.isValid() and fillet.RoundedCorners
            assert all(d >= 3 for d in fillet.Degrees)
    finally:
        FreeCAD.closeDocument(doc.Name)


def test_the_paper_degrees(built):
    """Hexagon: degree-4 halves everywhere (Fig. 2); pentagram: 7 at the tips, 4 inside (Fig. 3)."""
    degrees = {}
    for name in ("hexagon", "pentagram"):
        doc = FreeCAD.openDocument(str(next(p for p in built if p.stem == name)))
        try:
            degrees[name] = list(doc.getObject("EulerFillet").Degrees)
        finally:
            FreeCAD.closeDocument(doc.Name)
    assert degrees["hexagon"] == [4] * 6
    assert degrees["pentagram"] == [7, 4] * 5
