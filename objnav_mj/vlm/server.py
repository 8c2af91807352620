"""An OpenAI-compatible endpoint (`/v1/chat/completions`, `/v1/models`) backed by any backend.

Built on aiohttp's server (asyncio; HTTP parsing, keep-alive and slow-client handling are
aiohttp's), because the endpoint faces untrusted clients and load. What this module adds is the
policy, all in `ServerLimits`:

- a request-size limit (413), checked from Content-Length before the body is read and again
  while it arrives;
- two stages with their own budgets: reading the body (`max_reading` connections and
  `max_reading_bytes` between them; a body that takes longer than `body_timeout_s` gets 408),
  then work (`max_concurrent` requests parsed, decoded or in the backend). A slot for work is
  taken only once the whole body is in, so clients trickling their bodies cannot hold the
  places of those that send them. Past either budget a request is answered 503 with
  Retry-After at once (never a reset); a large listen backlog lets the kernel queue bursts;
- JSON parsed off the event loop, after a count of its values in the raw bytes (413 past
  `max_json_items`, so a body of a million tiny messages is never built), then shape-checked
  with OpenAI-style errors (`{"error": {"message", "type", "param", "code"}}`, 400 naming the
  field; at most `max_messages` messages of `max_parts` parts);
- a decoded-pixel limit per request (413), checked from the PNG/JPEG headers before any image
  is decoded; every number of `objnav_context` bounded (`context_io.ContextIn`);
- an idle or slow-header connection closed after `idle_timeout_s`; an optional API key
  (`Authorization: Bearer KEY`, 401).

Backend calls run one at a time on one thread (the hf backend is not thread-safe); parsing and
image decoding run on a small pool so they never block the event loop.

The PerceptionContext cannot travel in OpenAI's schema: when the request carries the extra
field `objnav_context` (the `openai` backend sends it with `send_context`), the server decodes
it and hands it to the backend; otherwise the backend gets no context and the prior scorer
answers its uninformed, uniform answer (real VLM backends do not need it).

For tests, `Faults` makes the server misbehave on purpose: answer an HTTP status instead, or
sleep before answering, for the next N requests.
"""

from __future__ import annotations

import asyncio
import hmac
import ipaddress
import json
import logging
import threading
import time
from collections import deque
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any, Literal

from aiohttp import web
from aiohttp.http_exceptions import HttpProcessingError
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from objnav_mj.errors import (
    ObjnavError,
    format_validation_error,
    short_repr,
    validation_error_field,
)
from objnav_mj.vlm.base import VLMBackend, VLMError, VLMReply, VLMRequest
from objnav_mj.vlm.context_io import CONTEXT_FIELD, ContextFieldError, context_from_dict
from objnav_mj.vlm.images import ImageTooLarge, decode_image, open_data_url
from objnav_mj.vlm.server_limits import ServerLimits

logger = logging.getLogger(__name__)

CHAT_ROUTES = ("/v1/chat/completions", "/chat/completions")
MODELS_ROUTES = ("/v1/models", "/models")
HEALTH_ROUTES = ("/health", "/v1/health")


@dataclass
class Faults:
    """Injected misbehaviour, consumed one per chat request: ("status", code) or ("sleep", s)."""

    queue: deque[tuple[str, float]] = field(default_factory=deque)
    lock: threading.Lock = field(default_factory=threading.Lock)

    def add(self, kind: str, value: float, count: int = 1) -> None:
        """Queue `count` faults of one kind."""
        if kind not in ("status", "sleep"):
            raise ValueError(f"fault kind {kind!r} unknown; use 'status' or 'sleep'")
        with self.lock:
            self.queue.extend([(kind, float(value))] * count)

    def pop(self) -> tuple[str, float] | None:
        """The next fault, if any."""
        with self.lock:
            return self.queue.popleft() if self.queue else None


class ApiError(ObjnavError, ValueError):
    """A request the server refuses, as an OpenAI-style error answer: HTTP status, message,
    type, param, code."""

    def __init__(
        self,
        status: int,
        message: str,
        kind: str = "invalid_request_error",
        param: str | None = None,
        code: str | None = None,
        close: bool = False,
    ) -> None:
        super().__init__(message)
        self.close = close
        self.status, self.message, self.kind, self.param, self.code = (
            status,
            message,
            kind,
            param,
            code,
        )

    def response(self, headers: dict[str, str] | None = None) -> web.Response:
        """The JSON error response."""
        body = {
            "error": {
                "message": self.message,
                "type": self.kind,
                "param": self.param,
                "code": self.code,
            }
        }
        response = web.json_response(body, status=self.status, headers=headers)
        if self.close:
            response.force_close()
        return response


# ---- request schema (only what the server reads; other OpenAI fields pass) -----------------


class _Lenient(BaseModel):
    model_config = ConfigDict(extra="allow")


class ImageURL(_Lenient):
    """{"url": "data:image/png;base64,..."} (OpenAI also allows "detail")."""

    url: str


class TextPart(_Lenient):
    """A text part of a message's content."""

    type: Literal["text"]
    text: str


class ImagePart(_Lenient):
    """An image part; the bare-string form of image_url is accepted too."""

    type: Literal["image_url"]
    image_url: ImageURL | str


ContentPart = TextPart | ImagePart


class ChatMessage(_Lenient):
    """One message; assistant/tool messages are accepted and ignored."""

    role: str
    content: str | list[ContentPart] | None = None


class ChatBody(_Lenient):
    """The fields of a chat-completions body the server reads."""

    model: str
    messages: list[ChatMessage] = Field(min_length=1)


def _check_counts(raw: dict[str, Any], limits: ServerLimits) -> None:
    """Messages and parts counted before pydantic builds a model of each."""
    messages = raw.get("messages")
    if not isinstance(messages, list):
        return  # the schema names the problem
    if len(messages) > limits.max_messages:
        raise ApiError(
            400,
            f"{len(messages)} messages in one request; at most {limits.max_messages}",
            param="messages",
        )
    for k, msg in enumerate(messages):
        content = msg.get("content") if isinstance(msg, dict) else None
        if isinstance(content, list) and len(content) > limits.max_parts:
            raise ApiError(
                400,
                f"message {k} has {len(content)} content parts; at most {limits.max_parts}",
                param=f"messages.{k}.content",
            )


def _validated_body(raw: Any, limits: ServerLimits) -> ChatBody:  # noqa: ANN401 - parsed JSON
    if not isinstance(raw, dict):
        raise ApiError(400, f"request body must be a JSON object, got {type(raw).__name__}")
    _check_counts(raw, limits)
    try:
        return ChatBody.model_validate(raw)
    except ValidationError as exc:
        message = format_validation_error(exc, "", "field")
        raise ApiError(400, message, param=validation_error_field(exc)) from None


def _parts(body: ChatBody) -> tuple[list[str], list[str]]:
    """(texts, image data URLs) of the user/system messages, in order."""
    texts: list[str] = []
    urls: list[str] = []
    for msg in body.messages:
        if msg.role not in ("user", "system") or msg.content is None:
            continue
        if isinstance(msg.content, str):
            texts.append(msg.content)
            continue
        for part in msg.content:
            if isinstance(part, TextPart):
                texts.append(part.text)
            else:
                url = part.image_url
                urls.append(url.url if isinstance(url, ImageURL) else url)
    return texts, urls


def parse_json_body(body: bytes | bytearray, limits: ServerLimits) -> Any:  # noqa: ANN401
    """The JSON of a request body, refused (413) before parsing when its raw bytes hold more
    than `max_json_items` values: every value past a container's first follows a comma, every
    container opens with a bracket, so their count bounds what json.loads would build."""
    items = body.count(b",") + body.count(b"{") + body.count(b"[")
    if items > limits.max_json_items:
        raise ApiError(
            413,
            f"request body holds up to {items} JSON values (commas and brackets); at most "
            f"{limits.max_json_items}: too many messages, parts or items",
            code="too_many_items",
        )
    try:
        return json.loads(body)
    except (ValueError, RecursionError) as exc:  # JSONDecodeError, UnicodeDecodeError
        raise ApiError(400, f"body is not JSON: {short_repr(str(exc))}") from None


def parse_chat_request(raw: Any, limits: ServerLimits | None = None) -> VLMRequest:  # noqa: ANN401
    """OpenAI chat body -> VLMRequest: shape validated, pixel budget checked from the image
    headers, then images decoded. ApiError (4xx) on bad input."""
    limits = limits or ServerLimits()
    body = _validated_body(raw, limits)
    texts, urls = _parts(body)
    if len(urls) > limits.max_images:
        raise ApiError(400, f"{len(urls)} images in one request; at most {limits.max_images}")
    opened = []
    try:
        total = 0
        for k, url in enumerate(urls):
            param = "messages.content.image_url"
            try:
                img = open_data_url(url)
            except ImageTooLarge as exc:
                raise ApiError(
                    413, f"image {k}: {exc}", param=param, code="image_too_large"
                ) from None
            except VLMError as exc:
                raise ApiError(400, f"image {k}: {exc}", param=param) from None
            opened.append(img)
            w, h = img.size
            total += w * h
            if total > limits.max_pixels:
                raise ApiError(
                    413,
                    f"images decode to more than {limits.max_pixels} pixels (image {k} is "
                    f"{w}x{h}); refused before decoding",
                    param="messages.content.image_url",
                    code="image_too_large",
                )
        images = []
        for k, img in enumerate(opened):
            try:
                images.append(decode_image(img))
            except VLMError as exc:
                raise ApiError(400, f"image {k}: {exc}") from None
    finally:
        for img in opened:
            img.close()
    context = None
    extra = raw.get(CONTEXT_FIELD)
    if extra is not None:
        if not isinstance(extra, dict):
            raise ApiError(400, f"{CONTEXT_FIELD} must be an object", param=CONTEXT_FIELD)
        try:
            context = context_from_dict(extra)
        except ContextFieldError as exc:
            param = f"{CONTEXT_FIELD}.{exc.field}"
            raise ApiError(400, str(exc), param=param) from None
    return VLMRequest(prompt="\n".join(texts), images=images, context=context)


# ---- the application -----------------------------------------------------------------------


class _QuietBadRequests(logging.Filter):
    """Malformed HTTP (`Content-Length: abc`, a bad request line) is the client's fault: aiohttp
    already answers 400; log one debug line instead of an ERROR with a traceback."""

    def filter(self, record: logging.LogRecord) -> bool:
        exc = record.exc_info[1] if record.exc_info else None
        if isinstance(exc, HttpProcessingError):
            logger.debug("malformed request: %s", short_repr(str(exc).splitlines()[0], 120))
            return False
        return True


_QUIET = _QuietBadRequests()
logging.getLogger("aiohttp.server").addFilter(_QUIET)


class VLMServer:
    """The aiohttp application over one backend: model name, limits, counters, fault queue."""

    def __init__(
        self,
        backend: VLMBackend,
        model_name: str | None = None,
        limits: ServerLimits | None = None,
        api_key: str | None = None,
    ) -> None:
        self.backend = backend
        self.model_name = model_name or getattr(backend, "model", "") or backend.name
        self.limits = limits or ServerLimits()
        self.api_key = api_key or None
        self.faults = Faults()
        self.requests_served = 0
        self.busy_refusals = 0
        self.created = int(time.time())
        self._in_hand = 0
        self._reading = 0
        self._reading_bytes = 0
        self._backend_pool = ThreadPoolExecutor(1, thread_name_prefix="vlm-backend")
        self._decode_pool = ThreadPoolExecutor(
            self.limits.decode_workers, thread_name_prefix="vlm-decode"
        )
        self.app = web.Application(
            client_max_size=self.limits.max_body_bytes, middlewares=[self._errors]
        )
        for route in CHAT_ROUTES:
            self.app.router.add_post(route, self._chat)
        for route in MODELS_ROUTES:
            self.app.router.add_get(route, self._models)
        for route in HEALTH_ROUTES:
            self.app.router.add_get(route, self._health)
        self.app.on_cleanup.append(self._close_pools)

    async def _close_pools(self, _app: web.Application) -> None:
        self._backend_pool.shutdown(wait=False, cancel_futures=True)
        self._decode_pool.shutdown(wait=False, cancel_futures=True)

    @web.middleware
    async def _errors(self, request: web.Request, handler: Any) -> web.StreamResponse:  # noqa: ANN401
        """Every error answer is OpenAI-style JSON; nothing escapes as a traceback."""
        try:
            return await handler(request)
        except ApiError as exc:
            return exc.response()
        except web.HTTPRequestEntityTooLarge:
            return ApiError(
                413, f"request body over {self.limits.max_body_bytes} bytes", code="body_too_large"
            ).response()
        except web.HTTPException as exc:
            if exc.status < 400:
                raise
            return ApiError(exc.status, f"{exc.reason}: {request.method} {request.path}").response()
        except Exception as exc:  # a backend bug: report it, keep serving
            logger.exception("request %s failed", request.path)
            return ApiError(
                500, f"server error: {type(exc).__name__}: {short_repr(str(exc))}", "server_error"
            ).response()

    def _check_key(self, request: web.Request) -> None:
        if self.api_key is None:
            return
        given = request.headers.get("Authorization", "")
        scheme, _, token = given.partition(" ")
        if scheme.lower() != "bearer" or not hmac.compare_digest(
            token.strip().encode(), self.api_key.encode()
        ):
            raise ApiError(
                401,
                "missing or incorrect API key (Authorization: Bearer KEY)",
                code="invalid_api_key",
            )

    async def _health(self, _request: web.Request) -> web.Response:
        return web.json_response({"status": "ok"})

    async def _models(self, request: web.Request) -> web.Response:
        self._check_key(request)
        card = {
            "id": self.model_name,
            "object": "model",
            "created": self.created,
            "owned_by": f"objnav-mj ({self.backend.name})",
        }
        return web.json_response({"object": "list", "data": [card]})

    def _busy(self, what: str, close: bool = False) -> web.Response:
        """503 with Retry-After: a budget is spent; the client may retry at once (`close`: the
        body is left unread, so the connection cannot carry another request)."""
        self.busy_refusals += 1
        return ApiError(
            503,
            f"server busy ({what}); retry shortly",
            "server_error",
            code="server_busy",
            close=close,
        ).response(headers={"Retry-After": "1"})

    async def _chat(self, request: web.Request) -> web.Response:
        self._check_key(request)
        self._check_declared_body(request)
        if self._reading >= self.limits.max_reading:
            return self._busy(f"{self.limits.max_reading} request bodies being read", close=True)
        self._reading += 1
        try:
            body = await self._read_body(request)
        finally:
            self._reading -= 1
        if body is None:
            return self._busy(f"{self.limits.max_reading_bytes} body bytes being read", close=True)
        if self._in_hand >= self.limits.max_concurrent:
            return self._busy(f"{self.limits.max_concurrent} requests in hand")
        self._in_hand += 1
        try:
            return await self._chat_in_hand(body)
        finally:
            self._in_hand -= 1

    def _check_declared_body(self, request: web.Request) -> None:
        """Content-Type and a declared Content-Length, checked before any byte is read."""
        if request.content_type != "application/json":
            raise ApiError(
                415,
                f"Content-Type must be application/json, got {short_repr(request.content_type)}",
            )
        length = request.content_length
        if length is not None and length > self.limits.max_body_bytes:
            raise ApiError(
                413,
                f"request body of {length} bytes; at most {self.limits.max_body_bytes}",
                code="body_too_large",
            )

    async def _read_body(self, request: web.Request) -> bytearray | None:
        """The whole body within `body_timeout_s` (408 and close otherwise) and the size cap
        (413); None when the bytes being read by all requests would pass `max_reading_bytes`.
        Only the bytes received count: a trickling client costs a connection, not memory."""
        body = bytearray()
        limit = self.limits.max_body_bytes

        async def receive() -> bool:
            while chunk := await request.content.readany():
                if len(body) + len(chunk) > limit:
                    raise ApiError(
                        413, f"request body over {limit} bytes", code="body_too_large", close=True
                    )
                if self._reading_bytes + len(chunk) > self.limits.max_reading_bytes:
                    return False
                self._reading_bytes += len(chunk)
                body.extend(chunk)
            return True

        try:
            complete = await asyncio.wait_for(receive(), self.limits.body_timeout_s)
        except TimeoutError:  # a trickling client: answer, then close the connection
            raise ApiError(
                408,
                f"request body not received within {self.limits.body_timeout_s:g} s",
                close=True,
            ) from None
        except (ConnectionError, HttpProcessingError) as exc:  # the client left mid-body
            logger.debug("body not received: %s", short_repr(str(exc), 120))
            raise ApiError(400, "connection lost while reading the body", close=True) from None
        finally:
            self._reading_bytes -= len(body)
        return body if complete else None

    async def _chat_in_hand(self, body: bytearray) -> web.Response:
        loop = asyncio.get_running_loop()
        raw = await loop.run_in_executor(self._decode_pool, parse_json_body, body, self.limits)
        fault = self.faults.pop()
        if fault is not None:
            kind, value = fault
            if kind == "sleep":
                await asyncio.sleep(value)
            else:
                code = int(value)
                raise ApiError(code, f"injected fault: HTTP {code}", "server_error")
        model = raw.get("model") if isinstance(raw, dict) else None
        if isinstance(model, str) and model != self.model_name:
            raise ApiError(
                404,
                f"The model `{short_repr(model)[1:-1]}` does not exist; this server serves "
                f"`{self.model_name}`.",
                code="model_not_found",
            )
        vlm_request = await loop.run_in_executor(
            self._decode_pool, parse_chat_request, raw, self.limits
        )
        try:
            reply: VLMReply = await loop.run_in_executor(
                self._backend_pool, self.backend.complete, vlm_request
            )
        except VLMError as exc:
            raise ApiError(400, short_repr(str(exc), 300)) from None
        self.requests_served += 1
        return web.json_response(
            {
                "id": f"chatcmpl-objnav-{self.requests_served}",
                "object": "chat.completion",
                "created": int(time.time()),
                "model": self.model_name,
                "choices": [
                    {
                        "index": 0,
                        "message": {"role": "assistant", "content": reply.text},
                        "finish_reason": "stop",
                    }
                ],
                "usage": {
                    "prompt_tokens": reply.prompt_tokens,
                    "completion_tokens": reply.completion_tokens,
                    "total_tokens": reply.prompt_tokens + reply.completion_tokens,
                },
            }
        )


def is_loopback(host: str) -> bool:
    """True when `host` only accepts connections from this machine."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


async def start_site(server: VLMServer, host: str, port: int) -> tuple[web.AppRunner, int]:
    """Bind and start serving on the running loop; (runner, bound port)."""
    runner = web.AppRunner(
        server.app,
        keepalive_timeout=server.limits.idle_timeout_s,
        access_log=None,
        shutdown_timeout=1.0,
    )
    await runner.setup()
    site = web.TCPSite(runner, host, port, backlog=server.limits.backlog, reuse_address=True)
    await site.start()
    bound = runner.addresses[0][1]
    return runner, int(bound)


class RunningServer:
    """A server on a background thread's event loop (tests, benchmarks, in-process use)."""

    def __init__(self, server: VLMServer, host: str, port: int) -> None:
        self.server = server
        self.host = host
        self.loop = asyncio.new_event_loop()
        self._runner: web.AppRunner | None = None
        self._ready = threading.Event()
        self._error: BaseException | None = None
        self.thread = threading.Thread(
            target=self._serve, args=(port,), name="vlm-server", daemon=True
        )
        self.thread.start()
        self._ready.wait(30)
        if self._error is not None:
            raise self._error

    def _serve(self, port: int) -> None:
        asyncio.set_event_loop(self.loop)
        try:
            self._runner, self.port = self.loop.run_until_complete(
                start_site(self.server, self.host, port)
            )
        except BaseException as exc:  # bind errors: re-raised in the constructor
            self._error = exc
            self._ready.set()
            return
        self._ready.set()
        self.loop.run_forever()
        self.loop.run_until_complete(self._runner.cleanup())
        pending = asyncio.all_tasks(self.loop)  # handlers still sleeping in injected faults
        for task in pending:
            task.cancel()
        self.loop.run_until_complete(asyncio.gather(*pending, return_exceptions=True))
        self.loop.close()

    # the attributes tests and callers read, delegated to the server
    @property
    def faults(self) -> Faults:
        """The server's fault queue."""
        return self.server.faults

    @property
    def model_name(self) -> str:
        """The served model id."""
        return self.server.model_name

    @property
    def requests_served(self) -> int:
        """Chat requests answered 200."""
        return self.server.requests_served

    @property
    def base_url(self) -> str:
        """http://host:port/v1 for clients."""
        return f"http://{self.host}:{self.port}/v1"

    def shutdown(self) -> None:
        """Stop serving and wait for the loop to finish."""
        if self.loop.is_running():
            self.loop.call_soon_threadsafe(self.loop.stop)
        self.thread.join(timeout=10)

    def server_close(self) -> None:
        """Kept for callers written against the old API (shutdown does it all)."""
        self.shutdown()


def start_server(
    backend: VLMBackend,
    host: str = "127.0.0.1",
    port: int = 0,
    model_name: str | None = None,
    limits: ServerLimits | None = None,
    api_key: str | None = None,
) -> tuple[RunningServer, threading.Thread]:
    """Serve in a background thread (port 0 = any free port); stop with `server.shutdown()`."""
    running = RunningServer(VLMServer(backend, model_name, limits, api_key), host, port)
    return running, running.thread


async def serve_until_cancelled(
    server: VLMServer,
    host: str,
    port: int,
    on_ready: Any = None,  # noqa: ANN401 - callable
) -> None:
    """Serve in the current event loop until cancelled (Ctrl-C under asyncio.run)."""
    runner, bound = await start_site(server, host, port)
    try:
        if on_ready is not None:
            on_ready(bound)
        await asyncio.Event().wait()
    finally:
        await runner.cleanup()
