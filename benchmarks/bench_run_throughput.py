"""Throughput of `objnav-bench run`: episodes per hour and environment steps per second.

Runs a split (default mini_v1) end to end through the real runner into a temporary directory
(rendering, agent, VLM backend, records, step files all included) and prints the figures.

    python benchmarks/bench_run_throughput.py --split val --agent full --workers 2
    python benchmarks/bench_run_throughput.py --split mini_v1 --agent frontier sim.max_steps=200
    python benchmarks/bench_run_throughput.py --split mini_v1 --agent frontier --workers 1 \
        --env-rate

With --env-rate it then replays the run's recorded actions through `env.step` alone (same
episodes, same steps, the semantic image rendered exactly when the agent read it) and prints
one worker's end-to-end steps/s as a fraction of that env.step rate: the runner's overhead
(agent, records, step files) on top of simulation. With one worker (episodes run in this
process) it also times, in CPU seconds, what the worker spent inside env.reset / env.step,
agent.act and the rest during the run itself: on a shared machine CPU time is the figure to
trust (wall time counts other processes' turns; run it pinned: `taskset -c 0`).
"""

from __future__ import annotations

import argparse
import collections
import tempfile
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from objnav_mj.bench.config import RunConfig, build_run_config
from objnav_mj.bench.runner import run_benchmark


@contextmanager
def cpu_split() -> Iterator[dict[str, list[float]]]:
    """Accumulate [cpu s, wall s] spent in env.reset + env.step, agent.act and whole episodes
    by this process (the in-process executor of --workers 1); outermost calls only."""
    from objnav_mj.agent import policy
    from objnav_mj.bench.episode import EpisodeWorker
    from objnav_mj.sim.env import ObjectNavEnv

    acc: dict[str, list[float]] = collections.defaultdict(lambda: [0.0, 0.0])
    agents = [c for c in vars(policy).values() if isinstance(c, type) and "act" in vars(c)]
    targets = [(ObjectNavEnv, "step", "env"), (ObjectNavEnv, "reset", "env")]
    targets += [(c, "act", "agent") for c in agents] + [(EpisodeWorker, "run", "episodes")]
    saved = [(owner, name, getattr(owner, name)) for owner, name, _ in targets]

    def timed(fn: Callable[..., Any], label: str) -> Callable[..., Any]:
        def wrapper(*args: Any, **kwargs: Any) -> Any:  # noqa: ANN401
            c0, w0 = time.process_time(), time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                acc[label][0] += time.process_time() - c0
                acc[label][1] += time.perf_counter() - w0

        return wrapper

    for owner, name, label in targets:
        setattr(owner, name, timed(getattr(owner, name), label))
    try:
        yield acc
    finally:
        for owner, name, fn in saved:
            setattr(owner, name, fn)


def env_step_rate(
    config: RunConfig, run_dir: Path, episode_ids: list[str]
) -> tuple[int, float, float]:
    """(steps, wall s, cpu s inside env.reset/env.step) replaying the run's recorded actions."""
    from objnav_mj.agent import make_agent
    from objnav_mj.bench.episode import resolve_data_paths
    from objnav_mj.bench.records import read_step_file
    from objnav_mj.episodes.schema import Episode
    from objnav_mj.sim.env import ObjectNavEnv
    from objnav_mj.types import Action, needs_semantic

    # whether the run's agent read the semantic image: its detector decides (any variant)
    agent = make_agent(config.agent.model_copy(update={"variant": "frontier"}))
    reads = needs_semantic(agent)
    env = ObjectNavEnv(config.sim, resolve_data_paths(config)[1])
    env.semantic_needed = reads
    steps, seconds, cpu = 0, 0.0, 0.0
    try:
        for episode_id in episode_ids:
            payload = read_step_file(run_dir, episode_id)
            actions = [int(Action[s["action"]]) for s in payload["agent_steps"]]
            episode = Episode.model_validate(payload["episode"])
            t0, c0 = time.perf_counter(), time.process_time()
            env.reset(options={"episode": episode})
            for action in actions:
                _, _, terminated, truncated, _ = env.step(action)
                if terminated or truncated:
                    break
            seconds += time.perf_counter() - t0
            cpu += time.process_time() - c0
            steps += len(actions)
    finally:
        env.close()
    return steps, seconds, cpu


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--split", default="mini_v1")
    p.add_argument("--agent", default="full", choices=["full", "frontier", "random", "oracle"])
    p.add_argument("--vlm", default="prior")
    p.add_argument("--workers", type=int, default=None, help="default: all CPUs")
    p.add_argument("--max-episodes", type=int, default=None)
    p.add_argument("--out", type=Path, default=None, help="keep the run here (default: tmp)")
    p.add_argument("--env-rate", action="store_true", help="also time env.step alone")
    p.add_argument("overrides", nargs="*", help="key=value run-config overrides")
    args = p.parse_args()
    flags = {
        "split": args.split,
        "oracle": args.agent == "oracle",
        "agent.variant": None if args.agent == "oracle" else args.agent,
        "vlm.backend": args.vlm,
        "workers": args.workers,
        "max_episodes": args.max_episodes,
    }
    config = build_run_config(None, flags, args.overrides)
    with tempfile.TemporaryDirectory() as tmp:
        out = args.out or Path(tmp) / "run"
        t0 = time.perf_counter()
        with cpu_split() as split_s:
            summary = run_benchmark(config, out, progress=False)
        wall = time.perf_counter() - t0
        if summary.ran == 0:
            raise SystemExit(f"{out} was already complete: nothing was timed (use a new --out)")
        ran = summary.records[-summary.ran :]
        env_rate = None
        if args.env_rate:
            if config.oracle:
                raise SystemExit("--env-rate replays agent step records: the oracle has none")
            env_rate = env_step_rate(config, out, [r["episode_id"] for r in ran])
    steps = sum(r["num_steps"] for r in ran)
    ep_s = sum(r["wall_time_s"] for r in ran)
    print(
        f"split={args.split} agent={args.agent} vlm={args.vlm} "
        f"workers={config.resolved_workers} episodes={summary.ran} steps={steps}"
    )
    print(f"wall time                 {wall:8.1f} s (including worker start-up)")
    print(f"episodes per hour         {3600.0 * summary.ran / wall:8.1f}")
    print(f"steps per second (total)  {steps / wall:8.1f}")
    print(f"steps per second (worker) {steps / max(ep_s, 1e-9):8.1f} (one worker, in episodes)")
    if env_rate is not None:
        n, s, cpu = env_rate
        worker = steps / max(ep_s, 1e-9)
        print(f"env.step alone            {n / s:8.1f} steps/s (same steps replayed)")
        print(f"worker / env.step         {worker / (n / s):8.2f} (wall clock)")
        episodes = split_s.get("episodes")
        if episodes and episodes[0] > 0:  # --workers 1: the episodes ran in this process
            ep_cpu, env_cpu, agent_cpu = episodes[0], split_s["env"][0], split_s["agent"][0]
            print(f"env.step alone, CPU       {n / cpu:8.1f} steps/cpu-s (same steps replayed)")
            print(f"worker, CPU               {steps / ep_cpu:8.1f} steps/cpu-s")
            print(f"worker / env.step, CPU    {steps / ep_cpu / (n / cpu):8.2f} (replay)")
            print(
                f"worker CPU in the run: env {100 * env_cpu / ep_cpu:.1f}%, agent.act "
                f"{100 * agent_cpu / ep_cpu:.1f}%, rest (runner, records, step files) "
                f"{100 * (ep_cpu - env_cpu - agent_cpu) / ep_cpu:.1f}%: worker / env.step "
                f"{env_cpu / ep_cpu:.2f}"
            )
    print(f"SR {100 * summary.success_rate:.1f}%  SPL {100 * summary.spl:.1f}%")


if __name__ == "__main__":
    main()
