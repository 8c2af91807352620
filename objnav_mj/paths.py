"""Where the frozen benchmark data (scenes/, episodes/, configs/, results/) lives."""

from __future__ import annotations

from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent


def data_root() -> Path:
    """Repository root holding scenes/ and episodes/.

    The project is installed editable (`pip install -e .`), so the data sits next to the
    package; otherwise fall back to the current directory.
    """
    repo = PACKAGE_DIR.parent
    if (repo / "episodes").is_dir() and (repo / "scenes").is_dir():
        return repo
    return Path.cwd()


def scenes_dir(split: str) -> Path:
    """Directory of a split's MJCF + metadata files."""
    return data_root() / "scenes" / split


def episodes_file(split: str) -> Path:
    """Gzipped JSON episode file of a split."""
    return data_root() / "episodes" / f"{split}.json.gz"


def configs_dir() -> Path:
    """Directory of the ablation / run configuration YAML files."""
    return data_root() / "configs"
