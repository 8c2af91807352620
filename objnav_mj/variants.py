"""The one table of agent variants and the one table of VLM backends.

Everything that names a variant or a backend derives from these tables: the allowed values of
`AgentConfig.variant` and `VLMConfig.backend`, `make_agent` (does the variant ask a VLM?),
`make_backend` (which builder), `RunConfig.uses_vlm`, and the CLI's `--agent` / `--vlm` choices
and help. Builders are named as "module:attribute" and imported only when used, so this module
stays standard-library only: every layer may import it, and `objnav-bench --help` stays fast.

To add a VLM backend: write its builder (VLMConfig -> VLMBackend) and add a `BackendEntry`.
To add an agent variant: add a `VariantEntry` and its behaviour in objnav_mj/agent/policy.py.
To add a kind of `--agent` choice (e.g. a custom `module:factory`): extend `lookup_agent`.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class VariantEntry:
    """One agent variant: its config name, a one-line description, whether it asks a VLM."""

    name: str
    help: str
    uses_vlm: bool
    privileged: bool = False  # reads ground truth (a ceiling, never a default)


@dataclass(frozen=True)
class BackendEntry:
    """One VLM backend: its config name, a one-line description, its "module:attr" builder.

    A privileged backend answers from the episode's ground truth: its builder takes
    (VLMConfig, the bench's per-episode truth) and only the bench can call it."""

    name: str
    help: str
    builder: str
    privileged: bool = False


@dataclass(frozen=True)
class AgentChoice:
    """One `--agent` value of the CLI: a description and the dotted RunConfig keys it sets."""

    name: str
    help: str
    flags: dict[str, Any] = field(default_factory=dict)


def _table(*entries: Any) -> dict[str, Any]:  # noqa: ANN401 - any entry type with a name
    return {e.name: e for e in entries}


AGENT_VARIANTS: dict[str, VariantEntry] = _table(
    VariantEntry(
        "full",
        "frontiers ranked by the learned frontier prior and the VLM value map "
        "(the paper's agent with exploration.frontier_prior=none)",
        True,
    ),
    VariantEntry("frontier", "nearest-frontier exploration, no VLM (baseline)", False),
    VariantEntry("random", "random walk with the same detector and goal mode (baseline)", False),
    VariantEntry(
        "oracle_ranked",
        "privileged: the frontier agent ranking frontiers by the true geodesic to the goal",
        False,
        privileged=True,
    ),
)
"""Every agent variant, in the order help texts list them; the first is the default."""

VLM_BACKENDS: dict[str, BackendEntry] = _table(
    BackendEntry(
        "prior", "offline co-occurrence scorer, not a VLM", "objnav_mj.vlm.factory:build_prior"
    ),
    BackendEntry(
        "learned",
        "offline scorer trained on train houses to predict the oracle's scores, not a VLM",
        "objnav_mj.vlm.factory:build_learned",
    ),
    BackendEntry("uniform", "every action scores the same", "objnav_mj.vlm.factory:build_uniform"),
    BackendEntry("openai", "any OpenAI-compatible server", "objnav_mj.vlm.factory:build_openai"),
    BackendEntry("hf", "local transformers LLaVA-NeXT", "objnav_mj.vlm.factory:build_hf"),
    BackendEntry(
        "replay", "answers from a recorded exchange log", "objnav_mj.vlm.factory:build_replay"
    ),
    BackendEntry(
        "oracle",
        "privileged: scores from the true geodesic progress to the goal per image region",
        "objnav_mj.bench.oracle_vlm:build_oracle",
        privileged=True,
    ),
    BackendEntry(
        "oracle_rooms",
        "privileged: as oracle, to the nearest room of the target's room types",
        "objnav_mj.bench.oracle_vlm:build_oracle",
        privileged=True,
    ),
)
"""Every VLM backend, in the order help texts list them; the first is the default."""

AGENT_CHOICES: dict[str, AgentChoice] = _table(
    *(
        AgentChoice(v.name, v.help, {"oracle": False, "agent.variant": v.name})
        for v in AGENT_VARIANTS.values()
    ),
    AgentChoice("oracle", "the simulator's privileged shortest-path agent", {"oracle": True}),
)
"""Every `objnav-bench run --agent` value, in the order help texts list them."""


def load_factory(path: str) -> Callable[..., Any]:
    """The callable named by "package.module:attribute" (imported now)."""
    module_name, _, attr = path.partition(":")
    return getattr(importlib.import_module(module_name), attr)


def lookup_agent(name: str) -> AgentChoice | None:
    """The `--agent` choice called `name`, None if there is none."""
    return AGENT_CHOICES.get(name)
