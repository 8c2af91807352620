"""The offline default: a common-sense scorer that is NOT a VLM.

It reads only the PerceptionContext (the agent's own detections per image third and its
obstacle map), names the room from a category x room-type co-occurrence table, judges whether
the target can be there, scores the four actions, and writes all of it as a Full-CoT answer so
the parser path runs exactly as for a real VLM. Configurable error rates (room, can-be-found,
found, score noise, format) make it imperfect on purpose. Each answer is a pure function of
(seed, context): the same request gets the same answer in any order or process. Its random
draws are keyed by (seed, the context's episode and step, purpose) only, never by a number the
agent computed, so a confidence that differs in its last bits on another CPU changes no draw.

Every number of the judgement is a named weight in the `scoring:` section of
cooccurrence.yaml, beside the table (`ScoringWeights`); `judge` computes named terms (how related
what is seen in each image third is to the target, how much free space there is, how typical
the room is) and each action's score is its bias plus the weighted sum of its terms.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np
from pydantic import BaseModel, ConfigDict, ValidationError, model_validator

from objnav_mj.constants import HFOV_DEG, SCORE_KEYS
from objnav_mj.errors import format_validation_error
from objnav_mj.safe_io import read_regular
from objnav_mj.safe_yaml import load_yaml_text
from objnav_mj.seeding import stable_hash
from objnav_mj.vlm.backends.answer_text import full_cot_answer, text_reply
from objnav_mj.vlm.base import PerceptionContext, RegionDetection, VLMError, VLMReply, VLMRequest
from objnav_mj.vlm.map_image import OBSTACLE, STAIRS, UNKNOWN, has_stairs
from objnav_mj.vlm.prompts import action_phrase, target_name

PRIOR_NAME = "prior-scorer (no VLM)"
PRIOR_MODEL = "prior-cooccurrence-v1"
REGIONS = ("left", "center", "right")
DRAWS_PURPOSE = stable_hash("prior-scorer draws")
"""The last key of the scorer's random stream: apart from any other stream of the same seed."""
TABLE_FILE = "cooccurrence.yaml"
MAX_TABLE_BYTES = 1024 * 1024
"""Largest co-occurrence table read (the packaged one is a few kilobytes)."""

TERMS: tuple[str, ...] = (
    "related_center",  # relatedness to the target of what the centre third shows, 0..1
    "related_left",
    "related_right",
    "clearance_ahead",  # free space ahead, min(1, metres / clearance_norm_m)
    "clearance_left",  # best free space over the side rays
    "clearance_right",
    "room_typicality",  # how typical the target is in the named room, 0..1
    "boxed_in",  # 1 when blocked ahead and on both sides, else 0
    "unpromising",  # 1 - room_typicality when nothing related is in view, else 0
    "stairs_center",  # stairs seen in the centre third x (1 - room_typicality); storeys known
    "stairs_left",
    "stairs_right",
)
"""The named terms an action's score may weight (cooccurrence.yaml, scoring.actions)."""


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid")


class SizeFactor(_Model):
    """base + area * min(1, sqrt(pixel area) / saturation_px): bigger masks count more."""

    base: float
    area: float
    saturation_px: float

    def of(self, pixel_area: int) -> float:
        """The factor for a mask of `pixel_area` pixels."""
        return self.base + self.area * min(1.0, math.sqrt(max(pixel_area, 0)) / self.saturation_px)


class NarrowSpace(_Model):
    """A long, narrow free space (a corridor cue): narrower than max_width_m across at +-90 deg
    and open more than min_ahead_m ahead adds `bonus` to `room`'s evidence."""

    room: str
    bonus: float
    max_width_m: float
    min_ahead_m: float


class BlockedAhead(_Model):
    """An obstacle within `within_m` ahead multiplies forward by `forward_factor`."""

    within_m: float
    forward_factor: float


class TurningLoop(_Model):
    """The last `history` actions end in `alternating` L/R alternations or `repeated` equal
    turns, with `min_ahead_m` free ahead: forward gains `forward_bonus`, turns are scaled."""

    history: int
    alternating: int
    repeated: int
    min_ahead_m: float
    forward_bonus: float
    turn_factor: float


class ScoringWeights(_Model):
    """Every weight and threshold of the prior scorer's judgement (cooccurrence.yaml)."""

    min_confidence: float
    max_ray_m: float
    side_rays_deg: list[float]
    detection_weight: SizeFactor
    room_prior: dict[str, float]
    narrow_space: NarrowSpace
    unknown_typicality: float
    related_size: SizeFactor
    related_threshold: float
    clearance_norm_m: float
    boxed_in_m: float
    actions: dict[str, dict[str, float]]
    blocked_ahead: BlockedAhead
    target_ahead_forward: float
    turning_loop: TurningLoop
    fov_deg: float = HFOV_DEG  # the camera's horizontal field of view: the thirds' rays
    stairs_ray_m: float = 4.0  # stairs this far along a third's rays count as seen there
    stairs_rays: int = 5  # rays per third

    @model_validator(mode="after")
    def _check_actions(self) -> ScoringWeights:
        if sorted(self.actions) != sorted(SCORE_KEYS):
            raise ValueError(f"actions must be exactly {', '.join(SCORE_KEYS)}")
        for action, weights in self.actions.items():
            unknown = sorted(set(weights) - {"bias", *TERMS})
            if unknown or "bias" not in weights:
                raise ValueError(
                    f"actions.{action} needs a bias and terms from {', '.join(TERMS)}"
                    + (f" (unknown: {', '.join(unknown)})" if unknown else "")
                )
        return self

    def score(self, action: str, terms: dict[str, float]) -> float:
        """bias + weight * term for each term the action lists, added in the listed order."""
        weights = self.actions[action]
        total = weights["bias"]
        for name, weight in weights.items():
            if name != "bias":
                total += weight * terms[name]
        return total


def _read_table_text(path: Path | None) -> tuple[str, str]:
    if path is None:
        text = resources.files("objnav_mj.vlm").joinpath(TABLE_FILE).read_text()
        return f"objnav_mj/vlm/{TABLE_FILE}", text
    data = read_regular(Path(path), MAX_TABLE_BYTES, VLMError, "co-occurrence table")
    try:
        return str(path), data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise VLMError(f"{path}: not a text table (not UTF-8 at byte {exc.start})") from None


def _scoring(raw: object, where: str) -> ScoringWeights:
    try:
        return ScoringWeights.model_validate(raw)
    except ValidationError as exc:
        raise VLMError(format_validation_error(exc, f"{where}: scoring: ")) from None


@dataclass
class CooccurrenceTable:
    """category -> typicality per room type, in [0, 1] (cooccurrence.yaml)."""

    rooms: list[str]
    values: dict[str, np.ndarray]
    threshold: float
    scoring: ScoringWeights

    @classmethod
    def load(cls, path: Path | None = None) -> CooccurrenceTable:
        """Read and check the table and its scoring weights (a table file without a `scoring`
        section uses the packaged weights); errors name the file and the offending entry."""
        where, text = _read_table_text(path)
        raw = load_yaml_text(text, where, VLMError)
        try:
            rooms = [str(r) for r in raw["rooms"]]
            threshold = float(raw.get("can_be_found_threshold", 0.3))
            table = raw["table"]
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise VLMError(f"{where}: not a co-occurrence table ({exc!r})") from None
        values: dict[str, np.ndarray] = {}
        for category, row in table.items():
            arr = np.asarray(row, dtype=float)
            if arr.shape != (len(rooms),) or not np.all((arr >= 0) & (arr <= 1)):
                raise VLMError(
                    f"{where}: table.{category} must be {len(rooms)} values in [0, 1], got {row}"
                )
            values[str(category)] = arr
        if "scoring" in raw:
            scoring = _scoring(raw["scoring"], where)
        else:
            default_where, default_text = _read_table_text(None)
            scoring = _scoring(
                load_yaml_text(default_text, default_where, VLMError)["scoring"], default_where
            )
        return cls(rooms=rooms, values=values, threshold=threshold, scoring=scoring)

    def typical(self, category: str, room: str) -> float | None:
        """How typical `category` is in `room`; None when either is not in the table."""
        if category not in self.values or room not in self.rooms:
            return None
        return float(self.values[category][self.rooms.index(room)])

    def relatedness(self, category: str, target: str) -> float:
        """1 for the target itself, else cosine similarity of the two rows (0 if unknown)."""
        if category == target:
            return 1.0
        a, b = self.values.get(category), self.values.get(target)
        if a is None or b is None:
            return 0.0
        return float(a @ b / (np.linalg.norm(a) * np.linalg.norm(b) + 1e-9))


def _ray_values(context: PerceptionContext, angles: list[float], max_ray_m: float) -> np.ndarray:
    """(len(angles), steps): the map's value at the cells one cell apart along each map angle
    from the agent out to `max_ray_m`, UNKNOWN where a cell lies off the map."""
    grid, cell = context.obstacle_map, context.agent_cell
    ts = np.arange(1, int(max_ray_m * float(context.cells_per_metre)) + 1)
    rows = np.round(cell[0] + ts * np.array([[math.sin(a)] for a in angles])).astype(int)
    cols = np.round(cell[1] + ts * np.array([[math.cos(a)] for a in angles])).astype(int)
    inside = (rows >= 0) & (rows < grid.shape[0]) & (cols >= 0) & (cols < grid.shape[1])
    values = np.full(inside.shape, UNKNOWN, dtype=grid.dtype)
    values[inside] = grid[rows[inside], cols[inside]]
    return values


def clearance_m(context: PerceptionContext, angle: float, max_ray_m: float) -> float | None:
    """Free distance (m) from the agent along map angle `angle` until an obstacle cell, capped
    at `max_ray_m`; unknown cells count as open. None without a map."""
    out = clearances_m(context, [angle], max_ray_m)
    return None if out is None else out[0]


def clearances_m(
    context: PerceptionContext, angles: list[float], max_ray_m: float
) -> list[float] | None:
    """`clearance_m` along each of `angles`, the rays cast together (one array pass for all
    of a step's rays). None without a map."""
    grid = context.obstacle_map
    if grid is None or context.agent_cell is None:
        return None
    hit = _ray_values(context, angles, max_ray_m) == OBSTACLE
    first = np.argmax(hit, axis=1)
    cpm = float(context.cells_per_metre)
    return [float(first[i]) / cpm if hit[i, first[i]] else max_ray_m for i in range(len(angles))]


def stairs_in_thirds(
    context: PerceptionContext, fov_deg: float, max_ray_m: float, rays: int
) -> dict[str, float]:
    """Per image third, the share of its rays (over the agent's map, from the agent) that meet
    stair cells before an obstacle within `max_ray_m`; all 0 without a map."""
    out = {r: 0.0 for r in REGIONS}
    grid, cell = context.obstacle_map, context.agent_cell
    if grid is None or cell is None or not has_stairs(grid):
        return out
    half = math.radians(fov_deg) / 2.0
    edges = {"left": (half / 3, half), "center": (-half / 3, half / 3), "right": (-half, -half / 3)}
    angles = [
        context.agent_heading + float(a)
        for lo, hi in edges.values()
        for a in np.linspace(lo, hi, rays)
    ]
    values = _ray_values(context, angles, max_ray_m)  # every ray of the step at once
    before_obstacle = ~np.logical_or.accumulate(values == OBSTACLE, axis=1)
    meets = ((values == STAIRS) & before_obstacle).any(axis=1).reshape(len(edges), rays)
    for region, hits in zip(edges, meets, strict=True):
        out[region] = int(hits.sum()) / rays
    return out


def turning_loop(action_history: list[str], loop: TurningLoop) -> bool:
    """Whether the recent actions alternate left/right or repeat one turn (the agent is stuck
    turning in place), judged from the prompt's action words."""
    hist = [action_phrase(a) for a in action_history[-loop.history :]]
    last = hist[-loop.alternating :]
    alternating = len(last) == loop.alternating and all(
        {a, b} == {"turn left", "turn right"} for a, b in zip(last, last[1:], strict=False)
    )
    repeated = (
        len(hist) >= loop.repeated
        and len(set(hist[-loop.repeated :])) == 1
        and hist[-1].startswith("turn")
    )
    return alternating or repeated


@dataclass(frozen=True)
class FreeSpace:
    """Free space around the agent from its obstacle map (defaults without a map)."""

    have_map: bool
    ahead_m: float
    side_m: dict[str, float]
    narrow: bool
    boxed: bool


@dataclass
class PriorJudgement:
    """Everything the scorer decided for one request, before it is written as text."""

    room: str
    room_reason: str
    can_be_found: bool
    can_reason: str
    found: bool
    scores: dict[str, float]
    action: str
    action_reason: str
    format_error: bool


class PriorBackend:
    """Co-occurrence + free-space scorer answering in the Full-CoT format (not a VLM)."""

    name = PRIOR_NAME
    reads_images = False  # it reads the PerceptionContext, never pixels
    model = PRIOR_MODEL

    def __init__(
        self,
        seed: int = 0,
        room_error: float = 0.10,
        can_be_found_error: float = 0.05,
        found_error: float = 0.05,
        score_noise: float = 0.05,
        format_error: float = 0.02,
        table: CooccurrenceTable | None = None,
    ) -> None:
        self.seed = int(seed)
        self.room_error = room_error
        self.can_be_found_error = can_be_found_error
        self.found_error = found_error
        self.score_noise = score_noise
        self.format_error = format_error
        self.table = table or CooccurrenceTable.load()

    def rng(self, context: PerceptionContext) -> np.random.Generator:
        """The draws of one answer: keyed by (seed, episode, step, purpose), all integers the
        agent's arithmetic cannot touch (bench builds one backend per episode, seeded with the
        episode seed; a served scorer tells episodes apart by the context's `episode`)."""
        episode = [] if context.episode is None else [int(context.episode)]
        return np.random.default_rng([self.seed, *episode, int(context.step), DRAWS_PURPOSE])

    def judge(self, context: PerceptionContext, rng: np.random.Generator) -> PriorJudgement:
        """Room, can-be-found, found and the four scores from the context."""
        table, target, w = self.table, context.target, self.table.scoring
        dets = [d for d in context.detections if d.confidence >= w.min_confidence]
        space = self._free_space(context)
        room, room_reason = self._name_room(dets, space)
        if rng.random() < self.room_error:
            others = [r for r in table.rooms if r != room]
            room = others[int(rng.integers(len(others)))]
        typical = table.typical(target, room)
        p_room = w.unknown_typicality if typical is None else typical
        can_be_found = p_room >= table.threshold
        can_reason = (
            f"A {target_name(target)} is {'often' if can_be_found else 'rarely'} found in a {room}."
        )
        if rng.random() < self.can_be_found_error:
            can_be_found = not can_be_found
        rel, target_regions = self._relatedness(dets, target)
        found = bool(target_regions)
        if rng.random() < self.found_error:
            found = not found
        terms = {
            "related_center": rel["center"],
            "related_left": rel["left"],
            "related_right": rel["right"],
            "clearance_ahead": min(1.0, space.ahead_m / w.clearance_norm_m),
            "clearance_left": min(1.0, space.side_m["left"] / w.clearance_norm_m),
            "clearance_right": min(1.0, space.side_m["right"] / w.clearance_norm_m),
            "room_typicality": p_room,
            "boxed_in": 1.0 if space.boxed else 0.0,
            "unpromising": (1.0 - p_room) if max(rel.values()) < w.related_threshold else 0.0,
        }
        # stairs lead to another floor: worth going when the target is not typical here (only
        # said when the agent can tell floors apart: its context names the storey)
        stairs = (
            stairs_in_thirds(context, w.fov_deg, w.stairs_ray_m, w.stairs_rays)
            if context.storey is not None
            else dict.fromkeys(REGIONS, 0.0)
        )
        for region in REGIONS:
            terms[f"stairs_{region}"] = stairs[region] * (1.0 - p_room)
        scores = {a: w.score(a, terms) for a in SCORE_KEYS}
        if space.have_map and space.ahead_m < w.blocked_ahead.within_m:
            scores["forward"] *= w.blocked_ahead.forward_factor
        if "center" in target_regions:
            scores["forward"] = max(scores["forward"], w.target_ahead_forward)
        looping = turning_loop(context.action_history, w.turning_loop)
        if looping and space.ahead_m >= w.turning_loop.min_ahead_m:
            scores["forward"] += w.turning_loop.forward_bonus
            scores["turn_left"] *= w.turning_loop.turn_factor
            scores["turn_right"] *= w.turning_loop.turn_factor
        noise = rng.normal(0.0, self.score_noise, size=len(SCORE_KEYS)) if self.score_noise else 0
        raw = np.clip(np.array([scores[a] for a in SCORE_KEYS]) + noise, 0.01, None)
        raw = raw / raw.sum()
        final = {a: round(float(v), 2) for a, v in zip(SCORE_KEYS, raw, strict=True)}
        action = max(SCORE_KEYS, key=lambda a: final[a])
        reason = self._action_reason(action, rel, space.boxed, looping)
        return PriorJudgement(
            room=room,
            room_reason=room_reason,
            can_be_found=can_be_found,
            can_reason=can_reason,
            found=found,
            scores=final,
            action=action,
            action_reason=reason,
            format_error=bool(rng.random() < self.format_error),
        )

    def _free_space(self, context: PerceptionContext) -> FreeSpace:
        """Clearance ahead and per side along rays over the agent's own obstacle map."""
        w = self.table.scoring
        h = context.agent_heading
        left = [h + math.radians(a) for a in w.side_rays_deg]
        right = [h - math.radians(a) for a in w.side_rays_deg]
        rays = clearances_m(context, [h, *left, *right], w.max_ray_m)
        if rays is None:  # no map: nothing is narrow or boxed in
            return FreeSpace(False, 1.0, {"left": 1.0, "right": 1.0}, False, False)
        ahead_m, n = rays[0], len(w.side_rays_deg)
        left_m, right_m = rays[1 : 1 + n], rays[1 + n :]
        side_m = {"left": max(left_m), "right": max(right_m)}
        width_m = left_m[-1] + right_m[-1]  # across the agent along its last side rays
        narrow = width_m < w.narrow_space.max_width_m and ahead_m > w.narrow_space.min_ahead_m
        boxed = max(ahead_m, side_m["left"], side_m["right"]) < w.boxed_in_m
        return FreeSpace(True, ahead_m, side_m, narrow, boxed)

    def _name_room(self, dets: list[RegionDetection], space: FreeSpace) -> tuple[str, str]:
        """The room whose table rows the detections support most, and why."""
        table, w = self.table, self.table.scoring
        evidence = np.zeros(len(table.rooms))
        seen: list[str] = []
        for d in dets:
            row = table.values.get(d.category)
            if row is not None:
                evidence += d.confidence * w.detection_weight.of(d.pixel_area) * row
                if d.category not in seen:
                    seen.append(d.category)
        for name, prior in w.room_prior.items():
            if name in table.rooms:
                bonus = (
                    w.narrow_space.bonus if space.narrow and name == w.narrow_space.room else 0.0
                )
                evidence[table.rooms.index(name)] += prior + bonus
        room = table.rooms[int(np.argmax(evidence))]
        if seen:
            names = ", ".join(s.replace("_", " ") for s in seen)
            return room, f"I can see {names}, typical of a {room}."
        if space.narrow:
            return room, "No furniture is visible and the free space ahead is long and narrow."
        return room, "No furniture is visible, so this is a guess."

    def _relatedness(
        self, dets: list[RegionDetection], target: str
    ) -> tuple[dict[str, float], list[str]]:
        """Per image third, the best relatedness to the target of what it shows (bigger masks
        count more); and the thirds that show the target itself."""
        rel = {r: 0.0 for r in REGIONS}
        target_regions: list[str] = []
        for d in dets:
            if d.region not in rel:
                continue
            size = self.table.scoring.related_size.of(d.pixel_area)
            rel[d.region] = max(rel[d.region], self.table.relatedness(d.category, target) * size)
            if d.category == target:
                target_regions.append(d.region)
        return rel, target_regions

    def _action_reason(self, action: str, rel: dict[str, float], boxed: bool, looping: bool) -> str:
        """The sentence explaining the recommended action."""
        related = self.table.scoring.related_threshold
        reasons = {
            "forward": "the way ahead is open"
            + (
                " and objects related to the target are in front"
                if rel["center"] >= related
                else ""
            ),
            "turn_left": "objects related to the target are on the left"
            if rel["left"] >= related
            else "there is open space to the left",
            "turn_right": "objects related to the target are on the right"
            if rel["right"] >= related
            else "there is open space to the right",
            "backward": "the robot is boxed in" if boxed else "this area is unpromising",
        }
        text = reasons[action]
        if looping:
            text += "; the recent actions show a loop, so keep moving forward"
        return text.capitalize() + "."

    def complete(self, request: VLMRequest) -> VLMReply:
        """Full-CoT text from the context; without a context an uninformed, uniform answer."""
        t0 = time.perf_counter()
        ctx = request.context
        if ctx is None:
            text = full_cot_answer(
                "target",
                "unknown",
                "No perception context was sent, so the prior scorer cannot judge the scene.",
                None,
                "Unknown without a perception context.",
                None,
                "forward",
                "Without a perception context all actions score the same.",
                {a: 0.25 for a in SCORE_KEYS},
            )
        else:
            j = self.judge(ctx, self.rng(ctx))
            text = full_cot_answer(
                ctx.target,
                j.room,
                j.room_reason,
                j.can_be_found,
                j.can_reason,
                j.found,
                j.action,
                j.action_reason,
                None if j.format_error else j.scores,
            )
        return text_reply(request, text, t0, self.name, self.model)
