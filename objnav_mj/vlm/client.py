"""VLMClient: the agent's only way to the VLM. Builds the prompt, renders the map image, calls
the backend, parses, and records every exchange (including failed ones) as it happens. For a
backend that reads no images (`reads_images = False`: the offline scorers) no image is built or
hashed; the record's `not_built` names what was skipped.

A reply is untrusted: a server may answer megabytes. The client keeps (and parses) at most
`MAX_STORED_REPLY_CHARS` of it and records the original length (`response_chars`) and whether
it was cut (`response_truncated`), so step files stay small and a replay parses what was parsed.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any, Literal

import numpy as np

from objnav_mj.vlm.base import (
    PerceptionContext,
    VLMBackend,
    VLMError,
    VLMRequest,
    reads_images,
)
from objnav_mj.vlm.exchange import ExchangeLog
from objnav_mj.vlm.images import image_sha256
from objnav_mj.vlm.map_image import render_map_image, stairs_in_view
from objnav_mj.vlm.parser import ParsedAnswer, parse_response
from objnav_mj.vlm.prompts import PROMPT_LEVELS, StairsOnMap, build_prompt, prompt_sha256

logger = logging.getLogger(__name__)

MAX_STORED_REPLY_CHARS = 16_000
"""Longest reply kept per exchange (a 512-token chain-of-thought answer is about 3 000)."""


class VLMClient:
    """One client per agent; `reset()` between episodes clears exchanges and stats.

    on_error="raise" (default): a backend failure is recorded (with `error` set, the fallback
    parse) and the VLMError re-raised, so a run does not silently continue without its VLM.
    on_error="fallback": the failure is recorded and the fallback answer returned.
    log_path: every record is also appended to this JSONL file at once.
    build_images: None (default) builds and hashes the images only for a backend that reads
    them (`reads_images`); True always does (a video of the run can then check them).
    """

    def __init__(
        self,
        backend: VLMBackend,
        prompt_level: str = "full",
        send_action_history: bool = True,
        send_map: bool = True,
        map_size: int = 336,
        on_error: Literal["raise", "fallback"] = "raise",
        log_path: Path | None = None,
        build_images: bool | None = None,
    ) -> None:
        if prompt_level not in PROMPT_LEVELS:
            raise ValueError(f"prompt_level {prompt_level!r} unknown; use one of {PROMPT_LEVELS}")
        if on_error not in ("raise", "fallback"):
            raise ValueError(f"on_error {on_error!r} unknown; use 'raise' or 'fallback'")
        self.backend = backend
        self.prompt_level = prompt_level
        self.send_action_history = send_action_history
        self.send_map = send_map
        self.map_size = map_size
        self.on_error = on_error
        self.log = ExchangeLog(log_path) if log_path is not None else None
        # None: build the images when the backend reads them; True: always (for replays)
        self.build_images = reads_images(backend) if build_images is None else build_images
        self.exchanges: list[dict[str, Any]] = []

    def reset(self) -> None:
        """Start a new episode: exchange ids restart at 0."""
        self.exchanges = []

    def ask(self, rgb: np.ndarray, context: PerceptionContext) -> tuple[ParsedAnswer, dict]:
        """One exchange: (parsed answer, the record appended to `exchanges`)."""
        history = list(context.action_history) if self.send_action_history else None
        stairs = StairsOnMap(context.storey) if stairs_in_view(context) else None
        prompt = build_prompt(self.prompt_level, context.target, history, self.send_map, stairs)
        images: list[np.ndarray] = []
        not_built: list[str] = []
        if self.build_images:
            images.append(np.ascontiguousarray(rgb[..., :3], dtype=np.uint8))
            if self.send_map:
                images.append(render_map_image(context, size=self.map_size))
        else:  # nothing would read them (the prompt still says what a real VLM would get)
            not_built = ["rgb_image", *(["map_image"] if self.send_map else []), "image_sha256"]
        record: dict[str, Any] = {
            "exchange_id": len(self.exchanges),
            "step": int(context.step),
            "target": context.target,
            "prompt_level": self.prompt_level,
            "with_map": self.send_map,
            "with_history": self.send_action_history,
            "prompt_sha256": prompt_sha256(prompt),
            "image_sha256": [image_sha256(im) for im in images],
            "not_built": not_built,
            "backend": getattr(self.backend, "name", type(self.backend).__name__),
            "model": getattr(self.backend, "model", ""),
        }
        try:
            reply = self.backend.complete(VLMRequest(prompt=prompt, images=images, context=context))
        except VLMError as exc:
            answer = parse_response("")
            answer.notes.append("backend error")
            record.update(
                response_text="",
                response_chars=0,
                response_truncated=False,
                latency_s=0.0,
                prompt_tokens=0,
                completion_tokens=0,
                attempts=0,
                parsed=answer.to_dict(),
                error=str(exc),
            )
            self._keep(record)
            if self.on_error == "raise":
                raise
            logger.warning(
                "VLM exchange %d failed, using the fallback: %s", record["exchange_id"], exc
            )
            return answer, record
        text = reply.text[:MAX_STORED_REPLY_CHARS]
        answer = parse_response(text)
        record.update(
            response_text=text,
            response_chars=len(reply.text),
            response_truncated=len(reply.text) > len(text),
            latency_s=float(reply.latency_s),
            prompt_tokens=int(reply.prompt_tokens),
            completion_tokens=int(reply.completion_tokens),
            attempts=int(getattr(reply, "attempts", 1)),
            parsed=answer.to_dict(),
            error=None,
        )
        if reply.model:
            record["model"] = reply.model
        self._keep(record)
        return answer, record

    def _keep(self, record: dict[str, Any]) -> None:
        self.exchanges.append(record)
        if self.log is not None:
            self.log.append(record)

    def stats(self) -> dict[str, Any]:
        """Totals for results: calls, latency, tokens, parse failures (ok=False), errors."""
        ex = self.exchanges
        return {
            "vlm_calls": len(ex),
            "vlm_latency_s": float(sum(r["latency_s"] for r in ex)),
            "vlm_tokens": int(sum(r["prompt_tokens"] + r["completion_tokens"] for r in ex)),
            "parse_failures": int(sum(1 for r in ex if not r["parsed"]["ok"])),
            "parse_fallbacks": int(sum(1 for r in ex if r["parsed"]["fallback_used"])),
            "vlm_errors": int(sum(1 for r in ex if r["error"])),
            "contradictions": int(sum(1 for r in ex if r["parsed"]["contradiction"])),
        }
