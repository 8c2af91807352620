"""Episode sampling on the hand-written scene: valid starts, balance, determinism."""

from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from objnav_mj.episodes.sampling import generate_episodes_for_dir
from objnav_mj.episodes.sampling_v1 import SamplingConfig, sample_scene_episodes
from objnav_mj.episodes.schema import episodes_to_bytes
from objnav_mj.sim.collision import agent_collides
from objnav_mj.sim.config import SimConfig

SCENE = Path(__file__).parents[1] / "sim" / "data" / "two_rooms.xml"


def test_starts_are_valid_and_categories_balanced(world):
    sampling = SamplingConfig(min_geodesic=1.5, max_geodesic=6.0)
    eps = sample_scene_episodes(world, "data/two_rooms.xml", 18, np.random.default_rng(2), sampling)
    assert len(eps) == 18
    counts = Counter(e.object_category for e in eps)
    # the six targets are all present in the scene: 18 episodes -> 3 each
    assert set(counts) == {"chair", "sofa", "bed", "toilet", "tv_monitor", "plant"}
    assert set(counts.values()) == {3}
    for ep in eps:
        xy = np.array(ep.start_position[:2])
        assert world.grid.is_navigable(xy)
        assert not agent_collides(world.scene, xy[0], xy[1], 0.0)
        field = world.category_field(ep.object_category)
        geo = world.geodesic(field, xy)
        assert 1.5 <= geo <= 6.0 and geo == pytest.approx(ep.info["geodesic_distance"])
        vps = np.concatenate([np.asarray(g.view_points)[:, :2] for g in ep.goals])
        euclid = np.sqrt(((vps - xy) ** 2).sum(axis=1)).min()
        assert euclid > SimConfig().success_distance  # outside every goal's view-point area
        assert ep.info["geodesic_to_euclidean_ratio"] == pytest.approx(
            ep.info["geodesic_distance"] / ep.info["euclidean_distance"]
        )
        assert ep.info["geodesic_to_euclidean_ratio"] >= 1.0 - 1e-6
        assert {g.instance_id for g in ep.goals} == set(world.instances_of(ep.object_category))


def test_only_categories_with_reachable_goals(world):
    sampling = SamplingConfig(categories=["bed", "fireplace"])
    eps = sample_scene_episodes(world, "data/two_rooms.xml", 4, np.random.default_rng(0), sampling)
    assert [e.object_category for e in eps] == ["bed"] * 4


def test_same_seed_same_bytes_different_seed_differs(tmp_path):
    d = tmp_path / "byo"
    d.mkdir()
    (d / "two_rooms.xml").write_bytes(SCENE.read_bytes())
    a = episodes_to_bytes(generate_episodes_for_dir(d, 6, seed=11))
    b = episodes_to_bytes(generate_episodes_for_dir(d, 6, seed=11))
    c = episodes_to_bytes(generate_episodes_for_dir(d, 6, seed=12))
    assert a == b and a != c
