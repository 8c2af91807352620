"""Per-step record of what the agent perceived and decided, handed to the runner."""

from __future__ import annotations

from dataclasses import dataclass, field

AGENT_TIMING_PARTS: tuple[str, ...] = (
    "detector_network",
    "detector_rest",
    "mapping",
    "scorer",
    "policy",
)
"""The parts `Agent.last_timing` splits one `act` into (wall clock, ms): the detector's network
(the learned detector's `session.run`; 0 for the others), the rest of the detector (resizing,
regions, masks, `describe`), mapping and the value map's update, the scorer exchange (the
context, the map crop and the VLM client's whole `ask`), and planner and policy (goal memory,
modes, frontiers, planning, the step record). They add up to the whole call."""


@dataclass
class StepRecord:
    """One step: pose, mode and reason, waypoint and its value, action, VLM exchange id,
    detections."""

    step: int
    gps: tuple[float, float]
    compass: float
    action: str
    mode: str  # init | explore | goal | backup (objnav_mj.agent.modes.Mode)
    reason: str = ""  # why this action (objnav_mj.agent.modes.Reason)
    waypoint: tuple[float, float] | None = None
    waypoint_value: float | None = None
    num_frontiers: int | None = 0  # None: the agent does not report frontiers (custom agents)
    vlm_exchange_id: int | str | None = None
    detections: list[dict] = field(default_factory=list)
    stuck: bool = False
    stuck_reason: str | None = None
    compute_ms: float = 0.0  # agent work this step (wall clock), VLM call excluded
    cpu_ms: float = 0.0  # the same in process CPU time (robust to a busy machine)
    storey: int | None = None  # the storey the agent maps on (relative); None without 3-D GPS

    def to_dict(self) -> dict:
        """JSON-able dict (plain floats, lists, strings)."""
        return {
            "step": int(self.step),
            "gps": [round(float(self.gps[0]), 4), round(float(self.gps[1]), 4)],
            "compass": round(float(self.compass), 5),
            "action": self.action,
            "mode": self.mode,
            "reason": self.reason,
            "waypoint": None
            if self.waypoint is None
            else [round(float(self.waypoint[0]), 4), round(float(self.waypoint[1]), 4)],
            "waypoint_value": None if self.waypoint_value is None else float(self.waypoint_value),
            "num_frontiers": None if self.num_frontiers is None else int(self.num_frontiers),
            "vlm_exchange_id": self.vlm_exchange_id,
            "detections": list(self.detections),
            "stuck": bool(self.stuck),
            "stuck_reason": self.stuck_reason,
            "compute_ms": round(float(self.compute_ms), 3),
            "cpu_ms": round(float(self.cpu_ms), 3),
            "storey": self.storey,
        }
