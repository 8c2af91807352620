"""The run directory's `config.yaml`: written once, checked on every resume.

It holds the resolved configuration, the episode file's sha256 (the data the numbers are about)
and software versions. A later run on the same directory must have the same configuration
(execution fields such as `workers` excepted) and the same episode file, or it is refused, so a
directory never mixes results of two setups. Version differences are only logged.

While a run writes to a directory it holds an exclusive lock on `DIR/.lock` (`flock`, released
by the kernel when the process dies, so a killed run never leaves a stale lock): a second run
on the same directory is refused with a one-line message instead of appending duplicates.

Nothing in a run directory is followed out of it: `config.yaml`, `episodes.jsonl`, `.lock`,
`steps/`, `report/` and `viz/` must be what they claim (a regular file or a real directory, never
a symlink), checked before anything is written; config.yaml is read through the same bounded
YAML loader as `--config`.
"""

from __future__ import annotations

import fcntl
import hashlib
import logging
import os
import platform
from collections.abc import Iterable
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from objnav_mj.bench.config import (
    ConfigError,
    RunConfig,
    diff_dicts,
    identity_dict,
    load_yaml_mapping,
    resolved_dict,
)
from objnav_mj.bench.records import RECORDS_FILE, STEPS_DIR, atomic_write
from objnav_mj.episodes.splits import resolve_scene_path, sha256_file
from objnav_mj.errors import ObjnavError, format_validation_error
from objnav_mj.safe_io import file_kind, lstat_kind, open_regular

log = logging.getLogger(__name__)

CONFIG_FILE = "config.yaml"
PRIVILEGED_KEY = "privileged"
"""Top-level key of config.yaml, true for a run whose agent read ground truth."""
LOCK_FILE = ".lock"
REPORT_DIR = "report"
VIZ_DIR = "viz"
_IGNORED_IN_EMPTY = frozenset({".gitkeep", LOCK_FILE})
_ENTRIES: dict[str, str] = {
    CONFIG_FILE: "file",
    LOCK_FILE: "file",
    RECORDS_FILE: "file",
    STEPS_DIR: "dir",
    REPORT_DIR: "dir",
    VIZ_DIR: "dir",
}
"""What each name a run writes in its directory must be when present."""
_HELD: dict[Path, int] = {}
"""Run directories this process has locked -> the lock file's descriptor."""
_PACKAGES = ("objnav-mj", "mujoco", "numpy", "scipy", "pydantic", "opencv-python-headless")


class RunDirError(ObjnavError, ValueError):
    """The output directory belongs to a different configuration or is unreadable."""


def _git_commit(repo: Path | None = None) -> str:
    """HEAD of the source checkout, '+dirty' when objnav_mj/ has local changes; 'unknown'.
    Read-only: `--no-optional-locks` keeps `status` from taking `.git/index.lock` to refresh
    the index, so a run never collides with git commands in the same checkout."""
    import subprocess

    from objnav_mj.paths import PACKAGE_DIR

    repo = PACKAGE_DIR.parent if repo is None else repo
    try:
        head = subprocess.run(
            ["git", "-C", str(repo), "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            timeout=5,
            check=True,
        ).stdout.strip()
        dirty = subprocess.run(
            [
                "git",
                "--no-optional-locks",
                "-C",
                str(repo),
                "status",
                "--porcelain",
                "--",
                "objnav_mj",
            ],
            capture_output=True,
            text=True,
            timeout=5,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return head + ("+dirty" if dirty else "")


def software_versions(scene_generator: str = "unknown") -> dict[str, str]:
    """Versions of Python, the packages that shape results, and the scene generator that
    made the run's houses (`scene_generator_version`)."""
    out = {"python": platform.python_version()}
    for name in _PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    out["git_commit"] = _git_commit()
    out["scene_generator"] = scene_generator
    return out


def scene_generator_version(
    episodes_file: Path, scenes_root: Path | None = None, scene_ids: Iterable[str] = ()
) -> str:
    """Which scene generator made a run's houses: the split manifest's
    `scene_generator_version` (episodes/<name>.manifest.json beside the episode file), else
    the `generator_version` of the scenes' metadata (sorted, comma-joined), else 'unknown'."""
    import json

    from objnav_mj.bench.config import episodes_label

    episodes_file = Path(episodes_file)
    manifest = episodes_file.with_name(f"{episodes_label(episodes_file)}.manifest.json")
    try:
        version = json.loads(manifest.read_text()).get("scene_generator_version")
    except (OSError, ValueError, AttributeError):
        version = None
    if version:
        return str(version)
    if scenes_root is None:
        return "unknown"
    from objnav_mj.scenes.derive import scene_metadata

    versions = set()
    for scene_id in sorted(set(scene_ids)):
        try:
            meta = scene_metadata(resolve_scene_path(Path(scenes_root), scene_id))
        except ObjnavError:
            continue
        versions.add(meta.generator_version or "unknown")
    return ", ".join(sorted(versions)) or "unknown"


def _display_path(path: Path) -> str:
    """Path relative to the repository root when inside it (committed results stay portable)."""
    from objnav_mj.paths import data_root

    try:
        return str(Path(path).resolve().relative_to(data_root().resolve()))
    except ValueError:
        return str(path)


def scenes_sha256(scenes_root: Path, scene_ids: list[str]) -> str:
    """One digest over the files of the scenes a run uses (sorted ids): each MJCF, its
    metadata sidecar, and every file the MJCF pulls in (includes, meshes, textures, height
    fields), each of those named by its path relative to the MJCF's directory."""
    from objnav_mj.scenes.metadata import metadata_path_for
    from objnav_mj.scenes.mjcf_files import mjcf_files

    h = hashlib.sha256()
    for scene_id in sorted(set(scene_ids)):
        xml = resolve_scene_path(Path(scenes_root), scene_id)
        h.update(scene_id.encode() + b"\0" + sha256_file(xml).encode())
        meta = metadata_path_for(xml)
        if meta.exists():
            h.update(sha256_file(meta).encode())
        for dep in mjcf_files(xml):
            digest = sha256_file(dep) if dep.exists() else "missing"
            h.update(b"\0" + os.path.relpath(dep, xml.parent).encode() + b"\0" + digest.encode())
    return h.hexdigest()


def detector_sha256(config: RunConfig) -> str | None:
    """Digest of the learned detector's model and card when the agent uses it (None else):
    retrained weights under the same configuration must not resume an older run."""
    if config.oracle or config.agent_factory is not None or config.agent.detector.kind != "learned":
        return None
    from objnav_mj.agent.learned_detector import model_file

    return _model_digest(model_file(config.agent.detector.model_path))


def _model_digest(model: Path) -> str:
    """Digest of an ONNX model file and its card (the .json beside it), whichever exist."""
    from objnav_mj.onnx_session import card_path_for

    h = hashlib.sha256()
    for path in (model, card_path_for(model)):
        if path.is_file():
            h.update(path.name.encode() + b"\0" + sha256_file(path).encode())
    return h.hexdigest()


def frontier_prior_sha256(config: RunConfig) -> str | None:
    """Digest of the learned frontier prior's model and card when the agent ranks by it (None
    else): retrained weights under the same configuration must not resume an older run."""
    agent = config.agent
    if (
        config.oracle
        or config.agent_factory is not None
        or agent.variant != "full"
        or agent.exploration.frontier_prior != "learned"
    ):
        return None
    from objnav_mj.agent.frontier_prior import DEFAULT_MODEL

    path = agent.exploration.prior_model_path
    return _model_digest(DEFAULT_MODEL if path is None else Path(path))


def agent_source(config: RunConfig) -> dict[str, str] | None:
    """What identifies a custom agent's code (agent_api.factory_source), None for the
    built-in agents (their code is this package: `software.git_commit`)."""
    if config.agent_factory is None or config.oracle:
        return None
    from objnav_mj.bench.agent_api import factory_source

    return factory_source(config.agent_factory)


def _same_agent(old: dict[str, str] | None, new: dict[str, str] | None) -> bool:
    """Agent sources agree on everything but the file's shown path (a run from another cwd)."""

    def key(source: dict[str, str] | None) -> dict[str, str] | None:
        return None if source is None else {k: v for k, v in source.items() if k != "file"}

    return key(old) == key(new)


def config_document(
    config: RunConfig,
    episodes_file: Path,
    scenes_digest: str | None = None,
    scene_generator: str = "unknown",
) -> dict[str, Any]:
    """What config.yaml holds."""
    data = {
        "episodes_file": _display_path(episodes_file),
        "episodes_sha256": sha256_file(episodes_file),
    }
    if scenes_digest is not None:
        data["scenes_sha256"] = scenes_digest
    detector = detector_sha256(config)
    if detector is not None:
        data["detector_sha256"] = detector
    prior = frontier_prior_sha256(config)
    if prior is not None:
        data["frontier_prior_sha256"] = prior
    source = agent_source(config)
    if source is not None:
        data["agent_source"] = source
    doc = {
        "config": resolved_dict(config),
        "sensors": config.sim.agent_sensors(),
        "data": data,
        "software": software_versions(scene_generator),
        "created_utc": datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
    }
    if config.privileged:  # only then: the documents of agents stay as they were
        doc[PRIVILEGED_KEY] = True
    return doc


def is_privileged(doc: dict[str, Any]) -> bool:
    """Whether a run's config.yaml marks it privileged (its agent read ground truth)."""
    return bool(doc.get(PRIVILEGED_KEY, False))


_MAX_SCAN_DEPTH = 2
"""How deep below steps/, report/ and viz/ symlinks are looked for (report/run_files/x.png)."""


def _links_below(path: Path, depth: int) -> Path | None:
    """The first symlink inside the directory `path` (down to `depth` levels), else None."""
    with os.scandir(path) as entries:
        for entry in entries:
            if entry.is_symlink():
                return Path(entry.path)
            if depth > 1 and entry.is_dir(follow_symlinks=False):
                found = _links_below(Path(entry.path), depth - 1)
                if found is not None:
                    return found
    return None


def check_entries(run_dir: Path) -> None:
    """Refuse (RunDirError) a run directory whose own names are symlinks or of the wrong kind
    (`steps` a file, `episodes.jsonl` a FIFO, ...), or whose steps/, report/ or viz/ hold a
    symlink: nothing is read or written through them."""
    for name, want in _ENTRIES.items():
        kind = lstat_kind(Path(run_dir) / name)
        if kind == "symlink":
            raise RunDirError(
                f"{Path(run_dir) / name} is a symlink; a run directory's files are never "
                "followed out of it (use another --out)"
            )
        if kind not in (None, want):
            shown = "a directory" if want == "dir" else "a regular file"
            found = file_kind(os.lstat(Path(run_dir) / name).st_mode)
            raise RunDirError(f"{Path(run_dir) / name} is {found}, not {shown}; use another --out")
        link = _links_below(Path(run_dir) / name, _MAX_SCAN_DEPTH) if kind == "dir" else None
        if link is not None:
            raise RunDirError(
                f"{link} is a symlink; a run directory's files are never followed out of it "
                "(use another --out)"
            )


def read_config_document(run_dir: Path) -> dict[str, Any]:
    """Parsed config.yaml of a run directory (bounded like `--config`, never a symlink)."""
    path = Path(run_dir) / CONFIG_FILE
    check_entries(run_dir)
    doc = load_yaml_mapping(path, follow_symlinks=False)
    if not isinstance(doc.get("config"), dict):
        raise RunDirError(f"{path}: not an objnav-bench run config (no 'config' section)")
    for key in ("data", "software"):
        if not isinstance(doc.get(key, {}), dict):
            raise RunDirError(f"{path}: section {key!r} must be a mapping")
    return doc


def load_run_config(run_dir: Path) -> RunConfig:
    """The RunConfig a run directory was created with."""
    doc = read_config_document(run_dir)
    try:
        return RunConfig.model_validate(doc["config"])
    except ValidationError as exc:
        where = f"{Path(run_dir) / CONFIG_FILE}: invalid config: "
        raise RunDirError(format_validation_error(exc, where, "config key")) from None


def check_compatible(
    run_dir: Path,
    config: RunConfig,
    episodes_file: Path,
    scenes_digest: str | None = None,
    scene_generator: str = "unknown",
) -> None:
    """Refuse (RunDirError) a directory made with another configuration or data files."""
    doc = read_config_document(run_dir)
    path = Path(run_dir) / CONFIG_FILE
    try:
        old = identity_dict(RunConfig.model_validate(doc["config"]))
    except Exception:
        old = {k: v for k, v in doc["config"].items()}
    new = identity_dict(config)
    changed = diff_dicts(old, new)
    if changed:
        shown = ", ".join(changed[:5]) + (
            f" (+{len(changed) - 5} more)" if len(changed) > 5 else ""
        )
        raise RunDirError(
            f"{run_dir} holds a run with a different configuration ({shown} differ, see {path}); "
            "use another --out or the same settings"
        )
    old_sha = doc.get("data", {}).get("episodes_sha256")
    if old_sha and old_sha != sha256_file(episodes_file):
        old_file = doc.get("data", {}).get("episodes_file")
        if old_file and old_file != _display_path(episodes_file):
            raise RunDirError(
                f"{run_dir} holds a run on the episode file {old_file}, not {episodes_file}; "
                "use another --out"
            )
        raise RunDirError(
            f"{episodes_file} changed since {run_dir} was run on it (sha256 differs from "
            f"{path}); use another --out"
        )
    old_scenes = doc.get("data", {}).get("scenes_sha256")
    if old_scenes and scenes_digest and old_scenes != scenes_digest:
        raise RunDirError(
            f"{run_dir} was run on different scene files (scenes sha256 differs from "
            f"{path}); use another --out"
        )
    old_detector = doc.get("data", {}).get("detector_sha256")
    new_detector = detector_sha256(config)
    if old_detector != new_detector and (old_detector or new_detector):
        why = "differs from" if old_detector else "is not recorded in"
        raise RunDirError(
            f"{run_dir} may hold results of another learned-detector model (detector sha256 "
            f"{why} {path}); use another --out"
        )
    old_prior = doc.get("data", {}).get("frontier_prior_sha256")
    new_prior = frontier_prior_sha256(config)
    if old_prior != new_prior:
        why = (
            "another frontier prior model (frontier prior sha256 differs from"
            if old_prior and new_prior
            else "another frontier ranking (the learned frontier prior is on in one and off in"
        )
        raise RunDirError(f"{run_dir} may hold results of {why} {path}); use another --out")
    old_agent = doc.get("data", {}).get("agent_source")
    new_agent = agent_source(config)
    if not _same_agent(old_agent, new_agent):
        was = "is not recorded in" if old_agent is None else "differs from"
        now = ", ".join(f"{k} {v}" for k, v in (new_agent or {}).items())
        raise RunDirError(
            f"{run_dir} holds results of another version of agent {config.agent_factory!r} "
            f"(its source, now {now}, {was} {path}); use another --out to run the changed "
            "agent, or restore the old code to resume"
        )
    old_sw = doc.get("software", {})
    now = software_versions(scene_generator)
    for key, value in now.items():
        if old_sw.get(key) not in (None, value):
            log.warning("%s: %s was %s, now %s", path, key, old_sw.get(key), value)


def lock_run_dir(run_dir: Path) -> None:
    """Hold DIR/.lock exclusively until `release_run_dir` or this process ends; RunDirError
    when another process holds it (a run is writing there)."""
    run_dir = Path(run_dir)
    key = run_dir.resolve()
    if key in _HELD:
        return
    fd = open_regular(run_dir / LOCK_FILE, RunDirError, "lock file", False, os.O_RDWR | os.O_CREAT)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        os.close(fd)
        raise RunDirError(
            f"{run_dir} is in use by another run (it holds {run_dir / LOCK_FILE}); wait for it "
            "to finish or use another --out"
        ) from None
    _HELD[key] = fd


def release_run_dir(run_dir: Path) -> None:
    """Release the lock taken by `lock_run_dir` (no-op when not held)."""
    fd = _HELD.pop(Path(run_dir).resolve(), None)
    if fd is not None:
        os.close(fd)  # closing the descriptor drops the flock


def _make_dir(run_dir: Path) -> None:
    """mkdir -p with a one-line RunDirError (a file in the way, /proc, read-only, ...)."""
    if run_dir.exists() and not run_dir.is_dir():
        raise RunDirError(f"--out {run_dir} exists and is not a directory; use another --out")
    try:
        run_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise RunDirError(
            f"cannot create run directory {run_dir}: {exc.strerror or type(exc).__name__}"
        ) from None


def prepare_run_dir(
    run_dir: Path,
    config: RunConfig,
    episodes_file: Path,
    scenes_digest: str | None = None,
    scene_generator: str = "unknown",
) -> bool:
    """Lock the directory, then create config.yaml or check the existing one; True when
    resuming. The lock stays held (see `release_run_dir`); on any refusal it is released."""
    run_dir = Path(run_dir)
    path = run_dir / CONFIG_FILE
    if run_dir.is_dir():
        check_entries(run_dir)
    if lstat_kind(path) is None and run_dir.is_dir():
        if any(
            p.name not in _IGNORED_IN_EMPTY or lstat_kind(p) != "file" for p in run_dir.iterdir()
        ):
            raise RunDirError(f"{run_dir} is not empty and has no {CONFIG_FILE}; use another --out")
    _make_dir(run_dir)
    lock_run_dir(run_dir)
    try:
        check_entries(run_dir)  # again under the lock: another process may have planted a link
        if lstat_kind(path) is not None:  # also when another run created it meanwhile
            check_compatible(run_dir, config, episodes_file, scenes_digest, scene_generator)
            return True
        document = config_document(config, episodes_file, scenes_digest, scene_generator)
        text = yaml.safe_dump(document, sort_keys=False)
        try:
            atomic_write(path, lambda fh: fh.write(text.encode()))
        except OSError as exc:
            raise RunDirError(f"{path}: cannot write: {exc.strerror}") from None
        return False
    except BaseException:
        release_run_dir(run_dir)
        raise


__all__ = [
    "CONFIG_FILE",
    "ConfigError",
    "RunDirError",
    "check_compatible",
    "check_entries",
    "load_run_config",
    "lock_run_dir",
    "prepare_run_dir",
    "release_run_dir",
    "scene_generator_version",
    "software_versions",
]
