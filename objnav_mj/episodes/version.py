"""Versions of the episode generator: bumped whenever the episode bytes for a spec change."""

EPISODE_GENERATOR_VERSIONS: dict[int, str] = {1: "1.0.0", 2: "2.2.0", 3: "3.0.0"}
"""Sampler number (splits.yaml `episode_sampler`) -> version recorded in files and manifests."""

EPISODE_GENERATOR_VERSION = EPISODE_GENERATOR_VERSIONS[1]
"""The v1 sampler's version (v1 splits and `generate episodes --sampler 1`)."""

SAMPLER_OF_GENERATOR: dict[int, int] = {1: 1, 2: 2, 3: 3}
"""Scene generator number -> the episode sampler written for its houses (the hard tier's
sampler 3 is the v2 rules with a start visibility check as far as the camera renders)."""
