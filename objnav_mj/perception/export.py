"""Export a trained checkpoint to ONNX plus the model card JSON the agent reads.

The operating threshold is picked on the held-out train houses (best mean IoU over the
target classes), never on val or test frames.
"""

from __future__ import annotations

import json
from pathlib import Path

import torch

from objnav_mj.agent.learned_detector import DEPTH_SCALE_M, RGB_MEAN, RGB_STD
from objnav_mj.onnx_session import card_path_for
from objnav_mj.perception.dataset import load_frames, load_spec
from objnav_mj.perception.model import make_model, num_params
from objnav_mj.perception.train import (
    THRESHOLDS,
    TrainConfig,
    holdout_confusions,
    iou_from_confusion,
    split_houses,
    target_miou,
)

MIN_REGION_PX = 4  # at 160 x 120: the agent's 60-pixel minimum area at 640 x 480
OPSET = 17


class DeployedNet(torch.nn.Module):
    """What the agent runs: raw (1,h,w,3) uint8 RGB + (1,h,w) metres -> per-pixel best class
    (uint8) and its probability. Normalisation, the best class and its softmax probability
    live in the graph (they cost more than the network in numpy); the constants are
    `network_input`'s. The probability is computed as 1 / sum(exp(logits - best logit)),
    which is the softmax of the best class without the full softmax: onnxruntime's Softmax
    over the class axis of an NCHW tensor would cost about a third of the whole graph on one
    CPU core (docs/detector.md, Speed)."""

    def __init__(self, net: torch.nn.Module) -> None:
        super().__init__()
        self.net = net
        self.register_buffer("mean", torch.tensor(RGB_MEAN).view(1, 3, 1, 1))
        self.register_buffer("std", torch.tensor(RGB_STD).view(1, 3, 1, 1))

    def forward(self, rgb: torch.Tensor, depth: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(label uint8 (1,h,w), probability float32 (1,h,w))."""
        x = (rgb.permute(0, 3, 1, 2).float() / 255.0 - self.mean) / self.std
        x = torch.cat([x, depth.unsqueeze(1) / DEPTH_SCALE_M], dim=1)
        logits = self.net(x)
        best, label = logits.max(dim=1)
        conf = torch.reciprocal(torch.exp(logits - best.unsqueeze(1)).sum(dim=1))
        return label.to(torch.uint8), conf


def load_model(checkpoint: Path) -> tuple[torch.nn.Module, dict]:
    """The model of a checkpoint (eval mode) and the checkpoint dict."""
    ckpt = torch.load(Path(checkpoint), weights_only=False)
    cfg = TrainConfig(**ckpt["config"])
    model = make_model(cfg.arch, len(ckpt["labels"]), cfg.width)
    model.load_state_dict(ckpt["model"])
    model.eval()
    return model, ckpt


def pick_threshold(model: torch.nn.Module, data_dir: Path, cfg: TrainConfig) -> tuple[float, dict]:
    """Threshold with the best held-out mean target IoU, and the per-class IoUs there."""
    frames = load_frames(data_dir)
    nc = len(load_spec(data_dir).labels)
    _, held = split_houses(frames["house"], cfg.holdout_houses)
    if len(held) == 0:
        return 0.5, {}
    cms = holdout_confusions(model, frames, held, nc)
    scores = {t: target_miou(cms[t]) for t in THRESHOLDS}
    best = max(THRESHOLDS, key=lambda t: scores[t])
    return best, {
        "holdout_miou_by_threshold": {str(t): round(v, 4) for t, v in scores.items()},
        "holdout_iou": [round(float(v), 4) for v in iou_from_confusion(cms[best])],
    }


def write_graph(model: torch.nn.Module, width: int, height: int, out_path: Path) -> None:
    """The ONNX graph the agent runs (`DeployedNet` of an eval-mode net) for width x height."""
    dummy = (torch.zeros(1, height, width, 3, dtype=torch.uint8), torch.zeros(1, height, width))
    torch.onnx.export(
        DeployedNet(model.eval()),
        dummy,
        str(out_path),
        input_names=["rgb", "depth"],
        output_names=["label", "confidence"],
        opset_version=OPSET,
        dynamo=False,
    )


def export_onnx(checkpoint: Path, data_dir: Path, out_path: Path) -> dict:
    """Write out_path (.onnx) and its card (.json); returns the card."""
    model, ckpt = load_model(checkpoint)
    cfg = TrainConfig(**ckpt["config"])
    width, height = ckpt["input_size"]
    threshold, holdout = pick_threshold(model, data_dir, cfg)
    spec = load_spec(data_dir)
    out_path = Path(out_path)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    write_graph(model, int(width), int(height), out_path)
    card = {
        "labels": list(ckpt["labels"]),
        "input_width": int(width),
        "input_height": int(height),
        "threshold": threshold,
        "min_region_px": MIN_REGION_PX,
        "params": num_params(model),
        "train_steps": ckpt["state"]["step"],
        "train_seconds": round(ckpt["state"]["seconds"], 1),
        # with warm starts (--init-from) included
        "total_train_steps": ckpt["state"]["step"] + ckpt["state"].get("prior_steps", 0),
        "total_train_seconds": round(
            ckpt["state"]["seconds"] + ckpt["state"].get("prior_seconds", 0.0), 1
        ),
        "train_config": ckpt["config"],
        "data": {
            "house_seeds": list(spec.house_seeds),
            "frames_per_house": spec.frames_per_house,
            "seed": spec.seed,
            "generator_version": spec.generator_version,
            "look_weights": [list(kv) for kv in spec.look_weights],
            "object_share": spec.object_share,
            "holdout_houses": cfg.holdout_houses,
        },
        **holdout,
    }
    card_path_for(out_path).write_text(json.dumps(card, indent=1) + "\n")
    return card
