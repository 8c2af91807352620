"""The top-down obstacle map as the VLM sees it (paper Section 3.3, Figure "dual visual inputs").

Obstacles grey, free space white, unknown near-black, frontiers (free cells touching unknown)
blue, stairs orange (they lead to another floor), the agent a red arrow for position and
heading; when the agent knows its storey, a label in the top-left corner names it. The map is
cropped to a square window centred on the agent, drawn with +y up, and resized to `size` x
`size` (336 is LLaVA-1.6's base tile).
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from objnav_mj.vlm.base import PerceptionContext

UNKNOWN = 0
FREE = 1
OBSTACLE = 2
STAIRS = 3

COLOURS: dict[str, tuple[int, int, int]] = {
    "unknown": (25, 25, 25),
    "free": (255, 255, 255),
    "obstacle": (128, 128, 128),
    "frontier": (30, 120, 255),
    "stairs": (255, 150, 20),
    "agent": (220, 30, 30),
}
DEFAULT_CROP_M = 10.0


def frontier_mask(obstacle_map: np.ndarray) -> np.ndarray:
    """Free cells with an unknown 4-neighbour (the map's own frontier, not the agent's)."""
    unknown = (obstacle_map == UNKNOWN).astype(np.uint8)
    near_unknown = cv2.dilate(unknown, np.array([[0, 1, 0], [1, 1, 1], [0, 1, 0]], np.uint8))
    return (obstacle_map == FREE) & (near_unknown > 0)


def _crop(grid: np.ndarray, centre: tuple[int, int], half: int, fill: int) -> np.ndarray:
    """Window [r-half, r+half) x [c-half, c+half) around centre, padded with `fill`."""
    r, c = centre
    out = np.full((2 * half, 2 * half), fill, dtype=grid.dtype)
    r0, c0 = r - half, c - half
    src_r0, src_c0 = max(r0, 0), max(c0, 0)
    src_r1, src_c1 = min(r + half, grid.shape[0]), min(c + half, grid.shape[1])
    if src_r1 > src_r0 and src_c1 > src_c0:
        out[src_r0 - r0 : src_r1 - r0, src_c0 - c0 : src_c1 - c0] = grid[
            src_r0:src_r1, src_c0:src_c1
        ]
    return out


def map_window(context: PerceptionContext, crop_m: float = DEFAULT_CROP_M) -> np.ndarray:
    """The square part of the obstacle map the image shows (row 0 = smallest y), centred on
    the agent and padded with unknown cells."""
    cpm = float(context.cells_per_metre)
    half = max(2, int(round(crop_m * cpm / 2.0)))
    grid = context.obstacle_map
    if grid is None or grid.size == 0:
        return np.full((2 * half, 2 * half), UNKNOWN, dtype=np.uint8)
    grid = np.asarray(grid)
    if grid.ndim != 2:
        raise ValueError(f"obstacle_map must be 2-D, got shape {grid.shape}")
    centre = context.agent_cell or (grid.shape[0] // 2, grid.shape[1] // 2)
    return _crop(grid.astype(np.uint8), (int(centre[0]), int(centre[1])), half, UNKNOWN)


def has_stairs(grid: np.ndarray) -> bool:
    """Whether any cell of an obstacle map is stairs."""
    return bool((grid == STAIRS).any())


def stairs_in_view(context: PerceptionContext, crop_m: float = DEFAULT_CROP_M) -> bool:
    """Whether the map image of this context shows stairs (orange cells): the prompt then
    says what they are (objnav_mj.vlm.prompts.stairs_sentence)."""
    grid = context.obstacle_map
    if isinstance(grid, np.ndarray) and grid.dtype == np.uint8 and not has_stairs(grid):
        return False  # no stairs anywhere on the map (most steps): no window to cut
    return has_stairs(map_window(context, crop_m))


def render_map_image(
    context: PerceptionContext,
    size: int = 336,
    crop_m: float = DEFAULT_CROP_M,
    show_frontiers: bool = True,
) -> np.ndarray:
    """uint8 size x size x 3 RGB image of the agent's obstacle map around the agent, y up."""
    if size < 16:
        raise ValueError(f"map image size {size} too small (need >= 16 pixels)")
    window = map_window(context, crop_m)
    rgb = np.empty((*window.shape, 3), dtype=np.uint8)
    rgb[:] = COLOURS["unknown"]
    rgb[window == FREE] = COLOURS["free"]
    rgb[window == OBSTACLE] = COLOURS["obstacle"]
    if show_frontiers:
        rgb[frontier_mask(window)] = COLOURS["frontier"]
    rgb[window == STAIRS] = COLOURS["stairs"]
    rgb = np.ascontiguousarray(rgb[::-1])  # row 0 (smallest y) at the bottom: y up
    img = cv2.resize(rgb, (size, size), interpolation=cv2.INTER_NEAREST)
    # Agent at the window centre; heading 0 = +x (right), CCW positive (up in the image).
    centre_px = np.array([size / 2.0, size / 2.0])
    length = size * 0.07
    tip = centre_px + length * np.array(
        [math.cos(context.agent_heading), -math.sin(context.agent_heading)]
    )
    tail = centre_px - 0.6 * length * np.array(
        [math.cos(context.agent_heading), -math.sin(context.agent_heading)]
    )
    thickness = max(2, size // 80)
    cv2.arrowedLine(
        img,
        tuple(int(round(v)) for v in tail),
        tuple(int(round(v)) for v in tip),
        COLOURS["agent"],
        thickness,
        line_type=cv2.LINE_AA,
        tipLength=0.5,
    )
    cv2.circle(img, tuple(int(round(v)) for v in centre_px), thickness + 1, COLOURS["agent"], -1)
    if context.storey is not None:
        _storey_label(img, context.storey)
    return img


def storey_name(storey: int) -> str:
    """'start floor' for the start storey, else 'floor +1' / 'floor -1' (relative)."""
    return "start floor" if storey == 0 else f"floor {storey:+d}"


def _storey_label(img: np.ndarray, storey: int) -> None:
    """The storey's name in the top-left corner, black on a white box."""
    text = storey_name(storey)
    scale = img.shape[0] / 500.0
    (w, h), base = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, scale, 1)
    pad = max(2, img.shape[0] // 100)
    cv2.rectangle(img, (0, 0), (w + 2 * pad, h + base + 2 * pad), COLOURS["free"], -1)
    cv2.putText(
        img, text, (pad, h + pad), cv2.FONT_HERSHEY_SIMPLEX, scale, (0, 0, 0), 1, cv2.LINE_AA
    )


def combine_side_by_side(images: list[np.ndarray], gap: int = 8) -> np.ndarray:
    """One image from several (for servers that take one image per message): left to right,
    all scaled to the first image's height, separated by a white gap."""
    if not images:
        raise ValueError("combine_side_by_side needs at least one image")
    height = images[0].shape[0]
    parts: list[np.ndarray] = []
    for i, im in enumerate(images):
        if im.shape[0] != height:
            width = max(1, int(round(im.shape[1] * height / im.shape[0])))
            im = cv2.resize(im, (width, height), interpolation=cv2.INTER_AREA)
        if i:
            parts.append(np.full((height, gap, 3), 255, dtype=np.uint8))
        parts.append(im[..., :3].astype(np.uint8))
    return np.concatenate(parts, axis=1)
