"""Pick the learned detector's operating point on held-out `train` houses, never on val.

The operating point is the probability under which a pixel is background (`threshold`) and
the smallest connected region that becomes a detection (`min_region_px`, at the network's
resolution). Both change what the model card's figures measure, so they are chosen the way
the checkpoint is: on the training run's held-out houses (the last `holdout_houses` seeds of
the data set, all `train` seeds), here with the evaluation pose sampler (`eval_frames`), so
the frames look like the ones `eval-detector` scores. Each grid point is scored with the same
`Tally` as the model card; the best mean mask IoU over the six targets wins among the points
whose recall within 3 m is at least `min_recall` for every target (the acceptance's two
figures), ties going to the smaller change from the card.
"""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

import numpy as np

from objnav_mj.agent.config import DetectorConfig
from objnav_mj.agent.learned_detector import (
    LearnedDetector,
    card_path_for,
    packaged_model_path,
    region_detections,
)
from objnav_mj.perception.evaluate import EVAL_CONFIDENCE, EvalError, Tally, eval_frames

DEFAULT_THRESHOLDS = (0.4, 0.5, 0.6, 0.7)
DEFAULT_MIN_REGIONS = (4, 8, 16, 32)


def holdout_houses(card: dict) -> list[int]:
    """The training run's held-out house seeds, from the model card; all must be `train`."""
    from objnav_mj.episodes.splits import get_spec

    try:
        seeds = [int(s) for s in card["data"]["house_seeds"]]
        n = int(card["train_config"]["holdout_houses"])
    except (KeyError, TypeError, ValueError) as exc:
        raise EvalError(
            f"model card lacks data.house_seeds / train_config.holdout_houses: {exc}"
        ) from exc
    if not 0 < n <= len(seeds):
        raise EvalError(f"model card: holdout_houses {n} of {len(seeds)} house seeds")
    held = sorted(set(seeds))[-n:]
    train = set(get_spec("train").seeds())
    outside = [s for s in held if s not in train]
    if outside:
        raise EvalError(f"model card: held-out houses {outside} are not train houses")
    return held


def tune_operating_point(
    model_path: Path | None = None,
    frames_per_house: int = 30,
    seed: int = 0,
    thresholds: tuple[float, ...] = DEFAULT_THRESHOLDS,
    min_regions: tuple[int, ...] = DEFAULT_MIN_REGIONS,
    min_recall: float = 0.6,
    houses: list[int] | None = None,
    progress: bool = True,
) -> dict:
    """Score every (threshold, min_region_px) on held-out train frames; returns the grid and
    the chosen point."""
    from objnav_mj.scenes.generate import write_house

    model_path = Path(model_path) if model_path is not None else packaged_model_path()
    card = json.loads(card_path_for(model_path).read_text())
    houses = holdout_houses(card) if houses is None else list(houses)
    generator = int(card.get("data", {}).get("generator_version", 2))
    detector = LearnedDetector(model_path)
    det_cfg = DetectorConfig(confidence_threshold=EVAL_CONFIDENCE)  # as eval-detector scores
    grid = [(float(t), int(m)) for t in thresholds for m in min_regions]
    tallies = {point: Tally() for point in grid}
    with tempfile.TemporaryDirectory() as tmp:
        files = [Path(write_house(s, Path(tmp), generator_version=generator)) for s in houses]
        for frame in eval_frames(files, frames_per_house, seed, progress):
            label, conf = detector.raw_label_map(frame.rgb, frame.depth)
            for (t, m), tally in tallies.items():
                lab = label.copy()
                lab[conf < t] = 0
                dets = region_detections(lab, conf, detector.card.labels, m, frame.depth.shape)
                dets = [d for d in dets if d.confidence >= det_cfg.confidence_threshold]
                tally.add_frame(
                    dets, frame.semantic, frame.depth, frame.categories, det_cfg.min_pixel_area
                )
    rows = []
    for (t, m), tally in tallies.items():
        summary = tally.summary()
        rows.append(
            {
                "threshold": t,
                "min_region_px": m,
                "mean_mask_iou": summary["mean_mask_iou"],
                "min_recall_within_3m": summary["min_recall_within_3m"],
            }
        )
    current = (float(card["threshold"]), int(card["min_region_px"]))
    chosen = choose(rows, min_recall, current)
    return {
        "houses": houses,
        "frames_per_house": frames_per_house,
        "seed": seed,
        "min_recall": min_recall,
        "card": {"threshold": current[0], "min_region_px": current[1]},
        "grid": rows,
        "chosen": chosen,
    }


def choose(rows: list[dict], min_recall: float, current: tuple[float, int]) -> dict:
    """The best mean IoU among rows meeting `min_recall` (all rows if none does); ties go to
    the row nearest the card's current point."""

    def distance(r: dict) -> float:
        return abs(r["threshold"] - current[0]) + abs(np.log2(r["min_region_px"] / current[1]))

    ok = [r for r in rows if (r["min_recall_within_3m"] or 0.0) >= min_recall] or rows
    return max(ok, key=lambda r: ((r["mean_mask_iou"] or 0.0), -distance(r)))


def write_operating_point(model_path: Path | None, result: dict) -> Path:
    """Set the card's threshold and min_region_px to the chosen point, recording the search."""
    model_path = Path(model_path) if model_path is not None else packaged_model_path()
    path = card_path_for(model_path)
    card = json.loads(path.read_text())
    card["threshold"] = result["chosen"]["threshold"]
    card["min_region_px"] = result["chosen"]["min_region_px"]
    card["operating_point"] = {k: result[k] for k in ("houses", "frames_per_house", "seed")}
    card["operating_point"]["grid"] = result["grid"]
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(card, indent=1) + "\n")
    tmp.replace(path)
    return path
