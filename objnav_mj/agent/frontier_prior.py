"""The learned frontier prior: metres still to go from each frontier, from the agent's own memory.

A small network (trained on `train` houses by `objnav-bench train-frontier-prior`, exported to
ONNX, run by onnxruntime on one thread) reads `frontier_features` and predicts the geodesic
from each frontier to the nearest view point of the target: what a privileged ranking knows
exactly, estimated from what the agent has seen. The card next to the weights lists the
feature names and the sighting vocabulary; a card whose names differ from the code's is refused,
so a feature change without retraining fails loudly.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from objnav_mj.agent.frontier_features import FrontierFeatureSpec
from objnav_mj.errors import ObjnavError
from objnav_mj.onnx_session import card_path_for
from objnav_mj.safe_io import parse_json, read_regular

DEFAULT_MODEL = Path(__file__).parent / "data" / "frontier_prior.onnx"
CARD_MAX_BYTES = 1 << 20


class FrontierPriorError(ObjnavError, ValueError):
    """The frontier prior's model or card is missing or does not match the code."""


@dataclass(frozen=True)
class FrontierPriorCard:
    """What the network was trained with: its features' names, the vocabulary, the scale."""

    spec: FrontierFeatureSpec
    metres_per_unit: float
    facts: dict

    @classmethod
    def load(cls, path: Path) -> FrontierPriorCard:
        """Read and check a card (untrusted JSON: size cap, field types)."""
        raw = parse_json(
            read_regular(path, CARD_MAX_BYTES, FrontierPriorError, "frontier prior card"),
            path,
            FrontierPriorError,
            "frontier prior card",
        )
        try:
            spec = FrontierFeatureSpec(tuple(str(c) for c in raw["categories"]))
            names = [str(n) for n in raw["feature_names"]]
            scale = float(raw["metres_per_unit"])
        except (ValueError, KeyError, TypeError) as exc:
            raise FrontierPriorError(f"{path}: not a frontier prior card ({exc})") from exc
        if tuple(names) != spec.names:
            raise FrontierPriorError(
                f"{path}: feature_names differ from the code's frontier_features (retrain)"
            )
        if not np.isfinite(scale) or scale <= 0:
            raise FrontierPriorError(f"{path}: metres_per_unit {scale} must be > 0")
        return cls(spec, scale, raw)


class FrontierPrior:
    """features (N, F) -> predicted metres from each frontier to the target (N,)."""

    def __init__(self, model_path: Path | None = None) -> None:
        import onnxruntime as ort

        from objnav_mj.onnx_session import pinned_session_options

        self.model_path = Path(model_path) if model_path is not None else DEFAULT_MODEL
        if not self.model_path.is_file():
            raise FrontierPriorError(f"{self.model_path}: frontier prior model not found")
        self.card = FrontierPriorCard.load(card_path_for(self.model_path))
        try:
            self.session = ort.InferenceSession(
                str(self.model_path),
                pinned_session_options(),
                providers=["CPUExecutionProvider"],
            )
        except Exception as exc:  # onnxruntime raises its own Fail/InvalidGraph types
            raise FrontierPriorError(f"{self.model_path}: cannot load ONNX model: {exc}") from exc
        self.input_name = self.session.get_inputs()[0].name

    @property
    def spec(self) -> FrontierFeatureSpec:
        """The feature spec the model reads."""
        return self.card.spec

    def remaining(self, features: np.ndarray) -> np.ndarray:
        """Predicted metres to go from each frontier, rounded to centimetres (a last-bit
        difference in the network's arithmetic must not reorder frontiers)."""
        if len(features) == 0:
            return np.zeros(0)
        (out,) = self.session.run(None, {self.input_name: np.asarray(features, np.float32)})
        metres = np.asarray(out, np.float64).reshape(-1) * self.card.metres_per_unit
        return np.round(np.maximum(metres, 0.0), 2)


@lru_cache(maxsize=2)
def load_frontier_prior(model_path: Path | None = None) -> FrontierPrior:
    """The frontier prior of `model_path` (the packaged one by default), loaded once per process
    (the session holds no per-episode state)."""
    return FrontierPrior(model_path)
