"""What a scene MJCF pulls in, and the size limits it must meet before MuJoCo compiles it.

A scene file is untrusted: `<include>`d files, meshes, height fields and textures are other
files it names, and a few numbers in it size allocations (a height field's `nrow` x `ncol`, a
texture's `width` x `height`, a `<replicate>` count). `check_mjcf_limits` reads the MJCF and its
includes as XML (each a regular file of bounded size) and refuses, with one line naming the file
and element, a scene whose declared sizes or referenced files exceed the caps below, before
MuJoCo allocates anything or a renderer sees the model. `mjcf_files` lists every file the scene
depends on, so the run's scene digest covers them all.

Paths follow MuJoCo's rules: an included file is relative to the main file's directory; mesh,
skin and height-field files to `compiler/@meshdir`, textures to `compiler/@texturedir` (both
default to `compiler/@assetdir`), themselves relative to the main file's directory unless
absolute.
"""

from __future__ import annotations

import os
import struct
import xml.etree.ElementTree as ET
from pathlib import Path

from objnav_mj.safe_io import open_regular, read_regular
from objnav_mj.scenes.metadata import SceneFileError

MAX_MJCF_BYTES = 64 * 1024 * 1024
"""Largest MJCF (or included) file read (generated houses are about 110 kB)."""
MAX_INCLUDES = 256
"""Most files one scene may include, nested includes counted."""
MAX_ASSET_BYTES = 256 * 1024 * 1024
"""Largest mesh, texture or height-field file a scene may name."""
MAX_GEOMS = 100_000
"""Most geoms in a scene (a generated house has about 600)."""
MAX_HFIELD_CELLS = 2048 * 2048
"""Most cells in one height field."""
MAX_TEXTURE_PIXELS = 4096 * 4096
"""Most pixels in one texture (all faces of a cube texture together)."""

_MESH_DIR_TAGS = ("mesh", "skin", "hfield")
_TEXTURE_FILE_ATTRS = ("file", "fileright", "fileleft", "fileup", "filedown", "filefront")
_TEXTURE_FILE_ATTRS += ("fileback",)
_PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _tag(elem: ET.Element) -> str:
    return str(elem.tag).lower()


def _parse(path: Path) -> ET.Element:
    """The root element of one MJCF file (regular, at most MAX_MJCF_BYTES)."""
    data = read_regular(path, MAX_MJCF_BYTES, SceneFileError, "scene file")
    try:
        return ET.fromstring(data)
    except ET.ParseError as exc:
        raise SceneFileError(f"{path}: not a valid MJCF (XML) file: {exc}") from None


def _documents(xml_path: Path) -> list[tuple[Path, ET.Element]]:
    """The main file and every file it includes (recursively), each parsed once."""
    base = xml_path.parent
    out: list[tuple[Path, ET.Element]] = []
    todo = [xml_path]
    seen: set[Path] = set()
    while todo:
        path = todo.pop(0)
        if path in seen:
            continue
        seen.add(path)
        if len(seen) > MAX_INCLUDES + 1:
            raise SceneFileError(f"{xml_path}: includes more than {MAX_INCLUDES} files")
        root = _parse(path)
        out.append((path, root))
        for elem in root.iter():
            if _tag(elem) == "include" and elem.get("file"):
                todo.append(_resolve(base, None, elem.get("file", "")))
    return out


def _resolve(base: Path, directory: str | None, name: str) -> Path:
    """MuJoCo's lookup: an absolute name as is, else under `directory` (itself under the main
    file's directory unless absolute)."""
    file = Path(name)
    if file.is_absolute():
        return file
    if directory:
        return (base / directory) / file
    return base / file


def _dirs(docs: list[tuple[Path, ET.Element]]) -> tuple[str | None, str | None]:
    """(meshdir, texturedir) from the `<compiler>` elements (the last setting wins)."""
    meshdir = texturedir = None
    for _, root in docs:
        for elem in root.iter():
            if _tag(elem) != "compiler":
                continue
            asset = elem.get("assetdir")
            meshdir = elem.get("meshdir", asset if asset is not None else meshdir)
            texturedir = elem.get("texturedir", asset if asset is not None else texturedir)
    return meshdir, texturedir


def _asset_refs(docs: list[tuple[Path, ET.Element]], base: Path) -> list[tuple[Path, str]]:
    """(file, element tag) for every asset file the documents name."""
    meshdir, texturedir = _dirs(docs)
    refs: list[tuple[Path, str]] = []
    for _, root in docs:
        for elem in root.iter():
            tag = _tag(elem)
            if tag in _MESH_DIR_TAGS and elem.get("file"):
                refs.append((_resolve(base, meshdir, elem.get("file", "")), tag))
            elif tag == "texture":
                for attr in _TEXTURE_FILE_ATTRS:
                    if elem.get(attr):
                        refs.append((_resolve(base, texturedir, elem.get(attr, "")), tag))
            elif tag == "model" and elem.get("file"):
                refs.append((_resolve(base, None, elem.get("file", "")), tag))
    return refs


def mjcf_files(xml_path: Path) -> list[Path]:
    """Every file other than `xml_path` the scene reads: includes, then asset files (in
    document order, without repeats). Files that do not exist are listed too."""
    xml_path = Path(xml_path)
    docs = _documents(xml_path)
    files = [p for p, _ in docs[1:]] + [p for p, _ in _asset_refs(docs, xml_path.parent)]
    return list(dict.fromkeys(files))


def _int(elem: ET.Element, attr: str, where: str) -> int:
    text = elem.get(attr, "0").strip() or "0"
    if len(text) > 12:
        raise SceneFileError(f"{where}: {attr}={text[:20]!r}... is too large")
    try:
        return int(float(text))
    except ValueError:
        raise SceneFileError(f"{where}: {attr}={text!r} is not a number") from None


def _image_size(path: Path, tag: str) -> tuple[int, int] | None:
    """(width, height) from a PNG header, (ncol, nrow) from a MuJoCo binary height field;
    None for other formats (their file size is still capped)."""
    fd = open_regular(path, SceneFileError, f"{tag} file")
    with os.fdopen(fd, "rb") as fh:
        size = os.fstat(fh.fileno()).st_size
        if size > MAX_ASSET_BYTES:
            raise SceneFileError(
                f"{path}: {tag} file is larger than {MAX_ASSET_BYTES} bytes; refusing it"
            )
        head = fh.read(24)
    if head.startswith(_PNG_MAGIC) and len(head) >= 24:
        width, height = struct.unpack(">II", head[16:24])
        return width, height
    if tag == "hfield" and path.suffix.lower() != ".png" and len(head) >= 8:
        nrow, ncol = struct.unpack("<ii", head[:8])
        return max(ncol, 0), max(nrow, 0)
    return None


def _check_counts(docs: list[tuple[Path, ET.Element]]) -> None:
    """Declared geom count (with `<replicate>` multipliers), height-field and texture sizes."""
    geoms = 0
    for path, root in docs:
        stack: list[tuple[ET.Element, int]] = [(root, 1)]
        while stack:
            elem, mult = stack.pop()
            tag = _tag(elem)
            where = f"{path}: <{tag} name={elem.get('name', '')!r}>"
            if tag == "replicate":
                mult *= max(_int(elem, "count", where), 0)
            elif tag == "geom":
                geoms += mult
            elif tag == "hfield":
                cells = _int(elem, "nrow", where) * _int(elem, "ncol", where)
                if cells > MAX_HFIELD_CELLS:
                    raise SceneFileError(
                        f"{where}: {cells} height-field cells, more than {MAX_HFIELD_CELLS}"
                    )
            elif tag == "texture":
                pixels = _int(elem, "width", where) * _int(elem, "height", where)
                if elem.get("type", "2d") in ("cube", "skybox"):
                    pixels *= 6
                if pixels > MAX_TEXTURE_PIXELS:
                    raise SceneFileError(
                        f"{where}: {pixels} texture pixels, more than {MAX_TEXTURE_PIXELS}"
                    )
            if geoms > MAX_GEOMS:
                raise SceneFileError(f"{path}: more than {MAX_GEOMS} geoms")
            stack.extend((child, mult) for child in elem)


def check_mjcf_limits(xml_path: Path) -> None:
    """Refuse (SceneFileError) a scene over any cap, before MuJoCo reads it (module docstring)."""
    xml_path = Path(xml_path)
    docs = _documents(xml_path)
    _check_counts(docs)
    for path, tag in _asset_refs(docs, xml_path.parent):
        if not path.exists():
            continue  # MuJoCo names the missing file
        dims = _image_size(path, tag)
        if dims is None:
            continue
        limit = MAX_HFIELD_CELLS if tag == "hfield" else MAX_TEXTURE_PIXELS
        if dims[0] * dims[1] > limit:
            raise SceneFileError(
                f"{path}: {tag} file of {dims[0]} x {dims[1]} pixels, more than {limit}"
            )


def check_compiled_limits(xml_path: Path, ngeom: int, hfield_cells: int, tex_bytes: int) -> None:
    """The same caps on the compiled model (what the XML scan cannot see, e.g. attached
    models): refused before a renderer is made for it."""
    for what, value, limit in (
        ("geoms", ngeom, MAX_GEOMS + 16),  # + the agent's own geoms
        ("height-field cells", hfield_cells, MAX_HFIELD_CELLS * 16),
        ("texture bytes", tex_bytes, MAX_TEXTURE_PIXELS * 4 * 4),
    ):
        if value > limit:
            raise SceneFileError(
                f"{xml_path}: the compiled scene has {value} {what}, more than {limit}"
            )
