"""The privileged `oracle` / `oracle_rooms` VLM backends: perfect scores, written as text.

They answer the agent's prompts with what a perfect scorer would say about each image region:
how much nearer the goal (`oracle`: the nearest goal view point; `oracle_rooms`: the nearest
room of a type the target is typical of) the agent gets by going that way. Each region's rays
(the image thirds' bearings for forward / turn_left / turn_right, the same width behind for
backward) are cast over the true navigable grid of the agent's storey up to the camera's depth
range; a ray's progress is the geodesic at the agent minus that at the ray's farthest free
point, a region's the best of its rays, and its score 0.5 + 0.5 * progress / range in [0, 1].
`vlm.oracle_noise` n mixes in seeded noise, (1 - n) * score + n * U(0, 1), the noise drawn from
(episode seed, step): the quality dial of the headroom table. The answer goes out in the
Full-CoT format, so the parser, the value map and the frontier selection handle it as a real
VLM's. Ground truth comes from the bench (`EpisodeTruth`); the agent sees only the reply.
"""

from __future__ import annotations

import math
import time

import numpy as np

from objnav_mj.constants import SCORE_KEYS
from objnav_mj.sim.ground_truth import EpisodeTruth
from objnav_mj.vlm.backends.answer_text import full_cot_answer, text_reply
from objnav_mj.vlm.base import VLMReply, VLMRequest
from objnav_mj.vlm.config import VLMConfig

RAYS_PER_REGION = 5


def region_bearings(hfov: float) -> dict[str, np.ndarray]:
    """Ray bearings (radians from the heading, left positive) of each action's region: the
    image third it names (forward the centre third), backward the same width straight behind."""
    third = hfov / 3.0
    centres = {"forward": 0.0, "turn_left": third, "turn_right": -third, "backward": math.pi}
    offsets = ((np.arange(RAYS_PER_REGION) + 0.5) / RAYS_PER_REGION - 0.5) * third
    return {a: centres[a] + offsets for a in SCORE_KEYS}


class OracleBackend:
    """Scores from the true geodesic progress per image region (privileged)."""

    reads_images = False  # it reads the agent's pose from the PerceptionContext, never pixels

    def __init__(
        self, truth: EpisodeTruth, rooms: bool, noise: float, seed: int, hfov: float, range_m: float
    ) -> None:
        self.truth = truth
        self.rooms = rooms
        self.noise = float(noise)
        self.seed = int(seed)
        self.bearings = region_bearings(hfov)
        self.range_m = float(range_m)
        self.name = f"{'oracle_rooms' if rooms else 'oracle'} (privileged, not a VLM)"
        self.model = "oracle-room-geodesic" if rooms else "oracle-goal-geodesic"

    def true_scores(self) -> dict[str, float]:
        """Each action's score from the geodesic progress of its region's best ray."""
        truth = self.truth
        field = truth.room_field() if self.rooms else truth.env.goal_field
        xy, heading = truth.pose()
        here = float(truth.geodesic(field, xy)[0])
        if not math.isfinite(here):
            return dict.fromkeys(SCORE_KEYS, 0.5)
        out = {}
        for action, bearings in self.bearings.items():
            ends = np.array([truth.free_run(xy, heading + b, self.range_m) for b in bearings])
            rest = truth.geodesic(field, ends)
            progress = float(np.max(here - rest))  # an unreachable end (inf) counts -inf
            out[action] = float(np.clip(0.5 + 0.5 * progress / self.range_m, 0.0, 1.0))
        return out

    def scores(self, step: int) -> dict[str, float]:
        """The true scores mixed with this step's seeded noise (`oracle_noise`)."""
        clean = self.true_scores()
        if self.noise <= 0.0:
            return clean
        u = np.random.default_rng([self.seed, int(step)]).random(len(SCORE_KEYS))
        return {
            a: (1.0 - self.noise) * clean[a] + self.noise * float(v)
            for a, v in zip(SCORE_KEYS, u, strict=True)
        }

    def complete(self, request: VLMRequest) -> VLMReply:
        """A Full-CoT answer with the oracle's scores (found: the agent detected the target)."""
        t0 = time.perf_counter()
        ctx = request.context
        target = ctx.target if ctx is not None else self.truth.env.episode.object_category
        step = ctx.step if ctx is not None else 0
        scores = self.scores(step)
        found = ctx is not None and any(d.category == target for d in ctx.detections)
        best = max(SCORE_KEYS, key=lambda a: scores[a])
        goal = "the nearest room where it is usually kept" if self.rooms else "the target"
        text = full_cot_answer(
            target,
            "unknown",
            "The oracle does not name rooms.",
            None,
            "The oracle scores the way, not the room.",
            found,
            best,
            f"Going this way brings the agent nearest to {goal} (true geodesic).",
            scores,
        )
        return text_reply(request, text, t0, self.name, self.model)


def build_oracle(config: VLMConfig, truth: EpisodeTruth) -> OracleBackend:
    """`oracle` or `oracle_rooms` for the episode `truth` is bound to (seeded per episode)."""
    sim = truth.env.config
    return OracleBackend(
        truth,
        rooms=config.backend == "oracle_rooms",
        noise=config.oracle_noise,
        seed=config.seed,
        hfov=sim.hfov,
        range_m=sim.max_depth,
    )
