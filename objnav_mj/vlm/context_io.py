"""PerceptionContext <-> JSON, so the offline scorer can be served over HTTP.

OpenAI's chat API has no field for it: the `openai` backend sends it (when `send_context` is
on) as the extra request field `objnav_context`, which `objnav-bench serve-vlm` reads and other
servers ignore or reject. The obstacle map travels as base64 of its uint8 bytes plus shape.

What a server reads is untrusted: `context_from_dict` checks every field against `ContextIn`
(finite numbers, ranges, lengths) before anything is sized from it, so a request cannot make the
scorer allocate more than its map and a few short rays.
"""

from __future__ import annotations

import base64
import binascii
import math
from typing import Annotated, Any

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from objnav_mj.constants import MAX_ACTION_HISTORY, MAX_CELLS_PER_METRE, MAX_MAP_CELLS_PER_SIDE
from objnav_mj.errors import format_validation_error, validation_error_field
from objnav_mj.vlm.base import PerceptionContext, RegionDetection, VLMError

CONTEXT_FIELD = "objnav_context"

MAX_DETECTIONS = 256
"""Detections in one context (the agent sends at most a few dozen)."""
MAX_CELL_INDEX = 10**6
"""Largest |row| or |col| of the agent cell."""

Name = Annotated[str, Field(max_length=64)]
Cell = Annotated[int, Field(ge=-MAX_CELL_INDEX, le=MAX_CELL_INDEX)]
Side = Annotated[int, Field(ge=1, le=MAX_MAP_CELLS_PER_SIDE)]


class ContextFieldError(VLMError):
    """A malformed `objnav_context`; `field` is the dotted path of the bad entry."""

    def __init__(self, message: str, field: str) -> None:
        super().__init__(message)
        self.field = field


class _In(BaseModel):
    model_config = ConfigDict(allow_inf_nan=False)


class DetectionIn(_In):
    """One detection as sent; distance None = unknown."""

    category: Name
    region: Name
    pixel_area: int = Field(ge=0, le=10**9)
    distance: float | None = Field(None, ge=0.0, le=1e4)
    confidence: float = Field(1.0, ge=0.0, le=1.0)


class MapIn(_In):
    """The obstacle map: (rows, cols) and base64 of its rows x cols uint8 bytes."""

    shape: tuple[Side, Side]
    data: str


class ContextIn(_In):
    """Every field of `objnav_context`, bounded; the checks a server needs before use."""

    target: Name
    detections: list[DetectionIn] = Field(default_factory=list, max_length=MAX_DETECTIONS)
    obstacle_map: MapIn | None = None
    agent_cell: tuple[Cell, Cell] | None = None
    agent_heading: float = Field(0.0, ge=-1e4, le=1e4)
    cells_per_metre: float = Field(20.0, gt=0.0, le=MAX_CELLS_PER_METRE)
    action_history: list[Name] = Field(default_factory=list, max_length=MAX_ACTION_HISTORY)
    step: int = Field(0, ge=0, le=10**9)
    storey: int | None = Field(None, ge=-1000, le=1000)
    episode: int | None = Field(None, ge=0, le=2**64 - 1)


def context_to_dict(context: PerceptionContext) -> dict[str, Any]:
    """JSON-able form (NaN distances become None)."""
    grid = context.obstacle_map
    return {
        "target": context.target,
        "detections": [
            {
                "category": d.category,
                "region": d.region,
                "pixel_area": int(d.pixel_area),
                "distance": None if not math.isfinite(d.distance) else float(d.distance),
                "confidence": float(d.confidence),
            }
            for d in context.detections
        ],
        "obstacle_map": None
        if grid is None
        else {
            "shape": list(grid.shape),
            "data": base64.b64encode(np.ascontiguousarray(grid, np.uint8).tobytes()).decode(),
        },
        "agent_cell": None if context.agent_cell is None else [int(v) for v in context.agent_cell],
        "agent_heading": float(context.agent_heading),
        "cells_per_metre": float(context.cells_per_metre),
        "action_history": [str(a) for a in context.action_history],
        "step": int(context.step),
        **({} if context.storey is None else {"storey": int(context.storey)}),
        **({} if context.episode is None else {"episode": int(context.episode)}),
    }


def _grid(om: MapIn) -> np.ndarray:
    rows, cols = om.shape
    if len(om.data) > 4 * (rows * cols // 3 + 1):  # more text than the shape's bytes need
        raise ContextFieldError(
            f"{CONTEXT_FIELD} field 'obstacle_map.data': longer than a {rows}x{cols} map",
            "obstacle_map.data",
        )
    try:
        raw = base64.b64decode(om.data, validate=True)
    except (binascii.Error, ValueError) as exc:
        raise ContextFieldError(
            f"{CONTEXT_FIELD} field 'obstacle_map.data': not base64 ({exc})", "obstacle_map.data"
        ) from None
    if len(raw) != rows * cols:
        raise ContextFieldError(
            f"{CONTEXT_FIELD} field 'obstacle_map.data': {len(raw)} bytes for a {rows}x{cols} map",
            "obstacle_map.data",
        )
    return np.frombuffer(raw, dtype=np.uint8).reshape(rows, cols)


def context_from_dict(data: Any) -> PerceptionContext:  # noqa: ANN401 - parsed JSON
    """Inverse of context_to_dict; ContextFieldError naming the field when malformed or out of
    range (checked before any array is built)."""
    try:
        ctx = ContextIn.model_validate(data)
    except ValidationError as exc:
        message = format_validation_error(exc, "", f"{CONTEXT_FIELD} field")
        raise ContextFieldError(message, validation_error_field(exc)) from None
    return PerceptionContext(
        target=ctx.target,
        detections=[
            RegionDetection(
                category=d.category,
                region=d.region,
                pixel_area=d.pixel_area,
                distance=math.nan if d.distance is None else d.distance,
                confidence=d.confidence,
            )
            for d in ctx.detections
        ],
        obstacle_map=None if ctx.obstacle_map is None else _grid(ctx.obstacle_map),
        agent_cell=ctx.agent_cell,
        agent_heading=ctx.agent_heading,
        cells_per_metre=ctx.cells_per_metre,
        action_history=list(ctx.action_history),
        step=ctx.step,
        storey=ctx.storey,
        episode=ctx.episode,
    )
