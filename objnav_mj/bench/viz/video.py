"""`objnav-bench video`: an MP4 of one recorded episode, one frame per agent step (imageio+ffmpeg).

Frames come from `replay.EpisodeReplay` (poses re-rendered, map rebuilt, nothing re-decided)
and `frames.compose_frame`; the last frame is held for `hold_s` seconds with the outcome.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

from objnav_mj.bench.viz.loading import EpisodeView, VizError

log = logging.getLogger(__name__)


@dataclass
class VideoSummary:
    """What was written, and whether the replay reproduced the images the VLM was sent."""

    path: Path
    frames: int
    replay_checked: int  # frames with a recorded image hash to compare against
    replay_mismatches: int


def write_video(
    view: EpisodeView,
    out_path: Path,
    fps: float = 4.0,
    hold_s: float = 2.0,
    max_steps: int | None = None,
) -> VideoSummary:
    """Write the episode as an H.264 MP4; returns what was written."""
    import imageio.v2 as imageio

    from objnav_mj.bench.viz.frames import compose_frame, outcome_banner
    from objnav_mj.bench.viz.replay import EpisodeReplay

    if len(view.infos) < 2:
        raise VizError(f"{view.step_path}: fewer than two recorded poses (nothing to show)")
    if fps <= 0:
        raise VizError(f"fps must be positive, got {fps}")
    out_path = Path(out_path)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    replay = EpisodeReplay(view)
    n_steps = len(replay.records())
    checked = mismatched = written = 0
    last = None
    writer = imageio.get_writer(
        str(out_path), format="FFMPEG", mode="I", fps=fps, codec="libx264",
        quality=7, pixelformat="yuv420p", macro_block_size=16,
    )  # fmt: skip
    try:
        for frame in replay.frames():
            if max_steps is not None and frame.step >= max_steps:
                break
            for ok in (frame.rgb_matches, frame.map_matches):
                if ok is not None:
                    checked += 1
                    mismatched += int(not ok)
            last = compose_frame(frame, n_steps)
            writer.append_data(last)
            written += 1
        if last is not None:
            end = outcome_banner(last, view.record)
            for _ in range(max(1, int(round(hold_s * fps)))):
                writer.append_data(end)
                written += 1
    finally:
        writer.close()
        replay.close()
    if mismatched:
        log.warning(
            "%s: %d of %d replayed images differ from what the agent/VLM saw "
            "(scene or renderer changed since the run?)",
            view.episode_id,
            mismatched,
            checked,
        )
    return VideoSummary(out_path, written, checked, mismatched)
