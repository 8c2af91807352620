"""The run configuration: what is evaluated (sim, agent, VLM, split, seed) and how (workers).

Precedence, lowest first: field defaults < `--config FILE.yaml` < command-line flags <
`key=value` overrides (dotted keys, values parsed as YAML scalars). Every error is a
`ConfigError` whose one-line message names the key (and the file, for YAML), with the value cut
to a short prefix. A config file is untrusted: it is read through `objnav_mj/config_files.py`,
which refuses oversized files and alias bombs before anything is built from them. Numbers are
bounded before a run touches a file or lock: an integer must be written in decimal (hex, octal,
sexagesimal and 5000-digit ones stay text, which an integer field refuses naming the key) and
fit in 64 bits, a float must be finite (`check_scalars`), and every integer that sizes memory or
work has an upper bound in its field.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)

from objnav_mj.agent.config import FLAT_KEY_PATHS, AgentConfig, EmbodimentConfig, nest_flat_keys
from objnav_mj.bench.failures import FailureConfig
from objnav_mj.config_files import (
    ConfigError,
    load_yaml_mapping,
    load_yaml_text,
)
from objnav_mj.errors import format_validation_error, short_repr
from objnav_mj.sim.config import SimConfig
from objnav_mj.variants import AGENT_VARIANTS, VLM_BACKENDS
from objnav_mj.vlm.config import VLMConfig

Executor = Literal["process", "ray"]

EMBODIMENT_FIELDS: tuple[str, ...] = tuple(EmbodimentConfig.model_fields)
"""Facts about the robot that SimConfig and AgentConfig both carry: the simulator's values are
the truth, the agent's are copied from them (setting a different `agent.embodiment.<field>` is
an error)."""


MAX_CONFIG_INT = 2**63 - 1
"""Largest |integer| a config holds (a seed, a count): what a 64-bit field stores."""
MAX_WORKERS = 1024
"""Most worker processes a run may ask for."""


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
        None,
        ge=1,
        le=MAX_WORKERS,
        description="worker processes; default: the CPUs this process may use",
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
        body = agent.embodiment
        for key in EMBODIMENT_FIELDS:
            sim_value, agent_value = getattr(sim, key), getattr(body, key)
            if key in body.model_fields_set and agent_value != sim_value:
                raise ValueError(
                    f"agent.embodiment.{key} = {agent_value} disagrees with sim.{key} = "
                    f"{sim_value}; set sim.{key} only (the agent copies it)"
                )
        copied = body.model_copy(update={key: getattr(sim, key) for key in EMBODIMENT_FIELDS})
        return agent.model_copy(update={"embodiment": copied})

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

    @property
    def privileged(self) -> bool:
        """Whether the agent's decisions read ground truth (a privileged variant, or a VLM
        backend that answers from it): a ceiling, which tables set apart from agents."""
        if self.oracle or self.agent_factory:
            return False
        return AGENT_VARIANTS[self.agent.variant].privileged or (
            self.uses_vlm and VLM_BACKENDS[self.vlm.backend].privileged
        )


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


def check_scalars(data: Any, where: str = "", path: str = "") -> None:  # noqa: ANN401
    """ConfigError naming the key of the first integer outside +-MAX_CONFIG_INT or float that
    is not finite, anywhere in a (validated, dumped) config."""
    if isinstance(data, dict):
        for key, value in data.items():
            check_scalars(value, where, f"{path}.{key}" if path else str(key))
    elif isinstance(data, list | tuple):
        for k, value in enumerate(data):
            check_scalars(value, where, f"{path}.{k}" if path else str(k))
    elif isinstance(data, int) and not isinstance(data, bool) and abs(data) > MAX_CONFIG_INT:
        raise ConfigError(
            f"{where}config key {path!r}: {short_repr(data)} is out of range (|value| at most "
            f"{MAX_CONFIG_INT})"
        )
    elif isinstance(data, float) and not math.isfinite(data):
        raise ConfigError(f"{where}config key {path!r}: {data} is not a finite number")


def validate_run_config(raw: dict[str, Any], where: str = "") -> RunConfig:
    """Build a RunConfig from a plain mapping, with a one-line error naming the key."""
    try:
        config = RunConfig.model_validate(raw)
    except ValidationError as exc:
        raise ConfigError(format_validation_error(exc, where, "config key")) from None
    check_scalars(config.model_dump(), where)
    return config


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


def canonical_key(dotted: str) -> str:
    """`agent.stop_radius_m` -> `agent.goal.stop_radius_m`: a flat agent key names the field in
    its section, so it overrides that field whether the config file is flat or sectioned;
    other keys are returned as given."""
    agent, _, rest = dotted.partition(".")
    if agent == "agent" and rest in FLAT_KEY_PATHS:
        return ".".join((agent, *FLAT_KEY_PATHS[rest], rest))
    return dotted


def nest_agent_sections(raw: dict[str, Any]) -> dict[str, Any]:
    """`raw` with its `agent` mapping in the sectioned form (flat keys moved into sections),
    so dotted overrides and flags land where the file's own settings are."""
    agent = raw.get("agent")
    if not isinstance(agent, dict):
        return raw
    try:
        return {**raw, "agent": nest_flat_keys(agent)}
    except ValueError as exc:
        raise ConfigError(f"agent: {exc}") from None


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
    key = canonical_key(key)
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
        raw = nest_agent_sections(raw)
    for key, value in (flags or {}).items():
        if value is not None:
            deep_set(raw, canonical_key(key), value)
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
