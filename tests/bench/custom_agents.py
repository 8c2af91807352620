"""Custom agents for the agent-API tests (importable by name, as workers need)."""

from __future__ import annotations

from objnav_mj.bench.agent_api import EpisodeStart
from objnav_mj.types import Action, Observation


class TurnThenStop:
    """Turns `turns` times, then stops; reports a made-up frontier count."""

    def __init__(self, turns: int = 3) -> None:
        self.turns = turns
        self.started: list[EpisodeStart] = []

    def reset(self, episode: EpisodeStart) -> None:
        self.started.append(episode)
        self.left = self.turns

    def act(self, obs: Observation) -> Action:
        self.left -= 1
        return Action.TURN_LEFT if self.left >= 0 else Action.STOP

    def step_info(self) -> dict:
        return {"mode": "turning", "num_frontiers": 2, "note": "hello"}


def make_turner() -> TurnThenStop:
    return TurnThenStop()


class SaysJump(TurnThenStop):
    def act(self, obs: Observation) -> str:
        return "JUMP"


def make_bad_agent() -> SaysJump:
    return SaysJump()


class SilentSpinner:
    """Turns in place for ever and reports nothing but its mode (no frontier count)."""

    def reset(self, episode: EpisodeStart) -> None:
        self.goal = episode.objectgoal

    def act(self, obs: Observation) -> Action:
        return Action.TURN_LEFT

    def step_info(self) -> dict:
        return {"mode": "spinning"}


def make_silent_spinner() -> SilentSpinner:
    return SilentSpinner()
