"""Replay a recorded episode frame by frame: what the agent saw and the map the VLM was shown.

The run directory keeps poses, not pixels. The egocentric RGB-D of step t is re-rendered with
the simulator's own renderer (`objnav_mj.sim.renderer.EgoRenderer`, the same scene compile and
camera) at the recorded pose `infos[t]`; nothing is stepped or re-decided. The agent's obstacle
map is rebuilt by feeding those depth frames to the agent's `ObstacleMap` with the same gps /
compass the simulator produced (recomputed from the recorded pose exactly as the env does, since
the step records round them), and the VLM's map image is re-drawn from it with
`objnav_mj.vlm.map_image.render_map_image`. Agents that record their storey (v2, 3-D GPS) keep
one map per storey; the replay does the same, following each step record's `storey`, with the
feet height above that storey's floor from the recorded z. Each exchange records the sha256 of
the images it sent, so `ReplayFrame.rgb_matches` / `map_matches` say whether the replay is
pixel-exact.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from objnav_mj.bench.viz.loading import EpisodeView
from objnav_mj.constants import wrap_angle

MAP_IMAGE_SIZE = 336
"""The VLM client's default map image size (VLMClient.map_size)."""


@dataclass
class ReplayFrame:
    """One agent step: the observation it acted on, its map image, record and VLM exchange."""

    step: int
    rgb: np.ndarray
    map_image: np.ndarray
    record: dict[str, Any]
    info: dict[str, Any]
    exchange: dict[str, Any] | None
    rgb_matches: bool | None  # None: no exchange hash to compare with
    map_matches: bool | None
    storey: int | None = None  # the scene storey of this pose; None in runs without storeys


def infer_action(before: dict[str, Any], after: dict[str, Any], last_stop: bool) -> str:
    """The discrete action between two recorded poses (for agents without step records)."""
    if last_stop:
        return "STOP"
    turn = wrap_angle(float(after["heading"]) - float(before["heading"]))
    if turn > 1e-6:
        return "TURN_LEFT"
    if turn < -1e-6:
        return "TURN_RIGHT"
    return "MOVE_FORWARD"  # moved, or a blocked forward step (collided)


class EpisodeReplay:
    """Re-renders one episode's observations and rebuilds the agent's obstacle map."""

    def __init__(self, view: EpisodeView, map_size: int = MAP_IMAGE_SIZE) -> None:
        from objnav_mj.gl import select_gl_backend

        select_gl_backend()
        from objnav_mj.sim.renderer import EgoRenderer
        from objnav_mj.sim.scene import load_scene

        self.view = view
        self.map_size = map_size
        c = view.config.sim
        self.scene = load_scene(view.scene_xml, c)
        self.renderer = EgoRenderer(c.width, c.height, c.min_depth, c.max_depth)
        self.renderer.set_scene(self.scene)
        self.intrinsics = c.intrinsics
        self.camera_height = float(c.camera_height)
        self.agent_config = view.config.agent
        self.maps: dict[int, Any] = {}  # per storey, as the agent keeps them
        self.storey = 0  # the agent's (relative) storey of the step being replayed
        self.map = self._map_of(0)
        ep = view.episode
        self.start = np.array(ep.start_position[:2], dtype=np.float64)
        self.start_heading = wrap_angle(ep.start_heading)

    def _map_of(self, storey: int) -> Any:  # noqa: ANN401 - ObstacleMap
        """The rebuilt map of one storey (relative to the start storey), new on first use."""
        from objnav_mj.agent.mapping import ObstacleMap

        if storey not in self.maps:
            self.maps[storey] = ObstacleMap(self.agent_config)
        return self.maps[storey]

    def _switch(self, record: dict[str, Any], info: dict[str, Any]) -> tuple[bool, float]:
        """Follow the storey the step record names (v2 agents with a 3-D GPS): its map becomes
        current. Returns (storey known, feet height above that storey's floor)."""
        rel = record.get("storey")
        if rel is None:
            return False, 0.0
        self.storey = int(rel)
        self.map = self._map_of(self.storey)
        pos = list(info["position"])
        if len(pos) < 3:
            return True, 0.0
        z = float(pos[2]) - float(self.view.episode.start_position[2])
        return True, z - self.storey * float(self.agent_config.storeys.storey_height_m)

    def observe(self, info: dict[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """(rgb, depth, gps, compass) at a recorded pose, as the simulator produced them."""
        x, y = (float(v) for v in info["position"][:2])
        heading = float(info["heading"])
        self.scene.set_agent_pose(x, y, heading)
        rgb, depth, _ = self.renderer.render(semantic=False)
        rel = np.array([x, y]) - self.start
        cs, sn = math.cos(self.start_heading), math.sin(self.start_heading)
        gps = np.array([cs * rel[0] + sn * rel[1], -sn * rel[0] + cs * rel[1]], np.float32)
        compass = float(np.float32(wrap_angle(heading - self.start_heading)))
        return rgb, depth, gps.astype(np.float64), compass

    def _context(
        self, gps: np.ndarray, compass: float, step: int, knows_storey: bool = False
    ) -> Any:  # noqa: ANN401 - PerceptionContext
        """The PerceptionContext map part, cropped as the agent's policy does."""
        from objnav_mj.agent.policy import CONTEXT_HALF_M
        from objnav_mj.vlm.base import PerceptionContext

        frame = self.map.frame
        half = int(CONTEXT_HALF_M * frame.cells_per_metre)
        ar, ac = frame.to_cell(gps[0], gps[1])
        grid = self.map.semantic_grid(
            int(ar) - half, int(ar) + half + 1, int(ac) - half, int(ac) + half + 1
        )
        return PerceptionContext(
            target=self.view.episode.object_category,
            obstacle_map=grid,
            agent_cell=(half, half),
            agent_heading=compass,
            cells_per_metre=frame.cells_per_metre,
            step=step,
            storey=self.storey if knows_storey else None,
        )

    def records(self) -> list[dict[str, Any]]:
        """The agent's step records, or (an agent that keeps none, e.g. the oracle) minimal
        ones with the action read off the pose change."""
        steps = self.view.agent_steps
        if steps:
            return steps
        infos = self.view.infos
        stop = bool(self.view.record.get("stop_called"))
        last = len(infos) - 2
        return [
            {"step": t, "mode": "unrecorded",
             "action": infer_action(infos[t], infos[t + 1], stop and t == last)}
            for t in range(len(infos) - 1)
        ]  # fmt: skip

    def frames(self) -> Iterator[ReplayFrame]:
        """One ReplayFrame per agent step, in order."""
        from objnav_mj.vlm.images import image_sha256
        from objnav_mj.vlm.map_image import render_map_image

        cfg = self.agent_config
        infos = self.view.infos
        prev: tuple[str, np.ndarray, float] | None = None
        for t, record in enumerate(self.records()):
            info = infos[min(t, len(infos) - 1)]
            rgb, depth, gps, compass = self.observe(info)
            knows_storey, standing = self._switch(record, info)
            if prev is not None and prev[0] == "MOVE_FORWARD":
                if float(np.hypot(*(gps - prev[1]))) < cfg.stuck.blocked_move_m:
                    self.map.mark_blocked(prev[1], prev[2], cfg.embodiment.forward_step)
            self.map.update(depth, self.intrinsics, self.camera_height, gps, compass, standing)
            context = self._context(gps, compass, t, knows_storey)
            map_image = render_map_image(context, size=self.map_size)
            exchange = self.view.exchange_for_step(record)
            hashes = list((exchange or {}).get("image_sha256") or [])
            rgb_ok = (image_sha256(rgb) == hashes[0]) if hashes else None
            map_ok = (image_sha256(map_image) == hashes[1]) if len(hashes) > 1 else None
            yield ReplayFrame(
                t, rgb, map_image, record, info, exchange, rgb_ok, map_ok,
                self.view.storey_of_step(t),
            )  # fmt: skip
            prev = (str(record.get("action")), gps, compass)

    def final_map(self) -> dict[str, np.ndarray]:
        """The rebuilt obstacle / explored layers, cropped like the run's map snapshot."""
        r0, r1, c0, c1 = self.map.explored_bounds()
        return {
            "obstacle": self.map.obstacle[r0:r1, c0:c1].copy(),
            "explored": self.map.explored[r0:r1, c0:c1].copy(),
        }

    def close(self) -> None:
        """Free the renderer's scene resources."""
        self.renderer.close()
