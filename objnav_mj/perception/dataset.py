"""The detector's training set: labelled frames from `train` houses, in .npz shards.

DIR/dataset.json records how the set was built (seeds, frames per house, resolution, labels,
scene generator version);
DIR/shard_<k>.npz holds `rgb` (N,h,w,3) uint8, `depth` (N,h,w) float16 metres, `label`
(N,h,w) uint8 label indices, `house` (N,) seeds and `pose` (N,3) x, y, heading. A shard is
written atomically once all its houses are rendered, so an interrupted build resumes at the
first missing shard with identical results. Only seeds of the `train` split are accepted:
val and test houses are never rendered for training.
"""

from __future__ import annotations

import json
import shutil
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from objnav_mj.agent.learned_detector import nearest_resize, prepare_frame
from objnav_mj.errors import ObjnavError
from objnav_mj.perception.labels import DEFAULT_LABELS, instance_label_table, semantic_to_labels

DATASET_FILE = "dataset.json"
DATASET_VERSION = 1


class DatasetError(ObjnavError, ValueError):
    """A data-set directory, its description, or a requested seed is invalid."""


@dataclass(frozen=True)
class DatasetSpec:
    """Everything that determines the frames of a data set."""

    house_seeds: tuple[int, ...]
    frames_per_house: int
    seed: int
    width: int
    height: int
    houses_per_shard: int
    labels: tuple[str, ...] = DEFAULT_LABELS
    generator_version: int = 1  # scene generator the houses are built with (1 or 2)
    version: int = DATASET_VERSION
    # categories object poses look at, with draw weights; () = the six targets, uniformly
    look_weights: tuple[tuple[str, float], ...] = ()
    object_share: float = 0.5  # share of a house's frames that look at an object

    def shards(self) -> list[tuple[int, ...]]:
        """House seeds grouped per shard, in order."""
        k = self.houses_per_shard
        return [self.house_seeds[i : i + k] for i in range(0, len(self.house_seeds), k)]

    def to_json(self) -> dict:
        """JSON-able form (tuples as lists)."""
        d = asdict(self)
        d["house_seeds"] = list(self.house_seeds)
        d["labels"] = list(self.labels)
        d["look_weights"] = [list(kv) for kv in self.look_weights]
        if not self.look_weights and self.object_share == 0.5:
            del d["look_weights"], d["object_share"]  # sets built before these options
        return d


def train_house_seeds(num_houses: int, seed: int) -> tuple[int, ...]:
    """`num_houses` seeds drawn without replacement from the train split's seeds, sorted."""
    from objnav_mj.episodes.splits import get_spec

    pool = get_spec("train").seeds()
    if not 1 <= num_houses <= len(pool):
        raise DatasetError(f"num_houses {num_houses} must be in 1..{len(pool)} (train seeds)")
    rng = np.random.default_rng([seed, 12])
    return tuple(sorted(int(s) for s in rng.choice(pool, size=num_houses, replace=False)))


def check_train_seeds(seeds: tuple[int, ...]) -> None:
    """Refuse any seed outside the train split."""
    from objnav_mj.episodes.splits import get_spec

    pool = set(get_spec("train").seeds())
    bad = [s for s in seeds if s not in pool]
    if bad:
        raise DatasetError(f"house seeds {bad[:5]} are not train seeds: never train on them")


def render_house_frames(
    house_seed: int, spec: DatasetSpec, renderer_cache: dict, work_dir: Path
) -> dict[str, np.ndarray]:
    """Generate one train house, sample its poses and render labelled frames."""
    from objnav_mj.perception.frames import render_pose, sample_poses
    from objnav_mj.scenes.generate import write_house
    from objnav_mj.sim.config import SimConfig
    from objnav_mj.sim.renderer import EgoRenderer
    from objnav_mj.sim.world import World

    cfg = SimConfig()
    xml = write_house(house_seed, work_dir, spec.generator_version)
    world = World(xml, cfg)
    if "renderer" not in renderer_cache:
        renderer_cache["renderer"] = EgoRenderer(
            cfg.width, cfg.height, cfg.min_depth, cfg.max_depth
        )
    renderer = renderer_cache["renderer"]
    renderer.set_scene(world.scene)
    rng = np.random.default_rng([spec.seed, house_seed])
    poses = sample_poses(
        world,
        rng,
        spec.frames_per_house,
        cfg,
        dict(spec.look_weights) if spec.look_weights else None,
        spec.object_share,
    )
    table = instance_label_table(world.scene.instance_category, spec.labels)
    rgbs, depths, labels = [], [], []
    for pose in poses:
        rgb, depth, semantic = render_pose(world, renderer, pose)
        small_rgb, small_depth = prepare_frame(rgb, depth, spec.width, spec.height)
        lab = semantic_to_labels(semantic, table)
        rgbs.append(small_rgb)
        depths.append(small_depth.astype(np.float16))
        labels.append(nearest_resize(lab, spec.width, spec.height))
    for p in work_dir.iterdir():
        p.unlink() if p.is_file() else shutil.rmtree(p)
    return {
        "rgb": np.stack(rgbs),
        "depth": np.stack(depths),
        "label": np.stack(labels),
        "house": np.full(len(poses), house_seed, dtype=np.int32),
        "pose": np.array([[p.x, p.y, p.heading] for p in poses], dtype=np.float32),
        "kind": np.array([p.kind == "object" for p in poses], dtype=bool),
    }


def _write_shard(path: Path, arrays: dict[str, np.ndarray]) -> None:
    """Atomic .npz write (temporary name, then rename)."""
    tmp = path.with_name(path.stem + ".partial.npz")
    np.savez_compressed(tmp, **arrays)
    tmp.replace(path)


def shard_path(out_dir: Path, index: int) -> Path:
    """DIR/shard_<index>.npz."""
    return Path(out_dir) / f"shard_{index:04d}.npz"


def open_dataset(out_dir: Path, spec: DatasetSpec) -> None:
    """Create DIR with its dataset.json, or check that an existing one was built the same way."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / DATASET_FILE
    if path.is_file():
        try:
            old = json.loads(path.read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise DatasetError(f"{path}: cannot read: {exc}") from exc
        if old != spec.to_json():
            diff = sorted(k for k in spec.to_json() if old.get(k) != spec.to_json()[k])
            raise DatasetError(
                f"{path}: built with other settings ({', '.join(diff)}); use a new DIR"
            )
        return
    path.write_text(json.dumps(spec.to_json(), indent=1) + "\n")


def _build_shards(out_dir: Path, spec: DatasetSpec, todo: list[int]) -> None:
    """Render and write the shards `todo` (one process, one renderer)."""
    shards = spec.shards()
    cache: dict = {}
    with tempfile.TemporaryDirectory(prefix="objnav_det_") as tmp:
        for k in todo:
            parts = []
            for house in shards[k]:
                parts.append(render_house_frames(house, spec, cache, Path(tmp)))
            _write_shard(
                shard_path(out_dir, k),
                {key: np.concatenate([p[key] for p in parts]) for key in parts[0]},
            )
    if "renderer" in cache:
        cache["renderer"].close()


def _worker(args: tuple[Path, DatasetSpec, list[int]]) -> int:
    """Process-pool entry: build some shards, return how many."""
    out_dir, spec, todo = args
    _build_shards(out_dir, spec, todo)
    return len(todo)


def build_dataset(
    out_dir: Path, spec: DatasetSpec, progress: bool = True, workers: int = 1
) -> list[Path]:
    """Render every missing shard of `spec` into out_dir; returns all shard paths.

    With workers > 1 the missing shards are dealt round-robin to that many processes (each
    with its own renderer); a shard's frames depend only on its seeds, so the set is the same.
    """
    from tqdm import tqdm

    check_train_seeds(spec.house_seeds)
    open_dataset(out_dir, spec)
    shards = spec.shards()
    paths = [shard_path(out_dir, k) for k in range(len(shards))]
    todo = [k for k, p in enumerate(paths) if not p.is_file()]
    bar = tqdm(
        total=len(shards),
        initial=len(shards) - len(todo),
        unit="shard",
        desc="detector frames",
        disable=not progress,
    )
    if workers <= 1 or len(todo) <= 1:
        for k in todo:
            _build_shards(out_dir, spec, [k])
            bar.update(1)
    else:
        import multiprocessing as mp

        jobs = [(Path(out_dir), spec, [k]) for k in todo]
        with mp.get_context("spawn").Pool(min(workers, len(todo))) as pool:
            for n in pool.imap_unordered(_worker, jobs):
                bar.update(n)
    bar.close()
    return paths


def load_spec(data_dir: Path) -> DatasetSpec:
    """The DatasetSpec recorded in DIR/dataset.json."""
    path = Path(data_dir) / DATASET_FILE
    try:
        raw = json.loads(path.read_text())
        raw["house_seeds"] = tuple(raw["house_seeds"])
        raw["labels"] = tuple(raw["labels"])
        raw["look_weights"] = tuple((str(c), float(w)) for c, w in raw.get("look_weights", ()))
        return DatasetSpec(**raw)
    except (OSError, json.JSONDecodeError, KeyError, TypeError) as exc:
        raise DatasetError(f"{path}: not a detector data set: {exc}") from exc


def load_frames(data_dir: Path) -> dict[str, np.ndarray]:
    """Every complete shard of DIR concatenated (missing shards are skipped)."""
    spec = load_spec(data_dir)
    parts = []
    for k in range(len(spec.shards())):
        p = shard_path(data_dir, k)
        if p.is_file():
            try:
                with np.load(p) as z:
                    parts.append({key: z[key] for key in z.files})
            except (OSError, ValueError) as exc:
                raise DatasetError(f"{p}: unreadable shard: {exc}") from exc
    if not parts:
        raise DatasetError(f"{data_dir}: no shards yet (run objnav-bench build-detector-data)")
    return {key: np.concatenate([p[key] for p in parts]) for key in parts[0]}
