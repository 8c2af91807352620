"""Fixture: a real OpenAI-compatible server (the prior scorer) on loopback."""

from __future__ import annotations

import pytest
from vlm_testkit import RecordingBackend

from objnav_mj.vlm.backends.prior import PriorBackend
from objnav_mj.vlm.server import start_server


@pytest.fixture
def served():
    """(server, recording backend) serving the prior scorer on 127.0.0.1:<free port>."""
    backend = RecordingBackend(PriorBackend(seed=0))
    server, thread = start_server(backend, "127.0.0.1", 0)
    yield server, backend
    server.shutdown()
    server.server_close()
    thread.join(timeout=5)
