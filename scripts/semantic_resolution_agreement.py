"""Do failure tags computed at the privileged low resolution agree with full-resolution ones?

    python scripts/semantic_resolution_agreement.py --split val [--agent frontier] [--scale 8]
    python scripts/semantic_resolution_agreement.py --run runs/val-full-prior   # reuse a run

The runner's privileged figures (`target_pixels`, `visible_pixels`) come from a semantic pass
at 1/`sim.privileged_semantic_scale` resolution, counts scaled back to full-resolution pixels,
drawing only the geoms that can affect the goal's pixels (none when no goal geom can be in
view). This replays every episode of a run (its step files: one pose per step), renders the
whole semantic image at full resolution and at 1/scale at each pose, reclassifies the episode
with each, and prints how often the failure tag and `target_seen` agree, and whether the run's
recorded (culled) figures equal the whole 1/scale pass's in every frame. Without --run it
first runs the split (into a temporary directory) with the given agent.
"""

from __future__ import annotations

import argparse
import tempfile
from collections import Counter
from pathlib import Path
from typing import Any


def _run(split: str, agent: str, out: Path) -> Path:
    from objnav_mj.bench.config import build_run_config
    from objnav_mj.bench.runner import run_benchmark

    flags = {"split": split, "agent.variant": agent, "vlm.backend": "prior"}
    run_benchmark(build_run_config(None, flags, []), out, progress=True)
    return out


def _tags(env: Any, config: Any, payload: dict, scale: int) -> dict[Any, Any]:  # noqa: ANN401
    """{scale: (failure mode, target seen)} for full resolution (1) and `scale`, and under
    "frames" the (full, low) target pixels of every frame."""
    from objnav_mj.bench.episode import ground_truth
    from objnav_mj.bench.failures import Trajectory, classify_failure
    from objnav_mj.episodes.schema import Episode
    from objnav_mj.sim.env import visible_pixels

    episode = Episode.model_validate(payload["episode"])
    env.reset(options={"episode": episode})
    scene = env.world.scene
    infos = {1: [], scale: []}
    recorded_equal = 0
    for info in payload["infos"]:
        x, y, z = info["position"][:3]
        scene.set_agent_pose(float(x), float(y), float(info["heading"]), float(z))
        pitch = float(info.get("camera_pitch", 0.0))
        _, _, sems = env._renderer.render_views((1, scale), pitch)
        for s in (1, scale):
            visible = visible_pixels(sems[s], s, scene.instance_category)
            target = int(visible.get(episode.object_category, 0))
            infos[s].append({**info, "target_pixels": target, "visible_pixels": visible})
        recorded_equal += infos[scale][-1]["target_pixels"] == info["target_pixels"]
    truth = ground_truth(env, episode, payload["infos"][-1]["position"])
    pixels = config.sim.width * config.sim.height
    need = config.failures.seen_fraction * pixels
    out = {}
    for s, seq in infos.items():
        traj = Trajectory(seq, payload["agent_steps"], payload["metrics"], truth, pixels)
        tag = classify_failure(traj, config.failures)
        seen = any(i["target_pixels"] >= need for i in seq)
        out[s] = (None if tag is None else str(tag.mode), seen)
    out["frames"] = [
        (a["target_pixels"], b["target_pixels"])
        for a, b in zip(infos[1], infos[scale], strict=True)
    ]
    out["need"] = need
    out["recorded_equal"] = recorded_equal
    return out


def main() -> None:
    """Replay a run at both resolutions and print the agreement."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--split", default="val")
    ap.add_argument("--agent", default="frontier", choices=["full", "frontier", "random"])
    ap.add_argument("--run", type=Path, default=None, help="an existing run directory")
    ap.add_argument("--scale", type=int, default=None, help="[the run's privileged scale]")
    args = ap.parse_args()

    from objnav_mj.bench.records import read_records, read_step_file
    from objnav_mj.bench.rundir import load_run_config
    from objnav_mj.sim.env import ObjectNavEnv

    with tempfile.TemporaryDirectory() as tmp:
        run_dir = args.run or _run(args.split, args.agent, Path(tmp) / "run")
        config = load_run_config(run_dir)
        scale = args.scale or config.sim.privileged_semantic_scale
        from objnav_mj.bench.episode import resolve_data_paths

        env = ObjectNavEnv(config.sim, resolve_data_paths(config)[1])
        pairs = Counter()
        tag_agree = seen_agree = total = 0
        frames = []
        need = 0.0
        recorded_equal = 0
        for record in sorted(read_records(run_dir), key=lambda r: r["episode_id"]):
            result = _tags(env, config, read_step_file(run_dir, record["episode_id"]), scale)
            full, low = result[1], result[scale]
            frames += result["frames"]
            recorded_equal += result["recorded_equal"]
            need = result["need"]
            total += 1
            tag_agree += full[0] == low[0]
            seen_agree += full[1] == low[1]
            if full[0] != low[0]:
                pairs[(full[0], low[0])] += 1
        env.close()
    print(f"run: {run_dir}  episodes: {total}  privileged scale 1/{scale} vs full resolution")
    print(f"failure tag agrees:  {tag_agree}/{total} ({100.0 * tag_agree / max(total, 1):.1f}%)")
    print(f"target_seen agrees:  {seen_agree}/{total} ({100.0 * seen_agree / max(total, 1):.1f}%)")
    for (full, low), n in pairs.most_common():
        print(f"  {n} x full={full} low={low}")
    same_scale = scale == config.sim.privileged_semantic_scale
    if same_scale:
        print(
            f"recorded (culled) target_pixels equal the whole 1/{scale} pass: "
            f"{recorded_equal}/{len(frames)} frames"
        )
    seen_frames = sum((a >= need) != (b >= need) for a, b in frames)
    with_target = [(a, b) for a, b in frames if a > 0]
    err = sum(abs(b - a) / a for a, b in with_target) / max(len(with_target), 1)
    big = [(a, b) for a, b in with_target if a >= need]
    err_big = sum(abs(b - a) / a for a, b in big) / max(len(big), 1)
    print(f"frames: {len(frames)}; 'target seen' (>= {need:.0f} px) differs in {seen_frames}")
    print(f"target_pixels mean relative error: {100 * err:.1f}% over {len(with_target)} frames")
    print(
        f"  with the target, {100 * err_big:.1f}% over {len(big)} frames at or above the threshold"
    )


if __name__ == "__main__":
    main()
