"""The paper's four prompt listings (No / Basic / Intermediate / Full CoT) plus dynamic parts.

Templates are data files next to this module, copied from the paper's appendix listings with two
markers added: `[IMAGES]` where the listing talks about the images (so the map sentence can be
left out when no map is sent) and `[ACTION_HISTORY]` for the last 10 actions (paper Section 4).
`[TARGET_OBJECT]` is the paper's own placeholder. When the map image shows stairs, one sentence
after the map legend says what the orange cells are and which floor the agent is on.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass
from functools import cache, lru_cache
from importlib import resources
from typing import Any, Literal

import yaml

PromptLevel = Literal["none", "basic", "intermediate", "full"]
PROMPT_LEVELS: tuple[str, ...] = ("none", "basic", "intermediate", "full")
TEMPLATE_FILES: dict[str, str] = {
    "none": "no_cot.txt",
    "basic": "basic_cot.txt",
    "intermediate": "intermediate_cot.txt",
    "full": "full_cot.txt",
}


def _read(name: str) -> str:
    return resources.files(__name__).joinpath(name).read_text(encoding="utf-8")


@cache
def template(level: str) -> str:
    """Raw template text of a prompt level (markers not yet filled)."""
    if level not in TEMPLATE_FILES:
        raise ValueError(f"prompt level {level!r} unknown; choose from {list(PROMPT_LEVELS)}")
    return _read(TEMPLATE_FILES[level])


@lru_cache(maxsize=1)
def dynamic_parts() -> dict[str, Any]:
    """The sentences that change per call (dynamic.yaml)."""
    return yaml.safe_load(_read("dynamic.yaml"))


def target_name(target: str) -> str:
    """How a category is named in the prompt (tv_monitor -> TV, others: underscores -> spaces)."""
    names = dynamic_parts()["target_names"]
    return names.get(target, target.replace("_", " "))


@lru_cache(maxsize=256)
def action_phrase(action: str) -> str:
    """An action name from the agent (MOVE_FORWARD, turn_left, F, ...) in prompt words."""
    key = str(action).strip().upper().replace(" ", "_")
    names = dynamic_parts()["action_names"]
    if key in names:
        return names[key]
    return str(action).strip().lower().replace("_", " ")


def history_sentence(action_history: list[str]) -> str:
    """The action-history block: the last 10 actions and the keep-moving instruction."""
    parts = dynamic_parts()["history"]
    recent = list(action_history)[-int(parts["max_actions"]) :]
    if not recent:
        return parts["empty"]
    return parts["text"].format(n=len(recent), actions=", ".join(action_phrase(a) for a in recent))


def images_sentence(level: str, with_map: bool) -> str:
    """The listing's sentence about the images, plus the map legend when the map is sent."""
    block = dynamic_parts()["images"][level]
    if not with_map:
        return block["without_map"]
    return block["with_map"] + "\n" + dynamic_parts()["map_legend"]


def storey_phrase(storey: int) -> str:
    """A storey relative to the start floor (0, +1, -1, ...) in prompt words."""
    names = dynamic_parts()["stairs"]["storey_names"]
    if storey == 0:
        return names["start"]
    if abs(storey) == 1:
        return names["one_above" if storey > 0 else "one_below"]
    return names["above" if storey > 0 else "below"].format(n=abs(storey))


def stairs_sentence(storey: int | None) -> str:
    """The sentence saying orange map cells are stairs to another floor, and which floor the
    agent is on (left out when it cannot tell: `storey` None)."""
    parts = dynamic_parts()["stairs"]
    if storey is None:
        return parts["unknown_storey"]
    return parts["text"].format(storey=storey_phrase(storey))


@dataclass(frozen=True)
class StairsOnMap:
    """The map image sent with the prompt shows stairs; `storey`: the agent's floor relative
    to the start floor, None when it cannot tell."""

    storey: int | None = None


HISTORY_SLOT = "\x00"
"""Holds the history line's place while a template is filled once (no text contains it)."""


def build_prompt(
    level: str,
    target: str,
    action_history: list[str] | None,
    with_map: bool,
    stairs: StairsOnMap | None = None,
) -> str:
    """Fill a template: target name, image/map sentence, and the history (None = not sent).

    `stairs` (only with the map): add the stairs sentence after the map legend. Without it the
    prompt is exactly the one of a map without stairs (recorded exchanges depend on it). Only
    the history changes from step to step: the rest is filled once per template and target, and
    a one-line history goes into its slot (the same text as filling it all again)."""
    history = "" if action_history is None else history_sentence(action_history)
    one_line = bool(history) and "\n" not in history and history == history.strip()
    around = _around_history(level, target, with_map, stairs) if one_line else None
    if around is None:
        return _fill(level, target, history, with_map, stairs)
    head, tail = around
    return head + history.replace("[TARGET_OBJECT]", target_name(target)) + tail


@lru_cache(maxsize=64)
def _around_history(
    level: str, target: str, with_map: bool, stairs: StairsOnMap | None
) -> tuple[str, str] | None:
    """The filled prompt before and after its history line (None: the template has none)."""
    parts = _fill(level, target, HISTORY_SLOT, with_map, stairs).split(HISTORY_SLOT)
    return (parts[0], parts[1]) if len(parts) == 2 else None


def _fill(level: str, target: str, history: str, with_map: bool, stairs: StairsOnMap | None) -> str:
    """`build_prompt` with the history sentence already made ("" = left out)."""
    text = template(level)
    images = images_sentence(level, with_map)
    if with_map and stairs is not None:
        images += "\n" + stairs_sentence(stairs.storey)
    lines: list[str] = []
    for line in text.splitlines():
        stripped = line.strip()
        if stripped == "[IMAGES]":
            lines.extend(s for s in images.splitlines() if s)
        elif stripped == "[ACTION_HISTORY]":
            if history:
                lines.append(history)
        else:
            lines.append(line)
    out = "\n".join(lines).replace("[TARGET_OBJECT]", target_name(target))
    out = re.sub(r"\n{3,}", "\n\n", out)
    return out.strip() + "\n"


def prompt_sha256(prompt: str) -> str:
    """Hash recorded with every exchange (and used by replay to find the answer)."""
    return hashlib.sha256(prompt.encode("utf-8")).hexdigest()
