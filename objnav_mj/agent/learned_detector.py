"""The learned detector: a small RGB-D segmentation net run with onnxruntime.

It sees `obs.rgb` and `obs.depth` only (never `obs.semantic`), at the reduced resolution
written in the model card JSON next to the ONNX file. Per-pixel class probabilities are
thresholded at the card's operating threshold; every connected region of one category with
enough pixels becomes a `Detection` whose mask is upsampled to the camera size and whose
confidence is the region's mean probability. The training side lives in
`objnav_mj.perception`; `prepare_frame` and `network_input` are shared with it so that
training and inference see identical inputs (the exported graph normalises with the same
constants and ends in the best class and its probability, so the agent only resizes,
thresholds and labels regions).

The same weights give outputs that differ in their last bits on another CPU (other vector
widths and kernels in onnxruntime), so nothing decides on the network's floats directly: the
session is pinned (`objnav_mj.onnx_session`: one thread, sequential, no CPU-specific layout
transforms) and the probability is quantised to one of 255 levels before the threshold, the
region confidences and everything downstream read it (docs/detector.md, Same outputs on every
CPU). `LogitNoise` stands in for another CPU in the tests.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import cv2
import numpy as np

from objnav_mj.errors import ObjnavError, short_repr
from objnav_mj.onnx_session import card_path_for, pinned_session_options
from objnav_mj.types import Detection, Observation

DEPTH_SCALE_M = 5.0  # depth channel = metres / DEPTH_SCALE_M (the sensor's max depth)
RGB_MEAN = np.array([0.5, 0.5, 0.5], dtype=np.float32)
RGB_STD = np.array([0.25, 0.25, 0.25], dtype=np.float32)
PACKAGED_MODEL = "detector.onnx"
PROBABILITY_LEVELS = 255
"""The probability the agent reads is a multiple of 1 / PROBABILITY_LEVELS (one uint8 level)."""


class LearnedDetectorError(ObjnavError, RuntimeError):
    """The ONNX model or its card is missing or unreadable."""


def quantise_probability(probability: np.ndarray) -> np.ndarray:
    """float32 probabilities -> the nearest multiple of 1 / PROBABILITY_LEVELS (float32): a
    last-bit difference changes a pixel only where it sits half-way between two levels."""
    levels = np.rint(np.asarray(probability, np.float32) * np.float32(PROBABILITY_LEVELS))
    return (levels / np.float32(PROBABILITY_LEVELS)).astype(np.float32)


def region_confidence(probability: np.ndarray) -> float:
    """Mean probability of a region's pixels, summed in float64: quantised float32 values are 0
    or at least 1/255, so multiples of 2^-31 up to 1, and a sum of fewer than 2^20 of them is
    exact in any order: the mean is the same on every machine."""
    return float(np.mean(probability, dtype=np.float64))


@dataclass(frozen=True)
class LogitNoise:
    """Stand-in for another CPU: every logit multiplied by 1 +- `relative` (sign drawn per
    logit from `default_rng([seed, frame])`); only the determinism test builds one."""

    relative: float
    seed: int


def nearest_resize(image: np.ndarray, width: int, height: int) -> np.ndarray:
    """Nearest-neighbour resize (depth and label maps: no mixing of values)."""
    return cv2.resize(image, (int(width), int(height)), interpolation=cv2.INTER_NEAREST)


def prepare_frame(
    rgb: np.ndarray, depth: np.ndarray, width: int, height: int
) -> tuple[np.ndarray, np.ndarray]:
    """Camera frame -> (rgb uint8 h x w x 3 by area averaging, depth float32 h x w nearest).

    Nearest depth keeps the sensor's 0 = invalid pixels from bleeding into their neighbours.
    At a whole-number scale (the camera's 640 x 480 to the net's 160 x 120) both take a faster
    route to the same pixels: nearest depth as a strided slice; the colour block means from
    exact integer block sums (`block_mean`), rounded half to even as OpenCV's uint8 path
    rounds.
    """
    w, h = int(width), int(height)
    sy, sx = depth.shape[0] // h, depth.shape[1] // w
    if (sy * h, sx * w) == depth.shape[:2] == rgb.shape[:2] and rgb.dtype == np.uint8:
        small_depth = np.ascontiguousarray(depth[::sy, ::sx], dtype=np.float32)
        if sy == sx and sy in (2, 4):
            return block_mean(rgb, sy), small_depth
        mean = cv2.resize(rgb.astype(np.float32), (w, h), interpolation=cv2.INTER_AREA)
        return np.rint(mean).astype(np.uint8), small_depth
    small_rgb = cv2.resize(rgb, (w, h), interpolation=cv2.INTER_AREA)
    small_depth = nearest_resize(depth.astype(np.float32), w, h)
    return small_rgb, small_depth


def block_mean(rgb: np.ndarray, scale: int) -> np.ndarray:
    """uint8 means of scale x scale blocks (scale 2 or 4), rounded half to even.

    OpenCV halves a uint16 image fast and rounds each 2 x 2 mean as (sum + 2) >> 2: with the
    values multiplied by 4 first that is the block's exact sum, and halving twice gives the
    exact 4 x 4 sums (at most 16 x 255 x 4, within uint16)."""
    total = rgb.astype(np.uint16)
    for _ in range(scale.bit_length() - 1):
        total <<= 2
        h, w = total.shape[0] // 2, total.shape[1] // 2
        total = cv2.resize(total, (w, h), interpolation=cv2.INTER_AREA)
    bits = 2 * (scale.bit_length() - 1)  # the block has 2 ** bits pixels
    half = (1 << (bits - 1)) - 1
    return ((total + half + ((total >> bits) & 1)) >> bits).astype(np.uint8)


def network_input(rgb: np.ndarray, depth: np.ndarray) -> np.ndarray:
    """(N,)h x w x 3 uint8 + (N,)h x w metres -> float32 (N, 4, h, w) normalised RGB-D."""
    rgb_f = (rgb.astype(np.float32) / 255.0 - RGB_MEAN) / RGB_STD
    d = depth.astype(np.float32)[..., None] / DEPTH_SCALE_M
    x = np.concatenate([rgb_f, d], axis=-1)
    return np.ascontiguousarray(np.moveaxis(x, -1, -3))


@dataclass(frozen=True)
class ModelCard:
    """What the agent needs to know about an exported model (written by the exporter)."""

    labels: tuple[str, ...]
    input_width: int
    input_height: int
    threshold: float
    min_region_px: int  # at the network's resolution

    @classmethod
    def load(cls, path: Path) -> ModelCard:
        """Read the card JSON; errors name the file and the field."""
        try:
            raw = json.loads(Path(path).read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise LearnedDetectorError(f"{path}: cannot read model card: {exc}") from exc
        try:
            card = cls(
                labels=tuple(str(v) for v in raw["labels"]),
                input_width=int(raw["input_width"]),
                input_height=int(raw["input_height"]),
                threshold=float(raw["threshold"]),
                min_region_px=int(raw["min_region_px"]),
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise LearnedDetectorError(f"{path}: bad model card field: {short_repr(exc)}") from exc
        if len(card.labels) < 2 or card.input_width < 8 or card.input_height < 8:
            raise LearnedDetectorError(f"{path}: model card has too few labels or a tiny input")
        return card


def packaged_model_path() -> Path:
    """The committed weights, shipped as package data."""
    return Path(str(resources.files("objnav_mj.agent").joinpath("data", PACKAGED_MODEL)))


def model_file(model_path: str | Path | None) -> Path:
    """The ONNX file a `model_path` setting names: itself, or the packaged one for None."""
    return Path(model_path) if model_path is not None else packaged_model_path()


class LearnedDetector:
    """Detector protocol over an ONNX segmentation net; one onnxruntime thread by default.

    logit_noise: multiply the logits by a seeded 1 +- relative inside the graph (a `Mul`
    inserted before the best-class tail; needs the `onnx` package): the determinism test's
    stand-in for another CPU's last bits."""

    needs_semantic = False  # RGB-D only: the simulator skips the semantic pass for it
    clock = staticmethod(time.perf_counter)  # of `last_network_ms` (as the agent's clock)

    def __init__(
        self,
        model_path: Path | None = None,
        threshold: float | None = None,
        num_threads: int = 1,
        logit_noise: LogitNoise | None = None,
    ) -> None:
        import onnxruntime as ort

        self.model_path = model_file(model_path)
        if not self.model_path.is_file():
            raise LearnedDetectorError(f"{self.model_path}: detector model not found")
        self.card = ModelCard.load(card_path_for(self.model_path))
        self.threshold = self.card.threshold if threshold is None else float(threshold)
        self.logit_noise = logit_noise
        self._frames = 0  # frames seen: the logit noise's draws
        opts = pinned_session_options(num_threads)
        try:
            model: str | bytes = str(self.model_path)
            if logit_noise is not None:
                model = _with_logit_scale(self.model_path)
            self.session = ort.InferenceSession(model, opts, providers=["CPUExecutionProvider"])
        except LearnedDetectorError:
            raise
        except Exception as exc:  # onnxruntime raises its own Fail/InvalidGraph types
            raise LearnedDetectorError(f"{self.model_path}: cannot load ONNX model: {exc}") from exc
        self.last_network_ms = 0.0  # the last frame's `session.run` (step timing)
        names = sorted(i.name for i in self.session.get_inputs())
        want = ["depth", *([LOGIT_SCALE] if logit_noise is not None else []), "rgb"]
        if names != want:
            raise LearnedDetectorError(f"{self.model_path}: inputs {names}, want depth and rgb")

    def network_outputs(self, rgb: np.ndarray, depth: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The graph's own (best class h x w uint8, its float32 probability h x w), before
        quantisation: what differs in its last bits between CPUs."""
        c = self.card
        small_rgb, small_depth = prepare_frame(rgb, depth, c.input_width, c.input_height)
        feeds = {"rgb": small_rgb[None], "depth": small_depth[None]}
        if self.logit_noise is not None:
            feeds[LOGIT_SCALE] = self._logit_scale(self.logit_noise)
        t0 = self.clock()
        label, conf = self.session.run(None, feeds)
        self.last_network_ms = (self.clock() - t0) * 1e3
        return label[0], conf[0]

    def raw_label_map(self, rgb: np.ndarray, depth: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(best class h x w uint8, its probability h x w, quantised to PROBABILITY_LEVELS) at
        the network's resolution, before the operating threshold."""
        label, conf = self.network_outputs(rgb, depth)
        return label, quantise_probability(conf)

    def _logit_scale(self, noise: LogitNoise) -> np.ndarray:
        """This frame's 1 +- relative per logit (1, classes, h, w)."""
        c = self.card
        rng = np.random.default_rng([noise.seed, self._frames])
        self._frames += 1
        shape = (1, len(c.labels), c.input_height, c.input_width)
        sign = rng.integers(0, 2, size=shape).astype(np.float32) * 2 - 1
        return (1 + np.float32(noise.relative) * sign).astype(np.float32)

    def label_map(self, rgb: np.ndarray, depth: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(label index h x w uint8, its probability h x w) at the network's resolution;
        pixels whose best class is under the operating threshold are background (0)."""
        label, conf = self.raw_label_map(rgb, depth)
        np.putmask(label, conf < self.threshold, 0)
        return label, conf

    def detect(self, obs: Observation, rng: np.random.Generator) -> list[Detection]:
        """One detection per connected region of a category (rng unused: deterministic)."""
        del rng
        label, conf = self.label_map(obs.rgb, obs.depth)
        return region_detections(
            label, conf, self.card.labels, self.card.min_region_px, obs.depth.shape
        )


REGION_LABELLING = cv2.CCL_GRANA
"""OpenCV's block-based 8-connected labelling (BBDT): the same labels, in the same order, as
its default (Spaghetti), at about a third of the cost on the net's small label maps."""


def region_detections(
    label: np.ndarray,
    conf: np.ndarray,
    labels: tuple[str, ...],
    min_region_px: int,
    shape: tuple[int, ...],
) -> list[Detection]:
    """Every 8-connected region of one non-background label with >= `min_region_px` pixels, as
    a Detection: its mask upsampled (nearest) to `shape` (h, w), its confidence the region's
    mean probability. At a whole-number scale a mask is filled only over its region's box
    (nearest upsampling there repeats each pixel: the same mask); a label with fewer pixels
    than `min_region_px` in all is not labelled at all."""
    h, w = int(shape[0]), int(shape[1])
    sy, sx = h // label.shape[0], w // label.shape[1]
    exact = (sy * label.shape[0], sx * label.shape[1]) == (h, w)
    out: list[Detection] = []
    counts = np.bincount(label.ravel())
    # a label with fewer pixels in all than a region needs has no region: no labelling pass
    for k in np.flatnonzero(counts >= max(min_region_px, 1)).tolist():
        if k == 0:
            continue
        n, comp, stats, _ = cv2.connectedComponentsWithStatsWithAlgorithm(
            (label == k).view(np.uint8), 8, cv2.CV_32S, REGION_LABELLING
        )
        for j in range(1, n):
            if stats[j, cv2.CC_STAT_AREA] < min_region_px:
                continue
            x0, y0 = int(stats[j, cv2.CC_STAT_LEFT]), int(stats[j, cv2.CC_STAT_TOP])
            x1 = x0 + int(stats[j, cv2.CC_STAT_WIDTH])
            y1 = y0 + int(stats[j, cv2.CC_STAT_HEIGHT])
            in_box = comp[y0:y1, x0:x1] == j  # the region's pixels all lie in its box
            if exact:
                big = np.zeros((h, w), bool)
                big[y0 * sy : y1 * sy, x0 * sx : x1 * sx] = cv2.resize(
                    in_box.view(np.uint8),
                    ((x1 - x0) * sx, (y1 - y0) * sy),
                    interpolation=cv2.INTER_NEAREST,
                ).view(bool)
            else:
                small = (comp == j).view(np.uint8)
                big = cv2.resize(small, (w, h), interpolation=cv2.INTER_NEAREST).view(bool)
            confidence = region_confidence(conf[y0:y1, x0:x1][in_box])
            pixels = (y0 * sy, y1 * sy, x0 * sx, x1 * sx) if exact else None
            out.append(Detection(labels[k], confidence, big, pixels))
    return out


LOGIT_SCALE = "logit_scale"
"""The extra input of a `LogitNoise` detector's graph."""


def _with_logit_scale(model_path: Path) -> bytes:
    """The graph with its logits (the input of its one ArgMax) multiplied by a new input
    `logit_scale` before the best-class tail reads them."""
    import onnx

    model = onnx.load(str(model_path))
    graph = model.graph
    argmax = [n for n in graph.node if n.op_type == "ArgMax"]
    if len(argmax) != 1:
        raise LearnedDetectorError(f"{model_path}: want one ArgMax to find the logits")
    logits = argmax[0].input[0]
    scaled = f"{logits}_scaled"
    for node in graph.node:
        node.input[:] = [scaled if name == logits else name for name in node.input]
    producer = next(i for i, n in enumerate(graph.node) if logits in n.output)
    graph.node.insert(producer + 1, onnx.helper.make_node("Mul", [logits, LOGIT_SCALE], [scaled]))
    graph.input.append(
        onnx.helper.make_tensor_value_info(LOGIT_SCALE, onnx.TensorProto.FLOAT, None)
    )
    return model.SerializeToString()
