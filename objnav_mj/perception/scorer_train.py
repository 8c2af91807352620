"""Training the learned scorer: contexts -> the oracle's four scores, a small MLP, ONNX out.

Features come from `objnav_mj.vlm.scorer_features.context_features` (what the backend runs).
Houses are split, not samples: the last `holdout_houses` house seeds of the data set pick the
best epoch and give the card's held-out figures, so no held-out query shares a house with a
training one. Training samples are doubled by the left-right mirror. The exported graph holds
the input normalisation and the output sigmoid, so the backend only computes features; the
card's `stretch` (the oracle's centred spread over the network's, on the held-out houses)
widens the answered scores to the oracle's spread, since a regression to the mean is narrower
and the frontier choice compares values against absolute margins.
Held-out figures set the model beside the `prior` scorer on the same queries: the correlation
of each query's centred scores (which way is better, the part that ranks frontiers) with the
oracle's, and how often the best-scored way is the oracle's best.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch

from objnav_mj.constants import SCORE_KEYS
from objnav_mj.onnx_session import card_path_for
from objnav_mj.perception.export import OPSET
from objnav_mj.perception.scorer_data import Sample, ScorerDataError, load_samples
from objnav_mj.vlm.backends.learned import INPUT_NAME, OUTPUT_NAME
from objnav_mj.vlm.context_io import context_from_dict
from objnav_mj.vlm.scorer_features import (
    FeatureSpec,
    context_features,
    label_vector,
    mirror_labels,
)

MODEL_NAME = "learned-scorer-mlp-v1"


@dataclass
class ScorerTrainConfig:
    """Every knob of a training run (written into the card)."""

    epochs: int = 60
    batch_size: int = 256
    lr: float = 1e-3
    weight_decay: float = 1e-2
    hidden: int = 128
    dropout: float = 0.3
    holdout_houses: int = 15
    seed: int = 0
    threads: int = 1


class ScorerNet(torch.nn.Module):
    """Normalise -> MLP (two hidden ReLU layers, dropout in training) -> sigmoid: the four
    scores in [0, 1]."""

    def __init__(
        self, size: int, hidden: int, mean: np.ndarray, std: np.ndarray, dropout: float = 0.0
    ) -> None:
        super().__init__()
        self.register_buffer("mean", torch.as_tensor(mean, dtype=torch.float32))
        self.register_buffer("std", torch.as_tensor(std, dtype=torch.float32))
        self.net = torch.nn.Sequential(
            torch.nn.Dropout(dropout),
            torch.nn.Linear(size, hidden),
            torch.nn.ReLU(),
            torch.nn.Dropout(dropout),
            torch.nn.Linear(hidden, hidden // 2),
            torch.nn.ReLU(),
            torch.nn.Linear(hidden // 2, len(SCORE_KEYS)),
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(N, D) features -> (N, 4) scores."""
        return torch.sigmoid(self.net((x - self.mean) / self.std))


def export_mlp(
    net: torch.nn.Module, size: int, out_path: Path, input_name: str, output_name: str
) -> None:
    """Export a (N, size) -> (N, k) network to ONNX with a dynamic batch axis."""
    out_path.parent.mkdir(parents=True, exist_ok=True)
    torch.onnx.export(
        net,
        torch.zeros(1, size),
        str(out_path),
        input_names=[input_name],
        output_names=[output_name],
        dynamic_axes={input_name: {0: "n"}, output_name: {0: "n"}},
        opset_version=OPSET,
        dynamo=False,
    )


def vocabulary(samples: list[Sample]) -> tuple[str, ...]:
    """Every detected category in the data, sorted (the card's `categories`)."""
    return tuple(sorted({d["category"] for s in samples for d in s.context["detections"]}))


def arrays(samples: list[Sample], spec: FeatureSpec) -> tuple[np.ndarray, np.ndarray]:
    """(features (N, D), labels (N, 4)) of the samples."""
    x = np.stack([context_features(context_from_dict(s.context), spec) for s in samples])
    y = np.stack([label_vector(s.scores) for s in samples])
    return x, y


def split_by_house(houses: np.ndarray, holdout: int) -> tuple[np.ndarray, np.ndarray]:
    """Boolean masks (train, held out): the last `holdout` house seeds are held out."""
    seeds = np.unique(houses)
    if holdout < 1 or holdout >= seeds.size:
        raise ScorerDataError(f"--holdout-houses {holdout} must be in 1..{seeds.size - 1}")
    held = np.isin(houses, seeds[-holdout:])
    return ~held, held


def agreement(pred: np.ndarray, truth: np.ndarray) -> dict[str, float]:
    """How well per-query scores order the ways like the oracle's: the correlation of the
    centred scores, and the share of queries whose best way is the oracle's best (among the
    queries where the oracle's best stands out by 0.02 or more)."""
    pc = pred - pred.mean(1, keepdims=True)
    tc = truth - truth.mean(1, keepdims=True)
    r = float(np.corrcoef(pc.ravel(), tc.ravel())[0, 1]) if pc.std() > 0 else 0.0
    top = np.sort(truth, 1)
    clear = (top[:, -1] - top[:, -2]) >= 0.02
    hit = pred.argmax(1) == truth.argmax(1)
    return {
        "centred_r": round(r, 4),
        "best_way_agreement": round(float(hit[clear].mean()) if clear.any() else 0.0, 4),
        "queries_with_clear_best": int(clear.sum()),
    }


def centred_std(scores: np.ndarray) -> float:
    """Spread of each query's scores around its own mean (what orders the ways)."""
    return float((scores - scores.mean(1, keepdims=True)).std())


def prior_scores(samples: list[Sample]) -> np.ndarray:
    """The packaged `prior` scorer's four scores on the same queries (its noise off)."""
    from objnav_mj.vlm.backends.prior import PriorBackend

    prior = PriorBackend(score_noise=0.0, room_error=0.0)
    rng = np.random.default_rng(0)
    return np.stack(
        [label_vector(prior.judge(context_from_dict(s.context), rng).scores) for s in samples]
    )


def train_scorer(data_dir: Path, out_path: Path, cfg: ScorerTrainConfig) -> dict:
    """Train, keep the best held-out epoch, write out_path (.onnx) and its card; the card."""
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(cfg.threads)
    t0 = time.perf_counter()
    samples = load_samples(data_dir)
    spec = FeatureSpec(vocabulary(samples))
    x, y = arrays(samples, spec)
    houses = np.array([s.house for s in samples])
    tr, ho = split_by_house(houses, cfg.holdout_houses)
    xt = np.concatenate([x[tr], x[tr][:, spec.mirror_index]])
    yt = np.concatenate([y[tr], mirror_labels(y[tr])])
    mean, std = xt.mean(0), xt.std(0) + 1e-3
    net = ScorerNet(spec.size, cfg.hidden, mean, std, cfg.dropout)
    opt = torch.optim.AdamW(net.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    xt_t, yt_t = torch.from_numpy(xt), torch.from_numpy(yt)
    xh_t, yh = torch.from_numpy(x[ho]), y[ho]
    rng = np.random.default_rng(cfg.seed)
    best: tuple[float, int, dict] | None = None
    history = []
    for epoch in range(cfg.epochs):
        net.train()
        order = rng.permutation(len(xt))
        for i in range(0, len(order), cfg.batch_size):
            idx = torch.from_numpy(order[i : i + cfg.batch_size])
            loss = torch.nn.functional.mse_loss(net(xt_t[idx]), yt_t[idx])
            opt.zero_grad()
            loss.backward()
            opt.step()
        net.eval()
        with torch.no_grad():
            pred = net(xh_t).numpy()
        mse = float(np.mean((pred - yh) ** 2))
        history.append(round(mse, 6))
        if best is None or mse < best[0]:
            best = (mse, epoch, {k: v.clone() for k, v in net.state_dict().items()})
    assert best is not None
    net.load_state_dict(best[2])
    net.eval()
    with torch.no_grad():
        pred = net(xh_t).numpy()
    held = [s for s, h in zip(samples, ho, strict=True) if h]
    out_path = Path(out_path)
    export_mlp(net, spec.size, out_path, INPUT_NAME, OUTPUT_NAME)
    seeds = np.unique(houses)
    card = {
        "model": MODEL_NAME,
        "categories": list(spec.categories),
        "feature_names": list(spec.names),
        "score_keys": list(SCORE_KEYS),
        "params": sum(p.numel() for p in net.parameters()),
        "train_config": asdict(cfg),
        "data": {
            "samples": len(samples),
            "train_samples": int(tr.sum()),
            "holdout_samples": int(ho.sum()),
            "house_seeds": [int(seeds[0]), int(seeds[-1]), int(seeds.size)],
            "holdout_house_seeds": [int(s) for s in seeds[-cfg.holdout_houses :]],
        },
        "stretch": round(centred_std(yh) / max(centred_std(pred), 1e-6), 3),
        "best_epoch": best[1],
        "holdout_mse_by_epoch": history,
        "holdout": {
            "mse": round(best[0], 6),
            "centred_std": {
                "oracle": round(centred_std(yh), 4),
                "learned": round(centred_std(pred), 4),
            },
            "mse_constant": round(float(np.mean((yt.mean(0) - yh) ** 2)), 6),
            "learned": agreement(pred, yh),
            "prior": agreement(prior_scores(held), yh),
        },
        "train_seconds": round(time.perf_counter() - t0, 1),
    }
    card_path_for(out_path).write_text(json.dumps(card, indent=1) + "\n")
    return card
