"""What `serve-vlm` accepts: sizes, pixel budget, concurrency, timeouts (no aiohttp import, so
the CLI can show the defaults without loading the server)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ServerLimits:
    """What one server accepts.

    A request passes two stages with separate budgets, so clients that trickle their bodies
    cannot take the places of those that send them: reading the body (`max_reading`
    connections, `max_reading_bytes` received bytes between them, `body_timeout_s` each), then
    work (`max_concurrent` requests parsed, decoded or in the backend). Memory is bounded by
    max_reading_bytes for bodies being read, max_concurrent x max_body_bytes for bodies in
    work, and decode_workers x max_pixels x 3 bytes (x3 for PIL's copies) for images: under
    1 GB in the worst case, 0.1 GB at rest."""

    max_body_bytes: int = 16 * 1024 * 1024
    max_pixels: int = 4096 * 4096
    """Decoded pixels per request, summed over its images (two 640x480 frames: 0.6 M)."""
    max_images: int = 8
    max_concurrent: int = 16
    """Requests in work (parsing, decoding, waiting for or in the backend); more get 503."""
    max_reading: int = 256
    """Connections whose body is being read at once; more get 503."""
    max_reading_bytes: int = 128 * 1024 * 1024
    """Body bytes received and held by requests still being read, all together; past it 503."""
    max_json_items: int = 20_000
    """Upper bound on the JSON values of one body (commas plus opening brackets, counted in the
    raw bytes before parsing; a real request has a few hundred); more get 413."""
    max_messages: int = 64
    """Messages in one request (the agent sends one or two)."""
    max_parts: int = 64
    """Content parts in one message (text and images)."""
    decode_workers: int = 2
    """Threads that parse JSON and decode images, off the event loop."""
    idle_timeout_s: float = 15.0
    """A connection without a complete request (slow or no headers, idle keep-alive) closes."""
    body_timeout_s: float = 30.0
    backlog: int = 2048
    """listen() backlog (the kernel caps it at net.core.somaxconn)."""
