"""Slow and abusive clients against a real server with few workers and short
timeouts: slowloris headers, silent connections, clients that never read their
answer, idle keep-alive clients at stop. In each case the server keeps serving
others within its timeouts and takes its workers back."""
from __future__ import annotations

import random
import signal
import socket
import threading
import time

import requests

import terrain_testlib as tl


def healthz_ok(server, timeout=4.0):
    """One fresh-connection request; returns its latency (asserts a 200)."""
    start = time.monotonic()
    r = requests.get(server.url + "/healthz", timeout=(timeout, timeout), headers={"Connection": "close"})
    assert r.status_code == 200
    return time.monotonic() - start


def closed_by_server(sock, within):
    """True if the server closes `sock` (EOF or reset) within `within` seconds."""
    sock.settimeout(within)
    try:
        while True:
            chunk = sock.recv(65536)
            if not chunk:
                return True
    except (ConnectionResetError, BrokenPipeError):
        return True
    except socket.timeout:
        return False


def trickle(sock, seconds, done=lambda: False):
    """Sends a body byte every 0.25 s for up to `seconds`, or until done();
    True if the server cut the connection meanwhile."""
    start = time.monotonic()
    while time.monotonic() - start < seconds:
        try:
            sock.send(b" ")
        except OSError:
            return True
        time.sleep(0.25)
        if done():
            return False
    return False


def requests_in_progress(server):
    """The terrain_requests_in_progress gauge, read on a new connection (so it counts 1 itself)."""
    text = requests.get(server.url + "/metrics", timeout=5, headers={"Connection": "close"}).text
    return int(next(line.split()[-1] for line in text.splitlines()
                    if line.startswith("terrain_requests_in_progress ")))


def requests_in_progress_settles_at(server, want, within=5.0):
    deadline = time.monotonic() + within
    while (got := requests_in_progress(server)) != want and time.monotonic() < deadline:
        time.sleep(0.05)
    return got


def closed_count(metrics_text, reason):
    """terrain_connections_closed_total{reason=...} in a /metrics answer."""
    prefix = f'terrain_connections_closed_total{{reason="{reason}"}} '
    return int(next(line[len(prefix):] for line in metrics_text.splitlines() if line.startswith(prefix)))


def wait_accepted(server, n, base, within=20.0):
    """Polls until the server has accepted `n` connections opened by the caller since `base`
    (terrain_connections_accepted_total read before opening them, that read included). Every
    poll is a new connection the counter also counts, so the polls are subtracted."""
    name = "terrain_connections_accepted_total"
    deadline, polls = time.monotonic() + within, 0
    while True:
        polls += 1
        got = int(tl.metric_value(server, name)) - base - polls
        if got >= n:
            return got
        assert time.monotonic() < deadline, f"only {got} of {n} connections accepted after {within} s"
        time.sleep(0.02)


def test_slowloris_headers_are_cut_and_others_served(fresh_server, terrains):
    # 2 workers, 4 slowloris clients trickling for up to trickle_s: without a header deadline
    # the workers would be theirs that long. The deadline (--read-timeout-s 2) frees a worker
    # 2 s after it took a slowloris, so the queued ones get theirs and are cut 2 s later.
    trickle_s = 90.0
    server = fresh_server("--threads", "2", "--read-timeout-s", "2", "--no-access-log",
                          terrains["rand"].manifest_path)
    base = int(tl.metric_value(server, "terrain_connections_accepted_total"))
    socks = [socket.create_connection((server.host, server.port), timeout=5) for _ in range(4)]
    # All four accepted (in the waiting room: silent so far, no worker yet) before any sends.
    wait_accepted(server, 4, base)
    stop = threading.Event()
    first_bytes = [threading.Event() for _ in socks]

    def trickle(k, s):
        s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Slow: ")
        first_bytes[k].set()
        start = time.monotonic()
        while not stop.is_set() and time.monotonic() - start < trickle_s:
            try:
                s.send(b"a")  # one byte every 0.25 s: each read is well inside the 2 s timeout
            except OSError:
                return
            time.sleep(0.25)

    threads = [threading.Thread(target=trickle, args=(k, s)) for k, s in enumerate(socks)]
    for t in threads:
        t.start()
    try:
        assert all(e.wait(20) for e in first_bytes)
        # Their first bytes are in the server's sockets before this connection is opened, so the
        # waiting room hands the four to the workers first (FIFO): this request is served only
        # once the header deadline has cut three of them (two on the workers, then one of the
        # two queued before it). Without the deadline it would wait for the whole trickle.
        metrics = requests.get(server.url + "/metrics", headers={"Connection": "close"},
                               timeout=(5, trickle_s / 2)).text
        assert closed_count(metrics, "slow_headers") >= 3, metrics[-1500:]
        assert closed_count(metrics, "silent") == 0, metrics[-1500:]
        # Others are served.
        for _ in range(5):
            healthz_ok(server, timeout=trickle_s / 4)
        # Every slowloris connection is closed by the server, 2 s after it got a worker.
        for s in socks:
            assert closed_by_server(s, trickle_s / 4), "a slowloris connection is still open"
    finally:
        stop.set()
        for t in threads:
            t.join(timeout=10)
        for s in socks:
            s.close()
    metrics = requests.get(server.url + "/metrics", timeout=10).text
    assert closed_count(metrics, "slow_headers") == 4, metrics[-1500:]
    healthz_ok(server, timeout=10.0)


def test_slow_body_is_cut_and_others_served(fresh_server, terrains):
    # Complete headers, then the body a byte every 0.25 s: far below 16 KiB/s. Each byte comes
    # well inside the 2 s read timeout, so only the body rate (after the 2 s grace) can cut it;
    # the trickle would go on for 60 s.
    server = fresh_server("--threads", "1", "--read-timeout-s", "2", "--no-access-log",
                          terrains["rand"].manifest_path)
    slow = socket.create_connection((server.host, server.port), timeout=5)
    try:
        slow.sendall(f"POST /v1/terrains/rand/heights HTTP/1.1\r\nHost: {server.hostport}\r\n"
                     "Content-Type: application/json\r\nContent-Length: 1000\r\n\r\n".encode())
        start = time.monotonic()
        cut = trickle(slow, 60)
        assert cut or closed_by_server(slow, 3.0), "the slow body's connection is still open"
        took = time.monotonic() - start
        assert took < 30, f"cut only after {took:.1f} s of a 60 s trickle"
        # The only worker serves others again.
        healthz_ok(server, timeout=10.0)
        metrics = requests.get(server.url + "/metrics", timeout=5).text
        assert 'terrain_connections_closed_total{reason="slow_body"} 1' in metrics
    finally:
        slow.close()


def test_silent_connections_hold_no_worker_and_are_closed(fresh_server, terrains):
    # If the silent connections held the 2 workers, the first request below would wait for
    # the read timeout (6 s) to free one: the 20 requests must take less than half of that.
    read_timeout = 6.0
    server = fresh_server("--threads", "2", "--read-timeout-s", int(read_timeout), "--no-access-log",
                          terrains["rand"].manifest_path)
    base = int(tl.metric_value(server, "terrain_connections_accepted_total"))
    silent = [socket.create_connection((server.host, server.port), timeout=5) for _ in range(150)]
    try:
        # All 150 accepted (each would be a worker's, were it not for the waiting room).
        wait_accepted(server, 150, base)
        start = time.monotonic()
        with requests.Session() as s:
            for _ in range(20):
                r = s.get(server.url + "/v1/terrains/rand/height", params={"x": 1, "z": 1},
                          timeout=(read_timeout, read_timeout))
                assert r.status_code == 200
        took = time.monotonic() - start
        assert took < read_timeout / 2, f"silent connections delayed other clients ({took:.1f} s)"
        # The server closes them after the read timeout.
        t0 = time.monotonic()
        assert all(closed_by_server(s, 5 * read_timeout) for s in silent), "a silent connection is still open"
        assert time.monotonic() - t0 < 5 * read_timeout
        metrics = requests.get(server.url + "/metrics", timeout=5).text
        assert "terrain_connections_closed_total{reason=\"silent\"} 150" in metrics, metrics[-1500:]
    finally:
        for s in silent:
            s.close()


def test_client_that_stops_reading_is_dropped(fresh_server, terrains):
    g = terrains["rand"]
    server = fresh_server("--threads", "1", "--write-timeout-s", "1", "--no-access-log", g.manifest_path)
    # An 8 MB answer: more than the kernel's socket buffers hold (the send
    # buffer alone grows to 4 MB), so the worker blocks writing it.
    points = tl.random_points(g, 1000, random.Random(7)) * 1000
    body = tl.pack_points(points)
    greedy = socket.create_connection((server.host, server.port), timeout=10)
    greedy.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    try:
        head = (f"POST /v1/terrains/rand/heights HTTP/1.1\r\nHost: {server.hostport}\r\n"
                "Content-Type: application/octet-stream\r\n"
                f"Content-Length: {len(body)}\r\n\r\n").encode()
        greedy.sendall(head + body)
        time.sleep(0.5)  # the one worker is now blocked writing to a client that reads nothing
        # The only worker comes back after the 1 s write timeout. It can only
        # be free if it gave up on the greedy client: 8 MB cannot fit in a
        # 4 MB send buffer plus the client's 8 KB receive window.
        assert healthz_ok(server, timeout=5.0) < 4.0
        # The dropped request, whose answer was never written, is not left counted.
        assert requests_in_progress_settles_at(server, 1) == 1
    finally:
        greedy.close()


def test_stop_does_not_wait_for_idle_keep_alive_clients(fresh_server, terrains):
    # The keep-alive wait is 5 s (http_server.h keep_alive_timeout_s, no flag); stopping closes
    # idle connections at once. A stop that waited for them would take what is left of those
    # 5 s after the last answer: the stop must take less than half of that.
    keep_alive_s = 5.0
    server = fresh_server("--no-access-log", terrains["rand"].manifest_path)
    sessions = [requests.Session() for _ in range(3)]
    try:
        for s in sessions:
            assert s.get(server.url + "/healthz", timeout=(5, 5)).status_code == 200
        last_answer = time.monotonic()
        # Every answer written (the gauge counts only the /metrics request reading it): the
        # three connections are idle keep-alive ones now, not requests in flight.
        assert requests_in_progress_settles_at(server, 1) == 1
        start = time.monotonic()
        server.send_signal(signal.SIGTERM)
        assert server.wait(timeout=10) == 0
        took = time.monotonic() - start
        left = keep_alive_s - (start - last_answer)
        assert left > 2.0, f"the keep-alive connections were idle {start - last_answer:.1f} s before the stop"
        assert took < left / 2, f"stop took {took:.1f}s with idle keep-alive clients ({left:.1f} s of keep-alive left)"
    finally:
        for s in sessions:
            s.close()


def test_requests_in_progress_counts_requests_not_connections(fresh_server, terrains):
    """terrain_requests_in_progress (what a large batch checks before it spreads over the cores)
    counts a request from its headers to its answer, and forgets one whose client went away."""
    server = fresh_server("--no-access-log", terrains["rand"].manifest_path)
    in_progress = lambda: requests_in_progress(server)  # noqa: E731
    settles_at = lambda want: requests_in_progress_settles_at(server, want)  # noqa: E731

    assert in_progress() == 1  # the metrics request itself
    head = (f"POST /v1/terrains/rand/heights HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            f"Content-Length: 1000\r\n\r\n").encode()
    uploading = socket.create_connection((server.host, server.port), timeout=5)
    idle = socket.create_connection((server.host, server.port), timeout=5)
    try:
        uploading.sendall(head + b'{"points": [[0, 0]')  # the rest of the body never comes
        assert settles_at(2) == 2
        # An answered keep-alive request no longer counts while its connection waits.
        idle.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
        assert idle.recv(4096).startswith(b"HTTP/1.1 200")
        assert settles_at(2) == 2
        uploading.close()  # gone mid-body: its request ends with the connection
        assert settles_at(1) == 1
        # A request that cannot be parsed is answered and closed; it is not left counted.
        idle.sendall(b"GET /healthz HTTP/1.1 junk\r\n\r\n")
        assert closed_by_server(idle, 5.0)
        assert settles_at(1) == 1
    finally:
        uploading.close()
        idle.close()


def test_body_past_the_limit_sent_slowly_gets_413_not_a_cut(fresh_server, terrains):
    """A Content-Length past --max-body-mb is drained by httplib itself, without
    telling the guard: it used to be cut as a slow body once the read timeout's
    grace ended, so a client on a slow link saw its connection reset instead of
    the 413. Now the drain has the body rate's time for the declared length."""
    server = fresh_server("--max-body-mb", "1", "--read-timeout-s", "1", "--no-access-log",
                          terrains["rand"].manifest_path)
    length = (1 << 20) + (512 << 10)  # 1.5 MiB: past the limit, within the drain cap
    with socket.create_connection((server.host, server.port), timeout=10) as s:
        s.sendall(f"POST /v1/terrains/rand/heights HTTP/1.1\r\nHost: {server.hostport}\r\n"
                  f"Content-Type: application/json\r\nContent-Length: {length}\r\n\r\n".encode())
        start, sent, step = time.monotonic(), 0, 64 << 10
        while sent < length:  # about 600 KB/s: 2.5 s for it all, past the 1 s grace
            s.sendall(b" " * min(step, length - sent))
            sent += min(step, length - sent)
            time.sleep(0.1)
        assert time.monotonic() - start > 1.5
        data = b""
        while b"\r\n\r\n" not in data:
            chunk = s.recv(65536)
            assert chunk, f"closed without an answer after {sent} bytes"
            data += chunk
    assert data.startswith(b"HTTP/1.1 413 "), data[:200]
    metrics = requests.get(server.url + "/metrics", timeout=5).text
    assert 'terrain_connections_closed_total{reason="slow_body"} 0' in metrics


def test_body_past_the_limit_trickled_in_is_cut_as_slow(fresh_server, terrains):
    """The drain of a body past the limit keeps the body rate: a client that
    declares 1.5 MiB against a 1 MiB limit and sends a byte every 0.25 s is cut
    after the 1 s grace, as any slow body is. (A first fix gave the drain the
    declared length's allowance up front, about 97 s here: a worker held for
    next to no bandwidth.)"""
    server = fresh_server("--max-body-mb", "1", "--read-timeout-s", "1", "--no-access-log",
                          terrains["rand"].manifest_path)
    with socket.create_connection((server.host, server.port), timeout=10) as s:
        s.sendall(f"POST /v1/terrains/rand/heights HTTP/1.1\r\nHost: {server.hostport}\r\n"
                  f"Content-Type: application/json\r\nContent-Length: {(1 << 20) + (512 << 10)}\r\n\r\n".encode())
        start = time.monotonic()
        cut = trickle(s, 6)
        assert cut or closed_by_server(s, 1.0), "the trickled drain was not cut"
        assert time.monotonic() - start < 6
    metrics = requests.get(server.url + "/metrics", timeout=5).text
    assert 'terrain_connections_closed_total{reason="slow_body"} 1' in metrics
