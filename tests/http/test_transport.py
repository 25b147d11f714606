"""Connections: keep-alive reuse, concurrent clients, a stalled client."""
from __future__ import annotations

import gzip
import http.client
import random
import socket
import threading
import time

import pytest
import requests

import terrain_testlib as tl


def test_keep_alive_one_connection(main_server, terrains):
    """1000 sequential requests over one TCP connection (same local port throughout)."""
    g = terrains["rand"]
    conn = http.client.HTTPConnection(main_server.host, main_server.port, timeout=10)
    try:
        local = None
        start = time.monotonic()
        for i in range(1000):
            x = -40 + (i % 80)
            conn.request("GET", f"/v1/terrains/rand/height?x={x}&z=1.5")
            r = conn.getresponse()
            body = r.read()
            assert r.status == 200, body
            assert r.getheader("Connection", "").lower() != "close"
            name = conn.sock.getsockname()
            local = local or name
            assert name == local, f"request {i} went over a new connection"
            if i % 97 == 0:
                import json
                assert json.loads(body)["height"] == g.height(float(x), 1.5)
        assert time.monotonic() - start < 20
    finally:
        conn.close()


def test_keep_alive_session_is_fast(api, terrains):
    session = requests.Session()
    start = time.monotonic()
    for i in range(1000):
        r = session.get(api.url + "/v1/terrains/adtri/height", params={"x": (i % 160) / 10 - 8, "z": 0.25},
                        timeout=(5, 10))
        assert r.status_code == 200
    elapsed = time.monotonic() - start
    session.close()
    # ~1 ms a request on a loaded 2-core box; a reconnect or 40 ms Nagle stall per request would be far slower.
    assert elapsed < 15, f"1000 keep-alive requests took {elapsed:.1f}s"


def test_keep_alive_session_reconnects_only_after_idle(main_server, monkeypatch):
    """The fixtures' KeepAliveSession reuses a busy connection and replaces an idle one, so a
    session-wide fixture never sends on a connection the server is closing for idleness."""
    # 1 s: far more than two back-to-back requests take on a loaded machine, and the 1.5 s
    # sleep is well past it yet well inside the server's own 5 s keep-alive (so the new
    # connection below is the session's doing, not the server closing the old one).
    monkeypatch.setattr(tl, "MAX_IDLE_REUSE_S", 1.0)

    def accepted(session):
        text = session.get(main_server.url + "/metrics", timeout=(5, 10)).text
        return int(next(line.split()[-1] for line in text.splitlines()
                        if line.startswith("terrain_connections_accepted_total ")))

    with tl.KeepAliveSession() as s:
        first = accepted(s)
        assert accepted(s) == first  # reused
        time.sleep(1.5)
        assert accepted(s) == first + 1  # idle past the limit: a new connection


def test_concurrent_clients(api, terrains):
    threads, per_thread = 8, 200
    errors = []
    names = ["rand", "tiled", "adtri", "alt"]

    def client(k):
        rng = random.Random(k)
        s = requests.Session()
        try:
            for i in range(per_thread):
                name = names[(k + i) % len(names)]
                g = terrains[name]
                if i % 4 == 3:
                    pts = tl.random_points(g, 50, rng, margin_cells=0.3)
                    r = s.post(f"{api.url}/v1/terrains/{name}/heights", data=tl.pack_points(pts),
                               headers={"Content-Type": "application/octet-stream"}, timeout=(5, 30))
                    hs = tl.unpack_heights(r.content) if r.status_code == 200 else []
                    if r.status_code != 200 or not all(tl.same_height(h, g.height(*p)) for p, h in zip(pts, hs)):
                        errors.append((name, r.status_code, "batch mismatch"))
                else:
                    x, z = tl.random_points(g, 1, rng)[0]
                    r = s.get(f"{api.url}/v1/terrains/{name}/height", params={"x": repr(x), "z": repr(z)},
                              timeout=(5, 30))
                    if r.status_code != 200 or r.json()["height"] != g.height(x, z):
                        errors.append((name, x, z, r.status_code, r.text[:100]))
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(repr(e))
        finally:
            s.close()

    ts = [threading.Thread(target=client, args=(k,)) for k in range(threads)]
    start = time.monotonic()
    for t in ts:
        t.start()
    for t in ts:
        t.join(timeout=60)
    assert not any(t.is_alive() for t in ts), "a client thread hung"
    assert not errors, errors[:5]
    assert time.monotonic() - start < 60


def test_stalled_client_is_dropped_and_others_served(fresh_server, terrains):
    # A read timeout long next to 20 quick requests: were they held up by the stalled client,
    # they would take about that long; it is dropped after it, not long before.
    read_timeout = 4.0
    server = fresh_server("--read-timeout-s", int(read_timeout), "--no-access-log", terrains["rand"].manifest_path)
    stalled = socket.create_connection((server.host, server.port), timeout=10)
    try:
        stalled.sendall(b"GET /v1/terrains/rand/hei")  # half a request line, then nothing
        start = time.monotonic()
        # Other clients are served meanwhile, promptly.
        with requests.Session() as s:
            for _ in range(20):
                r = s.get(server.url + "/v1/terrains/rand/height", params={"x": 0, "z": 0},
                          timeout=(read_timeout, read_timeout))
                assert r.status_code == 200
        served = time.monotonic() - start
        assert served < read_timeout / 2, f"others were served only after {served:.1f} s"
        # The server closes the stalled connection after the read timeout.
        stalled.settimeout(5 * read_timeout)
        data = b""
        try:
            while True:
                chunk = stalled.recv(4096)
                if not chunk:
                    break
                data += chunk
        except ConnectionResetError:
            pass
        waited = time.monotonic() - start
        assert waited < 5 * read_timeout, f"stalled connection still open after {waited:.1f}s"
        assert waited >= read_timeout / 2, f"dropped after {waited:.2f}s, before --read-timeout-s {read_timeout:g}"
        # Whatever it sent before closing (if anything) is an HTTP answer, not a 200.
        assert data == b"" or (data.startswith(b"HTTP/1.1 4") and b'"error"' in data), data[:200]
        # The server is still fine.
        assert requests.get(server.url + "/healthz", timeout=(2, 2)).status_code == 200
    finally:
        stalled.close()


def exchange(server, raw: bytes, wait=4.0):
    """Sends `raw` on a keep-alive connection (no Connection: close) and reads
    until the server closes it; returns (bytes read, seconds until closed or
    None if it stayed open for `wait`)."""
    with socket.create_connection((server.host, server.port), timeout=wait) as s:
        s.sendall(raw)
        data, start = b"", time.monotonic()
        try:
            while True:
                chunk = s.recv(65536)
                if not chunk:
                    return data, time.monotonic() - start
                data += chunk
        except socket.timeout:
            return data, None
        except ConnectionResetError:
            return data, time.monotonic() - start


# Closed because of the request, not by the 5 s keep-alive idle limit: well under that limit,
# with room for a loaded machine.
CLOSED_AT_ONCE_S = 3.5

BODY = b'{"points": [[0, 0]]}'
HEIGHTS = b"POST /v1/terrains/rand/heights HTTP/1.1\r\nHost: t\r\nContent-Type: application/json\r\n"
AMBIGUOUS_FRAMING = {
    "Content-Length and Transfer-Encoding": HEIGHTS + b"Content-Length: 4\r\nTransfer-Encoding: chunked\r\n\r\n"
                                            + b"%x\r\n%s\r\n0\r\n\r\n" % (len(BODY), BODY),
    "Transfer-Encoding other than chunked": HEIGHTS + b"Transfer-Encoding: gzip, chunked\r\n\r\n"
                                            + b"%x\r\n%s\r\n0\r\n\r\n" % (len(BODY), BODY),
    "two Transfer-Encodings": HEIGHTS + b"Transfer-Encoding: chunked\r\nTransfer-Encoding: chunked\r\n\r\n"
                              + b"%x\r\n%s\r\n0\r\n\r\n" % (len(BODY), BODY),
    "Content-Length with a sign": HEIGHTS + b"Content-Length: +%d\r\n\r\n%s" % (len(BODY), BODY),
    "Content-Length with trailing text": HEIGHTS + b"Content-Length: %dx\r\n\r\n%s" % (len(BODY), BODY),
    "two different Content-Lengths": HEIGHTS + b"Content-Length: %d\r\nContent-Length: 4\r\n\r\n%s" % (len(BODY), BODY),
}


@pytest.mark.parametrize("name", list(AMBIGUOUS_FRAMING))
def test_ambiguous_framing_is_refused_and_the_connection_closed(main_server, name):
    """Where httplib and a proxy in front could disagree on where a request
    ends (RFC 9112 sections 6.1, 6.3), the server answers 400 and closes, so
    no leftover bytes are read as another request."""
    data, closed_after = exchange(main_server, AMBIGUOUS_FRAMING[name])
    head, _, body = data.partition(b"\r\n\r\n")
    assert head.startswith(b"HTTP/1.1 400 "), (name, data[:300])
    assert b'"invalid_parameter"' in body, (name, body)
    assert data.count(b"HTTP/1.1 ") == 1, (name, data)
    assert closed_after is not None and closed_after < CLOSED_AT_ONCE_S, (name, closed_after)


def test_agreeing_duplicate_content_lengths_and_chunked_alone_are_served(main_server):
    for raw in [HEIGHTS + b"Content-Length: %d\r\nContent-Length: %d\r\nConnection: close\r\n\r\n%s"
                % (len(BODY), len(BODY), BODY),
                HEIGHTS + b"Transfer-Encoding: Chunked\r\nConnection: close\r\n\r\n%x\r\n%s\r\n0\r\n\r\n"
                % (len(BODY), BODY)]:
        data, _ = exchange(main_server, raw)
        assert data.startswith(b"HTTP/1.1 200 "), data[:300]
        assert b'{"heights":[' in data


def test_a_body_no_route_reads_closes_the_connection(main_server):
    """A GET with a body is answered; its body, which could hold a second
    request, is never read as one: the connection closes after the answer
    (before, it sat until the keep-alive timeout)."""
    inner = b"GET /v1/terrains HTTP/1.1\r\nHost: t\r\n\r\n"
    data, closed_after = exchange(main_server, b"GET /healthz HTTP/1.1\r\nHost: t\r\nContent-Length: %d\r\n\r\n%s"
                                  % (len(inner), inner))
    assert data.startswith(b"HTTP/1.1 200 ") and data.count(b"HTTP/1.1 ") == 1, data[:300]
    assert b"connection: close" in data.lower()
    assert closed_after is not None and closed_after < CLOSED_AT_ONCE_S, closed_after


def test_pri_with_a_chunked_body_is_answered_without_reading_it(main_server):
    """PRI (the HTTP/2 preface method) has no route. httplib would read its
    body itself, chunked ones without any limit: now it is answered at once,
    with the body still arriving, and the connection closed."""
    with socket.create_connection((main_server.host, main_server.port), timeout=5) as s:
        s.sendall(b"PRI / HTTP/1.1\r\nHost: t\r\nTransfer-Encoding: chunked\r\n\r\n" + b"10000\r\n" + b"a" * 65536)
        start = time.monotonic()
        data = b""
        try:
            while b"\r\n\r\n" not in data:
                chunk = s.recv(65536)
                if not chunk:
                    break
                data += chunk
        except ConnectionResetError:
            pass
        assert time.monotonic() - start < 2
    assert data.startswith(b"HTTP/1.1 4"), data[:300]
    assert b"connection: close" in data.lower()


def test_compressed_request_bodies_are_refused_and_identity_is_served(main_server):
    """httplib would inflate a gzip body before the guard sees a byte: the body
    rate would count inflated bytes (compressed zeros trickled in would earn an
    hour a worker), and 64 KB on the wire could cost 64 MB of work. Refused
    with 415 and closed; `identity` is no encoding and is served."""
    packed = gzip.compress(BODY)
    raw = HEIGHTS + b"Content-Encoding: gzip\r\nContent-Length: %d\r\n\r\n%s" % (len(packed), packed)
    data, closed_after = exchange(main_server, raw)
    head, _, body = data.partition(b"\r\n\r\n")
    assert head.startswith(b"HTTP/1.1 415 "), data[:300]
    assert b'"unsupported_media_type"' in body and b"gzip" in body, body
    assert closed_after is not None and closed_after < CLOSED_AT_ONCE_S, closed_after
    data, _ = exchange(main_server, HEIGHTS + b"Content-Encoding: Identity\r\nContent-Length: %d\r\nConnection: close"
                       b"\r\n\r\n%s" % (len(BODY), BODY))
    assert data.startswith(b"HTTP/1.1 200 ") and b'{"heights":[' in data, data[:300]
