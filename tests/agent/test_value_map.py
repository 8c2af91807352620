"""Eq. 1 and Eq. 2 checked numerically; the projection and the FOV-only update."""

from __future__ import annotations

import math

import numpy as np
import pytest

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.geometry import GridFrame
from objnav_mj.agent.mapping import FovPatch
from objnav_mj.agent.value_map import ValueMap, fuse, project_scores, viewing_confidence
from objnav_mj.constants import HFOV_DEG

FOV = math.radians(HFOV_DEG)


def test_viewing_confidence_matches_eq1():
    # on the axis only the distance decay remains
    assert viewing_confidence(0.0, 0.0, FOV, 0.5) == pytest.approx(1.0)
    assert viewing_confidence(2.0, 0.0, FOV, 0.5) == pytest.approx(math.exp(-1.0))
    # a quarter of the FOV off-axis: cos^2(pi/4) = 0.5
    assert viewing_confidence(0.0, FOV / 4, FOV, 0.3) == pytest.approx(0.5)
    # combined, elementwise on arrays
    d = np.array([1.0, 3.0])
    a = np.array([0.1, -0.3])
    want = np.exp(-0.2 * d) * np.cos(a / (FOV / 2) * math.pi / 2) ** 2
    np.testing.assert_allclose(viewing_confidence(d, a, FOV, 0.2), want, rtol=1e-12)
    # the FOV edge gets zero, outside the FOV stays zero (no cos^2 rebound)
    assert viewing_confidence(1.0, FOV / 2, FOV, 0.1) == pytest.approx(0.0, abs=1e-12)
    assert viewing_confidence(1.0, FOV * 0.9, FOV, 0.1) == 0.0
    # symmetric in the angle, decreasing in distance
    assert viewing_confidence(1.0, 0.2, FOV, 0.1) == pytest.approx(
        viewing_confidence(1.0, -0.2, FOV, 0.1)
    )
    assert viewing_confidence(1.0, 0.0, FOV, 0.4) > viewing_confidence(2.0, 0.0, FOV, 0.4)


def test_fuse_matches_eq2():
    v, c = fuse(0.2, 0.6, 0.8, 0.3, eps=0.0)
    assert v == pytest.approx((0.3 * 0.8 + 0.6 * 0.2) / 0.9)
    assert c == pytest.approx((0.09 + 0.36) / 0.9)
    # from V0 = 0.5, C0 = 0 the first observation is taken as is (up to epsilon)
    v, c = fuse(0.5, 0.0, 0.9, 0.7, eps=1e-6)
    assert v == pytest.approx(0.9, rel=1e-5)
    assert c == pytest.approx(0.7, rel=1e-5)
    # epsilon is in the denominator as in Algorithm 1
    v, c = fuse(0.0, 0.0, 1.0, 1.0, eps=1.0)
    assert v == pytest.approx(0.5) and c == pytest.approx(0.5)
    # elementwise; equal confidences average the values
    v, c = fuse(
        np.array([0.0, 1.0]),
        np.array([0.5, 0.5]),
        np.array([1.0, 1.0]),
        np.array([0.5, 0.5]),
        eps=0.0,
    )
    np.testing.assert_allclose(v, [0.5, 1.0])
    np.testing.assert_allclose(c, [0.5, 0.5])


def test_projection_modes():
    s = {"forward": 0.9, "backward": 0.05, "turn_left": 0.3, "turn_right": 0.1}
    ang = np.array([0.0, FOV / 2, -FOV / 2, FOV / 4])
    out = project_scores(s, ang, FOV, "fov_blend")
    np.testing.assert_allclose(out, [0.9, 0.3, 0.1, 0.6])
    np.testing.assert_allclose(project_scores(s, ang, FOV, "fov_forward"), 0.9)
    sect = project_scores(s, np.array([0.0, 1.6, -1.6, 3.0]), FOV, "four_sectors")
    np.testing.assert_allclose(sect, [0.9, 0.3, 0.1, 0.05])
    with pytest.raises(ValueError, match="score_projection"):
        project_scores(s, ang, FOV, "bogus")


def _patch(frame: GridFrame) -> FovPatch:
    # agent at the origin facing +x; the 'seen' cells are a strip ahead and one cell behind
    r, c = frame.to_cell(0.0, 0.0)
    x, y = frame.to_xy(r, c)  # the centre of the agent's cell: row 20 is exactly on the axis
    mask = np.zeros((41, 41), bool)
    mask[20, 22:40] = True  # ahead
    mask[20, 10] = True  # behind: outside the FOV, must not change
    return FovPatch(
        r0=int(r) - 20, c0=int(c) - 20, mask=mask, agent_xy=(float(x), float(y)), heading=0.0
    )


def test_value_map_updates_only_fov_cells():
    cfg = AgentConfig(map_size_m=8.0)
    vm = ValueMap(cfg.value_map, GridFrame.centred(8.0, 20.0))
    p = _patch(vm.frame)
    n = vm.update(p, {"forward": 1.0, "backward": 0.0, "turn_left": 0.0, "turn_right": 0.0}, FOV)
    assert n == 18
    r0, c0 = p.r0, p.c0
    ahead = vm.value[r0 + 20, c0 + 22 : c0 + 40]
    assert np.all(ahead > 0.99)
    assert vm.value[r0 + 20, c0 + 10] == pytest.approx(0.5)
    assert vm.conf[r0 + 20, c0 + 10] == 0.0
    conf = vm.conf[r0 + 20, c0 + 22 : c0 + 40]
    assert np.all(np.diff(conf) < 0)  # farther cells are less certain
    # a second, contradicting look moves the value part way, weighted by confidence
    vm.update(p, {"forward": 0.0, "backward": 0.0, "turn_left": 0.0, "turn_right": 0.0}, FOV)
    np.testing.assert_allclose(vm.value[r0 + 20, c0 + 22 : c0 + 40], 0.5, atol=1e-4)
    # unreadable scores leave the map as it is
    before = vm.value.copy()
    assert (
        vm.update(p, {"forward": None, "backward": 0.1, "turn_left": 0.1, "turn_right": 0.1}, FOV)
        == 0
    )
    np.testing.assert_array_equal(before, vm.value)


def test_unit_interval_is_numpys_clip():
    from objnav_mj.agent.value_map import unit_interval

    for score in (-0.0, 0.0, 1.0, -1e-300, 0.5, 2, -3, math.inf, -math.inf, np.float32(0.3), True):
        got, want = unit_interval(score), float(np.clip(score, 0.0, 1.0))
        assert got == want and math.copysign(1.0, got) == math.copysign(1.0, want)
    assert math.isnan(unit_interval(math.nan))


def test_cells_of_is_numpys_nonzero():
    from objnav_mj.agent.geometry import cells_of

    rng = np.random.default_rng(0)
    for shape in ((1, 1), (7, 3), (64, 129), (0, 5)):
        for share in (0.0, 0.1, 1.0):
            mask = rng.random(shape) < share
            for got, want in zip(cells_of(mask), np.nonzero(mask), strict=True):
                np.testing.assert_array_equal(got, want)
                assert got.dtype == want.dtype
