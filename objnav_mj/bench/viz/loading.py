"""One recorded episode of a run directory, read back for drawing (nothing is re-simulated).

An `EpisodeView` gathers what the pictures need: the record line, the step file (env infos,
agent step records, VLM exchanges, the episode itself), the final map snapshot, the scene
metadata and the run configuration. Agent-frame quantities (gps, waypoints, the map snapshot)
are turned into world coordinates with the episode's start pose, in `agent_to_world` only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from objnav_mj.errors import ObjnavError


class VizError(ObjnavError, ValueError):
    """A run directory lacks what a picture needs; the message names the file or episode."""


def agent_to_world(
    xy: np.ndarray, start_xy: tuple[float, float], start_heading: float
) -> np.ndarray:
    """Agent (start) frame points (N, 2) -> world x/y: rotate by the start heading, shift.

    The simulator's gps is R(-heading0) (p - p0), so the inverse is p0 + R(heading0) gps.
    """
    pts = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    c, s = math.cos(start_heading), math.sin(start_heading)
    rot = np.array([[c, -s], [s, c]])
    return pts @ rot.T + np.asarray(start_xy, dtype=np.float64)


def scenes_root_of(config: Any) -> Path:  # noqa: ANN401 - RunConfig
    """The scenes root a run used (its config's scenes_root, else the repository's scenes/)."""
    from objnav_mj.bench.episode import resolve_data_paths

    return Path(resolve_data_paths(config)[1])


@dataclass
class EpisodeView:
    """Everything recorded about one episode of a run, plus derived world-frame arrays."""

    run_dir: Path
    episode_id: str
    record: dict[str, Any]
    steps: dict[str, Any]
    snapshot: dict[str, np.ndarray] | None
    config: Any  # RunConfig
    scenes_root: Path
    extra: dict[str, Any] = field(default_factory=dict)

    # ---- the episode ------------------------------------------------------------------------
    @cached_property
    def episode(self) -> Any:  # noqa: ANN401 - objnav_mj.episodes.schema.Episode
        """The Episode as stored in the step file (the runner saves a full copy)."""
        from objnav_mj.episodes.schema import Episode

        raw = self.steps.get("episode")
        if raw is None:
            raise VizError(
                f"{self.step_path}: no 'episode' entry (step files of this runner version "
                "carry the episode; rerun the episode with save_steps=true)"
            )
        return Episode.model_validate(raw)

    @property
    def step_path(self) -> Path:
        """steps/<episode_id>.json.gz."""
        from objnav_mj.bench.records import step_file_path

        return step_file_path(self.run_dir, self.episode_id)

    @property
    def start_xy(self) -> tuple[float, float]:
        """World x, y of the start."""
        p = self.episode.start_position
        return float(p[0]), float(p[1])

    @property
    def start_heading(self) -> float:
        """World yaw of the start (radians)."""
        return float(self.episode.start_heading)

    @property
    def scene_xml(self) -> Path:
        """The scene's MJCF file."""
        from objnav_mj.episodes.splits import resolve_scene_path

        return resolve_scene_path(self.scenes_root, self.episode.scene_id)

    @cached_property
    def metadata(self) -> Any:  # noqa: ANN401 - SceneMetadata
        """The scene's metadata JSON (rooms, objects), or metadata derived from its MJCF."""
        from objnav_mj.scenes.derive import scene_metadata

        return scene_metadata(self.scene_xml)

    # ---- per-step arrays --------------------------------------------------------------------
    @property
    def infos(self) -> list[dict[str, Any]]:
        """Env info after reset (index 0) and after every step."""
        return list(self.steps.get("infos", []))

    @property
    def agent_steps(self) -> list[dict[str, Any]]:
        """Agent step records (index t: the decision taken on observation t)."""
        return list(self.steps.get("agent_steps", []))

    @property
    def exchanges(self) -> list[dict[str, Any]]:
        """The VLM exchange log of the episode."""
        return list(self.steps.get("exchanges", []))

    def exchange_for_step(self, step: dict[str, Any]) -> dict[str, Any] | None:
        """The VLM exchange an agent step refers to (by exchange_id), or None."""
        ex_id = step.get("vlm_exchange_id")
        if ex_id is None:
            return None
        by_id = self.extra.setdefault(
            "_exchanges_by_id", {e.get("exchange_id", k): e for k, e in enumerate(self.exchanges)}
        )
        return by_id.get(ex_id)

    @cached_property
    def positions(self) -> np.ndarray:
        """World x, y per info (T+1, 2), the ground-truth trajectory."""
        pts = [i["position"][:2] for i in self.infos if "position" in i]
        if not pts:
            raise VizError(f"{self.step_path}: the env infos hold no 'position'")
        return np.asarray(pts, dtype=np.float64)

    @cached_property
    def start_storey(self) -> int:
        """The scene storey whose floor is nearest the start's z (0 in a v1 scene)."""
        floors = self.metadata.storey_floors()
        z = float(self.episode.start_position[2])
        return min(floors, key=lambda k: abs(floors[k] - z))

    @cached_property
    def storeys(self) -> np.ndarray | None:
        """The scene storey per info (T+1,), or None when the run recorded none (v1 runs: a
        one-storey scene whose infos all say storey 0 and whose step records name none).

        From the env infos' `storey` (ground truth) where recorded; else from the agent's
        step records (relative to its start storey, so shifted by `start_storey`; the last
        pose takes the last decision's storey)."""
        infos = self.infos
        if (
            len(self.metadata.storey_floors()) <= 1
            and all(i.get("storey") in (None, 0) for i in infos)
            and all(s.get("storey") is None for s in self.agent_steps)
        ):
            return None
        if infos and all(i.get("storey") is not None for i in infos):
            return np.array([int(i["storey"]) for i in infos], dtype=np.int64)
        relative = [s.get("storey") for s in self.agent_steps]
        if not infos or not relative or any(k is None for k in relative):
            return None
        per_info = [relative[min(t, len(relative) - 1)] for t in range(len(infos))]
        return np.array(per_info, dtype=np.int64) + self.start_storey

    def storey_of_step(self, t: int) -> int | None:
        """The storey of pose / step t, or None without storey records."""
        storeys = self.storeys
        return None if storeys is None else int(storeys[min(t, len(storeys) - 1)])

    def waypoints_world(self) -> list[tuple[str, np.ndarray]]:
        """(mode, world xy) of every distinct waypoint the agent chose, in order."""
        return [(mode, xy) for mode, xy, _ in self.waypoints_with_steps()]

    def waypoints_with_steps(self) -> list[tuple[str, np.ndarray, int]]:
        """(mode, world xy, step it was chosen) of every distinct waypoint, in order."""
        out: list[tuple[str, np.ndarray, int]] = []
        last: tuple[float, float] | None = None
        for t, s in enumerate(self.agent_steps):
            wp = s.get("waypoint")
            if wp is None:
                continue
            key = (round(float(wp[0]), 3), round(float(wp[1]), 3))
            if key == last:
                continue
            last = key
            world = agent_to_world(np.array([key]), self.start_xy, self.start_heading)[0]
            out.append((str(s.get("mode", "explore")), world, t))
        return out


def load_episode_view(run_dir: Path, episode_id: str) -> EpisodeView:
    """Read one episode of a run directory; VizError names what is missing."""
    from objnav_mj.bench.records import (
        read_map_snapshot,
        read_records,
        read_step_file,
        step_file_path,
    )
    from objnav_mj.bench.rundir import load_run_config

    run_dir = Path(run_dir)
    config = load_run_config(run_dir)
    records = {r["episode_id"]: r for r in read_records(run_dir)}
    if episode_id not in records:
        known = ", ".join(sorted(records)[:8]) + (" ..." if len(records) > 8 else "")
        raise VizError(
            f"{run_dir}: no finished episode {episode_id!r} in episodes.jsonl "
            f"(known: {known or 'none'})"
        )
    path = step_file_path(run_dir, episode_id)
    if not path.exists():
        raise VizError(f"{path}: step file missing (was the run made with save_steps=false?)")
    steps = read_step_file(run_dir, episode_id)
    snapshot = read_map_snapshot(run_dir, episode_id)
    return EpisodeView(
        run_dir=run_dir,
        episode_id=episode_id,
        record=records[episode_id],
        steps=steps,
        snapshot=snapshot,
        config=config,
        scenes_root=scenes_root_of(config),
    )


def viz_dir(run_dir: Path) -> Path:
    """DIR/viz: where per-episode pictures and videos go by default (the HTML links them)."""
    return Path(run_dir) / "viz"
