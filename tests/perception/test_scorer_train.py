"""A tiny train -> export -> load round of the learned scorer on synthetic samples."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("torch")

from click.testing import CliRunner  # noqa: E402

from objnav_mj.cli import main  # noqa: E402
from objnav_mj.perception.scorer_data import Sample, load_samples, write_samples  # noqa: E402
from objnav_mj.perception.scorer_train import ScorerTrainConfig, train_scorer  # noqa: E402
from objnav_mj.vlm import PerceptionContext, RegionDetection, VLMRequest  # noqa: E402
from objnav_mj.vlm.backends.learned import LearnedBackend, LearnedScorer  # noqa: E402
from objnav_mj.vlm.context_io import context_from_dict, context_to_dict  # noqa: E402
from objnav_mj.vlm.parser import parse_response  # noqa: E402
from objnav_mj.vlm.scorer_features import context_features, label_vector  # noqa: E402


def _sample(rng: np.random.Generator, house: int, i: int) -> Sample:
    """A random room around the agent; the label: forward is good when the way ahead is open."""
    grid = np.zeros((81, 81), np.uint8)
    grid[20:60, 20:60] = 1
    ahead = int(rng.integers(45, 80))
    grid[38:43, 40:ahead] = 1
    if ahead < 79:
        grid[36:45, ahead] = 2
    heading = 0.0
    ctx = PerceptionContext(
        target="bed",
        detections=[RegionDetection("chair", "left", int(rng.integers(50, 900)), 1.5, 0.8)],
        obstacle_map=grid,
        agent_cell=(40, 40),
        agent_heading=heading,
        step=i,
        storey=0,
    )
    forward = 0.4 + 0.4 * (ahead - 45) / 35
    scores = {"forward": forward, "backward": 0.4, "turn_left": 0.5, "turn_right": 0.45}
    return Sample(f"house_{house}_000", house, context_to_dict(ctx), scores)


@pytest.fixture
def data_dir(tmp_path: Path) -> Path:
    rng = np.random.default_rng(0)
    (tmp_path / "samples").mkdir()
    for house in (1, 2, 3):
        rows = [_sample(rng, house, i) for i in range(40)]
        write_samples(tmp_path / "samples" / f"house_{house}_000.jsonl.gz", rows)
    return tmp_path


def test_train_export_load(data_dir: Path, tmp_path: Path):
    out = tmp_path / "model" / "scorer.onnx"
    card = train_scorer(data_dir, out, ScorerTrainConfig(epochs=30, holdout_houses=1, lr=3e-3))
    assert out.is_file() and out.with_suffix(".json").is_file()
    assert card["data"]["holdout_house_seeds"] == [3] and card["categories"] == ["chair"]
    # the exported graph on the inference features gives the card's held-out error
    samples = [s for s in load_samples(data_dir) if s.house == 3]
    scorer = LearnedScorer(out)
    x = np.stack([context_features(context_from_dict(s.context), scorer.spec) for s in samples])
    y = np.stack([label_vector(s.scores) for s in samples])
    pred = scorer.predict(x)
    assert float(np.mean((pred - y) ** 2)) == pytest.approx(card["holdout"]["mse"], abs=1e-6)
    # it learned the one regularity there is: more room ahead, a higher forward score
    assert card["holdout"]["mse"] < card["holdout"]["mse_constant"]
    assert np.corrcoef(pred[:, 0], y[:, 0])[0, 1] > 0.5
    reply = LearnedBackend(out).complete(
        VLMRequest(prompt="p", context=context_from_dict(samples[0].context))
    )
    parsed = parse_response(reply.text)
    stretched = np.clip(0.5 + card["stretch"] * (pred[0, 0] - 0.5), 0.0, 1.0)
    assert card["stretch"] > 0
    assert parsed.ok and parsed.raw_scores["forward"] == pytest.approx(float(stretched), abs=0.005)


def test_train_scorer_cli_rejects_bad_input(data_dir: Path, tmp_path: Path):
    runner = CliRunner()
    bad = runner.invoke(
        main, ["train-scorer", "--data", str(data_dir), "--out", str(tmp_path / "m.txt")]
    )
    assert bad.exit_code == 2 and "must end in .onnx" in bad.output
    few = runner.invoke(
        main,
        [
            "train-scorer",
            "--data",
            str(data_dir),
            "--out",
            str(tmp_path / "m.onnx"),
            "--holdout-houses",
            "3",
        ],
    )
    assert few.exit_code == 2 and "--holdout-houses 3" in few.output
    assert not (tmp_path / "m.onnx").exists()
    empty = runner.invoke(
        main, ["train-scorer", "--data", str(tmp_path / "model"), "--out", str(tmp_path / "m.onnx")]
    )
    assert empty.exit_code == 2 and "no samples" in empty.output


def test_build_scorer_data_refuses_houses_outside_train(tmp_path: Path):
    res = CliRunner().invoke(
        main, ["build-scorer-data", "--out", str(tmp_path / "d"), "--houses", "1100-1101"]
    )
    assert res.exit_code == 2 and "not train seeds" in res.output
