"""Frozen-output guard: the committed benchmark splits were generated with this version.

If this fails, a generator's bytes changed: bump its string in GENERATOR_VERSIONS
(objnav_mj/scenes/version.py), regenerate any frozen split deliberately, and record the new
digests here.
MuJoCo's XML writer may format numbers differently in other versions, so the check only runs
with the MuJoCo version the digests were recorded with.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import mujoco
import pytest

from objnav_mj.scenes.generate import write_house
from objnav_mj.scenes.version import GENERATOR_VERSIONS

RECORDED_WITH_MUJOCO = "4.0.1"
SEEDS = {1: (0, 3), 2: (0, 3), 3: (0, 3)}  # v2 house 3: two storeys; v3: 3 and 2 storeys
FROZEN = {
    "1.1.0": {
        "house_0.xml": "20f693b18b56f886a160b4f1d8205301fc22631b8923046b26cbff588504f768",
        "house_0.json": "8c5c9c7ac08f5f8076ce738cac5f181bc36287b5d3cb62cd7ee11c8d525c9182",
        "house_3.xml": "d04028512af36ace050ed8d1e6b52de544ed2944ae6d303a266c1291f6939c83",
        "house_3.json": "d645378719b228b688c17c07a744e54d51f67c51a26f65656cae3cd2c38c9a49",
    },
    "2.1.0": {
        "house_0.xml": "fc3ae9943c6a2e3337f2460a2d2021c32df7c2fb766c0b627e97faba95633c50",
        "house_0.json": "09e8484ed517947b44a9b76d29ff35edcb0efc184a6062ce7b3ed849b60a8568",
        "house_3.xml": "13f6f6467d1b6957d68f037ca1320bc3385b45154754ef2f4f68495fe9897d4b",
        "house_3.json": "03adb32521232011475aa026cc6a0fe31d113047c7482d18bddef2a0993816a1",
    },
    "3.1.0": {
        "house_0.xml": "fa76e1a7fa9a0a149b4a9ec1ae523a264316023817a15ec8550e931bf98d375b",
        "house_0.json": "666c6ec63ee106d4a61f0b46a50738a79a55218056f6428abeefb65ab9cf00c9",
        "house_3.xml": "9105be850b241c40977246436cfa4fc02de2085d5024d7f4e12fda7418ddd947",
        "house_3.json": "ac49b443623336f5009904a7d1076c9c4219ddbd83d50165e90ae95df18ddb0b",
    },
}


@pytest.mark.skipif(
    mujoco.__version__ != RECORDED_WITH_MUJOCO,
    reason=f"digests recorded with MuJoCo {RECORDED_WITH_MUJOCO}",
)
@pytest.mark.parametrize("generator", [1, 2, 3])
def test_generator_output_matches_frozen_digests(generator: int, tmp_path: Path) -> None:
    version = GENERATOR_VERSIONS[generator]
    assert version in FROZEN, f"generator version {version} has no recorded digests; add them"
    for seed in SEEDS[generator]:
        write_house(seed, tmp_path, generator_version=generator)
    for name, digest in FROZEN[version].items():
        got = hashlib.sha256((tmp_path / name).read_bytes()).hexdigest()
        assert got == digest, (
            f"{name} changed under generator version {version}: "
            "bump the version and record new digests"
        )
