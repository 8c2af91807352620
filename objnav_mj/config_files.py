"""Reading untrusted YAML config files: one-line `ConfigError`s naming the file.

The run configuration (`--config`, a run directory's config.yaml), the simulator's config files
and the ablation tables all read YAML through here: a regular file of at most
`MAX_CONFIG_BYTES` (`objnav_mj.safe_io`), parsed by the bounded loader of `objnav_mj.safe_yaml`
(aliases counted at every use up to `MAX_CONFIG_NODES`, depth bounded, decimal-only integers).
It sits below `sim` and `bench`, so both read configs the same way.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from objnav_mj import safe_yaml
from objnav_mj.errors import ObjnavError
from objnav_mj.safe_io import read_regular

MAX_CONFIG_BYTES = 1024 * 1024
"""Largest config file read (real ones are a few hundred bytes)."""
MAX_CONFIG_NODES = safe_yaml.MAX_YAML_NODES
"""Most YAML nodes a config may expand to, aliases counted at every use."""


class ConfigError(ObjnavError, ValueError):
    """A bad configuration file, key or value; the one-line message names it."""


def load_yaml_text(text: str, where: str) -> Any:  # noqa: ANN401 - any YAML document
    """The bounded YAML loader (`objnav_mj.safe_yaml`); ConfigError naming `where`."""
    return safe_yaml.load_yaml_text(text, where, ConfigError, MAX_CONFIG_NODES)


def load_yaml_mapping(path: Path, follow_symlinks: bool = True) -> dict[str, Any]:
    """Read a YAML mapping, naming the file on any error (not a regular file, size, encoding,
    syntax, aliases); `follow_symlinks=False` for files inside a run directory."""
    path = Path(path)
    data = read_regular(path, MAX_CONFIG_BYTES, ConfigError, "config file", follow_symlinks)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(
            f"{path}: not a text config (not UTF-8 at byte {exc.start}); expected YAML"
        ) from None
    raw = load_yaml_text(text, str(path))
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        raise ConfigError(f"{path}: a config file must be a mapping, got {type(raw).__name__}")
    return raw
