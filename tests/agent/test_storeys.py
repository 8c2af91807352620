"""Stairs and storeys on synthetic geometry: steps are not obstacles, one map per storey,
unexplored stairs are frontiers, the map image marks them. Agents in the synthetic worlds
perceive through `gt_noisy`: their boxes are nothing the learned detector was trained on."""

from __future__ import annotations

import math

import numpy as np
import pytest
from agent_testkit import SMALL_INTR, episode_state, paint, run_until_stop

from objnav_mj.agent import AgentConfig, make_agent
from objnav_mj.agent.exploration import FlightWalk, NearestFrontier
from objnav_mj.agent.geometry import dominant_orientation
from objnav_mj.agent.mapping import STAIRS_DOWN, STAIRS_UP, ObstacleMap
from objnav_mj.agent.modes import Reason
from objnav_mj.agent.stairs import floor_holes
from objnav_mj.agent.storeys import elevation, storey_of
from objnav_mj.agent.synthetic import Box, BoxWorld, room_world, two_storey_world
from objnav_mj.types import Action, CameraIntrinsics
from objnav_mj.vlm.base import PerceptionContext
from objnav_mj.vlm.map_image import COLOURS, render_map_image

RISE, RUN = 0.17, 0.28


def _stairs(x0: float, y0: float, y1: float, n: int = 9) -> list[Box]:
    """A straight flight rising along +x from x0: step i is a box up to (i + 1) * RISE."""
    return [Box(x0 + i * RUN, y0, x0 + n * RUN, y1, 0.0, (i + 1) * RISE) for i in range(n)]


def _world(intr: CameraIntrinsics, boxes: list[Box]) -> BoxWorld:
    return BoxWorld(boxes=boxes, intrinsics=intr, pos=np.array([0.0, 0.0]))


def _footprint(omap: ObstacleMap, x0: float, x1: float, y0: float, y1: float):
    r0, c0 = omap.frame.to_cell(x0, y0)
    r1, c1 = omap.frame.to_cell(x1, y1)
    return slice(int(r0), int(r1) + 1), slice(int(c0), int(c1) + 1)


def _map_of(world: BoxWorld, config: AgentConfig, drops: bool = True) -> ObstacleMap:
    """One frame's map, as the storey-aware agent makes it (drops looked for)."""
    obs = world.observe("bed")
    omap = ObstacleMap(config)
    omap.update(obs.depth, world.intrinsics, world.camera_height, np.zeros(2), 0.0, 0.0, drops)
    return omap


def test_a_flight_of_stairs_is_walkable_not_an_obstacle(intr):
    world = _world(intr, _stairs(1.2, -0.5, 0.5))
    omap = _map_of(world, AgentConfig())
    rows, cols = _footprint(omap, 1.25, 1.2 + 5 * RUN, -0.35, 0.35)  # lower treads, seen
    stairs = omap.stairs[rows, cols]
    assert (stairs == STAIRS_UP).mean() > 0.3
    assert omap.obstacle[rows, cols].mean() < 0.05
    # without the classifier the same treads are obstacles (they rise above 0.15 m)
    plain = _map_of(world, AgentConfig(stairs_from_depth=False))
    assert plain.obstacle[rows, cols].mean() > 0.2 and not plain.stairs.any()


@pytest.mark.parametrize(
    "box",
    [
        Box(1.5, -0.5, 2.0, 0.5, 0.0, 0.18),  # one low step (a footstool): no regular pattern
        Box(1.5, -0.5, 2.0, 0.5, 0.0, 0.45),  # a sofa seat: one big rise
        Box(1.5, -1.0, 1.6, 1.0, 0.0, 2.5),  # a wall
    ],
)
def test_other_things_stay_obstacles(intr, box):
    omap = _map_of(_world(intr, [box]), AgentConfig())
    rows, cols = _footprint(omap, box.x0, box.x1, box.y0 + 0.1, box.y1 - 0.1)
    assert omap.obstacle[rows, cols].any()
    assert not omap.stairs.any()


def test_stairs_down_from_a_landing(intr):
    # the agent stands on a landing; a shallow flight falls away along +x. (A steep flight is
    # hidden from the top: its slope matches the lowest ray of the 62 deg vertical FOV.)
    n, rise, run = 9, 0.12, 0.4
    top = n * rise
    landing = Box(-3.0, -1.0, 1.0, 1.0, 0.0, top)
    steps = [
        Box(1.0 + i * run, -0.5, 1.0 + (i + 1) * run, 0.5, 0.0, top - (i + 1) * rise)
        for i in range(n - 1)
    ]
    world = _world(intr, [landing, *steps])
    world.camera_height = top + 0.88
    obs = world.observe("bed")
    omap = ObstacleMap(AgentConfig())
    omap.update(obs.depth, intr, 0.88, np.zeros(2), 0.0)  # heights from the landing
    assert (omap.stairs == STAIRS_DOWN).sum() > 20
    assert not (omap.stairs == STAIRS_UP).any()
    rows, cols = _footprint(omap, 2.0, 1.0 + 8 * run, -0.35, 0.35)
    assert omap.obstacle[rows, cols].mean() < 0.05


def test_storey_index_snaps_near_floors_only():
    cfg = AgentConfig()
    assert storey_of(0.0, 0, cfg) == 0
    assert storey_of(1.5, 0, cfg) == 0  # half-way up: keep the current maps
    assert storey_of(2.1, 0, cfg) == 1
    assert storey_of(1.5, 1, cfg) == 1  # half-way down: still the upper maps
    assert storey_of(0.9, 1, cfg) == 0
    assert storey_of(-3.0, 0, cfg) == -1
    assert elevation(np.array([1.0, 2.0]), cfg) is None
    assert elevation(np.array([1.0, 2.0, 3.0]), cfg) == 3.0
    assert elevation(np.array([1.0, 2.0, 3.0]), AgentConfig(storey_awareness=False)) is None


def test_the_agent_keeps_one_map_per_storey(small_intr):
    world = room_world(small_intr, with_goal=False)
    agent = make_agent(AgentConfig(variant="frontier", detector="gt_noisy"))
    agent.reset("bed", small_intr, world.camera_height, seed=0)

    def act(z: float):
        obs = world.observe("bed")
        obs.gps = np.array([*obs.gps, z], np.float32)
        return agent.act(obs)

    for _ in range(3):
        act(0.0)
    ground = agent.map
    seen = int(ground.explored.sum())
    assert seen > 0 and agent.step_records[-1].storey == 0
    act(3.0)  # arrived upstairs (the synthetic world looks the same: a fresh map anyway)
    assert agent.map is not ground and agent.state.storey == 1
    assert agent.state.visited_storeys == {0, 1}
    assert agent.step_records[-1].storey == 1 and agent.map_snapshot()["storey"] == 1
    assert int(agent.map.explored.sum()) <= seen + 10  # one frame on the new map
    act(0.2)
    assert agent.map is ground and int(ground.explored.sum()) >= seen


def test_without_3d_gps_the_agent_stays_on_one_map(small_intr):
    world = room_world(small_intr, with_goal=False)
    agent = make_agent(AgentConfig(variant="frontier", detector="gt_noisy"))
    agent.reset("bed", small_intr, world.camera_height, seed=0)
    agent.act(world.observe("bed"))
    assert agent.step_records[-1].storey is None and agent.state.storey == 0


def test_unexplored_stairs_are_a_frontier_until_the_next_storey_is_visited():
    state = episode_state(AgentConfig(variant="frontier", detector="gt_noisy"))
    # a closed, fully seen room: no ordinary frontier
    paint(state, -3.0, 3.0, -3.0, 3.0, "free")
    for box in (
        (-3.2, 3.2, 3.0, 3.2),
        (-3.2, 3.2, -3.2, -3.0),
        (3.0, 3.2, -3.2, 3.2),
        (-3.2, -3.0, -3.2, 3.2),
    ):
        paint(state, *box, "obstacle")
    rows, cols = _footprint(state.map, 1.5, 2.5, -0.5, 0.5)
    state.map.stairs[rows, cols] = STAIRS_UP
    d = NearestFrontier(state).act(np.zeros(2), 0.0, blocked=False)
    assert d.reason == Reason.FRONTIER and state.navigator.num_frontiers == 1
    assert state.navigator.waypoint[0] >= 2.3  # the far end of the flight: walking there climbs
    assert state.navigator.waypoint[0] <= 2.6
    # upstairs already explored: the stairs are no frontier any more
    state2 = episode_state(
        AgentConfig(variant="frontier", detector="gt_noisy", patrol_when_explored=False)
    )
    state2.map = state.map
    state2.visited_storeys.add(1)
    d = NearestFrontier(state2).act(np.zeros(2), 0.0, blocked=False)
    assert d.reason == Reason.EXPLORED


def test_the_map_image_marks_stairs_and_names_the_storey():
    grid = np.ones((100, 100), np.uint8)
    grid[40:60, 70:90] = 3
    ctx = PerceptionContext(
        target="bed", obstacle_map=grid, agent_cell=(50, 50), cells_per_metre=10.0, storey=1
    )
    img = render_map_image(ctx, size=200, crop_m=10.0)
    stairs_px = np.all(img == np.array(COLOURS["stairs"], np.uint8), axis=-1)
    assert stairs_px.sum() > 500
    assert stairs_px[:, 100:].sum() > 0.9 * stairs_px.sum()  # +x is to the right
    plain = render_map_image(
        PerceptionContext(
            target="bed", obstacle_map=grid, agent_cell=(50, 50), cells_per_metre=10.0
        ),
        size=200,
        crop_m=10.0,
    )
    assert not np.array_equal(img, plain)  # the storey label is drawn


@pytest.mark.slow
def test_the_frontier_agent_climbs_to_the_goal_upstairs():
    """Two floors, the goal upstairs, the agent at the foot of the flight: the unexplored stairs
    are a frontier, it climbs them, switches to the upper storey's map and finds the bed."""
    intr = SMALL_INTR
    world = two_storey_world(intr)
    world.pos = np.array([0.6, 7.3])  # facing the bottom of the flight
    world.__post_init__()
    agent = make_agent(AgentConfig(variant="frontier", detector="gt_noisy", depth_stride=2))
    agent.reset("bed", intr, world.camera_height, seed=0)
    action = run_until_stop(agent, world, "bed", 200)
    storeys = [r.storey for r in agent.step_records]
    assert world.z == pytest.approx(3.0) and agent.state.storey == 1
    assert storeys[0] == 0 and storeys[-1] == 1 and storeys.index(1) > 10
    assert action == Action.STOP and agent.step_records[-1].mode == "goal"
    bed = next(b for b in world.boxes if b.category == "bed")
    dx = max(bed.x0 - world.pos[0], 0.0, world.pos[0] - bed.x1)
    dy = max(bed.y0 - world.pos[1], 0.0, world.pos[1] - bed.y1)
    assert math.hypot(dx, dy) <= AgentConfig().goal.stop_radius_m + 0.1


def _upstairs_world(intr: CameraIntrinsics, x: float, y: float, heading_deg: float) -> BoxWorld:
    """two_storey_world with floor east of the flight's top, the goal downstairs, the agent
    upstairs at (x, y) (its start: GPS z is 0 there)."""
    world = two_storey_world(intr, length=11.0, goal_upstairs=False)
    world.pos = np.array([x, y])
    world.heading = math.radians(heading_deg)
    world.z = 3.0
    world.__post_init__()
    return world


def test_a_drop_at_the_top_of_a_flight_is_stairs_down(intr):
    # looking down the flight from 3 m before its top: the treads are below the camera's
    # lowest ray, the floor just ends; the strip past the edge is stairs down, the stairwell
    # beyond it stays unknown (not free floor)
    world = _upstairs_world(intr, 10.0, 7.3, 180.0)
    omap = _map_of(world, AgentConfig())
    rows, cols = _footprint(omap, 3.05, 3.5, -0.3, 0.3)  # agent frame: edge 2.96 m ahead
    assert (omap.stairs[rows, cols] == STAIRS_DOWN).mean() > 0.8
    assert omap.obstacle[rows, cols].sum() == 0
    rows, cols = _footprint(omap, 4.0, 4.4, -0.3, 0.3)
    assert not omap.explored[rows, cols].any()
    # without the classifier, or without a 3-D GPS (storeys unknown: v1 houses keep their
    # records), the stairwell is mapped as free floor up to the range
    for plain in (
        _map_of(world, AgentConfig(stairs_from_depth=False)),
        _map_of(world, AgentConfig(), drops=False),
    ):
        assert plain.explored[rows, cols].all() and not plain.stairs.any()


def test_a_stairwell_too_close_for_its_edge_is_stairs_down_by_its_hole(intr):
    # 1.16 m before the top of the flight the camera's lowest ray (1.43 m out) already meets
    # the treads below the floor: the floor's end is out of view, but those points prove the
    # rays crossed the floor's height over a hole: those cells (not a strip past them: a
    # crossing can be at the hole's far side) are stairs down, the stairwell stays unknown.
    # Without the rule the stairwell was free floor
    world = _upstairs_world(intr, 8.2, 7.3, 180.0)  # agent frame: the edge 1.16 m ahead
    omap = _map_of(world, AgentConfig())
    rows, cols = _footprint(omap, 1.3, 1.45, -0.3, 0.3)  # where the lowest rays cross
    far_rows, far_cols = _footprint(omap, 1.7, 2.8, -0.3, 0.3)  # the stairwell past them
    assert (omap.stairs[rows, cols] == STAIRS_DOWN).mean() > 0.8
    assert not omap.explored[far_rows, far_cols].any()
    plain = _map_of(world, AgentConfig(floor_holes=False))
    assert not plain.stairs.any() and plain.explored[far_rows, far_cols].all()


def test_floor_holes_put_the_hole_where_the_ray_crossed_the_floor():
    cfg = AgentConfig()
    horizontal = np.full((4, 5), 1.0)
    height = np.zeros((4, 5))  # floor everywhere ...
    height[0, :] = -0.5  # ... but the top row's rays end 0.5 m below it, 2 m out
    horizontal[0, :] = 2.0
    valid = np.ones((4, 5), bool)
    holes = floor_holes(horizontal, height, valid, 0.88, cfg)
    assert holes == pytest.approx(np.full(5, 2.0 * 0.88 / 1.38))
    height[0, :] = -0.05  # less than hole_min_depth_m below the floor: no hole
    assert np.isnan(floor_holes(horizontal, height, valid, 0.88, cfg)).all()
    height[0, :] = -0.5
    valid[0, 2:] = False  # two columns are fewer than drop_min_columns
    assert np.isnan(floor_holes(horizontal, height, valid, 0.88, cfg)).all()


def test_an_open_floor_or_a_wall_is_no_drop(intr):
    for boxes in ([], [Box(2.0, -3.0, 2.1, 3.0, 0.0, 2.5)], [Box(1.5, -0.5, 2.0, 0.5, 0.0, 0.45)]):
        omap = _map_of(_world(intr, boxes), AgentConfig())
        assert not (omap.stairs == STAIRS_DOWN).any()


def test_wall_orientation():
    rng = np.random.default_rng(0)
    t = rng.uniform(0, 4, 400)
    x = np.concatenate([t, np.zeros(200), np.full(200, 4.0)])
    y = np.concatenate([np.zeros(400), t[:200], t[200:]])
    for deg in (0.0, 17.0, 45.0, 80.0):
        a = math.radians(deg)
        rx, ry = math.cos(a) * x - math.sin(a) * y, math.sin(a) * x + math.cos(a) * y
        phi = dominant_orientation(rx, ry)
        err = (math.degrees(phi) - deg + 45.0) % 90.0 - 45.0
        assert abs(err) <= 1.0
    assert dominant_orientation(np.zeros(3), np.zeros(3)) is None


def _run(world: BoxWorld, steps: int) -> tuple[Action | None, object]:
    intr = world.intrinsics
    agent = make_agent(AgentConfig(variant="frontier", detector="gt_noisy", depth_stride=2))
    agent.reset("bed", intr, world.camera_height, seed=0)
    return run_until_stop(agent, world, "bed", steps), agent


def _near_bed(world: BoxWorld) -> bool:
    bed = next(b for b in world.boxes if b.category == "bed")
    dx = max(bed.x0 - world.pos[0], 0.0, world.pos[0] - bed.x1)
    dy = max(bed.y0 - world.pos[1], 0.0, world.pos[1] - bed.y1)
    return math.hypot(dx, dy) <= AgentConfig().goal.stop_radius_m + 0.1


@pytest.mark.slow
def test_the_frontier_agent_walks_down_to_the_goal_downstairs():
    """Upstairs, the goal downstairs: the drop at the flight's top is a stairs-down frontier,
    the agent walks the flight it cannot see (reason `stairs`) and finds the bed."""
    world = _upstairs_world(SMALL_INTR, 10, 7.3, 180)
    action, agent = _run(world, 200)
    reasons = [r.reason for r in agent.step_records]
    assert world.z == pytest.approx(0.0) and agent.state.storey == -1
    assert reasons.count(Reason.STAIRS.value) >= 10
    assert action == Action.STOP and _near_bed(world)


@pytest.mark.slow
def test_the_frontier_agent_climbs_a_flight_entered_at_an_angle():
    """Started diagonally to the flight (45 deg to every wall), the agent steps onto it at an
    angle; the flight walk takes the flight's axis, not its heading, and reaches the top."""
    world = two_storey_world(SMALL_INTR)
    world.pos, world.heading = np.array([3.0, 4.0]), math.radians(45.0)
    world.__post_init__()
    action, agent = _run(world, 400)
    assert world.z == pytest.approx(3.0) and agent.state.storey == 1
    assert Reason.STAIRS.value in [r.reason for r in agent.step_records]
    assert action == Action.STOP and _near_bed(world)


def test_the_flight_walk_starts_only_on_a_flight_towards_an_unvisited_storey():
    state = episode_state(AgentConfig(variant="frontier", detector="gt_noisy"))
    walk = FlightWalk(state)
    state.standing = 0.0
    assert walk.act(np.zeros(2), 0.0, blocked=False) is None  # on the floor
    state.standing = 0.35
    state.visited_storeys.add(1)
    assert walk.act(np.zeros(2), 0.0, blocked=False) is None  # upstairs already seen
    state.visited_storeys.discard(1)
    assert walk.act(np.zeros(2), 0.0, blocked=False) == Action.MOVE_FORWARD
    assert walk.active
    state.standing = 0.0  # off the flight: the planner takes over
    assert walk.act(np.zeros(2), 0.0, blocked=False) is None and not walk.active


@pytest.mark.parametrize("name", ["full_storeys", "frontier_storeys", "full_no_storeys"])
def test_the_storey_presets_use_the_3d_gps(name):
    from pathlib import Path

    import yaml

    raw = yaml.safe_load((Path(__file__).parents[2] / "configs" / f"{name}.yaml").read_text())
    assert raw["sim"]["gps_dimensionality"] == 3
    assert raw["agent"]["storeys"]["storey_awareness"] is (name != "full_no_storeys")


def test_a_drop_whose_far_side_is_a_wall_below_the_floor(intr):
    # a hole in the floor 2 m ahead with a wall on its far side (a flight along an outer
    # wall): the rays past the floor's edge hit that wall below the floor, not out of range
    top = 3.0
    slab = [
        Box(-3.0, -3.0, 2.0, 3.0, top - 0.1, top),
        Box(2.0, 0.5, 4.0, 3.0, top - 0.1, top),
        Box(2.0, -3.0, 4.0, -0.5, top - 0.1, top),
    ]
    world = _world(intr, [*slab, Box(4.0, -3.0, 4.1, 3.0, 0.0, 6.0)])
    world.z = top
    omap = _map_of(world, AgentConfig())
    rows, cols = _footprint(omap, 2.1, 2.5, -0.3, 0.3)
    assert (omap.stairs[rows, cols] == STAIRS_DOWN).mean() > 0.5


def test_a_blocked_step_on_a_flight_moves_the_line_away_from_that_side():
    state = episode_state(AgentConfig(variant="frontier", detector="gt_noisy"))
    walk = FlightWalk(state)
    state.standing = -0.35  # going down, storey -1 not visited
    walk.act(np.zeros(2), 0.0, blocked=False)
    y0 = float(walk.origin[1])
    # heading 30 deg left of the axis and blocked: the wall is on the left, the line moves right
    walk.axis = np.array([1.0, 0.0])
    walk.act(np.array([0.5, y0]), math.radians(30.0), blocked=True)
    assert walk.origin[1] == pytest.approx(y0 - AgentConfig().storeys.stair_line_shift_m)
    walk.act(np.array([0.75, y0]), math.radians(-30.0), blocked=True)
    assert walk.origin[1] == pytest.approx(y0)
