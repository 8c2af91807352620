"""The semantic pass is rendered only for a consumer; the privileged figures come from a
low-resolution pass whose counts are scaled to full-resolution pixels."""

import math
from pathlib import Path

import numpy as np
import pytest
from pydantic import ValidationError

from objnav_mj.sim.config import SimConfig
from objnav_mj.sim.env import ObjectNavEnv
from objnav_mj.types import needs_semantic

HERE = Path(__file__).parent
CHAIR_VIEW = (3.0, 2.0, math.atan2(1.2, -2.0))  # from (3, 2) towards the first chair


def _chair_episode(episodes):
    """The privileged figures count the goal category: an episode looking for a chair."""
    return next(e for e in episodes if e.object_category == "chair")


def _look(env, ep, x, y, heading):
    env.reset(options={"episode": ep})
    env.position = np.array([x, y])
    env.heading = heading
    obs = env._observe()
    return obs, env._info(obs)


def test_semantic_rendered_only_when_needed(env, byo_episodes):
    try:
        env.semantic_needed = False
        obs, info = _look(env, _chair_episode(byo_episodes), *CHAIR_VIEW)
        assert (obs["semantic"] == -1).all() and env.observation_space.contains(obs)
        assert info["visible_pixels"]["chair"] > 0  # the privileged pass still ran
        assert info["target_pixels"] == info["visible_pixels"]["chair"]
        env.semantic_needed = True
        obs_full, info_full = _look(env, _chair_episode(byo_episodes), *CHAIR_VIEW)
        assert (obs_full["semantic"] == 1).sum() > 0
        # the info figures do not depend on whether the observation carried the image
        assert info_full["visible_pixels"] == info["visible_pixels"]
        assert np.array_equal(obs_full["rgb"], obs["rgb"])
    finally:
        env.semantic_needed = True


def test_scale_one_gives_exact_counts(byo_episodes):
    env = ObjectNavEnv(SimConfig(privileged_semantic_scale=1), scenes_root=HERE)
    try:
        obs, info = _look(env, _chair_episode(byo_episodes), *CHAIR_VIEW)
        sem = obs["semantic"]
        assert info["visible_pixels"]["chair"] == int(np.isin(sem, [1, 7]).sum())
        assert 4 in sem  # the observation is whole: the tv beside the chair is in it too
        env.semantic_needed = False  # the privileged pass alone counts the same
        assert env._info(env._observe())["target_pixels"] == info["target_pixels"]
    finally:
        env.close()


def test_low_resolution_view_agrees_with_full_resolution(env, byo_episodes):
    env.reset(options={"episode": byo_episodes[0]})
    env.world.scene.set_agent_pose(*CHAIR_VIEW)
    _, _, sems = env._renderer.render_views((1, 4, 8))
    assert sems[1].shape == (480, 640) and sems[4].shape == (120, 160)
    assert sems[8].shape == (60, 80)
    # low-res pixel centres sample the full image near s*i + s/2; they differ on edges only
    # (this close-up of a chair is mostly edges at 80x60)
    for s, agreement in ((4, 0.96), (8, 0.9)):
        sub = sems[1][s // 2 :: s, s // 2 :: s]
        assert (sub == sems[s]).mean() > agreement
        full_chair = (sems[1] == 1).sum()
        assert (sems[s] == 1).sum() * s * s == pytest.approx(full_chair, rel=0.15)


def test_scale_must_divide_the_image():
    with pytest.raises(ValidationError, match="privileged_semantic_scale 7"):
        SimConfig(privileged_semantic_scale=7)
    SimConfig(width=320, height=240, privileged_semantic_scale=8)


class _RgbdDetector:
    needs_semantic = False


def test_needs_semantic_declaration():
    from objnav_mj.agent import AgentConfig, make_agent
    from objnav_mj.sim.oracle import OracleAgent

    assert needs_semantic(object())  # undeclared: assumed to read it
    assert not needs_semantic(_RgbdDetector())
    assert not needs_semantic(make_agent(AgentConfig(variant="frontier")))  # learned: RGB-D
    agent = make_agent(AgentConfig(variant="frontier", detector="gt_noisy"))
    assert needs_semantic(agent)  # the semantic detectors read the semantic image
    agent.detector = _RgbdDetector()
    assert not needs_semantic(agent)  # an RGB-D detector: the agent does not
    assert not needs_semantic(OracleAgent(env=None))
    from objnav_mj.agent.learned_detector import LearnedDetector

    assert not needs_semantic(LearnedDetector)  # declared on the class: reads RGB-D only
