"""Observations per second on one core: the default pipeline next to the RGB+depth ceiling.

    python benchmarks/bench_render_fps.py [--backends egl,osmesa] [--frames 300] [--scene X.xml]

For every available headless GL backend (EGL, OSMesa) it starts one child process pinned to
one CPU (MuJoCo fixes its backend at import, so each backend needs its own process) and times,
interleaved in rounds so that a busy machine slows every figure alike:

- renderer only, RGB+depth: the ceiling (one colour pass and one read, nothing else);
- env.step, default pipeline: what a run with an RGB-D detector costs (RGB+depth plus the
  low-resolution privileged semantic pass for the info figures, which draws only what can
  affect the goal's pixels and nothing when no goal geom can be in view; collisions,
  geodesics, info);
- env.step, semantic consumer: the same with the full-resolution semantic image the `gt` /
  `gt_noisy` detectors read;
- renderer only, RGB+depth+full semantic: the old every-step cost;
- renderer only, RGB+depth+privileged semantic: a privileged pass drawing everything, every
  frame (what the default pipeline paid before culling).

The scene is a generated house (seed 9000, written to a temporary directory) or `--scene`.
Figures are per CPU second of the child (llvmpipe's threads included; on one core this is the
uncontended rate) and per wall-clock second.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

DEFAULT = "env.step, default pipeline (no semantic consumer)"
CEILING = "renderer only, RGB+depth (ceiling)"
WITH_SEMANTIC = "env.step, semantic consumer (gt detectors)"
RENDER_ALL = "renderer only, RGB+depth+full semantic"
RENDER_PRIVILEGED = "renderer only, RGB+depth+privileged semantic"


def _episode_for(scene: Path, root: Path) -> object:
    from objnav_mj.episodes.sampling_v1 import sample_scene_episodes
    from objnav_mj.sim.config import SimConfig
    from objnav_mj.sim.world import World

    world = World(scene, SimConfig())
    scene_id = scene.resolve().relative_to(root.resolve()).as_posix()
    eps = sample_scene_episodes(world, scene_id, 1, np.random.default_rng(0))
    if not eps:
        raise SystemExit(f"{scene}: no valid episode to place the agent")
    return eps[0]


def measure(scene: Path | None, frames: int, width: int, height: int, rounds: int) -> dict:
    """Time the four pipelines in this process; {label: (frames, wall s, cpu s)} and facts."""
    from objnav_mj.sim.config import SimConfig
    from objnav_mj.sim.env import ObjectNavEnv

    with tempfile.TemporaryDirectory() as tmp:
        if scene is None:
            from objnav_mj.scenes.generate import write_house

            scene = Path(write_house(9000, Path(tmp) / "bench"))
        root = scene.parent.parent
        episode = _episode_for(scene, root)
        env = ObjectNavEnv(SimConfig(width=width, height=height), scenes_root=root)
        per_round = max(frames // rounds, 1)
        actions = np.random.default_rng(0).choice([1, 2, 3], size=per_round, p=[0.4, 0.3, 0.3])
        # every pipeline sees the same views: the poses of one pass of `actions`
        env.reset(options={"episode": episode})
        renderer = env._renderer
        poses = [(*env.step(int(a))[4]["position"], env.heading) for a in actions]

        def steps(semantic: bool) -> None:
            for a in actions:
                env.step(int(a))

        def renders(scales: tuple[int, ...]) -> None:
            for x, y, z, heading in poses:
                env.world.scene.set_agent_pose(x, y, heading, z)
                renderer.render_views(scales)

        jobs = {
            CEILING: lambda: renders(()),
            DEFAULT: lambda: steps(False),
            WITH_SEMANTIC: lambda: steps(True),
            RENDER_ALL: lambda: renders((1,)),
            RENDER_PRIVILEGED: lambda: renders((env.config.privileged_semantic_scale,)),
        }
        for job in jobs.values():  # warm-up
            env.reset(options={"episode": episode})
            job()
        totals = {label: [0, 0.0, 0.0] for label in jobs}
        passes = [0, 0]  # privileged passes of the default pipeline: drawn, skipped
        for _ in range(rounds):
            for label, job in jobs.items():
                env.semantic_needed = label == WITH_SEMANTIC
                env.reset(options={"episode": episode})  # not timed: one pass from the start
                before = list(env.privileged_passes)
                w0, c0 = time.perf_counter(), time.process_time()
                job()
                t = totals[label]
                t[0] += per_round
                t[1] += time.perf_counter() - w0
                t[2] += time.process_time() - c0
                if label == DEFAULT:
                    now = env.privileged_passes
                    passes = [passes[k] + now[k] - before[k] for k in range(2)]
        facts = {
            "scene": scene.name,
            "ngeom": int(env.world.scene.model.ngeom),
            "privileged_scale": env.config.privileged_semantic_scale,
            "privileged_drawn": passes[0] / max(sum(passes), 1),
            "goal": episode.object_category,
        }
        env.close()
    return {"timings": totals, **facts}


def available_backends() -> list[str]:
    """Backends whose library this machine has."""
    import ctypes.util

    libs = {"egl": "EGL", "osmesa": "OSMesa"}
    return [b for b, lib in libs.items() if ctypes.util.find_library(lib)]


def _child(args: argparse.Namespace) -> None:
    if args.cpu is not None and hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {args.cpu})  # before GL starts llvmpipe's threads
    result = measure(args.scene, args.frames, args.width, args.height, args.rounds)
    print(json.dumps(result))


def _report(backend: str, result: dict) -> None:
    t = result["timings"]
    print(
        f"\n[{backend}] {result['scene']} ({result['ngeom']} geoms), "
        f"privileged semantic at 1/{result['privileged_scale']} resolution; goal "
        f"{result['goal']}, privileged pass drawn in {100 * result['privileged_drawn']:.0f}% of "
        "the default pipeline's steps"
    )
    print(f"{'':48s} {'per CPU s':>10s} {'per wall s':>11s} {'vs ceiling':>11s}")
    ceiling = t[CEILING][0] / t[CEILING][2]
    for label in (CEILING, RENDER_PRIVILEGED, DEFAULT, WITH_SEMANTIC, RENDER_ALL):
        n, wall, cpu = t[label]
        print(f"{label:48s} {n / cpu:9.1f}/s {n / wall:10.1f}/s {n / cpu / ceiling:10.2f}x")


def main() -> None:
    """Run one pinned child per backend and print the figures side by side."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", type=Path, default=None, help="scene MJCF [generated house 9000]")
    ap.add_argument("--frames", type=int, default=300, help="frames per pipeline")
    ap.add_argument("--rounds", type=int, default=5, help="interleaved timing rounds")
    ap.add_argument("--width", type=int, default=640)
    ap.add_argument("--height", type=int, default=480)
    ap.add_argument("--backends", default=None, help="comma list [every available one]")
    ap.add_argument("--cpu", type=int, default=0, help="core to pin to (-1: no pinning)")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    args.cpu = None if args.cpu < 0 else args.cpu
    if args.child:
        _child(args)
        return
    backends = args.backends.split(",") if args.backends else available_backends()
    if not backends:
        raise SystemExit("no headless GL backend found (install libegl1 or libosmesa6)")
    print(f"{args.width}x{args.height}, {args.frames} frames per pipeline, one core: {args.cpu}")
    forwarded = [
        *(["--scene", str(args.scene)] if args.scene else []),
        *("--frames", str(args.frames), "--rounds", str(args.rounds)),
        *("--width", str(args.width), "--height", str(args.height)),
        *("--cpu", str(-1 if args.cpu is None else args.cpu)),
    ]
    for backend in backends:
        env = {**os.environ, "MUJOCO_GL": backend, "PYOPENGL_PLATFORM": backend}
        proc = subprocess.run(
            [sys.executable, __file__, "--child", *forwarded],
            env=env,
            capture_output=True,
            text=True,
            check=False,
        )
        if proc.returncode != 0:
            print(f"\n[{backend}] failed:\n{proc.stderr.strip()[-2000:]}")
            continue
        if proc.stderr.strip():
            print(f"\n[{backend}] stderr:\n{proc.stderr.strip()[-2000:]}")
        _report(backend, json.loads(proc.stdout.strip().splitlines()[-1]))


if __name__ == "__main__":
    main()
