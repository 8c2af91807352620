"""Flights seen from their side: the climbing line of top edges, the strip marked as stairs,
and the frontier agent that climbs a flight it has only walked past."""

from __future__ import annotations

import math

import numpy as np
import pytest
from agent_testkit import SMALL_INTR, run_until_stop

from objnav_mj.agent import AgentConfig, make_agent
from objnav_mj.agent.mapping import STAIRS_UP, ObstacleMap
from objnav_mj.agent.side_flights import _fit_flight, find_side_flights, top_edges
from objnav_mj.agent.synthetic import Box, BoxWorld, two_storey_world
from objnav_mj.types import Action

CFG = AgentConfig()
SIDE = CFG.storeys.side_flight
RISE, RUN = 0.176, 0.29


def _side_line(with_treads: bool = True, with_rail: bool = True, n: int = 10):
    """Top edges of a flight rising along +x from x = 0, its side on y = 0, seen from y < 0:
    the treads' corners (a sawtooth) and a balustrade 1.05 m above them."""
    xs, zs = [], []
    for i in range(n):
        for x in np.arange(i * RUN, (i + 1) * RUN, 0.05):
            if with_treads:
                xs.append(x)
                zs.append((i + 1) * RISE)
            if with_rail:
                xs.append(x)
                zs.append(1.05 + x * RISE / RUN)
    xy = np.stack([np.asarray(xs), np.zeros(len(xs))], axis=1)
    return xy, np.asarray(zs)


@pytest.mark.parametrize("treads,rail", [(True, True), (True, False), (False, True)])
def test_a_climbing_line_of_top_edges_is_a_flight_with_its_foot_at_the_bottom(treads, rail):
    xy, z = _side_line(treads, rail)
    flight = _fit_flight(xy, z, (1.0, -2.0), SIDE)
    assert flight is not None
    assert abs(flight.uphill) < 0.05  # up along +x
    assert flight.across == pytest.approx(math.pi / 2, abs=0.05)  # away from the observer
    assert -0.6 < flight.foot_xy[0] < 0.3 and abs(flight.foot_xy[1]) < 0.05
    assert flight.length_m > 2.0


def test_the_direction_follows_the_climb_and_the_side_follows_the_observer():
    xy, z = _side_line()
    flight = _fit_flight(-xy, z, (-1.0, -2.0), SIDE)  # rising along -x, seen from y < 0
    assert abs(abs(flight.uphill) - math.pi) < 0.05
    assert flight.across == pytest.approx(math.pi / 2, abs=0.05)
    seen_from_north = _fit_flight(xy, z, (1.0, 2.0), SIDE)
    assert seen_from_north.across == pytest.approx(-math.pi / 2, abs=0.05)


@pytest.mark.parametrize(
    "z_of_x",
    [
        lambda x: np.full_like(x, 0.75),  # a table's edge
        lambda x: np.where(x < 0.8, 0.45, 0.9),  # a sofa's seat, then its back
        lambda x: 0.3 + 1.5 * x,  # too steep for stairs
        lambda x: 0.3 + 0.15 * x,  # too shallow
    ],
)
def test_level_stepped_or_wrong_slope_edges_are_no_flight(z_of_x):
    x = np.arange(0.0, 1.6, 0.05)
    xy = np.stack([x, np.zeros_like(x)], axis=1)
    assert _fit_flight(xy, z_of_x(x), (0.5, -2.0), SIDE) is None


def test_a_wide_group_is_no_flight():
    rng = np.random.default_rng(0)
    xy = rng.uniform(0.0, 2.0, (200, 2))  # a tabletop seen from above, not a line
    assert _fit_flight(xy, 0.3 + 0.6 * xy[:, 0], (0.0, -2.0), SIDE) is None


def test_top_edges_need_something_farther_above():
    rows, cols = 6, 4
    horizontal = np.full((rows, cols), 2.0)
    valid = np.ones((rows, cols), bool)
    height = np.linspace(1.4, 0.2, rows)[:, None].repeat(cols, axis=1)
    assert not top_edges(horizontal, valid, height, SIDE).any()  # one continuous wall
    horizontal[:2] = 4.0  # an object's top at row 2, the far wall above it
    edges = top_edges(horizontal, valid, height, SIDE)
    assert edges[2].all() and edges.sum() == cols


def _side_walk_map(world: BoxWorld, poses: list[tuple[float, float, float]]) -> ObstacleMap:
    omap = ObstacleMap(CFG)
    for x, y, heading_deg in poses:
        world.pos = np.array([x, y])
        world.heading = math.radians(heading_deg)  # the start pose stays the GPS origin
        obs = world.observe("bed")
        gps = np.asarray(obs.gps, dtype=np.float64)[:2]
        heading = float(np.asarray(obs.compass).reshape(-1)[0])
        omap.update(obs.depth, world.intrinsics, world.camera_height, gps, heading, 0.0, True)
    return omap


def test_a_flight_walked_past_on_its_side_is_found_and_marked(intr):
    # two_storey_world: a flight along the north wall, y 6.8-7.8, rising along +x from x = 2;
    # the agent walks past its south side looking at it, never at its foot
    world = two_storey_world(intr)
    poses = [(x, 5.0, h) for x in (3.0, 4.0, 5.0, 6.0) for h in (60.0, 90.0, 120.0)]
    omap = _side_walk_map(world, poses)
    # seen from the side, the column profiles find no stairs: only the side-flight rule does
    assert not (omap.stairs == STAIRS_UP).any()
    flights = find_side_flights(omap.edge_top, omap.frame, omap.explored_bounds(), (3.0, 3.5), SIDE)
    assert len(flights) == 1
    f = flights[0]
    # agent frame: the start pose (1.5, 1.5), heading 0, is the origin
    assert 1.2 < f.foot_xy[0] + 1.5 < 2.6 and 6.6 < f.foot_xy[1] + 1.5 < 7.0
    assert abs(f.uphill) < 0.15 and f.across == pytest.approx(math.pi / 2, abs=0.15)
    omap.mark_polygon_stairs(f.footprint(SIDE), STAIRS_UP)
    r, c = omap.frame.to_cell(3.0 - 1.5, 7.2 - 1.5)  # on the flight's treads
    assert omap.stairs[r, c] == STAIRS_UP and omap.explored[r, c] and not omap.obstacle[r, c]


def test_furniture_walked_past_is_no_flight(intr):
    boxes = [
        Box(-0.1, -0.1, 8.1, 0.0, 0.0, 3.0),
        Box(-0.1, 8.0, 8.1, 8.1, 0.0, 3.0),
        Box(-0.1, -0.1, 0.0, 8.1, 0.0, 3.0),
        Box(8.0, -0.1, 8.1, 8.1, 0.0, 3.0),
        Box(2.0, 6.5, 3.6, 7.5, 0.0, 0.75, "table"),
        Box(4.0, 6.8, 6.0, 7.6, 0.0, 0.45, "sofa"),
        Box(4.0, 7.6, 6.0, 7.9, 0.0, 0.9, "sofa"),
        Box(6.5, 7.0, 7.5, 7.9, 0.0, 1.8, "cabinet"),
        Box(1.0, 3.0, 1.6, 3.6, 0.0, 0.5, "stool"),
    ]
    world = BoxWorld(boxes=boxes, intrinsics=intr, pos=np.array([1.5, 1.5]), gps_3d=True)
    poses = [(x, 5.0, h) for x in (2.0, 3.0, 4.0, 5.0, 6.0) for h in (60.0, 90.0, 120.0, 180.0)]
    omap = _side_walk_map(world, poses)
    assert omap.edge_top is not None and np.isfinite(omap.edge_top).sum() > 20
    assert (
        find_side_flights(omap.edge_top, omap.frame, omap.explored_bounds(), (3.0, 3.5), SIDE) == []
    )


def _climbs_from_the_side(side_flights: bool) -> tuple[int, bool]:
    """The frontier agent starts south of the flight facing east, so it sees the flight only
    from its side; (the storey it ends on, whether it stopped at the bed upstairs)."""
    intr = SMALL_INTR
    world = two_storey_world(intr)
    world.pos = np.array([5.0, 5.6])
    world.heading = 0.0
    world.__post_init__()
    # the synthetic world has a semantic image, not what the learned net was trained on
    config = AgentConfig(
        variant="frontier", detector="gt_noisy", depth_stride=2, side_flights=side_flights
    )
    agent = make_agent(config)
    agent.reset("bed", intr, world.camera_height, seed=0)
    action = run_until_stop(agent, world, "bed", 300)
    return agent.state.storey, action == Action.STOP and agent.step_records[-1].mode == "goal"


def test_the_frontier_agent_climbs_a_flight_it_only_saw_from_its_side():
    storey, found = _climbs_from_the_side(side_flights=True)
    assert storey == 1 and found
    # without the rule the same walk never finds the flight (the known limit it lifts)
    assert _climbs_from_the_side(side_flights=False) == (0, False)
