"""Which geoms can affect the target pixels of a frame: conservative, exact-by-construction culling.

The privileged semantic pass only has to count the goal category's pixels, and llvmpipe's cost
for a pass is per geom drawn, not per pixel. So that pass draws only the goal geoms that may be
in view and the geoms that may hide them; in frames where no goal geom can be in view it is
not drawn at all. Nothing that is dropped could have changed a goal pixel:

- every geom is bounded by the 8 world-frame corners of its local bounding box
  (`model.geom_aabb`: exact for boxes; the tessellated primitives and meshes MuJoCo draws lie
  inside it);
- a box wholly beyond one plane of the view volume (near, far, left, right, top, bottom)
  produces no fragment;
- a non-goal geom can only hide a goal fragment if its screen rectangle (the projection of its
  corners; the whole screen when a corner is behind the near plane) meets the goal geoms'
  rectangle and its nearest corner is nearer than the goal's farthest one.

The planes and rectangles are widened by a margin so that rounding never drops a geom that
touches them. Nothing is inferred about occlusion from the depth image: a wall hides a goal
only up to sub-pixel gaps, which the rasteriser would still let through.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from objnav_mj.mj import mujoco
from objnav_mj.sim.footprint import geom_world_corners

MARGIN = 1e-3
"""Relative widening of the view volume and screen rectangles (a fraction of a pixel)."""


@dataclass(frozen=True)
class Camera:
    """The perspective camera mjr_render draws with (unit, orthogonal axes; metres)."""

    position: np.ndarray
    forward: np.ndarray
    up: np.ndarray
    near: float
    far: float
    tan_x: float  # half-angle tangents of the view volume
    tan_y: float


def geom_boxes(model: mujoco.MjModel, data: mujoco.MjData, geoms: range | list[int]) -> np.ndarray:
    """(n, 8, 3) world corners of the geoms' bounding boxes (needs mj_kinematics)."""
    boxes = [geom_world_corners(model, data, int(g)) for g in geoms]
    return np.stack(boxes) if boxes else np.zeros((0, 8, 3))


def camera_coords(boxes: np.ndarray, cam: Camera) -> np.ndarray:
    """(n, 8, 3) corners in camera coordinates: x right, y up, z depth along `forward`."""
    (fx, fy, fz), (ux, uy, uz) = cam.forward, cam.up
    right = (fy * uz - fz * uy, fz * ux - fx * uz, fx * uy - fy * ux)  # forward x up
    axes = np.array([right, cam.up, cam.forward]).T
    out = boxes.reshape(-1, 3) @ axes
    out -= cam.position @ axes
    return out.reshape(boxes.shape)


def in_view(xyz: np.ndarray, cam: Camera) -> np.ndarray:
    """(n,) whether each box (camera coordinates) may reach the view volume."""
    x, y, z = np.moveaxis(xyz, -1, 0)
    tx, ty = cam.tan_x * (1.0 + MARGIN), cam.tan_y * (1.0 + MARGIN)
    slack = MARGIN * cam.near
    x_edge = tx * z + slack  # a corner is outside the left / right plane past +-x_edge
    y_edge = ty * z + slack
    outside = (
        (z < cam.near - slack).all(axis=1)
        | (z > cam.far * (1.0 + MARGIN)).all(axis=1)
        | (x > x_edge).all(axis=1)
        | (x < -x_edge).all(axis=1)  # -x > edge, exactly (negation rounds nothing)
        | (y > y_edge).all(axis=1)
        | (y < -y_edge).all(axis=1)
    )
    return ~outside


def screen_rects(xyz: np.ndarray, cam: Camera) -> np.ndarray:
    """(n, 4) x_min, x_max, y_min, y_max of each box's projection (tangent units), clipped to
    the view; the whole view where a corner is not in front of the near plane."""
    tx, ty = cam.tan_x * (1.0 + MARGIN), cam.tan_y * (1.0 + MARGIN)
    z = xyz[..., 2]
    whole = (z < cam.near).any(axis=1)
    zs = np.where(z > 0.0, z, 1.0)
    u, v = xyz[..., 0] / zs, xyz[..., 1] / zs
    rects = np.stack([u.min(axis=1), u.max(axis=1), v.min(axis=1), v.max(axis=1)], axis=1)
    pad = MARGIN * max(tx, ty)
    rects += np.array([-pad, pad, -pad, pad])
    rects[whole] = (-tx, tx, -ty, ty)
    return np.clip(rects, [-tx, -tx, -ty, -ty], [tx, tx, ty, ty])


def relevant_geoms(
    xyz: np.ndarray, targets: np.ndarray, always: np.ndarray, cam: Camera
) -> np.ndarray | None:
    """Geoms a pass must draw to count the targets' pixels exactly: the targets that may be in
    view and every geom that may hide one of them (plus `always`, geoms with no bound).
    `xyz`: every geom's box in camera coordinates; `targets`, `always`: boolean masks.
    None when no target can be in view (the pass would show none of them)."""
    visible = in_view(xyz, cam) | always
    goal = targets & visible
    if not goal.any():
        return None
    # only geoms that may be in view can be kept: rectangles and depths of those alone
    shown = np.flatnonzero(visible)
    boxes = xyz[shown]
    rects = screen_rects(boxes, cam)
    mine = goal[shown]
    g = rects[mine]
    gx0, gx1, gy0, gy1 = g[:, 0].min(), g[:, 1].max(), g[:, 2].min(), g[:, 3].max()
    depth = boxes[..., 2]
    far_goal = float(depth[mine].max()) * (1.0 + MARGIN) + MARGIN * cam.near
    overlaps = (rects[:, 0] <= gx1) & (rects[:, 1] >= gx0) & (rects[:, 2] <= gy1)
    overlaps &= rects[:, 3] >= gy0
    nearer = depth.min(axis=1) < far_goal
    keep = goal | always
    keep[shown[overlaps & nearer]] = True
    return keep
