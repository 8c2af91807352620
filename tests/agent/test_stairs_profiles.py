"""`classify_steps` against a column-by-column walk of the rule in its docstring.

The vectorised code runs every column's profile walk at once (bins down one axis); here each
column is walked bin by bin in plain Python, on seeded height fields with staircases, bumps,
walls and gaps, so a change to the vectorised layout that moves one point shows up.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from objnav_mj.agent import AgentConfig
from objnav_mj.agent.stairs import classify_steps

CONFIG = AgentConfig(variant="frontier", detector="gt_noisy")


def _walked(horizontal, height, valid, standing, cfg, on_stairs):
    """Per column: highest point per distance bin (to the millimetre), walk outwards from the
    agent's own height while each change is climbable, count the rises and falls."""
    sc = cfg.storeys
    rows, cols = height.shape
    nbins = int(math.ceil(cfg.mapping.explore_range_m / sc.stair_bin_m)) + 1
    up = np.zeros((rows, cols), bool)
    down = np.zeros((rows, cols), bool)
    for c in range(cols):
        top: dict[int, float] = {}
        points = []
        for r in range(rows):
            h, d = float(height[r, c]), float(horizontal[r, c])
            if not valid[r, c] or h > standing + sc.stair_max_height_m:
                continue
            if d >= cfg.mapping.explore_range_m:
                continue
            b = min(int(d / sc.stair_bin_m), nbins - 1)
            mm = round(h * 1000.0) / 1000.0
            top[b] = max(top.get(b, -math.inf), mm)
            points.append((r, b, h))
        # profile index p: 0 is the agent's own cell, p = b + 1 the distance bin b
        level, last = [standing], [0]
        for p in range(1, nbins + 1):
            seen = p - 1 in top
            level.append(top[p - 1] if seen else level[-1])
            last.append(p if seen else last[-1])
        walkable, rises, falls, still = [], 0, 0, True
        for k in range(1, nbins + 1):
            jump = level[k] - level[k - 1]
            gap_m = (k - last[k - 1]) * sc.stair_bin_m
            max_fall = sc.stair_max_rise_m * max(1.0, math.floor(gap_m / sc.stair_min_run_m))
            max_rise = max_fall if on_stairs else sc.stair_max_rise_m
            still = still and (-max_fall <= jump <= max_rise)
            walkable.append(still)
            rises += still and jump >= sc.stair_min_rise_m
            falls += still and jump <= -sc.stair_min_rise_m
        if rises < sc.stair_min_steps and falls < sc.stair_min_steps:
            continue
        for r, b, h in points:
            on = walkable[b] and h >= level[b + 1] - sc.stair_max_rise_m
            up[r, c] |= on and h > sc.stair_min_rise_m / 2.0
            down[r, c] |= on and h < -sc.stair_min_rise_m / 2.0
    return up, down


def _field(seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """A strided frame's horizontal distances and heights: floor, a flight up or down in some
    columns, bumps, a wall, holes (invalid pixels) and unseen gaps near the camera."""
    rng = np.random.default_rng(seed)
    rows, cols = 160, 12
    horizontal = np.tile(np.linspace(4.8, 0.3, rows)[:, None], (1, cols))
    horizontal += rng.uniform(0.0, 0.02, (rows, cols))
    height = np.zeros((rows, cols))
    rise = rng.choice([0.12, 0.17, -0.15])
    start = rng.uniform(0.6, 2.0)
    flight = slice(int(rng.integers(0, 5)), int(rng.integers(6, 12)))
    steps = np.floor(np.clip(horizontal - start, 0.0, None) / 0.28)
    height[:, flight] = (np.minimum(steps, 8) * rise)[:, flight]
    height[rng.random((rows, cols)) < 0.05] += 0.1  # bumps
    sunk = rng.random((rows, cols)) < 0.1  # points under a tread's edge (below the surface)
    height[sunk] -= rng.uniform(0.05, 0.4, int(sunk.sum()))
    wall = int(rng.integers(0, cols))
    height[: int(rng.integers(10, 60)), wall] = rng.uniform(0.3, 1.5)
    valid = rng.random((rows, cols)) > 0.08
    valid[-int(rng.integers(4, 30)) :, :] &= rng.random() < 0.5  # unseen floor at the feet
    standing = float(rng.choice([0.0, 0.0, 0.17]))
    return horizontal, height + standing * (rng.random() < 0.3), valid, standing


@pytest.mark.parametrize("on_stairs", [False, True])
def test_classify_steps_matches_walking_each_column(on_stairs):
    marked = 0
    for seed in range(60):
        horizontal, height, valid, standing = _field(seed)
        got = classify_steps(horizontal, height, valid, standing, CONFIG, on_stairs)
        want_up, want_down = _walked(horizontal, height, valid, standing, CONFIG, on_stairs)
        np.testing.assert_array_equal(got.up, want_up, err_msg=f"seed {seed} up")
        np.testing.assert_array_equal(got.down, want_down, err_msg=f"seed {seed} down")
        marked += int(want_up.any() or want_down.any())
    assert marked >= 20  # the fields do hold flights the rule marks
