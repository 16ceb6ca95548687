"""The README's generated tables are current, and its core example runs as written."""
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_generated_tables_are_current():
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "readme_tables.py"), "--check"], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


def test_core_example_in_readme_runs():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    block = re.search(r"## Core API.*?```python\n(.*?)```", text, re.S).group(1)
    namespace: dict = {}
    exec(compile(block, "README.md", "exec"), namespace)
    assert namespace["f"].degree == 5 and abs(namespace["f"].max_curvature - 0.4472) < 1e-4
    assert set(namespace["r"].column("degree").values()) == {3}
