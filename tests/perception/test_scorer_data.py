"""Recording the learned scorer's data: the agent's own contexts, the oracle's scores as labels."""

from __future__ import annotations

import math
from pathlib import Path

from objnav_mj.bench.config import build_run_config
from objnav_mj.constants import SCORE_KEYS
from objnav_mj.episodes.schema import load_episodes
from objnav_mj.paths import episodes_file
from objnav_mj.perception.scorer_data import RecordingWorker, Sample, load_samples, write_samples
from objnav_mj.vlm.context_io import context_from_dict


def test_a_recorded_episode_holds_every_kth_context_and_the_oracles_scores(tmp_path: Path):
    cfg = build_run_config(
        None,
        None,
        [
            "split=mini",
            "agent.detector=gt",
            "sim.width=320",
            "sim.height=240",
            "sim.max_steps=24",
            "save_steps=false",
        ],
    )
    worker = RecordingWorker(cfg, tmp_path / "run", every=3)
    try:
        episode = load_episodes(episodes_file("mini"))[0]
        worker.run(episode)
    finally:
        worker.close()
    rec = worker.recorder
    assert rec is not None and rec.calls >= 12
    assert len(rec.samples) == math.ceil(rec.calls / 3)
    steps = [ctx["step"] for ctx, _ in rec.samples]
    assert steps == sorted(steps) and steps[1] - steps[0] >= 3
    for ctx, scores in rec.samples:
        assert sorted(scores) == sorted(SCORE_KEYS)
        assert all(0.0 <= v <= 1.0 for v in scores.values())
        assert context_from_dict(ctx).target == episode.object_category
    assert len({tuple(s.values()) for _, s in rec.samples}) > 1  # the labels change as it moves
    path = tmp_path / "samples" / "e.jsonl.gz"
    path.parent.mkdir()
    write_samples(path, [Sample(episode.episode_id, 7, c, s) for c, s in rec.samples])
    back = load_samples(tmp_path)
    assert [b.scores for b in back] == [s for _, s in rec.samples]
    assert all(b.house == 7 for b in back)
