"""Speed of the visualisation layer on an existing run directory.

Prints seconds per trajectory picture, replayed frames per second (re-render + map rebuild +
map image), video frames per second end to end (with composition and H.264 encoding), and the
time of the HTML run page (pictures already drawn vs. drawn from scratch).

    MUJOCO_GL=egl python benchmarks/bench_viz.py runs/mini-full-prior [--episodes 3]
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

from objnav_mj.bench.records import read_records  # noqa: E402
from objnav_mj.bench.viz.html import write_run_html  # noqa: E402
from objnav_mj.bench.viz.loading import load_episode_view  # noqa: E402
from objnav_mj.bench.viz.replay import EpisodeReplay  # noqa: E402
from objnav_mj.bench.viz.trajectory import draw_episode  # noqa: E402
from objnav_mj.bench.viz.video import write_video  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir", type=Path)
    ap.add_argument("--episodes", type=int, default=3, help="episodes to time")
    args = ap.parse_args()
    ids = sorted(r["episode_id"] for r in read_records(args.run_dir))[: args.episodes]
    if not ids:
        raise SystemExit(f"{args.run_dir}: no finished episodes")
    tmp = Path(tempfile.mkdtemp(prefix="bench_viz_"))
    try:
        t0 = time.perf_counter()
        for eid in ids:
            draw_episode(load_episode_view(args.run_dir, eid), tmp / f"{eid}.png")
        pic = (time.perf_counter() - t0) / len(ids)
        print(f"trajectory picture: {pic:.2f} s each ({len(ids)} episodes)")

        frames, t0 = 0, time.perf_counter()
        for eid in ids:
            replay = EpisodeReplay(load_episode_view(args.run_dir, eid))
            frames += sum(1 for _ in replay.frames())
            replay.close()
        dt = time.perf_counter() - t0
        print(f"replay (render + map rebuild + map image): {frames / dt:.1f} frames/s")

        frames, t0 = 0, time.perf_counter()
        for eid in ids:
            frames += write_video(load_episode_view(args.run_dir, eid), tmp / f"{eid}.mp4").frames
        dt = time.perf_counter() - t0
        print(f"video end to end: {frames / dt:.1f} frames/s ({frames} frames, {dt:.1f} s)")

        t0 = time.perf_counter()
        write_run_html(args.run_dir, tmp / "page" / "index.html")
        n = len(read_records(args.run_dir))
        print(f"HTML run page, {n} episodes: {time.perf_counter() - t0:.1f} s "
              "(pictures drawn where missing or stale)")  # fmt: skip
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
