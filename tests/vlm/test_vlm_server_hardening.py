"""serve-vlm facing untrusted clients, on real loopback sockets: request-shape errors are
OpenAI-style JSON, sizes and pixels are bounded before decoding, overload answers 503, slow
clients are cut off, the API key is enforced; and the openai backend survives HTML replies."""

from __future__ import annotations

import base64
import http.client
import io
import json
import socket
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from PIL import Image
from vlm_testkit import RecordingBackend, blank_png, make_context, make_rgb, openai_config

from objnav_mj.vlm import VLMError, VLMRequest, make_backend
from objnav_mj.vlm.backends.prior import PriorBackend
from objnav_mj.vlm.backends.uniform import UniformBackend
from objnav_mj.vlm.context_io import context_to_dict
from objnav_mj.vlm.server import ServerLimits, start_server

MODEL = "uniform"


def png_url(png: bytes) -> str:
    return "data:image/png;base64," + base64.b64encode(png).decode()


def rgb_url(h: int = 48, w: int = 64) -> str:
    buf = io.BytesIO()
    Image.fromarray(np.zeros((h, w, 3), np.uint8)).save(buf, format="PNG")
    return png_url(buf.getvalue())


def chat_body(*urls: str, model: str = MODEL) -> dict:
    content = [{"type": "image_url", "image_url": {"url": u}} for u in urls]
    content.append({"type": "text", "text": "Find the bed."})
    return {"model": model, "messages": [{"role": "user", "content": content}]}


@pytest.fixture
def serve():
    """start(limits=..., api_key=...) -> a running server; all are shut down afterwards."""
    running = []

    def start(backend=None, **kw):
        server, _ = start_server(backend or UniformBackend(), "127.0.0.1", 0, **kw)
        running.append(server)
        return server

    yield start
    for server in running:
        server.shutdown()


def post(server, body, headers=None, path="/v1/chat/completions", timeout=10.0):
    """(status, parsed JSON) of one POST; `body` bytes are sent as they are."""
    host, port = "127.0.0.1", server.port
    conn = http.client.HTTPConnection(host, port, timeout=timeout)
    data = body if isinstance(body, bytes) else json.dumps(body).encode()
    hdrs = {"Content-Type": "application/json"}
    hdrs.update(headers or {})
    conn.request("POST", path, body=data, headers=hdrs)
    resp = conn.getresponse()
    raw = resp.read()
    conn.close()
    return resp.status, json.loads(raw)


def assert_openai_error(payload, status, got_status):
    assert got_status == status, payload
    err = payload["error"]
    assert set(err) == {"message", "type", "param", "code"}
    assert isinstance(err["message"], str) and "\n" not in err["message"]
    assert len(err["message"]) < 600


@pytest.mark.parametrize("body", [b"[1, 2]", b'"text"', b"null", b"42", b"{", b"\xff\xfe"])
def test_non_object_bodies_get_a_400_json_error(serve, body):
    server = serve()
    status, payload = post(server, body)
    assert_openai_error(payload, 400, status)
    status, _ = post(server, chat_body(rgb_url()))
    assert status == 200  # and the server keeps serving


@pytest.mark.parametrize(
    "mutate,param",
    [
        (lambda b: b["messages"][0]["content"][0].__setitem__("image_url", 5), "messages"),
        (lambda b: b.__setitem__("messages", []), "messages"),
        (lambda b: b.__setitem__("messages", "hi"), "messages"),
        (lambda b: b.pop("model"), "model"),
        (lambda b: b["messages"][0]["content"][0].__setitem__("type", "audio"), "messages"),
        (lambda b: b.__setitem__("objnav_context", [1]), "objnav_context"),
        (lambda b: b.__setitem__("objnav_context", {"target": 1, "obstacle_map": 3}), "objnav"),
    ],
)
def test_bad_shapes_get_a_400_naming_the_field(serve, mutate, param):
    server = serve()
    body = chat_body(rgb_url())
    mutate(body)
    status, payload = post(server, body)
    assert_openai_error(payload, 400, status)
    assert param in (payload["error"]["param"] or "") + payload["error"]["message"]


def test_a_non_image_url_is_a_400(serve):
    status, payload = post(serve(), chat_body("data:image/png;base64,aGVsbG8="))
    assert_openai_error(payload, 400, status)
    assert "PNG or JPEG" in payload["error"]["message"]


def test_wrong_content_type_is_415(serve):
    status, payload = post(serve(), chat_body(rgb_url()), {"Content-Type": "text/plain"})
    assert_openai_error(payload, 415, status)


def test_content_length_abc_is_a_400_not_a_dropped_connection(serve, caplog):
    server = serve()
    with socket.create_connection(("127.0.0.1", server.port), timeout=5) as sock:
        sock.sendall(
            b"POST /v1/chat/completions HTTP/1.1\r\nHost: x\r\nContent-Type: application/json"
            b"\r\nContent-Length: abc\r\n\r\n{}"
        )
        reply = sock.recv(4096)
    assert reply.split(b"\r\n")[0].endswith(b" 400 Bad Request")
    assert not [r for r in caplog.records if r.levelname == "ERROR" and r.exc_info]


def test_a_declared_oversized_body_is_413_before_it_is_read(serve):
    server = serve(limits=ServerLimits(max_body_bytes=1000))
    with socket.create_connection(("127.0.0.1", server.port), timeout=5) as sock:
        sock.sendall(
            b"POST /v1/chat/completions HTTP/1.1\r\nHost: x\r\nContent-Type: application/json"
            b"\r\nContent-Length: 50000000\r\n\r\n"
        )
        reply = sock.recv(4096)
    assert reply.startswith(b"HTTP/1.1 413") and b'"body_too_large"' in reply


def test_an_oversized_body_sent_is_413(serve):
    server = serve(limits=ServerLimits(max_body_bytes=100_000))
    status, payload = post(server, chat_body(png_url(bytes(200_000))))
    assert_openai_error(payload, 413, status)


@pytest.fixture(scope="module")
def bomb_url() -> str:
    """A real, valid blank 13000x13000 grayscale PNG (about 0.2 MB; 169 M pixels)."""
    return png_url(blank_png(13000, 13000, rgb=False))


def _rss_mb() -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return 0.0


def test_pixel_bomb_is_refused_from_its_header_without_decoding(serve, bomb_url):
    server = serve()
    before = _rss_mb()
    t0 = time.perf_counter()
    with ThreadPoolExecutor(4) as pool:  # four at once reached 7.4 GB before
        results = list(pool.map(lambda _: post(server, chat_body(bomb_url)), range(4)))
    for status, payload in results:
        assert_openai_error(payload, 413, status)
        assert "pixels" in payload["error"]["message"]
    assert time.perf_counter() - t0 < 5.0
    assert _rss_mb() - before < 150  # decoded, one would be 169 MB (L) or 507 MB (RGB)


def test_pixel_budget_counts_every_image_of_a_request(serve):
    server = serve(limits=ServerLimits(max_pixels=48 * 64 * 2))
    assert post(server, chat_body(rgb_url(), rgb_url()))[0] == 200
    status, payload = post(server, chat_body(rgb_url(), rgb_url(), rgb_url()))
    assert_openai_error(payload, 413, status)


class _SlowBackend:
    name = "slow"
    model = MODEL

    def __init__(self, seconds: float) -> None:
        self.seconds = seconds

    def complete(self, request):
        time.sleep(self.seconds)
        return UniformBackend().complete(request)


def test_overload_is_answered_503_with_retry_after_not_reset(serve):
    server = serve(_SlowBackend(0.3), limits=ServerLimits(max_concurrent=2))

    def one(_):
        conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=30)
        conn.request(
            "POST",
            "/v1/chat/completions",
            json.dumps(chat_body(rgb_url())),
            {"Content-Type": "application/json"},
        )
        resp = conn.getresponse()
        resp.read()
        return resp.status, resp.getheader("Retry-After")

    with ThreadPoolExecutor(12) as pool:
        results = list(pool.map(one, range(12)))
    statuses = sorted(s for s, _ in results)
    assert set(statuses) <= {200, 503} and statuses.count(200) >= 2 and 503 in statuses
    assert all(ra == "1" for s, ra in results if s == 503)
    assert server.server.busy_refusals == statuses.count(503)


def test_slow_header_connections_are_closed_after_the_idle_timeout(serve):
    server = serve(limits=ServerLimits(idle_timeout_s=0.5))
    socks = [socket.create_connection(("127.0.0.1", server.port), timeout=5) for _ in range(20)]
    for s in socks:
        s.sendall(b"POST /v1/chat/completions HTTP/1.1\r\nHost: x\r\n")  # never finishes
    time.sleep(1.5)
    closed = 0
    for s in socks:
        try:
            closed += s.recv(1024) == b""
        except (ConnectionResetError, TimeoutError):
            closed += 1
        s.close()
    assert closed == 20


def test_a_trickling_body_gets_408(serve):
    server = serve(limits=ServerLimits(body_timeout_s=0.5))
    with socket.create_connection(("127.0.0.1", server.port), timeout=5) as sock:
        sock.sendall(
            b"POST /v1/chat/completions HTTP/1.1\r\nHost: x\r\nContent-Type: application/json"
            b"\r\nContent-Length: 1000\r\n\r\n{"
        )
        reply = sock.recv(4096)
    assert reply.startswith(b"HTTP/1.1 408")


def test_api_key_is_required_when_set(serve):
    server = serve(api_key="s3cret")
    status, payload = post(server, chat_body(rgb_url()))
    assert_openai_error(payload, 401, status)
    status, _ = post(server, chat_body(rgb_url()), {"Authorization": "Bearer wrong"})
    assert status == 401
    assert post(server, chat_body(rgb_url()), {"Authorization": "Bearer s3cret"})[0] == 200
    backend = make_backend(openai_config(server, api_key="s3cret", send_context=False))
    reply = backend.complete(VLMRequest(prompt="x", images=[make_rgb(0)]))
    assert reply.attempts == 1
    with pytest.raises(VLMError, match="refused the API key"):
        make_backend(openai_config(server, api_key="nope")).complete(
            VLMRequest(prompt="x", images=[make_rgb(0)])
        )


def test_unknown_routes_are_json_404(serve):
    status, payload = post(serve(), {}, path="/v1/embeddings")
    assert_openai_error(payload, 404, status)


def test_non_loopback_bind_without_key_warns():
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "objnav_mj.cli",
            "serve-vlm",
            "--backend",
            "uniform",
            "--host",
            "0.0.0.0",
            "--port",
            "0",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        line = proc.stdout.readline()
        assert "serving uniform" in line
    finally:
        proc.terminate()
        _, err = proc.communicate(timeout=10)
    assert "warning:" in err and "--api-key" in err


# ---- budgets: context numbers, slow bodies, amplifying bodies --------------------------------


def _context_body(**changes) -> dict:
    ctx = context_to_dict(make_context(1))
    for key, value in changes.items():
        node, *path = key.split(".")
        target = ctx
        for part in [node, *path][:-1]:
            target = target[int(part) if isinstance(target, list) else part]
        last = [node, *path][-1]
        target[int(last) if isinstance(target, list) else last] = value
    return {**chat_body(model="m"), "objnav_context": ctx}


@pytest.mark.parametrize(
    "key,value",
    [
        ("cells_per_metre", 5e7),  # sized a ray array of 250 M cells: 4.7 GB, 19 s
        ("cells_per_metre", float("inf")),
        ("cells_per_metre", float("nan")),
        ("cells_per_metre", 0),
        ("agent_heading", float("inf")),
        ("step", 10**12),
        ("storey", 10**6),
        ("agent_cell", [10**9, 0]),
        ("detections.0.confidence", float("nan")),
        ("detections.0.distance", float("-inf")),
        ("detections.0.pixel_area", -1),
        ("obstacle_map.shape", [100_000, 100_000]),
        ("obstacle_map.shape", [120, 121]),
        ("target", "x" * 1000),
    ],
)
def test_every_context_number_is_bounded_and_named(fuzz_server, key, value):
    before = _rss_mb()
    t0 = time.perf_counter()
    status, payload = post(fuzz_server, _context_body(**{key: value}))
    assert_openai_error(payload, 400, status)
    field = key.split(".")[0]
    assert field in payload["error"]["message"] and field in payload["error"]["param"]
    assert time.perf_counter() - t0 < 2.0 and _rss_mb() - before < 100
    assert post(fuzz_server, _context_body())[0] == 200  # the unchanged context is served


def _slow_senders(port: int, count: int) -> list[socket.socket]:
    """Clients that declare a body and send one byte of it (then nothing, as at 1 byte/s)."""
    socks = []
    for _ in range(count):
        s = socket.create_connection(("127.0.0.1", port), timeout=10)
        s.sendall(
            b"POST /v1/chat/completions HTTP/1.1\r\nHost: x\r\nContent-Type: application/json"
            b"\r\nContent-Length: 5000\r\n\r\n{"
        )
        socks.append(s)
    time.sleep(0.3)  # every one is now in the server, reading
    return socks


def test_clients_trickling_bodies_do_not_take_the_work_slots(serve, caplog):
    server = serve()  # the defaults: 16 work slots, fewer than the 20 slow clients
    socks = _slow_senders(server.port, 20)
    try:
        t0 = time.perf_counter()
        with ThreadPoolExecutor(10) as pool:
            results = list(pool.map(lambda _: post(server, chat_body(rgb_url()))[0], range(10)))
        assert results == [200] * 10 and time.perf_counter() - t0 < 5.0
    finally:
        for s in socks:
            s.close()
    time.sleep(0.3)  # the slow clients left mid-body: quietly, their budget given back
    assert not [r for r in caplog.records if r.levelname == "ERROR"]
    assert (server.server._reading, server.server._reading_bytes) == (0, 0)


def test_past_max_reading_bytes_a_request_gets_503(serve):
    server = serve(limits=ServerLimits(max_reading_bytes=2000))
    status, payload = post(server, chat_body(png_url(bytes(3000))))  # about 4 kB
    assert_openai_error(payload, 503, status)
    assert "body bytes being read" in payload["error"]["message"]
    assert post(server, chat_body())[0] == 200


def test_past_max_reading_a_request_gets_503_at_once(serve):
    server = serve(limits=ServerLimits(max_reading=3))
    socks = _slow_senders(server.port, 3)
    try:
        t0 = time.perf_counter()
        status, payload = post(server, chat_body(rgb_url()))
        assert_openai_error(payload, 503, status)
        assert "being read" in payload["error"]["message"] and time.perf_counter() - t0 < 2.0
    finally:
        for s in socks:
            s.close()
    time.sleep(0.3)
    assert post(server, chat_body(rgb_url()))[0] == 200


def _tiny_messages_body(megabytes: float) -> bytes:
    one = b'{"role":"user","content":"a"},'
    count = int(megabytes * 1e6) // len(one)
    return b'{"model":"uniform","messages":[' + one * count + b'{"role":"user","content":"a"}]}'


def test_a_body_of_tiny_messages_is_refused_before_parsing(serve):
    server = serve()
    body = _tiny_messages_body(4.0)  # 130 k messages: parsed, 110 MB and 0.4 s each
    before = _rss_mb()
    stop = threading.Event()
    health: list[float] = []

    def poll() -> None:
        while not stop.is_set():
            t = time.perf_counter()
            conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=10)
            conn.request("GET", "/health")
            assert conn.getresponse().status == 200
            conn.close()
            health.append(time.perf_counter() - t)

    poller = threading.Thread(target=poll)
    poller.start()
    try:
        with ThreadPoolExecutor(4) as pool:
            results = list(pool.map(lambda _: post(server, body), range(4)))
    finally:
        stop.set()
        poller.join()
    for status, payload in results:
        assert_openai_error(payload, 413, status)
        assert payload["error"]["code"] == "too_many_items"
    assert _rss_mb() - before < 150
    assert health and max(health) < 1.0


@pytest.mark.parametrize("what", ["messages", "parts"])
def test_message_and_part_counts_are_capped(serve, what):
    server = serve(limits=ServerLimits(max_messages=4, max_parts=4))
    body = chat_body(rgb_url())
    if what == "messages":
        body["messages"] = body["messages"] * 5
    else:
        body["messages"][0]["content"] = body["messages"][0]["content"] * 3
    status, payload = post(server, body)
    assert_openai_error(payload, 400, status)
    assert "at most 4" in payload["error"]["message"] and "messages" in payload["error"]["param"]


# ---- fuzzing the request handling ----------------------------------------------------------

_json = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | st.text(max_size=8),
    lambda kids: (
        st.lists(kids, max_size=3) | st.dictionaries(st.text(max_size=8), kids, max_size=3)
    ),
    max_leaves=12,
)


@pytest.fixture(scope="module")
def fuzz_server():
    server, _ = start_server(RecordingBackend(PriorBackend(seed=0)), "127.0.0.1", 0, "m")
    yield server
    server.shutdown()


@settings(
    max_examples=120, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    where=st.sampled_from(["body", "model", "messages", "message", "content", "part", "context"]),
    value=_json,
)
def test_fuzzed_requests_get_200_or_an_openai_4xx(fuzz_server, where, value):
    body = chat_body(rgb_url(), model="m")
    if where == "body":
        body = value
    elif where == "context":
        body["objnav_context"] = value
    elif where == "model":
        body["model"] = value
    elif where == "messages":
        body["messages"] = value
    elif where == "message":
        body["messages"][0] = value
    elif where == "content":
        body["messages"][0]["content"] = value
    else:
        body["messages"][0]["content"][0] = value
    status, payload = post(fuzz_server, body)
    if status == 200:
        assert payload["choices"][0]["message"]["role"] == "assistant"
    else:
        assert status in (400, 404, 413), payload
        assert_openai_error(payload, status, status)


# ---- the client against a server that answers HTML or broken JSON ----------------------------


class _Junk(threading.Thread):
    """A raw server answering every request 200 with `body` (an HTML page, broken JSON)."""

    def __init__(self, body: bytes, content_type: str) -> None:
        super().__init__(daemon=True)
        self.sock = socket.create_server(("127.0.0.1", 0))
        self.body, self.content_type, self.hits = body, content_type, 0
        self.model_name = "m"
        self.start()

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.sock.getsockname()[1]}/v1"

    def run(self) -> None:
        while True:
            try:
                conn, _ = self.sock.accept()
            except OSError:
                return
            with conn:
                data = b""
                while b"\r\n\r\n" not in data:
                    data += conn.recv(65536)
                head, _, rest = data.partition(b"\r\n\r\n")
                length = 0
                for line in head.split(b"\r\n"):
                    if line.lower().startswith(b"content-length:"):
                        length = int(line.split(b":")[1])
                while len(rest) < length:
                    rest += conn.recv(65536)
                self.hits += 1
                conn.sendall(
                    b"HTTP/1.1 200 OK\r\nContent-Type: "
                    + self.content_type.encode()
                    + b"\r\nConnection: close\r\nContent-Length: "
                    + str(len(self.body)).encode()
                    + b"\r\n\r\n"
                    + self.body
                )

    def close(self) -> None:
        self.sock.close()


@pytest.mark.parametrize(
    "body,ctype",
    [
        (b"<html><body>502 Bad Gateway</body></html>", "text/html"),
        (b'{"choices": [', "application/json"),
    ],
)
def test_html_or_broken_json_replies_are_retried_then_one_line(body, ctype):
    junk = _Junk(body, ctype)
    try:
        cfg = openai_config(junk, model="m", max_retries=2, retry_backoff_s=0.01)
        with pytest.raises(VLMError) as err:
            make_backend(cfg).complete(VLMRequest(prompt="x", images=[make_rgb(0)]))
    finally:
        junk.close()
    msg = str(err.value)
    assert "not OpenAI JSON" in msg and "after 3 attempt" in msg and "\n" not in msg
    assert junk.hits == 3


def test_models_probe_answering_html_is_one_line():
    from objnav_mj.bench.vlm_probe import probe_vlm

    junk = _Junk(b"<html>login</html>", "text/html")
    try:
        with pytest.raises(VLMError, match="not an OpenAI model list"):
            probe_vlm(openai_config(junk, model="m"))
    finally:
        junk.close()


def test_a_server_that_never_answers_costs_one_deadline(serve):
    server = serve()
    server.faults.add("sleep", 30.0, count=10)
    cfg = openai_config(server, timeout_s=5.0, max_retries=5, retry_backoff_s=0.1, deadline_s=1.0)
    backend = make_backend(cfg)
    t0 = time.perf_counter()
    with pytest.raises(VLMError, match="timed out|deadline"):
        backend.complete(VLMRequest(prompt="x", images=[make_rgb(0)], context=make_context(0)))
    assert time.perf_counter() - t0 < 2.5


@pytest.mark.parametrize("body", [b"<html>login</html>", b'{"data": ['])
def test_run_against_a_server_answering_junk_exits_2_in_one_line(tmp_path, body):
    from click.testing import CliRunner

    from objnav_mj.cli import main

    junk = _Junk(body, "text/html" if body.startswith(b"<") else "application/json")
    out = tmp_path / "run"
    try:
        res = CliRunner().invoke(
            main,
            [
                "run",
                "--split",
                "mini_v1",
                "--agent",
                "full",
                "--vlm",
                "openai",
                "--vlm-base-url",
                junk.base_url,
                "--vlm-model",
                "m",
                "--out",
                str(out),
                "--no-progress",
            ],
            catch_exceptions=False,
        )
    finally:
        junk.close()
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and "not an OpenAI model list" in lines[0]
    assert not out.exists()
