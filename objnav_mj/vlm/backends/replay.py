"""Answer from a recorded exchange log: a run replays without any server.

Lookup key: (prompt hash, image hashes). When a key was recorded several times (same view and
prompt at different steps) its answers are returned in recorded order, the last one repeating.
When the pixels differ (another GL driver renders slightly differently) the record with the same
prompt hash, step and target is used, but only if exactly one such record exists.
"""

from __future__ import annotations

import logging
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

from objnav_mj.vlm.base import VLMError, VLMReply, VLMRequest
from objnav_mj.vlm.exchange import load_exchanges
from objnav_mj.vlm.images import image_sha256
from objnav_mj.vlm.prompts import prompt_sha256

logger = logging.getLogger(__name__)


def _key(prompt_hash: str, image_hashes: list[str]) -> tuple[str, tuple[str, ...]]:
    return prompt_hash, tuple(image_hashes)


class ReplayBackend:
    """Looks the request up in the log; VLMError naming the prompt hash when it is absent."""

    name = "replay"
    reads_images = True  # the image hashes are its lookup key

    def __init__(self, log: Path | list[dict[str, Any]]) -> None:
        records = load_exchanges(log) if isinstance(log, str | Path) else list(log)
        self.source = str(log) if isinstance(log, str | Path) else "<records>"
        self._answers: dict[tuple[str, tuple[str, ...]], list[dict[str, Any]]] = defaultdict(list)
        for rec in records:
            if rec.get("error"):
                continue
            key = _key(rec["prompt_sha256"], list(rec.get("image_sha256", [])))
            self._answers[key].append(rec)
        self._by_step: dict[tuple[str, int, str], list[dict[str, Any]]] = defaultdict(list)
        for rec in records:
            if not rec.get("error") and "step" in rec:
                self._by_step[
                    (rec["prompt_sha256"], int(rec["step"]), str(rec.get("target")))
                ].append(rec)
        self._used: dict[tuple[str, tuple[str, ...]], int] = defaultdict(int)
        models = {str(r.get("model", "")) for r in records}
        self.model = "replay:" + ",".join(sorted(m for m in models if m))

    def __len__(self) -> int:
        return sum(len(v) for v in self._answers.values())

    def complete(self, request: VLMRequest) -> VLMReply:
        """The recorded answer for this prompt and these images."""
        t0 = time.perf_counter()
        key = _key(prompt_sha256(request.prompt), [image_sha256(im) for im in request.images])
        answers = self._answers.get(key)
        if not answers and request.context is not None:
            near = self._by_step.get((key[0], int(request.context.step), request.context.target))
            if near is not None and len(near) == 1:
                logger.debug("replay: images differ, using the record of step %d", near[0]["step"])
                answers = near
        if not answers:
            raise VLMError(
                f"replay log {self.source} has no exchange for prompt {key[0][:12]} with "
                f"{len(key[1])} image(s) {[h[:12] for h in key[1]]}"
            )
        i = min(self._used[key], len(answers) - 1)
        self._used[key] += 1
        rec = answers[i]
        return VLMReply(
            text=str(rec["response_text"]),
            latency_s=time.perf_counter() - t0,
            prompt_tokens=int(rec.get("prompt_tokens", 0) or 0),
            completion_tokens=int(rec.get("completion_tokens", 0) or 0),
            backend=self.name,
            model=str(rec.get("model", "")),
        )
