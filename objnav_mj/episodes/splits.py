"""Frozen splits: specs (data/splits.yaml), regeneration, manifests with sha256 sums.

A split NAME is `scenes/NAME/house_<seed>.xml|json` (+ assets), `episodes/NAME.json.gz` and
`episodes/NAME.manifest.json` under the data root. The manifest records the scene and episode
generator versions, the seeds and the sha256 of every file; `verify_split` recomputes them.

Two storage modes: `committed` splits keep their scene files in git; `materialise` splits keep
only the manifest and the episode file, and the houses are regenerated from their seeds on
first use (`materialise_scene`), each file checked against the manifest's sha256 before use.
The v1 splits were renamed `<name>` -> `<name>_v1` with byte-identical files, so their episode
files still name scenes `<name>/house_<seed>.xml`; `resolve_scene_path` maps those ids.
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

from objnav_mj.episodes.version import EPISODE_GENERATOR_VERSIONS
from objnav_mj.errors import ObjnavError, format_validation_error, short_repr
from objnav_mj.safe_io import open_regular, parse_json, read_regular
from objnav_mj.seeding import parse_seeds

MANIFEST_VERSION = 1


class SplitError(ObjnavError, ValueError):
    """Unknown split, bad spec, or a split whose files differ from its manifest."""


class SplitSpec(BaseModel):
    """How a split is generated."""

    model_config = ConfigDict(extra="forbid")

    scene_seeds: str
    episodes_per_scene: int
    episode_seed: int
    frozen: bool = True
    scene_generator: Literal[1, 2, 3] = 1
    episode_sampler: Literal[1, 2, 3] = 1
    scenes: Literal["committed", "materialise"] = "committed"
    scene_ids_dir: str | None = None

    def seeds(self) -> list[int]:
        """Seeds from a spec like '1000-1009' or '1,5,7-9'."""
        return parse_seeds(self.scene_seeds)


def load_specs(path: Path | None = None) -> dict[str, SplitSpec]:
    """All split specs, from the packaged splits.yaml unless a path is given."""
    if path is None:
        text = resources.files("objnav_mj.episodes").joinpath("data/splits.yaml").read_text()
        where = "objnav_mj/episodes/data/splits.yaml"
    else:
        text, where = Path(path).read_text(), str(path)
    raw = yaml.safe_load(text) or {}
    specs = {}
    for name, body in (raw.get("splits") or {}).items():
        try:
            specs[name] = SplitSpec.model_validate(body)
        except ValidationError as exc:
            raise SplitError(format_validation_error(exc, f"{where}: split {name!r}: ")) from exc
    seen: dict[int, str] = {}
    for name, spec in specs.items():
        for s in spec.seeds():
            if s in seen:
                raise SplitError(f"{where}: seed {s} is in both {seen[s]!r} and {name!r}")
            seen[s] = name
    return specs


def get_spec(name: str) -> SplitSpec:
    """The spec of one split; SplitError lists the known names."""
    specs = load_specs()
    if name not in specs:
        raise SplitError(f"unknown split {short_repr(name)}; known: {', '.join(sorted(specs))}")
    return specs[name]


@cache
def _packaged_specs() -> dict[str, SplitSpec]:
    return load_specs()


def scene_ids_dir(name: str, spec: SplitSpec | None = None) -> str:
    """The directory name a split's episode file uses in its scene ids (its own name for v2)."""
    spec = spec or get_spec(name)
    return spec.scene_ids_dir or name


def resolve_scene_path(scenes_root: Path, scene_id: str) -> Path:
    """The scene file an episode's `scene_id` names under `scenes_root`.

    A path that exists wins. Otherwise a v1 id (`mini/house_9000.xml`) maps to its renamed
    directory (`mini_v1/`), and a house of a `materialise` split is generated and checked
    against the manifest first. Anything else returns the plain path (callers report it).
    """
    from objnav_mj.episodes.schema import scene_path  # refuses ids that leave the root

    scenes_root = Path(scenes_root)
    direct = scene_path(scenes_root, scene_id)
    if direct.is_file():
        return direct
    head, _, rest = scene_id.partition("/")
    specs = _packaged_specs()
    for name, spec in specs.items():
        if spec.scene_ids_dir == head and rest:
            renamed = scene_path(scenes_root, f"{name}/{rest}")
            if renamed.is_file():
                return renamed
    spec = specs.get(head)
    if spec is not None and spec.scenes == "materialise" and rest:
        root = scenes_root.parent
        if manifest_path(root, head).is_file():
            materialise_scene(head, root, rest)
    return direct


def _write_house(seed: int, out_dir: Path, generator: int) -> Path:
    """Write one house with the split's scene generator version."""
    from objnav_mj.scenes.generate import write_house

    return write_house(seed, out_dir, generator_version=generator)


def _scene_seed(rel: str) -> int:
    stem = Path(rel).stem
    if not stem.startswith("house_") or not stem[6:].isdigit():
        raise SplitError(f"cannot tell the seed of scene file {short_repr(rel)}")
    return int(stem[6:])


def materialise_scene(name: str, root: Path, rel: str, spec: SplitSpec | None = None) -> None:
    """Generate the house behind `scenes/<name>/<rel>` and check its files against the manifest.

    Files are written to a temporary directory and moved into place only when every sha256
    matches, so parallel workers and interrupted runs never leave a wrong file behind.
    """
    root = Path(root)
    manifest = read_manifest(root, name)
    seed = _scene_seed(rel)
    listed = {
        k: v
        for k, v in manifest["files"].items()
        if k.split("/")[:2] == ["scenes", name]
        and k.count("/") == 2
        and Path(k).stem == f"house_{seed}"
    }
    if not listed:
        raise SplitError(f"{manifest_path(root, name)}: no scene house_{seed} in split {name!r}")
    dest = root / "scenes" / name
    dest.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=dest.parent, prefix=f".materialise-{name}-") as tmp:
        _write_house(seed, Path(tmp), (spec or get_spec(name)).scene_generator)
        for key, digest in sorted(listed.items()):
            made = Path(tmp) / Path(key).name
            if not made.is_file() or sha256_file(made) != digest:
                raise SplitError(
                    f"{key}: the scene generator's output differs from the manifest (generator "
                    f"{manifest.get('scene_generator_version')!r} froze it); check out the "
                    f"commit that froze split {name!r}"
                )
        for key in listed:
            os.replace(Path(tmp) / Path(key).name, root / key)


def materialise_split(name: str, root: Path, spec: SplitSpec | None = None) -> int:
    """Materialise every missing house of a `materialise` split; returns how many were made."""
    root = Path(root)
    manifest = read_manifest(root, name)
    made = 0
    for key in sorted(manifest["files"]):
        if (
            key.startswith(f"scenes/{name}/")
            and key.endswith(".xml")
            and not (root / key).is_file()
        ):
            materialise_scene(name, root, key[len(f"scenes/{name}/") :], spec)
            made += 1
    return made


def sha256_file(path: Path) -> str:
    """Hex sha256 of a regular file's bytes (streamed by hashlib.file_digest; a FIFO or device
    is refused, never waited on)."""
    fd = open_regular(Path(path), SplitError)
    with os.fdopen(fd, "rb") as f:
        return hashlib.file_digest(f, "sha256").hexdigest()


def manifest_path(root: Path, name: str) -> Path:
    """episodes/<name>.manifest.json under root."""
    return Path(root) / "episodes" / f"{name}.manifest.json"


MAX_MANIFEST_BYTES = 16 * 1024 * 1024
"""Largest manifest read (the largest shipped one is a few kB)."""


def read_manifest(root: Path, name: str) -> dict[str, Any]:
    """A split's manifest, bounded and checked: `files` maps relative paths of plain names
    (checked like episode ids: no `..`, no separator tricks, no hidden component) to sha256
    sums, so no key can name a file outside the data root."""
    from objnav_mj.episodes.schema import is_plain_name

    path = manifest_path(root, name)
    doc = parse_json(
        read_regular(path, MAX_MANIFEST_BYTES, SplitError, "manifest"), path, SplitError, "manifest"
    )
    files = doc.get("files") if isinstance(doc, dict) else None
    if not isinstance(files, dict):
        raise SplitError(f"{path}: field 'files' must be an object of path -> sha256")
    for key, digest in files.items():
        if not all(is_plain_name(part) for part in key.split("/")):
            raise SplitError(
                f"{path}: files key {short_repr(key)} is not a relative path of plain names "
                "under the data root"
            )
        if not (isinstance(digest, str) and len(digest) == 64):
            raise SplitError(f"{path}: files[{short_repr(key)}] is not a sha256 hex digest")
    return doc


def split_files(root: Path, name: str) -> list[Path]:
    """Every file that belongs to a split (scene dir recursively, episode file), sorted."""
    root = Path(root)
    files = sorted(p for p in (root / "scenes" / name).rglob("*") if p.is_file())
    ep = root / "episodes" / f"{name}.json.gz"
    if ep.is_file():
        files.append(ep)
    return files


def build_split(
    name: str, root: Path, spec: SplitSpec | None = None, workers: int = 1
) -> dict[str, Any]:
    """Regenerate a split's scenes and episodes under root and write its manifest
    (`workers` processes sample the houses' episodes in parallel; the bytes do not change).

    Everything is built in a temporary directory beside the split's and swapped in at the end,
    under a lock: an interrupted freeze leaves the previous split whole, a house materialised
    into the old directory meanwhile cannot leak into the new split, and a second freeze of
    the same split at once is refused.
    """
    from objnav_mj.episodes.sampling import generate_episodes_for_dir
    from objnav_mj.episodes.schema import save_episodes
    from objnav_mj.scenes.version import GENERATOR_VERSIONS

    spec = spec or get_spec(name)
    root = Path(root)
    scene_dir = root / "scenes" / name
    ep_path = root / "episodes" / f"{name}.json.gz"
    scene_dir.parent.mkdir(parents=True, exist_ok=True)
    ep_path.parent.mkdir(parents=True, exist_ok=True)
    with _freeze_lock(root, name):
        tmp = Path(tempfile.mkdtemp(dir=scene_dir.parent, prefix=f".freeze-{name}-"))
        tmp_ep = ep_path.with_name(f".{tmp.name}.json.gz")
        try:
            for seed in spec.seeds():
                _write_house(seed, tmp, spec.scene_generator)
            episodes = generate_episodes_for_dir(
                tmp,
                spec.episodes_per_scene,
                spec.episode_seed,
                scenes_root=root / "scenes",
                sampler=spec.episode_sampler,
                scene_id_dir=scene_ids_dir(name, spec),
                workers=workers,
            )
            version = EPISODE_GENERATOR_VERSIONS[spec.episode_sampler]
            save_episodes(episodes, tmp_ep, extra={"episode_generator_version": version})
            files = {
                f"scenes/{name}/{p.relative_to(tmp).as_posix()}": sha256_file(p)
                for p in sorted(tmp.rglob("*"))
                if p.is_file()
            }
            files[ep_path.relative_to(root).as_posix()] = sha256_file(tmp_ep)
            manifest = {
                "manifest_version": MANIFEST_VERSION,
                "split": name,
                "scene_generator_version": GENERATOR_VERSIONS[spec.scene_generator],
                "episode_generator_version": version,
                "scene_seeds": spec.seeds(),
                "episode_seed": spec.episode_seed,
                "episodes_per_scene": spec.episodes_per_scene,
                "num_scenes": len(spec.seeds()),
                "num_episodes": len(episodes),
                "files": dict(sorted(files.items())),
            }
            old = scene_dir.with_name(f"{tmp.name}-old")
            if scene_dir.exists():
                os.replace(scene_dir, old)
            os.replace(tmp, scene_dir)
            os.replace(tmp_ep, ep_path)
            path = manifest_path(root, name)
            tmp_manifest = path.with_name(f".{path.name}.tmp")
            tmp_manifest.write_text(json.dumps(manifest, indent=1, sort_keys=True) + "\n")
            os.replace(tmp_manifest, path)
            shutil.rmtree(old, ignore_errors=True)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
            tmp_ep.unlink(missing_ok=True)
    return manifest


@contextmanager
def _freeze_lock(root: Path, name: str) -> Iterator[None]:
    """An exclusive lock on one split's freeze (a lock file under episodes/)."""
    lock = Path(root) / "episodes" / f".{name}.freeze.lock"
    with open(lock, "w") as f:
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise SplitError(
                f"{lock}: another freeze-split of {name!r} is running under this root"
            ) from None
        try:
            yield
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def verify_split_files(name: str, root: Path, materialise: bool = True) -> list[str]:
    """Differences between a split's files and its manifest (empty list: all match).

    A `materialise` split first generates its missing houses (a fresh clone has none), unless
    `materialise` is False; a house the generator cannot reproduce is reported as a difference.
    """
    root = Path(root)
    specs = _packaged_specs()
    if materialise and name in specs and specs[name].scenes == "materialise":
        try:
            if manifest_path(root, name).is_file():
                materialise_split(name, root)
        except SplitError as exc:
            return [str(exc)]
    return _compare_with_manifest(name, root)


def stale_generators(name: str, manifest: dict[str, Any]) -> list[str]:
    """The generator versions a packaged split's manifest records that this code no longer
    makes: its files still match the manifest, but a freeze today would give other bytes (an
    on-demand `train` frozen before an upgrade, say). Empty for splits without a packaged
    spec."""
    from objnav_mj.scenes.version import GENERATOR_VERSIONS

    spec = _packaged_specs().get(name)
    if spec is None:
        return []
    current = {
        "scene_generator_version": GENERATOR_VERSIONS[spec.scene_generator],
        "episode_generator_version": EPISODE_GENERATOR_VERSIONS[spec.episode_sampler],
    }
    return [
        f"{key}: frozen with {manifest.get(key)!r}, this code makes {version!r} "
        f"(objnav-bench freeze-split {name} regenerates it)"
        for key, version in current.items()
        if manifest.get(key) != version
    ]


def _compare_with_manifest(name: str, root: Path) -> list[str]:
    mpath = manifest_path(root, name)
    try:
        manifest = read_manifest(root, name)
    except SplitError as exc:
        return [str(exc)]
    listed: dict[str, str] = manifest.get("files", {})
    problems = [f"{mpath.name}: {p}" for p in stale_generators(name, manifest)]
    for rel, digest in sorted(listed.items()):
        p = root / rel
        if not p.is_file():
            problems.append(f"{rel}: missing")
        elif sha256_file(p) != digest:
            problems.append(f"{rel}: sha256 differs from the manifest")
    for p in split_files(root, name):
        rel = p.relative_to(root).as_posix()
        if rel not in listed:
            problems.append(f"{rel}: not in the manifest")
    return problems
