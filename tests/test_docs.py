"""The README and docs/ stay documents for users: short, undated, with a working agent example
and links that resolve inside the repository."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from objnav_mj.bench.agent_api import BenchAgent, EpisodeStart
from objnav_mj.types import Action, CameraIntrinsics, Observation

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
DOCS = sorted((ROOT / "docs").glob("*.md"))
INTR = CameraIntrinsics(width=64, height=48, hfov=1.38, min_depth=0.5, max_depth=5.0)
DATE = re.compile(r"20[0-9]{2}-[0-9]{2}-[0-9]{2}")


def test_readme_is_short_and_undated():
    text = README.read_text()
    assert len(text.splitlines()) <= 150
    assert not DATE.findall(text)
    assert "pip install -e . && objnav-bench run --split val" in text
    assert "pip install -e '.[test]' && pytest -q" in text
    durations = re.findall(r"\b\d+(?:\.\d+)? ?(?:ms|s|min|minutes?|seconds?|hours?)\b", text)
    assert len(durations) <= 3, durations  # a val run's time; the suite's, in min and s


def test_docs_are_short_and_nearly_undated():
    assert len(DOCS) > 5
    long = {p.name: n for p in DOCS if (n := len(p.read_text().splitlines())) > 450}
    assert not long, long
    assert sum(len(DATE.findall(p.read_text())) for p in DOCS) <= 3


def test_doc_links_resolve_inside_the_repository():
    """Every docs/X.md, results/... or scripts/... path the README and docs name exists."""
    named = re.compile(r"`?((?:docs|results|scripts|configs|examples)/[\w./-]+\.(?:md|py|sh|yaml))")
    missing = set()
    for path in (README, *DOCS, ROOT / "CHANGELOG.md"):
        for ref in named.findall(path.read_text()):
            if "<" not in ref and not (ROOT / ref).exists():
                missing.add(f"{path.name}: {ref}")
    assert not missing, sorted(missing)
    for path in (README, *DOCS):
        assert "../shared" not in path.read_text() and "DESIGN.md" not in path.read_text()


def _readme_agent():
    text = README.read_text()
    code = text.split("<!-- agent-example:begin -->", 1)[1].split("<!-- agent-example:end -->")[0]
    code = code.strip().removeprefix("```python").removesuffix("```")
    assert len([line for line in code.splitlines() if line.strip()]) <= 10
    namespace: dict = {}
    exec(compile(code, "README.md", "exec"), namespace)  # the README's own code, as printed
    factory = re.search(r"--agent my_agent:(\w+)", text).group(1)  # the command it shows
    return namespace[factory]()


def _obs(depth_m: float) -> Observation:
    return Observation(
        rgb=np.zeros((48, 64, 3), np.uint8),
        depth=np.full((48, 64), depth_m, np.float32),
        semantic=np.full((48, 64), -1, np.int32),
        gps=np.zeros(2),
        compass=0.0,
        objectgoal="bed",
        intrinsics=INTR,
        camera_height=0.88,
    )


def test_readme_agent_is_a_bench_agent_that_walks_and_turns():
    agent = _readme_agent()
    assert isinstance(agent, BenchAgent) and agent.needs_semantic is False
    agent.reset(EpisodeStart("e0", "bed", INTR, 0.88, seed=0, max_steps=500))
    assert agent.act(_obs(3.0)) == Action.MOVE_FORWARD  # open floor ahead
    assert agent.act(_obs(0.55)) == Action.TURN_LEFT  # a wall just ahead
    assert agent.act(_obs(0.0)) == Action.TURN_LEFT  # nothing in range: too near to measure
