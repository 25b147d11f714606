"""Fixtures: real terrain-server processes on 127.0.0.1 (--port 0), stopped at the end.

The binary is $TERRAIN_SERVER, else build/bin/terrain-server of this repository; the terrains
are the repository's data/ ("demo" in local x/z, "jacksboro" geographic).
"""
from __future__ import annotations

import os
import selectors
import signal
import socket
import subprocess
import tempfile
import time
from pathlib import Path
from typing import Iterator, List

import pytest

from terrain_client import TerrainClient

REPO = Path(__file__).resolve().parents[3]
DATA = [str(REPO / "data" / "demo"), str(REPO / "data" / "jacksboro")]
LIMIT_POINTS = 1000


def server_binary() -> str:
    path = os.environ.get("TERRAIN_SERVER") or str(REPO / "build" / "bin" / "terrain-server")
    if not os.access(path, os.X_OK):
        pytest.fail(f"terrain-server not found at {path}: build it or set TERRAIN_SERVER")
    return path


class Server:
    """One terrain-server process; ``url`` once it listens."""

    def __init__(self, args: List[str], port: int = 0, timeout: float = 60.0) -> None:
        self.args = list(args)
        self.log = tempfile.TemporaryFile()
        cmd = [server_binary(), "--port", str(port), "--no-access-log", *self.args]
        self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=self.log, cwd=str(REPO))
        line = self._first_line(timeout)
        if not line.startswith("listening on "):
            self.stop()
            raise RuntimeError(f"terrain-server did not start: {line!r}; log: {self.stderr()}")
        self.url = line[len("listening on "):].strip()
        self.port = int(self.url.rsplit(":", 1)[1])

    def _first_line(self, timeout: float) -> str:
        assert self.proc.stdout is not None
        sel = selectors.DefaultSelector()
        sel.register(self.proc.stdout, selectors.EVENT_READ)
        buf = b""
        deadline = time.monotonic() + timeout
        while b"\n" not in buf:
            left = deadline - time.monotonic()
            if left <= 0 or not sel.select(left):
                break
            chunk = os.read(self.proc.stdout.fileno(), 4096)
            if not chunk:
                break
            buf += chunk
        sel.close()
        return buf.decode("utf-8", "replace").split("\n", 1)[0]

    def stderr(self) -> str:
        self.log.seek(0)
        return self.log.read().decode("utf-8", "replace")[-2000:]

    def kill(self) -> None:
        """SIGKILL: a crash (SIGTERM waits for idle keep-alive connections to time out)."""
        if self.proc.poll() is None:
            self.proc.kill()
        self.stop()

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(5)
        if self.proc.stdout:
            self.proc.stdout.close()


@pytest.fixture(scope="session")
def server() -> Iterator[Server]:
    s = Server(DATA)
    yield s
    s.stop()


@pytest.fixture(scope="session")
def limited_server() -> Iterator[Server]:
    s = Server(["--max-points", str(LIMIT_POINTS), DATA[0]])
    yield s
    s.stop()


@pytest.fixture
def start_server() -> Iterator:
    """Starts servers for one test and stops them after it: start_server(*args, port=0)."""
    started: List[Server] = []

    def start(*args: str, port: int = 0) -> Server:
        s = Server(list(args) or DATA, port=port)
        started.append(s)
        return s

    yield start
    for s in started:
        s.stop()


@pytest.fixture
def client(server: Server) -> Iterator[TerrainClient]:
    c = TerrainClient(server.url, timeout=10)
    yield c
    c.close()


@pytest.fixture(scope="session")
def demo_meta(server: Server) -> dict:
    with TerrainClient(server.url, timeout=10) as c:
        return c.terrain("demo")


def free_port() -> int:
    """A port nothing listens on (bound then released)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def dead_url() -> str:
    return f"http://127.0.0.1:{free_port()}"


class CountingClient(TerrainClient):
    """A client that records each HTTP request it makes: (method, path, status)."""

    def __init__(self, *a, **kw) -> None:
        super().__init__(*a, **kw)
        self.log: List[tuple] = []

    def _request(self, method, path, body=None, content_type=None):  # type: ignore[override]
        status, reason, data, answer_type = super()._request(method, path, body, content_type)
        self.log.append((method, path, status, len(body) if body else 0))
        return status, reason, data, answer_type


@pytest.fixture
def counting():
    made: List[CountingClient] = []

    def make(url: str, **kw) -> CountingClient:
        c = CountingClient(url, **kw)
        made.append(c)
        return c

    yield make
    for c in made:
        c.close()
