"""Fixtures: the real terrain-server (on the repo's data/) and the terrain-client binary.

$TERRAIN_SERVER / $TERRAIN_CLIENT name the binaries (else build/bin/...). Every server listens
on 127.0.0.1 with --port 0 and is stopped at the end of the session.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "http"))

from terrain_testlib import KeepAliveSession  # noqa: E402

SERVER = os.environ.get("TERRAIN_SERVER", str(ROOT / "build" / "bin" / "terrain-server"))
CLIENT = os.environ.get("TERRAIN_CLIENT", str(ROOT / "build" / "bin" / "terrain-client"))
DATA = ROOT / "data"


class Server:
    def __init__(self, *args: str):
        self.proc = subprocess.Popen([SERVER, "--port", "0", "--no-access-log", *args],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline().strip()
        if not line.startswith("listening on "):
            self.proc.kill()
            raise RuntimeError(f"terrain-server did not start: {line!r} {self.proc.stderr.read()[:2000]}")
        self.url = line.split("listening on ", 1)[1]
        self.session = KeepAliveSession()

    def get(self, path, **kw):
        return self.session.get(self.url + path, timeout=(5, 60), **kw)

    def post(self, path, **kw):
        return self.session.post(self.url + path, timeout=(5, 120), **kw)

    def stop(self):
        self.proc.terminate()
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


class Result:
    def __init__(self, p: subprocess.CompletedProcess):
        self.rc = p.returncode
        self.out = p.stdout
        self.err = p.stderr

    def __repr__(self):
        return f"rc={self.rc} out={self.out[:500]!r} err={self.err[:1000]!r}"


def run(*args: str, input: str | None = None, timeout: float = 300) -> Result:
    p = subprocess.run([CLIENT, *args], input=input, capture_output=True, text=True, timeout=timeout)
    return Result(p)


@pytest.fixture(scope="session")
def server():
    """The server on data/ (two terrains: demo, jacksboro)."""
    s = Server()
    yield s
    s.stop()


@pytest.fixture(scope="session")
def demo_only():
    """A server with one terrain, so --terrain may be left out."""
    s = Server(str(DATA / "demo"))
    yield s
    s.stop()


@pytest.fixture(scope="session")
def limited():
    """A server with --max-points 1000, for chunking."""
    s = Server("--max-points", "1000")
    yield s
    s.stop()
