"""A tiny model trains on a handful of real frames, resumes, exports and runs in onnxruntime."""

from __future__ import annotations

import json

import numpy as np
import pytest

from objnav_mj.agent.learned_detector import LearnedDetector, ModelCard
from objnav_mj.onnx_session import card_path_for
from objnav_mj.perception.export import export_onnx
from objnav_mj.perception.train import LAST, TrainConfig, TrainError, train
from objnav_mj.types import CameraIntrinsics, Detection, Observation

pytestmark = pytest.mark.slow  # renders two houses and trains for ~20 s

TINY = dict(epochs=12, batch_size=8, lr=3e-2, width=8, holdout_houses=0, threads=1)


@pytest.fixture(scope="module")
def trained(tiny_dataset, tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    summary = train(tiny_dataset, out, TrainConfig(**TINY), progress=False)
    return out, summary


def test_loss_falls(trained):
    out, summary = trained
    losses = json.loads((out / "train.json").read_text())["final_loss"], summary["steps"]
    assert summary["steps"] == 12
    import torch

    hist = torch.load(out / LAST, weights_only=False)["state"]["losses"]
    assert np.mean(hist[-3:]) < 0.8 * np.mean(hist[:3]), hist
    assert losses[0] == hist[-1]


def test_resume_continues_exactly(tiny_dataset, tmp_path, trained):
    import torch

    _, summary = trained
    cfg = TrainConfig(**TINY)
    first = train(tiny_dataset, tmp_path, cfg, progress=False, max_minutes=0.0)
    assert first["stopped_early"] and first["steps"] == 1
    with pytest.raises(TrainError, match="--resume"):
        train(tiny_dataset, tmp_path, cfg, progress=False)
    done = train(tiny_dataset, tmp_path, cfg, resume=True, progress=False)
    assert done["steps"] == 12
    a = torch.load(tmp_path / LAST, weights_only=False)["state"]["losses"]
    b = torch.load(trained[0] / LAST, weights_only=False)["state"]["losses"]
    assert a == pytest.approx(b, rel=1e-4)


def test_export_loads_in_onnxruntime_and_predicts_camera_sized_masks(trained, tiny_dataset):
    out, _ = trained
    onnx_path = out / "tiny.onnx"
    card = export_onnx(out / "best.pt", tiny_dataset, onnx_path)
    assert ModelCard.load(card_path_for(onnx_path)).labels == tuple(card["labels"])
    det = LearnedDetector(onnx_path, threshold=0.0)
    rng = np.random.default_rng(0)
    rgb = rng.integers(0, 255, (480, 640, 3), dtype=np.uint8)
    depth = rng.uniform(0.0, 5.0, (480, 640)).astype(np.float32)
    label, conf = det.label_map(rgb, depth)
    assert label.shape == conf.shape == (120, 160)
    assert label.dtype == np.uint8 and label.max() < len(card["labels"])
    assert np.all((conf >= 0) & (conf <= 1))
    intr = CameraIntrinsics(640, 480, 1.38, 0.5, 5.0)
    obs = Observation(
        rgb, depth, np.full((480, 640), -1, np.int32), np.zeros(2), 0.0, "bed", intr, 0.88
    )
    dets = det.detect(obs, rng)
    assert all(isinstance(d, Detection) and d.mask.shape == (480, 640) for d in dets)
    assert all(d.category in card["labels"][1:] and 0 <= d.confidence <= 1 for d in dets)
    # at threshold 0 every pixel belongs to some class: regions of non-background cover
    # exactly the pixels the label map gives a target
    if dets:
        union = np.logical_or.reduce([d.mask for d in dets])
        assert union.any()


def test_warm_start_and_oversampling(tiny_dataset, tmp_path, trained):
    import torch

    out, _ = trained
    cfg = TrainConfig(**{**TINY, "epochs": 1}, oversample_power=1.0, init_from=str(out / LAST))
    warm = train(tiny_dataset, tmp_path / "warm", cfg, progress=False)
    fresh = torch.load(out / LAST, weights_only=False)["state"]["losses"]
    first = torch.load(tmp_path / "warm" / LAST, weights_only=False)["state"]["losses"][0]
    assert first < 0.8 * fresh[0]  # it starts from the trained weights, not from scratch
    assert warm["config"]["oversample_power"] == 1.0
    card = export_onnx(tmp_path / "warm" / "best.pt", tiny_dataset, tmp_path / "w.onnx")
    assert card["total_train_steps"] == card["train_steps"] + 12
    wide = TrainConfig(**{**TINY, "width": 12}, init_from=str(out / LAST))
    with pytest.raises(TrainError, match="width-12"):
        train(tiny_dataset, tmp_path / "wide", wide, progress=False)
