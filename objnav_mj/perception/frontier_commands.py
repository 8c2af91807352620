"""CLI commands of the learned frontier prior: build-frontier-data, train-frontier-prior
(docs/frontier-prior.md)."""

from __future__ import annotations

from pathlib import Path

import click

from objnav_mj.cli_support import fail
from objnav_mj.errors import ObjnavError


@click.command("build-frontier-data")
@click.option("--out", "out_dir", type=click.Path(path_type=Path), required=True)
@click.option(
    "--houses", default="100-199", show_default=True, help="train house seeds, e.g. 100-199"
)
@click.option("--episodes-per-house", type=int, default=1, show_default=True)
@click.option(
    "--config",
    "config_file",
    type=click.Path(path_type=Path, dir_okay=False, exists=True),
    default=None,
    help="the collecting agent's run config (e.g. configs/frontier_storeys.yaml)",
)
@click.argument("overrides", nargs=-1)
def build_frontier_data(
    out_dir: Path,
    houses: str,
    episodes_per_house: int,
    config_file: Path | None,
    overrides: tuple[str, ...],
) -> None:
    """Run a frontier agent on `train` houses (frozen into OUT/houses on demand) and record,
    at every frontier selection, each frontier's features and its true metres to the goal
    (resumable)."""
    from objnav_mj.perception.frontier_data import build_frontier_data as build

    try:
        paths = build(out_dir, houses, episodes_per_house, config_file, overrides)
    except (ObjnavError, ValueError) as exc:
        fail(str(exc))
    click.echo(f"{len(paths)} episodes of samples in {out_dir / 'samples'}")


@click.command("train-frontier-prior")
@click.option(
    "--data",
    "data_dirs",
    type=click.Path(path_type=Path, file_okay=False),
    required=True,
    multiple=True,
    help="a build-frontier-data folder (repeatable)",
)
@click.option(
    "--out",
    "out_path",
    type=click.Path(path_type=Path, dir_okay=False),
    required=True,
    help="the .onnx to write (its card .json beside it)",
)
@click.option("--epochs", type=click.IntRange(1, 1000), default=40, show_default=True)
@click.option("--lr", type=click.FloatRange(1e-6, 1.0), default=1e-4, show_default=True)
@click.option("--hidden", type=click.IntRange(4, 1024), default=128, show_default=True)
@click.option("--holdout-houses", type=click.IntRange(1, 10000), default=20, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True)
def train_frontier_prior(
    data_dirs: tuple[Path, ...],
    out_path: Path,
    epochs: int,
    lr: float,
    hidden: int,
    holdout_houses: int,
    seed: int,
) -> None:
    """Train the frontier prior MLP on build-frontier-data's samples; export ONNX + card."""
    from objnav_mj.perception.frontier_train import FrontierTrainConfig
    from objnav_mj.perception.frontier_train import train_frontier_prior as train

    if out_path.suffix != ".onnx":
        fail(f"--out {out_path}: must end in .onnx")
    cfg = FrontierTrainConfig(
        epochs=epochs, lr=lr, hidden=hidden, holdout_houses=holdout_houses, seed=seed
    )
    try:
        card = train(list(data_dirs), out_path, cfg)
    except (ObjnavError, ValueError) as exc:
        fail(str(exc))
    h = card["holdout"]
    sel = ", ".join(
        f"{w}: agree {v['agreement']} regret {v['regret_m']} m" for w, v in h["selection"].items()
    )
    click.echo(
        f"{out_path}: best epoch {card['best_epoch']}, held-out MAE {h['mae_m']} m "
        f"(constant {h['mae_m_constant']} m); selections {sel}"
    )
