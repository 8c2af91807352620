"""CLI commands of the learned scorer: build-scorer-data, train-scorer (docs/scorer.md)."""

from __future__ import annotations

from pathlib import Path

import click

from objnav_mj.cli_support import fail
from objnav_mj.errors import ObjnavError


@click.command("build-scorer-data")
@click.option("--out", "out_dir", type=click.Path(path_type=Path), required=True)
@click.option(
    "--houses", default="100-189", show_default=True, help="train house seeds, e.g. 100-189"
)
@click.option("--episodes-per-house", type=int, default=1, show_default=True)
@click.option("--every", type=int, default=3, show_default=True, help="keep every k-th query")
@click.option(
    "--config",
    "config_file",
    type=click.Path(path_type=Path, dir_okay=False, exists=True),
    default=None,
    help="the collecting agent's run config (e.g. configs/full_storeys.yaml)",
)
@click.argument("overrides", nargs=-1)
def build_scorer_data(
    out_dir: Path,
    houses: str,
    episodes_per_house: int,
    every: int,
    config_file: Path | None,
    overrides: tuple[str, ...],
) -> None:
    """Run the full agent on `train` houses (frozen into OUT/houses on demand) and record, at
    every k-th VLM query, its PerceptionContext and the oracle's scores (resumable)."""
    from objnav_mj.perception.scorer_data import build_scorer_data as build

    try:
        paths = build(out_dir, houses, episodes_per_house, every, config_file, overrides)
    except (ObjnavError, ValueError) as exc:
        fail(str(exc))
    click.echo(f"{len(paths)} episodes of samples in {out_dir / 'samples'}")


@click.command("train-scorer")
@click.option("--data", "data_dir", type=click.Path(path_type=Path, file_okay=False), required=True)
@click.option(
    "--out",
    "out_path",
    type=click.Path(path_type=Path, dir_okay=False),
    required=True,
    help="the .onnx to write (its card .json beside it)",
)
@click.option("--epochs", type=int, default=60, show_default=True)
@click.option("--lr", type=float, default=1e-3, show_default=True)
@click.option("--hidden", type=int, default=128, show_default=True)
@click.option("--weight-decay", type=float, default=1e-2, show_default=True)
@click.option("--dropout", type=float, default=0.3, show_default=True)
@click.option("--holdout-houses", type=int, default=15, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True)
def train_scorer(
    data_dir: Path,
    out_path: Path,
    epochs: int,
    lr: float,
    hidden: int,
    weight_decay: float,
    dropout: float,
    holdout_houses: int,
    seed: int,
) -> None:
    """Train the scorer MLP on build-scorer-data's samples and export it to ONNX + card."""
    from objnav_mj.perception.scorer_train import ScorerTrainConfig
    from objnav_mj.perception.scorer_train import train_scorer as train

    if out_path.suffix != ".onnx":
        fail(f"--out {out_path}: must end in .onnx")
    cfg = ScorerTrainConfig(
        epochs=epochs,
        lr=lr,
        hidden=hidden,
        weight_decay=weight_decay,
        dropout=dropout,
        holdout_houses=holdout_houses,
        seed=seed,
    )
    try:
        card = train(data_dir, out_path, cfg)
    except (ObjnavError, ValueError) as exc:
        fail(str(exc))
    h = card["holdout"]
    click.echo(
        f"{out_path}: best epoch {card['best_epoch']}, held-out MSE {h['mse']} "
        f"(constant {h['mse_constant']}), centred r {h['learned']['centred_r']} "
        f"(prior {h['prior']['centred_r']}), best-way agreement "
        f"{h['learned']['best_way_agreement']} (prior {h['prior']['best_way_agreement']})"
    )
