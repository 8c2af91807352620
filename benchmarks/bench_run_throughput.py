"""Throughput of `objnav-bench run`: episodes per hour and environment steps per second.

Runs a split (default mini) end to end through the real runner into a temporary directory
(rendering, agent, VLM backend, records, step files all included) and prints the figures.

    python benchmarks/bench_run_throughput.py --split val --agent full --workers 2
    python benchmarks/bench_run_throughput.py --split mini --agent frontier sim.max_steps=200
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from objnav_mj.bench.config import build_run_config
from objnav_mj.bench.runner import run_benchmark


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--split", default="mini")
    p.add_argument("--agent", default="full", choices=["full", "frontier", "random", "oracle"])
    p.add_argument("--vlm", default="prior")
    p.add_argument("--workers", type=int, default=None, help="default: all CPUs")
    p.add_argument("--max-episodes", type=int, default=None)
    p.add_argument("--out", type=Path, default=None, help="keep the run here (default: tmp)")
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
        summary = run_benchmark(config, out, progress=False)
        wall = time.perf_counter() - t0
    if summary.ran == 0:
        raise SystemExit(f"{out} was already complete: nothing was timed (use a new --out)")
    ran = summary.records[-summary.ran :]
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
    print(f"SR {100 * summary.success_rate:.1f}%  SPL {100 * summary.spl:.1f}%")


if __name__ == "__main__":
    main()
