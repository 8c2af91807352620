"""Training the frontier prior: frontier features -> true metres to the goal, a small MLP, ONNX.

Houses are split, not samples: `holdout_houses` house seeds spread evenly over the data's pick
the best epoch (the least regret at weight 1) and give the card's held-out figures. The loss is
a regression to the true metres plus a choice loss: the cross entropy between each selection's
softmax over -(path + predicted metres) / temperature and the same over the true totals, which
trains the network for the choice it is used for rather than for metres far from any choice.

The figure that matters is the one the agent acts on: at each
held-out selection, the frontier minimising path + weight x predicted metres, against the
frontier minimising path + true metres (the privileged ranking's choice); the card gives how
often they agree and the mean regret (true total of the chosen frontier minus the best), beside
the nearest frontier's (weight 0, the baseline's choice), for a few weights.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch

from objnav_mj.agent.frontier_features import FrontierFeatureSpec
from objnav_mj.onnx_session import card_path_for
from objnav_mj.perception.frontier_data import FrontierDataError
from objnav_mj.perception.scorer_train import export_mlp
from objnav_mj.safe_io import parse_json, read_regular

MODEL_NAME = "frontier-prior-mlp-v1"
INPUT_NAME = "features"
OUTPUT_NAME = "metres"
METRES_PER_UNIT = 10.0
CONFIG_MAX_BYTES = 1 << 20
WEIGHTS = (0.0, 0.5, 1.0, 1.5)


@dataclass
class FrontierTrainConfig:
    """Every knob of a training run (written into the card)."""

    epochs: int = 40
    batch_size: int = 512
    lr: float = 1e-4
    weight_decay: float = 1e-3
    hidden: int = 128
    dropout: float = 0.3
    holdout_houses: int = 20
    listwise: float = 1.0  # weight of the choice loss beside the regression's
    temperature_m: float = 2.0  # metres of total path that make a choice e times less likely
    seed: int = 0
    threads: int = 1


class FrontierNet(torch.nn.Module):
    """Normalise -> MLP (two hidden ReLU layers) -> softplus: metres / METRES_PER_UNIT."""

    def __init__(
        self, size: int, hidden: int, mean: np.ndarray, std: np.ndarray, dropout: float = 0.0
    ) -> None:
        super().__init__()
        self.register_buffer("mean", torch.as_tensor(mean, dtype=torch.float32))
        self.register_buffer("std", torch.as_tensor(std, dtype=torch.float32))
        self.net = torch.nn.Sequential(
            torch.nn.Linear(size, hidden),
            torch.nn.ReLU(),
            torch.nn.Dropout(dropout),
            torch.nn.Linear(hidden, hidden),
            torch.nn.ReLU(),
            torch.nn.Linear(hidden, 1),
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(N, D) features -> (N, 1) predicted metres / METRES_PER_UNIT."""
        return torch.nn.functional.softplus(self.net((x - self.mean) / self.std))


def group_log_softmax(z: torch.Tensor, groups: torch.Tensor, n: int) -> torch.Tensor:
    """log softmax of z within each group (groups: ids 0..n-1)."""
    top = torch.full((n,), -torch.inf).scatter_reduce(0, groups, z, "amax")
    e = torch.exp(z - top[groups])
    total = torch.zeros(n).index_add(0, groups, e)
    return z - top[groups] - torch.log(total[groups])


def choice_loss(
    pred: torch.Tensor,
    truth: torch.Tensor,
    paths: torch.Tensor,
    groups: torch.Tensor,
    temperature: float,
) -> torch.Tensor:
    """Cross entropy between the choice distributions over each selection's frontiers: the
    predicted totals' and the true totals' (softmax of -total / temperature)."""
    n = int(groups.max()) + 1
    logp = group_log_softmax(-(paths + pred) / temperature, groups, n)
    target = torch.exp(group_log_softmax(-(paths + truth) / temperature, groups, n))
    return -(target * logp).sum() / n


@dataclass
class FrontierData:
    """Every selection of every episode, concatenated."""

    features: np.ndarray
    labels: np.ndarray  # metres
    paths: np.ndarray  # metres
    groups: np.ndarray  # a selection id unique over the whole set
    houses: np.ndarray
    vocabulary: tuple[str, ...]


def load_frontier_data(data_dirs: list[Path]) -> FrontierData:
    """The samples of one or more build-frontier-data folders (their vocabularies must agree)."""
    feats, labels, paths, groups, houses = [], [], [], [], []
    vocab: tuple[str, ...] | None = None
    offset = 0
    for d in data_dirs:
        d = Path(d)
        meta_path = d / "config.json"
        meta = parse_json(
            read_regular(meta_path, CONFIG_MAX_BYTES, FrontierDataError, "data config"),
            meta_path,
            FrontierDataError,
            "data config",
        )
        try:
            v = tuple(str(c) for c in meta["vocabulary"])
        except (KeyError, TypeError) as exc:
            raise FrontierDataError(f"{meta_path}: no vocabulary list ({exc})") from None
        if vocab is not None and v != vocab:
            raise FrontierDataError(f"{d}: vocabulary {v} differs from {vocab}")
        vocab = v
        width = FrontierFeatureSpec(v).size
        for f in sorted((d / "samples").glob("*.npz")):
            with np.load(f, allow_pickle=False) as z:
                x = np.asarray(z["features"], np.float32)
                if x.ndim != 2 or x.shape[1] != width:
                    raise FrontierDataError(f"{f}: features of width {x.shape}, want {width}")
                if len(x) == 0:
                    continue
                feats.append(x)
                labels.append(np.asarray(z["labels"], np.float32))
                paths.append(np.asarray(z["paths"], np.float32))
                groups.append(np.asarray(z["groups"], np.int64) + offset)
                houses.append(np.full(len(x), int(z["house"]), np.int64))
                offset = int(groups[-1].max()) + 1
    if not feats or vocab is None:
        raise FrontierDataError(f"{data_dirs}: no samples/*.npz (run build-frontier-data)")
    return FrontierData(
        np.concatenate(feats),
        np.concatenate(labels),
        np.concatenate(paths),
        np.concatenate(groups),
        np.concatenate(houses),
        vocab,
    )


def selection_figures(
    pred: np.ndarray,
    truth: np.ndarray,
    paths: np.ndarray,
    groups: np.ndarray,
    weights: tuple[float, ...] = WEIGHTS,
) -> dict[str, dict[str, float]]:
    """Per weight w: the share of selections (with >= 2 frontiers) choosing the privileged
    ranking's frontier by path + w x pred, and the mean regret in metres."""
    order = np.argsort(groups, kind="stable")
    g, p, t, d = groups[order], pred[order], truth[order], paths[order]
    starts = np.flatnonzero(np.r_[True, g[1:] != g[:-1]])
    ends = np.r_[starts[1:], len(g)]
    out = {}
    for w in weights:
        hits, regrets = [], []
        for a, b in zip(starts, ends, strict=True):
            if b - a < 2:
                continue
            true_total = d[a:b] + t[a:b]
            i = int(np.argmin(d[a:b] + w * p[a:b]))
            hits.append(i == int(np.argmin(true_total)))
            regrets.append(float(true_total[i] - true_total.min()))
        out[f"w{w}"] = {
            "agreement": round(float(np.mean(hits)), 4),
            "regret_m": round(float(np.mean(regrets)), 3),
            "selections": len(hits),
        }
    return out


def train_frontier_prior(data_dirs: list[Path], out_path: Path, cfg: FrontierTrainConfig) -> dict:
    """Train, keep the best held-out epoch, write out_path (.onnx) and its card; the card."""
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(cfg.threads)
    t0 = time.perf_counter()
    data = load_frontier_data(data_dirs)
    spec = FrontierFeatureSpec(data.vocabulary)
    seeds = np.unique(data.houses)
    if not 1 <= cfg.holdout_houses < seeds.size:
        raise FrontierDataError(f"--holdout-houses {cfg.holdout_houses}: need 1..{seeds.size - 1}")
    held_seeds = seeds[
        np.unique(np.linspace(0, seeds.size - 1, cfg.holdout_houses).round().astype(int))
    ]
    ho = np.isin(data.houses, held_seeds.astype(seeds.dtype))
    tr = ~ho
    x, y = data.features, data.labels / METRES_PER_UNIT
    mean, std = x[tr].mean(0), x[tr].std(0) + 1e-3
    net = FrontierNet(spec.size, cfg.hidden, mean, std, cfg.dropout)
    opt = torch.optim.AdamW(net.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    xt, yt = torch.from_numpy(x[tr]), torch.from_numpy(y[tr])
    dt = torch.from_numpy(data.paths[tr] / METRES_PER_UNIT)
    _, gt = np.unique(data.groups[tr], return_inverse=True)
    members = np.split(np.argsort(gt, kind="stable"), np.flatnonzero(np.diff(np.sort(gt))) + 1)
    xh = torch.from_numpy(x[ho])
    rng = np.random.default_rng(cfg.seed)
    best: tuple[float, int, dict] | None = None
    history = []
    per_batch = max(cfg.batch_size // max(int(np.mean([len(m) for m in members])), 1), 1)
    temperature = cfg.temperature_m / METRES_PER_UNIT
    for epoch in range(cfg.epochs):
        net.train()
        order = rng.permutation(len(members))
        for i in range(0, len(order), per_batch):
            chosen = [members[j] for j in order[i : i + per_batch]]
            idx = torch.from_numpy(np.concatenate(chosen))
            local = torch.from_numpy(np.repeat(np.arange(len(chosen)), [len(c) for c in chosen]))
            pred = net(xt[idx])[:, 0]
            loss = torch.nn.functional.smooth_l1_loss(pred, yt[idx])
            if cfg.listwise > 0:
                loss = loss + cfg.listwise * choice_loss(pred, yt[idx], dt[idx], local, temperature)
            opt.zero_grad()
            loss.backward()
            opt.step()
        net.eval()
        with torch.no_grad():
            pred = net(xh).numpy()[:, 0]
        regret = selection_figures(
            pred * METRES_PER_UNIT, data.labels[ho], data.paths[ho], data.groups[ho], (1.0,)
        )["w1.0"]["regret_m"]
        history.append(regret)
        if best is None or regret < best[0]:
            best = (regret, epoch, {k: v.clone() for k, v in net.state_dict().items()})
    assert best is not None
    net.load_state_dict(best[2])
    net.eval()
    with torch.no_grad():
        pred = net(xh).numpy()[:, 0] * METRES_PER_UNIT
    out_path = Path(out_path)
    export_mlp(net, spec.size, out_path, INPUT_NAME, OUTPUT_NAME)
    card = {
        "model": MODEL_NAME,
        "categories": list(spec.categories),
        "feature_names": list(spec.names),
        "metres_per_unit": METRES_PER_UNIT,
        "params": sum(p.numel() for p in net.parameters()),
        "train_config": asdict(cfg),
        "data": {
            "samples": len(x),
            "selections": int(np.unique(data.groups).size),
            "train_samples": int(tr.sum()),
            "holdout_samples": int(ho.sum()),
            "house_seeds": [int(seeds[0]), int(seeds[-1]), int(seeds.size)],
            "holdout_house_seeds": [int(s) for s in held_seeds],
        },
        "best_epoch": best[1],
        "holdout_regret_m_by_epoch": history,
        "holdout": {
            "mae_m": round(float(np.mean(np.abs(pred - data.labels[ho]))), 3),
            "mae_m_constant": round(
                float(np.mean(np.abs(np.median(data.labels[tr]) - data.labels[ho]))), 3
            ),
            "selection": selection_figures(pred, data.labels[ho], data.paths[ho], data.groups[ho]),
        },
        "train_seconds": round(time.perf_counter() - t0, 1),
    }
    card_path_for(out_path).write_text(json.dumps(card, indent=1) + "\n")
    return card
