"""Detector evaluation on frames rendered from a frozen split's houses (model card figures).

Frames come from the same pose sampler as the training set (half along random walks, half
looking at target objects), seeded per house. The learned detector gets an observation whose
`semantic` is all -1 (it must not need it); the semantic detectors get the real one.

Figures per target category, at the camera's full resolution:
- mask precision / recall / IoU: pixels, summed over all frames;
- recall within 3 m: a visible instance (>= `min_pixel_area` pixels, median depth <= 3 m)
  counts as found when detections of its category cover at least half of its pixels;
- detection precision: a detection counts as correct when at least half of its mask lies on
  objects of its category.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import numpy as np

from objnav_mj.agent.config import DEFAULT_CONFIDENCE, DetectorConfig
from objnav_mj.agent.detector import Detector, make_detector
from objnav_mj.errors import ObjnavError
from objnav_mj.types import TARGET_CATEGORIES, CameraIntrinsics, Observation

NEAR_M = 3.0
# detections kept for scoring: the semantic detectors' policy cut, under the learned card's
# pixel threshold, so the learned detector is scored at its card's operating point
EVAL_CONFIDENCE = DEFAULT_CONFIDENCE["gt_noisy"]
COVER_FRACTION = 0.5


class EvalError(ObjnavError, ValueError):
    """An evaluation split or setting is invalid."""


@dataclass
class CategoryCounts:
    """Running sums for one category."""

    tp_px: int = 0
    fp_px: int = 0
    fn_px: int = 0
    near_instances: int = 0
    near_found: int = 0
    detections: int = 0
    correct_detections: int = 0

    def figures(self) -> dict[str, float | int | None]:
        """Ratios (None where undefined) and the counts behind them."""

        def ratio(a: int, b: int) -> float | None:
            return round(a / b, 4) if b else None

        return {
            "mask_precision": ratio(self.tp_px, self.tp_px + self.fp_px),
            "mask_recall": ratio(self.tp_px, self.tp_px + self.fn_px),
            "mask_iou": ratio(self.tp_px, self.tp_px + self.fp_px + self.fn_px),
            "recall_within_3m": ratio(self.near_found, self.near_instances),
            "detection_precision": ratio(self.correct_detections, self.detections),
            "near_instances": self.near_instances,
            "detections": self.detections,
        }


@dataclass
class Tally:
    """Counts of every target category."""

    per_category: dict[str, CategoryCounts] = field(
        default_factory=lambda: {c: CategoryCounts() for c in TARGET_CATEGORIES}
    )
    frames: int = 0

    def add_frame(
        self,
        detections: list,
        semantic: np.ndarray,
        depth: np.ndarray,
        categories: dict[int, str],
        min_pixel_area: int,
    ) -> None:
        """Score one frame's detections against its semantic image."""
        self.frames += 1
        gt_cat = {c: np.zeros(semantic.shape, bool) for c in TARGET_CATEGORIES}
        ids, counts = np.unique(semantic, return_counts=True)
        instances = []
        for iid, cnt in zip(ids.tolist(), counts.tolist(), strict=True):
            cat = categories.get(int(iid))
            if cat not in gt_cat:
                continue
            m = semantic == iid
            gt_cat[cat] |= m
            d = depth[m]
            d = d[d > 0]
            if cnt >= min_pixel_area and d.size and float(np.median(d)) <= NEAR_M:
                instances.append((cat, m, cnt))
        pred_cat = {c: np.zeros(semantic.shape, bool) for c in TARGET_CATEGORIES}
        for det in detections:
            if det.category not in pred_cat:
                continue
            counts_c = self.per_category[det.category]
            counts_c.detections += 1
            area = int(det.mask.sum())
            on = int((det.mask & gt_cat[det.category]).sum())
            counts_c.correct_detections += int(area > 0 and on >= COVER_FRACTION * area)
            pred_cat[det.category] |= det.mask
        for cat, m, cnt in instances:
            c = self.per_category[cat]
            c.near_instances += 1
            c.near_found += int((m & pred_cat[cat]).sum() >= COVER_FRACTION * cnt)
        for cat in TARGET_CATEGORIES:
            c = self.per_category[cat]
            g, p = gt_cat[cat], pred_cat[cat]
            tp = int((g & p).sum())
            c.tp_px += tp
            c.fp_px += int(p.sum()) - tp
            c.fn_px += int(g.sum()) - tp

    def summary(self) -> dict:
        """Per-category figures plus the means the acceptance reads."""
        per = {c: v.figures() for c, v in self.per_category.items()}
        ious = [v["mask_iou"] for v in per.values() if v["mask_iou"] is not None]
        recalls = [v["recall_within_3m"] for v in per.values() if v["recall_within_3m"] is not None]
        return {
            "frames": self.frames,
            "per_category": per,
            "mean_mask_iou": round(float(np.mean(ious)), 4) if ious else None,
            "min_recall_within_3m": round(float(min(recalls)), 4) if recalls else None,
        }


def split_scene_files(split: str) -> list[Path]:
    """House XMLs of a frozen split; v2 `val` / `test` houses are materialised on first use."""
    from objnav_mj.episodes.splits import get_spec, materialise_split
    from objnav_mj.paths import data_root, scenes_dir

    if split == "train":
        raise EvalError("evaluate on held-out houses (val_v1, val), not on train")
    try:
        spec = get_spec(split)
    except ObjnavError as exc:
        raise EvalError(str(exc)) from exc
    d = scenes_dir(split)
    if spec.scenes == "materialise":
        # v2 val / test: houses made from the manifest; only the houses it lists (a directory
        # may hold houses of an earlier freeze)
        materialise_split(split, data_root())
        files = sorted(d / f"house_{s}.xml" for s in spec.seeds())
    else:
        files = sorted(d.glob("house_*.xml"))
    if not files:
        raise EvalError(f"{d}: no house_*.xml for split {split!r}")
    return files


@dataclass(frozen=True)
class EvalFrame:
    """One evaluation frame at the camera's full resolution, with its ground truth."""

    house: int
    index: int  # frame number over the whole evaluation (seeds the noisy detectors)
    rgb: np.ndarray
    depth: np.ndarray
    semantic: np.ndarray
    categories: dict[int, str]


def eval_frames(
    files: list[Path], frames_per_house: int, seed: int, progress: bool = True
) -> Iterator[EvalFrame]:
    """The evaluation pose sampler's frames of each house (`default_rng([seed, house])`)."""
    from tqdm import tqdm

    from objnav_mj.perception.frames import render_pose, sample_poses
    from objnav_mj.sim.config import SimConfig
    from objnav_mj.sim.renderer import EgoRenderer
    from objnav_mj.sim.world import World

    cfg = SimConfig()
    renderer = EgoRenderer(cfg.width, cfg.height, cfg.min_depth, cfg.max_depth)
    bar = tqdm(total=len(files) * frames_per_house, unit="frame", disable=not progress)
    try:
        for xml in files:
            world = World(xml, cfg)
            renderer.set_scene(world.scene)
            house = int(xml.stem.split("_")[-1])
            rng = np.random.default_rng([seed, house])
            cats = dict(world.scene.instance_category)
            for pose in sample_poses(world, rng, frames_per_house, cfg):
                rgb, depth, semantic = render_pose(world, renderer, pose)
                yield EvalFrame(house, bar.n, rgb, depth, semantic, cats)
                bar.update(1)
    finally:
        bar.close()
        renderer.close()


@cache
def _camera() -> tuple[CameraIntrinsics, float, np.ndarray]:
    """(intrinsics, camera height, all -1 semantic image) of the default sensor, made once."""
    from objnav_mj.sim.config import SimConfig

    cfg = SimConfig()
    blank = np.full((cfg.height, cfg.width), -1, dtype=np.int32)
    blank.flags.writeable = False
    return cfg.intrinsics, cfg.camera_height, blank


def frame_observation(frame: EvalFrame, privileged: bool) -> Observation:
    """The frame as an agent observation; without privilege `semantic` is all -1."""
    intr, camera_height, blank = _camera()
    return Observation(
        rgb=frame.rgb,
        depth=frame.depth,
        semantic=frame.semantic if privileged else blank,
        gps=np.zeros(2, np.float32),
        compass=0.0,
        objectgoal=TARGET_CATEGORIES[0],
        intrinsics=intr,
        camera_height=camera_height,
        semantic_categories=frame.categories if privileged else {},
    )


def evaluate(
    split: str,
    kinds: tuple[str, ...],
    frames_per_house: int,
    seed: int,
    model_path: Path | None = None,
    progress: bool = True,
    min_confidence: float = EVAL_CONFIDENCE,
) -> dict:
    """Figures of each detector kind on the same frames of a split's houses, keeping
    detections of at least `min_confidence`."""
    det_cfg = DetectorConfig(confidence_threshold=min_confidence)
    detectors: dict[str, Detector] = {
        k: make_detector(
            det_cfg.model_copy(
                update={"kind": k, "model_path": None if model_path is None else str(model_path)}
            )
        )
        for k in kinds
    }
    tallies = {k: Tally() for k in kinds}
    files = split_scene_files(split)
    for frame in eval_frames(files, frames_per_house, seed, progress):
        for k, det in detectors.items():
            obs = frame_observation(frame, privileged=k != "learned")
            dets = det.detect(obs, np.random.default_rng([seed, frame.house, frame.index]))
            dets = [d for d in dets if d.confidence >= det_cfg.confidence_threshold]
            tallies[k].add_frame(
                dets, frame.semantic, frame.depth, frame.categories, det_cfg.min_pixel_area
            )
    return {
        "split": split,
        "houses": [int(p.stem.split("_")[-1]) for p in files],
        "frames_per_house": frames_per_house,
        "seed": seed,
        "near_m": NEAR_M,
        "min_confidence": min_confidence,
        "detectors": {k: t.summary() for k, t in tallies.items()},
    }


def markdown_table(result: dict) -> str:
    """The model card table: one row per detector and category."""
    cols = (
        "mask_precision",
        "mask_recall",
        "mask_iou",
        "recall_within_3m",
        "detection_precision",
        "near_instances",
    )
    lines = [
        "| detector | category | " + " | ".join(cols) + " |",
        "|" + "---|" * (len(cols) + 2),
    ]
    for k, summ in result["detectors"].items():
        for cat, fig in summ["per_category"].items():
            vals = [
                "-"
                if fig[c] is None
                else f"{fig[c]:.3f}"
                if isinstance(fig[c], float)
                else str(fig[c])
                for c in cols
            ]
            lines.append(f"| {k} | {cat} | " + " | ".join(vals) + " |")
        lines.append(
            f"| {k} | **mean IoU / min recall** | | | {summ['mean_mask_iou']} | "
            f"{summ['min_recall_within_3m']} | | |"
        )
    return "\n".join(lines) + "\n"


def write_result(result: dict, out: Path) -> None:
    """out.json and out.md side by side."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.with_suffix(".json").write_text(json.dumps(result, indent=1) + "\n")
    out.with_suffix(".md").write_text(markdown_table(result))
