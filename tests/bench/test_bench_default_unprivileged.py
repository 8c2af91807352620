"""The default agent reads no privileged state: with the semantic image rendered and handed to
it every step, its records are those of a run where the image is never made."""

from __future__ import annotations

from typing import Any

import pytest

from objnav_mj.bench.config import validate_run_config
from objnav_mj.bench.episode import EpisodeWorker
from objnav_mj.bench.records import deterministic_view
from objnav_mj.bench.runner import load_split_episodes
from objnav_mj.types import Detection, Observation

EPISODES = ("house_1100_000", "house_1101_001")
MAX_STEPS = 40


class SemanticShown:
    """The agent's detector, declaring that it reads the semantic image (so the simulator
    renders it and the agent gets it); it detects as the real one does and counts the frames
    in which the image held labels."""

    needs_semantic = True

    def __init__(self, inner: Any) -> None:  # noqa: ANN401 - a Detector
        self.inner = inner
        self.labelled_frames = 0

    def detect(self, obs: Observation, rng: Any) -> list[Detection]:  # noqa: ANN401
        if obs.semantic is not None and (obs.semantic > 0).any():
            self.labelled_frames += 1
        return self.inner.detect(obs, rng)

    def __getattr__(self, name: str) -> Any:  # noqa: ANN401 - last_network_ms, clock, ...
        return getattr(self.inner, name)


class ShowingWorker(EpisodeWorker):
    """A worker whose agent is handed the semantic image every step."""

    shown: SemanticShown | None = None

    def _make_agent(self, seed: int, episode_id: str) -> Any:  # noqa: ANN401 - Agent
        agent = super()._make_agent(seed, episode_id)
        self.shown = SemanticShown(agent.detector)
        agent.detector = self.shown
        return agent


@pytest.fixture(scope="module")
def config():
    return validate_run_config(
        {"split": "val", "sim": {"max_steps": MAX_STEPS}, "save_steps": False}
    )


def test_the_default_full_agent_ignores_a_semantic_image_it_is_given(config, tmp_path):
    assert config.agent.variant == "full" and config.agent.exploration.frontier_prior == "learned"
    episodes = [e for e in load_split_episodes(config) if e.episode_id in EPISODES]
    plain = EpisodeWorker(config, tmp_path / "plain")
    shown = ShowingWorker(config, tmp_path / "shown")
    try:
        for episode in episodes:
            want = deterministic_view(plain.run(episode))
            got = deterministic_view(shown.run(episode))
            assert shown.shown is not None and shown.shown.labelled_frames > 0  # it was there
            assert got == want, episode.episode_id
    finally:
        plain.close()
        shown.close()
