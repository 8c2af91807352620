"""Which storey the agent is on, from its elevation, and one set of maps per storey.

With `SimConfig.gps_dimensionality = 3` the observation's GPS has a z component (metres
above the start); the storey index (relative to the start storey: +1 above, -1 below) is
`round(z / storey_height_m)`, switched only once z is within `storey_snap_m` of that storey's
floor, so the half-way landing of a staircase does not flip maps back and forth. Without a z
component the agent cannot tell storeys apart from its sensors: it stays on storey 0 and maps
every floor into one grid (the "no storey awareness" ablation). See docs/storeys.md.
"""

from __future__ import annotations

import numpy as np

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.mapping import ObstacleMap
from objnav_mj.agent.value_map import ValueMap


def elevation(gps: np.ndarray, config: AgentConfig) -> float | None:
    """The z component of a 3-D GPS reading, or None (2-D GPS, or storeys switched off)."""
    g = np.asarray(gps).reshape(-1)
    if g.size < 3 or not config.storeys.storey_awareness:
        return None
    return float(g[2])


def storey_of(z: float, current: int, config: AgentConfig) -> int:
    """The storey for elevation z: the nearest one once z is within `storey_snap_m` of its
    floor, else the current one (on the stairs between two floors)."""
    k = int(round(z / config.storeys.storey_height_m))
    if k != current and abs(z - k * config.storeys.storey_height_m) <= config.storeys.storey_snap_m:
        return k
    return current


class StoreyMaps:
    """The obstacle and value maps of every storey visited so far (created on arrival)."""

    def __init__(self, config: AgentConfig) -> None:
        self.config = config
        self._maps: dict[int, tuple[ObstacleMap, ValueMap]] = {}

    def get(self, storey: int) -> tuple[ObstacleMap, ValueMap]:
        """The maps of a storey, new and empty on the first visit."""
        if storey not in self._maps:
            omap = ObstacleMap(self.config)
            self._maps[storey] = (omap, ValueMap(self.config.value_map, omap.frame))
        return self._maps[storey]

    @property
    def visited(self) -> set[int]:
        """Storeys the agent has stood on."""
        return set(self._maps)
