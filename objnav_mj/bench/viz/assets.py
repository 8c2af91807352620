"""Episode pictures for the HTML pages: drawn when missing or stale, thumbnails, videos.

Pictures and videos live in the run directory (`DIR/viz/<episode_id>.png|.mp4`, where
`objnav-bench show episode` / `video` put them by default; thumbnails in `DIR/viz/thumbs/`).
A picture is redrawn when it is missing or older than its step file, a thumbnail when older
than its picture.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

from objnav_mj.bench.viz.loading import viz_dir

log = logging.getLogger(__name__)

THUMB_PX = 360
"""Width of a gallery thumbnail, pixels (the page's card width)."""


@dataclass
class EpisodeAssets:
    """Files of one episode for the gallery (None where there is none)."""

    picture: Path | None
    thumbnail: Path | None
    video: Path | None
    problem: str | None = None


def _stale(out: Path, source: Path) -> bool:
    return not out.exists() or (source.exists() and out.stat().st_mtime < source.stat().st_mtime)


def _shrink(png: Path, thumb: Path) -> None:
    from PIL import Image

    thumb.parent.mkdir(parents=True, exist_ok=True)
    with Image.open(png) as im:
        im = im.convert("RGB")
        im.thumbnail((THUMB_PX, THUMB_PX * 2))
        im.save(thumb)


def episode_assets(
    run_dir: Path, episode_id: str, draw: bool = True, video: bool = False
) -> EpisodeAssets:
    """The episode's picture + thumbnail (drawn when missing or stale) and video (if any)."""
    from objnav_mj.bench.records import RecordsError, step_file_path
    from objnav_mj.errors import ObjnavError

    out = viz_dir(run_dir)
    png, mp4 = out / f"{episode_id}.png", out / f"{episode_id}.mp4"
    thumb = out / "thumbs" / f"{episode_id}.png"
    source = step_file_path(run_dir, episode_id)
    problem = None
    picture_stale = _stale(png, source) or _stale(thumb, png)
    if draw and (picture_stale or (video and _stale(mp4, source))):
        try:
            from objnav_mj.bench.viz.loading import load_episode_view

            view = load_episode_view(run_dir, episode_id)
            if picture_stale:
                from objnav_mj.bench.viz.trajectory import draw_episode

                draw_episode(view, png, thumb_png=thumb, thumb_px=THUMB_PX)
            if video and _stale(mp4, source):
                from objnav_mj.bench.viz.video import write_video

                write_video(view, mp4)
        except RecordsError:
            raise  # a step file refused as untrusted (too big, a bomb, a link) is bad input
        except (ObjnavError, OSError) as exc:
            problem = str(exc).splitlines()[0]
            log.warning("%s: no picture for %s: %s", run_dir, episode_id, problem)
    if png.exists() and _stale(thumb, png):  # not drawn here (draw=False): shrink the picture
        _shrink(png, thumb)
    return EpisodeAssets(
        png if png.exists() else None,
        thumb if thumb.exists() else None,
        mp4 if mp4.exists() else None,
        problem,
    )
