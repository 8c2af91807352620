"""The run configuration: what is evaluated (sim, agent, VLM, split, seed) and how (workers).

Precedence, lowest first: field defaults < `--config FILE.yaml` < command-line flags <
`key=value` overrides (dotted keys, values parsed as YAML scalars). Every error is a
`ConfigError` whose one-line message names the key (and the file, for YAML), with the value cut
to a short prefix. A config file is untrusted: files over `MAX_CONFIG_BYTES` and documents whose
YAML aliases expand past `MAX_CONFIG_NODES` nodes (a "billion laughs" bomb) are refused before
anything is built from them.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)

from objnav_mj.agent.config import AgentConfig
from objnav_mj.bench.failures import FailureConfig
from objnav_mj.errors import ObjnavError, format_validation_error, short_repr
from objnav_mj.sim.config import SimConfig
from objnav_mj.variants import AGENT_VARIANTS
from objnav_mj.vlm.config import VLMConfig

Executor = Literal["process", "ray"]

EMBODIMENT_FIELDS: tuple[str, ...] = ("forward_step", "turn_angle_deg", "agent_radius")
"""Facts about the robot that SimConfig and AgentConfig both carry: the simulator's values are
the truth, the agent's are copied from them (setting a different `agent.<field>` is an error)."""


MAX_CONFIG_BYTES = 1024 * 1024
"""Largest config file read (real ones are a few hundred bytes)."""
MAX_CONFIG_NODES = 100_000
"""Most YAML nodes a config may expand to, aliases counted at every use."""


class ConfigError(ObjnavError, ValueError):
    """A bad configuration file, key or value; the one-line message names it."""


class RunConfig(BaseModel):
    """Everything one `objnav-bench run` needs; nested layers keep their own configs."""

    model_config = ConfigDict(extra="forbid")

    name: str = Field("", description="label in comparison tables; default: the run dir name")
    split: str | None = Field(
        None, description="split name; default val, or the episode file's name with episodes_path"
    )
    seed: int = 0
    oracle: bool = Field(False, description="run sim's privileged OracleAgent instead of agent")
    agent_factory: str | None = Field(
        None, description="module:attribute of a custom agent (objnav_mj.bench.agent_api)"
    )
    episodes_path: str | None = Field(None, description="episode file; default episodes/<split>")
    scenes_root: str | None = Field(None, description="root scene_id is relative to")
    max_episodes: int | None = Field(None, ge=1, description="first K episodes (file order)")
    workers: int | None = Field(
        None, ge=1, description="worker processes; default: the CPUs this process may use"
    )
    executor: Executor = "process"
    ray_address: str | None = None
    save_steps: bool = True
    sim: SimConfig = Field(default_factory=SimConfig)
    agent: AgentConfig = Field(default_factory=AgentConfig, validate_default=True)
    vlm: VLMConfig = Field(default_factory=VLMConfig)
    failures: FailureConfig = Field(default_factory=FailureConfig)

    @field_validator("agent")
    @classmethod
    def _agent_embodiment_from_sim(cls, agent: AgentConfig, info: ValidationInfo) -> AgentConfig:
        """The agent assumes the simulator's step, turn and radius: one source, no mismatch."""
        sim = info.data.get("sim")
        if sim is None:  # sim itself was invalid; that error is reported
            return agent
        for key in EMBODIMENT_FIELDS:
            sim_value, agent_value = getattr(sim, key), getattr(agent, key)
            if key in agent.model_fields_set and agent_value != sim_value:
                raise ValueError(
                    f"agent.{key} = {agent_value} disagrees with sim.{key} = {sim_value}; "
                    f"set sim.{key} only (the agent copies it)"
                )
        return agent.model_copy(update={key: getattr(sim, key) for key in EMBODIMENT_FIELDS})

    @model_validator(mode="after")
    def _label_episode_set(self) -> RunConfig:
        """Name the episode set: the split, else the episode file (never a misleading `val`)."""
        if self.split is None:
            self.split = episodes_label(self.episodes_path) if self.episodes_path else "val"
        return self

    @property
    def agent_label(self) -> str:
        """full | frontier | random | oracle, or a custom agent's module name."""
        if self.agent_factory:
            from objnav_mj.bench.agent_api import factory_label

            return factory_label(self.agent_factory)
        return "oracle" if self.oracle else self.agent.variant

    @property
    def resolved_workers(self) -> int:
        """`workers`, or the number of CPUs available to this process when unset."""
        if self.workers is not None:
            return self.workers
        try:
            return max(len(os.sched_getaffinity(0)), 1)
        except AttributeError:  # not on Linux
            return max(os.cpu_count() or 1, 1)

    @property
    def uses_vlm(self) -> bool:
        """Whether the agent queries a VLM backend (objnav_mj/variants.py says which do)."""
        if self.oracle or self.agent_factory:
            return False
        return AGENT_VARIANTS[self.agent.variant].uses_vlm


def episodes_label(episodes_path: str | Path) -> str:
    """`eps` for `.../eps.json.gz`: how runs, titles and default run directories name the file."""
    name = Path(episodes_path).name
    for suffix in (".json.gz", ".json"):
        if name.endswith(suffix) and len(name) > len(suffix):
            return name[: -len(suffix)]
    return name


EXECUTION_FIELDS: frozenset[str] = frozenset(
    {
        "name",
        "max_episodes",
        "workers",
        "executor",
        "ray_address",
        "save_steps",
        "episodes_path",
        "scenes_root",
    }
)
"""Fields that change how a run executes, not its per-episode results (not identity-checked;
the episode file itself is checked by its sha256)."""

EXECUTION_SUBFIELDS: tuple[tuple[str, str], ...] = (
    ("vlm", "base_url"),
    ("vlm", "deadline_s"),
    ("vlm", "always_build_images"),
)
"""Nested execution fields: where the VLM server listens (the same model on another port gives
the same answers; `vlm.model` stays part of the identity), how long a call may take, and
whether images no backend reads are built for the record."""

SECRET_FIELDS: tuple[tuple[str, str], ...] = (("vlm", "api_key"),)
"""Never written to config.yaml, never compared."""


def validate_run_config(raw: dict[str, Any], where: str = "") -> RunConfig:
    """Build a RunConfig from a plain mapping, with a one-line error naming the key."""
    try:
        return RunConfig.model_validate(raw)
    except ValidationError as exc:
        raise ConfigError(format_validation_error(exc, where, "config key")) from None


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


def _check_key(path: list[str], full: str) -> None:
    """Raise ConfigError unless the dotted key names a RunConfig field (or a dict entry)."""
    model: type[BaseModel] | None = RunConfig
    for depth, part in enumerate(path):
        if model is None:
            return  # inside a free-form dict field
        fields = model.model_fields
        if part not in fields:
            prefix = ".".join(path[:depth])
            where = f" in {prefix!r}" if prefix else ""
            raise ConfigError(
                f"unknown config key {full!r}: no field {part!r}{where} "
                f"(known: {', '.join(sorted(fields))})"
            )
        ann = fields[part].annotation
        model = ann if isinstance(ann, type) and issubclass(ann, BaseModel) else None
        if model is None and depth < len(path) - 1:
            sub = fields[part].annotation
            if getattr(sub, "__origin__", None) is not dict:
                raise ConfigError(f"unknown config key {full!r}: {part!r} has no sub-keys")


def deep_set(raw: dict[str, Any], dotted: str, value: Any) -> None:  # noqa: ANN401
    """Set raw[a][b][c] = value for dotted 'a.b.c', creating mappings on the way."""
    parts = dotted.split(".")
    node = raw
    for part in parts[:-1]:
        nxt = node.get(part)
        if not isinstance(nxt, dict):
            nxt = {}
            node[part] = nxt
        node = nxt
    node[parts[-1]] = value


def parse_override(text: str) -> tuple[str, Any]:
    """'sim.max_steps=50' -> ('sim.max_steps', 50); the value is parsed as a YAML scalar."""
    key, sep, value = text.partition("=")
    key = key.strip()
    if not sep or not key or any(p == "" for p in key.split(".")):
        raise ConfigError(
            f"override {short_repr(text)} is not of the form key=value (e.g. sim.max_steps=50)"
        )
    try:
        parsed = load_yaml_text(value, f"override {key!r}") if value.strip() else None
    except ConfigError:
        parsed = value
    _check_key(key.split("."), key)
    return key, parsed


def build_run_config(
    config_file: Path | None = None,
    flags: dict[str, Any] | None = None,
    overrides: list[str] | tuple[str, ...] = (),
) -> RunConfig:
    """Resolve defaults < YAML file < flags (dotted key -> value) < key=value overrides."""
    raw: dict[str, Any] = {}
    where = ""
    if config_file is not None:
        raw = load_yaml_mapping(config_file)
        where = f"{config_file}: "
        # validate the file alone first, so a bad key in it is reported against the file
        validate_run_config(raw, where)
    for key, value in (flags or {}).items():
        if value is not None:
            deep_set(raw, key, value)
    for text in overrides:
        key, value = parse_override(text)
        deep_set(raw, key, value)
    return validate_run_config(raw, "" if overrides or flags else where)


def resolved_dict(config: RunConfig) -> dict[str, Any]:
    """The configuration as plain YAML-able data, secrets removed."""
    data = config.model_dump(mode="json")
    for section, key in SECRET_FIELDS:
        data.get(section, {}).pop(key, None)
    return data


def identity_dict(config: RunConfig) -> dict[str, Any]:
    """The part of the configuration that determines per-episode results (the oracle reads
    neither the agent's nor the VLM's settings: a change of their defaults keeps its runs)."""
    data = resolved_dict(config)
    if config.oracle:
        data.pop("agent", None)
        data.pop("vlm", None)
    for key in EXECUTION_FIELDS:
        data.pop(key, None)
    for section, key in EXECUTION_SUBFIELDS:
        data.get(section, {}).pop(key, None)
    return data


def diff_dicts(a: dict[str, Any], b: dict[str, Any], prefix: str = "") -> list[str]:
    """Dotted keys whose values differ between two nested mappings (sorted)."""
    out: list[str] = []
    for key in sorted(set(a) | set(b)):
        name = f"{prefix}{key}"
        va, vb = a.get(key, "<missing>"), b.get(key, "<missing>")
        if isinstance(va, dict) and isinstance(vb, dict):
            out.extend(diff_dicts(va, vb, f"{name}."))
        elif va != vb:
            out.append(name)
    return out
