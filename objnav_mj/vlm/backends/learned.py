"""The `learned` offline scorer: a small network that guesses the way to the goal from what
the agent has perceived, trained on `train` houses to predict the privileged oracle's scores.

It reads only the PerceptionContext (the agent's obstacle map, its detections per image third,
the target, the storey), computes `scorer_features.context_features` (the function training
used), runs the packaged ONNX model on onnxruntime (session options pinned by
`objnav_mj.onnx_session`; no torch) and writes the four scores as a Full-CoT answer, so the
parser, value map and frontier selection handle it as a real VLM's. The model and its card
(`objnav_mj/vlm/data/scorer.onnx`, `scorer.json`) are described in docs/scorer.md. Each
answer is a pure function of the context.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from objnav_mj.constants import SCORE_KEYS
from objnav_mj.errors import short_repr
from objnav_mj.onnx_session import card_path_for, pinned_session_options
from objnav_mj.vlm.backends.answer_text import full_cot_answer, text_reply
from objnav_mj.vlm.base import PerceptionContext, VLMError, VLMReply, VLMRequest
from objnav_mj.vlm.scorer_features import FeatureSpec, context_features

PACKAGED_SCORER = "scorer.onnx"
LEARNED_NAME = "learned-scorer (no VLM)"
INPUT_NAME = "features"
OUTPUT_NAME = "scores"


@dataclass(frozen=True)
class ScorerCard:
    """What inference needs from the card: the vocabulary and the feature names it was
    trained with (checked against this code's, so a stale model fails loudly)."""

    categories: tuple[str, ...]
    feature_names: tuple[str, ...]
    model: str
    stretch: float = 1.0  # scores answered: 0.5 + stretch * (network output - 0.5), clipped

    @classmethod
    def load(cls, path: Path) -> ScorerCard:
        """Read the card JSON; errors name the file and the field."""
        try:
            raw = json.loads(Path(path).read_text())
            return cls(
                categories=tuple(str(c) for c in raw["categories"]),
                feature_names=tuple(str(n) for n in raw["feature_names"]),
                model=str(raw.get("model", "learned-scorer")),
                stretch=float(raw.get("stretch", 1.0)),
            )
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise VLMError(f"{path}: bad scorer card ({short_repr(exc)})") from exc


def packaged_scorer_path() -> Path:
    """The committed model inside the package."""
    return Path(str(resources.files("objnav_mj.vlm").joinpath("data", PACKAGED_SCORER)))


class LearnedScorer:
    """The ONNX network: contexts -> the four scores in [0, 1] (SCORE_KEYS order)."""

    def __init__(self, model_path: Path | None = None) -> None:
        import onnxruntime as ort

        self.model_path = Path(model_path) if model_path else packaged_scorer_path()
        self.card = ScorerCard.load(card_path_for(self.model_path))
        self.spec = FeatureSpec(self.card.categories)
        if self.spec.names != self.card.feature_names:
            raise VLMError(
                f"{card_path_for(self.model_path)}: feature_names differ from "
                "objnav_mj/vlm/scorer_features.py (retrain or re-export the scorer)"
            )
        try:
            self.session = ort.InferenceSession(
                str(self.model_path),
                sess_options=pinned_session_options(),
                providers=["CPUExecutionProvider"],
            )
        except Exception as exc:  # onnxruntime raises its own Fail/InvalidGraph/NoSuchFile
            raise VLMError(f"{self.model_path}: cannot load scorer model ({exc})") from exc

    def predict(self, features: np.ndarray) -> np.ndarray:
        """(N, D) float32 features -> (N, 4) scores."""
        x = np.ascontiguousarray(features, np.float32).reshape(-1, self.spec.size)
        return self.session.run([OUTPUT_NAME], {INPUT_NAME: x})[0]

    def scores(self, context: PerceptionContext) -> dict[str, float]:
        """The four scores of one context, their spread around 0.5 widened by the card's
        `stretch` (a regression to the oracle's mean is narrower than the oracle's answers)."""
        out = self.predict(context_features(context, self.spec)[None])[0]
        out = np.clip(0.5 + self.card.stretch * (out - 0.5), 0.0, 1.0)
        return {k: float(v) for k, v in zip(SCORE_KEYS, out, strict=True)}


class LearnedBackend:
    """The learned scorer answering in the Full-CoT format (not a VLM)."""

    name = LEARNED_NAME
    reads_images = False  # it reads the PerceptionContext, never pixels

    def __init__(self, model_path: Path | None = None) -> None:
        self.scorer = LearnedScorer(model_path)
        self.model = self.scorer.card.model

    def complete(self, request: VLMRequest) -> VLMReply:
        """Full-CoT text with the network's scores; without a context, uniform scores."""
        t0 = time.perf_counter()
        ctx = request.context
        if ctx is None:
            target, found = "target", None
            scores = dict.fromkeys(SCORE_KEYS, 0.25)
            reason = "Without a perception context all actions score the same."
        else:
            target = ctx.target
            found = any(d.category == target for d in ctx.detections)
            scores = self.scorer.scores(ctx)
            reason = "The learned scorer expects this way to lead nearest to the target."
        best = max(SCORE_KEYS, key=lambda a: scores[a])
        text = full_cot_answer(
            target,
            "unknown",
            "The learned scorer does not name rooms.",
            None,
            "The learned scorer scores the way, not the room.",
            found,
            best,
            reason,
            scores,
        )
        return text_reply(request, text, t0, self.name, self.model)
