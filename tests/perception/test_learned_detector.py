"""The committed learned detector: RGB-D only (never obs.semantic), wiring, episode actions."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import onnx
import pytest
from pydantic import ValidationError

from objnav_mj.agent import AgentConfig, make_agent
from objnav_mj.agent.detector import SemanticDetector, make_detector
from objnav_mj.agent.learned_detector import LearnedDetector, packaged_model_path
from objnav_mj.paths import episodes_file, scenes_dir
from objnav_mj.types import TARGET_CATEGORIES, CameraIntrinsics, Observation


@pytest.fixture(scope="module")
def mini_frames():
    """Real frames of mini house 9000 at the detector's own poses (half look at targets)."""
    from objnav_mj.perception.frames import render_pose, sample_poses
    from objnav_mj.sim.config import SimConfig
    from objnav_mj.sim.renderer import EgoRenderer
    from objnav_mj.sim.world import World

    cfg = SimConfig()
    world = World(scenes_dir("mini_v1") / "house_9000.xml", cfg)
    renderer = EgoRenderer(cfg.width, cfg.height, cfg.min_depth, cfg.max_depth)
    renderer.set_scene(world.scene)
    intr = CameraIntrinsics(cfg.width, cfg.height, cfg.hfov, cfg.min_depth, cfg.max_depth)
    frames = []
    for pose in sample_poses(world, np.random.default_rng(5), 12, cfg):
        rgb, depth, sem = render_pose(world, renderer, pose)
        cats = dict(world.scene.instance_category)
        frames.append(Observation(rgb, depth, sem, np.zeros(2), 0.0, "chair", intr, 0.88, cats))
    renderer.close()
    return frames


def _signature(dets):
    return [(d.category, round(d.confidence, 6), d.mask.tobytes()) for d in dets]


def test_packaged_model_is_small_and_loads():
    path = packaged_model_path()
    assert path.is_file() and path.stat().st_size <= 10 * 2**20
    det = LearnedDetector()
    assert det.card.labels[1:7] == TARGET_CATEGORIES
    # the best class's probability without a full softmax over the classes, which cost a
    # third of the graph's time (perception/export.py, DeployedNet)
    ops = {node.op_type for node in onnx.load(str(path)).graph.node}
    assert "Softmax" not in ops and {"ReduceMax", "ArgMax", "Exp", "ReduceSum"} <= ops


def test_output_does_not_depend_on_the_semantic_image(mini_frames):
    det = LearnedDetector()
    rng = np.random.default_rng(0)
    total = 0
    for obs in mini_frames:
        real = _signature(det.detect(obs, rng))
        zeroed = replace(obs, semantic=np.zeros_like(obs.semantic), semantic_categories={})
        absent = replace(obs, semantic=None, semantic_categories={})
        assert _signature(det.detect(zeroed, rng)) == real
        assert _signature(det.detect(absent, rng)) == real
        total += len(real)
    assert total > 0  # it does detect things in these frames: the comparison is not vacuous


def test_detector_kinds_from_the_agent_config():
    assert AgentConfig(detector="learned").detector.kind == "learned"
    assert AgentConfig.model_validate({"detector": {"kind": "gt"}}).detector.kind == "gt"
    assert isinstance(make_detector(AgentConfig(detector="learned").detector), LearnedDetector)
    gt = make_detector(AgentConfig(detector="gt").detector)
    assert isinstance(gt, SemanticDetector) and gt.config.noise is False
    noisy = make_detector(AgentConfig(detector="gt_noisy").detector)
    assert isinstance(noisy, SemanticDetector) and noisy.config.noise is True
    with pytest.raises(ValidationError, match="kind"):
        AgentConfig(detector="oracle")
    with pytest.raises(Exception, match="not found"):
        make_detector(
            AgentConfig(detector={"kind": "learned", "model_path": "/no/such.onnx"}).detector
        )


@pytest.mark.slow
def test_episode_actions_do_not_change_when_semantic_is_zeroed():
    from objnav_mj.episodes.schema import load_episodes
    from objnav_mj.paths import data_root
    from objnav_mj.sim.config import SimConfig
    from objnav_mj.sim.env import ObjectNavEnv

    episode = load_episodes(episodes_file("mini_v1"))[0]
    env = ObjectNavEnv(SimConfig(), scenes_root=data_root() / "scenes")
    runs = []
    for zero in (False, True):
        agent = make_agent(AgentConfig(variant="frontier", detector="learned"))
        raw, _ = env.reset(options={"episode": episode})
        obs = env.agent_observation(raw)
        agent.reset(obs.objectgoal, obs.intrinsics, obs.camera_height, seed=3)
        actions, found = [], 0
        for _ in range(40):
            if zero:
                obs = replace(obs, semantic=np.zeros_like(obs.semantic), semantic_categories={})
            action = agent.act(obs)
            actions.append(int(action))
            found += len(agent.detector.detect(obs, np.random.default_rng(0)))
            raw, _, term, trunc, _ = env.step(int(action))
            if term or trunc:
                break
            obs = env.agent_observation(raw)
        runs.append((actions, found))
    env.close()
    assert runs[0] == runs[1]
    assert runs[0][1] > 0  # the detector saw objects on the way


def test_run_config_override_selects_the_detector():
    from objnav_mj.bench.config import build_run_config

    assert build_run_config(overrides=["agent.detector=learned"]).agent.detector.kind == "learned"
    assert build_run_config(overrides=["agent.detector.kind=gt"]).agent.detector.kind == "gt"
    with pytest.raises(ValueError, match="agent.detector.kind"):
        build_run_config(overrides=["agent.detector=oracle"])


def test_the_learned_path_does_not_import_torch():
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from objnav_mj.agent import AgentConfig, make_agent\n"
        "import objnav_mj.perception.evaluate\n"
        "make_agent(AgentConfig(variant='frontier', detector='learned'))\n"
        "print('torch' in sys.modules)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
