"""The paper's value map (Section 3.2, Eq. 1, Eq. 2, Algorithm 1).

`viewing_confidence` and `fuse` are the equations as pure elementwise functions; `ValueMap`
holds V and C over the agent's grid (V0 = 0.5, C0 = 0) and projects the VLM's four action
scores onto the cells of the current field of view (docs/agent.md, Value map).
"""

from __future__ import annotations

import math

import numpy as np

from objnav_mj.agent.config import ValueMapConfig
from objnav_mj.agent.geometry import GridFrame, cells_of
from objnav_mj.agent.mapping import FovPatch
from objnav_mj.constants import SCORE_KEYS, wrap_angle


def viewing_confidence(
    distance: np.ndarray | float, angle: np.ndarray | float, fov: float, decay: float
) -> np.ndarray:
    """Eq. 1: c(d, theta) = exp(-lambda d) cos^2(theta / (fov / 2) * pi / 2).

    `angle` is the bearing from the optical axis (radians), `fov` the horizontal field of view
    (radians). Cells outside the field of view (|theta| > fov / 2) get 0: the paper applies
    Eq. 1 to cells in the current FOV only, and cos^2 would rise again beyond its edge.
    """
    d = np.asarray(distance, dtype=np.float64)
    a = np.asarray(angle, dtype=np.float64)
    if fov <= 0:
        raise ValueError(f"fov must be positive, got {fov}")
    c = np.exp(-decay * d) * np.cos(a / (fov / 2.0) * (math.pi / 2.0)) ** 2
    return np.where(np.abs(a) <= fov / 2.0, c, 0.0)


def fuse(
    value_prev: np.ndarray | float,
    conf_prev: np.ndarray | float,
    value_new: np.ndarray | float,
    conf_new: np.ndarray | float,
    eps: float = 1e-6,
) -> tuple[np.ndarray, np.ndarray]:
    """Eq. 2 with Algorithm 1's epsilon: confidence-weighted value and confidence update.

    v = (c_new v_new + c_prev v_prev) / (c_new + c_prev + eps)
    c = (c_new^2 + c_prev^2) / (c_new + c_prev + eps)
    """
    vp = np.asarray(value_prev, dtype=np.float64)
    cp = np.asarray(conf_prev, dtype=np.float64)
    vn = np.asarray(value_new, dtype=np.float64)
    cn = np.asarray(conf_new, dtype=np.float64)
    den = cn + cp + eps
    return (cn * vn + cp * vp) / den, (cn * cn + cp * cp) / den


def unit_interval(score: float) -> float:
    """`float(np.clip(score, 0, 1))` (NaN stays NaN, -0.0 stays -0.0) without a numpy call
    per score."""
    v = float(score)
    return 0.0 if v < 0.0 else (1.0 if v > 1.0 else v)


def project_scores(
    scores: dict[str, float],
    rel_angle: np.ndarray,
    fov: float,
    mode: str,
) -> np.ndarray:
    """ProjectVLMScore: the score each cell gets from the four action scores.

    - fov_blend: inside the FOV, forward on the optical axis blending linearly into turn_left
      at the left edge and turn_right at the right edge (the image's thirds are what the
      VLM judges "left" / "ahead" / "right");
    - fov_forward: every FOV cell gets the forward score;
    - four_sectors: four 90 deg sectors around the robot (paper Fig. 2b): forward, turn_left
      (+90 deg), backward (180 deg), turn_right (-90 deg).
    """
    f, b = scores["forward"], scores["backward"]
    left, right = scores["turn_left"], scores["turn_right"]
    if mode == "fov_forward":
        return np.full(rel_angle.shape, f, dtype=np.float64)
    if mode == "fov_blend":
        a = np.clip(np.abs(rel_angle) / (fov / 2.0), 0.0, 1.0)
        side = np.where(rel_angle > 0, left, right)
        return (1.0 - a) * f + a * side
    if mode == "four_sectors":
        out = np.full(rel_angle.shape, b, dtype=np.float64)
        q = math.pi / 4.0
        out[np.abs(rel_angle) <= q] = f
        out[(rel_angle > q) & (rel_angle <= 3 * q)] = left
        out[(rel_angle < -q) & (rel_angle >= -3 * q)] = right
        return out
    raise ValueError(
        f"score_projection {mode!r} is not one of fov_blend, fov_forward, four_sectors"
    )


class ValueMap:
    """V and C over the agent's grid, fused per Algorithm 1."""

    def __init__(self, config: ValueMapConfig, frame: GridFrame) -> None:
        self.config = config
        self.frame = frame
        n = frame.size
        self.value = np.full((n, n), config.value_init, np.float32)
        self.conf = np.zeros((n, n), np.float32)

    def update(
        self,
        patch: FovPatch,
        scores: dict[str, float | None],
        fov: float,
        explored: np.ndarray | None = None,
    ) -> int:
        """Fuse one set of VLM scores into the cells this step saw; returns cells updated.

        Scores that are None (unparseable answer) leave the map unchanged. Cells whose new
        confidence is below 1e-4 are skipped, so FOV-edge cells (c = 0) keep their value
        instead of being pulled towards 0 by epsilon.
        """
        cfg = self.config
        if any(scores.get(k) is None for k in SCORE_KEYS):
            return 0
        clean = {k: unit_interval(scores[k]) for k in SCORE_KEYS}
        h, w = patch.mask.shape
        if cfg.score_projection == "four_sectors" and explored is not None:
            sel = patch.mask | (explored[patch.r0 : patch.r0 + h, patch.c0 : patch.c0 + w] > 0)
        else:
            sel = patch.mask
        rr, cc = cells_of(sel)
        if rr.size == 0:
            return 0
        rows = rr + patch.r0
        cols = cc + patch.c0
        x, y = self.frame.to_xy(rows, cols)
        dx = x - patch.agent_xy[0]
        dy = y - patch.agent_xy[1]
        dist = np.hypot(dx, dy)
        rel = wrap_angle(np.arctan2(dy, dx) - patch.heading)
        in_fov = patch.mask[rr, cc] & (np.abs(rel) <= fov / 2.0)
        conf = viewing_confidence(dist, rel, fov, cfg.value_decay)
        if cfg.score_projection == "four_sectors":
            out_conf = cfg.out_of_view_conf * np.exp(-cfg.value_decay * dist)
            conf = np.where(in_fov, conf, out_conf)
        conf = np.where(dist <= cfg.value_range_m, conf, 0.0)
        v_new = project_scores(clean, rel, fov, cfg.score_projection)
        keep = conf > 1e-4
        rows, cols, conf, v_new = rows[keep], cols[keep], conf[keep], v_new[keep]
        v, c = fuse(self.value[rows, cols], self.conf[rows, cols], v_new, conf, cfg.fuse_eps)
        self.value[rows, cols] = v
        self.conf[rows, cols] = c
        return int(rows.size)
