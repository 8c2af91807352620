"""The path the agent is following and when to re-plan it, shared by exploration and goal mode.

Exploration strategies and the goal approach choose *where* to go; the navigator holds the
current waypoint and path, decides when a plan is stale (every `replan_every` steps, after a
blocked step, when a newly seen obstacle lands on the path) and turns the path into actions.
"""

from __future__ import annotations

import numpy as np

from objnav_mj.agent.config import PlannerConfig
from objnav_mj.agent.mapping import ObstacleMap
from objnav_mj.agent.planner import PlanGrid, build_plan_grid, next_action
from objnav_mj.types import Action

XY = tuple[float, float]


class Navigator:
    """Waypoint, path and re-planning state of one episode."""

    def __init__(self, config: PlannerConfig) -> None:
        self.config = config
        self.path: np.ndarray | None = None  # (N, 2) agent-frame xy
        self.waypoint: XY | None = None
        self.waypoint_value: float | None = None  # the chosen frontier's value
        self.num_frontiers = 0
        self.since_plan = 0
        self.force_replan = True
        self.blacklist: list[XY] = []  # exploration waypoints reached or stuck on
        self.blacklist_cleared = False

    def plan(self, omap: ObstacleMap, gps: np.ndarray) -> PlanGrid:
        """A fresh planning grid (distances from the agent); resets the re-plan clock."""
        self.since_plan = 0
        self.force_replan = False
        return build_plan_grid(omap, gps, self.config)

    def stale(self) -> bool:
        """No path, a re-plan was requested, or the path is `replan_every` steps old."""
        return self.path is None or self.force_replan or self.since_plan >= self.config.replan_every

    def path_blocked(self, omap: ObstacleMap) -> bool:
        """Has a newly seen obstacle landed on the next stretch of the path?"""
        cfg = self.config
        if self.path is None or len(self.path) < 2:
            return False
        pts = self.path[cfg.path_check_skip_points : cfg.path_check_points]
        if pts.size == 0:
            return False
        rows, cols = omap.frame.to_cell(pts[:, 0], pts[:, 1])
        return bool(omap.inflated[rows, cols].any())

    def follow(self, gps: np.ndarray, heading: float) -> Action:
        """The next action along the current path (pure pursuit)."""
        action, _ = next_action(self.path, gps, heading, self.config)
        return action

    def drop(self) -> None:
        """Forget the waypoint and path and re-plan at the next step."""
        self.waypoint = None
        self.path = None
        self.force_replan = True
