"""Same records on another CPU: last-bit differences must not change an episode.

Another machine's onnxruntime kernels give the learned detector's logits a few ulps apart, and
a depth computed elsewhere could differ by one float32 ulp. `Perturbation` makes both happen
here (logits times 1 +- 1e-6 with seeded signs inside the graph, every valid depth pixel one
ulp up or down) and the `full` agent (learned detector, prior scorer) must write the same
records as without it, field for field except timings. docs/benchmark.md (Same records on
every machine) gives the figure on `val` episodes.
"""

from __future__ import annotations

import numpy as np
import pytest

from objnav_mj.agent.config import DetectorConfig
from objnav_mj.agent.learned_detector import LearnedDetector
from objnav_mj.bench.config import validate_run_config
from objnav_mj.bench.episode import EpisodeWorker
from objnav_mj.bench.perturbation import Perturbation
from objnav_mj.bench.records import deterministic_view
from objnav_mj.bench.runner import load_split_episodes
from objnav_mj.types import CameraIntrinsics, Observation

EPISODES = ("house_1100_000", "house_1100_002", "house_1101_001", "house_1101_003")
"""`val` episodes of two houses (made from the split's manifest on first use, seconds each)."""
MAX_STEPS = 60


def _observation(seed: int) -> Observation:
    rng = np.random.default_rng(seed)
    depth = rng.uniform(0.5, 5.0, (480, 640)).astype(np.float32)
    depth[rng.random((480, 640)) < 0.1] = 0.0
    rgb = rng.integers(0, 256, (480, 640, 3), dtype=np.uint8)
    intr = CameraIntrinsics(640, 480, 1.38, 0.5, 5.0)
    blank = np.full((480, 640), -1, np.int32)
    return Observation(rgb, depth, blank, np.zeros(2), 0.0, "chair", intr, 0.88)


def test_depth_moves_one_ulp_and_invalid_pixels_stay():
    obs = _observation(0)
    moved = Perturbation().observation(obs, episode_seed=7, step=3).depth
    valid = obs.depth > 0
    step = np.abs(moved - obs.depth)
    assert moved.dtype == np.float32
    np.testing.assert_array_equal(step[valid], np.spacing(obs.depth[valid]))
    np.testing.assert_array_equal(moved[~valid], 0.0)
    up = moved[valid] > obs.depth[valid]
    assert 0.4 < up.mean() < 0.6  # both directions, seeded
    again = Perturbation().observation(obs, episode_seed=7, step=3).depth
    np.testing.assert_array_equal(moved, again)


def test_logit_noise_reaches_the_graph_and_quantised_outputs_absorb_most_of_it():
    noisy = Perturbation().detector(DetectorConfig(kind="learned"), episode_seed=7)
    plain = LearnedDetector()
    assert isinstance(noisy, LearnedDetector)
    obs = _observation(1)
    _, p_plain = plain.network_outputs(obs.rgb, obs.depth)
    _, p_noisy = noisy.network_outputs(obs.rgb, obs.depth)
    assert (p_plain != p_noisy).mean() > 0.1  # raw probabilities move in their last bits
    assert np.abs(p_plain - p_noisy).max() < 1e-4
    label_a, conf_a = plain.raw_label_map(obs.rgb, obs.depth)
    label_b, conf_b = noisy.raw_label_map(obs.rgb, obs.depth)
    assert (conf_a == conf_b).mean() > 0.99  # quantised to 255 levels: almost all identical
    assert (label_a == label_b).mean() > 0.999


@pytest.fixture(scope="module")
def config():
    return validate_run_config(
        {
            "split": "val",
            "max_episodes": 10,
            "agent": {"variant": "full", "detector": {"kind": "learned"}},
            "vlm": {"backend": "prior"},
            "sim": {"max_steps": MAX_STEPS},
            "save_steps": False,
        }
    )


def test_full_agent_records_survive_last_bit_differences(config, tmp_path):
    episodes = [e for e in load_split_episodes(config) if e.episode_id in EPISODES]
    assert [e.episode_id for e in episodes] == list(EPISODES)
    plain = EpisodeWorker(config, tmp_path / "plain")
    perturbed = EpisodeWorker(config, tmp_path / "perturbed", Perturbation())
    try:
        for episode in episodes:
            want = deterministic_view(plain.run(episode))
            got = deterministic_view(perturbed.run(episode))
            assert want["num_steps"] > 0 and want["vlm_calls"] > 0
            assert got == want, episode.episode_id
    finally:
        plain.close()
        perturbed.close()
