"""Versions of the scene generator: each is bumped whenever the bytes it writes for a seed change.

Version 1 (one storey, 4-10 rooms) keeps writing the bytes of the frozen v1 splits; version 2
(HM3D-sized one- and two-storey houses) is selected explicitly by `generator_version=2`;
version 3 (the hard tier: layout families, one to three storeys) by `generator_version=3`.
"""

GENERATOR_VERSIONS: dict[int, str] = {1: "1.1.0", 2: "2.1.0", 3: "3.1.0"}
GENERATOR_VERSION = GENERATOR_VERSIONS[1]
"""The v1 generator's version string (what v1 splits and callers without a version get)."""
