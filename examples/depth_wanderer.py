"""A custom agent in a few dozen lines: wander on depth, head for the goal once detected.

    objnav-bench run --split mini --agent examples.depth_wanderer:make_agent
    python -c "from objnav_mj.bench import evaluate; from examples.depth_wanderer import \
    make_agent; print(evaluate(make_agent, split='mini').success_rate)"

It uses only what an agent may see (objnav_mj.types.Observation) and the built-in detector.
"""

from __future__ import annotations

import numpy as np

from objnav_mj.agent import Detector, DetectorConfig, SemanticDetector
from objnav_mj.bench.agent_api import EpisodeStart
from objnav_mj.types import Action, Observation

STOP_DISTANCE_M = 0.9  # the goal's median depth at which to call STOP
CLEAR_AHEAD_M = 0.8  # walk on while the view straight ahead is at least this free


class DepthWanderer:
    """Walk straight until depth says blocked, then turn; steer to a detected goal and stop."""

    def reset(self, episode: EpisodeStart) -> None:
        self.goal = episode.objectgoal
        self.rng = np.random.default_rng(episode.seed)
        self.detector = self.make_detector()
        self.turn = Action.TURN_LEFT
        self.last: tuple[Action, np.ndarray] | None = None  # previous action and GPS
        self.mode = "wander"

    def make_detector(self) -> Detector:
        """The semantic sensor through its noise model (it reads obs.semantic)."""
        return SemanticDetector(DetectorConfig(kind="gt_noisy"))

    def act(self, obs: Observation) -> Action:
        gps = np.asarray(obs.gps, dtype=float)
        blocked = (  # the last step forward did not get anywhere
            self.last is not None
            and self.last[0] == Action.MOVE_FORWARD
            and np.linalg.norm(gps - self.last[1]) < 0.05
        )
        action = self._decide(obs, blocked)
        self.last = (action, gps)
        return action

    def _decide(self, obs: Observation, blocked: bool) -> Action:
        goals = [d for d in self.detector.detect(obs, self.rng) if d.category == self.goal]
        if goals:
            self.mode = "goal"
            mask = max(goals, key=lambda d: d.mask.sum()).mask
            depth = obs.depth[mask & (obs.depth > 0)]
            if depth.size and float(np.median(depth)) < STOP_DISTANCE_M:
                return Action.STOP
            column = np.nonzero(mask)[1].mean() / mask.shape[1]
            if column < 0.35:
                return Action.TURN_LEFT
            if column > 0.65:
                return Action.TURN_RIGHT
            if not blocked:
                return Action.MOVE_FORWARD
        self.mode = "wander"
        h, w = obs.depth.shape
        ahead = obs.depth[h // 3 :, w // 3 : 2 * w // 3]
        near = ((ahead > 0) & (ahead < CLEAR_AHEAD_M)).mean()
        # the lowest rows see the floor within range: 0.0 there means nearer than min_depth
        too_close = (obs.depth[-h // 8 :, w // 3 : 2 * w // 3] == 0).mean()
        if near < 0.02 and too_close < 0.5 and not blocked:
            return Action.MOVE_FORWARD
        if self.rng.random() < 0.2:  # change the turning direction now and then
            self.turn = Action.TURN_RIGHT if self.turn == Action.TURN_LEFT else Action.TURN_LEFT
        return self.turn

    def step_info(self) -> dict:
        """Optional hook: stored in the step file; `mode` shows in pictures."""
        return {"mode": self.mode}


def make_agent() -> DepthWanderer:
    """The factory `objnav-bench run --agent examples.depth_wanderer:make_agent` calls."""
    return DepthWanderer()
