"""`objnav_mj.bench.evaluate`: the `objnav-bench run` command as a Python call.

It builds the same `RunConfig` as the command line and calls the same runner, so a run made
here has the same run directory (config.yaml, episodes.jsonl, step files), records, failure
tags and resume behaviour; `objnav-bench report DIR` and `compare` read it as any other.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any


def evaluate(
    agent_factory: Callable[[], Any] | str,
    split: str | None = None,
    episodes: str | Path | None = None,
    scenes: str | Path | None = None,
    max_episodes: int | None = None,
    workers: int | None = None,
    out: str | Path | None = None,
    seed: int | None = None,
    config: str | Path | None = None,
    overrides: Sequence[str] = (),
    progress: bool = False,
) -> Any:  # noqa: ANN401 - objnav_mj.bench.runner.RunSummary (imported lazily)
    """Evaluate an agent and return the run's `RunSummary` (run_dir, records, SR, SPL).

    Units: `summary.success_rate` and `summary.spl` are fractions in [0, 1] (0.693, where the
    CLI and the reports print 69.3 %); `total`, `skipped` and `ran` count episodes.

    `agent_factory`: a zero-argument callable returning a `BenchAgent` (see
    `objnav_mj.bench.agent_api`; it must be importable by name, since workers are processes),
    its `"module:attribute"` name, or a built-in agent name (objnav_mj/variants.py: full,
    frontier, random, oracle).
    `split` or `episodes` (an episode file, scene ids relative to `scenes`, default the current
    directory) chooses the episodes; `out` defaults to runs/<split or file>-<agent>.
    `overrides` are the command line's dotted `key=value` settings.
    """
    from objnav_mj.bench.agent_api import factory_spec
    from objnav_mj.bench.config import build_run_config
    from objnav_mj.bench.runner import run_benchmark
    from objnav_mj.variants import lookup_agent

    flags: dict[str, Any] = {
        "split": split,
        "max_episodes": max_episodes,
        "workers": workers,
        "seed": seed,
    }
    flags.update(data_flags(episodes, scenes))
    built_in = lookup_agent(agent_factory) if isinstance(agent_factory, str) else None
    if built_in is not None:
        flags.update(built_in.flags)
    else:
        flags["agent_factory"] = factory_spec(agent_factory)
    run_config = build_run_config(Path(config) if config else None, flags, tuple(overrides))
    return run_benchmark(run_config, Path(out) if out is not None else None, progress=progress)


def data_flags(episodes: str | Path | None, scenes: str | Path | None) -> dict[str, Any]:
    """RunConfig keys of an episode file and a scenes root (the scenes default: the cwd)."""
    if episodes is None:
        return {"scenes_root": None if scenes is None else str(Path(scenes).resolve())}
    return {
        "episodes_path": str(Path(episodes).resolve()),
        "scenes_root": str(Path(scenes if scenes is not None else Path.cwd()).resolve()),
    }
