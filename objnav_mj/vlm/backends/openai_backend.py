"""Any OpenAI-compatible chat-completions server (vLLM, SGLang, llama.cpp, Ollama /v1,
`objnav-bench serve-vlm`) through the official `openai` client.

Images go as base64 data URLs, temperature 0 and a seed for repeatability. Retries (with
exponential backoff) cover refused connections, timeouts, 429, 5xx and replies that are not
OpenAI JSON (an HTML error page from a proxy, a truncated body); other errors fail at once.
`deadline_s` bounds one call in total, retries and backoff included, so a server that accepts
but never answers costs at most that. Every failure ends as a one-line VLMError saying what to
check.
"""

from __future__ import annotations

import logging
import time
from typing import Any

from objnav_mj.errors import short_repr
from objnav_mj.vlm.base import VLMError, VLMReply, VLMRequest
from objnav_mj.vlm.config import VLMConfig
from objnav_mj.vlm.context_io import CONTEXT_FIELD, context_to_dict
from objnav_mj.vlm.images import to_data_url
from objnav_mj.vlm.map_image import combine_side_by_side

logger = logging.getLogger(__name__)

COMBINED_NOTE = (
    "(The two images are shown side by side in one picture: the left panel is the first image "
    "and the right panel is the second image.)\n"
)


class OpenAIBackend:
    """Chat completions with images; one user message, images first, then the prompt."""

    name = "openai"
    reads_images = True

    def __init__(self, config: VLMConfig) -> None:
        import openai  # imported here so the rest of the layer does not pay for it
        from openai.types.chat import ChatCompletion

        self._openai = openai
        self._completion_type = ChatCompletion
        self.config = config
        self.model = config.model
        self.client = openai.OpenAI(
            base_url=config.base_url,
            api_key=config.api_key or "EMPTY",
            timeout=config.timeout_s,
            max_retries=0,  # retries are ours, so they are logged and counted
        )

    def _messages(self, request: VLMRequest) -> list[dict[str, Any]]:
        images = list(request.images)
        prompt = request.prompt
        if self.config.combine_images and len(images) > 1:
            images = [combine_side_by_side(images)]
            prompt = COMBINED_NOTE + prompt
        content: list[dict[str, Any]] = [
            {"type": "image_url", "image_url": {"url": to_data_url(im, self.config.image_format)}}
            for im in images
        ]
        content.append({"type": "text", "text": prompt})
        return [{"role": "user", "content": content}]

    def _explain(self, exc: Exception) -> tuple[str, bool]:
        """(one-line reason, retryable) for an exception from the openai client."""
        oa = self._openai
        url = self.config.base_url
        if isinstance(exc, oa.APITimeoutError):
            return f"VLM server at {url} timed out after {self.config.timeout_s:g} s", True
        if isinstance(exc, oa.APIConnectionError):
            return f"cannot reach VLM server at {url} ({exc.__cause__ or exc})", True
        if isinstance(exc, oa.NotFoundError):
            return (
                f"model {self.model!r} unknown to the server at {url} (HTTP 404: "
                f"{_short(exc)}); served models: {self._served_models()}",
                False,
            )
        if isinstance(exc, oa.AuthenticationError | oa.PermissionDeniedError):
            return f"VLM server at {url} refused the API key (HTTP {exc.status_code})", False
        if isinstance(exc, oa.RateLimitError):
            return f"VLM server at {url} is rate limiting (HTTP 429)", True
        if isinstance(exc, oa.APIStatusError):
            retry = exc.status_code >= 500
            hint = ""
            if exc.status_code in (400, 422) and "image" in _short(exc).lower():
                hint = " (if the server takes one image per message, set combine_images)"
            status = exc.status_code
            return f"VLM server at {url} answered HTTP {status}: {_short(exc)}{hint}", retry
        return f"VLM request to {url} failed: {type(exc).__name__}: {exc}", False

    def _served_models(self) -> str:
        try:
            ids = [m.id for m in self.client.models.list()]
        except Exception:  # the listing is only a hint in an error message
            return "(could not list)"
        return ", ".join(ids) if ids else "(none)"

    def complete(self, request: VLMRequest) -> VLMReply:
        """One chat completion, retried on transient failures; VLMError when it cannot."""
        cfg = self.config
        kwargs: dict[str, Any] = {
            "model": cfg.model,
            "messages": self._messages(request),
            "temperature": cfg.temperature,
            "max_tokens": cfg.max_tokens,
            "seed": cfg.seed,
        }
        if cfg.send_context and request.context is not None:
            kwargs["extra_body"] = {CONTEXT_FIELD: context_to_dict(request.context)}
        t0 = time.perf_counter()
        deadline = t0 + cfg.deadline_s
        reason = ""
        attempt = 0
        for attempt in range(cfg.max_retries + 1):  # noqa: B007 - reported after the loop
            left = deadline - time.perf_counter()
            try:
                client = self.client.with_options(timeout=max(min(cfg.timeout_s, left), 0.01))
                resp = client.chat.completions.create(**kwargs)
                if not isinstance(resp, self._completion_type):
                    raise ValueError(f"the body is not JSON: {short_repr(resp, 60)}")
            except self._openai.OpenAIError as exc:
                reason, retry = self._explain(exc)
            except (ValueError, AttributeError) as exc:  # HTML page, broken or truncated JSON
                reason = (
                    f"VLM server at {cfg.base_url} sent a reply that is not OpenAI JSON (a proxy "
                    f"error page or the wrong URL?): {short_repr(str(exc), 100)}"
                )
                retry = True
            else:
                if not resp.choices:
                    reason = f"VLM server at {cfg.base_url} returned no choices"
                    break
                text = resp.choices[0].message.content or ""
                usage = resp.usage
                return VLMReply(
                    text=text,
                    latency_s=time.perf_counter() - t0,
                    prompt_tokens=int(getattr(usage, "prompt_tokens", 0) or 0),
                    completion_tokens=int(getattr(usage, "completion_tokens", 0) or 0),
                    backend=self.name,
                    model=resp.model or cfg.model,
                    attempts=attempt + 1,
                )
            if not retry or attempt == cfg.max_retries:
                break
            wait = cfg.retry_backoff_s * (2**attempt)
            if time.perf_counter() + wait >= deadline:
                reason += f"; the call's {cfg.deadline_s:g} s deadline (vlm.deadline_s) ran out"
                break
            logger.warning("%s; retry %d/%d in %.1f s", reason, attempt + 1, cfg.max_retries, wait)
            time.sleep(wait)
        raise VLMError(f"{reason} [after {attempt + 1} attempt(s)]")


def _short(exc: Exception) -> str:
    """The server's error message, on one line and short."""
    body = getattr(exc, "body", None)
    msg = None
    if isinstance(body, dict):
        err = body.get("error", body)
        msg = err.get("message") if isinstance(err, dict) else str(err)
    text = str(msg or getattr(exc, "message", None) or exc)
    return " ".join(text.split())[:200]
