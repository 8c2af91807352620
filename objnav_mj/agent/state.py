"""What the policy's parts share during one episode: config, maps, navigator, memory, rng.

The parts (mode machine, goal approach, exploration strategies) read the maps through this
object rather than holding their own references, so the maps can be swapped (one set per
storey) without the parts noticing.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.goal_memory import GoalMemory
from objnav_mj.agent.mapping import ObstacleMap
from objnav_mj.agent.navigation import Navigator
from objnav_mj.agent.sightings import Sightings
from objnav_mj.agent.stuck import StuckDetector
from objnav_mj.agent.value_map import ValueMap
from objnav_mj.types import Action


@dataclass
class EpisodeState:
    """The shared state of one episode; `step` is the index of the step being decided."""

    config: AgentConfig
    rng: np.random.Generator
    map: ObstacleMap
    values: ValueMap
    navigator: Navigator
    memory: GoalMemory
    stuck: StuckDetector
    step: int = 0
    turn_dir: Action = Action.TURN_LEFT  # direction of the current random / backup turn
    storey: int = 0  # relative to the start storey (objnav_mj.agent.storeys)
    visited_storeys: set[int] = field(default_factory=lambda: {0})
    standing: float = 0.0  # feet above the current storey's floor (a tread's height on stairs)
    sightings: Sightings = field(default_factory=lambda: Sightings(()))

    @property
    def on_flight(self) -> bool:
        """Whether the feet are off the storey's floor by more than `stair_commit_m` (on a
        flight of stairs; never without a 3-D GPS, where `standing` stays 0)."""
        return abs(self.standing) > self.config.storeys.stair_commit_m
