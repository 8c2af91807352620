"""Object detector interface and the ablation detectors over the semantic sensor.

`make_detector` builds the configured one: `learned` (the default since it met the model
card's acceptance: objnav_mj/agent/learned_detector.py, RGB-D only), `gt_noisy` (below) or `gt`
(the semantic sensor without noise).

The semantic sensor is perfect; the semantic detector makes it behave like a real one with a
seeded noise model (docs/agent.md, Detector): misses that grow with distance and shrink with
pixel area, look-alike confusions, and false positives. `noise=False` reports what the sensor
sees.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from objnav_mj.agent.config import DetectorConfig
from objnav_mj.types import Detection, Observation


@runtime_checkable
class Detector(Protocol):
    """Observation -> detections (category, confidence, mask).

    A detector that never reads `obs.semantic` (an RGB-D model) sets `needs_semantic = False`
    so the simulator skips the semantic pass (`objnav_mj.types.needs_semantic`). One with a
    network reports its last call's time as `last_network_ms` (the step timing's
    `detector_network` part; a detector without it counts all its time as `detector_rest`).
    """

    def detect(self, obs: Observation, rng: np.random.Generator) -> list[Detection]:
        """Return this frame's detections."""
        ...


@dataclass(frozen=True)
class DetectionInfo:
    """A detection with the figures the policy, the VLM context and the records use."""

    detection: Detection
    pixel_area: int
    distance: float  # median depth of the mask, metres; nan when no valid depth
    region: str  # image third of the mask's centroid: left | center | right
    column: float = float("nan")  # image column of the mask's centroid, full-resolution pixels

    @property
    def category(self) -> str:
        """The detected category."""
        return self.detection.category

    @property
    def confidence(self) -> float:
        """The detector's confidence."""
        return self.detection.confidence

    def to_dict(self) -> dict:
        """JSON-able summary (no mask)."""
        return {
            "category": self.category,
            "confidence": round(float(self.confidence), 4),
            "pixel_area": int(self.pixel_area),
            "distance": None if np.isnan(self.distance) else round(float(self.distance), 4),
        }


def miss_probability(distance: float, pixel_area: float, cfg: DetectorConfig) -> float:
    """p_miss = clip(base + per_metre d + small_area A0 / (A0 + A), 0, miss_max)."""
    d = 0.0 if not np.isfinite(distance) else float(distance)
    p = cfg.miss_base + cfg.miss_per_metre * d
    p += cfg.miss_small_area * cfg.miss_area_ref_px / (cfg.miss_area_ref_px + float(pixel_area))
    return float(np.clip(p, 0.0, cfg.miss_max))


class SemanticDetector:
    """`gt_noisy` (and `gt`): instances of the semantic image, through the noise model."""

    needs_semantic = True  # it reads obs.semantic every step

    def __init__(self, config: DetectorConfig) -> None:
        self.config = config

    def detect(self, obs: Observation, rng: np.random.Generator) -> list[Detection]:
        """One detection per visible instance that survives the noise model."""
        cfg = self.config
        s = cfg.stride
        sem = obs.semantic[s // 2 :: s, s // 2 :: s]
        top = int(sem.max(initial=-1))
        if 0 <= top < 1 << 16:  # small instance ids: a histogram is cheaper than a sort
            hist = np.bincount((sem + 1).ravel(), minlength=top + 2)
            ids = np.flatnonzero(hist) - 1
            counts = hist[ids + 1]
        else:
            ids, counts = np.unique(sem, return_counts=True)
        depth_s = obs.depth[s // 2 :: s, s // 2 :: s]
        out: list[Detection] = []
        for inst, cnt in zip(ids.tolist(), counts.tolist(), strict=True):
            if inst < 0:
                continue
            cat = obs.semantic_categories.get(int(inst))
            if cat is None:
                continue
            area = cnt * s * s
            if area < cfg.min_pixel_area:
                continue
            conf = 1.0
            if cfg.noise:
                d = depth_s[sem == inst]
                d = d[d > 0]
                dist = float(np.median(d)) if d.size else float("nan")
                p_miss = miss_probability(dist, area, cfg)
                if rng.random() < p_miss:
                    continue
                alts = cfg.confusion.get(cat)
                if alts and rng.random() < cfg.confusion_prob:
                    cat = alts[int(rng.integers(len(alts)))]
                conf = float(np.clip((1.0 - p_miss) * rng.uniform(0.8, 1.0), 0.0, 1.0))
            if conf < cfg.confidence_threshold:
                continue
            out.append(Detection(category=cat, confidence=conf, mask=obs.semantic == inst))
        if cfg.noise and cfg.false_positive_categories and rng.random() < cfg.false_positive_rate:
            out.append(self._false_positive(obs, rng))
        return out

    def _false_positive(self, obs: Observation, rng: np.random.Generator) -> Detection:
        """A box of plausible size somewhere in the image, labelled with a random category."""
        h, w = obs.depth.shape
        bw = int(rng.integers(max(w // 16, 4), max(w // 5, 5)))
        bh = int(rng.integers(max(h // 16, 4), max(h // 5, 5)))
        x0 = int(rng.integers(0, max(w - bw, 1)))
        y0 = int(rng.integers(0, max(h - bh, 1)))
        mask = np.zeros((h, w), bool)
        mask[y0 : y0 + bh, x0 : x0 + bw] = True
        cats = self.config.false_positive_categories
        cat = cats[int(rng.integers(len(cats)))]
        conf = float(rng.uniform(self.config.confidence_threshold, 0.75))
        return Detection(category=cat, confidence=conf, mask=mask)


def make_detector(config: DetectorConfig) -> Detector:
    """The configured detector: `learned` (ONNX net on RGB-D), `gt_noisy` or `gt` (exact)."""
    if config.kind == "learned":
        from pathlib import Path

        from objnav_mj.agent.learned_detector import LearnedDetector

        path = None if config.model_path is None else Path(config.model_path)
        return LearnedDetector(path)
    if config.kind == "gt":
        return SemanticDetector(config.model_copy(update={"noise": False}))
    return SemanticDetector(config)


def describe(det: Detection, depth: np.ndarray, stride: int = 2) -> DetectionInfo:
    """Pixel area, median depth and image third of a detection's mask."""
    return _describe(
        det, np.ascontiguousarray(depth[stride // 2 :: stride, stride // 2 :: stride]), stride
    )


def describe_all(dets: list[Detection], depth: np.ndarray, stride: int = 2) -> list[DetectionInfo]:
    """`describe` of every detection of a frame (the strided depth taken once)."""
    if not dets:
        return []
    strided = np.ascontiguousarray(depth[stride // 2 :: stride, stride // 2 :: stride])
    return [_describe(d, strided, stride) for d in dets]


def _describe(det: Detection, strided_depth: np.ndarray, stride: int) -> DetectionInfo:
    """`describe` with the depth already strided; the mask is read inside its bounding box."""
    o = stride // 2
    m = det.mask[o::stride, o::stride]
    i0, i1 = 0, m.shape[0]
    if det.box is not None:  # the strided rows / cols (o + stride * i) inside the box
        y0, y1, x0, x1 = det.box
        i0, j0 = max(-((o - y0) // stride), 0), max(-((o - x0) // stride), 0)
        i1, j1 = max(-((o - y1) // stride), i0), max(-((o - x1) // stride), j0)
        cols = j0 + np.flatnonzero(m[i0:i1, j0:j1].any(axis=0))
    else:  # the columns hit, from the whole rows (contiguous: one fast OR down the rows)
        cols = np.flatnonzero(det.mask[o::stride].any(axis=0)[o::stride])
    if cols.size:
        c0, c1 = int(cols[0]), int(cols[-1]) + 1
        rows = i0 + np.flatnonzero(m[i0:i1, c0:c1].any(axis=1))
        r0, r1 = int(rows[0]), int(rows[-1]) + 1
        box = m[r0:r1, c0:c1]
        area = int(np.count_nonzero(box)) * stride * stride
        d = strided_depth[r0:r1, c0:c1][box]
    else:
        area, d = 0, strided_depth[:0, 0]
    d = d[d > 0]
    dist = median(d) if d.size else float("nan")
    w = m.shape[1]
    cx = float(cols.mean()) if cols.size else w / 2.0
    region = "left" if cx < w / 3.0 else ("right" if cx >= 2.0 * w / 3.0 else "center")
    return DetectionInfo(
        detection=det, pixel_area=area, distance=dist, region=region, column=(cx + 0.5) * stride
    )


def median(values: np.ndarray) -> float:
    """`np.median` of a non-empty 1-D array without NaNs, the same value (the two middle
    elements' mean in the array's dtype) without its general-case overhead."""
    k = values.size // 2
    if values.size % 2:
        return float(np.partition(values, k)[k])
    part = np.partition(values, (k - 1, k))
    return float((part[k - 1] + part[k]) / 2)
