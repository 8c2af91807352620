"""The prior scorer's stairs terms: stairs seen in a third lead to another floor, worth going
to when the target is not typical here, and only said when the agent can tell floors apart.
The shipped table leaves them unweighted (docs/vlm.md); a table that weights them uses them."""

from __future__ import annotations

import dataclasses
import math
from importlib.resources import files

import numpy as np
import pytest

from objnav_mj.constants import HFOV_DEG
from objnav_mj.vlm import PerceptionContext, VLMRequest, parse_response
from objnav_mj.vlm.backends.prior import CooccurrenceTable, PriorBackend, stairs_in_thirds
from objnav_mj.vlm.map_image import FREE, OBSTACLE, STAIRS

EXACT = dict(room_error=0, can_be_found_error=0, found_error=0, score_noise=0, format_error=0)


def _ctx(grid: np.ndarray, storey: int | None = 0, heading: float = 0.0) -> PerceptionContext:
    return PerceptionContext(
        target="bed",
        obstacle_map=grid,
        agent_cell=(100, 100),
        agent_heading=heading,
        storey=storey,
    )


def _stairs_ahead(at_cells: int = 40, wall_before: bool = False) -> np.ndarray:
    """Open floor with a flight `at_cells` (20 per metre) along +x, across the centre third."""
    grid = np.full((200, 200), FREE, np.uint8)
    grid[90:111, 100 + at_cells : 100 + at_cells + 10] = STAIRS
    if wall_before:
        grid[:, 100 + at_cells - 5] = OBSTACLE
    return grid


def _stairs_table(tmp_path) -> CooccurrenceTable:
    """The shipped table with 0.4 on each stairs term."""
    import yaml

    raw = yaml.safe_load(files("objnav_mj.vlm").joinpath("cooccurrence.yaml").read_text())
    actions = raw["scoring"]["actions"]
    actions["forward"]["stairs_center"] = 0.4
    actions["turn_left"]["stairs_left"] = 0.4
    actions["turn_right"]["stairs_right"] = 0.4
    path = tmp_path / "stairs.yaml"
    path.write_text(yaml.safe_dump(raw))
    return CooccurrenceTable.load(path)


def _scores(ctx: PerceptionContext, table: CooccurrenceTable | None = None) -> dict[str, float]:
    backend = PriorBackend(**EXACT, table=table)
    reply = backend.complete(VLMRequest(prompt="p", images=[], context=ctx))
    return parse_response(reply.text).scores


def test_stairs_are_found_in_the_third_they_lie_in():
    ctx = _ctx(_stairs_ahead())
    shares = stairs_in_thirds(ctx, HFOV_DEG, 4.0, 5)
    assert shares["center"] == 1.0 and shares["left"] <= 0.2 and shares["right"] <= 0.2
    turned = dataclasses.replace(ctx, agent_heading=-math.radians(26.0))  # stairs to the left
    shares = stairs_in_thirds(turned, HFOV_DEG, 4.0, 5)
    assert shares["left"] > 0 and shares["right"] == 0.0


@pytest.mark.parametrize(
    "grid", [_stairs_ahead(at_cells=100), _stairs_ahead(wall_before=True)], ids=["far", "walled"]
)
def test_stairs_too_far_or_behind_a_wall_are_not_seen(grid):
    assert stairs_in_thirds(_ctx(grid), HFOV_DEG, 4.0, 5)["center"] == 0.0


def test_weighted_stairs_ahead_raise_forward_when_storeys_are_known(tmp_path):
    table = _stairs_table(tmp_path)
    plain = _scores(_ctx(np.full((200, 200), FREE, np.uint8)), table)
    stairs = _scores(_ctx(_stairs_ahead()), table)
    assert stairs["forward"] > plain["forward"] + 0.05


def test_without_storeys_or_weights_the_stairs_change_nothing(tmp_path):
    table = _stairs_table(tmp_path)
    plain = _scores(_ctx(np.full((200, 200), FREE, np.uint8), storey=None), table)
    assert _scores(_ctx(_stairs_ahead(), storey=None), table) == plain
    shipped = _scores(_ctx(np.full((200, 200), FREE, np.uint8)))
    assert _scores(_ctx(_stairs_ahead())) == shipped


def _walked_thirds(ctx: PerceptionContext, fov_deg: float, max_ray_m: float, rays: int) -> dict:
    """stairs_in_thirds by walking each ray cell by cell (the definition, one ray at a time)."""
    half = math.radians(fov_deg) / 2.0
    edges = {"left": (half / 3, half), "center": (-half / 3, half / 3), "right": (-half, -half / 3)}
    grid, (r0, c0) = ctx.obstacle_map, ctx.agent_cell
    steps = int(max_ray_m * float(ctx.cells_per_metre))
    out = {}
    for region, (lo, hi) in edges.items():
        hits = 0
        for a in np.linspace(lo, hi, rays):
            angle = ctx.agent_heading + float(a)
            for t in range(1, steps + 1):
                r, c = round(r0 + t * math.sin(angle)), round(c0 + t * math.cos(angle))
                if not (0 <= r < grid.shape[0] and 0 <= c < grid.shape[1]):
                    continue
                if grid[r, c] == OBSTACLE:
                    break
                if grid[r, c] == STAIRS:
                    hits += 1
                    break
        out[region] = hits / rays
    return out


def test_stairs_in_thirds_matches_walking_each_ray() -> None:
    """The rays cast together give each third the same share as walking them one by one,
    off-map cells, walls and a start outside the map included."""
    rng = np.random.default_rng(7)
    hits = 0
    for _ in range(200):
        h, w = (int(v) for v in rng.integers(5, 60, 2))
        grid = rng.choice([0, FREE, OBSTACLE, STAIRS], size=(h, w), p=[0.3, 0.4, 0.2, 0.1])
        ctx = dataclasses.replace(
            _ctx(grid.astype(np.uint8), heading=float(rng.uniform(-math.pi, math.pi))),
            agent_cell=(int(rng.integers(-3, h + 3)), int(rng.integers(-3, w + 3))),
        )
        args = (
            ctx,
            float(rng.uniform(40, 120)),
            float(rng.uniform(0.5, 3.0)),
            int(rng.integers(1, 6)),
        )
        shares = stairs_in_thirds(*args)
        assert shares == pytest.approx(_walked_thirds(*args))
        hits += any(shares.values())
    assert hits > 50  # the maps do put stairs in view
