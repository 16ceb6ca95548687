"""The user guide's generated tables are what the code computes (scripts/docs_tables.py)."""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_generated_tables_are_current():
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "docs_tables.py"), "--check"], capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    guide = (ROOT / "docs" / "user-guide.md").read_text(encoding="utf-8")
    assert "| 4 | 88.4589 | 154.6731 |" in guide      # n = 4: the largest turning each method's half passes
