"""The policy's modes and its typed per-step decision.

One enum instead of mode strings compared across the code, and one `Decision` per step that
says what the agent does, in which mode and why (the reason ends up in the step record).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from objnav_mj.types import Action


class Mode(StrEnum):
    """init: the 360 deg start turn; explore: Algorithm 1 (or a random walk); goal: approach
    the confirmed candidate and STOP; backup: the stuck recovery of paper Section 4."""

    INIT = "init"
    EXPLORE = "explore"
    GOAL = "goal"
    BACKUP = "backup"


class Reason(StrEnum):
    """Why an action was chosen: short, stable names for step records and tests."""

    INIT_TURN = "init_turn"
    FRONTIER = "frontier"
    LEAD = "lead"
    LEAD_FACE = "lead_face"
    PATROL = "patrol"
    STAIRS = "stairs"  # on a flight towards a storey not visited yet: walking it to its end
    EXPLORED = "explored"  # nothing left to explore: STOP
    RANDOM_WALK = "random_walk"
    RANDOM_TURN = "random_turn"
    STUCK = "stuck"
    BACKUP = "backup"
    GOAL_APPROACH = "goal_approach"
    GOAL_FACE = "goal_face"
    GOAL_SEARCH = "goal_search"  # near the candidate, turning to see it again
    GOAL_IN_VIEW_STOP = "goal_in_view_stop"
    GOAL_TRUSTED_STOP = "goal_trusted_stop"  # near, not in view, but matched often


@dataclass(frozen=True)
class Decision:
    """One step's action with the mode that chose it and the reason; `stuck` names the stuck
    rule that started a backup this step (None otherwise)."""

    action: Action
    mode: Mode
    reason: Reason
    stuck: str | None = None
