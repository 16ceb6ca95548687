"""Write freecad_euler/core/fairness/critical_angles.json: the critical angle and turning of the
exact monotonicity test for every method and polygon size (monotone.computed_table, about 15 s).

Run: /usr/bin/python3 scripts/critical_angles.py.  tests/report checks that
the committed table is what the code computes.
"""
from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from freecad_euler.core.fairness.monotone import TABLE, write_table  # noqa: E402


def main() -> None:
    write_table()
    print(f"wrote {TABLE.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
