"""The learned frontier prior's parts: sightings, frontier features, the model card, the ranking."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from agent_testkit import INTR, corridor, episode_state

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.detector import DetectionInfo
from objnav_mj.agent.exploration import PriorRankedFrontier, ValueMapFrontier, make_strategy
from objnav_mj.agent.frontier_features import FrontierFeatureSpec
from objnav_mj.agent.frontier_prior import (
    DEFAULT_MODEL,
    FrontierPrior,
    FrontierPriorCard,
    FrontierPriorError,
    load_frontier_prior,
)
from objnav_mj.agent.sightings import CELL_M, Sightings
from objnav_mj.onnx_session import card_path_for
from objnav_mj.types import Detection

ORIGIN = np.zeros(2)


def _info(category: str, distance: float, column: float) -> DetectionInfo:
    det = Detection(category, 0.9, np.zeros((2, 2), bool))
    return DetectionInfo(det, pixel_area=400, distance=distance, region="center", column=column)


def test_a_sighting_lands_along_its_ray_at_its_depth_and_far_ones_are_dropped():
    s = Sightings(("bed", "sofa"))
    ahead = _info("bed", 3.0, INTR.cx)  # straight ahead, 3 m
    left = _info("sofa", 2.0, INTR.cx - INTR.fx)  # 45 degrees to the left, 2 m deep
    s.add(
        0,
        [ahead, left, _info("bed", 9.0, INTR.cx), _info("chair", 1.0, INTR.cx)],
        INTR,
        ORIGIN,
        math.pi / 2,
    )  # facing +y
    beds, sofas = s.points(0, 0), s.points(0, 1)
    assert len(beds) == 1 and len(sofas) == 1  # the 9 m bed and the unknown chair are gone
    assert beds[0] == pytest.approx([0.0, 3.0], abs=CELL_M)
    assert sofas[0] == pytest.approx([-2.0, 2.0], abs=CELL_M)  # left of +y is -x
    near = s.nearest(0, np.array([[0.0, 3.0], [10.0, 10.0]]))
    assert near[0, 0] < CELL_M and near[1, 0] > 10
    assert np.isinf(s.nearest(1, np.array([[0.0, 3.0]]))).all()  # nothing seen upstairs
    assert s.seen_anywhere().tolist() == [True, True]


def test_the_same_place_seen_twice_is_one_point():
    s = Sightings(("bed",))
    for _ in range(5):
        s.add(0, [_info("bed", 3.0, INTR.cx)], INTR, ORIGIN, 0.0)
    assert len(s.points(0, 0)) == 1


def _card(tmp_path: Path, **change: object) -> Path:
    raw = json.loads(card_path_for(DEFAULT_MODEL).read_text())
    raw.update(change)
    path = tmp_path / "frontier_prior.json"
    path.write_text(json.dumps(raw))
    return path


def test_the_packaged_card_matches_the_code_and_a_stale_one_is_refused(tmp_path: Path):
    card = FrontierPriorCard.load(card_path_for(DEFAULT_MODEL))
    assert card.spec.names == FrontierFeatureSpec(card.spec.categories).names
    stale = _card(tmp_path, feature_names=list(card.spec.names[:-1]))
    with pytest.raises(FrontierPriorError, match="feature_names differ"):
        FrontierPriorCard.load(stale)
    with pytest.raises(FrontierPriorError, match="metres_per_unit"):
        FrontierPriorCard.load(_card(tmp_path, metres_per_unit=-1))
    with pytest.raises(FrontierPriorError, match="not found"):
        FrontierPrior(tmp_path / "missing.onnx")


def test_predictions_are_non_negative_centimetres_and_follow_the_features():
    prior = load_frontier_prior()
    x = np.zeros((3, prior.spec.size), np.float32)
    x[1, prior.spec.names.index("path")] = 2.0
    x[2, prior.spec.names.index("line")] = 2.0
    out = prior.remaining(x)
    assert out.shape == (3,) and (out >= 0).all()
    assert np.allclose(out, np.round(out, 2))
    assert prior.remaining(x[:1])[0] == out[0]  # one row or many: the same answer


def test_full_with_a_prior_ranks_by_path_plus_predicted_metres():
    cfg = AgentConfig(variant="full")
    state = episode_state(cfg)
    prior = load_frontier_prior()
    state.sightings = Sightings(prior.spec.categories)
    assert isinstance(make_strategy("full", state, frontier_prior=prior), PriorRankedFrontier)
    assert type(make_strategy("full", state)) is ValueMapFrontier
    corridor(state, x0=-1.0, x1=4.0)
    strategy = PriorRankedFrontier(state, prior)
    seen: list[tuple[list, np.ndarray]] = []
    strategy.on_ranked = lambda fs, x: seen.append((fs, x))
    strategy.act(ORIGIN, 0.0, blocked=False)
    (frontiers, feats) = seen[0]
    assert feats.shape == (len(frontiers), prior.spec.size) == (2, prior.spec.size)
    rest = prior.remaining(feats)
    totals = [-(f.distance + r) for f, r in zip(frontiers, rest, strict=True)]
    chosen = frontiers[int(np.argmax(totals))]
    assert state.navigator.waypoint == chosen.xy
    assert state.navigator.waypoint_value == pytest.approx(max(totals), abs=0.01)


def test_a_selection_computes_its_frontier_features_once(monkeypatch: pytest.MonkeyPatch):
    """The ranking and a data builder's hook read the same features: one computation."""
    from objnav_mj.agent import exploration

    calls: list[int] = []
    real = exploration.frontier_features

    def counted(*args, **kwargs):  # noqa: ANN002, ANN003, ANN202
        calls.append(1)
        return real(*args, **kwargs)

    monkeypatch.setattr(exploration, "frontier_features", counted)
    state = episode_state(AgentConfig(variant="full"))
    prior = load_frontier_prior()
    state.sightings = Sightings(prior.spec.categories)
    corridor(state, x0=-1.0, x1=4.0)
    strategy = PriorRankedFrontier(state, prior)
    seen: list[np.ndarray] = []
    strategy.on_ranked = lambda fs, x: seen.append(x)
    strategy.act(ORIGIN, 0.0, blocked=False)
    assert len(calls) == 1 and len(seen) == 1
    # a new selection (another frontier list) computes afresh
    state.navigator.since_plan = 10**6
    strategy.act(ORIGIN, 0.0, blocked=False)
    assert len(calls) == 2 and len(seen) == 2
