"""The mode machine: which part of the policy decides this step, and the transitions.

    init --(turned 360 deg)--> explore --(candidate confirmed)--> goal --(gave up)--> explore
    explore --(stuck rule fired)--> backup --(queue empty)--> explore
    init --(candidate confirmed)--> goal
    goal --(about to STOP on a flight of stairs)--> explore

Goal mode is checked first every step (a confirmation can end the init turn early); explore
mode delegates to the variant's `ExplorationStrategy`. Every step yields one `Decision`.
With storeys known (a 3-D GPS), goal mode is neither entered nor allowed to STOP while the
feet are off the storey's floor (`stair_commit_m`): an ObjectNav goal is reached standing on a
floor, and what the detector finds on the stairs (the treads, the balustrade, an object a
storey away) made agents stop there; the flight walk takes them to the next floor instead.
"""

from __future__ import annotations

import logging
import math

import numpy as np

from objnav_mj.agent.exploration import TURNS, ExplorationStrategy
from objnav_mj.agent.goal_approach import GoalApproach
from objnav_mj.agent.modes import Decision, Mode, Reason
from objnav_mj.agent.state import EpisodeState
from objnav_mj.types import Action

log = logging.getLogger(__name__)


class ModeMachine:
    """The current mode, the init turn, the backup queue; `decide` once per step."""

    def __init__(
        self,
        state: EpisodeState,
        strategy: ExplorationStrategy,
        approach: GoalApproach,
        needs_vlm: bool,
    ) -> None:
        self.state = state
        self.strategy = strategy
        self.approach = approach
        self.needs_vlm = needs_vlm  # goal mode also needs the VLM's "found"
        self.mode = Mode.INIT
        self.init_left = int(math.ceil(360.0 / state.config.embodiment.turn_angle_deg))
        self.backup_queue: list[Action] = []
        self.last_success: Action | None = None  # the last action that did what it should

    def decide(self, gps: np.ndarray, heading: float, blocked: bool) -> Decision:
        """This step's decision (the mode transitions happen on the way)."""
        st = self.state
        on_flight = st.on_flight
        if self.mode != Mode.GOAL and not on_flight and st.memory.triggered(self.needs_vlm):
            self.mode = Mode.GOAL
            st.memory.lead_xy = None
            self.approach.start()
        if self.mode == Mode.GOAL:
            decision = self.approach.act(gps, heading)
            if decision is not None and not (on_flight and decision.action == Action.STOP):
                return decision
            self.mode = Mode.EXPLORE  # gave up on the candidate, or walked onto a flight
        if self.mode == Mode.INIT:
            if self.init_left > 0:
                self.init_left -= 1
                return Decision(Action.TURN_LEFT, Mode.INIT, Reason.INIT_TURN)
            self.mode = Mode.EXPLORE
            st.stuck.reset_window(st.step)  # the init turn is not a turn loop
        if self.mode == Mode.BACKUP:
            if self.backup_queue:
                return Decision(self._next_backup(gps, heading), Mode.BACKUP, Reason.BACKUP)
            self.mode = Mode.EXPLORE
            st.navigator.force_replan = True
        stuck = st.stuck.check(st.step)
        if stuck is not None:
            return self._start_backup(gps, heading, stuck)
        return self.strategy.act(gps, heading, blocked)

    def new_storey(self) -> None:
        """Arrived on another storey: a candidate being approached was on the old one."""
        if self.mode == Mode.GOAL:
            self.mode = Mode.EXPLORE
        self.strategy.new_storey()

    def _start_backup(self, gps: np.ndarray, heading: float, reason: str) -> Decision:
        """Backup plan: repeat the last successful action for `backup_steps` steps."""
        st = self.state
        log.debug("stuck (%s) at step %d", reason, st.step)
        nav = st.navigator
        if nav.waypoint is not None:
            nav.blacklist.append(nav.waypoint)
        nav.drop()
        last = self.last_success or Action.TURN_LEFT
        st.turn_dir = TURNS[int(st.rng.integers(2))]
        self.backup_queue = [last] * st.config.stuck.backup_steps
        st.stuck.reset_window(st.step)
        self.mode = Mode.BACKUP
        return Decision(self._next_backup(gps, heading), Mode.BACKUP, Reason.STUCK, stuck=reason)

    def _next_backup(self, gps: np.ndarray, heading: float) -> Action:
        """The next queued action; a forward step the map says is blocked becomes a turn."""
        st = self.state
        action = self.backup_queue.pop(0)
        if action == Action.MOVE_FORWARD and not st.map.is_free_ahead(
            gps, heading, st.config.embodiment.forward_step
        ):
            action = st.turn_dir
        return action
