"""Goal memory on hand-made frames: votes, leads, forgetting, contradictions, give-up."""

from __future__ import annotations

import numpy as np
import pytest

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.detector import describe
from objnav_mj.agent.goal_memory import (
    GoalMemory,
    largest_depth_part,
    median_height,
    object_points,
    on_other_storey,
)
from objnav_mj.types import Detection

ORIGIN = np.zeros(2)


def _frame(small_intr, depth_m: float = 2.0) -> np.ndarray:
    return np.full((small_intr.height, small_intr.width), depth_m, np.float32)


def _det(depth, category: str, cols: slice, confidence: float = 0.9):
    mask = np.zeros(depth.shape, bool)
    mask[40:80, cols] = True
    return describe(Detection(category, confidence, mask), depth)


def _observe(mem, small_intr, dets, depth, step, approaching=False, vlm=None, gps=ORIGIN):
    return mem.observe(dets, depth, small_intr, gps, 0.0, step, approaching, vlm)


def test_object_points_back_project_the_mask(small_intr):
    depth = _frame(small_intr, 2.0)
    det = _det(depth, "bed", slice(70, 90))
    pts, near = object_points(det.detection.mask, depth, small_intr, ORIGIN, 0.0, AgentConfig())
    assert not near and len(pts) > 10
    assert np.allclose(pts[:, 0], 2.0, atol=1e-5)  # planar depth = forward distance
    assert np.abs(pts[:, 1]).max() < 0.3  # a central mask: near the optical axis


def test_a_nearer_blob_merged_into_the_mask_is_not_the_object(small_intr):
    # a bed 3 m away, and a small patch of the mask on something 1 m away (a door frame the
    # detector labelled bed too): the patch's near end must not become the bed's near surface
    depth = _frame(small_intr, 3.0)
    depth[40:80, 70:74] = 1.0
    det = _det(depth, "bed", slice(70, 90))
    pts, _ = object_points(det.detection.mask, depth, small_intr, ORIGIN, 0.0, AgentConfig())
    assert len(pts) > 10 and np.allclose(pts[:, 0], 3.0, atol=1e-5)
    every = AgentConfig(object_depth_gap_m=0.0)
    pts, _ = object_points(det.detection.mask, depth, small_intr, ORIGIN, 0.0, every)
    assert pts[:, 0].min() == pytest.approx(1.0, abs=1e-5)


def test_a_continuous_surface_stays_whole_and_the_biggest_part_wins():
    cfg = AgentConfig(object_depth_gap_m=0.5)
    slope = np.linspace(1.0, 4.0, 200)  # a long bed seen end-on: depths without a jump
    assert np.array_equal(largest_depth_part(slope, cfg), np.arange(200))
    parts = np.array([3.0, 0.8, 3.2, 0.9, 3.1, 5.0])  # a near pair, the object, a far point
    assert largest_depth_part(parts, cfg).tolist() == [0, 2, 4]  # in the input's order
    assert largest_depth_part(np.array([2.0]), cfg).tolist() == [0]


def test_a_mask_nearer_than_min_depth_is_one_near_point(small_intr):
    depth = _frame(small_intr, 0.0)  # nothing valid: too near
    mask = np.zeros(depth.shape, bool)
    mask[:, 40:120] = True  # half the image
    cfg = AgentConfig()
    pts, near = object_points(mask, depth, small_intr, ORIGIN, 0.0, cfg)
    assert near and pts.shape == (1, 2)
    assert pts[0, 0] == pytest.approx(cfg.goal.near_object_distance_m)
    small = np.zeros(depth.shape, bool)
    small[0:5, 0:5] = True  # small and without depth: beyond max_depth, no points
    assert object_points(small, depth, small_intr, ORIGIN, 0.0, cfg)[0].shape == (0, 2)


def test_votes_accumulate_on_the_same_object_and_a_first_sighting_opens_a_lead(small_intr):
    mem = GoalMemory(AgentConfig(), "bed")
    depth = _frame(small_intr)
    bed = _det(depth, "bed", slice(70, 90))
    assert _observe(mem, small_intr, [bed], depth, step=5) is True  # new lead
    assert mem.lead_xy == pytest.approx((2.0, 0.0), abs=0.1)
    assert mem.lead_until == 5 + AgentConfig().goal.lead_timeout_steps
    assert (mem.confirm, mem.streak, mem.votes_for) == (1, 1, 1)
    assert not mem.triggered(needs_vlm=False)  # one frame decides nothing
    assert _observe(mem, small_intr, [bed], depth, step=6) is False
    assert (mem.confirm, mem.streak, mem.votes_for) == (2, 2, 2)
    assert mem.triggered(needs_vlm=False)
    assert not mem.triggered(needs_vlm=True)  # the VLM has not said "found"
    _observe(mem, small_intr, [bed], depth, step=7, vlm=True)
    assert mem.triggered(needs_vlm=True)
    assert mem.xy is not None and mem.in_view


def test_low_confidence_and_other_categories_are_not_candidates(small_intr):
    mem = GoalMemory(AgentConfig(), "bed")
    depth = _frame(small_intr)
    weak = _det(depth, "bed", slice(70, 90), confidence=0.1)
    chair = _det(depth, "chair", slice(70, 90))
    _observe(mem, small_intr, [weak, chair], depth, step=0)
    assert mem.points is None and not mem.in_view and mem.missing == 1


def test_missed_frames_reset_the_confirmations_once_the_lead_is_over(small_intr):
    cfg = AgentConfig(lead_timeout_steps=2)
    mem = GoalMemory(cfg, "bed")
    depth = _frame(small_intr)
    _observe(mem, small_intr, [_det(depth, "bed", slice(70, 90))], depth, step=0)
    for step in range(1, cfg.goal.goal_forget_after_missed + 1):
        _observe(mem, small_intr, [], depth, step=step)
    # the lead expired at step 2, and 3 frames went by without the candidate
    assert mem.confirm == 0 and mem.streak == 0
    # with a live lead the confirmations survive the misses
    mem2 = GoalMemory(AgentConfig(lead_timeout_steps=50), "bed")
    _observe(mem2, small_intr, [_det(depth, "bed", slice(70, 90))], depth, step=0)
    for step in range(1, 5):
        _observe(mem2, small_intr, [], depth, step=step)
    assert mem2.confirm == 1


def test_contradictions_are_counted_while_approaching(small_intr):
    mem = GoalMemory(AgentConfig(), "bed")
    depth = _frame(small_intr)
    _observe(mem, small_intr, [_det(depth, "bed", slice(70, 90))], depth, step=0)
    cabinet = _det(depth, "cabinet", slice(70, 90))  # the same pixels, another category
    for step in (1, 2):
        _observe(mem, small_intr, [cabinet], depth, step=step, approaching=True)
    assert mem.votes_against == 2 and mem.votes_for == 1
    assert mem.contradicted
    # not approaching: contradictions are not looked for
    mem2 = GoalMemory(AgentConfig(), "bed")
    _observe(mem2, small_intr, [_det(depth, "bed", slice(70, 90))], depth, step=0)
    _observe(mem2, small_intr, [cabinet], depth, step=1)
    assert mem2.votes_against == 0


def test_another_instance_is_ignored_while_approaching(small_intr):
    mem = GoalMemory(AgentConfig(), "bed")
    depth = _frame(small_intr)
    _observe(mem, small_intr, [_det(depth, "bed", slice(0, 10))], depth, step=0)
    before = mem.points.copy()
    other = _det(depth, "bed", slice(150, 160))  # the other side of the image: 1.6 m away
    _observe(mem, small_intr, [other], depth, step=1, approaching=True)
    assert not mem.in_view and np.array_equal(mem.points, before)


def test_give_up_blacklists_the_place_and_forgets_the_candidate(small_intr):
    mem = GoalMemory(AgentConfig(), "bed")
    depth = _frame(small_intr)
    bed = _det(depth, "bed", slice(70, 90))
    _observe(mem, small_intr, [bed], depth, step=0)
    _observe(mem, small_intr, [bed], depth, step=1)
    mem.give_up()
    assert mem.points is None and mem.xy is None and mem.confirm == 0
    assert len(mem.blacklist) == 1 and mem.is_blacklisted((2.0, 0.0))
    _observe(mem, small_intr, [bed], depth, step=2)  # the same place again: ignored
    assert mem.points is None and not mem.in_view


def test_trust_needs_many_votes_and_fewer_contradictions():
    mem = GoalMemory(AgentConfig(), "bed")
    mem.votes_for, mem.votes_against = 4, 1
    assert mem.trusted and mem.confirmed
    mem.votes_against = 4
    assert not mem.trusted
    mem.votes_for, mem.votes_against, mem.streak = 1, 0, 1
    assert not mem.confirmed and not mem.trusted


def test_lead_expiry_and_drop():
    mem = GoalMemory(AgentConfig(), "bed")
    mem.lead_xy, mem.lead_until = (3.0, 1.0), 10
    assert mem.lead_alive(9) and not mem.lead_expired(9)
    assert mem.lead_expired(10)
    mem.drop_lead(blacklist=True)
    assert mem.lead_xy is None and mem.is_blacklisted((3.0, 1.2))


def test_median_height_is_the_masks_height_above_the_floor(small_intr):
    depth = _frame(small_intr, 2.0)
    bed = _det(depth, "bed", slice(70, 90))  # rows 40-80: centred on the optical axis
    cfg = AgentConfig()
    h = median_height(bed.detection.mask, depth, small_intr, 0.88, cfg.mapping.depth_stride)
    assert h == pytest.approx(0.88, abs=0.05)
    low = np.zeros(depth.shape, bool)
    low[100:120, 70:90] = True  # the bottom rows look down: lower than the camera
    h_low = median_height(low, depth, small_intr, 0.88, cfg.mapping.depth_stride)
    assert h_low is not None and h_low < 0.0
    assert (
        median_height(low, np.zeros_like(depth), small_intr, 0.88, cfg.mapping.depth_stride) is None
    )


@pytest.mark.parametrize(
    ("eye_height", "taken"),
    [(None, True), (0.88, True), (-2.2, False), (2.9, False)],
    ids=["2-D GPS", "this storey", "below the floor", "at the ceiling"],
)
def test_a_target_seen_on_another_storey_is_no_candidate(small_intr, eye_height, taken):
    """With storeys known, a bed whose points lie a storey down (seen down the stairwell) or
    up (the floor above, seen from the stairs) does not become the candidate."""
    cfg = AgentConfig()
    mem = GoalMemory(cfg, "bed")
    depth = _frame(small_intr)
    bed = _det(depth, "bed", slice(70, 90))
    lead = mem.observe([bed], depth, small_intr, ORIGIN, 0.0, 5, False, None, eye_height)
    assert lead is taken
    assert (mem.points is not None) is taken and mem.in_view is taken
    assert on_other_storey(None, cfg) is False
    assert on_other_storey(-cfg.storeys.goal_other_storey_margin_m - 0.01, cfg) is True
    assert on_other_storey(
        cfg.storeys.storey_height_m - cfg.storeys.goal_other_storey_margin_m + 0.01, cfg
    )
