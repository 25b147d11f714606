"""Connections: no server, restarts, idle keep-alive, timeouts, threads, non-API answers."""
from __future__ import annotations

import http.server
import json
import socket
import struct
import threading
import time
from typing import Iterator

import numpy as np
import pytest

import terrain_client as tc
from terrain_client import TerrainClient

from conftest import free_port


def test_nothing_listening_fails_quickly(dead_url: str) -> None:
    c = TerrainClient(dead_url, timeout=30, retries=2)
    for call in (c.terrains, lambda: c.height("demo", 0, 0), lambda: c.heights("demo", [[0, 0]]),
                 lambda: c.place("demo", [{"x": 0, "z": 0}])):
        t0 = time.monotonic()
        with pytest.raises(tc.ConnectionFailed) as info:
            call()
        assert time.monotonic() - t0 < 10.0  # refused at once; backoff 0.05 + 0.1 s (slack for load)
        assert info.value.attempts == 3 and info.value.url == dead_url
        assert "refused" in str(info.value)
        assert isinstance(info.value.__cause__, ConnectionRefusedError)
    assert not isinstance(info.value, tc.TerrainError)


def test_no_retries(dead_url: str) -> None:
    with pytest.raises(tc.ConnectionFailed) as info:
        TerrainClient(dead_url, retries=0).terrains()
    assert info.value.attempts == 1


def test_unresolvable_host() -> None:
    with pytest.raises(tc.ConnectionFailed):
        TerrainClient("http://no-such-host.invalid:1", timeout=2, retries=0).terrains()


def test_server_restarted_mid_session(start_server) -> None:
    first = start_server()
    c = TerrainClient(first.url, timeout=10, retries=0)
    h = c.height("demo", 0, 0)
    c.heights("demo", [[0, 0]])
    first.kill()
    with pytest.raises(tc.ConnectionFailed):
        c.height("demo", 0, 0)
    second = start_server(port=first.port)
    # the dead keep-alive connection is dropped and a new one opened
    assert c.height("demo", 0, 0) == h
    np.testing.assert_array_equal(c.heights("demo", [[0, 0]]), [h])
    second.kill()
    # the next call finds its keep-alive connection dead (reopened at once) and the server
    # coming back only a moment later: the retries with backoff wait for it
    started = []

    def restart() -> None:
        time.sleep(0.3)
        started.append(start_server(port=first.port))

    c.retries, c.backoff = 30, 0.05  # up to ~55 s: a loaded machine starts servers slowly
    thread = threading.Thread(target=restart)
    thread.start()
    try:
        np.testing.assert_array_equal(c.heights("demo", [[0, 0]]), [h])
    finally:
        thread.join()
    assert started
    c.close()


def test_idle_keep_alive_closed_by_the_server(server) -> None:
    get = TerrainClient(server.url, timeout=10, retries=0)
    post = TerrainClient(server.url, timeout=10, retries=0)
    h = get.height("demo", 0, 0)
    np.testing.assert_array_equal(post.heights("demo", [[0, 0]]), [h])
    time.sleep(5.5)  # terrain-server drops a keep-alive connection idle for 5 s (any --read-timeout-s)
    assert get.height("demo", 0, 0) == h  # reopened without a retry
    np.testing.assert_array_equal(post.heights("demo", [[0, 0]]), [h])
    assert get._local.conn.used == 1 and post._local.conn.used == 1  # on new sockets
    get.close()
    post.close()


@pytest.fixture
def silent_server() -> Iterator[str]:
    """Accepts connections (the kernel's backlog) and never answers."""
    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    sock.listen(8)
    yield f"http://127.0.0.1:{sock.getsockname()[1]}"
    sock.close()


def test_timeout_without_retry(silent_server: str) -> None:
    c = TerrainClient(silent_server, timeout=1.0, retries=3)
    t0 = time.monotonic()
    with pytest.raises(tc.RequestTimeout) as info:
        c.terrains()
    assert time.monotonic() - t0 > 0.9
    assert info.value.attempts == 1  # one timeout, not four
    assert isinstance(info.value, tc.ConnectionFailed)


class _Proxyish(http.server.BaseHTTPRequestHandler):
    def do_GET(self) -> None:  # noqa: N802
        if self.path.endswith("/v1/terrains") and self.path.startswith("/prefix"):
            self._send(200, b'{"terrains": []}')
        elif self.path.endswith("/v1/terrains"):
            self._send(502, b"<html>502 Bad Gateway</html>", "text/html")
        elif self.path.startswith("/v1/terrains/garbled"):
            self._send(200, b"not json")
        else:
            self._send(404, b"")

    def do_POST(self) -> None:  # noqa: N802
        n = int(self.headers.get("Content-Length", 0))
        self.rfile.read(n)
        self._send(200, b"\x00" * 12, "application/octet-stream")  # not 8 bytes a point

    def _send(self, status: int, body: bytes, ctype: str = "application/json") -> None:
        self.send_response(status)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, *args) -> None:
        pass


@pytest.fixture
def fake_server() -> Iterator[str]:
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), _Proxyish)
    t = threading.Thread(target=httpd.serve_forever, daemon=True)
    t.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()
    httpd.server_close()


def test_answers_that_are_not_the_api(fake_server: str) -> None:
    c = TerrainClient(fake_server, timeout=5)
    with pytest.raises(tc.TerrainError) as info:
        c.terrains()
    assert (info.value.code, info.value.status) == ("http_502", 502)
    assert "Bad Gateway" in info.value.message
    with pytest.raises(tc.ProtocolError):
        c.terrain("garbled")
    with pytest.raises(tc.ProtocolError):
        c.heights("demo", [[0, 0], [1, 1]])
    # a path prefix (a server behind a reverse proxy) is kept
    assert TerrainClient(fake_server + "/prefix/", timeout=5).terrains() == []


class _Scripted(http.server.BaseHTTPRequestHandler):
    """Answers every request with ``self.server.answer(method, path, body)``: (status, type, body)."""

    protocol_version = "HTTP/1.1"  # keep-alive, as terrain-server

    def do_GET(self) -> None:  # noqa: N802
        self._answer(b"")

    def do_POST(self) -> None:  # noqa: N802
        self._answer(self.rfile.read(int(self.headers.get("Content-Length", 0))))

    def _answer(self, body: bytes) -> None:
        status, ctype, out = self.server.answer(self.command, self.path, body)  # type: ignore[attr-defined]
        self.send_response(status)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(out)))
        self.end_headers()
        self.wfile.write(out)

    def log_message(self, *args) -> None:
        pass


@pytest.fixture
def scripted() -> Iterator:
    """scripted(answer): the URL of a local server whose answers are answer(method, path, body)."""
    servers = []

    def start(answer) -> str:
        httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), _Scripted)
        httpd.daemon_threads = True
        httpd.answer = answer  # type: ignore[attr-defined]
        threading.Thread(target=httpd.serve_forever, args=(0.05,), daemon=True).start()
        servers.append(httpd)
        return f"http://127.0.0.1:{httpd.server_address[1]}"

    yield start
    for httpd in servers:
        httpd.shutdown()
        httpd.server_close()


CALLS = {
    "terrains": lambda c: c.terrains(),
    "height": lambda c: c.height("demo", 0, 0),
    "height_at": lambda c: c.height_at("demo", lat=0, lon=0),
    "heights_lat_lon": lambda c: c.heights("demo", [(0, 0)], lat_lon=True),
    "place": lambda c: c.place("demo", [{"x": 0, "z": 0}]),
    "raycast": lambda c: c.raycast("demo", [{"origin": [0, 1, 0], "direction": [0, -1, 0]}]),
    "profile": lambda c: c.profile("demo", [[0, 0], [1, 0]], samples=2),
    "terrain": lambda c: c.terrain("demo"),
}
FIELDS = {"terrains": "terrains", "height": "height", "height_at": "height", "heights_lat_lon": "heights",
          "place": "placements", "raycast": "hits", "profile": "samples"}


@pytest.mark.parametrize("body", [b"{}", b'{"%s": null}', b'{"%s": "12"}', b"[]", b"null"])
@pytest.mark.parametrize("call", sorted(CALLS))
def test_a_missing_or_mistyped_field_is_a_protocol_error(scripted, call: str, body: bytes) -> None:
    field = FIELDS.get(call)
    if call == "terrain" and body.startswith(b"{"):
        pytest.skip("any object is a terrain's metadata")
    answer = body.replace(b"%s", (field or "").encode())
    c = TerrainClient(scripted(lambda m, p, b: (200, "application/json", answer)), timeout=5, retries=0)
    with pytest.raises(tc.ProtocolError) as info:
        CALLS[call](c)
    if field and body.startswith(b"{"):
        assert f'"{field}"' in str(info.value)
    c.close()


def test_lat_lon_heights_must_be_numbers_or_null(scripted) -> None:
    c = TerrainClient(scripted(lambda m, p, b: (200, "application/json", b'{"heights": ["x", 1]}')), timeout=5)
    with pytest.raises(tc.ProtocolError, match='"heights"'):
        c.heights("demo", [(0, 0), (1, 1)], lat_lon=True)
    c.close()


@pytest.mark.parametrize("ctype, ok", [
    ("application/octet-stream", True), ("Application/Octet-Stream; charset=binary", True),
    ("application/json", False), ("text/plain", False), ("", False)])
def test_binary_heights_need_octet_stream(scripted, ctype: str, ok: bool) -> None:
    # two points: a 16-byte JSON body is exactly what two float64 heights would take
    body = b'{"heights":[1]} ' if not ok else struct.pack("<2d", 1.5, -2.0)
    c = TerrainClient(scripted(lambda m, p, b: (200, ctype, body)), timeout=5)
    if ok:
        np.testing.assert_array_equal(c.heights("demo", [[0, 0], [1, 1]]), [1.5, -2.0])
    else:
        with pytest.raises(tc.ProtocolError, match="octet-stream"):
            c.heights("demo", [[0, 0], [1, 1]])
    c.close()


def _behind_a_proxy(limit: int):
    """A proxy in front of a server: its own HTML 413 for bodies over ``limit`` bytes."""
    def answer(method: str, path: str, body: bytes):
        if len(body) > limit:
            return 413, "text/html", b"<html><center><h1>413 Request Entity Too Large</h1></center></html>"
        if path.endswith("/heights"):  # the height of (x, z) is x + z
            pts = np.frombuffer(body, dtype="<f8").reshape(-1, 2)
            return 200, "application/octet-stream", pts.sum(axis=1).astype("<f8").tobytes()
        objects = json.loads(body)["objects"]
        return 200, "application/json", json.dumps({"placements": [{"id": o["id"], "ok": True} for o in objects]}).encode()
    return answer


def test_a_proxys_413_splits_the_batch(scripted, counting) -> None:
    url = scripted(_behind_a_proxy(16_000))  # 1000 points of binary heights
    c = counting(url, timeout=5, retries=0)
    pts = np.column_stack([np.arange(2500.0), np.arange(2500.0) * 0.5])
    np.testing.assert_array_equal(c.heights("demo", pts), pts.sum(axis=1))
    # halved from the batch actually sent (2500), not from the 250,000 cap
    assert [(s, n // 16) for _, _, s, n in c.log] == [(413, 2500), (413, 1250)] + [(200, 625)] * 4
    assert c.max_points == 625
    c = counting(url, timeout=5, retries=0)
    objs = [{"id": i, "x": float(i), "z": 0.0} for i in range(3000)]
    assert [p["id"] for p in c.place("demo", objs)] == list(range(3000))
    assert [s for _, _, s, _ in c.log][:2] == [413, 413] and c.log[-1][2] == 200
    # one object past the proxy's limit cannot be split: the 413 is raised
    with pytest.raises(tc.BodyTooLarge) as info:
        c.place("demo", [{"id": "x" * 20_000, "x": 0, "z": 0}])
    assert (info.value.code, info.value.status) == ("http_413", 413)
    assert "Request Entity Too Large" in info.value.message


def test_threads_share_one_client(server, demo_meta: dict) -> None:
    c = TerrainClient(server.url, timeout=10)
    b = demo_meta["bounds"]
    rng = np.random.default_rng(11)
    pts = np.column_stack([rng.uniform(b["min_x"], b["max_x"], 4000), rng.uniform(b["min_z"], b["max_z"], 4000)])
    want = c.heights("demo", pts)
    singles = {i: c.height("demo", *pts[i]) for i in range(0, 4000, 400)}
    errors: list = []

    def work(k: int) -> None:
        try:
            for r in range(15):
                lo = (k * 15 + r) * 37 % 3000
                np.testing.assert_array_equal(c.heights("demo", pts[lo:lo + 1000]), want[lo:lo + 1000])
                i = (k * 400 + r * 400) % 4000
                assert c.height("demo", *pts[i]) == singles[i]
                assert c.place("demo", [{"id": k, "x": pts[i][0], "z": pts[i][1]}])[0]["id"] == k
        except BaseException as e:  # noqa: BLE001
            errors.append(e)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    assert not errors, errors[0]
    assert len(c._all) == 1  # one connection per thread, closed when it ends: the main thread's
    c.close()
    assert len(c._all) == 0
    assert c.height("demo", *pts[0]) == singles[0]  # usable after close: reconnects
    c.close()


def test_connections_of_ended_threads_are_closed(server) -> None:
    c = TerrainClient(server.url, timeout=10)
    h = c.height("demo", 0, 0)
    start = threading.Barrier(50)
    got: list = []
    socks: list = []

    def work() -> None:
        start.wait(30)  # all 50 alive at once: each opens its own connection
        got.append(c.height("demo", 0, 0))
        socks.append(c._local.conn.http.sock)

    threads = [threading.Thread(target=work) for _ in range(50)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    assert got == [h] * 50
    assert len(c._all) == 1  # the ended threads' connections are closed: only the main thread's
    assert len(set(map(id, socks))) == 50 and all(s.fileno() == -1 for s in socks)
    assert next(iter(c._all)).http.sock is not None
    assert c.height("demo", 0, 0) == h
    c.close()


def test_context_manager(server) -> None:
    with TerrainClient(server.url) as c:
        assert c.terrains()
    assert "TerrainClient(" in repr(c)
