"""The README's quick-start example runs as written on a document that has what it names."""
import re
from pathlib import Path

import FreeCAD

from helpers import polyline_sketch

README = Path(__file__).resolve().parents[2] / "README.md"


def test_quick_start_example_in_readme_runs(doc, capsys):
    V = FreeCAD.Vector
    polyline_sketch(doc, [V(0, 0, 0), V(40, 0, 0), V(40, 30, 0), V(0, 30, 0)], name="Sketch")
    doc.recompute()
    block = re.search(r"## Quick start.*?```python\n(.*?)```", README.read_text(encoding="utf-8"), re.S).group(1)
    exec(compile(block, str(README), "exec"), {})
    assert capsys.readouterr().out.strip() == "[0, 1, 2, 3] [5, 5, 5, 5] []"
    kinds = sorted(o.Proxy.Type for o in doc.Objects if hasattr(o, "Proxy"))
    assert kinds == ["CurvatureComb", "EulerFillet"]
    assert all(o.isValid() for o in doc.Objects), [o.Name for o in doc.Objects if not o.isValid()]
