"""freecad_euler/core/fairness/critical_angles.json is what the exact monotonicity test gives
(scripts/critical_angles.py writes it): every method and polygon size, recomputed."""
import json

import pytest

from freecad_euler.core.fairness import monotone


def test_the_committed_table_is_what_the_code_computes():
    stored = json.loads(monotone.TABLE.read_text(encoding="utf-8"))
    computed = monotone.computed_table()
    assert stored["angle_resolution"] == computed["angle_resolution"]
    assert stored["methods"].keys() == computed["methods"].keys()
    for name, rows in computed["methods"].items():
        assert stored["methods"][name].keys() == rows.keys(), "stale: run scripts/critical_angles.py"
        for n, values in rows.items():
            # the bisection ends within ANGLE_RESOLUTION; its last decisions are at rounding level
            assert stored["methods"][name][n] == pytest.approx(values, abs=1e-9), (name, n)
