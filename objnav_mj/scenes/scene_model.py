"""Compiling a scene file: the one place a scene MJCF becomes a MuJoCo model, so every reader
(validation, derived metadata, drawings) reports a broken file the same way."""

from __future__ import annotations

from pathlib import Path

from objnav_mj.mj import mujoco
from objnav_mj.scenes.metadata import SceneFileError
from objnav_mj.scenes.mjcf_files import check_compiled_limits, check_mjcf_limits


def load_model(xml_path: Path) -> mujoco.MjModel:
    """Compile a scene MJCF, turning MuJoCo's parse errors into SceneFileError naming the file."""
    xml_path = Path(xml_path)
    if not xml_path.is_file():
        raise SceneFileError(f"{xml_path}: scene file not found")
    check_mjcf_limits(xml_path)  # declared sizes and named files, before MuJoCo allocates
    try:
        model = mujoco.MjModel.from_xml_path(str(xml_path))
    except ValueError as exc:
        msg = " ".join(str(exc).split()) or "unknown error"
        raise SceneFileError(
            f"{xml_path}: cannot load MJCF (truncated or corrupt?): {msg}"
        ) from exc
    check_compiled_limits(xml_path, model.ngeom, model.nhfielddata, model.ntexdata)
    return model
