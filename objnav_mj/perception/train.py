"""Train the segmentation net on a detector data set: seeded, checkpointed, resumable.

The last houses of the data set (`holdout_houses` of them) are held out: their frames pick
the best checkpoint and the operating threshold, so both are tuned on train houses only.
Batches and augmentations are drawn from `numpy.random.default_rng([seed, epoch, ...])`, so
a run resumed from a checkpoint continues exactly as an uninterrupted one would.
"""

from __future__ import annotations

import json
import logging
import math
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch
from torch.nn import functional as F

from objnav_mj.agent.learned_detector import network_input
from objnav_mj.errors import ObjnavError
from objnav_mj.perception.dataset import load_frames, load_spec
from objnav_mj.perception.model import make_model, num_params
from objnav_mj.perception.onnx_weights import load_onnx_weights, onnx_training_facts
from objnav_mj.types import TARGET_CATEGORIES

log = logging.getLogger(__name__)
LAST = "last.pt"
BEST = "best.pt"
THRESHOLDS = (0.3, 0.4, 0.5, 0.6, 0.7)


class TrainError(ObjnavError, ValueError):
    """Bad training settings or a checkpoint that does not match them."""


@dataclass(frozen=True)
class TrainConfig:
    """Everything that determines a training run."""

    epochs: int = 6
    batch_size: int = 16
    lr: float = 3e-3
    weight_decay: float = 1e-4
    width: int = 16
    seed: int = 0
    holdout_houses: int = 20
    class_weight_power: float = 0.5
    max_class_weight: float = 20.0
    threads: int = 2
    crop_height: int = 96  # training crops (the net is fully convolutional): ~0.6x the cost
    crop_width: int = 128
    # > 0: frames are drawn with probability ~ max over their classes of
    # (1 / frames showing the class) ** power, so chairs and toilets are seen more often
    oversample_power: float = 0.0
    # warm start: the weights (not the optimiser or schedule) of this checkpoint (.pt), or
    # of an exported model (.onnx: its batch norms are folded, so freeze_bn is required)
    init_from: str | None = None
    arch: str = "fpn"  # fpn (SegNet) | unet (skips decoded to stride 1)
    # > 0: adds this times the soft Dice loss of the non-background classes present in the
    # batch, which weighs a thin chair as much as a bed (cross-entropy weighs pixels)
    dice_weight: float = 0.0
    # batch norms keep their running statistics (eval mode) while the rest trains: how a
    # net recovered from its ONNX export (statistics folded into the convs) is trained on
    freeze_bn: bool = False


def warm_start(model: torch.nn.Module, weights: dict[str, torch.Tensor]) -> int:
    """Copy every module of `weights` whose tensor names and shapes match; returns how many
    tensors.

    All encoder tensors (`enc*`) must match (else 0 is returned and nothing is copied): a
    trained SegNet thus starts a U-Net's encoder, or a net with more classes (a new head).
    """
    own = model.state_dict()
    enc = [k for k in own if k.startswith("enc")]
    if any(k not in weights or weights[k].shape != own[k].shape for k in enc):
        return 0
    same: dict[str, torch.Tensor] = {}
    for top in {k.split(".")[0] for k in own}:  # a module is copied whole or not at all
        keys = [k for k in own if k.split(".")[0] == top]
        if all(k in weights and weights[k].shape == own[k].shape for k in keys):
            same.update({k: weights[k] for k in keys})
    own.update(same)
    model.load_state_dict(own)
    return len(same)


def training_mode(model: torch.nn.Module, freeze_bn: bool) -> None:
    """Train mode, with the batch norms left in eval mode (fixed statistics) if freeze_bn."""
    model.train()
    if freeze_bn:
        for m in model.modules():
            if isinstance(m, torch.nn.BatchNorm2d):
                m.eval()


def split_houses(house: np.ndarray, holdout: int) -> tuple[np.ndarray, np.ndarray]:
    """Frame indices of (training houses, held-out houses): the last `holdout` seeds."""
    seeds = np.unique(house)
    if holdout >= len(seeds):
        raise TrainError(f"holdout_houses {holdout} leaves no training house ({len(seeds)})")
    held = seeds[len(seeds) - holdout :] if holdout > 0 else seeds[:0]
    is_held = np.isin(house, held)
    return np.flatnonzero(~is_held), np.flatnonzero(is_held)


def class_weights(labels: np.ndarray, num_classes: int, cfg: TrainConfig) -> np.ndarray:
    """(median frequency / frequency) ** power, capped: rare targets weigh more than floor."""
    freq = np.bincount(labels.ravel(), minlength=num_classes).astype(np.float64)
    freq = np.maximum(freq / freq.sum(), 1e-6)
    w = (np.median(freq) / freq) ** cfg.class_weight_power
    return np.clip(w / w.min(), 1.0, cfg.max_class_weight).astype(np.float32)


def frame_probabilities(
    labels: np.ndarray, num_classes: int, power: float, min_pixels: int = 20
) -> np.ndarray | None:
    """Sampling probability per frame favouring rare classes; None when power is 0 (uniform).

    A frame shows class c when it has >= min_pixels of it; its weight is the largest
    (1 / number of frames showing c) ** power over the target classes it shows (frames with
    none get the weight of background), so every class is drawn about equally often at power 1.
    """
    if power <= 0:
        return None
    counts = np.stack([np.bincount(f.ravel(), minlength=num_classes)[:num_classes] for f in labels])
    shows = counts >= min_pixels
    shows[:, 0] = ~shows[:, 1:].any(1)
    per_class = np.maximum(shows.sum(0), 1).astype(np.float64) ** -power
    w = np.where(shows, per_class, 0.0).max(1)
    return w / w.sum()


def epoch_order(
    train_idx: np.ndarray, probs: np.ndarray | None, rng: np.random.Generator
) -> np.ndarray:
    """One epoch's frame indices: a permutation, or len(train_idx) weighted draws."""
    if probs is None:
        return rng.permutation(train_idx)
    return rng.choice(train_idx, size=len(train_idx), replace=True, p=probs)


def random_crop(
    arrays: tuple[np.ndarray, ...], height: int, width: int, rng: np.random.Generator
) -> tuple[np.ndarray, ...]:
    """The same random (height, width) window of every (N, H, W, ...) array."""
    h, w = arrays[0].shape[1:3]
    if height >= h and width >= w:
        return arrays
    y = int(rng.integers(0, h - min(height, h) + 1))
    x = int(rng.integers(0, w - min(width, w) + 1))
    return tuple(a[:, y : y + height, x : x + width] for a in arrays)


def augment(
    rgb: np.ndarray, depth: np.ndarray, label: np.ndarray, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Horizontal flips, brightness / contrast jitter and depth noise, per frame."""
    rgb = rgb.astype(np.float32)
    depth = depth.astype(np.float32)
    flip = rng.random(len(rgb)) < 0.5
    rgb[flip] = rgb[flip, :, ::-1]
    depth[flip] = depth[flip, :, ::-1]
    label = label.copy()
    label[flip] = label[flip, :, ::-1]
    gain = rng.uniform(0.75, 1.25, (len(rgb), 1, 1, 1))
    bias = rng.uniform(-20.0, 20.0, (len(rgb), 1, 1, 1))
    rgb = np.clip(rgb * gain + bias, 0, 255).astype(np.uint8)
    valid = depth > 0
    depth = np.where(valid, depth * rng.uniform(0.97, 1.03, (len(depth), 1, 1)), 0.0)
    return rgb, depth.astype(np.float32), label


def target_miou(cm: np.ndarray) -> float:
    """Mean IoU over the six target classes (indices 1-6; distractor classes excluded)."""
    return float(np.nanmean(iou_from_confusion(cm)[1 : 1 + len(TARGET_CATEGORIES)]))


def dice_loss(logits: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """1 - soft Dice, averaged over the non-background classes present in the batch."""
    prob = torch.softmax(logits, 1)
    onehot = F.one_hot(target, logits.shape[1]).permute(0, 3, 1, 2).to(prob.dtype)
    inter = (prob * onehot).sum((0, 2, 3))
    denom = prob.sum((0, 2, 3)) + onehot.sum((0, 2, 3))
    present = onehot.sum((0, 2, 3)) > 0
    present[0] = False
    if not bool(present.any()):
        return logits.sum() * 0.0
    dice = (2 * inter + 1.0) / (denom + 1.0)
    return 1.0 - dice[present].mean()


def confusion(pred: np.ndarray, label: np.ndarray, num_classes: int) -> np.ndarray:
    """num_classes x num_classes pixel confusion matrix (rows: truth)."""
    idx = label.astype(np.int64).ravel() * num_classes + pred.astype(np.int64).ravel()
    return np.bincount(idx, minlength=num_classes**2).reshape(num_classes, num_classes)


def iou_from_confusion(cm: np.ndarray) -> np.ndarray:
    """Per-class IoU = TP / (TP + FP + FN); nan where a class never occurs."""
    tp = np.diag(cm).astype(np.float64)
    denom = cm.sum(0) + cm.sum(1) - tp
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(denom > 0, tp / denom, np.nan)


@torch.no_grad()
def holdout_confusions(
    model: torch.nn.Module, frames: dict[str, np.ndarray], idx: np.ndarray, num_classes: int
) -> dict[float, np.ndarray]:
    """Confusion matrix per candidate threshold (pixels under it count as background)."""
    modes = [m.training for m in model.modules()]
    model.eval()
    out = {t: np.zeros((num_classes, num_classes), np.int64) for t in THRESHOLDS}
    for b in range(0, len(idx), 32):
        j = idx[b : b + 32]
        x = torch.from_numpy(network_input(frames["rgb"][j], frames["depth"][j]))
        prob = torch.softmax(model(x), 1).numpy()
        pred = prob.argmax(1)
        conf = prob.max(1)
        for t in THRESHOLDS:
            p = np.where(conf >= t, pred, 0)
            out[t] += confusion(p, frames["label"][j], num_classes)
    for m, mode in zip(model.modules(), modes, strict=True):
        m.train(mode)
    return out


def _frame_share(labels: np.ndarray, probs: np.ndarray | None, nc: int) -> list[float]:
    """Expected share of drawn frames showing each class (>= 20 pixels): what oversampling did."""
    shows = np.stack([np.bincount(f.ravel(), minlength=nc)[:nc] >= 20 for f in labels])
    p = np.full(len(labels), 1.0 / len(labels)) if probs is None else probs
    return [round(float(p @ shows[:, c]), 3) for c in range(nc)]


def _save(path: Path, state: dict) -> None:
    tmp = path.with_suffix(".tmp")
    torch.save(state, tmp)
    tmp.replace(path)


def train(
    data_dir: Path,
    out_dir: Path,
    cfg: TrainConfig,
    resume: bool = False,
    max_minutes: float | None = None,
    progress: bool = True,
) -> dict:
    """Train (or resume) into out_dir; returns the summary also written to train.json."""
    from tqdm import tqdm

    torch.set_num_threads(cfg.threads)
    spec = load_spec(data_dir)
    frames = load_frames(data_dir)
    labels = spec.labels
    nc = len(labels)
    train_idx, held_idx = split_houses(frames["house"], cfg.holdout_houses)
    weights = torch.from_numpy(class_weights(frames["label"][train_idx], nc, cfg))
    probs = frame_probabilities(frames["label"][train_idx], nc, cfg.oversample_power)
    torch.manual_seed(cfg.seed)
    model = make_model(cfg.arch, nc, cfg.width)
    if cfg.init_from is not None and cfg.init_from.endswith(".onnx"):
        if not cfg.freeze_bn:
            raise TrainError(
                f"init_from {cfg.init_from}: an ONNX export has its batch norms folded into "
                "the convs; train it with freeze_bn (--freeze-bn)"
            )
        load_onnx_weights(model, Path(cfg.init_from))
        warm = {**onnx_training_facts(Path(cfg.init_from)), "warm_tensors": len(model.state_dict())}
    elif cfg.init_from is not None:
        init = torch.load(cfg.init_from, weights_only=False)
        warm_loaded = warm_start(model, init.get("model", {}))
        if not warm_loaded:
            raise TrainError(
                f"init_from {cfg.init_from}: no encoder of a width-{cfg.width} net to start from"
            )
        prior = init["state"]
        warm = {
            "prior_steps": prior["step"] + prior.get("prior_steps", 0),
            "prior_seconds": prior["seconds"] + prior.get("prior_seconds", 0.0),
            "warm_tensors": warm_loaded,
        }
    else:
        warm = {"prior_steps": 0, "prior_seconds": 0.0}
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    steps_per_epoch = len(train_idx) // cfg.batch_size
    if steps_per_epoch < 1:
        raise TrainError(f"{len(train_idx)} training frames < batch size {cfg.batch_size}")
    total = steps_per_epoch * cfg.epochs
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=cfg.lr, total_steps=total)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    # prior_*: the training behind a warm start, so the card can state the total
    state = {"step": 0, "best_miou": -1.0, "history": [], "seconds": 0.0, **warm}
    last = out_dir / LAST
    if resume and last.is_file():
        ckpt = torch.load(last, weights_only=False)
        if ckpt["config"] != asdict(cfg) or ckpt["data"] != str(Path(data_dir).resolve()):
            raise TrainError(f"{last}: checkpoint was trained with other settings or data")
        model.load_state_dict(ckpt["model"])
        opt.load_state_dict(ckpt["opt"])
        sched.load_state_dict(ckpt["sched"])
        state = ckpt["state"]
    elif last.is_file():
        raise TrainError(f"{last} exists: pass --resume to continue, or use a new --out")

    def checkpoint(name: str) -> None:
        _save(
            out_dir / name,
            {
                "model": model.state_dict(),
                "opt": opt.state_dict(),
                "sched": sched.state_dict(),
                "state": state,
                "config": asdict(cfg),
                "data": str(Path(data_dir).resolve()),
                "labels": list(labels),
                "input_size": [spec.width, spec.height],
            },
        )

    t_start = time.monotonic()
    seconds0 = state["seconds"]
    bar = tqdm(total=total, initial=state["step"], unit="step", desc="train", disable=not progress)
    training_mode(model, cfg.freeze_bn)
    stopped_early = False
    while state["step"] < total:
        epoch, k = divmod(state["step"], steps_per_epoch)
        order = epoch_order(train_idx, probs, np.random.default_rng([cfg.seed, epoch]))
        j = np.sort(order[k * cfg.batch_size : (k + 1) * cfg.batch_size])
        batch_rng = np.random.default_rng([cfg.seed, epoch, k])
        rgb, depth, lab = random_crop(
            (frames["rgb"][j], frames["depth"][j], frames["label"][j]),
            cfg.crop_height,
            cfg.crop_width,
            batch_rng,
        )
        rgb, depth, lab = augment(rgb, depth, lab, batch_rng)
        x = torch.from_numpy(network_input(rgb, depth))
        y = torch.from_numpy(lab.astype(np.int64))
        logits = model(x)
        loss = F.cross_entropy(logits, y, weight=weights)
        if cfg.dice_weight > 0:
            loss = loss + cfg.dice_weight * dice_loss(logits, y)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        sched.step()
        state["step"] += 1
        state["seconds"] = seconds0 + time.monotonic() - t_start
        state.setdefault("losses", []).append(round(loss.item(), 5))
        bar.update(1)
        bar.set_postfix(loss=f"{loss.item():.3f}")
        end_of_epoch = state["step"] % steps_per_epoch == 0
        out_of_time = max_minutes is not None and time.monotonic() - t_start > 60 * max_minutes
        if end_of_epoch or out_of_time or state["step"] % 100 == 0:
            if (end_of_epoch or out_of_time) and len(held_idx):
                cms = holdout_confusions(model, frames, held_idx, nc)
                miou = target_miou(cms[0.5])
                state["history"].append({"step": state["step"], "holdout_miou@0.5": miou})
                log.info("epoch %d: held-out mean IoU %.3f", epoch + 1, miou)
                if miou > state["best_miou"]:
                    state["best_miou"] = miou
                    checkpoint(BEST)
            checkpoint(LAST)
        if out_of_time and state["step"] < total:
            stopped_early = True
            break
    bar.close()
    if not (out_dir / BEST).is_file():
        checkpoint(BEST)
    summary = {
        "labels": list(labels),
        "params": num_params(model),
        "steps": state["step"],
        "total_steps": total,
        "stopped_early": stopped_early,
        "train_frames": int(len(train_idx)),
        "holdout_frames": int(len(held_idx)),
        "seconds": round(state["seconds"], 1),
        "history": state["history"],
        "config": asdict(cfg),
        "data": str(data_dir),
        "class_weights": [round(float(v), 3) for v in weights],
        "frame_share_by_class": _frame_share(frames["label"][train_idx], probs, nc),
        "final_loss": state["losses"][-1] if state.get("losses") else math.nan,
    }
    (out_dir / "train.json").write_text(json.dumps(summary, indent=1) + "\n")
    return summary
