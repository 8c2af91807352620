"""The learned scorer's training set: what the agent asked, and what a perfect scorer answered.

The full agent runs on `train` houses (never val or test) with its configured backend (the
`prior` scorer by default) and, at every `every`-th VLM query, the query's PerceptionContext is
written next to the privileged `oracle` backend's scores for the same moment
(`OracleBackend.true_scores`: the true geodesic progress per image region). The contexts are
stored whole (`context_to_dict`), so training computes its features with the same function
the backend runs (`objnav_mj.vlm.scorer_features`). One gzip'd JSON-lines file per episode;
an episode whose file exists is skipped, so a killed build resumes.
"""

from __future__ import annotations

import gzip
import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from objnav_mj.bench.episode import EpisodeWorker
from objnav_mj.bench.oracle_vlm import OracleBackend, build_oracle
from objnav_mj.episodes.schema import Episode
from objnav_mj.errors import ObjnavError
from objnav_mj.perception.episode_recording import (
    HOUSES_DIR,
    freeze_houses,
    house_of,
    record_episodes,
)
from objnav_mj.vlm.base import VLMBackend, VLMReply, VLMRequest
from objnav_mj.vlm.context_io import context_to_dict


class ScorerDataError(ObjnavError, ValueError):
    """Bad scorer-data request (a bad sampling rate, an agent that asks no VLM)."""


@dataclass
class Sample:
    """One recorded query: the context the agent sent and the oracle's four scores."""

    episode_id: str
    house: int
    context: dict[str, Any]
    scores: dict[str, float]


class RecordingBackend:
    """Answers with `inner` (the agent's own backend) and keeps every `every`-th query's
    context with the oracle's scores for it (the oracle's reply is never shown to the agent)."""

    def __init__(self, inner: VLMBackend, oracle: OracleBackend, every: int) -> None:
        self.inner = inner
        self.oracle = oracle
        self.every = int(every)
        self.name = inner.name
        self.calls = 0
        self.samples: list[tuple[dict[str, Any], dict[str, float]]] = []

    def complete(self, request: VLMRequest) -> VLMReply:
        """The inner backend's reply; records (context, true scores) on every `every`-th call."""
        if request.context is not None and self.calls % self.every == 0:
            self.samples.append((context_to_dict(request.context), self.oracle.true_scores()))
        self.calls += 1
        return self.inner.complete(request)


class RecordingWorker(EpisodeWorker):
    """An episode worker whose agent's backend is wrapped in a `RecordingBackend`."""

    def __init__(self, config: Any, run_dir: Path, every: int) -> None:  # noqa: ANN401
        super().__init__(config, run_dir)
        self.every = every
        self.recorder: RecordingBackend | None = None

    def _make_vlm(self, seed: int) -> Any:  # noqa: ANN401 - VLMBackend
        inner = super()._make_vlm(seed)
        oracle = build_oracle(
            self.config.vlm.model_copy(update={"backend": "oracle"}), self._truth()
        )
        self.recorder = RecordingBackend(inner, oracle, self.every)
        return self.recorder


def build_scorer_data(
    out_dir: Path,
    seeds: str,
    episodes_per_house: int = 1,
    every: int = 3,
    config_file: Path | None = None,
    overrides: tuple[str, ...] = (),
) -> list[Path]:
    """Run the agent on the houses' episodes and write one samples file per episode."""
    from objnav_mj.bench.api import data_flags
    from objnav_mj.bench.config import build_run_config

    if every < 1 or episodes_per_house < 1:
        raise ScorerDataError(f"need --every >= 1 and --episodes-per-house >= 1, got {every}")
    out_dir = Path(out_dir)
    root = out_dir / HOUSES_DIR
    ep_path = freeze_houses(root, seeds, episodes_per_house)
    flags = data_flags(ep_path, root / "scenes")
    cfg = build_run_config(config_file, flags, overrides)
    if not cfg.uses_vlm:
        raise ScorerDataError("the scorer data needs an agent that asks a VLM (agent.variant full)")
    if cfg.privileged:
        raise ScorerDataError("the agent that collects scorer data must not be privileged")
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "config.json").write_text(
        json.dumps({"seeds": seeds, "every": every, "config": cfg.model_dump(mode="json")}) + "\n"
    )
    worker = RecordingWorker(cfg, out_dir / "run", every)

    def save(episode: Episode, record: dict, path: Path) -> None:
        rows = [] if worker.recorder is None else worker.recorder.samples
        house = house_of(episode.scene_id)
        write_samples(path, [Sample(episode.episode_id, house, c, s) for c, s in rows])

    return record_episodes(worker, ep_path, out_dir / "samples", ".jsonl.gz", save)


def write_samples(path: Path, samples: list[Sample]) -> None:
    """One episode's samples as gzip'd JSON lines, written whole or not at all."""
    tmp = Path(path).with_suffix(".tmp")
    with gzip.open(tmp, "wt") as f:
        for s in samples:
            row = {"episode_id": s.episode_id, "house": s.house}
            f.write(json.dumps({**row, "context": s.context, "scores": s.scores}) + "\n")
    os.replace(tmp, path)


def load_samples(data_dir: Path) -> list[Sample]:
    """Every recorded sample under data_dir/samples, in file-name order."""
    files = sorted((Path(data_dir) / "samples").glob("*.jsonl.gz"))
    if not files:
        raise ScorerDataError(f"{data_dir}: no samples/*.jsonl.gz (run build-scorer-data)")
    out = []
    for path in files:
        with gzip.open(path, "rt") as f:
            for line in f:
                row = json.loads(line)
                out.append(
                    Sample(row["episode_id"], int(row["house"]), row["context"], row["scores"])
                )
    return out
