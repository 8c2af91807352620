"""Stuck detection (paper Section 4): no progress, oscillation between waypoints, turn loops."""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from objnav_mj.agent.config import AgentConfig
from objnav_mj.types import Action


class StuckDetector:
    """Watches poses, actions and waypoint switches; `check` names the first rule that fires."""

    def __init__(self, config: AgentConfig) -> None:
        self.config = config
        s = config.stuck
        n = max(s.no_progress_steps, s.oscillation_window, s.turn_pattern_len) + 1
        self.positions: deque[tuple[float, float]] = deque(maxlen=n)
        self.actions: deque[Action] = deque(maxlen=n)
        self.switches: deque[tuple[int, tuple[float, float]]] = deque(maxlen=16)
        self.blocked_run = 0
        self.quiet_until = 0

    def observe(self, step: int, gps: np.ndarray, blocked: bool) -> None:
        """Record the pose at the start of a step and whether the last forward was blocked."""
        self.positions.append((float(gps[0]), float(gps[1])))
        self.blocked_run = self.blocked_run + 1 if blocked else 0

    def record_action(self, action: Action) -> None:
        """Record the action the agent took."""
        self.actions.append(action)

    def waypoint_changed(self, step: int, xy: tuple[float, float]) -> None:
        """Record a switch of the exploration waypoint."""
        self.switches.append((step, xy))

    def reset_window(self, step: int) -> None:
        """After a backup plan, give the agent time before judging it again."""
        self.positions.clear()
        self.actions.clear()
        self.switches.clear()
        self.blocked_run = 0
        self.quiet_until = step + self.config.stuck.backup_steps

    def check(self, step: int) -> str | None:
        """'blocked', 'no_progress', 'oscillation', 'turn_loop' or None."""
        cfg = self.config
        if step < self.quiet_until:
            return None
        if self.blocked_run >= cfg.stuck.blocked_steps:
            return "blocked"
        n = cfg.stuck.no_progress_steps
        if len(self.positions) > n:
            recent = list(self.positions)[-n - 1 :]
            x0, y0 = recent[0]
            spread = max(math.hypot(x - x0, y - y0) for x, y in recent)
            if spread < cfg.stuck.no_progress_m:
                return "no_progress"
        recent_sw = [xy for s, xy in self.switches if s > step - cfg.stuck.oscillation_window]
        back = 0
        for i in range(2, len(recent_sw)):
            a, c = recent_sw[i - 2], recent_sw[i]
            if math.hypot(a[0] - c[0], a[1] - c[1]) < cfg.exploration.blacklist_radius_m:
                back += 1
        if back + 1 >= cfg.stuck.oscillation_switches:
            return "oscillation"
        k = cfg.stuck.turn_pattern_len
        if len(self.actions) >= k:
            last = list(self.actions)[-k:]
            if all(a in (Action.TURN_LEFT, Action.TURN_RIGHT) for a in last):
                return "turn_loop"
        return None
