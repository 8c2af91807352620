"""Features of a PerceptionContext for the learned scorer: one function for training and use.

Everything is egocentric (bearings from the agent's heading, left positive), so a model
trained on one house's frame applies to any other:

- rays over the agent's own obstacle map, `RAY_COUNT` bearings all round out to `RAY_M`:
  free distance until an obstacle, known distance until the first unknown cell, whether the ray
  ends in unknown space rather than a wall (it leads somewhere unexplored), the share of unknown
  cells before the wall, stairs before the wall;
- a coarse egocentric grid, `GRID` x `GRID` cells of `GRID_CELL_M` around the agent (forward
  up), each the share of free, obstacle and stair samples in it;
- per image third, each vocabulary category's strongest detection (confidence x a size factor)
  and whether the target itself is there, and its nearness;
- the target one-hot, whether the storey is known and which it is, and the episode's step.

`mirror` reflects a feature vector left to right (rays, grid columns, thirds), which doubles
the training data: the labels' turn_left and turn_right swap with it. Nothing here reads
anything but the context.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from objnav_mj.constants import SCORE_KEYS, TARGET_CATEGORIES
from objnav_mj.vlm.base import PerceptionContext
from objnav_mj.vlm.map_image import OBSTACLE, STAIRS, UNKNOWN

RAY_COUNT = 24  # bearings every 15 degrees, the first straight ahead
RAY_M = 8.0  # the agent's context crop reaches 8 m each way (agent.context_half_m)
RAY_STEP_M = 0.1
RAY_FEATURES = ("free", "known", "open", "unknown_share", "stairs")
GRID = 8
GRID_CELL_M = 2.0
GRID_SAMPLES = 4  # per cell and axis
GRID_CHANNELS = ("free", "obstacle", "stairs")
REGIONS = ("left", "center", "right")
SIZE_SATURATION_PX = 200.0  # sqrt(pixel area) at which a mask counts fully
STEP_NORM = 500.0
MIRRORED_SCORES = {"turn_left": "turn_right", "turn_right": "turn_left"}


@dataclass(frozen=True)
class FeatureSpec:
    """The detection vocabulary a model was trained with (its card lists it)."""

    categories: tuple[str, ...]

    @cached_property
    def names(self) -> tuple[str, ...]:
        """One name per feature, in vector order (the card and the tests read them)."""
        out = [f"ray{i}_{f}" for i in range(RAY_COUNT) for f in RAY_FEATURES]
        out += [
            f"grid_{c}_{r}_{k}" for c in GRID_CHANNELS for r in range(GRID) for k in range(GRID)
        ]
        out += [f"det_{g}_{c}" for g in REGIONS for c in self.categories]
        out += [f"target_in_{g}" for g in REGIONS] + [f"target_near_{g}" for g in REGIONS]
        out += [f"goal_{t}" for t in TARGET_CATEGORIES]
        out += ["storey_known", "storey", "step"]
        return tuple(out)

    @property
    def size(self) -> int:
        """Length of a feature vector."""
        return len(self.names)

    @cached_property
    def mirror_index(self) -> np.ndarray:
        """index such that mirrored = features[index]: left and right swapped."""
        pos = {n: i for i, n in enumerate(self.names)}
        idx = np.arange(self.size)
        swap = {"left": "right", "right": "left"}
        for i, name in enumerate(self.names):
            if name.startswith("ray"):
                k, rest = name[3:].split("_", 1)
                idx[i] = pos[f"ray{(-int(k)) % RAY_COUNT}_{rest}"]
            elif name.startswith("grid_"):
                c, r, k = name[5:].rsplit("_", 2)
                idx[i] = pos[f"grid_{c}_{r}_{GRID - 1 - int(k)}"]
            else:
                for a, b in swap.items():
                    for head in ("det_", "target_in_", "target_near_"):
                        if name.startswith(head + a):
                            idx[i] = pos[head + b + name[len(head + a) :]]
        return idx


def _ray_table() -> tuple[np.ndarray, np.ndarray]:
    bearings = np.arange(RAY_COUNT) * (2.0 * math.pi / RAY_COUNT)
    ts = np.arange(1, int(round(RAY_M / RAY_STEP_M)) + 1) * RAY_STEP_M
    return bearings, ts


_BEARINGS, _TS = _ray_table()
_half = GRID * GRID_CELL_M / 2.0
_sub = (np.arange(GRID * GRID_SAMPLES) + 0.5) * (GRID_CELL_M / GRID_SAMPLES) - _half
# grid rows run from far ahead (row 0) to behind; columns from left (col 0) to right
_GRID_FWD = -_sub[:, None] * np.ones((1, _sub.size))
_GRID_LEFT = -np.ones((_sub.size, 1)) * _sub[None, :]


def _lookup(ctx: PerceptionContext, fwd: np.ndarray, left: np.ndarray) -> np.ndarray:
    """Map values at egocentric points (metres forward, metres left); unknown off the map."""
    grid, (r0, c0) = ctx.obstacle_map, ctx.agent_cell
    h = ctx.agent_heading
    cpm = float(ctx.cells_per_metre)
    x = fwd * math.cos(h) - left * math.sin(h)
    y = fwd * math.sin(h) + left * math.cos(h)
    rows = np.rint(r0 + y * cpm).astype(np.int64)
    cols = np.rint(c0 + x * cpm).astype(np.int64)
    inside = (rows >= 0) & (rows < grid.shape[0]) & (cols >= 0) & (cols < grid.shape[1])
    out = np.full(rows.shape, UNKNOWN, np.uint8)
    out[inside] = grid[rows[inside], cols[inside]]
    return out


def _map_features(ctx: PerceptionContext) -> np.ndarray:
    n_ray = RAY_COUNT * len(RAY_FEATURES)
    n_grid = len(GRID_CHANNELS) * GRID * GRID
    if ctx.obstacle_map is None or ctx.agent_cell is None:
        return np.zeros(n_ray + n_grid, np.float32)
    vals = _lookup(
        ctx, np.cos(_BEARINGS)[:, None] * _TS[None, :], np.sin(_BEARINGS)[:, None] * _TS[None, :]
    )
    n = _TS.size
    wall = vals == OBSTACLE
    unknown = vals == UNKNOWN
    first_wall = np.where(wall.any(1), wall.argmax(1), n)
    first_unknown = np.where(unknown.any(1), unknown.argmax(1), n)
    before = np.arange(n)[None, :] < first_wall[:, None]
    rays = np.stack(
        [
            first_wall / n,
            np.minimum(first_wall, first_unknown) / n,
            (first_unknown < first_wall).astype(np.float64),
            (unknown & before).sum(1) / np.maximum(first_wall, 1),
            ((vals == STAIRS) & before).any(1).astype(np.float64),
        ],
        axis=1,
    )
    g = _lookup(ctx, _GRID_FWD, _GRID_LEFT).reshape(GRID, GRID_SAMPLES, GRID, GRID_SAMPLES)
    chans = [(g == v).mean(axis=(1, 3)) for v in (1, OBSTACLE, STAIRS)]
    return np.concatenate([rays.ravel(), np.stack(chans).ravel()]).astype(np.float32)


def context_features(ctx: PerceptionContext, spec: FeatureSpec) -> np.ndarray:
    """The float32 feature vector of one context (length `spec.size`)."""
    cats = {c: i for i, c in enumerate(spec.categories)}
    det = np.zeros((len(REGIONS), len(spec.categories)), np.float32)
    target_in = np.zeros(len(REGIONS), np.float32)
    target_near = np.zeros(len(REGIONS), np.float32)
    for d in ctx.detections:
        if d.region not in REGIONS:
            continue
        g = REGIONS.index(d.region)
        strength = float(d.confidence) * min(
            1.0, math.sqrt(max(d.pixel_area, 0)) / SIZE_SATURATION_PX
        )
        if d.category in cats:
            det[g, cats[d.category]] = max(det[g, cats[d.category]], strength)
        if d.category == ctx.target:
            target_in[g] = 1.0
            near = 1.0 / (1.0 + d.distance) if math.isfinite(d.distance) else 0.0
            target_near[g] = max(target_near[g], near)
    goal = np.array([t == ctx.target for t in TARGET_CATEGORIES], np.float32)
    tail = np.array(
        [
            ctx.storey is not None,
            0.0 if ctx.storey is None else float(ctx.storey),
            min(1.0, ctx.step / STEP_NORM),
        ],
        np.float32,
    )
    parts = [_map_features(ctx), det.ravel(), target_in, target_near, goal, tail]
    return np.concatenate(parts).astype(np.float32)


def label_vector(scores: dict[str, float]) -> np.ndarray:
    """The four scores in SCORE_KEYS order (the model's output order)."""
    return np.array([scores[k] for k in SCORE_KEYS], np.float32)


def mirror_labels(labels: np.ndarray) -> np.ndarray:
    """Labels (N, 4) of the mirrored contexts: turn_left and turn_right swapped."""
    idx = [SCORE_KEYS.index(MIRRORED_SCORES.get(k, k)) for k in SCORE_KEYS]
    return labels[..., idx]
