"""The bad-input matrix of issue 8 over real HTTP: every case gets the spec's
status and error code (API.md section 4), never a 5xx, a hang or a dropped
connection; then the whole matrix again, many times, with the server's
resident memory checked flat."""
from __future__ import annotations

import json
import os
import socket
import time
from dataclasses import dataclass, field

import pytest

import terrain_testlib as tl

MAX_POINTS = 1000
MAX_BODY_MB = 1
JSON_CT = "application/json; charset=utf-8"


@dataclass
class Case:
    name: str
    method: str
    path: str
    body: bytes = b""
    headers: dict = field(default_factory=dict)
    status: int = 400
    code: str | None = None  # None: a compat route with its own error form (JSON, status only)
    chunked: bool = False
    # For a success: checks the answer's body, called as expect(body_bytes, oracle) where
    # oracle(x, z) is the rand terrain's height from terrain_testlib (None: no height).
    expect: object = None


def json_case(name, route, body, status=400, code=None, ctype="application/json", expect=None):
    data = body if isinstance(body, bytes) else body.encode()
    return Case(name, "POST", f"/v1/terrains/rand/{route}", data, {"Content-Type": ctype}, status, code,
                expect=expect)


def expect_json(want):
    """expect= for a JSON answer equal to want(oracle)."""
    def check_body(body, oracle):
        got = json.loads(body.decode("utf-8"))
        assert got == want(oracle), (got, want(oracle))
    return check_body


def expect_binary_heights(want):
    """expect= for a binary heights answer: float64s equal to want(oracle), None for NaN."""
    def check_body(body, oracle):
        got = [None if h != h else h for h in tl.unpack_heights(body)]
        assert got == want(oracle), (got, want(oracle))
    return check_body


def expect_placed_id(sent_id):
    def check_body(body, oracle):
        got = json.loads(body.decode("utf-8"))["placements"]
        assert len(got) == 1 and got[0]["ok"] is True, got
        assert got[0]["id"] == sent_id, "the id is not echoed as sent"
        assert got[0]["position"] == [1, oracle(1.0, 1.0), 1], got
    return check_body


def deep(n):
    return "[" * n + "]" * n


ROUTE_BODIES = {  # route -> (its array field, one valid element, other fields)
    "heights": ("points", "[1, 1]", ""),
    "place": ("objects", '{"x": 1, "z": 1}', ""),
    "profile": ("path", "[1, 1]", ', "samples": 4'),
    "raycast": ("rays", '{"origin": [1, 500, 1], "direction": [0, -1, 0]}', ""),
}


def matrix():
    cases = []
    for route, (key, one, rest) in ROUTE_BODIES.items():
        valid = f'{{"{key}": [{one}, {one}]{rest}}}'
        cases += [
            json_case(f"{route}: valid", route, valid, 200, ""),
            json_case(f"{route}: truncated", route, valid[: len(valid) // 2], 400, "invalid_json"),
            json_case(f"{route}: malformed", route, '{"' + key + '": [,]}', 400, "invalid_json"),
            json_case(f"{route}: trailing garbage", route, valid + " x", 400, "invalid_json"),
            json_case(f"{route}: NaN literal", route, valid.replace("1", "NaN", 1), 400, "invalid_json"),
            json_case(f"{route}: Infinity literal", route, valid.replace("1", "-Infinity", 1), 400, "invalid_json"),
            json_case(f"{route}: invalid UTF-8 in a string", route,
                      b'{"' + key.encode() + b'": [], "\xff\xfe": 1}', 400, "invalid_json"),
            json_case(f"{route}: lone surrogate escape", route, '{"' + key + '": [], "\\ud800": 1}', 400,
                      "invalid_json"),
            json_case(f"{route}: wrong type", route, f'{{"{key}": "many"}}', 400, "invalid_parameter"),
            json_case(f"{route}: not an object", route, f"[{one}]", 400,
                      "invalid_json" if route == "heights" else "invalid_parameter"),
            json_case(f"{route}: missing field", route, "{}", 400, "missing_parameter"),
            json_case(f"{route}: unknown field", route, valid[:-1] + ', "colour": "red"}', 400, "invalid_parameter"),
            json_case(f"{route}: deep nesting", route, f'{{"{key}": {deep(100_000)}}}', 400, "invalid_parameter"),
            json_case(f"{route}: deep nesting, unclosed", route, f'{{"{key}": ' + "[" * 100_000, 400,
                      "invalid_json" if route != "heights" else "invalid_parameter"),
            json_case(f"{route}: deep objects", route, f'{{"{key}": ' + '{"a":' * 50_000 + "1" + "}" * 50_001, 400,
                      "invalid_parameter"),
            json_case(f"{route}: too many", route, f'{{"{key}": [{", ".join([one] * (MAX_POINTS + 1))}]}}', 413,
                      "too_many_points"),
            json_case(f"{route}: body too large", route, f'{{"{key}": [' + " " * (MAX_BODY_MB << 20) + "]}", 413,
                      "body_too_large"),
            json_case(f"{route}: text/plain", route, valid, 415, "unsupported_media_type", "text/plain"),
            json_case(f"{route}: form", route, "a=1", 415, "unsupported_media_type",
                      "application/x-www-form-urlencoded"),
            Case(f"{route}: chunked", "POST", f"/v1/terrains/rand/{route}", valid.encode(),
                 {"Content-Type": "application/json"}, 200, "", chunked=True),
            Case(f"{route}: GET", "GET", f"/v1/terrains/rand/{route}", status=405, code="method_not_allowed"),
            Case(f"{route}: DELETE", "DELETE", f"/v1/terrains/rand/{route}", status=405, code="method_not_allowed"),
        ]
    # Numbers: huge, negative zero, out of range; per point in batches, an error for single points.
    cases += [
        json_case("heights: 1e308 point is null", "heights", '{"points": [[1e308, 0], [-0, -0.0]]}', 200, "",
                  expect=expect_json(lambda h: {"heights": [None, h(0.0, 0.0)]})),
        json_case("heights: 1e999 point is null", "heights", '{"points": [[1e999, 0], [0, 0]]}', 200, "",
                  expect=expect_json(lambda h: {"heights": [None, h(0.0, 0.0)]})),
        json_case("heights: empty", "heights", '{"points": []}', 200, "",
                  expect=expect_json(lambda h: {"heights": []})),
        json_case("place: empty", "place", '{"objects": []}', 200, "",
                  expect=expect_json(lambda h: {"placements": []})),
        json_case("raycast: empty", "raycast", '{"rays": []}', 200, "", expect=expect_json(lambda h: {"hits": []})),
        json_case("profile: one point", "profile", '{"path": [[0, 0]]}', 400, "invalid_parameter"),
        json_case("place: 1e999", "place", '{"objects": [{"x": 1e999, "z": 0}]}', 400, "invalid_parameter"),
        # id is any JSON value, echoed back: printing one nested this deep overflowed the stack.
        json_case("place: deeply nested id", "place", '{"objects": [{"x": 1, "z": 1, "id": ' + deep(100_000) + "}]}",
                  400, "invalid_parameter"),
        json_case("place: deeply nested align", "place",
                  '{"objects": [{"x": 1, "z": 1, "align": ' + deep(100_000) + "}]}", 400, "invalid_parameter"),
        json_case("place: id nested 100 deep is echoed", "place",
                  '{"objects": [{"x": 1, "z": 1, "id": ' + deep(100) + "}]}", 200, "",
                  expect=expect_placed_id(json.loads(deep(100)))),
        json_case("heights binary: 17 bytes", "heights", b"\0" * 17, 400, "invalid_parameter",
                  "application/octet-stream"),
        json_case("heights binary: NaN and huge", "heights",
                  tl.pack_points([[float("nan"), 0], [1e308, -1e308], [-0.0, 0]]), 200, "",
                  "application/octet-stream", expect=expect_binary_heights(lambda h: [None, None, h(0.0, 0.0)])),
    ]
    for q, status, code in [("x=NaN&z=0", 400, "invalid_parameter"), ("x=inf&z=0", 400, "invalid_parameter"),
                            ("x=1e308&z=0", 400, "invalid_parameter"), ("x=-0&z=-0", 200, ""),
                            ("x=%FF%FE&z=0", 400, "invalid_parameter"), ("x=1", 400, "missing_parameter"),
                            ("x=1e5&z=0", 404, "out_of_bounds")]:
        cases.append(Case(f"height ?{q}", "GET", f"/v1/terrains/rand/height?{q}", status=status, code=code))
    # Names and paths: looked up, never joined into a path.
    for path, code in [("/v1/terrains/..%2F..", "not_found"),
                       ("/v1/terrains/..%2F..%2Fetc%2Fpasswd/height?x=0&z=0", "not_found"),
                       ("/v1/terrains/%2e%2e/height?x=0&z=0", "unknown_terrain"),
                       ("/v1/terrains/..", "unknown_terrain"),
                       ("/v1/terrains/%FF%FE/height?x=0&z=0", "unknown_terrain"),
                       ("/v1/terrains/rand%00.json", "unknown_terrain"),
                       ("/viewer/..%2F..%2F..%2Fetc%2Fpasswd", "not_found"),
                       ("/viewer/../../../etc/passwd", "not_found"),
                       ("/../../etc/passwd", "not_found")]:
        cases.append(Case(f"path {path}", "GET", path, status=404, code=code))
    cases += [
        Case("PUT /healthz", "PUT", "/healthz", b"{}", {"Content-Type": "application/json"}, 405, "method_not_allowed"),
        Case("POST /v1/terrains", "POST", "/v1/terrains", b"{}", {"Content-Type": "application/json"}, 405,
             "method_not_allowed"),
        Case("header line of 9000 bytes", "GET", "/healthz", headers={"X-Big": "a" * 9000}, status=400,
             code="invalid_parameter"),
        Case("URI of 20000 bytes", "GET", "/healthz?" + "a" * 20000, status=414, code="invalid_parameter"),
        Case("2000 headers", "GET", "/healthz", headers={f"X-H{i}": "v" * 50 for i in range(2000)}, status=200,
             code=""),
        Case("non-ASCII header bytes", "GET", "/healthz", headers={"X-U": "\xff\xfe"}, status=200, code=""),
    ]
    # Compat routes: their own error forms; a status and a JSON body.
    for path, body in [("/v1/rand", b'{"locations": "1,2|' + b"\xff" * 3 + b'"}'), ("/api/v1/lookup", b"[" * 50_000),
                       ("/api/v1/lookup", b'{"locations": [{"latitude": "x"}]}'), ("/v1/rand", b"{")]:
        cases.append(Case(f"compat {path} {body[:20]!r}", "POST", path, body, {"Content-Type": "application/json"},
                          400, None))
    return cases


MATRIX = matrix()


def send(server, case: Case, timeout=20.0):
    """One request on its own connection; returns (status, headers, body).
    Asserts the server answers once and closes the connection promptly
    (Connection: close), whatever it was sent."""
    head = [f"{case.method} {case.path} HTTP/1.1", f"Host: {server.hostport}", "Connection: close"]
    head += [f"{k}: {v}" for k, v in case.headers.items()]
    if case.chunked:
        head.append("Transfer-Encoding: chunked")
        step = max(1, len(case.body) // 3)
        payload = b"".join(b"%x\r\n%s\r\n" % (len(case.body[i:i + step]), case.body[i:i + step])
                           for i in range(0, len(case.body), step)) + b"0\r\n\r\n"
    else:
        if case.body or case.method in ("POST", "PUT", "PATCH", "DELETE"):
            head.append(f"Content-Length: {len(case.body)}")
        payload = case.body
    raw = ("\r\n".join(head) + "\r\n\r\n").encode("latin-1") + payload
    with socket.create_connection((server.host, server.port), timeout=timeout) as s:
        try:
            s.sendall(raw)
        except (BrokenPipeError, ConnectionResetError):
            pass  # the server may answer (413) and close before taking the whole body
        data = b""
        start = time.monotonic()
        deadline = start + timeout
        while time.monotonic() < deadline:
            try:
                chunk = s.recv(1 << 16)
            except ConnectionResetError:
                break
            if not chunk:
                break
            data += chunk
        took = time.monotonic() - start
    head_bytes, _, body = data.partition(b"\r\n\r\n")
    assert head_bytes.startswith(b"HTTP/1.1 "), f"{case.name}: no HTTP answer (got {data[:100]!r})"
    assert took < 3.0, f"{case.name}: the connection stayed open {took:.1f}s after the answer"
    assert data.count(b"HTTP/1.1 ") == 1 + body.count(b"HTTP/1.1 "), f"{case.name}: more than one answer"
    lines = head_bytes.decode("latin-1").split("\r\n")
    headers = {k.strip().lower(): v.strip() for k, _, v in (ln.partition(":") for ln in lines[1:])}
    if "content-length" in headers:
        body = body[: int(headers["content-length"])]
    return int(lines[0].split()[1]), headers, body


def check(case: Case, status, headers, body, oracle=None):
    assert status == case.status, f"{case.name}: status {status}, expected {case.status}: {body[:200]!r}"
    assert b"root:" not in body
    if case.code == "":  # a success
        if case.expect is not None:
            assert oracle is not None, f"{case.name}: checking its body needs the oracle"
            case.expect(body, oracle)
        return
    assert headers.get("content-type", "").startswith("application/json"), (case.name, headers)
    doc = json.loads(body.decode("utf-8"))  # strict UTF-8: the error echoes bad input safely
    if case.code is None:
        return
    assert headers["content-type"] == JSON_CT
    assert set(doc) == {"error"} and set(doc["error"]) == {"code", "message"}, (case.name, doc)
    assert doc["error"]["code"] == case.code, f"{case.name}: {doc}"
    assert doc["error"]["message"].strip()
    if status == 405:
        assert headers.get("allow"), (case.name, headers)


@pytest.fixture(scope="module")
def hostile_server(terrains):
    server = tl.Server(["--max-points", MAX_POINTS, "--max-body-mb", MAX_BODY_MB, "--threads", 4,
                        "--no-access-log", terrains["rand"].manifest_path])
    yield server
    server.cleanup()


@pytest.mark.parametrize("case", MATRIX, ids=[c.name for c in MATRIX])
def test_bad_input(hostile_server, terrains, case):
    check(case, *send(hostile_server, case), oracle=terrains["rand"].height)


def test_the_body_checks_are_in_the_matrix():
    # The successes whose answers are checked, not only their status (a rename must not drop one).
    checked = {c.name for c in MATRIX if c.expect is not None}
    assert {"heights: 1e308 point is null", "heights: 1e999 point is null",
            "place: id nested 100 deep is echoed", "heights binary: NaN and huge"} <= checked, checked



# What the server keeps, measured under two glibc tunables that make the heap
# count exact. The heap in use (mallinfo2, in /metrics) counts live
# allocations, but glibc counts chunks parked in its per-thread caches as in
# use, and those fill as the workers meet new sizes (tens of KiB here, slowly):
# tcache_count=0 turns the caches off. A fixed mmap threshold keeps glibc from
# raising it after the first large free, which leaves 1 MB bodies cached in
# as many workers' arenas as scheduling decides. RSS stays the coarse check:
# an arena's top is trimmed or not depending on which block was freed last
# (2.3 MB either way here, in each arena), and that is what failed a CI run.
EXACT_MALLOC = {"GLIBC_TUNABLES": "glibc.malloc.mmap_threshold=131072:glibc.malloc.tcache_count=0"}
METRICS = Case("metrics", "GET", "/metrics", status=200, code="")


@pytest.fixture(scope="module")
def measured_server(terrains):
    server = tl.Server(["--max-points", MAX_POINTS, "--max-body-mb", MAX_BODY_MB, "--threads", 4,
                        "--no-access-log", terrains["rand"].manifest_path], env=EXACT_MALLOC)
    yield server
    server.cleanup()


@dataclass
class Kept:
    heap_bytes: int
    resident_kib: int
    threads: int
    open_files: int


def settled_usage(server) -> Kept:
    """What the server holds, each the least of three readings 20 ms apart:
    a worker may still be freeing the last answer, or closing its socket."""
    readings = []
    for _ in range(3):
        time.sleep(0.02)
        status, _, body = send(server, METRICS)
        assert status == 200
        line = next(ln for ln in body.decode().splitlines() if ln.startswith("terrain_heap_bytes_in_use "))
        pid = server.proc.pid
        with open(f"/proc/{pid}/status") as f:
            threads = next(int(ln.split()[1]) for ln in f if ln.startswith("Threads:"))
        readings.append(Kept(int(line.split()[1]), tl.resident_kib(pid), threads,
                             len(os.listdir(f"/proc/{pid}/fd"))))
    return Kept(*(min(getattr(r, k) for r in readings) for k in Kept.__dataclass_fields__))


@pytest.mark.skipif(tl.server_is_sanitized(), reason="sanitizers own the heap: shadow memory, quarantine")
def test_memory_stays_flat_under_the_matrix(measured_server, terrains):
    for _ in range(3):  # warm-up: allocator arenas, thread stacks, first-use pages
        for case in MATRIX:
            send(measured_server, case)
    rounds = 10
    before = settled_usage(measured_server)
    for _ in range(rounds):
        for case in MATRIX:
            check(case, *send(measured_server, case), oracle=terrains["rand"].height)
    after = settled_usage(measured_server)
    print(f"after warm-up, then after {rounds} rounds of {len(MATRIX)} cases: {before} -> {after}")
    # It grew by 0 bytes here, quiet or loaded; the smallest block kept a request
    # (32 bytes with its header) would be 39,360.
    assert after.heap_bytes - before.heap_bytes < 4096, f"heap in use grew: {before} -> {after}"
    assert after.threads == before.threads, (before, after)
    # A few sockets may still be closing when read; one kept a request would be 1230.
    assert after.open_files <= before.open_files + 4, (before, after)
    # Coarse, for memory outside malloc (mappings, stacks): 16 MiB is a few arenas' untrimmed tops.
    assert after.resident_kib - before.resident_kib < 16 << 10, f"resident memory grew: {before} -> {after}"
    assert measured_server.proc.poll() is None
