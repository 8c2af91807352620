"""The frontier prior's data and training: a recorded episode, then train -> export -> load."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from objnav_mj.agent.frontier_features import FrontierFeatureSpec
from objnav_mj.bench.config import build_run_config
from objnav_mj.episodes.schema import load_episodes
from objnav_mj.paths import episodes_file
from objnav_mj.perception.frontier_data import (
    LABEL_CAP_M,
    FrontierDataWorker,
    sighting_vocabulary,
)


def test_a_recorded_episode_holds_every_selection_with_true_metres(tmp_path: Path):
    cfg = build_run_config(
        None,
        None,
        [
            "split=mini",
            "agent.variant=frontier",
            "agent.detector=gt",
            "sim.width=320",
            "sim.height=240",
            "sim.max_steps=40",
            "save_steps=false",
        ],
    )
    vocab = sighting_vocabulary()
    worker = FrontierDataWorker(cfg, tmp_path / "run", vocab)
    try:
        worker.run(load_episodes(episodes_file("mini"))[0])
    finally:
        worker.close()
    rec = worker.recorder
    assert rec is not None
    arrays = rec.arrays(FrontierFeatureSpec(vocab).size)
    x, y, g = arrays["features"], arrays["labels"], arrays["groups"]
    assert x.shape == (len(y), FrontierFeatureSpec(vocab).size) and len(y) > 0
    assert np.isfinite(x).all() and ((y >= 0) & (y <= LABEL_CAP_M)).all()
    assert (np.diff(g) >= 0).all() and g.max() >= 2  # several selections, in order
    assert len(np.unique(y)) > 1  # frontiers differ in how far the goal is
    spec = FrontierFeatureSpec(vocab)
    path = arrays["paths"]
    assert np.allclose(x[:, spec.names.index("path")] * 10.0, path, atol=1e-4)


def _write(folder: Path, vocab: tuple[str, ...], rng: np.random.Generator) -> None:
    """Synthetic selections: the goal is behind the frontiers that lead away from the known
    part (`away_from_known` > 0), whatever their path."""
    spec = FrontierFeatureSpec(vocab)
    (folder / "samples").mkdir(parents=True)
    (folder / "config.json").write_text(json.dumps({"vocabulary": list(vocab)}))
    away = spec.names.index("away_from_known")
    for house in range(6):
        x = rng.normal(0, 1, (120, spec.size)).astype(np.float32)
        paths = rng.uniform(1, 8, 120).astype(np.float32)
        x[:, spec.names.index("path")] = paths / 10
        labels = np.where(x[:, away] > 0, 2.0, 20.0).astype(np.float32)
        np.savez_compressed(
            folder / "samples" / f"house_{house}.npz",
            house=np.int32(house),
            features=x,
            labels=labels,
            paths=paths,
            groups=np.repeat(np.arange(30), 4).astype(np.int32),
        )


def test_train_export_load_and_the_choice_beats_the_nearest(tmp_path: Path):
    pytest.importorskip("torch")
    from objnav_mj.agent.frontier_prior import FrontierPrior
    from objnav_mj.perception.frontier_train import FrontierTrainConfig, train_frontier_prior

    vocab = ("bed", "sofa")
    _write(tmp_path / "data", vocab, np.random.default_rng(0))
    out = tmp_path / "model" / "frontier_prior.onnx"
    card = train_frontier_prior(
        [tmp_path / "data"], out, FrontierTrainConfig(epochs=25, holdout_houses=2, lr=3e-3)
    )
    sel = card["holdout"]["selection"]
    assert sel["w1.0"]["regret_m"] < sel["w0.0"]["regret_m"]  # it learned where goals are
    prior = FrontierPrior(out)
    assert prior.spec.categories == vocab
    x = np.zeros((2, prior.spec.size), np.float32)
    x[:, prior.spec.names.index("away_from_known")] = [3.0, -3.0]
    near, far = prior.remaining(x)
    assert near < far


def test_data_from_another_vocabulary_is_refused(tmp_path: Path):
    pytest.importorskip("torch")
    from objnav_mj.perception.frontier_data import FrontierDataError
    from objnav_mj.perception.frontier_train import load_frontier_data

    rng = np.random.default_rng(1)
    _write(tmp_path / "a", ("bed",), rng)
    _write(tmp_path / "b", ("sofa",), rng)
    with pytest.raises(FrontierDataError, match="vocabulary"):
        load_frontier_data([tmp_path / "a", tmp_path / "b"])
    with pytest.raises(FrontierDataError, match="config.json"):
        load_frontier_data([tmp_path / "missing"])
    (tmp_path / "empty" / "samples").mkdir(parents=True)
    (tmp_path / "empty" / "config.json").write_text('{"vocabulary": ["bed"]}')
    with pytest.raises(FrontierDataError, match="no samples"):
        load_frontier_data([tmp_path / "empty"])
