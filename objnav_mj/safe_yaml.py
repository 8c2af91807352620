"""The one YAML loader of untrusted text: bounded aliases, depth and integers.

Every YAML document a user can hand objnav-mj (`--config`, a run directory's config.yaml, a
co-occurrence table for the `prior` scorer) is parsed here, so the same limits hold everywhere:

- aliases are counted at every use before anything is constructed, so a "billion laughs" bomb
  is refused from its small composed graph;
- nesting deeper than `MAX_YAML_DEPTH` is refused (no RecursionError);
- only plain decimal integers of at most 19 digits become ints; any other YAML 1.1 integer
  (hex, octal `010` = 8, sexagesimal `1:30` = 90, 5000 digits) stays the text written, so a
  string field keeps it and an integer field refuses it naming the key.

It lives below every layer (agent, vlm and bench all import it) and raises the caller's own
`ObjnavError` subclass, naming where the text came from.
"""

from __future__ import annotations

import re
from typing import Any

import yaml

from objnav_mj.errors import ObjnavError, short_repr

MAX_YAML_NODES = 100_000
"""Most YAML nodes a document may expand to, aliases counted at every use."""
MAX_YAML_DEPTH = 100
"""Deepest nesting of a document."""
_DECIMAL_INT = re.compile(r"[-+]?(0|[1-9][0-9]{0,18})")
"""The integers read as numbers: decimal, at most 19 digits."""


class BoundedLoader(yaml.SafeLoader):
    """safe_load's loader, except that only plain decimal integers become ints."""

    def construct_decimal_int(self, node: yaml.ScalarNode) -> int | str:
        """int for a plain decimal, else the scalar's text."""
        text = str(self.construct_scalar(node))
        return int(text) if _DECIMAL_INT.fullmatch(text) else text


BoundedLoader.add_constructor("tag:yaml.org,2002:int", BoundedLoader.construct_decimal_int)


class _TooDeep(ObjnavError, ValueError):
    """Raised inside the node count when the document nests past MAX_YAML_DEPTH."""


def expanded_nodes(root: yaml.Node, limit: int) -> int:
    """How many nodes the document has with every alias expanded in place (stops past limit).

    The composed graph shares aliased nodes, so this counts with memoisation in time linear in
    the graph, never building the expansion itself."""
    memo: dict[int, int] = {}

    def size(node: yaml.Node, depth: int) -> int:
        if id(node) in memo:
            return memo[id(node)]
        if depth > MAX_YAML_DEPTH:
            raise _TooDeep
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


def load_yaml_text(
    text: str, where: str, error: type[ObjnavError] = ObjnavError, max_nodes: int = MAX_YAML_NODES
) -> Any:  # noqa: ANN401 - any YAML document
    """Parse one YAML document within the limits; `error` (naming `where`) on any failure."""
    loader: yaml.SafeLoader | None = None
    try:
        loader = BoundedLoader(text)  # its reader already refuses non-printable characters
        node = loader.get_single_node()
        if node is None:
            return None
        try:
            n = expanded_nodes(node, max_nodes)
        except _TooDeep:
            raise error(f"{where}: nested more than {MAX_YAML_DEPTH} levels deep") from None
        if n > max_nodes:
            raise error(
                f"{where}: expands to more than {max_nodes} YAML nodes (aliases "
                "counted at every use); refusing it"
            )
        return loader.construct_document(node)
    except yaml.YAMLError as exc:
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise error(f"{where}: not valid YAML: {short_repr(first, 200)}") from None
    except RecursionError:
        raise error(f"{where}: nested too deeply") from None
    finally:
        if loader is not None:
            loader.dispose()
