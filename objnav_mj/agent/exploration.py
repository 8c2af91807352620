"""Exploration strategies: where to go while the target is not confirmed (Algorithm 1).

Each variant is an object with one method, `act`, chosen from `STRATEGIES` by
`AgentConfig.variant`:

- `ValueMapFrontier` (full): frontiers ranked by the VLM value map (QueryValueMap), the
  nearest among the near-best (SelectExplorationWaypoint);
- `NearestFrontier` (frontier): the same selection with every value equal: nearest frontier;
- `RandomWalk` (random): forward while the map says the way is free, else a random turn;
- `OracleRankedFrontier` (oracle_ranked, privileged): the frontier minimising the path to it
  plus a cost the caller injects (`FrontierCost`: the bench passes the true geodesic to the
  goal); the agent never computes that cost itself.

The frontier strategies also follow leads (a first sighting worth a closer look) and patrol
when nothing is left to explore. See docs/agent.md, Frontier ranking and Policy.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable

import numpy as np

from objnav_mj.agent.config import AgentConfigError
from objnav_mj.agent.frontier_features import (
    FrontierFeatureSpec,
    SelectionView,
    frontier_features,
)
from objnav_mj.agent.frontier_prior import FrontierPrior
from objnav_mj.agent.frontiers import Frontier
from objnav_mj.agent.geometry import dominant_orientation
from objnav_mj.agent.mapping import STAIRS_DOWN, STAIRS_UP
from objnav_mj.agent.modes import Decision, Mode, Reason
from objnav_mj.agent.planner import (
    PlanGrid,
    bearing_error,
    find_frontiers,
    next_action,
    pooled_any,
    pooled_values,
    turn_towards,
)
from objnav_mj.agent.selection import (
    is_blacklisted,
    keep_unless_beaten,
    query_value_map,
    select_waypoint,
)
from objnav_mj.agent.side_flights import find_side_flights
from objnav_mj.agent.state import EpisodeState
from objnav_mj.constants import wrap_angle
from objnav_mj.types import Action

TURNS = (Action.TURN_LEFT, Action.TURN_RIGHT)

FrontierLog = Callable[[list[Frontier], np.ndarray], None]
"""Data-builder hook: (the ranked frontiers, their features) at every selection."""

FrontierCost = Callable[[np.ndarray], np.ndarray]
"""Frontier-ranking hook: (N, 2) points in the agent's frame (its GPS x, y) -> (N,) metres
still to go from each (inf: no way on). Only privileged variants take one."""


def _explore(action: Action, reason: Reason) -> Decision:
    return Decision(action, Mode.EXPLORE, reason)


class ExplorationStrategy(ABC):
    """One exploration behaviour; `act` is called once per explore-mode step."""

    def __init__(self, state: EpisodeState) -> None:
        self.state = state

    @abstractmethod
    def act(self, gps: np.ndarray, heading: float, blocked: bool) -> Decision:
        """The next exploration action; `blocked`: the last forward step did not move."""

    def new_storey(self) -> None:  # noqa: B027 - a hook; most strategies keep nothing
        """The agent changed storey (targets on the old one are meaningless now)."""


class FrontierExploration(ExplorationStrategy):
    """Frontier exploration with leads and patrol; subclasses rank the frontiers."""

    def __init__(self, state: EpisodeState) -> None:
        super().__init__(state)
        self.patrol_xy: tuple[float, float] | None = None
        self.flight = FlightWalk(state)
        # feet of the side flights marked so far, per storey: each is marked once, so blocked
        # steps that map its strip's obstacles later are not wiped by marking it again
        self.side_feet: dict[int, list[tuple[float, float]]] = {}
        self.heading = 0.0  # the pose at the current step (the frontier features read it)
        self._gps = np.zeros(2)
        self.on_ranked: FrontierLog | None = None  # a data builder's hook; None when running
        # the last selection's features: a ranking that read them hands them to on_ranked
        self._features: tuple[list[Frontier], PlanGrid, np.ndarray] | None = None

    def rank(self, frontiers: list[Frontier], grid: PlanGrid) -> None:
        """Set each frontier's `value` (higher = more promising); default: all equal."""

    def features(self, frontiers: list[Frontier], grid: PlanGrid) -> np.ndarray:
        """`frontier_features` of this selection, over the agent's sighting vocabulary
        (computed once per selection: the ranking and a data builder's hook both read them)."""
        cached = self._features
        if cached is not None and cached[0] is frontiers and cached[1] is grid:
            return cached[2]
        st = self.state
        sight = st.sightings
        view = SelectionView(
            target=st.memory.target,
            gps=np.asarray(self._gps, np.float64),
            heading=self.heading,
            storey=st.storey,
            storeys_visited=len(st.visited_storeys),
            step=st.step,
            sightings=sight,
        )
        features = frontier_features(frontiers, grid, view, self.feature_spec())
        self._features = (frontiers, grid, features)
        return features

    def feature_spec(self) -> FrontierFeatureSpec:
        """The feature spec of this strategy's features (the sighting vocabulary's)."""
        return FrontierFeatureSpec(self.state.sightings.categories)

    def choose(self, frontiers: list[Frontier]) -> Frontier | None:
        """SelectExplorationWaypoint over the ranked frontiers (tie margin, hysteresis)."""
        return select_waypoint(
            frontiers, self.state.navigator.waypoint, self.state.config.exploration
        )

    def act(self, gps: np.ndarray, heading: float, blocked: bool) -> Decision:
        st = self.state
        cfg, nav = st.config, st.navigator
        self.heading, self._gps = float(heading), gps
        nav.since_plan += 1
        reached = (
            nav.waypoint is not None
            and math.dist(gps, nav.waypoint) < cfg.exploration.waypoint_reached_m
        )
        if reached:
            nav.blacklist.append(nav.waypoint)
        if cfg.storeys.stair_commit:
            action = self.flight.act(gps, heading, blocked)
            if action is not None:
                return _explore(action, Reason.STAIRS)
        if st.memory.lead_xy is not None:
            decision = self._follow_lead(gps, heading)
            if decision is not None:
                return decision
        if nav.stale() or reached or nav.path_blocked(st.map):
            self._select_frontier(gps)
            if nav.waypoint is None and not nav.blacklist_cleared:
                nav.blacklist.clear()
                nav.blacklist_cleared = True
                self._select_frontier(gps)
        if nav.waypoint is None or nav.path is None:
            return _explore(Action.STOP, Reason.EXPLORED)  # nothing left to explore
        reason = Reason.PATROL if self.patrol_xy is not None else Reason.FRONTIER
        return _explore(nav.follow(gps, heading), reason)

    def _select_frontier(self, gps: np.ndarray) -> None:
        st = self.state
        cfg, nav = st.config, st.navigator
        grid = nav.plan(st.map, gps)
        if self._mark_side_flights(gps):
            grid = nav.plan(st.map, gps)
        frontiers = [
            f
            for f in find_frontiers(
                grid, cfg.exploration.min_frontier_cells, self._open_stairs(grid)
            )
            if not is_blacklisted(f.xy, nav.blacklist, cfg.exploration.blacklist_radius_m)
        ]
        self.rank(frontiers, grid)
        if self.on_ranked is not None and frontiers:
            self.on_ranked(frontiers, self.features(frontiers, grid))
        nav.num_frontiers = len(frontiers)
        chosen = self.choose(frontiers)
        if chosen is None:
            nav.waypoint, nav.waypoint_value, nav.path = None, None, None
            if cfg.exploration.patrol_when_explored and nav.blacklist_cleared:
                self._patrol(grid, gps)
            return
        self.patrol_xy = None
        if (
            nav.waypoint is None
            or math.dist(chosen.xy, nav.waypoint) > cfg.exploration.waypoint_switch_m
        ):
            st.stuck.waypoint_changed(st.step, chosen.xy)
        nav.waypoint = chosen.xy
        nav.waypoint_value = float(chosen.value)
        nav.path = grid.path_to(chosen.waypoint)

    def _open_stairs(self, grid: PlanGrid) -> np.ndarray | None:
        """Stair cells leading to a storey not visited yet: frontiers like any other."""
        st = self.state
        kinds = [
            kind
            for kind, storey in ((STAIRS_UP, st.storey + 1), (STAIRS_DOWN, st.storey - 1))
            if storey not in st.visited_storeys
        ]
        if not kinds:
            return None
        f = grid.factor
        rows, cols = grid.navigable.shape
        window = st.map.stairs[grid.r0 : grid.r0 + rows * f, grid.c0 : grid.c0 + cols * f]
        if not window.any():
            return None
        return pooled_any(np.isin(window, kinds), f)

    def _mark_side_flights(self, gps: np.ndarray) -> bool:
        """Mark the flights seen only from their side (side_flights.py) as stairs up while
        the storey above is not visited; True when the map changed."""
        st = self.state
        cfg, omap = st.config.storeys.side_flight, st.map
        if omap.edge_top is None or st.storey + 1 in st.visited_storeys:
            return False
        flights = find_side_flights(
            omap.edge_top, omap.frame, omap.explored_bounds(), (float(gps[0]), float(gps[1])), cfg
        )
        marked = False
        feet = self.side_feet.setdefault(st.storey, [])
        for flight in flights:
            if is_blacklisted(flight.foot_xy, feet, cfg.side_flight_same_m):
                continue  # marked before
            # a flight up starts from floor: in front of its foot the agent has seen free floor
            # (a balustrade seen going down through a stairwell climbs too, but ends in the hole)
            before = flight.before_foot(cfg.side_flight_floor_check_m)
            r, c = omap.frame.to_cell(*before)
            if not omap.frame.inside(r, c) or not omap.is_free_floor(int(r), int(c)):
                continue
            omap.mark_polygon_stairs(flight.footprint(cfg), STAIRS_UP)
            feet.append(flight.foot_xy)
            marked = True
        return marked

    def new_storey(self) -> None:
        """The agent changed storey: targets on the old one are meaningless."""
        self.patrol_xy = None

    def _patrol(self, grid: PlanGrid, gps: np.ndarray) -> None:
        """Nothing left to explore: walk to random reachable places for another look (the
        detector may have missed the target), instead of giving up with STOP."""
        st = self.state
        cfg, nav = st.config, st.navigator
        if (
            self.patrol_xy is not None
            and math.dist(gps, self.patrol_xy) > cfg.exploration.patrol_reached_m
        ):
            cell = grid.to_cell(*self.patrol_xy)
            if grid.inside(*cell) and np.isfinite(grid.dist[cell]):
                nav.waypoint = self.patrol_xy
                nav.path = grid.path_to(cell)
                return
        # a second pass: the places given up on get another chance
        st.memory.blacklist.clear()
        rr, cc = np.nonzero(
            np.isfinite(grid.dist) & (grid.dist >= cfg.exploration.patrol_min_distance_m)
        )
        if rr.size == 0:
            self.patrol_xy = None
            return
        i = int(st.rng.integers(rr.size))
        x, y = grid.to_xy(rr[i], cc[i])
        self.patrol_xy = (float(x), float(y))
        nav.waypoint = self.patrol_xy
        nav.path = grid.path_to((int(rr[i]), int(cc[i])))

    def _follow_lead(self, gps: np.ndarray, heading: float) -> Decision | None:
        """Go within `lead_radius_m` of an unconfirmed sighting of the target; None when the
        lead is over (expired, reached without confirmation, or unreachable)."""
        st = self.state
        cfg, nav, memory = st.config, st.navigator, st.memory
        lead = memory.lead_xy
        if memory.lead_expired(st.step):
            self._drop_lead(blacklist=False)
            return None
        if math.dist(gps, lead) <= cfg.goal.lead_radius_m and (
            nav.path is None or math.dist(nav.path[-1], gps) < cfg.exploration.waypoint_reached_m
        ):
            if abs(bearing_error(lead, gps, heading)) > math.radians(
                cfg.planner.turn_threshold_deg
            ):
                return _explore(turn_towards(lead, gps, heading), Reason.LEAD_FACE)
            self._drop_lead(blacklist=True)  # close, facing it, still not confirmed
            return None
        if nav.stale():
            grid = nav.plan(st.map, gps)
            rr, cc = np.nonzero(np.isfinite(grid.dist))
            if rr.size == 0:
                self._drop_lead(blacklist=True)
                return None
            x, y = grid.to_xy(rr, cc)
            e = np.hypot(x - lead[0], y - lead[1])
            ok = e <= cfg.goal.lead_radius_m - cfg.goal.lead_approach_margin_m
            i = (
                int(np.argmin(np.where(ok, grid.dist[rr, cc], np.inf)))
                if ok.any()
                else int(np.argmin(e))
            )
            nav.path = grid.path_to((int(rr[i]), int(cc[i])))
            nav.waypoint = (float(x[i]), float(y[i]))
            nav.waypoint_value = None
        return _explore(nav.follow(gps, heading), Reason.LEAD)

    def _drop_lead(self, blacklist: bool) -> None:
        self.state.memory.drop_lead(blacklist)
        self.state.navigator.drop()


class FlightWalk:
    """Walk a flight of stairs to its end once on it, towards a storey not visited yet.

    Going down, the treads ahead are below the camera's lowest ray (a flight's slope is about
    the camera's), so the map ahead stays unknown and the planner has nothing to plan on; going
    up, a flight entered at an angle has treads the map still holds as obstacles. Once the
    feet leave the storey's floor by `stair_commit_m`, the agent follows a straight line along
    the flight's axis (pure pursuit) until its feet are on a floor again: the flights of the
    houses are straight. The axis is a wall direction (walls meet at right angles; see
    `_axis_angle`); the line runs through the stair cells beside the agent. A blocked step
    moves the line `stair_line_shift_m` away from the side the agent was heading to (or, heading
    along the line, away from the side it is on).
    """

    def __init__(self, state: EpisodeState) -> None:
        self.state = state
        self.origin: np.ndarray | None = None
        self.axis: np.ndarray | None = None
        self.steps = 0
        self.cooldown_until = -1

    @property
    def active(self) -> bool:
        """Whether the agent is walking a flight."""
        return self.axis is not None

    def act(self, gps: np.ndarray, heading: float, blocked: bool) -> Action | None:
        """The next step along the flight, or None when not walking one."""
        st = self.state
        cfg = st.config
        on_flight = st.on_flight
        if self.axis is None:
            if not on_flight or st.step < self.cooldown_until:
                return None
            towards = st.storey + (1 if st.standing > 0 else -1)
            if towards in st.visited_storeys:
                return None
            self._start(gps, heading, STAIRS_UP if st.standing > 0 else STAIRS_DOWN)
        elif not on_flight or self.steps >= cfg.storeys.stair_commit_max_steps:
            if on_flight:  # abandoned: let the planner try something else for a while
                self.cooldown_until = st.step + cfg.storeys.stair_commit_max_steps // 2
            self.stop()
            return None
        self.steps += 1
        assert self.origin is not None and self.axis is not None
        normal = np.array([-self.axis[1], self.axis[0]])
        rel = gps - self.origin
        if blocked:  # against a side: move the line away from the side it was heading to
            side = math.sin(heading - math.atan2(self.axis[1], self.axis[0]))
            if abs(side) < 0.05:  # heading along the line: away from where the agent is
                side = float(rel @ normal)
            self.origin = self.origin - cfg.storeys.stair_line_shift_m * np.sign(side) * normal
            rel = gps - self.origin
        s = float(rel @ self.axis)
        ahead = self.origin + np.outer(
            s
            + np.array(
                [
                    0.0,
                    cfg.storeys.stair_commit_lookahead_m,
                    2 * cfg.storeys.stair_commit_lookahead_m,
                ]
            ),
            self.axis,
        )
        action, _ = next_action(ahead, gps, heading, cfg.planner)
        return action

    def stop(self) -> None:
        """Off the flight (or abandoned): the planner takes over again."""
        self.origin, self.axis, self.steps = None, None, 0
        self.state.navigator.drop()

    def _start(self, gps: np.ndarray, heading: float, kind: int) -> None:
        st = self.state
        omap = st.map
        f = omap.frame
        r, c = (int(v) for v in f.to_cell(gps[0], gps[1]))
        k = int(round(st.config.storeys.stair_walls_radius_m * f.cells_per_metre))
        r0, c0 = max(r - k, 0), max(c - k, 0)
        win = omap.obstacle[r0 : r + k + 1, c0 : c + k + 1]
        rows, cols = np.nonzero(win)
        x, y = f.to_xy(rows + r0, cols + c0)
        phi = dominant_orientation(np.asarray(x, np.float64), np.asarray(y, np.float64))
        angle = heading if phi is None else self._axis_angle(gps, heading, phi, kind)
        axis = np.array([math.cos(angle), math.sin(angle)])
        normal = np.array([-axis[1], axis[0]])
        origin = np.asarray(gps, np.float64).copy()
        k = int(round(st.config.storeys.stair_walls_radius_m / 2.5 * f.cells_per_metre))
        r0, c0 = max(r - k, 0), max(c - k, 0)
        rows, cols = np.nonzero(omap.stairs[r0 : r + k + 1, c0 : c + k + 1] == kind)
        if rows.size:  # through the middle of the stair cells beside the agent
            sx, sy = f.to_xy(rows + r0, cols + c0)
            centre = np.array([float(np.mean(sx)), float(np.mean(sy))])
            origin = origin + float((centre - origin) @ normal) * normal
        self.origin, self.axis, self.steps = origin, axis, 0

    def _axis_angle(self, gps: np.ndarray, heading: float, phi: float, kind: int) -> float:
        """Of the four wall directions (all but the one behind the agent), the one with the
        longest run of stair or unknown cells ahead, on lines up to 0.4 m either side of the
        agent (it may stand at a flight's edge): up a flight its treads are mapped, down it
        the stairwell is unknown; a side wall or the floor beside the flight ends a run early.
        Ties go to the direction nearest the heading. A direction within `stair_axis_snap_deg`
        of the heading is taken without looking: flights in the houses are entered from their
        ends (a balustrade or a wall runs along each side), so the agent steps on along them."""
        omap = self.state.map
        f = omap.frame
        t = np.arange(0.1, 3.0, 0.05)
        best, best_key = heading, (-1.0, 0.0)
        quarter = math.pi / 2.0
        nearest = phi + quarter * round((heading - phi) / quarter)
        if abs(wrap_angle(nearest - heading)) <= math.radians(
            self.state.config.storeys.stair_axis_snap_deg
        ):
            return float(nearest)
        for k in range(4):
            angle = phi + k * quarter
            off = abs(float(wrap_angle(angle - heading)))
            if off > math.radians(135.0):
                continue
            c, s = math.cos(angle), math.sin(angle)
            run = 0.0
            for lateral in (-0.4, -0.2, 0.0, 0.2, 0.4):
                x = gps[0] + t * c - lateral * s
                y = gps[1] + t * s + lateral * c
                rows, cols = f.to_cell(x, y)
                inside = f.inside(rows, cols)
                rows, cols = np.where(inside, rows, 0), np.where(inside, cols, 0)
                stop = ~inside | (omap.obstacle[rows, cols] > 0)
                floor = (omap.explored[rows, cols] > 0) & (omap.stairs[rows, cols] != kind)
                stop |= floor & (t > 0.3)
                run = max(run, float(t[np.argmax(stop)]) if stop.any() else float(t[-1]))
            key = (run, -off)
            if key > best_key:
                best, best_key = angle, key
        return best


class NearestFrontier(FrontierExploration):
    """The `frontier` baseline: every frontier has the same value, so the nearest wins."""


class ValueMapFrontier(FrontierExploration):
    """The paper's explorer: a frontier's value is the value map around it (QueryValueMap)."""

    def rank(self, frontiers: list[Frontier], grid: PlanGrid) -> None:
        st = self.state
        vals = pooled_values(grid, st.values.value)
        r = int(round(st.config.exploration.frontier_query_radius_cells / grid.factor))
        for f in frontiers:
            f.value = query_value_map(f, vals, r)


class OracleRankedFrontier(FrontierExploration):
    """Privileged ceiling: the frontier minimising the path to it on the agent's map plus the
    injected cost from it to the goal (the true geodesic, from the bench). Everything else,
    perception, leads and goal approach included, is the frontier agent's."""

    def __init__(self, state: EpisodeState, cost: FrontierCost) -> None:
        super().__init__(state)
        self.cost = cost

    def rank(self, frontiers: list[Frontier], grid: PlanGrid) -> None:
        if not frontiers:
            return
        to_goal = np.asarray(self.cost(np.array([f.xy for f in frontiers], np.float64)), float)
        for f, rest in zip(frontiers, to_goal, strict=True):
            f.value = -(f.distance + float(rest))  # higher = shorter total

    def choose(self, frontiers: list[Frontier]) -> Frontier | None:
        """The shortest total (nearest on ties): no tie margin, no hysteresis."""
        return max(frontiers, key=lambda f: (f.value, -f.distance), default=None)


class PriorRankedFrontier(ValueMapFrontier):
    """The full agent with the learned frontier prior: the frontier minimising the path to it
    plus `prior_weight` x the prior's predicted metres from it to the target, minus
    `value_weight_m` x its value-map value above 0.5 (the VLM's say, in metres). The current
    waypoint is kept unless another's total is shorter by `prior_hysteresis_m`."""

    def __init__(self, state: EpisodeState, prior: FrontierPrior) -> None:
        super().__init__(state)
        self.prior = prior

    def feature_spec(self) -> FrontierFeatureSpec:
        return self.prior.spec

    def rank(self, frontiers: list[Frontier], grid: PlanGrid) -> None:
        if not frontiers:
            return
        super().rank(frontiers, grid)  # the value map's values (QueryValueMap)
        cfg = self.state.config.exploration
        rest = self.prior.remaining(self.features(frontiers, grid))
        for f, r in zip(frontiers, rest, strict=True):
            bonus = cfg.value_weight_m * (f.value - 0.5)
            f.value = round(-(f.distance + cfg.prior_weight * float(r)) + bonus, 2)

    def choose(self, frontiers: list[Frontier]) -> Frontier | None:
        """The shortest total; the current waypoint's frontier unless beaten by the margin."""
        best = max(frontiers, key=lambda f: (f.value, -f.distance), default=None)
        if best is None:
            return None
        cfg = self.state.config.exploration
        return keep_unless_beaten(
            frontiers,
            best,
            self.state.navigator.waypoint,
            cfg.prior_hysteresis_m,
            cfg.blacklist_radius_m,
        )


class RandomWalk(ExplorationStrategy):
    """Random walk with collision avoidance on the agent's own map."""

    def __init__(self, state: EpisodeState) -> None:
        super().__init__(state)
        self.turns_left = 0

    def act(self, gps: np.ndarray, heading: float, blocked: bool) -> Decision:
        st = self.state
        cfg = st.config
        if self.turns_left > 0:
            self.turns_left -= 1
            return _explore(st.turn_dir, Reason.RANDOM_TURN)
        ahead = cfg.random_walk.random_free_ahead_steps * cfg.embodiment.forward_step
        ahead_free = st.map.is_free_ahead(gps, heading, ahead)
        if blocked or not ahead_free or st.rng.random() < cfg.random_walk.random_turn_prob:
            st.turn_dir = TURNS[int(st.rng.integers(2))]
            self.turns_left = int(st.rng.integers(0, cfg.random_walk.random_turn_steps))
            return _explore(st.turn_dir, Reason.RANDOM_TURN)
        return _explore(Action.MOVE_FORWARD, Reason.RANDOM_WALK)


STRATEGIES: dict[str, type[ExplorationStrategy]] = {
    "full": ValueMapFrontier,
    "frontier": NearestFrontier,
    "random": RandomWalk,
    "oracle_ranked": OracleRankedFrontier,
}
"""The exploration strategy of each `AgentConfig.variant`."""


def make_strategy(
    variant: str,
    state: EpisodeState,
    frontier_cost: FrontierCost | None = None,
    frontier_prior: FrontierPrior | None = None,
) -> ExplorationStrategy:
    """The strategy object of a variant (a ValueError names the known ones); the privileged
    `oracle_ranked` needs the caller's `frontier_cost`; `full` with a `frontier_prior` ranks
    by it (PriorRankedFrontier)."""
    try:
        cls = STRATEGIES[variant]
    except KeyError:
        known = ", ".join(sorted(STRATEGIES))
        raise AgentConfigError(f"unknown agent variant {variant!r} (known: {known})") from None
    if cls is OracleRankedFrontier:
        if frontier_cost is None:
            raise AgentConfigError(
                f"agent variant {variant!r} is privileged: it needs a frontier_cost from the "
                "bench (objnav-bench run --agent oracle_ranked)"
            )
        return cls(state, frontier_cost)
    if cls is ValueMapFrontier and frontier_prior is not None:
        return PriorRankedFrontier(state, frontier_prior)
    return cls(state)
