"""ObjectNav metrics (Habitat definitions): Success, SPL, SoftSPL, DistanceToGoal, path length.

- success: STOP was called within `success_distance` (euclidean) of a view point of any goal
  instance;
- SPL = S * d0 / max(d0, P), d0 the geodesic distance from the start to the nearest view
  point, P the sum of the agent's step displacements;
- SoftSPL = max(0, 1 - dT / d0) * d0 / max(d0, P), dT the geodesic distance to the nearest
  view point at the end;
- DistanceToGoal: geodesic distance from the current position to the nearest view point.
"""

from __future__ import annotations

import numpy as np


def path_length(positions: np.ndarray) -> float:
    """Sum of displacements between consecutive x, y(, z) positions."""
    pts = np.asarray(positions, dtype=np.float64)
    if len(pts) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum())


def min_distance_to_points(position: np.ndarray, points: np.ndarray) -> float:
    """Euclidean x, y distance from a position to the nearest of the points (inf if none)."""
    pts = np.asarray(points, dtype=np.float64)
    if pts.size == 0:
        return float("inf")
    delta = pts.reshape(-1, pts.shape[-1])[:, :2] - np.asarray(position, dtype=np.float64)[:2]
    return float(np.sqrt((delta**2).sum(axis=1)).min())


def is_success(stop_called: bool, distance_to_view_point: float, success_distance: float) -> bool:
    """Success needs STOP and the nearest goal view point within success_distance."""
    return bool(stop_called) and distance_to_view_point <= success_distance


def spl(success: bool, d0: float, path_len: float) -> float:
    """Success weighted by (normalised inverse) path length."""
    if not success:
        return 0.0
    if d0 <= 0.0:
        return 1.0
    return float(d0 / max(d0, path_len))


def soft_spl(d0: float, d_end: float, path_len: float) -> float:
    """SoftSPL: progress towards the goal instead of binary success, weighted like SPL."""
    if d0 <= 0.0:
        return 1.0
    progress = max(0.0, 1.0 - d_end / d0) if np.isfinite(d_end) else 0.0
    return float(progress * d0 / max(d0, path_len))
