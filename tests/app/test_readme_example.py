"""The README's scripting example runs as written on a document that has what it names."""
import re
from pathlib import Path

import FreeCAD

from helpers import line, polyline_sketch, regular_polygon

README = Path(__file__).resolve().parents[2] / "README.md"


def test_scripting_example_in_readme_runs(doc):
    V = FreeCAD.Vector
    polyline_sketch(doc, [V(0, 0, 0), V(40, 0, 0), V(40, 30, 0), V(0, 30, 0)], name="Sketch")
    polyline_sketch(doc, regular_polygon(6), name="Sketch001")
    line(doc, V(0, -20, 0), V(20, -20, 0), "LineA")
    line(doc, V(40, -10, 5), V(60, -10, 5), "LineB")
    doc.recompute()
    block = re.search(r"### Scripting.*?```python\n(.*?)```", README.read_text(encoding="utf-8"), re.S).group(1)
    exec(compile(block, str(README), "exec"), {})
    kinds = sorted(o.Proxy.Type for o in doc.Objects if hasattr(o, "Proxy"))
    assert kinds == ["CurvatureComb", "CurvatureComb", "EulerBlend", "EulerFillet", "EulerFillet"]
    assert all(o.isValid() for o in doc.Objects), [o.Name for o in doc.Objects if not o.isValid()]
    assert len(doc.getObject("Sketch001").Shape.Wires) == 1
    assert sum(g.TypeId == "Part::GeomBSplineCurve" for g in doc.getObject("Sketch001").Geometry) == 6
