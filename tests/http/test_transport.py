"""Connections: keep-alive reuse, concurrent clients, a stalled client."""
from __future__ import annotations

import http.client
import random
import socket
import threading
import time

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
    monkeypatch.setattr(tl, "MAX_IDLE_REUSE_S", 0.3)

    def accepted(session):
        text = session.get(main_server.url + "/metrics", timeout=(5, 10)).text
        return int(next(line.split()[-1] for line in text.splitlines()
                        if line.startswith("terrain_connections_accepted_total ")))

    with tl.KeepAliveSession() as s:
        first = accepted(s)
        assert accepted(s) == first  # reused
        time.sleep(0.5)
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
    server = fresh_server("--read-timeout-s", "1", "--no-access-log", terrains["rand"].manifest_path)
    stalled = socket.create_connection((server.host, server.port), timeout=10)
    try:
        stalled.sendall(b"GET /v1/terrains/rand/hei")  # half a request line, then nothing
        start = time.monotonic()
        # Other clients are served meanwhile, promptly.
        with requests.Session() as s:
            for _ in range(20):
                r = s.get(server.url + "/v1/terrains/rand/height", params={"x": 0, "z": 0}, timeout=(2, 2))
                assert r.status_code == 200
        assert time.monotonic() - start < 1.0 + 2.0
        # The server closes the stalled connection after about the read timeout.
        stalled.settimeout(6)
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
        assert waited < 5, f"stalled connection still open after {waited:.1f}s"
        assert waited >= 0.5, f"dropped after {waited:.2f}s, before --read-timeout-s 1"
        # Whatever it sent before closing (if anything) is an HTTP answer, not a 200.
        assert data == b"" or (data.startswith(b"HTTP/1.1 4") and b'"error"' in data), data[:200]
        # The server is still fine.
        assert requests.get(server.url + "/healthz", timeout=(2, 2)).status_code == 200
    finally:
        stalled.close()
