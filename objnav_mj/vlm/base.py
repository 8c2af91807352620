"""The one small interface between the agent's policy and any vision-language model.

A backend turns (images, prompt) into text. The request also carries a PerceptionContext of what
the agent itself perceived (detections per image region, its obstacle map, its action history):
real VLMs ignore it; the offline `prior` scorer reads it instead of pixels. Nothing here is
ground truth.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from objnav_mj.errors import ObjnavError


@dataclass(frozen=True)
class RegionDetection:
    """A detected category in one horizontal third of the egocentric image."""

    category: str
    region: str  # "left" | "center" | "right"
    pixel_area: int
    distance: float  # metres, median depth of the mask; nan when unknown
    confidence: float = 1.0


@dataclass
class PerceptionContext:
    """What the agent perceived this step, in its own frame (never privileged state).

    obstacle_map: uint8 grid, 0 unknown, 1 free (explored), 2 obstacle, 3 stairs (walkable,
    leading to another floor), indexed [row, col] with
    col = map x and row = map y (both increasing; draw with row 0 at the bottom for "y up").
    agent_cell: (row, col) of the agent in obstacle_map; agent_heading: radians in the map's x/y
    frame, 0 = +x (+col), counter-clockwise positive (towards +y, +row). storey: the floor
    the map is of, relative to the start floor (+1 above); None when the agent cannot tell.
    episode and step identify the request (the agent's episode seed, its step count): a
    scorer keys its random draws by them, never by a computed number (docs/vlm.md).
    """

    target: str
    detections: list[RegionDetection] = field(default_factory=list)
    obstacle_map: np.ndarray | None = None
    agent_cell: tuple[int, int] | None = None
    agent_heading: float = 0.0
    cells_per_metre: float = 20.0
    action_history: list[str] = field(default_factory=list)
    step: int = 0
    storey: int | None = None
    episode: int | None = None


@dataclass
class VLMRequest:
    """Images (uint8 HxWx3 RGB, egocentric first, then the map image if sent) and the prompt."""

    prompt: str
    images: list[np.ndarray] = field(default_factory=list)
    context: PerceptionContext | None = None


@dataclass
class VLMReply:
    """The model's raw text plus cost figures recorded per exchange."""

    text: str
    latency_s: float
    prompt_tokens: int = 0
    completion_tokens: int = 0
    backend: str = ""
    model: str = ""
    attempts: int = 1  # calls made, retries included


class VLMError(ObjnavError, RuntimeError):
    """The backend could not produce a reply (server unreachable, unknown model, ...)."""


@runtime_checkable
class VLMBackend(Protocol):
    """images + prompt -> text.

    A backend that never looks at `request.images` (the offline `prior` scorer reads the
    context, `uniform` nothing) sets `reads_images = False`: the client then builds no map
    image and hashes no image for it, and its exchange records say so (`not_built`).
    """

    name: str

    def complete(self, request: VLMRequest) -> VLMReply:
        """Return the model's reply; raise VLMError with a one-line reason on failure."""
        ...


def reads_images(backend: object) -> bool:
    """Whether a backend looks at the request's images (True unless it says otherwise)."""
    return bool(getattr(backend, "reads_images", True))
