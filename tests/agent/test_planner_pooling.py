"""Pooling the fine map onto planning cells: the strided fast paths equal numpy's reductions.

`pooled_all` / `pooled_any` must give the booleans of `reshape(...).all/any(axis=(1, 3))`, and
`pooled_values` the very floats of `reshape(...).mean(axis=(1, 3))` (bit for bit: the planner's
ranking compares them), on seeded random windows of every factor.
"""

from __future__ import annotations

import numpy as np
import pytest

from objnav_mj.agent.planner import PlanGrid, pooled_all, pooled_any, pooled_values


@pytest.mark.parametrize("f", [1, 2, 3])
def test_pooling_matches_numpy_reductions(f):
    rng = np.random.default_rng(f)
    for p in (0.05, 0.5, 0.95):
        m = rng.random((f * 40, f * 60)) > p
        np.testing.assert_array_equal(pooled_all(m, f), m.reshape(40, f, 60, f).all(axis=(1, 3)))
        np.testing.assert_array_equal(pooled_any(m, f), m.reshape(40, f, 60, f).any(axis=(1, 3)))
        u = m.astype(np.uint8)
        assert pooled_any(u, f).dtype == bool
        np.testing.assert_array_equal(pooled_any(u, f), m.reshape(40, f, 60, f).any(axis=(1, 3)))
    nav = np.zeros((40, 60), bool)
    grid = PlanGrid(f * 3, f * 2, f, 0.1, (0.0, 0.0), nav, nav, np.zeros((40, 60)), (0, 0), None)
    for dtype in (np.float32, np.float64):
        value = rng.random((f * 50, f * 70)).astype(dtype)
        sub = value[f * 3 : f * 3 + 40 * f, f * 2 : f * 2 + 60 * f]
        want = sub.reshape(40, f, 60, f).mean(axis=(1, 3))
        got = pooled_values(grid, value)
        assert got.dtype == want.dtype
        assert np.array_equal(got, want)  # bit for bit, not approximately
