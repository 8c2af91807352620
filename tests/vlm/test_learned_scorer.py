"""The learned scorer: the committed model answers the agent's real contexts, its features are
egocentric and mirror exactly, and it reads nothing but the context."""

from __future__ import annotations

import math

import numpy as np
import pytest

from objnav_mj.agent import AgentConfig, make_agent
from objnav_mj.agent.synthetic import room_world
from objnav_mj.constants import SCORE_KEYS
from objnav_mj.types import CameraIntrinsics
from objnav_mj.variants import VLM_BACKENDS
from objnav_mj.vlm import PerceptionContext, RegionDetection, VLMConfig, VLMRequest
from objnav_mj.vlm.backends.learned import LearnedBackend, LearnedScorer, packaged_scorer_path
from objnav_mj.vlm.context_io import context_from_dict, context_to_dict
from objnav_mj.vlm.factory import make_backend
from objnav_mj.vlm.scorer_features import FeatureSpec, context_features, mirror_labels
from tests.vlm.vlm_testkit import RecordingBackend


def _agent_contexts(steps: int = 14) -> tuple[list[PerceptionContext], list[dict]]:
    """The full agent with the learned backend in the synthetic two-room world: the contexts
    it sent and the exchanges it logged."""
    intr = CameraIntrinsics(160, 120, math.radians(79.0), 0.5, 5.0)
    world = room_world(intr)
    backend = RecordingBackend(make_backend(VLMConfig(backend="learned")))
    agent = make_agent(AgentConfig(variant="full", detector="gt_noisy"), backend)
    agent.reset("bed", world.intrinsics, world.camera_height, seed=3)
    for _ in range(steps):
        world.step(agent.act(world.observe("bed")))
    return [r.context for r in backend.requests], agent.exchanges


def test_the_committed_model_answers_the_agents_contexts():
    assert packaged_scorer_path().is_file()
    contexts, exchanges = _agent_contexts()
    assert contexts and len(exchanges) == len(contexts)
    scorer = LearnedScorer()
    for ctx, ex in zip(contexts, exchanges, strict=True):
        assert ctx.obstacle_map is not None and (ctx.obstacle_map > 0).any()
        want = scorer.scores(ctx)
        assert all(0.0 <= v <= 1.0 for v in want.values())
        parsed = ex["parsed"]
        assert parsed["ok"] and not parsed["fallback_used"], ex["response_text"]
        for key in SCORE_KEYS:
            assert parsed["raw_scores"][key] == pytest.approx(want[key], abs=0.005)


def test_the_answer_is_a_function_of_the_context_alone():
    contexts, _ = _agent_contexts(6)
    backend = LearnedBackend()
    ctx = contexts[-1]
    a = backend.complete(VLMRequest(prompt="p", context=ctx)).text
    b = backend.complete(
        VLMRequest(prompt="another", images=[np.zeros((4, 4, 3), np.uint8)], context=ctx)
    ).text
    assert a == b
    other = context_from_dict(context_to_dict(ctx))
    other.obstacle_map = np.rot90(other.obstacle_map).copy()
    assert backend.complete(VLMRequest(prompt="p", context=other)).text != a


def test_the_learned_backend_is_not_privileged():
    assert not VLM_BACKENDS["learned"].privileged
    from objnav_mj.bench.config import build_run_config

    assert not build_run_config(overrides=["vlm.backend=learned"]).privileged


def _corridor_context() -> PerceptionContext:
    grid = np.zeros((161, 161), np.uint8)
    grid[70:95, 80:150] = 1  # free corridor ahead (+col) and to the left (+row)
    grid[60:70, 80:150] = 2
    grid[80:82, 100:104] = 3
    grid[95:140, 85:90] = 1
    return PerceptionContext(
        target="bed",
        detections=[
            RegionDetection("bed", "left", 900, 2.0, 0.9),
            RegionDetection("chair", "center", 300, float("nan"), 0.7),
        ],
        obstacle_map=grid,
        agent_cell=(80, 80),
        agent_heading=0.0,
        storey=1,
        step=40,
    )


def test_features_survive_the_training_data_round_trip():
    spec = FeatureSpec(("bed", "chair", "sofa"))
    ctx = _corridor_context()
    direct = context_features(ctx, spec)
    assert direct.shape == (spec.size,) and direct.dtype == np.float32
    assert np.array_equal(context_features(context_from_dict(context_to_dict(ctx)), spec), direct)


def test_mirroring_the_map_mirrors_the_features():
    spec = FeatureSpec(("bed", "chair", "sofa"))
    ctx = _corridor_context()
    flipped = PerceptionContext(
        target=ctx.target,
        detections=[
            RegionDetection(
                d.category,
                {"left": "right", "right": "left"}.get(d.region, d.region),
                d.pixel_area,
                d.distance,
                d.confidence,
            )
            for d in ctx.detections
        ],
        obstacle_map=ctx.obstacle_map[::-1].copy(),  # rows are +y: left becomes right
        agent_cell=ctx.agent_cell,
        agent_heading=0.0,
        storey=ctx.storey,
        step=ctx.step,
    )
    f = context_features(ctx, spec)
    assert not np.array_equal(f, f[spec.mirror_index])  # the scene is not symmetric
    assert np.array_equal(context_features(flipped, spec), f[spec.mirror_index])
    labels = np.array([[0.1, 0.2, 0.3, 0.4]])
    assert mirror_labels(labels).tolist() == [[0.1, 0.2, 0.4, 0.3]]


def test_features_turn_with_the_agent():
    """The same map seen with another heading gives other features (egocentric), and the
    map rotated with the heading gives the same ones."""
    spec = FeatureSpec(("bed",))
    ctx = _corridor_context()
    turned = PerceptionContext(
        target="bed",
        detections=ctx.detections,
        obstacle_map=np.rot90(ctx.obstacle_map).copy(),  # +col becomes -row
        agent_cell=ctx.agent_cell,
        agent_heading=-math.pi / 2,
        storey=ctx.storey,
        step=ctx.step,
    )
    f = context_features(ctx, spec)
    assert np.array_equal(context_features(turned, spec), f)
    ctx.agent_heading = math.pi / 2
    assert not np.array_equal(context_features(ctx, spec), f)


def test_the_learned_backend_runs_without_torch():
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from objnav_mj.vlm import VLMConfig, VLMRequest, make_backend\n"
        "b = make_backend(VLMConfig(backend='learned'))\n"
        "b.complete(VLMRequest(prompt='p'))\n"
        "print('torch' in sys.modules, 'objnav_mj.sim' in sys.modules)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False False"
