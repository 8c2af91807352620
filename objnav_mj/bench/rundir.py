"""The run directory's `config.yaml`: written once, checked on every resume.

It holds the resolved configuration, the episode file's sha256 (the data the numbers are about)
and software versions. A later run on the same directory must have the same configuration
(execution fields such as `workers` excepted) and the same episode file, or it is refused, so a
directory never mixes results of two setups. Version differences are only logged.

While a run writes to a directory it holds an exclusive lock on `DIR/.lock` (`flock`, released
by the kernel when the process dies, so a killed run never leaves a stale lock): a second run
on the same directory is refused with a one-line message instead of appending duplicates.
"""

from __future__ import annotations

import fcntl
import hashlib
import logging
import os
import platform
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
    resolved_dict,
)
from objnav_mj.bench.records import atomic_write
from objnav_mj.episodes.splits import resolve_scene_path, sha256_file
from objnav_mj.errors import ObjnavError, format_validation_error

log = logging.getLogger(__name__)

CONFIG_FILE = "config.yaml"
PRIVILEGED_KEY = "privileged"
"""Top-level key of config.yaml, true for a run whose agent read ground truth."""
LOCK_FILE = ".lock"
_IGNORED_IN_EMPTY = frozenset({".gitkeep", LOCK_FILE})
_HELD: dict[Path, int] = {}
"""Run directories this process has locked -> the lock file's descriptor."""
_PACKAGES = ("objnav-mj", "mujoco", "numpy", "scipy", "pydantic", "opencv-python-headless")


class RunDirError(ObjnavError, ValueError):
    """The output directory belongs to a different configuration or is unreadable."""


def _git_commit() -> str:
    """HEAD of the source checkout, '+dirty' when objnav_mj/ has local changes; 'unknown'."""
    import subprocess

    from objnav_mj.paths import PACKAGE_DIR

    repo = PACKAGE_DIR.parent
    try:
        head = subprocess.run(
            ["git", "-C", str(repo), "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            timeout=5,
            check=True,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(repo), "status", "--porcelain", "--", "objnav_mj"],
            capture_output=True,
            text=True,
            timeout=5,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return head + ("+dirty" if dirty else "")


def software_versions() -> dict[str, str]:
    """Versions of Python, the packages that shape results, and the scene generator."""
    out = {"python": platform.python_version()}
    for name in _PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    out["git_commit"] = _git_commit()
    try:
        from objnav_mj.scenes.version import GENERATOR_VERSION

        out["scene_generator"] = str(GENERATOR_VERSION)
    except ImportError:
        out["scene_generator"] = "unknown"
    return out


def _display_path(path: Path) -> str:
    """Path relative to the repository root when inside it (committed results stay portable)."""
    from objnav_mj.paths import data_root

    try:
        return str(Path(path).resolve().relative_to(data_root().resolve()))
    except ValueError:
        return str(path)


def scenes_sha256(scenes_root: Path, scene_ids: list[str]) -> str:
    """One digest over the MJCF and metadata files of the scenes a run uses (sorted ids)."""
    from objnav_mj.scenes.metadata import metadata_path_for

    h = hashlib.sha256()
    for scene_id in sorted(set(scene_ids)):
        xml = resolve_scene_path(Path(scenes_root), scene_id)
        h.update(scene_id.encode() + b"\0" + sha256_file(xml).encode())
        meta = metadata_path_for(xml)
        if meta.exists():
            h.update(sha256_file(meta).encode())
    return h.hexdigest()


def detector_sha256(config: RunConfig) -> str | None:
    """Digest of the learned detector's model and card when the agent uses it (None else):
    retrained weights under the same configuration must not resume an older run."""
    if config.oracle or config.agent_factory is not None or config.agent.detector.kind != "learned":
        return None
    from objnav_mj.agent.learned_detector import card_path_for, model_file

    model = model_file(config.agent.detector.model_path)
    h = hashlib.sha256()
    for path in (model, card_path_for(model)):
        if path.is_file():
            h.update(path.name.encode() + b"\0" + sha256_file(path).encode())
    return h.hexdigest()


def config_document(
    config: RunConfig, episodes_file: Path, scenes_digest: str | None = None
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
    doc = {
        "config": resolved_dict(config),
        "sensors": config.sim.agent_sensors(),
        "data": data,
        "software": software_versions(),
        "created_utc": datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
    }
    if config.privileged:  # only then: the documents of agents stay as they were
        doc[PRIVILEGED_KEY] = True
    return doc


def is_privileged(doc: dict[str, Any]) -> bool:
    """Whether a run's config.yaml marks it privileged (its agent read ground truth)."""
    return bool(doc.get(PRIVILEGED_KEY, False))


def read_config_document(run_dir: Path) -> dict[str, Any]:
    """Parsed config.yaml of a run directory."""
    path = Path(run_dir) / CONFIG_FILE
    try:
        doc = yaml.safe_load(path.read_text())
    except OSError as exc:
        raise RunDirError(f"{path}: cannot read: {exc.strerror}") from None
    except UnicodeDecodeError:
        raise RunDirError(f"{path}: not a text file (not UTF-8)") from None
    except yaml.YAMLError as exc:
        raise RunDirError(f"{path}: not valid YAML: {str(exc).splitlines()[0]}") from None
    if not isinstance(doc, dict) or "config" not in doc:
        raise RunDirError(f"{path}: not an objnav-bench run config (no 'config' section)")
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
    run_dir: Path, config: RunConfig, episodes_file: Path, scenes_digest: str | None = None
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
    old_sw = doc.get("software", {})
    now = software_versions()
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
    try:
        fd = os.open(run_dir / LOCK_FILE, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o666)
    except OSError as exc:
        raise RunDirError(f"{run_dir}: cannot create {LOCK_FILE}: {exc.strerror}") from None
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
    run_dir: Path, config: RunConfig, episodes_file: Path, scenes_digest: str | None = None
) -> bool:
    """Lock the directory, then create config.yaml or check the existing one; True when
    resuming. The lock stays held (see `release_run_dir`); on any refusal it is released."""
    run_dir = Path(run_dir)
    path = run_dir / CONFIG_FILE
    if not path.exists() and run_dir.is_dir():
        if any(p.name not in _IGNORED_IN_EMPTY for p in run_dir.iterdir()):
            raise RunDirError(f"{run_dir} is not empty and has no {CONFIG_FILE}; use another --out")
    _make_dir(run_dir)
    lock_run_dir(run_dir)
    try:
        if path.exists():  # also when another run created it while we waited for the lock
            check_compatible(run_dir, config, episodes_file, scenes_digest)
            return True
        text = yaml.safe_dump(
            config_document(config, episodes_file, scenes_digest), sort_keys=False
        )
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
    "load_run_config",
    "lock_run_dir",
    "prepare_run_dir",
    "release_run_dir",
    "software_versions",
]
