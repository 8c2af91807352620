"""`objnav-bench serve-vlm`: an OpenAI-compatible endpoint backed by any VLM backend.

Module-level imports stay light; the backend and server load when the command runs.
"""

from __future__ import annotations

from pathlib import Path

import click

from objnav_mj.vlm.server_limits import ServerLimits


@click.command("serve-vlm")
@click.option(
    "--backend",
    type=click.Choice(["prior", "learned", "uniform", "openai", "hf", "replay"]),
    default="prior",
    show_default=True,
    help="What answers the requests.",
)
@click.option(
    "--host",
    default="127.0.0.1",
    show_default=True,
    help="Bind address; a non-loopback one without --api-key gets a warning.",
)
@click.option("--port", default=8000, show_default=True, type=click.IntRange(0, 65535))
@click.option("--model-name", default=None, help="Model id to serve (default: the backend's).")
@click.option("--seed", default=0, show_default=True, type=int, help="Prior scorer seed.")
@click.option("--base-url", default=None, help="Upstream server for --backend openai.")
@click.option("--model", default=None, help="Upstream model for --backend openai.")
@click.option("--hf-model-path", type=click.Path(path_type=Path), default=None)
@click.option("--device", default="cpu", show_default=True)
@click.option("--replay-log", type=click.Path(path_type=Path), default=None)
@click.option(
    "--api-key",
    default=None,
    envvar="OBJNAV_VLM_API_KEY",
    help="Require 'Authorization: Bearer KEY' (also $OBJNAV_VLM_API_KEY).",
)
@click.option(
    "--max-concurrent",
    type=click.IntRange(1),
    default=ServerLimits.max_concurrent,
    show_default=True,
    help="Requests in work at once (bodies fully read); more are answered 503 with Retry-After.",
)
@click.option(
    "--fail-status", type=int, default=None, help="Testing: answer this HTTP status instead."
)
@click.option("--delay-s", type=float, default=None, help="Testing: sleep before answering.")
@click.option(
    "--fault-count",
    type=int,
    default=1,
    show_default=True,
    help="Testing: how many requests get --fail-status / --delay-s.",
)
def serve_vlm(
    backend: str,
    host: str,
    port: int,
    model_name: str | None,
    seed: int,
    base_url: str | None,
    model: str | None,
    hf_model_path: Path | None,
    device: str,
    replay_log: Path | None,
    api_key: str | None,
    max_concurrent: int,
    fail_status: int | None,
    delay_s: float | None,
    fault_count: int,
) -> None:
    """Serve /v1/chat/completions and /v1/models from a backend (Ctrl-C stops).

    The prior scorer reads the agent's perception from the request's extra `objnav_context`
    field (set vlm.send_context=true on the client); without it it answers uniformly.
    """
    import asyncio
    import dataclasses

    from objnav_mj.vlm.base import VLMError
    from objnav_mj.vlm.config import VLMConfig
    from objnav_mj.vlm.factory import make_backend
    from objnav_mj.vlm.server import VLMServer, is_loopback, serve_until_cancelled

    fields: dict[str, object] = {"backend": backend, "seed": seed, "device": device}
    if base_url:
        fields["base_url"] = base_url
    if model:
        fields["model"] = model
    if hf_model_path:
        fields["hf_model_path"] = hf_model_path
    if replay_log:
        fields["replay_log"] = replay_log
    try:
        impl = make_backend(VLMConfig(**fields))
    except VLMError as exc:
        raise click.ClickException(str(exc)) from exc
    limits = dataclasses.replace(ServerLimits(), max_concurrent=max_concurrent)
    server = VLMServer(impl, model_name, limits, api_key)
    if fail_status is not None:
        server.faults.add("status", fail_status, fault_count)
    if delay_s is not None:
        server.faults.add("sleep", delay_s, fault_count)
    if not is_loopback(host) and not api_key:
        click.echo(
            f"warning: serving on {host}, reachable from other machines, without --api-key: "
            "anyone who can connect can use this server",
            err=True,
        )

    def ready(port: int) -> None:
        url = f"http://{host}:{port}/v1"
        click.echo(f"serving {impl.name} as model {server.model_name!r} at {url} (Ctrl-C stops)")

    try:
        asyncio.run(serve_until_cancelled(server, host, port, ready))
    except OSError as exc:  # address in use, cannot bind
        raise click.ClickException(f"cannot serve on {host}:{port}: {exc.strerror}") from exc
    except KeyboardInterrupt:
        click.echo("stopped")
