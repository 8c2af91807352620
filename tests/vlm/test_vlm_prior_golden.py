"""The prior scorer's answers are frozen: refactoring its weights must not change one byte.

`golden/prior_answers.sha256` is the digest of its answer texts on 600 seeded random contexts
(detections of any category in any third, obstacle maps with and without walls close by,
turning loops, all error rates on and off). A change to any weight, term or rule, or to how
its random draws are keyed (seed, episode, step), changes the digest.
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

from objnav_mj.vlm.backends.prior import CooccurrenceTable, PriorBackend
from objnav_mj.vlm.base import PerceptionContext, RegionDetection, VLMRequest

GOLDEN = Path(__file__).parent / "golden" / "prior_answers.sha256"
TARGETS = ("chair", "sofa", "bed", "toilet", "tv_monitor", "plant")
ACTIONS = ("turn_left", "turn_right", "move_forward", "TURN_LEFT", "MOVE_FORWARD", "stop")


def random_requests(n: int, categories: list[str]) -> Iterator[tuple[dict, VLMRequest]]:
    """(backend keyword arguments, request) pairs from a fixed seed."""
    rng = np.random.default_rng(123)
    for i in range(n):
        dets = [
            RegionDetection(
                str(rng.choice(categories)),
                str(rng.choice(["left", "center", "right", "up"])),
                int(rng.integers(0, 20000)),
                float(rng.uniform(0.5, 5)),
                float(rng.uniform(0, 1)),
            )
            for _ in range(int(rng.integers(0, 7)))
        ]
        grid = cell = None
        if rng.random() < 0.8:
            h, w = int(rng.integers(20, 120)), int(rng.integers(20, 120))
            grid = rng.choice(np.array([0, 1, 2], np.uint8), size=(h, w), p=[0.3, 0.6, 0.1])
            if rng.random() < 0.3:  # a wall close by
                grid[:, :] = 1
                r0 = int(rng.integers(0, h))
                grid[max(0, r0 - 2) : r0 + 2, :] = 2
            cell = (int(rng.integers(0, h)), int(rng.integers(0, w)))
        n_hist = int(rng.integers(0, 14))
        if rng.random() < 0.3:
            hist = ["turn_left", "turn_right"] * 7
        elif rng.random() < 0.3:
            hist = ["turn_left"] * 8
        else:
            hist = [str(rng.choice(ACTIONS)) for _ in range(n_hist)]
        ctx = PerceptionContext(
            str(rng.choice(TARGETS)),
            dets,
            grid,
            cell,
            float(rng.uniform(-math.pi, math.pi)),
            20.0,
            hist[:n_hist],
            int(rng.integers(0, 500)),
        )
        seed = int(rng.integers(0, 5))
        exact = {"room_error": 0, "can_be_found_error": 0, "found_error": 0, "score_noise": 0}
        kwargs = {"seed": seed} if rng.random() < 0.5 else {"seed": seed, **exact}
        yield kwargs, VLMRequest(prompt=f"p{i % 7}", context=ctx)


def answers_digest(make: Callable[..., object], table: object, n: int = 600) -> str:
    """sha256 over the answer texts of `make(table=table, **kwargs)` on the random requests."""
    digest = hashlib.sha256()
    categories = [*table.values, "unknown_thing"]  # type: ignore[attr-defined]
    for kwargs, request in random_requests(n, categories):
        digest.update(make(table=table, **kwargs).complete(request).text.encode())
    return digest.hexdigest()


def test_prior_answers_match_the_frozen_digest():
    assert answers_digest(PriorBackend, CooccurrenceTable.load()) == GOLDEN.read_text().strip()


def test_digest_sees_a_one_weight_change():
    table = CooccurrenceTable.load()
    table.scoring.actions["backward"]["unpromising"] = 0.21
    assert answers_digest(PriorBackend, table, n=200) != answers_digest(
        PriorBackend, CooccurrenceTable.load(), n=200
    )
