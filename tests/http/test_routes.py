"""Every route of API.md section 4 that exists today, against the real server,
heights checked against the seed's formula re-implemented in terrain_testlib."""
from __future__ import annotations

import json
import math
import random
import re
import struct
import time

import pytest

import terrain_testlib as tl

JSON_CT = "application/json; charset=utf-8"


def heights_json(api, name, points):
    r = api.post(f"/v1/terrains/{name}/heights", json={"points": points})
    assert r.status_code == 200, r.text
    assert r.headers["Content-Type"] == JSON_CT
    hs = r.json()["heights"]
    assert len(hs) == len(points)
    return hs


def heights_binary(api, name, points):
    r = api.post(f"/v1/terrains/{name}/heights", data=tl.pack_points(points),
                 headers={"Content-Type": "application/octet-stream"})
    assert r.status_code == 200, r.text
    assert r.headers["Content-Type"] == "application/octet-stream"
    assert len(r.content) == 8 * len(points)
    return tl.unpack_heights(r.content)


def assert_matches_oracle(grid, points, heights):
    bad = [(p, h, grid.height(*p)) for p, h in zip(points, heights) if not tl.same_height(h, grid.height(*p))]
    assert not bad, f"{len(bad)} of {len(points)} heights differ from the oracle, first: {bad[:5]}"


# ---------------------------------------------------------------- health


def test_healthz(api):
    r = api.get("/healthz")
    assert r.status_code == 200
    assert r.headers["Content-Type"] == JSON_CT
    assert r.json() == {"status": "ok"}


def test_readyz(api, terrains):
    r = api.get("/readyz")
    assert r.status_code == 200
    assert r.headers["Content-Type"] == JSON_CT
    body = r.json()
    assert body["status"] == "ready"
    assert body["terrains"] == len(terrains)


def test_head_is_answered_as_get_without_body(api):
    r = api.request("HEAD", "/healthz")
    assert r.status_code == 200
    assert r.content == b""


# ---------------------------------------------------------------- metadata


def test_terrain_listing(api, terrains):
    r = api.get("/v1/terrains")
    assert r.status_code == 200
    assert r.headers["Content-Type"] == JSON_CT
    listed = r.json()["terrains"]
    assert sorted(m["name"] for m in listed) == sorted(terrains)
    for meta in listed:
        single = api.get(f"/v1/terrains/{meta['name']}").json()
        assert single == meta


@pytest.mark.parametrize("name", ["rand", "tiled", "unsplit", "holes", "adtri", "alt", "gap"])
def test_terrain_metadata(api, terrains, name):
    g = terrains[name]
    r = api.get(f"/v1/terrains/{name}")
    assert r.status_code == 200
    assert r.headers["Content-Type"] == JSON_CT
    meta = r.json()
    assert meta["name"] == name
    assert meta["rows"] == g.rows and meta["cols"] == g.cols
    assert meta["cell_spacing"] == (g.dx if g.dx == g.dz else [g.dx, g.dz])
    assert meta["triangulation"] == g.triangulation
    assert meta["bounds"] == g.bounds()
    lo, hi = g.height_range()
    assert meta["height"] == {"min": lo, "max": hi}
    tiles = meta["tiles"]
    if g.tile_size:
        assert (tiles["size"], tiles["rows"], tiles["cols"]) == (g.tile_size, g.tile_rows, g.tile_cols)
    else:
        assert (tiles["rows"], tiles["cols"]) == (1, 1)
        assert tiles["size"] == max(g.rows, g.cols)
    assert "geo" not in meta


# ---------------------------------------------------------------- heights


@pytest.mark.parametrize("name", ["rand", "tiled", "unsplit", "holes", "adtri", "alt", "gap"])
def test_batch_heights_match_oracle(api, terrains, name):
    g = terrains[name]
    rng = random.Random(name)
    points = tl.special_points(g) + tl.random_points(g, 3000, rng, margin_cells=0.5)
    js = heights_json(api, name, points)
    bs = heights_binary(api, name, points)
    assert_matches_oracle(g, points, js)
    assert_matches_oracle(g, points, bs)
    # JSON numbers parsed with float() are the binary float64s bit for bit.
    for j, b in zip(js, bs):
        if j is None:
            assert math.isnan(b)
        else:
            assert struct.pack("<d", j) == struct.pack("<d", b)


def test_single_point_equals_batch_and_oracle(api, terrains):
    for name in ["rand", "tiled", "adtri", "alt", "holes"]:
        g = terrains[name]
        rng = random.Random(7)
        points = tl.random_points(g, 40, rng) + [g.sample_xz(g.rows - 1, g.cols - 1), g.sample_xz(0, 0)]
        batch = heights_binary(api, name, points)
        for (x, z), b in zip(points, batch):
            want = g.height(x, z)
            r = api.get(f"/v1/terrains/{name}/height", params={"x": repr(x), "z": repr(z)})
            if want is None:
                assert r.status_code == 404
                assert math.isnan(b)
                continue
            assert r.status_code == 200, r.text
            assert r.headers["Content-Type"] == JSON_CT
            body = r.json()
            assert set(body) == {"x", "z", "height"}
            assert body["x"] == x and body["z"] == z
            assert struct.pack("<d", body["height"]) == struct.pack("<d", b)
            assert tl.same_height(body["height"], want)


def test_hand_computed_heights(api, terrains):
    """A few points worked out by hand from the stored samples."""
    g = terrains["rand"]
    A, B, C, D = (g.value(3, 4), g.value(3, 5), g.value(4, 4), g.value(4, 5))
    x0, z0 = g.sample_xz(3, 4)
    cases = {
        (x0, z0): A,                                   # a sample
        (x0 + g.dx, z0): B,
        (x0, z0 - g.dz): C,
        (x0 + g.dx, z0 - g.dz): D,
        (x0 + 0.5 * g.dx, z0): A + 0.5 * (B - A),      # top edge midpoint
        (x0 + 0.5 * g.dx, z0 - 0.5 * g.dz): None,      # on the B-C diagonal: (B + C) / 2 either way
    }
    for (x, z), want in cases.items():
        got = api.get("/v1/terrains/rand/height", params={"x": repr(x), "z": repr(z)}).json()["height"]
        if want is None:
            assert got == pytest.approx((B + C) / 2, abs=1e-9)
        else:
            assert got == want


def test_far_edges_and_corners_have_heights(api, terrains):
    g = terrains["rand"]
    b = g.bounds()
    corners = {(b["min_x"], b["max_z"]): g.value(0, 0), (b["max_x"], b["max_z"]): g.value(0, g.cols - 1),
               (b["min_x"], b["min_z"]): g.value(g.rows - 1, 0),
               (b["max_x"], b["min_z"]): g.value(g.rows - 1, g.cols - 1)}
    for (x, z), want in corners.items():
        r = api.get("/v1/terrains/rand/height", params={"x": repr(x), "z": repr(z)})
        assert r.status_code == 200, (x, z, r.text)
        assert r.json()["height"] == want
    # Within 1e-9 cells outside: on the boundary. 1e-6 cells outside: out of bounds.
    r = api.get("/v1/terrains/rand/height", params={"x": repr(b["max_x"] + 0.5e-9 * g.dx), "z": "0"})
    assert r.status_code == 200
    r = api.get("/v1/terrains/rand/height", params={"x": repr(b["max_x"] + 1e-6 * g.dx), "z": "0"})
    assert r.status_code == 404 and r.json()["error"]["code"] == "out_of_bounds"


@pytest.mark.parametrize("cells,inside", [(0.9e-9, True), (2e-9, False), (1e-8, False)])
def test_boundary_tolerance_is_1e_9_cells(api, terrains, cells, inside):
    """API.md 1: within 1e-9 of a cell outside the boundary counts as on it (surface.cc compares
    cell coordinates with kBoundsEpsilonCells = 1e-9). rand's cells are 2.5 units wide, so 0.9e-9
    cells is 2.25e-9 units: a tolerance of 1e-9 in world units would put it outside; 2e-9 cells
    would pass a tolerance of 2.5e-9 cells (or 5e-9 units). Every edge and corner, each way out."""
    g = terrains["rand"]
    b = g.bounds()
    ox, oz = cells * g.dx, cells * g.dz
    z_mid, x_mid = 0.3 * g.dz, 0.3 * g.dx  # inside a cell, off every grid line
    cases = {  # (x, z) just outside -> the point on the boundary it must answer as
        (b["max_x"] + ox, z_mid): (b["max_x"], z_mid), (b["min_x"] - ox, z_mid): (b["min_x"], z_mid),
        (x_mid, b["max_z"] + oz): (x_mid, b["max_z"]), (x_mid, b["min_z"] - oz): (x_mid, b["min_z"]),
        (b["max_x"] + ox, b["min_z"] - oz): (b["max_x"], b["min_z"]),
        (b["min_x"] - ox, b["max_z"] + oz): (b["min_x"], b["max_z"]),
        (b["max_x"] + ox, b["max_z"] + oz): (b["max_x"], b["max_z"]),
        (b["min_x"] - ox, b["min_z"] - oz): (b["min_x"], b["min_z"]),
    }
    for (x, z), (bx, bz) in cases.items():
        r = api.get("/v1/terrains/rand/height", params={"x": repr(x), "z": repr(z)})
        if inside:
            want = g.height(bx, bz)
            assert want is not None and g.height(x, z) == want
            assert r.status_code == 200, (x, z, r.text)
            assert r.json()["height"] == want, (x, z, r.json(), want)
        else:
            assert g.height(x, z) is None
            assert r.status_code == 404, (x, z, r.text)
            assert r.json()["error"]["code"] == "out_of_bounds", (x, z, r.text)
    # Corner heights are the corner samples themselves.
    if inside:
        r = api.get("/v1/terrains/rand/height", params={"x": repr(b["max_x"] + ox), "z": repr(b["min_z"] - oz)})
        assert r.json()["height"] == g.value(g.rows - 1, g.cols - 1)


def test_tiles_answer_as_the_unsplit_heightmap(api, terrains):
    g = terrains["tiled"]
    step = g.tile_size - 1
    pts = []
    # Along the seams and around the shared tile corner, densely.
    for k in range(0, 20 * (g.cols - 1) + 1):
        f = k / 20
        x = g.bounds()["min_x"] + f * g.dx
        _, zs = g.sample_xz(step, 0)
        pts += [(x, zs), (x, zs + 0.3 * g.dz), (x, zs - 0.3 * g.dz)]
        xs, _ = g.sample_xz(0, step)
        z = g.bounds()["max_z"] - f * g.dz
        pts += [(xs, z), (xs + 0.3 * g.dx, z), (xs - 0.3 * g.dx, z)]
    assert heights_binary(api, "tiled", pts) == heights_binary(api, "unsplit", pts)
    assert_matches_oracle(g, pts, heights_json(api, "tiled", pts))


def test_no_data_sample_makes_holes(api, terrains):
    g = terrains["holes"]
    x, z = g.sample_xz(4, 4)  # the no-data sample
    for dx, dz in [(0, 0), (0.3, 0.1), (-0.3, -0.1), (0.1, 0.3)]:
        r = api.get("/v1/terrains/holes/height", params={"x": x + dx, "z": z + dz})
        assert r.status_code == 404
        assert r.headers["Content-Type"] == JSON_CT
        assert r.json()["error"]["code"] == "no_data"
        assert r.json()["error"]["message"]
    hs = heights_json(api, "holes", [[x, z], [x - 2.3, z + 1.1]])
    assert hs[0] is None and hs[1] is not None


def test_missing_tile_is_a_hole(api, terrains):
    g = terrains["gap"]
    x, z = g.sample_xz(6, 2)  # inside tile (1, 0), which is left out
    r = api.get("/v1/terrains/gap/height", params={"x": x, "z": z})
    assert r.status_code == 404 and r.json()["error"]["code"] == "no_data"
    x, z = g.sample_xz(2, 6)
    assert api.get("/v1/terrains/gap/height", params={"x": x, "z": z}).status_code == 200


def test_many_points_binary(api, terrains):
    g = terrains["rand"]
    rng = random.Random(99)
    n = 200_000
    points = tl.random_points(g, n, rng, margin_cells=0.2)
    hs = heights_binary(api, "rand", points)
    assert len(hs) == n
    assert_matches_oracle(g, points, hs)
    assert any(math.isnan(h) for h in hs) and not all(math.isnan(h) for h in hs)
    # The JSON route on the same points agrees bit for bit (parsed with float()).
    js = heights_json(api, "rand", points[:50_000])
    assert all((j is None and math.isnan(b)) or struct.pack("<d", j) == struct.pack("<d", b)
               for j, b in zip(js, hs))


def test_batch_bad_points_are_null(api, terrains):
    g = terrains["rand"]
    pts = [[0, 0], [1e308, 0], [0, -1e308], [1e4, 1e4], [1e400, 0], [-1e400, 5], [0, 1e-400]]
    body = json.dumps({"points": pts[:4]})[:-2] + ", [1e400, 0], [-1e400, 5], [0, 1e-400]]}"
    r = api.post("/v1/terrains/rand/heights", data=body, headers={"Content-Type": "application/json"})
    assert r.status_code == 200, r.text
    hs = r.json()["heights"]
    assert hs[0] == g.height(0, 0)
    assert hs[1:6] == [None] * 5
    assert hs[6] == g.height(0, 0)
    # Binary: NaN and infinities are points too; their answer is NaN.
    pts = [(0.0, 0.0), (math.nan, 0.0), (math.inf, 0.0), (0.0, -math.inf), (1e308, 1e308), (0.0, 0.0)]
    out = heights_binary(api, "rand", pts)
    assert out[0] == g.height(0, 0) == out[5]
    assert all(math.isnan(h) for h in out[1:5])


def test_empty_batches(api):
    assert heights_json(api, "rand", []) == []
    r = api.post("/v1/terrains/rand/heights", data=b"", headers={"Content-Type": "application/octet-stream"})
    assert r.status_code == 200 and r.content == b""


def test_json_body_variants_accepted(api, terrains):
    g = terrains["rand"]
    want = g.height(1.25, -3.5)
    for body, ctype in [
        ('{"points":[[1.25,-3.5]]}', "application/json"),
        (' \n{ "points" : [ [ 1.25 , -3.5 ] ] }\t\n', "application/json; charset=utf-8"),
        ('{"points":[[125e-2,-35E-1]]}', "Application/JSON"),
        ('{"points":[[1.25,-3.5]]}', None),
    ]:
        headers = {"Content-Type": ctype} if ctype else {}
        r = api.post("/v1/terrains/rand/heights", data=body.encode(), headers=headers)
        assert r.status_code == 200, (body, ctype, r.text)
        assert r.json() == {"heights": [want]}


def test_query_number_forms(api, terrains):
    g = terrains["rand"]
    for x, z, want in [("1e0", "-0", (1.0, 0.0)), ("-12.5", "2.5E1", (-12.5, 25.0)), ("0.0", "1E+1", (0.0, 10.0))]:
        r = api.get("/v1/terrains/rand/height", params={"x": x, "z": z})
        assert r.status_code == 200, (x, z, r.text)
        assert r.json()["height"] == g.height(*want)


# ---------------------------------------------------------------- metrics


METRIC_LINE = re.compile(r'^([a-zA-Z_:][a-zA-Z0-9_:]*)(\{(?:[a-zA-Z_][a-zA-Z0-9_]*="(?:[^"\\]|\\.)*",?)*\})? (\S+)$')


def read_metrics(api):
    r = api.get("/metrics")
    assert r.status_code == 200
    assert r.headers["Content-Type"].startswith("text/plain")
    samples = {}
    types = {}
    for line in r.text.splitlines():
        if not line:
            continue
        if line.startswith("# TYPE "):
            _, _, name, kind = line.split(" ", 3)
            types[name] = kind
            continue
        if line.startswith("#"):
            assert line.startswith("# HELP "), line
            continue
        m = METRIC_LINE.match(line)
        assert m, f"not Prometheus text: {line!r}"
        key = m.group(1) + (m.group(2) or "")
        assert key not in samples, f"series repeated (a scrape fails on it): {key}"
        samples[key] = float(m.group(3))
    return samples, types


def test_metrics_of_get_and_post_on_one_path_are_one_series(api):
    """GET and POST of a compatibility route share its template: one series, counting both."""
    before, _ = read_metrics(api)
    api.get("/api/v1/lookup", params={"locations": "36.5,-84.2"})
    api.post("/api/v1/lookup", json={"locations": [{"latitude": 36.5, "longitude": -84.2}]})
    api.get("/v1/rand", params={"locations": "36.5,-84.2"})
    api.post("/v1/rand", json={"locations": "36.5,-84.2"})
    after, _ = read_metrics(api)  # asserts every series once

    def requests_of(samples, route):
        return sum(v for k, v in samples.items()
                   if k.startswith("terrain_http_requests_total{") and f'route="{route}"' in k)

    for route in ["/api/v1/lookup", "/v1/{terrain}"]:
        assert requests_of(after, route) - requests_of(before, route) == 2, route


def test_metrics_counters_rise(api, terrains):
    before, types = read_metrics(api)
    assert types.get("terrain_http_requests_total") == "counter"
    assert types.get("terrain_http_request_duration_seconds") == "histogram"
    assert types.get("terrain_points_served_total") == "counter"
    for name in ["terrain_tile_cache_hits_total", "terrain_tile_cache_misses_total"]:
        assert types.get(name) == "counter" and name in before
    assert types.get("terrain_tile_bytes_resident") == "gauge"
    if not tl.server_is_sanitized():  # a sanitizer's allocator has no mallinfo2
        assert types.get("terrain_heap_bytes_in_use") == "gauge"
        assert before["terrain_heap_bytes_in_use"] > 0
    assert before['terrain_tile_bytes_resident{terrain="rand"}'] == 29 * 37 * 4

    n_ok, n_missing, n_batch, per_batch = 25, 3, 4, 500
    started = time.monotonic()  # every request of the height route below is handled after this
    for i in range(n_ok):
        assert api.get("/v1/terrains/adtri/height", params={"x": i * 0.1, "z": 0}).status_code == 200
    for _ in range(n_missing):
        assert api.get("/v1/terrains/adtri/height", params={"x": 1}).status_code == 400
    pts = tl.random_points(terrains["adtri"], per_batch, random.Random(3))
    for _ in range(n_batch):
        heights_binary(api, "adtri", pts)
    elapsed = time.monotonic() - started  # ... and before this
    after, _ = read_metrics(api)

    def delta(key):
        return after.get(key, 0) - before.get(key, 0)

    height = '{route="/v1/terrains/{name}/height",status="200"}'
    assert delta("terrain_http_requests_total" + height) == n_ok
    assert delta('terrain_http_requests_total{route="/v1/terrains/{name}/height",status="400"}') == n_missing
    assert delta('terrain_http_requests_total{route="/v1/terrains/{name}/heights",status="200"}') == n_batch
    assert delta('terrain_points_served_total{route="/v1/terrains/{name}/height"}') == n_ok
    assert delta('terrain_points_served_total{route="/v1/terrains/{name}/heights"}') == n_batch * per_batch
    assert delta('terrain_http_requests_total{route="/metrics",status="200"}') == 1
    # Histogram: cumulative buckets, +Inf == count == all requests of the route.
    route = 'route="/v1/terrains/{name}/height"'
    buckets = sorted(((float(k.split('le="')[1].rstrip('"}').replace("+Inf", "inf")), v) for k, v in after.items()
                      if k.startswith("terrain_http_request_duration_seconds_bucket{" + route)))
    assert buckets and buckets[-1][0] == math.inf
    assert all(a[1] <= b[1] for a, b in zip(buckets, buckets[1:]))
    count = after["terrain_http_request_duration_seconds_count{" + route + "}"]
    assert buckets[-1][1] == count
    assert count - before.get("terrain_http_request_duration_seconds_count{" + route + "}", 0) == n_ok + n_missing
    # The latency sum grew by the 28 requests' handling time: more than nothing (each takes
    # microseconds), and no more than the wall time they were sent in (it is not, say, counted
    # in milliseconds as seconds, or summed over every route).
    key = "terrain_http_request_duration_seconds_sum{" + route + "}"
    grew = after[key] - before.get(key, 0)
    assert 0 < grew <= elapsed, (grew, elapsed)


# ---------------------------------------------------------------- openapi


SERVER_ROUTES = [("GET", "/healthz"), ("GET", "/readyz"), ("GET", "/metrics"), ("GET", "/openapi.json"),
                 ("GET", "/v1/terrains"), ("GET", "/v1/terrains/{name}"), ("GET", "/v1/terrains/{name}/height"),
                 ("POST", "/v1/terrains/{name}/heights")]


def test_openapi_document(api):
    r = api.get("/openapi.json")
    assert r.status_code == 200
    assert r.headers["Content-Type"] == JSON_CT
    doc = r.json()
    assert re.fullmatch(r"3\.\d+\.\d+", doc["openapi"])
    assert doc["info"]["title"] and doc["info"]["version"]
    paths = doc["paths"]
    for method, path in SERVER_ROUTES:
        assert path in paths, f"{path} is served but missing from /openapi.json"
        assert method.lower() in paths[path], f"{method} {path} is served but not documented"
    # Whatever else of the spec's routes answers must be documented too.
    for method, path in [("POST", "/v1/terrains/{name}/place"), ("POST", "/v1/terrains/{name}/profile"),
                         ("POST", "/v1/terrains/{name}/raycast"), ("GET", "/v1/terrains/{name}/mesh"),
                         ("GET", "/v1/terrains/{name}/hillshade.png"), ("GET", "/api/v1/lookup"),
                         ("POST", "/api/v1/lookup")]:
        r = api.request(method, path.replace("{name}", "rand"), **({"json": {}} if method == "POST" else {}))
        answered = not (r.status_code == 404 and r.headers.get("Content-Type", "").startswith("application/json")
                        and r.json().get("error", {}).get("code") == "not_found")
        if answered:
            assert method.lower() in paths.get(path, {}), f"{method} {path} answers {r.status_code} but is not in /openapi.json"
    for path, ops in paths.items():
        concrete = path.replace("{name}", "rand")
        for method in ops:
            if method not in ("get", "post", "put", "patch", "delete", "head", "options"):
                continue
            kw = {"json": {"points": [[0, 0]]}} if method == "post" else {"params": {"x": 0, "z": 0}}
            if "/height" not in path and method == "get":
                kw = {}
            r = api.request(method.upper(), concrete, **kw)
            assert r.status_code not in (404, 405), f"{method.upper()} {path} is documented but answers {r.text}"


def test_openapi_refs_resolve(api):
    doc = api.get("/openapi.json").json()

    def walk(node):
        if isinstance(node, dict):
            for k, v in node.items():
                if k == "$ref":
                    assert v.startswith("#/"), v
                    target = doc
                    for part in v[2:].split("/"):
                        assert part in target, f"unresolved $ref {v}"
                        target = target[part]
                else:
                    walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)

    walk(doc)
