"""Fast offscreen egocentric renderer: RGB + depth in one read, segmentation only on request.

One GL context per process (`objnav_mj.gl.acquire_gl_context`, shared by every renderer and
released when the last one closes); each scene gets its own `MjrContext` (textures, meshes) on
that context, freed when the scene changes or the renderer closes, and before a fork (both
processes then upload the scene again on next use: objnav_mj/gl.py). Shadows, reflections, skybox
and multisampling are off. Depth is linearised from the depth buffer to metres along the
optical axis (z-depth, like Habitat) and zeroed outside [min_depth, max_depth].

The segmentation pass (mjRND_IDCOLOR) costs as much as the colour pass, almost all of it in
`mjr_readPixels`, so it is rendered only when asked and at the resolution asked: `scale` s
renders it into a (W/s)x(H/s) viewport and reads only that. The passes go to disjoint areas of
the offscreen buffer (colour at the origin, segmentation beside and below) and are all drawn
before the first read, so the GPU (llvmpipe on a CPU) is waited for once per frame. Its
colours index the visual scene's geoms, which map to MuJoCo geom ids and from there to
instance ids (-1 for structure and background). The camera may be pitched (LOOK_UP /
LOOK_DOWN) about its right axis.

A pass may count only some target geoms (the privileged pass counts the goal category's
pixels): it then draws, from a second visual scene, only the targets that may be in view and
the geoms that may hide them, and is skipped when no target can be in view (culling.py); its
image holds the targets' instance ids and -1 elsewhere, exactly as a pass drawing everything
would give for those pixels.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

import numpy as np

from objnav_mj.gl import (
    abandon_gl_object,
    acquire_gl_context,
    current_gl_context,
    gl_generation,
    register_gl_user,
    release_gl_context,
    unregister_gl_user,
)
from objnav_mj.mj import mujoco
from objnav_mj.sim.culling import Camera, camera_coords, geom_boxes, in_view, relevant_geoms
from objnav_mj.sim.scene import AGENT_GEOM_GROUP, SimScene


def check_semantic_scale(width: int, height: int, scale: int) -> None:
    """A semantic scale must divide both image sides (the low-res view keeps the aspect)."""
    if scale < 1 or width % scale or height % scale:
        raise ValueError(
            f"semantic scale {scale} must be a positive divisor of both {width} and {height}"
        )


class EgoRenderer:
    """Renders the agent camera of the current scene into numpy arrays."""

    def __init__(self, width: int, height: int, min_depth: float, max_depth: float) -> None:
        self.width, self.height = width, height
        self.min_depth, self.max_depth = min_depth, max_depth
        self._gl = acquire_gl_context(width, height)
        self._generation = gl_generation()
        register_gl_user(self)
        self._scene: SimScene | None = None
        self._ctx: mujoco.MjrContext | None = None
        self._vscn: mujoco.MjvScene | None = None
        self._vscn_target: mujoco.MjvScene | None = None  # the culled scene of targeted passes
        self._boxes = np.zeros((0, 8, 3))  # every geom's bounding box (world corners)
        self._unbounded = np.zeros(0, dtype=bool)  # geoms with no fixed box: always drawn
        self._opt = mujoco.MjvOption()
        self._opt.geomgroup[AGENT_GEOM_GROUP] = 0
        self._pert = mujoco.MjvPerturb()
        self._cam = mujoco.MjvCamera()
        self._cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._rect = mujoco.MjrRect(0, 0, width, height)
        self._rgb = np.empty((height, width, 3), dtype=np.uint8)
        # scale -> (viewport, pixels, whether it overlaps another view: then read at once)
        self._segment_views: dict[int, tuple[mujoco.MjrRect, np.ndarray, bool]] = {}
        self._next_view_x = 0  # free x along the strip below the colour view
        self._depth = np.empty((height, width), dtype=np.float32)
        self._segid_to_instance = np.full(1, -1, dtype=np.int32)
        self._seg_ngeom = -1
        self._seg_channels = 1
        self._near = self._far = 0.0

    def drop_gl_resources(self) -> None:
        """Free the scene's GPU resources (objnav_mj.gl calls this before a fork, with the
        context current); the next use uploads the scene again."""
        if self._ctx is not None:
            self._ctx.free()
            self._ctx = None

    def _ensure_gl(self) -> None:
        """After a fork (objnav_mj.gl.gl_generation changed): take the process's new context
        and upload the current scene to it again."""
        if self._gl is None or self._generation == gl_generation():
            return
        if self._ctx is not None:  # the parent's, not dropped before the fork: never free it
            abandon_gl_object(self._ctx)
            self._ctx = None
        self._gl = current_gl_context(self.width, self.height)
        self._generation = gl_generation()
        scene, self._scene = self._scene, None
        if scene is not None:
            self.set_scene(scene)

    def set_scene(self, scene: SimScene) -> None:
        """Upload a new scene's assets (the GL context stays)."""
        if self._gl is None:
            raise RuntimeError("EgoRenderer.set_scene called after close")
        self._ensure_gl()
        if scene is self._scene:
            return
        self._gl.make_current()
        if self._ctx is not None:
            self._ctx.free()
        model = scene.model
        # room for segmentation views beside and below the colour view (module docstring)
        model.vis.global_.offwidth = max(int(model.vis.global_.offwidth), 2 * self.width)
        model.vis.global_.offheight = max(int(model.vis.global_.offheight), 2 * self.height)
        self._segment_views, self._next_view_x = {}, 0
        self._ctx = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._ctx)
        self._vscn = mujoco.MjvScene(model, maxgeom=max(1000, 2 * model.ngeom + 100))
        self._vscn_target = mujoco.MjvScene(model, maxgeom=max(1000, 2 * model.ngeom + 100))
        for vscn in (self._vscn, self._vscn_target):
            for flag in (
                mujoco.mjtRndFlag.mjRND_SHADOW,
                mujoco.mjtRndFlag.mjRND_REFLECTION,
                mujoco.mjtRndFlag.mjRND_SKYBOX,
                mujoco.mjtRndFlag.mjRND_FOG,
                mujoco.mjtRndFlag.mjRND_HAZE,
            ):
                vscn.flags[flag] = 0
        self._vscn_target.flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 1
        self._vscn_target.flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 1
        # geoms of bodies welded to the world never move (only the agent does): box them once
        self._boxes = geom_boxes(scene.model, scene.data, range(model.ngeom))
        static = model.body_weldid[model.geom_bodyid] == 0
        plane = model.geom_type == mujoco.mjtGeom.mjGEOM_PLANE
        self._unbounded = ~static | plane | ~np.isfinite(self._boxes).all(axis=(1, 2))
        self._cam.fixedcamid = scene.agent_camera
        extent = model.stat.extent
        self._near = float(model.vis.map.znear * extent)
        self._far = float(model.vis.map.zfar * extent)
        self._scene = scene
        self._seg_ngeom = -1

    def _segment_table(
        self, vscn: mujoco.MjvScene, only: np.ndarray | None = None
    ) -> tuple[np.ndarray, int]:
        """(table, channels): the IDCOLOR value (visual-scene geom index + 1) -> instance id
        (-1 for geoms outside the `only` mask), padded so that every value of the colour
        channels in use is a valid index (no clipping per frame)."""
        scene = self._scene
        n = vscn.ngeom
        channels = 1 if n + 1 <= 256 else 2 if n + 1 <= 65536 else 3
        table = np.full(256 ** min(channels, 2) if channels < 3 else n + 1, -1, dtype=np.int32)
        geom_type = int(mujoco.mjtObj.mjOBJ_GEOM)
        for i in range(n):
            vg = vscn.geoms[i]
            if vg.objtype == geom_type and 0 <= vg.objid < len(scene.geom_instance):
                if only is None or only[vg.objid]:
                    table[vg.segid + 1] = scene.geom_instance[vg.objid]
        return table, channels

    def _update_segment_table(self) -> None:
        """The main visual scene's table, rebuilt only when its geom count changes."""
        n = self._vscn.ngeom
        if self._seg_ngeom == n:
            return
        self._segid_to_instance, self._seg_channels = self._segment_table(self._vscn)
        self._seg_ngeom = n

    def _decode_segments(
        self, seg: np.ndarray, table: np.ndarray | None = None, channels: int = 0
    ) -> np.ndarray:
        """IDCOLOR pixels -> instance ids, reading only the colour channels the scene needs
        (the main scene's table unless another is given)."""
        if table is None:
            table, channels = self._segid_to_instance, self._seg_channels
        if channels == 1:
            return table[seg[..., 0]]
        if channels == 2:
            segid = seg[..., 1].astype(np.uint16)
            segid <<= 8
            segid |= seg[..., 0]
            return table[segid]
        s32 = seg.astype(np.int32)
        segid = s32[..., 0] | (s32[..., 1] << 8) | (s32[..., 2] << 16)
        np.clip(segid, 0, len(table) - 1, out=segid)
        return table[segid]

    def render(
        self, semantic: bool = True, pitch: float = 0.0
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """(rgb uint8 HxWx3, depth float32 HxW metres, semantic int32 HxW or None)."""
        rgb, depth, sems = self.render_views((1,) if semantic else (), pitch)
        return rgb, depth, sems.get(1)

    def render_views(
        self,
        semantic_scales: Iterable[int] = (),
        pitch: float = 0.0,
        targets: Mapping[int, np.ndarray] | None = None,
    ) -> tuple[np.ndarray, np.ndarray, dict[int, np.ndarray]]:
        """RGB, depth and one instance-id image per requested scale (H/s x W/s each).

        `pitch` (radians, positive looks up) tilts the camera about its right axis. `targets`
        maps a requested scale to a boolean mask over the model's geoms: that pass shows only
        those geoms' instance ids (-1 elsewhere), drawing only what can affect them, and is
        left out of the result when none of them can be in view.
        """
        self._ensure_gl()
        if self._scene is None:
            raise RuntimeError("EgoRenderer.render called before set_scene")
        scene, vscn, ctx = self._scene, self._vscn, self._ctx
        # another renderer in this process may have bound its own framebuffer meanwhile
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, ctx)
        mujoco.mjv_updateScene(
            scene.model,
            scene.data,
            self._opt,
            self._pert,
            self._cam,
            mujoco.mjtCatBit.mjCAT_ALL,
            vscn,
        )
        if pitch:
            self._pitch_camera(pitch)
        vscn.flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 0
        vscn.flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 0
        mujoco.mjr_render(self._rect, vscn, ctx)
        scales = sorted(set(semantic_scales))
        targets = targets or {}
        # scale -> (visual scene, segment table, channels) of the passes that are drawn
        passes: dict[int, tuple[mujoco.MjvScene, np.ndarray | None, int]] = {}
        for scale in scales:
            if scale not in targets:
                passes[scale] = (vscn, None, 0)
                continue
            culled = self._target_scene(targets[scale], pitch)
            if culled is not None:
                passes[scale] = culled
        if passes:
            self._update_segment_table()
            vscn.flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 1
            vscn.flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 1
            for scale, (view_scene, _, _) in passes.items():
                rect, buf, overlaps = self._segment_view(scale)
                if not overlaps:
                    mujoco.mjr_render(rect, view_scene, ctx)
        mujoco.mjr_readPixels(self._rgb, self._depth, self._rect, ctx)
        rgb = self._rgb[::-1].copy()
        near, far = self._near, self._far
        # z_lin = near / (1 - z_buf (1 - near / far)), in float32 and in place
        depth = np.multiply(self._depth[::-1], np.float32(near / far - 1.0))
        depth += np.float32(1.0)
        np.divide(np.float32(near), depth, out=depth)
        depth[(depth < self.min_depth) | (depth > self.max_depth)] = 0.0
        sems: dict[int, np.ndarray] = {}
        for scale, (view_scene, table, channels) in passes.items():
            rect, buf, overlaps = self._segment_view(scale)
            if overlaps:
                mujoco.mjr_render(rect, view_scene, ctx)
            mujoco.mjr_readPixels(buf, None, rect, ctx)
            sems[scale] = self._decode_segments(buf[::-1], table, channels)
        vscn.flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 0
        vscn.flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 0
        return rgb, depth, sems

    def camera(self) -> Camera | None:
        """The camera of the last `render_views` (pitch included) as mjr_render draws with it,
        or None when it is not a plain centred perspective camera (then nothing is culled)."""
        cams = self._vscn.camera
        c0, c1 = cams[0], cams[1]
        if any(c.orthographic or c.frustum_width or c.frustum_center for c in (c0, c1)) or (
            c0.frustum_bottom != -c0.frustum_top
        ):
            return None
        # mono rendering draws from the average of the two stereo cameras
        pos = (c0.pos.astype(np.float64) + c1.pos) / 2.0
        forward = c0.forward.astype(np.float64) + c1.forward
        forward /= math.sqrt(forward @ forward)
        up = c0.up.astype(np.float64) + c1.up
        up -= forward * float(up @ forward)
        up /= math.sqrt(up @ up)
        tan_y = float(c0.frustum_top) / float(c0.frustum_near)
        return Camera(
            pos,
            forward,
            up,
            float(c0.frustum_near),
            float(c0.frustum_far),
            tan_y * self.width / self.height,
            tan_y,
        )

    def _target_scene(
        self, targets: np.ndarray, pitch: float
    ) -> tuple[mujoco.MjvScene, np.ndarray, int] | None:
        """(visual scene, table, channels) of a pass counting only `targets` (a geom mask):
        the second visual scene holding only the geoms that can affect their pixels, or None
        when none of them can be in view (culling.py)."""
        scene = self._scene
        model = scene.model
        cam = self.camera()
        keep = np.ones(model.ngeom, dtype=bool)
        if cam is not None:
            # most frames show no target: test their few boxes before boxing every geom
            mine = np.flatnonzero(targets)
            if not (
                self._unbounded[mine].any()
                or in_view(camera_coords(self._boxes[mine], cam), cam).any()
            ):
                return None
            keep = relevant_geoms(camera_coords(self._boxes, cam), targets, self._unbounded, cam)
            if keep is None:
                return None
        groups = model.geom_group
        saved = groups.copy()
        groups[~keep] = AGENT_GEOM_GROUP  # hidden by this renderer's options
        try:
            mujoco.mjv_updateScene(
                model,
                scene.data,
                self._opt,
                self._pert,
                self._cam,
                mujoco.mjtCatBit.mjCAT_ALL,
                self._vscn_target,
            )
        finally:
            groups[:] = saved
        if pitch:
            self._pitch_camera(pitch, self._vscn_target)
        return (self._vscn_target, *self._segment_table(self._vscn_target, targets))

    def _segment_view(self, scale: int) -> tuple[mujoco.MjrRect, np.ndarray, bool]:
        """Viewport, pixel buffer and overlap flag of a 1/scale semantic pass: full resolution
        right of the colour view, lower ones side by side below it while they fit."""
        view = self._segment_views.get(scale)
        if view is None:
            check_semantic_scale(self.width, self.height, scale)
            w, h = self.width // scale, self.height // scale
            x, y, overlaps = self.width, 0, False
            if scale > 1:
                x, y = self._next_view_x, self.height
                overlaps = x + w > 2 * self.width
                if overlaps:
                    x, y = self.width, 0
                else:
                    self._next_view_x += w
            pixels = np.empty((h, w, 3), dtype=np.uint8)
            view = (mujoco.MjrRect(x, y, w, h), pixels, overlaps)
            self._segment_views[scale] = view
        return view

    def _pitch_camera(self, pitch: float, vscn: mujoco.MjvScene | None = None) -> None:
        """Rotate both GL cameras' forward/up vectors about their right axis by `pitch`."""
        c, s = math.cos(pitch), math.sin(pitch)
        for k in range(2):
            cam = (vscn or self._vscn).camera[k]
            fwd, up = np.array(cam.forward), np.array(cam.up)
            cam.forward[:] = c * fwd + s * up
            cam.up[:] = c * up - s * fwd

    def close(self) -> None:
        """Free the scene's GPU resources and this renderer's hold on the GL context."""
        if self._gl is None:
            return
        if self._ctx is not None:
            if self._generation == gl_generation():
                self._gl.make_current()
                self._ctx.free()
            else:  # inherited through a fork: the parent's to free
                abandon_gl_object(self._ctx)
            self._ctx = None
        self._scene = None
        self._vscn = self._vscn_target = None
        self._gl = None
        unregister_gl_user(self)
        release_gl_context()
