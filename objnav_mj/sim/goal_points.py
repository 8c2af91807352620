"""Goal view points by floor height, for distance-to-goal queries (the env's success test, the
oracle's and the episode sampler's goal test)."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from objnav_mj.constants import MAX_STEP_UP


class GoalPoints:
    """Goal view points grouped by floor height: the euclidean x, y distance from a position to
    the nearest view point on the agent's level (within a step of its feet; inf elsewhere)."""

    def __init__(self, view_points: np.ndarray) -> None:
        pts = np.asarray(view_points, dtype=np.float64).reshape(-1, 3)
        self.levels: dict[float, cKDTree] = {}
        for z in np.unique(np.round(pts[:, 2], 3)):
            self.levels[float(z)] = cKDTree(pts[np.abs(pts[:, 2] - z) < 1e-3][:, :2])

    def distance(self, xy: np.ndarray, z: float) -> float:
        """Distance in x, y to the nearest view point on the level of z."""
        best = float("inf")
        for level, tree in self.levels.items():
            if abs(level - z) <= MAX_STEP_UP:
                best = min(best, float(tree.query(np.asarray(xy, dtype=np.float64)[:2])[0]))
        return best
