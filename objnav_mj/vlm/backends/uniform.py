"""The no-VLM baseline: every action scores the same, so the value map carries no semantics."""

from __future__ import annotations

import time

from objnav_mj.constants import SCORE_KEYS
from objnav_mj.vlm.backends.answer_text import full_cot_answer, text_reply
from objnav_mj.vlm.base import VLMReply, VLMRequest

UNIFORM_SCORE = 0.25


class UniformBackend:
    """Answers in the Full-CoT format with all four scores equal."""

    name = "uniform (no VLM)"
    reads_images = False  # it reads nothing
    model = "uniform"

    def complete(self, request: VLMRequest) -> VLMReply:
        """Same answer for every request (room and target judgements unknown)."""
        t0 = time.perf_counter()
        target = request.context.target if request.context is not None else "target"
        text = full_cot_answer(
            target,
            "unknown",
            "The uniform baseline does not look at the images.",
            None,
            "No judgement is made.",
            None,
            "forward",
            "All actions are scored equally.",
            {a: UNIFORM_SCORE for a in SCORE_KEYS},
        )
        return text_reply(request, text, t0, self.name, self.model)
