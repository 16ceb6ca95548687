"""Regenerate the generated tables of docs/user-guide.md (between <!-- NAME:begin --> and <!-- NAME:end -->).

The degree table is computed from the core's critical angles (`make report` runs this).

    /usr/bin/python3 scripts/docs_tables.py           rewrite docs/user-guide.md
    /usr/bin/python3 scripts/docs_tables.py --check   exit 1 if docs/user-guide.md is out of date
"""
from __future__ import annotations

import os
import re
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from freecad_euler.core import REVERSAL_TOLERANCE, critical_angle  # noqa: E402

GUIDE = os.path.join(ROOT, "docs", "user-guide.md")


def _angle(value: float) -> str:
    if value >= np.pi - REVERSAL_TOLERANCE:
        return "every corner (< 180)"
    return f"{np.degrees(value):.4f}"


def angle_table(first: int = 4, last: int = 20) -> str:
    """Markdown: per n, the largest turning angle whose half passes the monotonicity test."""
    lines = [
        "| n | Euler Bézier (degree n): largest turning angle, deg | Euler B-spline (n-polygon half): largest turning angle, deg |",
        "|---:|---:|---:|",
    ]
    for n in range(first, last + 1):
        lines.append(f"| {n} | {_angle(critical_angle(n, 'bezier'))} | {_angle(critical_angle(n, 'bspline'))} |")
    return "\n".join(lines)


def generated_sections() -> dict[str, str]:
    """Every generated section of the user guide, by marker name."""
    return {"angle-table": angle_table()}


def render(text: str, sections: dict[str, str]) -> str:
    """The guide's text with each marked section replaced by its generated content."""
    for name, body in sections.items():
        pattern = re.compile(rf"(<!-- {name}:begin -->\n).*?(<!-- {name}:end -->)", re.S)
        if not pattern.search(text):
            raise SystemExit(f"docs/user-guide.md has no <!-- {name}:begin --> ... <!-- {name}:end --> markers")
        text = pattern.sub(lambda m: m.group(1) + body + "\n" + m.group(2), text)
    return text


def main(argv: list[str]) -> int:
    with open(GUIDE, encoding="utf-8") as f:
        text = f.read()
    new = render(text, generated_sections())
    if "--check" in argv:
        if new != text:
            print("docs/user-guide.md tables are out of date: run scripts/docs_tables.py")
            return 1
        return 0
    with open(GUIDE, "w", encoding="utf-8") as f:
        f.write(new)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
