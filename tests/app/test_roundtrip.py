"""Save, close, reopen (in this process and in a fresh FreeCADCmd), recompute: same shapes."""
import base64
import json
import os
import re
import shutil
import subprocess
import textwrap
import zipfile

import pytest

import FreeCAD

import freecad_euler
from helpers import (hexagon_sketch, max_vertex_gap, pentagram_sketch, polyline_sketch,  # noqa: F401
                     regular_polygon, vertex_points)

ROUND_TRIP_TOL = 1e-9

REOPEN_SCRIPT = textwrap.dedent("""
    import json, os
    import FreeCAD
    doc = FreeCAD.openDocument(os.environ["EULER_DOC"])
    out = {}
    for obj in doc.Objects:
        proxy = getattr(obj, "Proxy", None)
        if getattr(proxy, "Type", None) in ("EulerFillet", "CurvatureComb"):
            obj.touch()
    doc.recompute()
    for obj in doc.Objects:
        proxy = getattr(obj, "Proxy", None)
        if getattr(proxy, "Type", None) in ("EulerFillet", "CurvatureComb"):
            out[obj.Name] = {"type": proxy.Type, "module": type(proxy).__module__,
                             "state": list(obj.State),
                             "vertices": [tuple(v.Point) for v in obj.Shape.Vertexes],
                             "degrees": list(getattr(obj, "Degrees", []))}
    with open(os.environ["EULER_OUT"], "w") as f:
        json.dump(out, f)
""")


def _saved_objects(doc, sketch, method):
    fillet = freecad_euler.make_fillet(sketch, method=method, size_mode="EdgeFraction", size=1 / 3)
    comb = [o for o in fillet.InList if o.Proxy.Type == "CurvatureComb"][0]
    doc.recompute()
    return fillet, comb


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_reopen_in_same_process(tmp_path, method):
    doc = FreeCAD.newDocument("RoundTrip")
    fillet, comb = _saved_objects(doc, polyline_sketch(doc, regular_polygon(6)), method)
    expected = {o.Name: vertex_points(o.Shape) for o in (fillet, comb)}
    fillet_name, degrees = fillet.Name, list(fillet.Degrees)
    path = str(tmp_path / "roundtrip.FCStd")
    doc.saveAs(path)
    FreeCAD.closeDocument(doc.Name)
    reopened = FreeCAD.openDocument(path)
    try:
        for name in expected:
            obj = reopened.getObject(name)
            assert obj.Proxy.Type in ("EulerFillet", "CurvatureComb")
            obj.touch()
        reopened.recompute()
        for name, points in expected.items():
            obj = reopened.getObject(name)
            assert "Invalid" not in obj.State
            assert max_vertex_gap(vertex_points(obj.Shape), points) <= ROUND_TRIP_TOL, name
        assert list(reopened.getObject(fillet_name).Degrees) == degrees
    finally:
        FreeCAD.closeDocument(reopened.Name)


@pytest.mark.parametrize("method, degrees", [("Bezier", [7, 4] * 5), ("BSpline", [3] * 10)])
def test_reopen_in_fresh_freecadcmd(doc, tmp_path, pentagram_sketch, method, degrees):
    freecadcmd = shutil.which("freecadcmd") or shutil.which("FreeCADCmd")
    if freecadcmd is None:
        pytest.skip("freecadcmd is not installed")
    fillet, comb = _saved_objects(doc, pentagram_sketch, method)
    expected = {o.Name: vertex_points(o.Shape) for o in (fillet, comb)}
    path = tmp_path / "fresh.FCStd"
    doc.saveAs(str(path))
    script = tmp_path / "reopen.py"
    script.write_text(REOPEN_SCRIPT)
    out = tmp_path / "out.json"
    env = dict(os.environ, EULER_DOC=str(path), EULER_OUT=str(out))
    subprocess.run([freecadcmd, str(script)], env=env, check=True, timeout=300,
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    restored = json.loads(out.read_text())
    assert restored[fillet.Name]["module"] == "freecad_euler.app.fillet_feature"
    assert restored[comb.Name]["module"] == "freecad_euler.app.comb_feature"
    assert restored[fillet.Name]["degrees"] == degrees
    for name, points in expected.items():
        assert "Invalid" not in restored[name]["state"]
        gap = max_vertex_gap([tuple(p) for p in restored[name]["vertices"]], points)
        assert gap <= ROUND_TRIP_TOL, name


def test_proxies_keep_only_plain_data(doc, tmp_path, hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="Setback", size=1.0)
    comb = [o for o in fillet.InList if o.Proxy.Type == "CurvatureComb"][0]
    for proxy in (fillet.Proxy, comb.Proxy):
        state = proxy.dumps()
        assert json.loads(json.dumps(state)) == state
        assert proxy.__getstate__() == state
        twin = type(proxy).__new__(type(proxy))
        twin.loads(state)
        assert twin.Type == proxy.Type
    path = tmp_path / "plain.FCStd"
    doc.saveAs(str(path))
    xml = zipfile.ZipFile(path).read("Document.xml").decode()
    saved = {(module, cls): json.loads(base64.b64decode(value))
             for value, module, cls in re.findall(
                 r'<Python value="([^"]*)" encoded="yes" module="([^"]*)" class="([^"]*)"', xml)}
    assert saved == {("freecad_euler.app.fillet_feature", "EulerFillet"): {"Type": "EulerFillet", "Version": 2},
                     ("freecad_euler.app.comb_feature", "CurvatureComb"): {"Type": "CurvatureComb", "Version": 1}}
