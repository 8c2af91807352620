"""CLI commands of the learned detector: build-detector-data, train-detector, eval-detector,
tune-detector."""

from __future__ import annotations

from pathlib import Path

import click

from objnav_mj.cli_support import fail
from objnav_mj.errors import ObjnavError


def parse_look(text: str) -> tuple[tuple[str, float], ...]:
    """'chair=2,sofa=1.5' -> (('chair', 2.0), ('sofa', 1.5)); weights must be > 0."""
    out = []
    for item in (t.strip() for t in text.split(",")):
        if not item:
            continue
        cat, sep, w = item.partition("=")
        try:
            weight = float(w) if sep else 1.0
        except ValueError:
            raise ValueError(f"--look {item!r}: weight is not a number") from None
        if not cat or weight <= 0:
            raise ValueError(f"--look {item!r}: need CATEGORY=WEIGHT with WEIGHT > 0")
        out.append((cat, weight))
    return tuple(out)


@click.command("build-detector-data")
@click.option("--out", "out_dir", type=click.Path(path_type=Path), required=True)
@click.option("--houses", "num_houses", type=int, default=300, show_default=True)
@click.option("--frames-per-house", type=int, default=30, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--width", type=int, default=160, show_default=True)
@click.option("--height", type=int, default=120, show_default=True)
@click.option("--houses-per-shard", type=int, default=10, show_default=True)
@click.option("--generator-version", type=click.Choice(["1", "2"]), default="1", show_default=True)
@click.option(
    "--distractors",
    default="",
    help="comma-separated categories labelled as their own classes after the targets "
    "(e.g. armchair,bench,stool,picture_frame,mirror); others are background",
)
@click.option(
    "--look",
    "look",
    default="",
    help="object poses look at these categories with these weights, e.g. chair=2,sofa=2,"
    "bed=1,...; empty: the six targets, uniformly",
)
@click.option("--object-share", type=float, default=0.5, show_default=True)
@click.option("--workers", type=int, default=1, show_default=True, help="render processes")
def build_detector_data(
    out_dir: Path,
    num_houses: int,
    frames_per_house: int,
    seed: int,
    width: int,
    height: int,
    houses_per_shard: int,
    generator_version: str,
    distractors: str,
    look: str,
    object_share: float,
    workers: int,
) -> None:
    """Render labelled RGB-D frames from `train` houses into OUT (resumable)."""
    from objnav_mj.perception.dataset import DatasetSpec, build_dataset, train_house_seeds
    from objnav_mj.perception.labels import label_set

    try:
        if frames_per_house < 2 or houses_per_shard < 1 or width < 8 or height < 8:
            raise ValueError("need --frames-per-house >= 2, --houses-per-shard >= 1, size >= 8")
        if not 0 <= object_share <= 1 or workers < 1:
            raise ValueError("need 0 <= --object-share <= 1 and --workers >= 1")
        labels = label_set(tuple(c.strip() for c in distractors.split(",") if c.strip()))
        look_weights = parse_look(look)
        spec = DatasetSpec(
            house_seeds=train_house_seeds(num_houses, seed),
            frames_per_house=frames_per_house,
            seed=seed,
            width=width,
            height=height,
            houses_per_shard=houses_per_shard,
            generator_version=int(generator_version),
            labels=labels,
            look_weights=look_weights,
            object_share=object_share,
        )
        paths = build_dataset(out_dir, spec, workers=workers)
    except (ObjnavError, ValueError) as exc:
        fail(str(exc))
    click.echo(f"{len(paths)} shards, {num_houses * frames_per_house} frames in {out_dir}")


@click.command("train-detector")
@click.option("--data", "data_dir", type=click.Path(path_type=Path, file_okay=False), required=True)
@click.option("--out", "out_dir", type=click.Path(path_type=Path), required=True)
@click.option("--epochs", type=int, default=6, show_default=True)
@click.option("--batch-size", type=int, default=16, show_default=True)
@click.option("--lr", type=float, default=3e-3, show_default=True)
@click.option("--width", type=int, default=16, show_default=True, help="channels of stage 1")
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--holdout-houses", type=int, default=20, show_default=True)
@click.option("--threads", type=int, default=2, show_default=True)
@click.option("--resume", is_flag=True, help="continue from OUT/last.pt")
@click.option(
    "--oversample-power",
    type=float,
    default=0.0,
    show_default=True,
    help="draw frames showing rare classes more often (0: uniform, 1: classes about equal)",
)
@click.option(
    "--init-from",
    type=click.Path(path_type=Path, dir_okay=False, exists=True),
    default=None,
    help="warm start from this checkpoint's weights (fresh optimiser and schedule); a .pt "
    "checkpoint, or an exported .onnx model (e.g. the committed detector; needs --freeze-bn)",
)
@click.option(
    "--freeze-bn",
    is_flag=True,
    help="keep the batch norms' statistics fixed (required to train on from an .onnx)",
)
@click.option("--max-minutes", type=float, default=None, help="checkpoint and stop after this")
@click.option("--arch", type=click.Choice(["fpn", "unet"]), default="fpn", show_default=True)
@click.option(
    "--dice-weight",
    type=float,
    default=0.0,
    show_default=True,
    help="add this times the soft Dice loss of the classes present (0: cross-entropy only)",
)
@click.option(
    "--export",
    "export_path",
    type=click.Path(path_type=Path, dir_okay=False),
    default=None,
    help="write the best checkpoint as ONNX (+ card JSON) here",
)
def train_detector(
    data_dir: Path,
    out_dir: Path,
    epochs: int,
    batch_size: int,
    lr: float,
    width: int,
    seed: int,
    holdout_houses: int,
    threads: int,
    resume: bool,
    oversample_power: float,
    init_from: Path | None,
    freeze_bn: bool,
    max_minutes: float | None,
    arch: str,
    dice_weight: float,
    export_path: Path | None,
) -> None:
    """Train the RGB-D segmentation net on a build-detector-data set (seeded, resumable)."""
    from objnav_mj.perception.train import BEST, TrainConfig, train

    try:
        if min(epochs, batch_size, width, threads) < 1 or lr <= 0 or holdout_houses < 0:
            raise ValueError("epochs, batch size, width, threads must be >= 1 and lr > 0")
        if dice_weight < 0:
            raise ValueError(f"--dice-weight {dice_weight} is negative")
        if not 0 <= oversample_power <= 2:
            raise ValueError(f"--oversample-power {oversample_power} is not in [0, 2]")
        cfg = TrainConfig(
            epochs=epochs,
            batch_size=batch_size,
            lr=lr,
            width=width,
            seed=seed,
            holdout_houses=holdout_houses,
            threads=threads,
            oversample_power=oversample_power,
            init_from=None if init_from is None else str(init_from.resolve()),
            arch=arch,
            dice_weight=dice_weight,
            freeze_bn=freeze_bn,
        )
        summary = train(data_dir, out_dir, cfg, resume=resume, max_minutes=max_minutes)
        click.echo(
            f"{summary['steps']}/{summary['total_steps']} steps in {summary['seconds']:.0f} s, "
            f"final loss {summary['final_loss']:.3f}; history {summary['history']}"
        )
        if export_path is not None:
            from objnav_mj.perception.export import export_onnx

            card = export_onnx(out_dir / BEST, data_dir, export_path)
            click.echo(f"exported {export_path} (threshold {card['threshold']})")
    except (ObjnavError, ValueError) as exc:
        fail(str(exc))


@click.command("eval-detector")
@click.option("--split", default="val_v1", show_default=True, help="frozen split's houses")
@click.option(
    "--detector",
    "kinds",
    multiple=True,
    type=click.Choice(["learned", "gt_noisy", "gt"]),
    default=("learned", "gt_noisy"),
    show_default=True,
)
@click.option("--frames-per-house", type=int, default=30, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--model", "model_path", type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "--min-confidence",
    type=click.FloatRange(0.0, 1.0),
    default=None,
    help="score detections of at least this confidence (default: evaluate.EVAL_CONFIDENCE, "
    "the semantic detectors' 0.4; the agent keeps `learned` ones from its confidence_threshold)",
)
@click.option("--out", type=click.Path(path_type=Path), default=None, help="write OUT.json/.md")
def eval_detector(
    split: str,
    kinds: tuple[str, ...],
    frames_per_house: int,
    seed: int,
    model_path: Path | None,
    min_confidence: float | None,
    out: Path | None,
) -> None:
    """Per-category mask precision / recall / IoU and recall within 3 m on a split's houses."""
    from objnav_mj.perception.evaluate import evaluate, markdown_table, write_result

    try:
        if frames_per_house < 2:
            raise ValueError("--frames-per-house must be >= 2")
        cut = {} if min_confidence is None else {"min_confidence": min_confidence}
        result = evaluate(split, tuple(kinds), frames_per_house, seed, model_path, **cut)
    except (ObjnavError, ValueError) as exc:
        fail(str(exc))
    if out is not None:
        write_result(result, out)
    click.echo(markdown_table(result))


def _floats(text: str) -> tuple[float, ...]:
    return tuple(float(t) for t in text.split(",") if t.strip())


@click.command("tune-detector")
@click.option("--model", "model_path", type=click.Path(path_type=Path, dir_okay=False))
@click.option("--frames-per-house", type=int, default=30, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--thresholds", default="0.4,0.5,0.6,0.7", show_default=True)
@click.option("--min-regions", default="4,8,16,32", show_default=True, help="pixels at 160x120")
@click.option("--min-recall", type=float, default=0.6, show_default=True)
@click.option("--write", is_flag=True, help="store the chosen point in the model card")
def tune_detector(
    model_path: Path | None,
    frames_per_house: int,
    seed: int,
    thresholds: str,
    min_regions: str,
    min_recall: float,
    write: bool,
) -> None:
    """Operating point (threshold, smallest region) on the training run's held-out train
    houses: best mean target IoU with every target's recall within 3 m >= --min-recall."""
    from objnav_mj.perception.operating_point import tune_operating_point, write_operating_point

    try:
        if frames_per_house < 2:
            raise ValueError("--frames-per-house must be >= 2")
        ts = _floats(thresholds)
        ms = tuple(int(v) for v in _floats(min_regions))
        if not ts or not ms or min(ts) <= 0 or max(ts) >= 1 or min(ms) < 1:
            raise ValueError("--thresholds in (0, 1) and --min-regions >= 1, comma-separated")
        result = tune_operating_point(model_path, frames_per_house, seed, ts, ms, min_recall)
    except (ObjnavError, ValueError) as exc:
        fail(str(exc))
    click.echo("| threshold | min_region_px | mean_mask_iou | min_recall_within_3m |")
    click.echo("|---|---|---|---|")
    for r in result["grid"]:
        click.echo(
            f"| {r['threshold']:g} | {r['min_region_px']} | {r['mean_mask_iou']} | "
            f"{r['min_recall_within_3m']} |"
        )
    c = result["chosen"]
    click.echo(
        f"chosen: threshold {c['threshold']:g}, min_region_px {c['min_region_px']} "
        f"(held-out train houses {result['houses'][0]}..{result['houses'][-1]}, "
        f"{len(result['houses'])} houses x {frames_per_house} frames)"
    )
    if write:
        click.echo(f"wrote {write_operating_point(model_path, result)}")
