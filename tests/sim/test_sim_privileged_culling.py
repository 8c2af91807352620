"""The privileged pass draws only what can affect the goal category's pixels and is skipped when
no goal geom can be in view; its figures must equal those of a pass drawing everything."""

import math

import numpy as np
import pytest

from objnav_mj.episodes.schema import load_episodes
from objnav_mj.paths import data_root, episodes_file
from objnav_mj.sim.config import SimConfig
from objnav_mj.sim.culling import Camera, camera_coords, in_view, relevant_geoms, screen_rects
from objnav_mj.sim.env import ObjectNavEnv
from objnav_mj.sim.oracle import OracleAgent


def _cam() -> Camera:
    """At the origin looking along +x, z up, 90 x 90 degrees."""
    fwd, up = np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])
    return Camera(np.zeros(3), fwd, up, 0.05, 50.0, 1.0, 1.0)


def _box(centre, half) -> np.ndarray:
    unit = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], float)
    return np.asarray(centre, float) + unit * np.asarray(half, float)


def test_view_volume_and_rectangles():
    cam = _cam()
    boxes = np.stack(
        [
            _box([3, 0, 0], [0.2] * 3),  # ahead
            _box([-3, 0, 0], [0.2] * 3),  # behind
            _box([3, 5, 0], [0.2] * 3),  # left of the 45-degree edge
            _box([3, 2.9, 0], [0.2] * 3),  # straddles it
            _box([0, 0, 0], [0.5, 0.5, 0.5]),  # around the camera
            _box([60, 0, 0], [0.2] * 3),  # beyond the far plane
        ]
    )
    xyz = camera_coords(boxes, cam)
    assert in_view(xyz, cam).tolist() == [True, False, False, True, True, False]
    rects = screen_rects(xyz, cam)
    assert rects[4].tolist() == pytest.approx([-1.001, 1.001, -1.001, 1.001])  # whole view
    # camera x is right (-y world): the straddling box reaches the left edge
    assert rects[3][0] == pytest.approx(-1.001) and rects[3][1] < -0.8


def test_relevant_geoms_keeps_what_may_hide_a_target():
    cam = _cam()
    boxes = np.stack(
        [
            _box([4, 0, 0], [0.2] * 3),  # the target
            _box([2, 0, 0], [0.1, 1, 1]),  # a wall in front of it: kept
            _box([6, 0, 0], [0.1, 1, 1]),  # a wall behind it: dropped
            _box([2, 1.5, 0], [0.1, 0.2, 0.2]),  # in front but beside it on screen: dropped
            _box([-2, 0, 0], [0.1, 1, 1]),  # behind the camera: dropped
            _box([0.02, 0, 0], [0.1, 0.1, 0.1]),  # across the near plane: kept
        ]
    )
    xyz = camera_coords(boxes, cam)
    targets = np.array([True, False, False, False, False, False])
    always = np.zeros(6, bool)
    keep = relevant_geoms(xyz, targets, always, cam)
    assert keep.tolist() == [True, True, False, False, False, True]
    assert relevant_geoms(xyz, np.eye(6, dtype=bool)[4], always, cam) is None  # out of view
    always[2] = True  # an unbounded geom is always drawn
    assert relevant_geoms(xyz, targets, always, cam)[2]


def _random_poses(env, n, rng):
    """Navigable (x, y, z, heading, pitch) on every storey of the current scene."""
    world, poses = env.world, []
    for _ in range(n):
        grid = world.grids[int(rng.integers(world.num_storeys))]
        cells = np.argwhere(grid.navigable)
        r, c = cells[rng.integers(len(cells))]
        x, y = grid.cell_to_world(np.array([r, c]))
        z = float(grid.height_at_cells(np.array([r, c])))
        poses.append((x, y, z, rng.uniform(-math.pi, math.pi), rng.uniform(-1.0, 1.0)))
    return poses


@pytest.mark.parametrize("split", ["mini", "mini_v1"])
def test_targeted_pass_gives_the_same_goal_pixels(split):
    """Random poses and pitches on both storeys, every category as the target, at full and
    1/8 resolution: the culled pass's goal pixels equal the full pass's, pixel for pixel."""
    episode = load_episodes(episodes_file(split))[0]
    env = ObjectNavEnv(SimConfig(), scenes_root=data_root() / "scenes")
    try:
        env.reset(options={"episode": episode})
        scene, renderer = env.world.scene, env._renderer
        cats = sorted(set(scene.instance_category.values()))
        skipped = compared = 0
        for x, y, z, heading, pitch in _random_poses(env, 20, np.random.default_rng(3)):
            scene.set_agent_pose(x, y, heading, z)
            _, _, full = renderer.render_views((1, 8), pitch)
            for cat in cats:
                ids = [i for i, c in scene.instance_category.items() if c == cat]
                mask = np.isin(scene.geom_instance, ids)
                _, _, culled = renderer.render_views((1, 8), pitch, {1: mask, 8: mask})
                for s in (1, 8):
                    want = np.where(np.isin(full[s], ids), full[s], -1)
                    if s not in culled:
                        skipped += 1
                        assert (want == -1).all(), (cat, s)
                    else:
                        compared += 1
                        assert np.array_equal(culled[s], want), (cat, s)
        assert skipped > 0 and compared > 0
    finally:
        env.close()


def _oracle_infos(split: str, steps: int) -> tuple[list[dict], list[dict], ObjectNavEnv]:
    """Run the oracle on the split's first same-storey episode in a culling env and replay its
    actions in an env that draws the privileged pass whole; both envs' infos per step."""
    episodes = [e for e in load_episodes(episodes_file(split)) if not e.info.get("cross_storey")]
    root = data_root() / "scenes"
    culled = ObjectNavEnv(SimConfig(), scenes_root=root)
    whole = ObjectNavEnv(SimConfig(), scenes_root=root, cull_privileged=False)
    a, b = [], []
    try:
        for episode in episodes[:2]:
            a.append(culled.reset(options={"episode": episode})[1])
            b.append(whole.reset(options={"episode": episode})[1])
            oracle = OracleAgent(culled)
            for k in range(steps):
                # a semantic consumer on some steps: the full pass beside the culled one
                culled.semantic_needed = whole.semantic_needed = k % 3 == 0
                action = int(oracle.act())
                _, _, term, trunc, info = culled.step(action)
                a.append(info)
                b.append(whole.step(action)[4])
                if term or trunc:
                    break
    finally:
        whole.close()
        culled.close()
    return a, b, culled


@pytest.mark.parametrize("split", ["mini", "mini_v1"])
def test_culled_privileged_figures_equal_drawing_everything(split):
    a, b, culled = _oracle_infos(split, 120)
    assert [i["target_pixels"] for i in a] == [i["target_pixels"] for i in b]
    assert [i["visible_pixels"] for i in a] == [i["visible_pixels"] for i in b]
    assert [i["position"] for i in a] == [i["position"] for i in b]
    assert any(i["target_pixels"] > 0 for i in a)  # the goal was seen (the oracle stops there)
    rendered, skipped = culled.privileged_passes
    assert rendered > 0 and skipped > 0
