"""Hardening figures (issue 14), measured on real processes and loopback sockets:

1. 200 concurrent requests to `serve-vlm` (two 640x480 PNGs each): status codes, resets;
2. one request carrying a blank 13000x13000 PNG: status, time, server peak RSS; eight
   concurrent 50 MB bodies: statuses, server peak RSS;
3. 300 slow connections (headers never finished): how many the server closed, its threads;
4. a second `run` on a directory being written: its exit code, the first run's records;
5. `run --workers 2` killed with SIGKILL: workers alive 10 s later;
6. the 400-byte YAML alias bomb as --config: exit code, seconds, peak RSS;
7. a 400-byte request whose objnav_context has cells_per_metre 5e7: status, time, peak RSS;
8. 20 clients trickling their bodies (one byte, then silence) and 10 legitimate requests:
   how many of the 10 were served, how long they took;
9. eight concurrent 15 MB bodies of tiny messages: statuses, server peak RSS, the slowest
   /health answer meanwhile.

    python benchmarks/bench_vlm_server_load.py [--only 1,2,3] [--baseline-root DIR]

--baseline-root runs items 1-3 and 7-9 against another checkout's serve-vlm too (e.g. the commit
before the hardening, exported with `git archive`), so before/after come from one machine.
"""

from __future__ import annotations

import argparse
import base64
import http.client
import io
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from collections import Counter
from pathlib import Path

import numpy as np
from PIL import Image

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests" / "vlm"))
from vlm_testkit import blank_png  # noqa: E402  (the test kit's bomb builder)

BOMB_YAML = "\n".join(
    ['a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    + [
        f"{b}: &{b} [" + ",".join([f"*{a}"] * 9) + "]"
        for a, b in zip("abcdefg", "bcdefgh", strict=True)
    ]
    + ["name: [" + ",".join(["*h"] * 9) + "]"]
)


def _env(root: Path) -> dict[str, str]:
    return dict(os.environ, PYTHONPATH=str(root), MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"))


def _status_kb(pid: int, key: str) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(key + ":"):
            return int(line.split()[1])
    return 0


class Served:
    """`objnav-bench serve-vlm --backend prior --port 0` of one checkout, as a subprocess."""

    def __init__(self, root: Path) -> None:
        self.proc = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "objnav_mj.cli",
                "serve-vlm",
                "--backend",
                "prior",
                "--port",
                "0",
            ],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=_env(root),
            cwd=root,
        )
        line = self.proc.stdout.readline()
        url = line.split(" at ")[1].split()[0]
        self.port = int(url.rsplit(":", 1)[1].split("/")[0])

    def close(self) -> None:
        self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


def _png_url(arr: np.ndarray | None = None, png: bytes | None = None) -> str:
    if png is None:
        buf = io.BytesIO()
        Image.fromarray(arr).save(buf, format="PNG")
        png = buf.getvalue()
    return "data:image/png;base64," + base64.b64encode(png).decode()


def _body(urls: list[str]) -> bytes:
    content = [{"type": "image_url", "image_url": {"url": u}} for u in urls]
    content.append({"type": "text", "text": "Which region is most likely to have a bed?"})
    msg = {"model": "prior-cooccurrence-v1", "messages": [{"role": "user", "content": content}]}
    return json.dumps(msg).encode()


def _post(port: int, body: bytes, timeout: float = 120.0) -> str:
    try:
        conn = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
        conn.request("POST", "/v1/chat/completions", body, {"Content-Type": "application/json"})
        resp = conn.getresponse()
        resp.read()
        conn.close()
        return str(resp.status)
    except ConnectionResetError:
        return "reset"
    except (OSError, http.client.HTTPException) as exc:
        return type(exc).__name__


def concurrent_requests(root: Path, n: int = 200) -> str:
    rng = np.random.default_rng(0)
    urls = [_png_url(rng.integers(0, 256, (480, 640, 3), dtype=np.uint8)) for _ in range(2)]
    body = _body(urls)
    served = Served(root)
    try:
        barrier = threading.Barrier(n)
        results: list[str] = []
        lock = threading.Lock()

        def one() -> None:
            barrier.wait()
            r = _post(served.port, body)
            with lock:
                results.append(r)

        threads = [threading.Thread(target=one) for _ in range(n)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        elapsed = time.perf_counter() - t0
        peak = _status_kb(served.proc.pid, "VmHWM") / 1024
    finally:
        served.close()
    counts = dict(sorted(Counter(results).items()))
    return (
        f"{n} concurrent requests ({len(body) / 1e6:.2f} MB each, two 640x480 PNGs): {counts} "
        f"in {elapsed:.1f} s; server peak RSS {peak:.0f} MB"
    )


def pixel_bomb(root: Path) -> str:
    png = blank_png(13000, 13000, rgb=True)
    body = _body([_png_url(png=png)])
    served = Served(root)
    try:
        rest = _status_kb(served.proc.pid, "VmRSS") / 1024
        t0 = time.perf_counter()
        status = _post(served.port, body)
        elapsed = time.perf_counter() - t0
        time.sleep(0.2)
        alive = served.proc.poll() is None
        peak = _status_kb(served.proc.pid, "VmHWM") / 1024 if alive else float("nan")
    finally:
        served.close()
    return (
        f"13000x13000 blank RGB PNG ({len(png) / 1e3:.0f} KB PNG, {len(body) / 1e3:.0f} KB "
        f"request): HTTP {status} in {elapsed:.2f} s; server RSS {rest:.0f} MB at rest, peak "
        f"{peak:.0f} MB"
    )


def big_bodies(root: Path, n: int = 8, mb: int = 50) -> str:
    body = _body([_png_url(png=bytes(mb * 1024 * 1024 * 3 // 4))])
    served = Served(root)
    try:
        results: list[str] = []
        threads = [
            threading.Thread(target=lambda: results.append(_post(served.port, body)))
            for _ in range(n)
        ]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        peak = _status_kb(served.proc.pid, "VmHWM") / 1024
    finally:
        served.close()
    counts = dict(sorted(Counter(results).items()))
    return (
        f"{n} concurrent {len(body) / 1e6:.0f} MB bodies: {counts}; server peak RSS {peak:.0f} MB"
    )


def slow_connections(root: Path, n: int = 300, wait_s: float = 17.0) -> str:
    served = Served(root)
    socks = []
    try:
        for _ in range(n):
            s = socket.create_connection(("127.0.0.1", served.port), timeout=2)
            s.sendall(b"POST /v1/chat/completions HTTP/1.1\r\nHost: x\r\n")  # never finished
            socks.append(s)
        time.sleep(1.0)
        threads_held = _status_kb(served.proc.pid, "Threads")
        time.sleep(wait_s - 1.0)
        closed = 0
        for s in socks:
            s.setblocking(False)
            try:
                closed += s.recv(1) == b""
            except BlockingIOError:
                pass  # still open
            except ConnectionResetError:
                closed += 1
        threads_after = _status_kb(served.proc.pid, "Threads")
    finally:
        for s in socks:
            s.close()
        served.close()
    return (
        f"{n} slow connections (headers never finished): {closed} closed by the server after "
        f"{wait_s:.0f} s; server threads {threads_held} while held, {threads_after} after"
    )


def context_amplification(root: Path) -> str:
    ctx = {"target": "bed", "cells_per_metre": 5e7, "agent_cell": [0, 0]}
    ctx["obstacle_map"] = {"shape": [1, 1], "data": base64.b64encode(b"\x01").decode()}
    msg = {"model": "prior-cooccurrence-v1", "messages": [{"role": "user", "content": "x"}]}
    body = json.dumps({**msg, "objnav_context": ctx}).encode()
    served = Served(root)
    try:
        rest = _status_kb(served.proc.pid, "VmRSS") / 1024
        t0 = time.perf_counter()
        status = _post(served.port, body)
        elapsed = time.perf_counter() - t0
        peak = _status_kb(served.proc.pid, "VmHWM") / 1024
    finally:
        served.close()
    return (
        f"{len(body)}-byte request, objnav_context.cells_per_metre 5e7: HTTP {status} in "
        f"{elapsed:.2f} s; server RSS {rest:.0f} MB at rest, peak {peak:.0f} MB"
    )


def slow_bodies(root: Path, slow: int = 20, legit: int = 10) -> str:
    body = _body([])
    served = Served(root)
    socks = []
    try:
        for _ in range(slow):
            s = socket.create_connection(("127.0.0.1", served.port), timeout=2)
            s.sendall(
                b"POST /v1/chat/completions HTTP/1.1\r\nHost: x\r\n"
                b"Content-Type: application/json\r\nContent-Length: 5000\r\n\r\n{"
            )
            socks.append(s)
        time.sleep(1.0)
        results: list[str] = []
        threads = [
            threading.Thread(target=lambda: results.append(_post(served.port, body, 10.0)))
            for _ in range(legit)
        ]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        elapsed = time.perf_counter() - t0
    finally:
        for s in socks:
            s.close()
        served.close()
    counts = dict(sorted(Counter(results).items()))
    return (
        f"{slow} clients trickling bodies + {legit} legitimate requests: {counts} in "
        f"{elapsed:.2f} s"
    )


def tiny_messages(root: Path, n: int = 8, mb: int = 15) -> str:
    one = b'{"role":"user","content":"a"},'
    body = (
        b'{"model":"prior-cooccurrence-v1","messages":['
        + one * (mb * 1_000_000 // len(one))
        + b'{"role":"user","content":"a"}]}'
    )
    served = Served(root)
    health: list[float] = []
    stop = threading.Event()

    def poll() -> None:
        while not stop.is_set():
            t = time.perf_counter()
            conn = http.client.HTTPConnection("127.0.0.1", served.port, timeout=60)
            conn.request("GET", "/health")
            conn.getresponse().read()
            conn.close()
            health.append(time.perf_counter() - t)
            time.sleep(0.02)

    try:
        results: list[str] = []
        threads = [
            threading.Thread(target=lambda: results.append(_post(served.port, body)))
            for _ in range(n)
        ]
        poller = threading.Thread(target=poll)
        poller.start()
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        elapsed = time.perf_counter() - t0
        stop.set()
        poller.join()
        peak = _status_kb(served.proc.pid, "VmHWM") / 1024
    finally:
        stop.set()
        served.close()
    counts = dict(sorted(Counter(results).items()))
    return (
        f"{n} concurrent {len(body) / 1e6:.0f} MB bodies of tiny messages: {counts} in "
        f"{elapsed:.2f} s; server peak RSS {peak:.0f} MB; slowest /health meanwhile "
        f"{max(health, default=float('nan')):.2f} s"
    )


def _run_cmd(out: Path, workers: int, max_steps: int) -> list[str]:
    """`run` of the random agent on mini_v1 at 160x120 (cheap), into `out`."""
    return [
        sys.executable,
        "-m",
        "objnav_mj.cli",
        "run",
        "--split",
        "mini_v1",
        "--agent",
        "random",
        "--workers",
        str(workers),
        "--no-progress",
        "--out",
        str(out),
        f"sim.max_steps={max_steps}",
        "sim.width=160",
        "sim.height=120",
    ]


def second_run(root: Path, tmp: Path) -> str:
    out = tmp / f"locked{abs(hash(root))}"
    cmd = _run_cmd(out, 1, 200)  # long enough to be still writing when the second starts
    first = subprocess.Popen(
        cmd,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=_env(root),
        cwd=root,
    )
    while not (out / "config.yaml").exists() and first.poll() is None:
        time.sleep(0.05)
    second = subprocess.run(cmd, capture_output=True, text=True, env=_env(root), cwd=root)
    first.communicate()
    lines = [json.loads(x) for x in (out / "episodes.jsonl").read_text().splitlines() if x]
    ids = [r["episode_id"] for r in lines]
    said = (second.stderr.strip().splitlines() or [second.stdout.strip()])[-1]
    return (
        f"second run on a directory being written: exit {second.returncode} "
        f"({said!r}); first run exit {first.returncode}, "
        f"{len(ids)} records, {len(ids) - len(set(ids))} duplicates"
    )


def _children(pid: int) -> list[int]:
    kids = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                if int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1]) == pid:
                    kids.append(int(entry.name))
            except (OSError, IndexError, ValueError):
                continue
    return kids


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def killed_parent(root: Path, tmp: Path, sig: int = signal.SIGKILL) -> str:
    out = tmp / f"killed{sig}_{abs(hash(root))}"
    cmd = _run_cmd(out, 2, 500)
    parent = subprocess.Popen(
        cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=_env(root), cwd=root
    )
    workers: list[int] = []
    deadline = time.monotonic() + 120
    while len(workers) < 2 and time.monotonic() < deadline:
        workers = [
            c
            for c in _children(parent.pid)
            if b"spawn_main" in Path(f"/proc/{c}/cmdline").read_bytes()
        ]
        time.sleep(0.1)
    time.sleep(2.0)  # workers past their initializer, running episodes
    rss = sum(_status_kb(w, "VmRSS") for w in workers if _alive(w)) / 1024
    parent.send_signal(sig)
    parent.wait()
    time.sleep(10.0)
    alive = [w for w in workers if _alive(w)]
    for w in alive:
        os.kill(w, signal.SIGKILL)
    return (
        f"run --workers 2 parent killed with {signal.Signals(sig).name}: {len(workers)} workers "
        f"({rss:.0f} MB together), {len(alive)} alive 10 s later"
    )


def alias_bomb(root: Path, tmp: Path) -> str:
    cfg = tmp / "bomb.yaml"
    cfg.write_text(BOMB_YAML)
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "objnav_mj.cli",
            "run",
            "--config",
            str(cfg),
            "--out",
            str(tmp / "bomb_run"),
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        env=_env(root),
        cwd=root,
    )
    stderr = proc.stderr.read().decode(errors="replace")
    _, status, usage = os.wait4(proc.pid, 0)  # this child's own peak RSS
    proc.returncode = os.waitstatus_to_exitcode(status)
    elapsed = time.perf_counter() - t0
    return (
        f"{len(BOMB_YAML)}-byte alias-bomb config: exit {proc.returncode} in {elapsed:.2f} s, "
        f"peak RSS {usage.ru_maxrss / 1024:.0f} MB, stderr {len(stderr)} bytes: "
        f"{stderr.strip()[:110]!r}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", default="1,2,3,4,5,6", help="comma-separated item numbers")
    parser.add_argument("--baseline-root", type=Path, default=None)
    args = parser.parse_args()
    only = {int(x) for x in args.only.split(",")}
    roots = [("this checkout", REPO)]
    if args.baseline_root is not None:
        roots.append((f"baseline {args.baseline_root}", args.baseline_root.resolve()))
    with tempfile.TemporaryDirectory() as tmp:
        for label, root in roots:
            probes = (
                (1, concurrent_requests),
                (2, pixel_bomb),
                (2, big_bodies),
                (3, slow_connections),
                (7, context_amplification),
                (8, slow_bodies),
                (9, tiny_messages),
            )
            for k, fn in probes:
                if k in only:
                    print(f"[{k}] {label}: {fn(root)}", flush=True)
            if 6 in only:
                print(f"[6] {label}: {alias_bomb(root, Path(tmp))}", flush=True)
            if 4 in only:
                print(f"[4] {label}: {second_run(root, Path(tmp))}", flush=True)
            if 5 in only:
                print(f"[5] {label}: {killed_parent(root, Path(tmp))}", flush=True)
                print(f"[5] {label}: {killed_parent(root, Path(tmp), signal.SIGTERM)}", flush=True)


if __name__ == "__main__":
    main()
