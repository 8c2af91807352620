"""Which files under a directory are scenes: every `*.xml`, subfolders included.

`objnav-bench validate DIR` and `generate episodes --scenes DIR` both list scenes here, so a
tree of scenes (one folder per house, per source, ...) is read the same way by both. Hidden
folders (`.git`, ...) are skipped, and so are MJCF fragments that another scene pulls in with
`<include file=...>` (they are parts of that scene, not scenes of their own).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from objnav_mj.scenes.metadata import SceneFileError


def _included_files(xml: Path) -> set[Path]:
    """Files a scene names in `<include file=...>` (resolved; unreadable XML names none)."""
    try:
        root = ET.parse(xml).getroot()
    except (ET.ParseError, OSError):
        return set()  # validation reports the broken file itself
    return {
        (xml.parent / inc.attrib["file"]).resolve()
        for inc in root.iter("include")
        if "file" in inc.attrib
    }


def find_scene_files(directory: Path) -> list[Path]:
    """Scene MJCF files under `directory` (recursively), sorted by their relative path;
    SceneFileError when it is not a directory or holds none."""
    directory = Path(directory)
    if not directory.is_dir():
        raise SceneFileError(f"{directory}: not a directory")
    found = [
        p
        for p in directory.rglob("*.xml")
        if p.is_file() and not any(part.startswith(".") for part in p.relative_to(directory).parts)
    ]
    included = set().union(*(_included_files(p) for p in found)) if found else set()
    scenes = sorted(
        (p for p in found if p.resolve() not in included),
        key=lambda p: p.relative_to(directory).as_posix(),
    )
    if not scenes:
        raise SceneFileError(
            f"{directory}: no scene .xml files (subfolders searched too); pass the folder "
            "that holds the scenes' MJCF files"
        )
    return scenes
