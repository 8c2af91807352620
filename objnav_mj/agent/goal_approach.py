"""Goal mode: walk to the confirmed candidate's approach ring and decide when to STOP.

STOP when the candidate is in view, confirmed, and its near surface is within
`stop_radius_m` (or the mask has no valid depth: nearer than min_depth). Near it, facing it
and not seeing it for `goal_near_miss_frames` frames: a trusted candidate gets a STOP, any
other is given up (it was a confusion or a false positive). See docs/agent.md, Policy.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from objnav_mj.agent.modes import Decision, Mode, Reason
from objnav_mj.agent.planner import PlanGrid, bearing_error, turn_towards
from objnav_mj.agent.state import EpisodeState
from objnav_mj.types import Action


def approach_cell(
    grid: PlanGrid, points: np.ndarray | None, lo_m: float, hi_m: float
) -> tuple[int, int] | None:
    """Nearest (geodesic) reachable cell whose distance to the object's points lies in
    [lo_m, hi_m], else the reachable cell closest to the object; None if none is reachable."""
    reach = np.isfinite(grid.dist)
    if not reach.any() or points is None:
        return None
    rows, cols = grid.to_cells(points[:, 0], points[:, 1])
    h, w = grid.dist.shape
    ok = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
    if not ok.any():
        return None
    free = np.ones((h, w), np.uint8)
    free[rows[ok], cols[ok]] = 0
    e = cv2.distanceTransform(free, cv2.DIST_L2, 5) * grid.cell_m
    near = reach & (e <= hi_m) & (e >= lo_m)
    if near.any():
        i = int(np.argmin(np.where(near, grid.dist, np.inf)))
    else:
        i = int(np.argmin(np.where(reach, e, np.inf)))
    return i // w, i % w


def _goal(action: Action, reason: Reason) -> Decision:
    return Decision(action, Mode.GOAL, reason)


class GoalApproach:
    """The goal mode of one episode; `start` on entering it, `act` per step."""

    def __init__(self, state: EpisodeState) -> None:
        self.state = state
        self.steps = 0
        self.near_misses = 0

    def start(self) -> None:
        """Entering goal mode: a fresh step budget and a fresh plan."""
        self.steps = 0
        self.near_misses = 0
        self.state.navigator.path = None
        self.state.navigator.force_replan = True

    def give_up(self) -> None:
        """The candidate is not the target: forget it, re-plan exploration."""
        self.state.memory.give_up()
        self.state.navigator.path = None
        self.state.navigator.force_replan = True

    def act(self, gps: np.ndarray, heading: float) -> Decision | None:
        """The next goal-mode decision; None after giving up (exploration takes over)."""
        st = self.state
        cfg, nav, memory = st.config, st.navigator, st.memory
        self.steps += 1
        memory.refresh_xy(gps)
        if memory.xy is None or self.steps > cfg.goal.goal_give_up_steps or memory.contradicted:
            self.give_up()
            return None
        goal = memory.xy
        d = math.dist(gps, goal)
        if memory.in_view and memory.confirmed and (memory.near or d <= cfg.goal.stop_radius_m):
            return _goal(Action.STOP, Reason.GOAL_IN_VIEW_STOP)
        err = bearing_error(goal, gps, heading)
        if d <= cfg.goal.stop_radius_m:
            if abs(err) > math.radians(cfg.goal.goal_face_tolerance_deg):
                return _goal(turn_towards(goal, gps, heading), Reason.GOAL_FACE)
            # facing it from close by and not seeing it: a well-confirmed object is trusted
            # (STOP), a barely-seen one was not the target after all (give up)
            self.near_misses += 1
            if self.near_misses >= cfg.goal.goal_near_miss_frames:
                if memory.trusted:
                    return _goal(Action.STOP, Reason.GOAL_TRUSTED_STOP)
                self.give_up()
                return None
            turn = Action.TURN_LEFT if self.near_misses % 2 else Action.TURN_RIGHT
            return _goal(turn, Reason.GOAL_SEARCH)
        nav.since_plan += 1
        if nav.stale() or nav.path_blocked(st.map):
            grid = nav.plan(st.map, gps)
            cell = approach_cell(
                grid,
                memory.points,
                cfg.goal.approach_min_m,
                cfg.goal.stop_radius_m - cfg.goal.approach_margin_m,
            )
            if cell is None:
                self.give_up()
                return None
            nav.path = grid.path_to(cell)
        if len(nav.path) <= 2 or math.dist(nav.path[-1], gps) < cfg.planner.path_end_reached_m:
            if abs(err) > math.radians(cfg.planner.turn_threshold_deg):
                return _goal(turn_towards(goal, gps, heading), Reason.GOAL_FACE)
            if st.map.is_free_ahead(gps, heading, cfg.embodiment.forward_step):
                return _goal(Action.MOVE_FORWARD, Reason.GOAL_APPROACH)
            nav.force_replan = True
            return _goal(turn_towards(goal, gps, heading), Reason.GOAL_FACE)
        return _goal(nav.follow(gps, heading), Reason.GOAL_APPROACH)
