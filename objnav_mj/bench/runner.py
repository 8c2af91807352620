"""`objnav-bench run`: validate everything, then evaluate the pending episodes of a split.

Order matters for "writing nothing misleading": the configuration, the split, the episode
file and the VLM server are all checked before the output directory is created or touched.
Resume: records already in `episodes.jsonl` are skipped (a half-written last line is repaired
first), so rerunning a killed command finishes the split without losing or duplicating any.
"""

from __future__ import annotations

import logging
from contextlib import closing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from objnav_mj.bench.config import ConfigError, RunConfig
from objnav_mj.bench.episode import resolve_data_paths
from objnav_mj.bench.interrupt import stop_on_signals
from objnav_mj.bench.records import STEPS_DIR, RecordWriter, read_records, records_by_id
from objnav_mj.bench.rundir import (
    RunDirError,
    prepare_run_dir,
    release_run_dir,
    scene_generator_version,
    scenes_sha256,
    sha256_file,
)
from objnav_mj.bench.startpose import check_start_poses
from objnav_mj.episodes.splits import resolve_scene_path

log = logging.getLogger(__name__)

MAX_PARSE_FAILURE_RATE = 0.5
"""Above this fraction of unparsable VLM answers the summary warns: the agent ran on fallbacks."""


@dataclass
class RunSummary:
    """What a finished (or resumed) run did. `total`, `skipped` (resumed) and `ran` count
    episodes; `success_rate`, `spl` and `parse_failure_rate` are fractions in [0, 1] (the CLI
    and the reports print SR and SPL x 100, as percent)."""

    run_dir: Path
    total: int
    skipped: int
    ran: int
    records: list[dict[str, Any]] = field(default_factory=list)

    @property
    def success_rate(self) -> float:
        """Fraction (0-1, not percent) of the recorded episodes that succeeded."""
        return sum(r["success"] for r in self.records) / max(len(self.records), 1)

    @property
    def spl(self) -> float:
        """Mean SPL of the recorded episodes, a fraction in [0, 1] (not percent)."""
        return sum(r["spl"] for r in self.records) / max(len(self.records), 1)

    @property
    def vlm_answers(self) -> int:
        """VLM calls over the recorded episodes."""
        return sum(int(r.get("vlm_calls") or 0) for r in self.records)

    @property
    def parse_failure_rate(self) -> float:
        """Fraction of VLM answers the parser could not read (0 without VLM calls)."""
        failed = sum(int(r.get("parse_failures") or 0) for r in self.records)
        return failed / max(self.vlm_answers, 1)

    @property
    def all_unreachable(self) -> bool:
        """Every recorded start had no path to its goals: the run measured nothing."""
        return bool(self.records) and all(r.get("geodesic_distance") is None for r in self.records)

    def warnings(self) -> list[str]:
        """What makes the numbers meaningless or suspect, one line each (empty: none)."""
        out = []
        if self.all_unreachable:
            out.append("every episode's start was unreachable from its goals (no geodesic path)")
        if self.vlm_answers and self.parse_failure_rate > MAX_PARSE_FAILURE_RATE:
            out.append(
                f"{100 * self.parse_failure_rate:.0f}% of {self.vlm_answers} VLM answers failed "
                "to parse (check the model and vlm.* settings; see the step files' exchanges)"
            )
        return out


def default_out_dir(config: RunConfig) -> Path:
    """runs/<split>-<agent>[-<vlm>] (the VLM only matters for the full agent)."""
    parts = [config.split, config.agent_label]
    if config.uses_vlm:
        parts.append(config.vlm.backend)
    return Path("runs") / "-".join(parts)


def known_splits() -> list[str]:
    """Splits with a committed episode file."""
    from objnav_mj import paths

    root = paths.data_root() / "episodes"
    return sorted(p.name[: -len(".json.gz")] for p in root.glob("*.json.gz"))


def load_split_episodes(config: RunConfig) -> list[Any]:
    """The episodes this configuration evaluates (first max_episodes in file order)."""
    from objnav_mj.episodes.schema import load_episodes

    episodes_file, scenes_root = resolve_data_paths(config)
    if not episodes_file.exists():
        if config.episodes_path:
            raise ConfigError(f"episodes_path {str(episodes_file)!r} does not exist")
        known = ", ".join(known_splits()) or "none"
        raise ConfigError(
            f"unknown split {config.split!r}: no episode file {episodes_file} (known: {known})"
        )
    if not scenes_root.is_dir():
        raise ConfigError(f"scenes_root {str(scenes_root)!r} is not a directory")
    episodes = load_episodes(episodes_file, config.max_episodes)
    missing = sorted(
        {e.scene_id for e in episodes if not resolve_scene_path(scenes_root, e.scene_id).exists()}
    )
    if missing:
        raise ConfigError(
            f"scene {missing[0]!r} of {episodes_file} not found under {scenes_root} "
            "(--scenes DIR names the directory scene ids are relative to)"
        )
    return episodes


def preflight(config: RunConfig) -> list[Any]:
    """Every check that must pass before the output directory is touched."""
    episodes = load_split_episodes(config)
    check_start_poses(episodes, *resolve_data_paths(config), config.sim)
    if config.agent_factory:
        from objnav_mj.bench.agent_api import resolve_factory

        resolve_factory(config.agent_factory)  # importable here, so in the workers too
    if config.uses_vlm:
        from objnav_mj.bench.vlm_probe import probe_vlm

        probe_vlm(config.vlm)
    if config.executor == "ray":
        try:
            import ray  # noqa: F401
        except ImportError:
            raise ConfigError("executor 'ray' needs Ray: pip install 'objnav-mj[ray]'") from None
    return episodes


def worker_payloads(episodes: list[Any]) -> list[dict[str, Any]]:
    """The episodes as JSON-able dicts for the workers. A goal list shared by many episodes
    (`goals_by_category`) is dumped once and the same list object goes into every payload that
    uses it: a small file of many episodes sharing a large goal list is never multiplied."""
    dumped: dict[tuple[int, ...], list[dict[str, Any]]] = {}
    out = []
    for ep in episodes:
        key = tuple(id(g) for g in ep.goals)
        if key not in dumped:
            dumped[key] = [g.model_dump(mode="json") for g in ep.goals]
        row = ep.model_dump(mode="json", exclude={"goals"})
        row["goals"] = dumped[key]
        out.append(row)
    return out


def _progress_postfix(records: list[dict[str, Any]]) -> dict[str, str]:
    n = max(len(records), 1)
    return {
        "SR": f"{100.0 * sum(r['success'] for r in records) / n:.1f}%",
        "SPL": f"{100.0 * sum(r['spl'] for r in records) / n:.1f}%",
    }


def run_benchmark(
    config: RunConfig, out_dir: Path | None = None, progress: bool = True
) -> RunSummary:
    """Evaluate the split's pending episodes into out_dir and return what was recorded."""
    from tqdm import tqdm

    from objnav_mj.bench.executors import run_episodes

    episodes = preflight(config)
    run_dir = Path(out_dir) if out_dir is not None else default_out_dir(config)
    episodes_file, scenes_root = resolve_data_paths(config)
    scene_ids = [e.scene_id for e in episodes]
    digest = (sha256_file(episodes_file), scenes_sha256(scenes_root, scene_ids))
    generator = scene_generator_version(episodes_file, scenes_root, scene_ids)
    prepare_run_dir(run_dir, config, episodes_file, digest[1], generator)
    done = records_by_id(read_records(run_dir, repair=True))
    for stale in (run_dir / STEPS_DIR).glob(".*.tmp"):  # a killed worker's half-written file
        stale.unlink(missing_ok=True)
    wanted = {e.episode_id for e in episodes}
    records = [r for r in done.values() if r["episode_id"] in wanted]
    order = {e.episode_id: k for k, e in enumerate(episodes)}
    pending = sorted(
        (e for e in episodes if e.episode_id not in done),
        key=lambda e: (e.scene_id, order[e.episode_id]),
    )
    log.info("%s: %d episodes, %d done, %d to run", run_dir, len(episodes), len(done), len(pending))
    summary = RunSummary(run_dir, len(episodes), len(episodes) - len(pending), 0, records)
    if not pending:
        release_run_dir(run_dir)
        return summary
    bar = tqdm(
        total=len(episodes),
        initial=summary.skipped,
        desc=run_dir.name,
        unit="ep",
        disable=not progress,
        dynamic_ncols=True,
    )
    payloads = worker_payloads(pending)
    try:
        with (
            stop_on_signals(),
            RecordWriter(run_dir) as writer,
            closing(run_episodes(config, run_dir, payloads)) as results,
        ):
            for record in results:
                writer.append(record)
                records.append(record)
                summary.ran += 1
                bar.set_postfix(_progress_postfix(records), refresh=False)
                bar.update(1)
    finally:
        bar.close()
        release_run_dir(run_dir)
    if (sha256_file(episodes_file), scenes_sha256(scenes_root, scene_ids)) != digest:
        raise RunDirError(
            f"{episodes_file} or its scenes changed while {run_dir} was running: the directory "
            "mixes two versions of the split; delete it and run again"
        )
    return summary
