"""Shared seed helpers: range parsing and the process-stable hash."""

import subprocess
import sys

import pytest

from objnav_mj.seeding import parse_seeds, stable_hash


def test_parse_seeds_sorts_and_deduplicates() -> None:
    assert parse_seeds("7,0-3, 2") == [0, 1, 2, 3, 7]


@pytest.mark.parametrize("bad", ["a-b", "5-2", "", "-3", "1,x"])
def test_parse_seeds_names_the_bad_part(bad: str) -> None:
    with pytest.raises(ValueError, match="seed"):
        parse_seeds(bad)


def test_stable_hash_is_the_same_in_another_process() -> None:
    code = "from objnav_mj.seeding import stable_hash; print(stable_hash('val/house_1000'))"
    other = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert int(other.stdout) == stable_hash("val/house_1000")
    assert stable_hash("a") != stable_hash("b")
    assert stable_hash("a", "little") != stable_hash("a", "big")
