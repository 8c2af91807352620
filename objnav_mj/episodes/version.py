"""Version of the episode generator: bumped whenever the episode bytes for a spec change."""

EPISODE_GENERATOR_VERSION = "1.0.0"
