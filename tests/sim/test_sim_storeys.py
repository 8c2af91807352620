"""Two storeys and a staircase (tests/sim/data/house_two_storey.xml, hand-written): the agent
climbs, its camera follows, collisions are per storey, geodesics cross the stairs."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from objnav_mj.constants import MAX_STEP_UP
from objnav_mj.episodes.goals import scene_goals
from objnav_mj.episodes.schema import Episode, yaw_to_quaternion
from objnav_mj.sim.collision import agent_collides, move_forward
from objnav_mj.sim.config import SimConfig
from objnav_mj.sim.env import ObjectNavEnv
from objnav_mj.sim.oracle import run_oracle_episode
from objnav_mj.sim.world import World
from objnav_mj.types import Action

DATA = Path(__file__).parent / "data"

XML = DATA / "house_two_storey.xml"
SCENE_ID = "data/house_two_storey.xml"
STAIR_Y = 0.7  # centre line of the staircase, which climbs along +x from x = 1.0 to 5.48


@pytest.fixture(scope="module")
def two(two_storey_world: World) -> World:
    return two_storey_world


@pytest.fixture(scope="module")
def two_env():
    e = ObjectNavEnv(SimConfig(semantic=False), scenes_root=DATA.parent, render_sensors=False)
    yield e
    e.close()


def _episode(world: World, category: str, start: tuple, yaw: float = 0.0) -> Episode:
    goals = scene_goals(world, [category])[category]
    return Episode(
        episode_id=f"two_{category}",
        scene_id=SCENE_ID,
        start_position=start,
        start_rotation=yaw_to_quaternion(yaw),
        object_category=category,
        goals=goals,
    )


def test_storeys_stairs_and_object_storeys_match_the_sidecar(two):
    meta = json.loads(XML.with_suffix(".json").read_text())
    assert two.surfaces.storey_z == [s["floor_z"] for s in meta["storeys"]]
    stair = two.surfaces.stairs[0]
    assert (stair.bottom, stair.top) == (0, 1)
    # derived from geometry, the storeys agree with what the sidecar declares
    for obj in meta["objects"]:
        assert two.instance_storey(obj["instance_id"]) == obj["storey"], obj
    riser, going = 3.0 / 17, 0.28
    assert stair.speed == pytest.approx(going / math.hypot(going, riser), rel=1e-3)


def test_walking_up_the_stairs_follows_the_treads_and_the_camera_follows(two_env, two):
    env = two_env
    env.reset(options={"episode": _episode(two, "bed", (0.4, STAIR_Y, 0.0))})
    zs, storeys = [env.z], []
    for _ in range(24):
        _, _, _, _, info = env.step(Action.MOVE_FORWARD)
        assert not info["collided"], info["position"]
        zs.append(info["position"][2])
        storeys.append(info["storey"])
        cam = env.world.scene.data.cam_xpos[env.world.scene.agent_camera]
        assert cam[2] == pytest.approx(info["position"][2] + env.config.camera_height)
    steps = np.diff(zs)
    assert steps.max() <= MAX_STEP_UP + 1e-9 and steps.min() >= 0.0
    assert zs[0] == 0.0 and zs[-1] == pytest.approx(3.0)
    assert storeys[0] == 0 and storeys[-1] == 1 and sorted(set(storeys)) == [0, 1]
    # and back down: every step down is at most one riser
    for _ in range(6):  # 6 * 30 deg: face down the stairs
        env.step(Action.TURN_LEFT)
    assert abs(math.remainder(env.heading - math.pi, 2 * math.pi)) < 1e-9
    down = [env.z]
    for _ in range(24):
        _, _, _, _, info = env.step(Action.MOVE_FORWARD)
        down.append(info["position"][2])
    assert np.diff(down).min() >= -MAX_STEP_UP - 1e-9 and down[-1] == 0.0


def test_collisions_are_per_storey(two):
    scene = two.scene
    # the ground floor under the upper slab is free; the same spot upstairs is free too
    assert not agent_collides(scene, 6.5, 2.0, 0.0, 0.0)
    assert not agent_collides(scene, 6.5, 2.0, 0.0, 3.0)
    # the ground-floor partition is an obstacle downstairs only
    assert agent_collides(scene, 4.0, 4.0, 0.0, 0.0)
    assert not agent_collides(scene, 4.0, 4.0, 0.0, 3.0)
    # a tread more than a step up blocks (walking into the stairs' side under the slab end)
    assert agent_collides(scene, 5.45, STAIR_Y, 0.0, 0.0)
    # upstairs, walking into the stairwell ends at the railing or has no floor: blocked
    x, y, z, collided = move_forward(scene, 3.0, 1.8, -math.pi / 2, 0.25, 6, 3.0)
    x, y, z, collided = move_forward(scene, x, y, -math.pi / 2, 0.25, 6, z)
    assert collided and z == 3.0 and y > 1.3


def test_both_storey_grids_are_conservative_wrt_mujoco(two):
    rng = np.random.default_rng(0)
    for grid in two.grids:
        cells = np.argwhere(grid.navigable)
        for cell in cells[rng.choice(len(cells), 150, replace=False)]:
            x, y = grid.cell_to_world(cell)
            z = two.surfaces.surface_at(x, y, float(grid.height[cell[0], cell[1]]))
            assert z is not None and abs(z - grid.height[cell[0], cell[1]]) <= MAX_STEP_UP
            assert not agent_collides(two.scene, x, y, 0.0, z), (grid.storey, x, y, z)
    # the stairwell has no floor upstairs; the ground floor under the upper slab is walkable
    assert two.grids[0].is_navigable(np.array([[6.5, 2.0]]))[0]
    assert not two.grids[1].floor[tuple(two.grid.world_to_cell(np.array([0.5, 0.7])))]


def test_view_points_lie_on_the_goal_storey(two):
    for category, storey in (("bed", 1), ("sofa", 0), ("toilet", 1)):
        for vps in two.view_points_xyz(two.instances_of(category)).values():
            assert len(vps) > 0 and np.all(vps[:, 2] == two.storey_z(storey)), category
            cells = two.grid.world_to_cell(vps[:, :2])
            grid = two.grids[storey]
            assert grid.navigable[cells[:, 0], cells[:, 1]].all()
            assert np.allclose(grid.height[cells[:, 0], cells[:, 1]], grid.floor_z)


def test_cross_storey_geodesic_equals_the_walked_stair_path(two_env, two):
    """From the stair foot straight up to a point upstairs: the geodesic field's value and
    the 3-D path the env measures walking it agree within 4%."""
    env = two_env
    end = np.array([[6.4, STAIR_Y, 3.0]])
    field = two.field_to_points(("test", "stair-end"), end)
    geo = two.geodesic(field, np.array([0.4, STAIR_Y]), 0.0)
    env.reset(options={"episode": _episode(two, "bed", (0.4, STAIR_Y, 0.0))})
    for _ in range(24):
        env.step(Action.MOVE_FORWARD)
    assert env.position[0] == pytest.approx(6.4) and env.z == pytest.approx(3.0)
    assert geo == pytest.approx(env.path_length, rel=0.04)
    # the vertical part counts: longer than the 6 m walked in plan
    assert env.path_length > 6.5 and geo > 6.5
    # and the same field read upstairs near the end is small
    assert two.geodesic(field, np.array([6.0, STAIR_Y]), 3.0) < 0.6


def test_gps_has_three_components_only_when_asked(two):
    ep = _episode(two, "bed", (0.4, STAIR_Y, 0.0))
    for dims in (2, 3):
        e = ObjectNavEnv(
            SimConfig(semantic=False, gps_dimensionality=dims),
            scenes_root=DATA.parent,
            render_sensors=False,
        )
        try:
            obs, _ = e.reset(options={"episode": ep})
            assert obs["gps"].shape == (dims,) and e.observation_space["gps"].shape == (dims,)
            for _ in range(12):
                obs, _, _, _, info = e.step(Action.MOVE_FORWARD)
            assert obs["gps"][0] == pytest.approx(3.0, abs=1e-5)
            if dims == 3:
                assert obs["gps"][2] == pytest.approx(info["position"][2], abs=1e-5)
                assert info["position"][2] > 1.0
            assert e.config.agent_sensors()["gps"] == [dims]
        finally:
            e.close()


@pytest.mark.slow
def test_oracle_reaches_goals_on_the_other_storey(two_env, two):
    cases = [("bed", (6.5, 3.0, 0.0)), ("sofa", (2.0, 2.0, 3.0)), ("plant", (0.5, 0.7, 0.0))]
    results = []
    for category, start in cases:
        r = run_oracle_episode(two_env, _episode(two, category, start, 0.3))
        assert two_env.storey != two.storey_of(start[2])
        results.append(r)
    assert all(r["success"] == 1.0 for r in results), results
    assert min(r["spl"] for r in results) >= 0.9
    assert all(r["num_collisions"] == 0 for r in results)


def test_navigable_at_checks_the_start_storey(two):
    assert two.navigable_at(np.array([6.5, 2.0]), 0.0)
    assert two.navigable_at(np.array([6.5, 2.0]), 3.0)
    # above the stairwell at upper-floor height there is no floor; a wall is never navigable
    assert not two.navigable_at(np.array([3.0, STAIR_Y]), 3.0)
    assert not two.navigable_at(np.array([4.0, 4.0]), 0.0)
    assert two.navigable_at(np.array([4.0, 4.0]), 3.0)


def _surface_by_formula(world: World, x: float, y: float, z: float) -> float | None:
    """The walkable-surface rule written out over every surface (no index): the highest top
    within MAX_STEP_UP of z whose polygon holds (x, y)."""
    best = None
    for w in world.surfaces.walkables:
        if abs(w.top - z) > MAX_STEP_UP + 1e-6:
            continue
        p = w.polygon
        d = np.roll(p, -1, axis=0) - p
        if (d[:, 0] * (y - p[:, 1]) - d[:, 1] * (x - p[:, 0]) >= -1e-6).all():
            best = w.top if best is None else max(best, w.top)
    return best


def test_indexed_surface_lookup_agrees_with_the_rule_everywhere(two):
    rng = np.random.default_rng(7)
    lo = np.min([w.polygon.min(axis=0) for w in two.surfaces.walkables], axis=0) - 0.3
    hi = np.max([w.polygon.max(axis=0) for w in two.surfaces.walkables], axis=0) + 0.3
    heights = sorted({w.top for w in two.surfaces.walkables}) + [1.234]
    xs = rng.uniform(lo, hi, size=(3000, 2))
    # points on the polygons' own edges and corners, where the bucket borders matter
    corners = np.concatenate([w.polygon for w in two.surfaces.walkables])
    xs = np.concatenate([xs, corners, (corners + np.roll(corners, -1, axis=0)) / 2])
    found = 0
    for x, y in xs:
        z = heights[int(rng.integers(len(heights)))]
        expected = _surface_by_formula(two, float(x), float(y), z)
        assert two.surfaces.surface_at(float(x), float(y), z) == expected, (x, y, z)
        found += expected is not None
    assert found > 500  # the sample hits floors and treads, not only empty space


def test_storeys_at_gives_the_same_answer_when_asked_again(two):
    fresh = World(XML, SimConfig()).storeys
    rng = np.random.default_rng(3)
    for _ in range(400):
        xy = rng.uniform([0.0, 0.0], [8.0, 6.0])
        z = float(rng.choice([0.0, 1.5, 3.0]))
        first = fresh.storeys_at(xy, z)
        assert fresh.storeys_at(xy, z) == first == two.storeys.storeys_at(xy, z)


def _plan_length(plan: list) -> float:
    return sum(1 for action, _, _ in plan if action == Action.MOVE_FORWARD) * 0.25


@pytest.mark.parametrize("category,start", [("bed", (6.5, 3.0, 0.0)), ("sofa", (2.0, 2.0, 3.0))])
def test_weighted_search_finds_a_path_within_its_bound(two, category, start):
    from objnav_mj.sim.action_lattice import plan_actions
    from objnav_mj.sim.goal_points import GoalPoints

    goals = scene_goals(two, [category])[category]
    points = GoalPoints(np.concatenate([np.asarray(g.view_points) for g in goals]))
    field = two.category_field(category)
    args = (two, field, points, np.array(start[:2]), 0.3, two.config, start[2])
    exact = plan_actions(*args)
    weighted = plan_actions(*args, heuristic_weight=2.0)
    assert exact and weighted
    # both end at a goal, on the goal's storey, and the weighted path is at most 2x as long
    assert two.storey_of(weighted[-1][1][2]) == two.storey_of(exact[-1][1][2])
    assert _plan_length(exact) <= _plan_length(weighted) <= 2.0 * _plan_length(exact)
