"""docs/solids.md is what scripts/solids_report.py writes from the solids measured now.

On the FreeCAD version that wrote it, the whole text must be the same; on another version
(whose OpenCASCADE builds PartDesign's fillet its own way) the EulerPad's rows must be."""
import importlib.util
import re

import pytest


@pytest.fixture(scope="module")
def report(repo_root):
    spec = importlib.util.spec_from_file_location("solids_report", repo_root / "scripts" / "solids_report.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def rendered(report):
    return report.render(report.measure())


def test_docs_solids_is_current(report, rendered):
    import FreeCAD

    text, euler_lines = rendered
    written = report.MARKDOWN.read_text(encoding="utf-8")
    version = re.search(r"with FreeCAD ([0-9.]+);", written).group(1)
    assert len(euler_lines) == 6 and all(line in written for line in euler_lines)
    if version == ".".join(FreeCAD.Version()[:3]):
        assert text == written, "docs/solids.md is stale: run scripts/solids_report.py"


def test_the_figures_say_what_the_text_says(rendered):
    text, _ = rendered
    assert "| PartDesign fillet r = 2 | jumps from 0 to 0.5 |" in text
    assert "| EulerPad, Euler Bézier section | 26 | 48 | 0 | 12 |" in text
