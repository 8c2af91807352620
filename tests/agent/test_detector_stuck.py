"""Detector noise model and stuck rules."""

from __future__ import annotations

import numpy as np
import pytest

from objnav_mj.agent.config import AgentConfig, DetectorConfig
from objnav_mj.agent.detector import SemanticDetector, describe, miss_probability
from objnav_mj.agent.stuck import StuckDetector
from objnav_mj.types import Action


def _obs(world, heading: float):
    world.heading = heading
    return world.observe("bed")


def test_noise_off_reports_every_visible_instance(box_world):
    box_world.pos = np.array([5.5, 5.0])
    obs = _obs(box_world, 0.7)
    det = SemanticDetector(DetectorConfig(kind="gt", noise=False))
    dets = det.detect(obs, np.random.default_rng(0))
    cats = {d.category for d in dets}
    assert "bed" in cats
    for d in dets:
        assert d.confidence == 1.0
        assert d.mask.shape == obs.depth.shape and d.mask.any()
    info = describe(next(d for d in dets if d.category == "bed"), obs.depth)
    assert info.pixel_area > 0 and 0.5 < info.distance < 5.0
    assert info.region in ("left", "center", "right")


def test_miss_probability_rises_with_distance_and_falls_with_area():
    cfg = DetectorConfig()
    assert miss_probability(4.0, 2000, cfg) > miss_probability(1.0, 2000, cfg)
    assert miss_probability(2.0, 100, cfg) > miss_probability(2.0, 10000, cfg)
    assert 0.0 <= miss_probability(100.0, 1, cfg) <= cfg.miss_max


def test_noise_is_seeded_and_has_confusions_and_false_positives(box_world):
    box_world.pos = np.array([5.5, 5.0])
    obs = _obs(box_world, 0.7)
    cfg = DetectorConfig(
        kind="gt_noisy",
        miss_base=0.0,
        miss_per_metre=0.0,
        miss_small_area=0.0,
        confusion_prob=1.0,
        confusion={"bed": ["sofa"]},
        false_positive_rate=1.0,
        false_positive_categories=["toilet"],
        confidence_threshold=0.0,
    )
    det = SemanticDetector(cfg)
    a = det.detect(obs, np.random.default_rng(5))
    b = det.detect(obs, np.random.default_rng(5))
    assert [d.category for d in a] == [d.category for d in b]
    cats = [d.category for d in a]
    assert "bed" not in cats and "sofa" in cats  # always confused
    assert "toilet" in cats  # the false positive
    # with a certain miss, nothing true survives
    certain = SemanticDetector(
        DetectorConfig(kind="gt_noisy", miss_base=1.0, miss_max=1.0, false_positive_rate=0.0)
    )
    assert certain.detect(obs, np.random.default_rng(0)) == []


def test_stuck_rules():
    cfg = AgentConfig(no_progress_steps=10, no_progress_m=0.3, turn_pattern_len=6)
    s = StuckDetector(cfg)
    for t in range(12):
        s.observe(t, np.array([0.01 * (t % 2), 0.0]), blocked=False)
        s.record_action(Action.MOVE_FORWARD)
    assert s.check(12) == "no_progress"
    s = StuckDetector(cfg)
    for t in range(8):
        s.observe(t, np.array([0.25 * t, 0.0]), blocked=False)
        s.record_action(Action.TURN_LEFT if t % 2 else Action.TURN_RIGHT)
    assert s.check(8) == "turn_loop"
    s = StuckDetector(cfg)
    for t, xy in enumerate([(0, 0), (3, 0), (0, 0), (3, 0)]):
        s.observe(t, np.array([0.25 * t, 0.0]), blocked=False)
        s.waypoint_changed(t, xy)
    assert s.check(4) == "oscillation"
    s = StuckDetector(cfg)
    for t in range(3):
        s.observe(t, np.array([0.0, 0.0]), blocked=True)
    assert s.check(3) == "blocked"
    s.reset_window(3)
    assert s.check(4) is None  # quiet while the backup plan runs
    # moving on steadily is never stuck
    s = StuckDetector(cfg)
    for t in range(15):
        s.observe(t, np.array([0.25 * t, 0.0]), blocked=False)
        s.record_action(Action.MOVE_FORWARD)
    assert s.check(15) is None


def test_bad_config_names_the_field():
    with pytest.raises(ValueError, match="obstacle_max_height"):
        AgentConfig(obstacle_min_height=0.9, obstacle_max_height=0.5)
    with pytest.raises(ValueError, match="bogus"):
        AgentConfig.model_validate({"bogus": 1})
