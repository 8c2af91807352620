"""Training sets recorded from agent runs on `train` houses: what the scorer-data and
frontier-data builders share. The houses are frozen under the output directory (never val or
test seeds), the agent runs episode by episode, and each episode's samples are one file, so a
killed build resumes at the first episode without one."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

from objnav_mj.bench.episode import EpisodeWorker
from objnav_mj.episodes.schema import Episode, load_episodes
from objnav_mj.errors import ObjnavError

SPLIT = "train"
HOUSES_DIR = "houses"

SaveSamples = Callable[[Episode, dict, Path], None]
"""`save(episode, record, path)`: write what the worker recorded in the episode to path."""


class TrainingHousesError(ObjnavError, ValueError):
    """Houses asked for outside the `train` split."""


def house_of(scene_id: str) -> int:
    """The house seed of a scene id `train/house_<seed>.xml`."""
    return int(Path(scene_id).stem.rsplit("_", 1)[-1])


def freeze_houses(root: Path, seeds: str, episodes_per_house: int) -> Path:
    """The episode file of `train` houses `seeds` (e.g. "100-189") under root, frozen now
    unless a freeze of the same seeds and episode count is already there."""
    from objnav_mj.episodes.splits import build_split, get_spec

    spec = get_spec(SPLIT).model_copy(
        update={"scene_seeds": seeds, "episodes_per_scene": episodes_per_house}
    )
    pool = set(get_spec(SPLIT).seeds())
    bad = [s for s in spec.seeds() if s not in pool]
    if bad:
        raise TrainingHousesError(f"--houses {seeds}: seeds {bad[:5]} are not train seeds")
    ep_path = root / "episodes" / f"{SPLIT}.json.gz"
    stamp = root / "houses.json"
    want = {"seeds": seeds, "episodes_per_house": episodes_per_house}
    if not (ep_path.is_file() and stamp.is_file() and json.loads(stamp.read_text()) == want):
        build_split(SPLIT, root, spec=spec, workers=1)
        stamp.write_text(json.dumps(want) + "\n")
    return ep_path


def record_episodes(
    worker: EpisodeWorker,
    episodes_file: Path,
    samples_dir: Path,
    suffix: str,
    save: SaveSamples,
) -> list[Path]:
    """Run `worker` on every episode whose samples file (`<episode id><suffix>`) is missing
    and `save` what it recorded; the worker is closed at the end. Returns every episode's file."""
    samples_dir.mkdir(parents=True, exist_ok=True)
    written = []
    try:
        for episode in load_episodes(episodes_file):
            path = samples_dir / f"{episode.episode_id}{suffix}"
            if not path.is_file():
                save(episode, worker.run(episode), path)
            written.append(path)
    finally:
        worker.close()
    return written
