"""The offline prior scorer: room naming, judgements, action scores, error rates, determinism."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from objnav_mj.vlm import (
    PerceptionContext,
    RegionDetection,
    VLMConfig,
    VLMError,
    VLMRequest,
    make_backend,
    parse_response,
)
from objnav_mj.vlm.backends.prior import CooccurrenceTable, PriorBackend, clearance_m
from objnav_mj.vlm.map_image import FREE, OBSTACLE

EXACT = dict(room_error=0, can_be_found_error=0, found_error=0, score_noise=0, format_error=0)


def _open_map() -> np.ndarray:
    return np.full((200, 200), FREE, np.uint8)


def _ask(backend: PriorBackend, ctx: PerceptionContext):
    reply = backend.complete(VLMRequest(prompt="p", images=[], context=ctx))
    return parse_response(reply.text), reply


def _ctx(target, dets, grid=None, heading=0.0, history=(), step=0):
    return PerceptionContext(
        target=target,
        detections=[RegionDetection(c, r, a, 2.0) for c, r, a in dets],
        obstacle_map=_open_map() if grid is None else grid,
        agent_cell=(100, 100),
        agent_heading=heading,
        action_history=list(history),
        step=step,
    )


def test_name_says_it_is_not_a_vlm():
    backend = make_backend(VLMConfig())
    assert "no VLM" in backend.name and "prior" in backend.name


@pytest.mark.parametrize(
    "dets, room",
    [
        ([("bed", "center", 9000), ("nightstand", "left", 2000)], "bedroom"),
        ([("toilet", "left", 4000), ("sink", "right", 3000)], "bathroom"),
        ([("refrigerator", "center", 8000), ("stove", "right", 4000)], "kitchen"),
        ([("sofa", "center", 9000), ("coffee_table", "center", 3000)], "living room"),
        ([("desk", "center", 6000), ("bookshelf", "left", 6000)], "office"),
    ],
)
def test_room_from_cooccurrence(dets, room):
    answer, _ = _ask(PriorBackend(**EXACT), _ctx("chair", dets))
    assert answer.ok and answer.room_type == room


def test_narrow_empty_space_is_a_corridor():
    grid = np.full((200, 200), OBSTACLE, np.uint8)
    grid[95:106, :] = FREE  # 0.55 m wide, long along +x
    answer, _ = _ask(PriorBackend(**EXACT), _ctx("bed", [], grid=grid))
    assert answer.room_type == "corridor"


def test_can_be_found_follows_the_table():
    kitchen = [("refrigerator", "center", 8000), ("stove", "right", 4000)]
    assert _ask(PriorBackend(**EXACT), _ctx("toilet", kitchen))[0].can_be_found is False
    assert _ask(PriorBackend(**EXACT), _ctx("chair", kitchen))[0].can_be_found is True


def test_target_in_the_centre_means_found_and_forward():
    answer, _ = _ask(PriorBackend(**EXACT), _ctx("tv_monitor", [("tv_monitor", "center", 5000)]))
    assert answer.found is True
    assert answer.best_action() == "forward" and answer.recommended_action == "forward"
    assert answer.scores["forward"] > 0.5


@pytest.mark.parametrize("side, action", [("left", "turn_left"), ("right", "turn_right")])
def test_turn_towards_related_objects(side, action):
    answer, _ = _ask(PriorBackend(**EXACT), _ctx("bed", [("nightstand", side, 5000)]))
    assert answer.found is False
    assert answer.best_action() == action


def test_wall_ahead_suppresses_forward():
    grid = _open_map()
    grid[:, 104:] = OBSTACLE  # 0.2 m ahead along +x
    blocked, _ = _ask(PriorBackend(**EXACT), _ctx("bed", [], grid=grid))
    open_, _ = _ask(PriorBackend(**EXACT), _ctx("bed", []))
    assert blocked.scores["forward"] < 0.5 * open_.scores["forward"]


def test_boxed_in_means_backward():
    grid = _open_map()
    grid[:, 106:] = OBSTACLE
    grid[106:, :] = OBSTACLE
    grid[:95, :] = OBSTACLE
    answer, _ = _ask(PriorBackend(**EXACT), _ctx("bed", [], grid=grid))
    assert answer.best_action() == "backward"


def test_turning_loop_pushes_forward():
    loop = ["TURN_LEFT", "TURN_RIGHT", "TURN_LEFT", "TURN_RIGHT"]
    plain, _ = _ask(PriorBackend(**EXACT), _ctx("bed", [("nightstand", "left", 5000)]))
    looped, _ = _ask(
        PriorBackend(**EXACT), _ctx("bed", [("nightstand", "left", 5000)], history=loop)
    )
    assert looped.scores["forward"] > plain.scores["forward"]
    assert looped.scores["turn_left"] < plain.scores["turn_left"]


def test_clearance_along_a_ray():
    grid = _open_map()
    grid[100, 130] = OBSTACLE  # 30 cells = 1.5 m along +x
    ctx = _ctx("bed", [], grid=grid)
    assert clearance_m(ctx, 0.0, 3.0) == pytest.approx(1.45, abs=0.06)
    assert clearance_m(ctx, math.pi, 3.0) == 3.0
    assert clearance_m(ctx, math.pi, 2.0) == 2.0


def test_deterministic_given_seed_and_request():
    ctx = _ctx("bed", [("nightstand", "left", 5000)], step=7)
    a = PriorBackend(seed=3).complete(VLMRequest("p", [], ctx)).text
    b = PriorBackend(seed=3).complete(VLMRequest("p", [], ctx)).text
    assert a == b
    texts = {PriorBackend(seed=s).complete(VLMRequest("p", [], ctx)).text for s in range(20)}
    assert len(texts) > 1  # the noise and error draws depend on the seed


def test_draws_are_keyed_by_episode_and_step_not_by_computed_numbers():
    """Confidences and distances a last bit apart (another CPU's detector) give the same
    answer; another step or another episode of a served scorer gives other draws."""
    dets = [RegionDetection("nightstand", "left", 5000, 2.0, 0.9)]
    nudged = [RegionDetection("nightstand", "left", 5000, float(np.nextafter(2.0, 3)), 0.9 + 1e-9)]
    base = _ctx("bed", [], step=7)

    def text(detections, step=7, episode=None):
        ctx = dataclasses.replace(base, detections=detections, step=step, episode=episode)
        return PriorBackend(seed=3).complete(VLMRequest("p", [], ctx)).text

    assert text(nudged) == text(dets)
    assert text(nudged, episode=11) == text(dets, episode=11)
    assert len({text(dets, step=s) for s in range(20)}) > 1
    assert len({text(dets, episode=e) for e in range(20)}) > 1


def test_error_rates_are_what_is_configured():
    backend = PriorBackend(
        seed=1,
        room_error=0.3,
        can_be_found_error=0,
        found_error=0.2,
        score_noise=0,
        format_error=0.1,
    )
    wrong_room = false_found = fallbacks = 0
    n = 600
    for step in range(n):
        ctx = _ctx("bed", [("bed", "center", 9000), ("nightstand", "left", 3000)], step=step)
        answer, _ = _ask(backend, ctx)
        wrong_room += answer.room_type != "bedroom"
        false_found += answer.found is False
        fallbacks += not answer.ok
    for count, rate in ((wrong_room, 0.3), (false_found, 0.2), (fallbacks, 0.1)):
        assert abs(count / n - rate) < 0.06, (count, rate)


def test_without_context_the_answer_is_uniform():
    reply = PriorBackend().complete(VLMRequest("p", [], None))
    answer = parse_response(reply.text)
    assert answer.ok and set(answer.scores.values()) == {0.25}


def test_uniform_backend():
    backend = make_backend(VLMConfig(backend="uniform"))
    answer = parse_response(backend.complete(VLMRequest("p", [], None)).text)
    assert "no VLM" in backend.name
    assert answer.ok and len(set(answer.scores.values())) == 1


def test_bad_table_names_file_and_category(tmp_path):
    path = tmp_path / "table.yaml"
    path.write_text("rooms: [bedroom, kitchen]\ntable:\n  bed: [0.9]\n")
    with pytest.raises(VLMError, match=r"table\.yaml: table\.bed must be 2 values"):
        CooccurrenceTable.load(path)


def test_shipped_table_covers_the_targets():
    table = CooccurrenceTable.load()
    for target in ("chair", "sofa", "bed", "toilet", "tv_monitor", "plant"):
        assert target in table.values
    for room in ("bedroom", "living room", "kitchen", "corridor", "bathroom"):
        assert room in table.rooms
    assert table.relatedness("nightstand", "bed") > table.relatedness("refrigerator", "bed")


def test_scoring_weights_live_in_the_table_file(tmp_path):
    import yaml

    shipped = CooccurrenceTable.load()
    assert shipped.scoring.actions["forward"]["related_center"] == 0.45
    raw = yaml.safe_load(
        (Path(__file__).resolve().parents[2] / "objnav_mj/vlm/cooccurrence.yaml").read_text()
    )
    ctx = _ctx("bed", [("bed", "left", 6000)], grid=_open_map())
    base = PriorBackend(seed=0, score_noise=0.0, table=shipped).complete(VLMRequest("p", [], ctx))
    raw["scoring"]["actions"]["turn_left"]["related_left"] = 0.0  # seeing the bed on the left
    path = tmp_path / "table.yaml"
    path.write_text(yaml.safe_dump(raw))
    edited = PriorBackend(seed=0, score_noise=0.0, table=CooccurrenceTable.load(path))
    left_base = parse_response(base.text).scores["turn_left"]
    left_edit = parse_response(edited.complete(VLMRequest("p", [], ctx)).text).scores["turn_left"]
    assert left_edit < left_base


def test_bad_scoring_names_file_and_key(tmp_path):
    import yaml

    raw = {"rooms": ["bedroom"], "table": {"bed": [0.9]}, "scoring": {"min_confidence": "x"}}
    path = tmp_path / "table.yaml"
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(VLMError, match=r"table\.yaml: scoring: key 'min_confidence'"):
        CooccurrenceTable.load(path)
    raw["scoring"] = yaml.safe_load(
        (Path(__file__).resolve().parents[2] / "objnav_mj/vlm/cooccurrence.yaml").read_text()
    )["scoring"]
    raw["scoring"]["actions"]["forward"]["made_up_term"] = 1.0
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(VLMError, match="made_up_term"):
        CooccurrenceTable.load(path)


def test_table_file_goes_through_the_bounded_yaml_loader(tmp_path):
    """A user's co-occurrence table is untrusted: an alias bomb, a FIFO, an oversized file and a
    non-mapping each give one VLMError naming the file, never a hang or a traceback."""
    import os

    bomb = tmp_path / "bomb.yaml"
    levels = ['a0: &a0 ["x", "x", "x", "x", "x", "x", "x", "x", "x", "x"]']
    levels += [f"a{k}: &a{k} [{', '.join(f'*a{k - 1}' for _ in range(10))}]" for k in range(1, 9)]
    bomb.write_text("\n".join(levels) + "\n")
    with pytest.raises(VLMError, match=r"bomb\.yaml: expands to more than"):
        CooccurrenceTable.load(bomb)
    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)
    with pytest.raises(VLMError, match=r"fifo\.yaml"):
        CooccurrenceTable.load(fifo)
    big = tmp_path / "big.yaml"
    big.write_text("#" * (2 * 1024 * 1024))
    with pytest.raises(VLMError, match=r"big\.yaml"):
        CooccurrenceTable.load(big)
    scalar = tmp_path / "scalar.yaml"
    scalar.write_text("just text\n")
    with pytest.raises(VLMError, match=r"scalar\.yaml: not a co-occurrence table"):
        CooccurrenceTable.load(scalar)


def test_the_episode_key_travels_to_a_served_scorer():
    from objnav_mj.vlm.context_io import ContextFieldError, context_from_dict, context_to_dict

    ctx = dataclasses.replace(_ctx("bed", [("bed", "center", 900)], step=4), episode=2**32 - 1)
    sent = context_to_dict(ctx)
    assert sent["episode"] == 2**32 - 1
    back = context_from_dict(sent)
    assert (back.episode, back.step) == (ctx.episode, ctx.step)
    served = PriorBackend(seed=0).complete(VLMRequest("p", [], back)).text
    assert served == PriorBackend(seed=0).complete(VLMRequest("p", [], ctx)).text
    assert "episode" not in context_to_dict(_ctx("bed", []))
    with pytest.raises(ContextFieldError) as err:
        context_from_dict({**sent, "episode": -1})
    assert err.value.field == "episode"
