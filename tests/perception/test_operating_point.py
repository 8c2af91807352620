"""The learned detector's operating point is chosen on held-out train houses, by the rule."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
from click.testing import CliRunner

from objnav_mj.agent.learned_detector import packaged_model_path, region_detections
from objnav_mj.cli import main
from objnav_mj.perception.evaluate import EvalError
from objnav_mj.perception.operating_point import choose, holdout_houses, tune_operating_point


def _row(t: float, m: int, iou: float, recall: float) -> dict:
    return {
        "threshold": t,
        "min_region_px": m,
        "mean_mask_iou": iou,
        "min_recall_within_3m": recall,
    }


def test_choose_takes_the_best_iou_that_keeps_every_recall():
    rows = [_row(0.5, 4, 0.50, 0.65), _row(0.7, 4, 0.55, 0.55), _row(0.6, 8, 0.52, 0.61)]
    assert choose(rows, 0.6, (0.5, 4)) == rows[2]  # 0.55 loses a target's recall
    # ties go to the point nearest the card's current one
    tied = [_row(0.5, 4, 0.5, 0.7), _row(0.7, 32, 0.5, 0.7)]
    assert choose(tied, 0.6, (0.5, 4)) == tied[0] and choose(tied, 0.6, (0.7, 16)) == tied[1]
    # no point keeps the recall: the best IoU overall
    assert (
        choose([_row(0.5, 4, 0.4, 0.3), _row(0.6, 4, 0.45, 0.2)], 0.6, (0.5, 4))["threshold"] == 0.6
    )


def test_holdout_houses_are_the_cards_last_train_seeds_and_never_val():
    card = {"data": {"house_seeds": [5, 900, 17, 3]}, "train_config": {"holdout_houses": 2}}
    assert holdout_houses(card) == [17, 900]
    card["data"]["house_seeds"] = [5, 1100]  # 1100 is a v2 val house
    with pytest.raises(EvalError, match=r"\[1100\] are not train houses"):
        holdout_houses(card)
    with pytest.raises(EvalError, match="lacks data.house_seeds"):
        holdout_houses({"data": {}})


def test_region_detections_drop_regions_under_the_minimum():
    label = np.zeros((12, 16), np.uint8)
    label[1:3, 1:3] = 1  # 4 pixels of class 1
    label[5:10, 5:10] = 2  # 25 pixels of class 2
    conf = np.full(label.shape, 0.8, np.float32)
    labels = ("background", "chair", "sofa")
    small = region_detections(label, conf, labels, 4, (48, 64))
    assert sorted(d.category for d in small) == ["chair", "sofa"]
    assert all(d.mask.shape == (48, 64) for d in small)
    assert [d.category for d in region_detections(label, conf, labels, 5, (48, 64))] == ["sofa"]


@pytest.mark.slow
def test_a_larger_minimum_region_never_finds_more(tmp_path):
    """On real frames of a held-out train house: raising min_region_px at a fixed threshold
    only removes detections, so recall within 3 m cannot rise."""
    result = tune_operating_point(
        frames_per_house=6, houses=[999], thresholds=(0.5,), min_regions=(1, 64), progress=False
    )
    small, big = result["grid"]
    assert (small["min_region_px"], big["min_region_px"]) == (1, 64)
    assert (big["min_recall_within_3m"] or 0) <= (small["min_recall_within_3m"] or 0)
    assert result["chosen"] in result["grid"]


@pytest.mark.slow
def test_tune_detector_writes_the_chosen_point_into_the_card(tmp_path):
    model = tmp_path / "detector.onnx"
    shutil.copy(packaged_model_path(), model)
    card = json.loads(packaged_model_path().with_suffix(".json").read_text())
    card["train_config"]["holdout_houses"] = 2  # its last two held-out train houses: fast
    model.with_suffix(".json").write_text(json.dumps(card))
    res = CliRunner().invoke(
        main,
        [
            "tune-detector",
            "--model",
            str(model),
            "--frames-per-house",
            "2",
            "--thresholds",
            "0.5,0.7",
            "--min-regions",
            "4",
            "--write",
        ],
    )
    assert res.exit_code == 0, res.output
    card = json.loads(model.with_suffix(".json").read_text())
    chosen = [line for line in res.output.splitlines() if line.startswith("chosen:")][0]
    assert f"threshold {card['threshold']:g}, min_region_px {card['min_region_px']}" in chosen
    assert len(card["operating_point"]["grid"]) == 2
    assert card["operating_point"]["houses"] == holdout_houses(card)
    bad = CliRunner().invoke(main, ["tune-detector", "--model", str(model), "--thresholds", "1.5"])
    assert bad.exit_code == 2 and "--thresholds in (0, 1)" in bad.output
