"""The compatibility routes answer the upstream projects' own documented
examples, request for request: terrains are made to hold the documented
elevations at the documented places, the documented requests are sent as
written, and the answers must equal the documented answers as JSON.

Sources (quoted below):
- Open Topo Data README (github.com/ajnisbet/opentopodata, "Usage"):
  curl http://localhost:5000/v1/test-dataset?locations=56,123
- Open-Elevation API docs (docs/api.md of the open-elevation project):
  curl https://api.open-elevation.com/api/v1/lookup?locations=10,10|20,20|41.161758,-8.583933
  and the POST form {"locations": [{"latitude": .., "longitude": ..}, ...]}.
"""
from __future__ import annotations

import json
import struct

import pytest
import requests

import terrain_testlib as tl

OPEN_TOPO_DATA_EXAMPLE = {
    "results": [{"elevation": 815.0, "location": {"lat": 56.0, "lng": 123.0}, "dataset": "test-dataset"}],
    "status": "OK",
}

OPEN_ELEVATION_EXAMPLE = {
    "results": [
        {"longitude": 10.0, "elevation": 515, "latitude": 10.0},
        {"longitude": 20.0, "elevation": 545, "latitude": 20.0},
        {"latitude": 41.161758, "elevation": 117, "longitude": -8.583933},
    ]
}


def flat_geographic_terrain(folder, name, lat, lon, elevation):
    """A 3 x 3 geographic grid of 0.01 degree cells centred on (lat, lon), every sample `elevation`."""
    folder.mkdir(parents=True)
    (folder / "h.raw").write_bytes(struct.pack("<9h", *([elevation] * 9)))
    (folder / "terrain.json").write_text(json.dumps({
        "name": name, "cell_spacing": 0.01, "origin": {"x": lon - 0.01, "z": lat + 0.01}, "rows_run": "south",
        "height": {"normalize": False}, "file": "h.raw", "raw": {"type": "i16le", "width": 3, "height": 3},
        "geo": {"type": "geographic"}}))
    return folder


@pytest.fixture(scope="module")
def docs_server(tmp_path_factory):
    root = tmp_path_factory.mktemp("compat_docs")
    folders = [
        flat_geographic_terrain(root / "otd", "test-dataset", 56.0, 123.0, 815),
        flat_geographic_terrain(root / "oe1", "oe-a", 10.0, 10.0, 515),
        flat_geographic_terrain(root / "oe2", "oe-b", 20.0, 20.0, 545),
        flat_geographic_terrain(root / "oe3", "oe-c", 41.161758, -8.583933, 117),
    ]
    server = tl.Server(["--no-access-log", *folders])
    yield server
    server.cleanup()


def test_open_topo_data_readme_example(docs_server):
    r = requests.get(docs_server.url + "/v1/test-dataset?locations=56,123", timeout=10)
    assert r.status_code == 200, r.text
    assert r.headers["Content-Type"].startswith("application/json")
    assert r.json() == OPEN_TOPO_DATA_EXAMPLE


def test_open_topo_data_readme_example_by_post(docs_server):
    # The API docs' POST form: the same query as a JSON body.
    r = requests.post(docs_server.url + "/v1/test-dataset", json={"locations": "56,123"}, timeout=10)
    assert r.status_code == 200, r.text
    assert r.json() == OPEN_TOPO_DATA_EXAMPLE


def test_open_elevation_docs_get_example(docs_server):
    # As in the docs' curl line, with the | written raw (curl sends it escaped: %7C).
    for query in ["locations=10,10|20,20|41.161758,-8.583933", "locations=10,10%7C20,20%7C41.161758,-8.583933"]:
        r = requests.get(docs_server.url + "/api/v1/lookup?" + query, timeout=10)
        assert r.status_code == 200, r.text
        assert r.json() == OPEN_ELEVATION_EXAMPLE


def test_open_elevation_docs_post_example(docs_server):
    body = {"locations": [{"latitude": 10, "longitude": 10}, {"latitude": 20, "longitude": 20},
                          {"latitude": 41.161758, "longitude": -8.583933}]}
    r = requests.post(docs_server.url + "/api/v1/lookup", json=body, timeout=10)
    assert r.status_code == 200, r.text
    assert r.json() == OPEN_ELEVATION_EXAMPLE


def test_open_elevation_the_first_terrain_covering_a_point_answers_it_even_in_a_hole(tmp_path):
    """API.md 5: "answered by the first geo-referenced terrain, in command-line order, that covers
    it": a hole in the first is null, not the height of a later terrain under it."""
    first = tmp_path / "first"
    first.mkdir()
    # 3 x 3 samples of 0.01 degrees centred on (30, 30); the centre sample is no-data, so the
    # four cells around it are holes at (30, 30).
    (first / "h.raw").write_bytes(struct.pack("<9h", 100, 100, 100, 100, -32768, 100, 100, 100, 100))
    (first / "terrain.json").write_text(json.dumps({
        "name": "first", "cell_spacing": 0.01, "origin": {"x": 29.99, "z": 30.01}, "rows_run": "south",
        "height": {"normalize": False, "nodata": -32768}, "file": "h.raw",
        "raw": {"type": "i16le", "width": 3, "height": 3}, "geo": {"type": "geographic"}}))
    second = tmp_path / "second"
    second.mkdir()
    # 5 x 5 samples of 0.01 degrees centred on (30, 30), every one 700: covers more than the first.
    (second / "h.raw").write_bytes(struct.pack("<25h", *([700] * 25)))
    (second / "terrain.json").write_text(json.dumps({
        "name": "second", "cell_spacing": 0.01, "origin": {"x": 29.98, "z": 30.02}, "rows_run": "south",
        "height": {"normalize": False}, "file": "h.raw", "raw": {"type": "i16le", "width": 5, "height": 5},
        "geo": {"type": "geographic"}}))
    server = tl.Server(["--no-access-log", first, second])
    try:
        query = "locations=30,30|30.008,29.992|30.015,30.015|30.03,30.03"
        r = requests.get(server.url + "/api/v1/lookup?" + query, timeout=10)
        assert r.status_code == 200, r.text
        got = [p["elevation"] for p in r.json()["results"]]
        # In the first's hole: null. Its data (the ABC half of its north-west cell): 100. Only the
        # second covers (30.015, 30.015): 700. Nobody covers (30.03, 30.03): null.
        assert got == [None, 100, 700, None], got
    finally:
        server.cleanup()


# --------------------------------------------------------------------------
# Beyond the documented examples: interpolation methods, the point limit and
# encoded polylines, on a terrain that is not flat (API.md 5).

# One 0.25-degree cell, sample (0, 0) (its north-west corner A) at lon 10, lat 50: every
# coordinate below is a dyadic fraction, so s, t and all three interpolations are exact.
SHAPED_LON0, SHAPED_LAT0, SHAPED_STEP = 10.0, 50.0, 0.25
SHAPED_A, SHAPED_B, SHAPED_C, SHAPED_D = 100, 200, 400, 1000  # NW, NE, SW, SE
SHAPED_LIMIT = 4  # the shaped server's --max-points

# (lat, lon) -> {method: elevation}, worked by hand from the seed's B-C rule and the usual
# bilinear and nearest-corner formulas (interpolation.cc):
# P1: s = 0.25, t = 0.375 (s + t <= 1: triangle ABC):
#   triangle A + s (B - A) + t (C - A) = 100 + 25 + 112.5 = 237.5
#   bilinear .75*.625*100 + .25*.625*200 + .75*.375*400 + .25*.375*1000 = 284.375
#   nearest: s, t < 0.5 -> A = 100
# P2: s = 0.75, t = 0.625 (s + t > 1: triangle DCB):
#   triangle D + (1 - s)(C - D) + (1 - t)(B - D) = 1000 - 150 - 300 = 550
#   bilinear .25*.375*100 + .75*.375*200 + .25*.625*400 + .75*.625*1000 = 596.875
#   nearest: s, t > 0.5 -> D = 1000
P1 = (SHAPED_LAT0 - 0.375 * SHAPED_STEP, SHAPED_LON0 + 0.25 * SHAPED_STEP)  # (49.90625, 10.0625)
P2 = (SHAPED_LAT0 - 0.625 * SHAPED_STEP, SHAPED_LON0 + 0.75 * SHAPED_STEP)  # (49.84375, 10.1875)
SHAPED_WANT = {
    P1: {"triangle": 237.5, "bilinear": 284.375, "nearest": 100.0},
    P2: {"triangle": 550.0, "bilinear": 596.875, "nearest": 1000.0},
}


@pytest.fixture(scope="module")
def shaped_server(tmp_path_factory):
    folder = tmp_path_factory.mktemp("compat_shaped") / "shaped"
    folder.mkdir()
    (folder / "h.raw").write_bytes(struct.pack("<4h", SHAPED_A, SHAPED_B, SHAPED_C, SHAPED_D))
    (folder / "terrain.json").write_text(json.dumps({
        "name": "shaped", "cell_spacing": SHAPED_STEP, "origin": {"x": SHAPED_LON0, "z": SHAPED_LAT0},
        "rows_run": "south", "height": {"normalize": False}, "file": "h.raw",
        "raw": {"type": "i16le", "width": 2, "height": 2}, "geo": {"type": "geographic"}}))
    server = tl.Server(["--no-access-log", "--max-points", SHAPED_LIMIT, folder])
    yield server
    server.cleanup()


def locations_text(points):
    return "|".join(f"{lat!r},{lon!r}" for lat, lon in points)


def otd_expected(points, method):
    return {"status": "OK", "results": [
        {"dataset": "shaped", "elevation": SHAPED_WANT[p][method], "location": {"lat": p[0], "lng": p[1]}}
        for p in points]}


@pytest.mark.parametrize("method", [None, "triangle", "bilinear", "nearest"])
@pytest.mark.parametrize("verb", ["GET", "POST"])
def test_open_topo_data_interpolation_methods_on_a_shaped_cell(shaped_server, verb, method):
    """Default (no interpolation field) is the triangle surface, not bilinear or nearest:
    the three give 237.5 / 284.375 / 100 at P1 and 550 / 596.875 / 1000 at P2."""
    points = [P1, P2]
    url = shaped_server.url + "/v1/shaped"
    if verb == "GET":
        params = {"locations": locations_text(points)}
        if method is not None:
            params["interpolation"] = method
        r = requests.get(url, params=params, timeout=10)
    else:
        body = {"locations": locations_text(points)}
        if method is not None:
            body["interpolation"] = method
        r = requests.post(url, json=body, timeout=10)
    assert r.status_code == 200, r.text
    assert r.json() == otd_expected(points, method or "triangle")


def test_open_elevation_answers_the_triangle_surface(shaped_server):
    """Open-Elevation has no interpolation field: its heights are the triangle surface."""
    want = {"results": [{"latitude": p[0], "longitude": p[1], "elevation": SHAPED_WANT[p]["triangle"]}
                        for p in (P1, P2)]}
    r = requests.get(shaped_server.url + "/api/v1/lookup", params={"locations": locations_text([P1, P2])},
                     timeout=10)
    assert r.status_code == 200, r.text
    assert r.json() == want
    body = {"locations": [{"latitude": p[0], "longitude": p[1]} for p in (P1, P2)]}
    r = requests.post(shaped_server.url + "/api/v1/lookup", json=body, timeout=10)
    assert r.status_code == 200, r.text
    assert r.json() == want


def test_open_topo_data_unknown_interpolation_is_invalid_request(shaped_server):
    r = requests.get(shaped_server.url + "/v1/shaped",
                     params={"locations": locations_text([P1]), "interpolation": "cubic"}, timeout=10)
    assert r.status_code == 400, r.text
    assert r.json() == {"status": "INVALID_REQUEST", "error": "Invalid interpolation 'cubic'; this server takes "
                        "triangle (the default: the rendered mesh), nearest or bilinear."}


# -- the point limit (--max-points 4 on the shaped server)


def limit_points(n):
    # n distinct points inside the cell, at whole 1e-5 degrees (so a polyline carries them
    # exactly: the server decodes k / 1e5, correctly rounded, as the decimal text parses).
    return [((4999000 - 1000 * k) / 1e5, (1002000 + 2000 * k) / 1e5) for k in range(n)]


def test_open_topo_data_point_limit(shaped_server):
    url = shaped_server.url + "/v1/shaped"
    ok_points, over = limit_points(SHAPED_LIMIT), limit_points(SHAPED_LIMIT + 1)
    too_many = {"status": "INVALID_REQUEST", "error": f"Too many locations provided (more than {SHAPED_LIMIT}); "
                                                      "the limit is the server's --max-points."}
    answers = [
        ("GET", requests.get(url, params={"locations": locations_text(ok_points)}, timeout=10),
         requests.get(url, params={"locations": locations_text(over)}, timeout=10)),
        ("POST string", requests.post(url, json={"locations": locations_text(ok_points)}, timeout=10),
         requests.post(url, json={"locations": locations_text(over)}, timeout=10)),
        ("POST list", requests.post(url, json={"locations": [f"{a!r},{b!r}" for a, b in ok_points]}, timeout=10),
         requests.post(url, json={"locations": [f"{a!r},{b!r}" for a, b in over]}, timeout=10)),
        ("GET polyline", requests.get(url, params={"locations": "enc:" + encode_polyline(ok_points)}, timeout=10),
         requests.get(url, params={"locations": "enc:" + encode_polyline(over)}, timeout=10)),
    ]
    for form, ok, bad in answers:
        assert ok.status_code == 200, (form, ok.text)
        got = ok.json()["results"]
        assert [(p["location"]["lat"], p["location"]["lng"]) for p in got] == ok_points, form
        assert all(isinstance(p["elevation"], float) for p in got), (form, got)
        assert bad.status_code == 400, (form, bad.text)
        assert bad.headers["Content-Type"].startswith("application/json")
        assert bad.json() == too_many, form


def test_open_elevation_point_limit(shaped_server):
    url = shaped_server.url + "/api/v1/lookup"
    ok_points, over = limit_points(SHAPED_LIMIT), limit_points(SHAPED_LIMIT + 1)

    def post(points):
        return requests.post(url, json={"locations": [{"latitude": a, "longitude": b} for a, b in points]},
                             timeout=10)

    for form, send, too_many in [
        ("GET", lambda pts: requests.get(url, params={"locations": locations_text(pts)}, timeout=10),
         f"Too many locations provided (more than {SHAPED_LIMIT}); the limit is the server's --max-points."),
        ("POST", post, f"Too many locations (more than {SHAPED_LIMIT})."),
    ]:
        ok = send(ok_points)
        assert ok.status_code == 200, (form, ok.text)
        got = ok.json()["results"]
        assert [(p["latitude"], p["longitude"]) for p in got] == ok_points, form
        assert all(isinstance(p["elevation"], float) for p in got), (form, got)
        bad = send(over)
        assert bad.status_code == 400, (form, bad.text)
        assert bad.json() == {"error": too_many}, form


# -- encoded polylines (Google's format: 1e5 units, deltas, zig-zag, 5-bit groups + 63)


def encode_polyline(points):
    out, prev = [], (0, 0)
    for lat, lon in points:
        cur = (round(lat * 1e5), round(lon * 1e5))
        for delta in (cur[0] - prev[0], cur[1] - prev[1]):
            v = ~(delta << 1) if delta < 0 else delta << 1
            while v >= 0x20:
                out.append(chr((0x20 | (v & 0x1F)) + 63))
                v >>= 5
            out.append(chr(v + 63))
        prev = cur
    return "".join(out)


def test_polyline_encoder_matches_googles_documented_example():
    # developers.google.com/maps/documentation/utilities/polylinealgorithm
    assert encode_polyline([(38.5, -120.2), (40.7, -120.95), (43.252, -126.453)]) == "_p~iF~ps|U_ulLnnqC_mqNvxq`@"


@pytest.mark.parametrize("method", [None, "bilinear"])
def test_open_topo_data_polyline_is_the_plain_query(shaped_server, method):
    # P1 -> P2: lat falls and lon rises, so both signs of delta are decoded.
    enc = "enc:" + encode_polyline([P1, P2])
    extra = {} if method is None else {"interpolation": method}
    url = shaped_server.url + "/v1/shaped"
    plain = requests.get(url, params={"locations": locations_text([P1, P2]), **extra}, timeout=10)
    got = requests.get(url, params={"locations": enc, **extra}, timeout=10)
    posted = requests.post(url, json={"locations": enc, **extra}, timeout=10)
    for r in (plain, got, posted):
        assert r.status_code == 200, r.text
    assert got.json() == plain.json() == posted.json() == otd_expected([P1, P2], method or "triangle")


def test_open_elevation_polyline(shaped_server):
    url = shaped_server.url + "/api/v1/lookup"
    plain = requests.get(url, params={"locations": locations_text([P1, P2])}, timeout=10)
    got = requests.get(url, params={"locations": "enc:" + encode_polyline([P1, P2])}, timeout=10)
    assert got.status_code == 200 and plain.status_code == 200, (got.text, plain.text)
    assert got.json() == plain.json()
    # Google's documented example decodes to its three points (none on this terrain: null).
    r = requests.get(url, params={"locations": "enc:_p~iF~ps|U_ulLnnqC_mqNvxq`@"}, timeout=10)
    assert r.status_code == 200, r.text
    assert r.json() == {"results": [{"latitude": 38.5, "longitude": -120.2, "elevation": None},
                                    {"latitude": 40.7, "longitude": -120.95, "elevation": None},
                                    {"latitude": 43.252, "longitude": -126.453, "elevation": None}]}
    bad = requests.get(url, params={"locations": "enc:_p~iF~ps|"}, timeout=10)  # a lat without its lon
    assert bad.status_code == 400 and bad.json() == {"error": "Invalid polyline in locations."}, bad.text
