"""The frontier prior's training set: every frontier the agent weighed, and how far the goal
really was from it.

An agent without privileges (the nearest-frontier baseline by default, or the full agent with
its current prior) runs on `train` houses (never val or test); at every frontier selection the
strategy's `on_ranked` hook hands over the frontiers' features (`frontier_features`, the one
function the prior runs) and the bench adds, as the label, the true geodesic from each
frontier to the nearest goal view point (`EpisodeTruth.goal_cost`; the agent never sees it).
One .npz per episode (features, labels, selection index, path distance), written whole; an
episode whose file exists is skipped, so a killed build resumes.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from objnav_mj.bench.episode import EpisodeWorker
from objnav_mj.episodes.schema import Episode
from objnav_mj.errors import ObjnavError
from objnav_mj.perception.episode_recording import (
    HOUSES_DIR,
    freeze_houses,
    house_of,
    record_episodes,
)

LABEL_CAP_M = 40.0  # farther (or unreachable) goals all count as this far


class FrontierDataError(ObjnavError, ValueError):
    """Bad frontier-data request or file."""


def sighting_vocabulary() -> tuple[str, ...]:
    """The categories the default (learned) detector reports: what the prior can have seen."""
    from objnav_mj.agent.learned_detector import ModelCard, model_file
    from objnav_mj.onnx_session import card_path_for

    labels = ModelCard.load(card_path_for(model_file(None))).labels
    return tuple(c for c in labels if c != "background")


class FrontierRecorder:
    """Collects (features, true metres to go) at each selection of one episode."""

    def __init__(self, truth: Any) -> None:  # noqa: ANN401 - EpisodeTruth
        self.truth = truth
        self.features: list[np.ndarray] = []
        self.labels: list[np.ndarray] = []
        self.groups: list[np.ndarray] = []
        self.paths: list[np.ndarray] = []

    def __call__(self, frontiers: list, features: np.ndarray) -> None:
        xy = np.array([f.xy for f in frontiers], np.float64)
        cost = np.asarray(self.truth.goal_cost(xy), np.float64)
        cost = np.where(np.isfinite(cost), np.minimum(cost, LABEL_CAP_M), LABEL_CAP_M)
        self.features.append(np.asarray(features, np.float32))
        self.labels.append(cost.astype(np.float32))
        self.groups.append(np.full(len(frontiers), len(self.groups), np.int32))
        self.paths.append(np.array([f.distance for f in frontiers], np.float32))

    def arrays(self, width: int) -> dict[str, np.ndarray]:
        """The episode's samples as arrays (empty ones when it never selected)."""
        if not self.features:
            z = np.zeros(0, np.float32)
            return {
                "features": np.zeros((0, width), np.float32),
                "labels": z,
                "groups": z.astype(np.int32),
                "paths": z,
            }
        return {
            "features": np.concatenate(self.features),
            "labels": np.concatenate(self.labels),
            "groups": np.concatenate(self.groups),
            "paths": np.concatenate(self.paths),
        }


class FrontierDataWorker(EpisodeWorker):
    """An episode worker whose agent reports its frontier selections to a recorder."""

    def __init__(self, config: Any, run_dir: Path, vocabulary: tuple[str, ...]) -> None:  # noqa: ANN401
        super().__init__(config, run_dir)
        self.vocabulary = vocabulary
        self.recorder: FrontierRecorder | None = None

    def _make_agent(self, seed: int, episode_id: str) -> Any:  # noqa: ANN401 - Agent
        agent = super()._make_agent(seed, episode_id)
        self.recorder = FrontierRecorder(self._truth())
        if not agent.sighting_categories:
            agent.sighting_categories = self.vocabulary
        agent.frontier_log = self.recorder
        return agent


def build_frontier_data(
    out_dir: Path,
    seeds: str,
    episodes_per_house: int = 1,
    config_file: Path | None = None,
    overrides: tuple[str, ...] = (),
) -> list[Path]:
    """Run the agent on the houses' episodes and write one .npz per episode."""
    from objnav_mj.agent.frontier_features import FrontierFeatureSpec
    from objnav_mj.bench.api import data_flags
    from objnav_mj.bench.config import build_run_config

    if episodes_per_house < 1:
        raise FrontierDataError(f"need --episodes-per-house >= 1, got {episodes_per_house}")
    out_dir = Path(out_dir)
    root = out_dir / HOUSES_DIR
    ep_path = freeze_houses(root, seeds, episodes_per_house)
    cfg = build_run_config(config_file, data_flags(ep_path, root / "scenes"), overrides)
    if cfg.privileged or cfg.agent.variant not in ("frontier", "full"):
        raise FrontierDataError(
            "the frontier data needs a frontier agent without privileges, "
            f"got {cfg.agent.variant!r}"
        )
    vocabulary = sighting_vocabulary()
    width = FrontierFeatureSpec(vocabulary).size
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "config.json").write_text(
        json.dumps(
            {"seeds": seeds, "vocabulary": vocabulary, "config": cfg.model_dump(mode="json")}
        )
        + "\n"
    )
    worker = FrontierDataWorker(cfg, out_dir / "run", vocabulary)

    def save(episode: Episode, record: dict, path: Path) -> None:
        assert worker.recorder is not None
        tmp = path.with_name(path.name + ".part")  # not matched by *.npz
        with open(tmp, "wb") as fh:
            np.savez_compressed(
                fh,
                house=np.int32(house_of(episode.scene_id)),
                success=np.bool_(record["success"]),
                spl=np.float32(record["spl"]),
                **worker.recorder.arrays(width),
            )
        os.replace(tmp, path)

    return record_episodes(worker, ep_path, out_dir / "samples", ".npz", save)
