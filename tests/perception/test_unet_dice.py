"""The U-Net, the Dice loss, target-only mean IoU, look weights and v2 data-set options."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from objnav_mj.perception.commands import parse_look
from objnav_mj.perception.dataset import DatasetSpec, load_spec, open_dataset
from objnav_mj.perception.labels import label_set
from objnav_mj.perception.model import UNet, make_model, num_params
from objnav_mj.perception.train import LAST, TrainConfig, dice_loss, target_miou, train


def test_unet_keeps_full_resolution_and_size_budget():
    net = UNet(12, 16).eval()
    with torch.no_grad():
        out = net(torch.zeros(2, 4, 120, 160))
    assert out.shape == (2, 12, 120, 160)
    assert num_params(net) * 4 < 10e6  # float32 weights under the 10 MB budget
    with pytest.raises(ValueError, match="unknown arch"):
        make_model("resnet", 7, 16)


def test_dice_loss_is_zero_for_a_perfect_prediction_and_high_for_a_wrong_one():
    target = torch.zeros(1, 8, 8, dtype=torch.int64)
    target[0, :4, :4] = 1
    right = torch.nn.functional.one_hot(target, 3).permute(0, 3, 1, 2).float() * 50
    wrong = torch.nn.functional.one_hot(torch.full_like(target, 2), 3).permute(0, 3, 1, 2) * 50.0
    assert dice_loss(right, target).item() < 0.05
    assert dice_loss(wrong, target).item() > 0.9
    # only background present: nothing to score, zero loss that still backpropagates
    logits = torch.zeros(1, 3, 8, 8, requires_grad=True)
    loss = dice_loss(logits, torch.zeros(1, 8, 8, dtype=torch.int64))
    loss.backward()
    assert loss.item() == 0.0 and logits.grad is not None


def test_target_miou_ignores_distractor_classes():
    nc = len(label_set(("armchair",)))
    cm = np.zeros((nc, nc), np.int64)
    for c in range(1, 7):
        cm[c, c] = 10  # every target perfect
    cm[7, 0] = 10  # armchair always missed
    assert target_miou(cm) == pytest.approx(1.0)


def test_parse_look():
    assert parse_look("chair=2, sofa=1.5,bed") == (("chair", 2.0), ("sofa", 1.5), ("bed", 1.0))
    assert parse_look("") == ()
    for bad in ("chair=x", "chair=0", "=2"):
        with pytest.raises(ValueError, match="--look"):
            parse_look(bad)


def test_new_spec_fields_round_trip_and_old_sets_still_open(tmp_path):
    old = DatasetSpec((3,), 4, 0, 160, 120, 1)
    assert "look_weights" not in old.to_json()  # an existing data set's dataset.json matches
    new = DatasetSpec(
        (3,),
        4,
        0,
        160,
        120,
        1,
        generator_version=2,
        look_weights=(("chair", 3.0),),
        object_share=0.6,
    )
    open_dataset(tmp_path / "new", new)
    assert load_spec(tmp_path / "new") == new
    open_dataset(tmp_path / "old", old)
    assert load_spec(tmp_path / "old") == old
    raw = json.loads((tmp_path / "new" / "dataset.json").read_text())
    assert raw["look_weights"] == [["chair", 3.0]] and raw["object_share"] == 0.6


@pytest.mark.slow
def test_unet_with_dice_trains_and_exports(tiny_dataset, tmp_path):
    from objnav_mj.agent.learned_detector import LearnedDetector
    from objnav_mj.perception.export import export_onnx

    cfg = TrainConfig(
        epochs=12, batch_size=8, lr=3e-2, width=8, holdout_houses=0, threads=1,
        arch="unet", dice_weight=1.0,
    )  # fmt: skip
    train(tiny_dataset, tmp_path, cfg, progress=False)
    hist = torch.load(tmp_path / LAST, weights_only=False)["state"]["losses"]
    assert np.mean(hist[-3:]) < 0.8 * np.mean(hist[:3]), hist
    card = export_onnx(tmp_path / "best.pt", tiny_dataset, tmp_path / "u.onnx")
    assert card["train_config"]["arch"] == "unet"
    label, conf = LearnedDetector(tmp_path / "u.onnx").label_map(
        np.zeros((480, 640, 3), np.uint8), np.ones((480, 640), np.float32)
    )
    assert label.shape == conf.shape == (120, 160)


def _fake_world(categories: list[str]):
    """The few World attributes the object-pose sampler reads: a free 20 m x 20 m grid and
    one object per category at far-apart corners, so a pose's object is the one within 4 m."""
    from types import SimpleNamespace

    spots = [(1.0, 1.0), (19.0, 1.0), (1.0, 19.0), (19.0, 19.0)]
    objects = [
        SimpleNamespace(category=c, position=(*spots[i], 0.5)) for i, c in enumerate(categories)
    ]
    grid = SimpleNamespace(
        navigable=np.ones((100, 100), bool),
        cell_to_world=lambda cells: (np.asarray(cells, np.float64) + 0.5) * 0.2,
    )
    meta = SimpleNamespace(objects=objects)
    return SimpleNamespace(scene=SimpleNamespace(metadata=meta), grid=grid)


def _looked_at(poses, world) -> list[str]:
    """Category of the object each pose stands within 4 m of."""
    out = []
    for p in poses:
        near = [
            o
            for o in world.scene.metadata.objects
            if np.hypot(o.position[0] - p.x, o.position[1] - p.y) <= 4.0
        ]
        assert len(near) == 1
        out.append(near[0].category)
    return out


def test_look_weights_pick_categories_by_weight_and_default_looks_at_targets_only():
    from objnav_mj.perception.frames import _object_poses

    world = _fake_world(["chair", "bed", "armchair", "rug"])
    default = _looked_at(_object_poses(world, np.random.default_rng(0), 200), world)
    assert set(default) == {"chair", "bed"}  # targets only, uniformly
    assert 70 < default.count("chair") < 130
    weights = {"chair": 3.0, "armchair": 1.0}
    weighted = _looked_at(_object_poses(world, np.random.default_rng(0), 400, weights), world)
    assert set(weighted) == {"chair", "armchair"}  # bed has no weight: never looked at
    assert 2.3 < weighted.count("chair") / weighted.count("armchair") < 4.0
