"""Per-step cost of the agent's own work (detector, mapping, scorer exchange, planning).

Rendering is excluded: the agent times itself in parts (`Agent.last_timing`, the same parts as
the runs' step timing table: detector network, detector rest, mapping and value map, scorer
exchange, planner and policy), here in process CPU time unless `--clock wall` (the runs use
the wall clock; on a shared machine other processes' turns would count). The goal is set to a
category that is not in the house, so the agent explores (and, once everything is seen,
patrols) for the whole episode and the map keeps growing; "step 50" and "step 450" are medians
over steps 41-60 and 441-460 of all episodes. The figures are printed for the whole `act` and
without the detector's network (the learned detector's onnxruntime call, which has its own
budget), the last line against the targets: all but the network at most 5 ms median, step 450
at most 1.3x step 50.

    taskset -c 0 python benchmarks/bench_agent_step.py --episodes episodes/val_v1.json.gz \
        --scenes-root scenes -n 3
    taskset -c 0 python benchmarks/bench_agent_step.py --source synthetic -n 1
    taskset -c 0 python benchmarks/bench_agent_step.py --episodes episodes/mini.json.gz \
        --scenes-root scenes --config configs/full_storeys.yaml   # 3-D GPS, per-storey maps

`--config` takes a run config YAML (`configs/*.yaml`): its `agent` section and its `sim`
section (e.g. `gps_dimensionality: 3`) replace the defaults; `--variant` then is ignored.
"""

from __future__ import annotations

import argparse
import math
import os
import time
from pathlib import Path

import numpy as np
import yaml

os.environ.setdefault("MUJOCO_GL", "egl")

from objnav_mj.agent import Agent, AgentConfig, make_agent  # noqa: E402
from objnav_mj.agent.records import AGENT_TIMING_PARTS  # noqa: E402
from objnav_mj.agent.synthetic import room_world  # noqa: E402
from objnav_mj.types import Action, CameraIntrinsics  # noqa: E402
from objnav_mj.vlm.config import VLMConfig  # noqa: E402
from objnav_mj.vlm.factory import make_backend  # noqa: E402

ABSENT = "absent_object"
CLOCKS = {"cpu": (time.process_time, "process CPU time"), "wall": (time.perf_counter, "wall clock")}


def step_timing(agent: Agent) -> dict:
    """This step's timings: the agent's parts (`Agent.last_timing`, wall clock, the scorer
    exchange included), their sum (the whole `act`), the sum without the detector's network
    (which has its own budget, issue 12's 20 ms a frame) and the process CPU time."""
    parts = agent.last_timing
    out = {f"{k}_ms": v for k, v in parts.items()}
    out["act_ms"] = sum(parts.values())
    out["without_network_ms"] = out["act_ms"] - parts["detector_network"]
    out["cpu"] = agent.cpu_ms[-1]
    return out


def run_env(args: argparse.Namespace, agent: Agent, sim: dict) -> list[list[dict]]:
    """Episodes through the real env; returns per-episode lists of per-step timings."""
    from objnav_mj.episodes.schema import load_episodes
    from objnav_mj.sim.config import SimConfig
    from objnav_mj.sim.env import ObjectNavEnv

    episodes = load_episodes(args.episodes)[:: max(args.stride, 1)][: args.n]
    config = SimConfig(**{**sim, "max_steps": args.steps})
    env = ObjectNavEnv(config, scenes_root=args.scenes_root)
    out = []
    for i, ep in enumerate(episodes):
        obs, _ = env.reset(options={"episode": ep})
        agent.reset(ABSENT, env.intrinsics, env.config.camera_height, seed=args.seed + i)
        steps, done = [], False
        while not done:
            action = agent.act(env.agent_observation(obs))
            steps.append(step_timing(agent))
            obs, _, term, trunc, _ = env.step(int(action))
            done = term or trunc or action == Action.STOP
        out.append(steps)
        print(f"episode {ep.episode_id}: {len(steps)} steps", flush=True)
    env.close()
    return out


def run_synthetic(args: argparse.Namespace, agent: Agent) -> list[list[dict]]:
    """The two-room box world at 640x480 (slow to ray-cast, but needs no MuJoCo)."""
    intr = CameraIntrinsics(640, 480, math.radians(79.0), 0.5, 5.0)
    out = []
    for i in range(args.n):
        world = room_world(intr, with_goal=False)
        agent.reset(ABSENT, intr, world.camera_height, seed=args.seed + i)
        steps = []
        for _ in range(args.steps):
            action = agent.act(world.observe(ABSENT))
            steps.append(step_timing(agent))
            if action == Action.STOP:
                break
            world.step(action)
        out.append(steps)
        print(f"synthetic run {i}: {len(steps)} steps", flush=True)
    return out


def window(runs: list[list[dict]], lo: int, hi: int, key: str = "act_ms") -> list[float]:
    """Values of `key` at step indices lo..hi (1-based, inclusive) of every run."""
    return [s[key] for r in runs for s in r[lo - 1 : hi]]


def main() -> None:
    """Run, then print the medians."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source", choices=["env", "synthetic"], default="env")
    ap.add_argument("--episodes", type=Path, default=None)
    ap.add_argument("--scenes-root", type=Path, default=None)
    ap.add_argument("-n", type=int, default=3)
    ap.add_argument("--stride", type=int, default=1)
    ap.add_argument("--steps", type=int, default=500)
    ap.add_argument("--variant", default="full")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--config", type=Path, default=None, help="run config YAML (agent, sim)")
    ap.add_argument(
        "--clock",
        choices=list(CLOCKS),
        default="cpu",
        help="the parts' clock: process CPU time (default; a shared machine's waits do not "
        "count) or wall clock (what the runs' step timing uses)",
    )
    args = ap.parse_args()
    raw = yaml.safe_load(args.config.read_text()) if args.config else {}
    sim = dict(raw.get("sim") or {})
    cfg = AgentConfig(**raw["agent"]) if raw.get("agent") else AgentConfig(variant=args.variant)
    args.variant = cfg.variant
    vlm = make_backend(VLMConfig(backend="prior")) if cfg.variant == "full" else None
    agent = make_agent(cfg, vlm)
    agent.clock = CLOCKS[args.clock][0]
    if hasattr(agent.detector, "clock"):  # the learned detector times its network with it
        agent.detector.clock = CLOCKS[args.clock][0]
    t0 = time.perf_counter()
    if args.source == "env":
        if args.episodes is None or args.scenes_root is None:
            ap.error("--source env needs --episodes and --scenes-root")
        runs = run_env(args, agent, sim)
    else:
        runs = run_synthetic(args, agent)
    all_ms = window(runs, 1, 10**6)
    print(
        f"cpu affinity: {sorted(os.sched_getaffinity(0))}; variant {args.variant}; "
        f"config {args.config or '-'} (sim {sim or 'defaults'}); "
        f"{len(runs)} runs, {len(all_ms)} steps, {time.perf_counter() - t0:.0f} s wall; "
        f"parts in {CLOCKS[args.clock][1]}"
    )
    for part in AGENT_TIMING_PARTS:
        v = window(runs, 1, 10**6, part + "_ms")
        print(f"  {part:20s} median {np.median(v):7.2f} ms, mean {np.mean(v):7.2f} ms")
    for key, label in (
        ("act_ms", f"{CLOCKS[args.clock][1]}, the whole act"),
        ("cpu", "process CPU time, the VLM call excluded"),
        ("without_network_ms", f"{CLOCKS[args.clock][1]}, all but the detector network"),
    ):
        v = window(runs, 1, 10**6, key)
        print(
            f"per-step agent work ({label}): median {np.median(v):.2f} ms, "
            f"mean {np.mean(v):.2f} ms, p90 {np.percentile(v, 90):.2f} ms"
        )
        s50 = window(runs, 41, 60, key)
        s450 = window(runs, 441, 460, key)
        if s50:
            print(f"  step 50 (median of steps 41-60):   {np.median(s50):.2f} ms")
        if s450:
            print(f"  step 450 (median of steps 441-460): {np.median(s450):.2f} ms")
            print(f"  ratio step450 / step50: {np.median(s450) / np.median(s50):.2f}")
        else:
            print("  no run reached step 441; no step-450 figure")
    v = window(runs, 1, 10**6, "without_network_ms")
    s50 = window(runs, 41, 60, "without_network_ms")
    s450 = window(runs, 441, 460, "without_network_ms")
    ratio = np.median(s450) / np.median(s50) if s50 and s450 else float("nan")
    print(
        f"targets (all but the network, {CLOCKS[args.clock][1]}): median {np.median(v):.2f} ms "
        f"(<= 5 ms: {'met' if np.median(v) <= 5.0 else 'NOT met'}); step 450 / step 50 {ratio:.2f} "
        f"(<= 1.3: {'met' if ratio <= 1.3 else 'NOT met'})"
    )


if __name__ == "__main__":
    main()
