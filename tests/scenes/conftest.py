"""Shared fixtures for the scenes tests: a few generated houses, written once per session."""

from __future__ import annotations

from pathlib import Path

import pytest

from objnav_mj.scenes.generate import write_house

SEEDS = (0, 1, 11)  # 11 is a four-room house without corridor, 0 and 1 have corridors
# (test_scenes_generate.py repeats this tuple; keep them equal)


@pytest.fixture(scope="session")
def house_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("houses")
    for seed in SEEDS:
        write_house(seed, out)
    return out
