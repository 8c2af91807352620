"""Reading untrusted YAML config files: one-line `ConfigError`s naming the file, and bounds on
the file's size (`MAX_CONFIG_BYTES`) and on how far its aliases expand (`MAX_CONFIG_NODES`, a
"billion laughs" bomb is refused before anything is built from it). The run configuration, the
simulator's config files and the ablation tables all read YAML through here.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from objnav_mj.errors import ObjnavError, short_repr

MAX_CONFIG_BYTES = 1024 * 1024
"""Largest config file read (real ones are a few hundred bytes)."""
MAX_CONFIG_NODES = 100_000
"""Most YAML nodes a config may expand to, aliases counted at every use."""


class ConfigError(ObjnavError, ValueError):
    """A bad configuration file, key or value; the one-line message names it."""


def _expanded_nodes(root: yaml.Node, limit: int) -> int:
    """How many nodes the document has with every alias expanded in place (stops past limit).

    The composed graph shares aliased nodes, so this counts with memoisation in time linear in
    the graph, never building the expansion itself."""
    memo: dict[int, int] = {}

    def size(node: yaml.Node, depth: int) -> int:
        if id(node) in memo:
            return memo[id(node)]
        if depth > 100:
            raise ConfigError("nested more than 100 levels deep")
        total = 1
        if isinstance(node, yaml.SequenceNode):
            children: list[yaml.Node] = list(node.value)
        elif isinstance(node, yaml.MappingNode):
            children = [n for pair in node.value for n in pair]
        else:
            children = []
        for child in children:
            total += size(child, depth + 1)
            if total > limit:
                break
        memo[id(node)] = total
        return total

    return size(root, 0)


def load_yaml_text(text: str, where: str) -> Any:  # noqa: ANN401 - any YAML document
    """safe_load with the alias-expansion bound; ConfigError (naming `where`) on any error."""
    loader: yaml.SafeLoader | None = None
    try:
        loader = yaml.SafeLoader(text)  # its reader already refuses non-printable characters
        node = loader.get_single_node()
        if node is None:
            return None
        try:
            n = _expanded_nodes(node, MAX_CONFIG_NODES)
        except ConfigError as exc:
            raise ConfigError(f"{where}: {exc}") from None
        if n > MAX_CONFIG_NODES:
            raise ConfigError(
                f"{where}: expands to more than {MAX_CONFIG_NODES} YAML nodes (aliases "
                "counted at every use); refusing it"
            )
        return loader.construct_document(node)
    except yaml.YAMLError as exc:
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise ConfigError(f"{where}: not valid YAML: {short_repr(first, 200)}") from None
    except RecursionError:
        raise ConfigError(f"{where}: nested too deeply") from None
    finally:
        if loader is not None:
            loader.dispose()


def load_yaml_mapping(path: Path) -> dict[str, Any]:
    """Read a YAML mapping, naming the file on any error (size, encoding, syntax, aliases)."""
    path = Path(path)
    try:
        with path.open("rb") as fh:
            data = fh.read(MAX_CONFIG_BYTES + 1)
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read config: {exc.strerror}") from None
    if len(data) > MAX_CONFIG_BYTES:
        raise ConfigError(f"{path}: config file larger than {MAX_CONFIG_BYTES} bytes; refusing it")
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
