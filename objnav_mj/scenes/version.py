"""Version of the scene generator: bumped whenever the bytes it writes for a seed change."""

GENERATOR_VERSION = "1.1.0"
