"""Every status code of API.md section 4's table that applies today, and the
error body's form: {"error": {"code", "message"}}, application/json."""
from __future__ import annotations

import socket
import struct
import time

import pytest

import terrain_testlib as tl
from conftest import LIMIT_BODY_MB, LIMIT_POINTS

JSON_CT = "application/json; charset=utf-8"
MIB = 1 << 20


def assert_error(r, status, code):
    assert r.status_code == status, f"expected {status} {code}, got {r.status_code}: {r.text[:300]}"
    assert r.headers["Content-Type"] == JSON_CT, r.headers
    body = r.json()
    assert set(body) == {"error"}, body
    assert set(body["error"]) == {"code", "message"}, body
    assert body["error"]["code"] == code, body
    assert isinstance(body["error"]["message"], str) and body["error"]["message"].strip(), body
    return body["error"]["message"]


def post_json_text(api, body, ctype="application/json", name="rand"):
    data = body.encode() if isinstance(body, str) else body
    return api.post(f"/v1/terrains/{name}/heights", data=data, headers={"Content-Type": ctype})


# ---------------------------------------------------------------- 400


@pytest.mark.parametrize("body", [
    "{", '{"points": [[1, 2]', '{"points": [[1, 2]]', '{"points": [[1,', '{"points": [[1, 2],]}',
    '{"points": [[1 2]]}', "{points: []}", '{"points": [[01, 2]]}', '{"points": [[1., 2]]}',
    '{"points": [[NaN, 2]]}', '{"points": [[Infinity, 2]]}', '{"points": [[0x10, 2]]}', '{"points": [[+1, 2]]}',
    '{"points": []} trailing', '{"points": []}}', "", "   ", "\xff\xfe", '{"po', '{"p\\q": 1}',
])
def test_invalid_json(api, body):
    assert_error(post_json_text(api, body), 400, "invalid_json")


@pytest.mark.parametrize("body", [
    '{"points": 5}', '{"points": {"x": 1}}', '{"points": [1, 2]}', '{"points": [[1]]}', '{"points": [[1, 2, 3]]}',
    '{"points": [["a", 1]]}', '{"points": [[null, 1]]}', '{"points": [[true, 1]]}', '{"points": [[[1], 2]]}',
    '{"points": [[]]}', '{"points": [[1, 2]], "extra": 1}', '{"points": [[1, 2]], "points": [[1, 2]]}',
    '{"points": [[1, 2], {"lat": 1, "lon": 2}]}', '{"points": [{"lat": 1, "lon": 2, "h": 3}]}',
    '{"points": null}',
])
def test_invalid_parameter_in_body(api, body):
    assert_error(post_json_text(api, body), 400, "invalid_parameter")


@pytest.mark.parametrize("body", ["[]", "null", "5", '"points"', "[[1, 2]]", '  ["points"]'])
def test_body_that_is_not_an_object(api, body):
    # The heights parser reads the body in one pass and expects '{' first (points_parser.cc):
    # anything else is a malformed body for this route, invalid_json (API.md 4), at byte 0.
    msg = assert_error(post_json_text(api, body), 400, "invalid_json")
    assert "must be a JSON object" in msg, msg


@pytest.mark.parametrize("body", ["{}", " { } ", '{"points": [{"lat": 1}]}'])
def test_missing_parameter_in_body(api, body):
    assert_error(post_json_text(api, body), 400, "missing_parameter")


@pytest.mark.parametrize("query", [
    "x=abc&z=0", "x=0x10&z=0", "x=1,5&z=0", "x=1%2C5&z=0", "x=nan&z=0", "x=NaN&z=0", "x=inf&z=0", "x=-inf&z=0",
    "x=Infinity&z=0", "x=&z=0", "x=0&z=", "x&z=0", "x=1e400&z=0", "x=-1e999&z=0", "x=.5&z=0", "x=5.&z=0",
    "x=01&z=0", "x=1e&z=0", "x=0%200&z=0", "x=%201&z=0", "x=1&z=0&y=2", "x=1&z=0&X=1", "x=1&x=2&z=0",
    "x=1e308&z=0", "x=0&z=-1e308", "lat=1&lon=2", "x=1&z=0&callback=f",
])
def test_invalid_parameter_in_query(api, query):
    assert_error(api.get("/v1/terrains/rand/height?" + query), 400, "invalid_parameter")


@pytest.mark.parametrize("query", ["x=1", "z=1", "", "x=-2.5"])
def test_missing_parameter_in_query(api, query):
    assert_error(api.get("/v1/terrains/rand/height?" + query), 400, "missing_parameter")


@pytest.mark.parametrize("length", [1, 8, 15, 17, 31, 33])
def test_binary_length_not_a_multiple_of_16(api, length):
    r = api.post("/v1/terrains/rand/heights", data=b"\0" * length,
                 headers={"Content-Type": "application/octet-stream"})
    assert_error(r, 400, "invalid_parameter")


# ---------------------------------------------------------------- 404


@pytest.mark.parametrize("path", ["/v1/terrains/nosuch", "/v1/terrains/nosuch/height?x=0&z=0",
                                  "/v1/terrains/RAND", "/v1/terrains/ra%6Ed%20"])
def test_unknown_terrain(api, path):
    assert_error(api.get(path), 404, "unknown_terrain")


def test_unknown_terrain_batch(api):
    r = api.post("/v1/terrains/nosuch/heights", json={"points": [[0, 0]]})
    assert_error(r, 404, "unknown_terrain")


@pytest.mark.parametrize("method,path", [
    ("GET", "/nope"), ("GET", "/v1"), ("GET", "/v1/"), ("GET", "/v1/terrains/"),
    ("GET", "/v1/terrains/rand/"), ("GET", "/v1/terrains/rand/heightz"), ("GET", "/v1/terrains/rand/height/x"),
    ("GET", "/healthz/"), ("GET", "/HEALTHZ"), ("GET", "/v2/terrains"), ("GET", "/v1/terrains//height"),
    ("POST", "/v1/terrains/rand/slope"), ("DELETE", "/nope"), ("PUT", "/v1/terrains/rand/heights/x"),
    ("POST", "/v1/terrains/rand/heights/"),
])
def test_not_found(api, method, path):
    kw = {"json": {"objects": []}} if method in ("POST", "PUT") else {}
    assert_error(api.request(method, path, **kw), 404, "not_found")


# Every route of API.md sections 3-6, as a request it accepts, with the status that request
# must get. A route the server does not serve answers 404 not_found instead (or 405 when its
# path is served for another method), so each of these fails if its route goes missing.
SPEC_ROUTE_REQUESTS = [
    ("GET", "/healthz", None, 200), ("GET", "/readyz", None, 200), ("GET", "/metrics", None, 200),
    ("GET", "/openapi.json", None, 200), ("GET", "/v1/terrains", None, 200), ("GET", "/v1/terrains/rand", None, 200),
    ("GET", "/v1/terrains/rand/height?x=0&z=0", None, 200),
    ("POST", "/v1/terrains/rand/heights", {"points": [[0, 0]]}, 200),
    ("POST", "/v1/terrains/rand/place", {"objects": [{"x": 0, "z": 0}]}, 200),
    ("POST", "/v1/terrains/rand/profile", {"path": [[0, 0], [1, 0]], "samples": 2}, 200),
    ("POST", "/v1/terrains/rand/raycast", {"rays": [{"origin": [0, 1e4, 0], "direction": [0, -1, 0]}]}, 200),
    ("GET", "/v1/terrains/rand/mesh?step=8", None, 200),
    ("GET", "/v1/terrains/rand/hillshade.png?width=4&height=4", None, 200),
    ("GET", "/", None, 200),
]


@pytest.mark.parametrize("method,path,body,status", SPEC_ROUTE_REQUESTS,
                         ids=[f"{m} {p.split('?')[0]}" for m, p, _, _ in SPEC_ROUTE_REQUESTS])
def test_every_spec_route_is_served(api, method, path, body, status):
    r = api.request(method, path, **({"json": body} if body is not None else {}))
    assert r.status_code == status, f"{method} {path}: {r.status_code} {r.text[:300]}"


# The compatibility routes (API.md 5) on a server whose terrains are not geo-referenced: served,
# and refusing in their own error shapes with a message that says why.
@pytest.mark.parametrize("method", ["GET", "POST"])
def test_open_topo_data_route_refuses_a_terrain_without_geo(api, method):
    if method == "GET":
        r = api.get("/v1/rand?locations=1,2")
    else:
        r = api.post("/v1/rand", json={"locations": "1,2"})
    assert r.status_code == 400, r.text
    assert r.headers["Content-Type"] == JSON_CT
    assert r.json() == {"status": "INVALID_REQUEST",
                        "error": "Dataset 'rand' is not geo-referenced, so it has no lat/lon; use "
                                 "/v1/terrains/rand/height?x=..&z=.. instead."}


def test_open_topo_data_route_names_an_unknown_dataset(api):
    r = api.get("/v1/nosuch?locations=1,2")
    assert r.status_code == 400, r.text
    assert r.json() == {"status": "INVALID_REQUEST", "error": "Dataset 'nosuch' is not served here; see /v1/terrains."}


@pytest.mark.parametrize("method", ["GET", "POST"])
def test_open_elevation_route_without_geo_terrains(api, method):
    if method == "GET":
        r = api.get("/api/v1/lookup?locations=1,2")
    else:
        r = api.post("/api/v1/lookup", json={"locations": [{"latitude": 1, "longitude": 2}]})
    assert r.status_code == 400, r.text
    assert r.headers["Content-Type"] == JSON_CT
    assert r.json() == {"error": "This server has no geo-referenced terrain to look up."}


def test_out_of_bounds_single_point(api, terrains):
    g = terrains["rand"]
    b = g.bounds()
    for x, z in [(b["max_x"] + 1, 0), (b["min_x"] - 1e-3, 0), (0, b["max_z"] + 0.01), (0, b["min_z"] - 100),
                 (1e6, 1e6)]:
        msg = assert_error(api.get("/v1/terrains/rand/height", params={"x": x, "z": z}), 404, "out_of_bounds")
        assert "rand" in msg


def test_no_data_single_point(api, terrains):
    x, z = terrains["holes"].sample_xz(0, 0)
    assert_error(api.get("/v1/terrains/holes/height", params={"x": x, "z": z}), 404, "no_data")


# ---------------------------------------------------------------- 405


@pytest.mark.parametrize("method,path,allow", [
    ("POST", "/healthz", "GET, HEAD"), ("DELETE", "/readyz", "GET, HEAD"), ("PUT", "/metrics", "GET, HEAD"),
    ("POST", "/openapi.json", "GET, HEAD"), ("POST", "/v1/terrains", "GET, HEAD"),
    ("PATCH", "/v1/terrains/rand", "GET, HEAD"), ("POST", "/v1/terrains/rand/height", "GET, HEAD"),
    ("GET", "/v1/terrains/rand/heights", "POST"), ("PUT", "/v1/terrains/rand/heights", "POST"),
    ("DELETE", "/v1/terrains/rand/heights", "POST"), ("OPTIONS", "/v1/terrains", "GET, HEAD"),
])
def test_method_not_allowed(api, method, path, allow):
    r = api.request(method, path, data=b"{}" if method in ("POST", "PUT", "PATCH") else None)
    assert_error(r, 405, "method_not_allowed")
    got = {m.strip() for m in r.headers.get("Allow", "").split(",") if m.strip()}
    assert got == {m.strip() for m in allow.split(",")}, r.headers


# ---------------------------------------------------------------- 413


def binary(n):
    return tl.pack_points([(0.0, 0.0)] * n)


def test_too_many_points_json(limits_api):
    ok = limits_api.post("/v1/terrains/rand/heights", json={"points": [[0, 0]] * LIMIT_POINTS})
    assert ok.status_code == 200, ok.text
    assert len(ok.json()["heights"]) == LIMIT_POINTS
    r = limits_api.post("/v1/terrains/rand/heights", json={"points": [[0, 0]] * (LIMIT_POINTS + 1)})
    assert_error(r, 413, "too_many_points")


def test_too_many_points_binary(limits_api):
    ct = {"Content-Type": "application/octet-stream"}
    ok = limits_api.post("/v1/terrains/rand/heights", data=binary(LIMIT_POINTS), headers=ct)
    assert ok.status_code == 200 and len(ok.content) == 8 * LIMIT_POINTS
    r = limits_api.post("/v1/terrains/rand/heights", data=binary(LIMIT_POINTS + 1), headers=ct)
    assert_error(r, 413, "too_many_points")


def padded_json(total):
    base = b'{"points": [[0, 0]]}'
    return base + b" " * (total - len(base))


def test_body_of_exactly_the_limit_passes(limits_api):
    body = padded_json(LIMIT_BODY_MB * MIB)
    assert len(body) == MIB
    r = limits_api.post("/v1/terrains/rand/heights", data=body, headers={"Content-Type": "application/json"})
    assert r.status_code == 200, r.text[:300]
    assert len(r.json()["heights"]) == 1
    # A binary body of exactly 1 MiB passes the size check and meets the point limit.
    r = limits_api.post("/v1/terrains/rand/heights", data=b"\0" * MIB,
                        headers={"Content-Type": "application/octet-stream"})
    assert_error(r, 413, "too_many_points")


@pytest.mark.parametrize("extra", [1, 4096, 3 * MIB])
def test_body_too_large(limits_api, extra):
    body = padded_json(LIMIT_BODY_MB * MIB + extra)
    r = limits_api.post("/v1/terrains/rand/heights", data=body, headers={"Content-Type": "application/json"})
    msg = assert_error(r, 413, "body_too_large")
    assert "1 MiB" in msg
    # The connection (or a new one) still serves.
    assert limits_api.get("/healthz").status_code == 200


def test_body_too_large_binary(limits_api):
    r = limits_api.post("/v1/terrains/rand/heights", data=b"\0" * (MIB + 16),
                        headers={"Content-Type": "application/octet-stream"})
    assert_error(r, 413, "body_too_large")


def test_body_too_large_chunked(limits_api):
    """A chunked body past --max-body-mb is refused as one with Content-Length is."""
    body = padded_json(LIMIT_BODY_MB * MIB + 1)

    def chunks():
        for i in range(0, len(body), 64 * 1024):
            yield body[i:i + 64 * 1024]

    r = limits_api.post("/v1/terrains/rand/heights", data=chunks(), headers={"Content-Type": "application/json"})
    assert_error(r, 413, "body_too_large")


def test_body_too_large_counted_in_metrics(limits_api):
    def count():
        text = limits_api.get("/metrics").text
        for line in text.splitlines():
            if line.startswith('terrain_http_requests_total{route="/v1/terrains/{name}/heights",status="413"}'):
                return int(line.split()[-1])
        return 0

    before = count()
    limits_api.post("/v1/terrains/rand/heights", data=padded_json(MIB + 1), headers={"Content-Type": "application/json"})
    assert count() == before + 1


# ---------------------------------------------------------------- 415


@pytest.mark.parametrize("ctype", ["text/plain", "application/x-www-form-urlencoded", "application/xml",
                                   "application/jsonx", "octet-stream", "text/json", "image/png"])
def test_unsupported_media_type(api, ctype):
    r = api.post("/v1/terrains/rand/heights", data=b'{"points": [[0, 0]]}', headers={"Content-Type": ctype})
    assert_error(r, 415, "unsupported_media_type")


def test_unsupported_media_type_multipart(api):
    # What curl -F sends. (A multipart type without a boundary is refused by the
    # HTTP library as an unparsable request: 400.)
    r = api.post("/v1/terrains/rand/heights", files={"points": ("p.json", b'{"points": [[0, 0]]}', "application/json")})
    assert_error(r, 415, "unsupported_media_type")


# ---------------------------------------------------------------- never 500


def test_no_500_for_garbage(api):
    bodies = [b"\0" * 7, b"\x00\xff" * 100, b'{"points": [' + b"[0,0]," * 1000 + b"]}", b'{"points": [[' * 500,
              b'{"' + b"\\" * 99 + b'": 1}', b'{"points": [[1e99999999999999999999, 0]]}', b'{"\\u12": 1}',
              b'{"points": [[-, 0]]}', b'{"points": [[1e+, 0]]}', b'{"points": [[0,0]]' + b"\x00"]
    for body in bodies:
        for ctype in ["application/json", "application/octet-stream"]:
            r = post_json_text(api, body, ctype)
            assert r.status_code < 500, (body[:40], ctype, r.status_code, r.text[:200])
            if r.status_code != 200:
                assert_error(r, r.status_code, r.json()["error"]["code"])
    for q in ["x=%00&z=0", "x=%ff&z=0", "x=" + "9" * 5000 + "&z=0", "x=1e-99999&z=0", "x=-0&z=-0e0",
              "x=123456789012345678901234567890&z=0", "%zz=1"]:
        r = api.get("/v1/terrains/rand/height?" + q)
        assert r.status_code < 500, (q, r.status_code, r.text[:200])


def test_malformed_request_line_gets_json_error(main_server):
    with socket.create_connection((main_server.host, main_server.port), timeout=5) as s:
        s.sendall(b"GARBAGE\r\n\r\n")
        data = b""
        deadline = time.monotonic() + 5
        while b'"error"' not in data or not data.endswith(b"}"):
            s.settimeout(max(0.05, deadline - time.monotonic()))
            try:
                chunk = s.recv(65536)
            except (socket.timeout, ConnectionResetError):
                break
            if not chunk:
                break
            data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    status = int(head.split()[1])
    assert 400 <= status < 500, head
    assert b'"error"' in body, data


def test_unicode_escaped_key_is_the_same_key(api, terrains):
    """RFC 8259: "p\\u006fints" is the key "points"."""
    r = post_json_text(api, '{"p\\u006fints": [[0, 0]]}')
    assert r.status_code == 200, r.text
    assert r.json()["heights"] == [terrains["rand"].height(0, 0)]


def test_heights_answer_uses_shortest_round_trip_numbers(api, terrains):
    pts = [[0.1, 0.2], [-3.3, 7.7], [11.1, -0.05]]
    r = api.post("/v1/terrains/rand/heights", json={"points": pts})
    assert r.text.startswith('{"heights":[') and r.text.endswith("]}")
    numbers = r.text[len('{"heights":['):-2].split(",")
    for text, (x, z) in zip(numbers, pts):
        h = terrains["rand"].height(x, z)
        assert struct.pack("<d", float(text)) == struct.pack("<d", h)
        assert len(text) <= len(repr(h)), (text, repr(h))


@pytest.mark.parametrize("path,status", [("/healthz", 405), ("/v1/terrains/rand/heights", 400)])
def test_post_without_content_length(main_server, path, status):
    """RFC 9112 section 6.3: a request with neither Content-Length nor
    Transfer-Encoding has an empty body. `curl -X POST URL` sends exactly this;
    the answer must come at once, not after the read timeout."""
    with socket.create_connection((main_server.host, main_server.port), timeout=10) as s:
        start = time.monotonic()
        s.sendall(f"POST {path} HTTP/1.1\r\nHost: {main_server.hostport}\r\nConnection: close\r\n\r\n".encode())
        data = b""
        s.settimeout(10)
        while True:
            chunk = s.recv(65536)
            if not chunk:
                break
            data += chunk
        elapsed = time.monotonic() - start
    head = data.partition(b"\r\n\r\n")[0].decode(errors="replace")
    assert head.startswith(f"HTTP/1.1 {status} "), head
    assert elapsed < 1.0, f"answered after {elapsed:.1f}s"
