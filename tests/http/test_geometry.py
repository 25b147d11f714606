"""API.md section 4's geometry routes against the real server: place, profile
and raycast, checked against oracles written from the seed's cell/triangle
rule in terrain_testlib (face normals from the triangle's three vertices, a
brute-force ray/triangle intersection over every face, dense sampling of a
disc)."""
from __future__ import annotations

import json
import math
import random
import shutil
import tempfile
from pathlib import Path

import pytest

import terrain_testlib as tl
from conftest import LIMIT_POINTS, Api

JSON_CT = "application/json; charset=utf-8"


def assert_error(r, status, code):
    assert r.status_code == status, f"expected {status} {code}, got {r.status_code}: {r.text[:300]}"
    assert r.headers["Content-Type"] == JSON_CT, r.headers
    body = r.json()
    assert set(body) == {"error"} and set(body["error"]) == {"code", "message"}, body
    assert body["error"]["code"] == code, body
    assert isinstance(body["error"]["message"], str) and body["error"]["message"].strip(), body
    return body["error"]["message"]


def post_ok(api, name, route, body):
    r = api.post(f"/v1/terrains/{name}/{route}", json=body)
    assert r.status_code == 200, r.text[:500]
    assert r.headers["Content-Type"] == JSON_CT
    return r.json()


def place(api, name, objects):
    out = post_ok(api, name, "place", {"objects": objects})
    assert set(out) == {"placements"}
    assert len(out["placements"]) == len(objects)
    return out["placements"]


def profile(api, name, body):
    out = post_ok(api, name, "profile", body)
    assert set(out) == {"samples"}
    return out["samples"]


def raycast(api, name, rays):
    out = post_ok(api, name, "raycast", {"rays": rays})
    assert set(out) == {"hits"}
    assert len(out["hits"]) == len(rays)
    return out["hits"]


def close(a, b, tol):
    return abs(a - b) <= tol * max(1.0, abs(b))


def vclose(a, b, tol):
    return len(a) == len(b) and all(abs(x - y) <= tol * max(1.0, abs(y)) for x, y in zip(a, b))


def slope_of(n):
    return math.degrees(math.atan2(math.hypot(n[0], n[2]), n[1]))


# ------------------------------------------------------------------ terrains of this module


@pytest.fixture(scope="module")
def hill(tmp_path_factory):
    """A smooth Gaussian hill (peak 30 at the centre, exactly flat 0 from r ~ 15 on) on its own server."""
    g = tl.gaussian_hill_grid("hill", 41, 41, peak=30.0, sigma=4.0, spacing=1.0)
    tl.write_terrain(tmp_path_factory.mktemp("hill") / "hill", g)
    server = tl.Server([g.manifest_path])
    a = Api(server)
    yield g, a
    a.session.close()
    server.cleanup()


def inside_points(grid, n, rng, margin=0.0):
    b = grid.bounds()
    return [(rng.uniform(b["min_x"] + margin, b["max_x"] - margin), rng.uniform(b["min_z"] + margin, b["max_z"] - margin))
            for _ in range(n)]


def edge_points(grid):
    """Samples, the owned diagonals and edges, and the far edges and corners (all in bounds)."""
    return [p for p in tl.special_points(grid) if grid.height(*p) is not None]


# ------------------------------------------------------------------ place: radius 0


def check_placed(grid, obj, p):
    x, z = obj["x"], obj["z"]
    want_h = grid.height(x, z)
    assert want_h is not None
    assert p["ok"] is True, (obj, p)
    assert set(p) == {"id", "ok", "position", "normal", "slope_deg", "rotation"}, p
    px, py, pz = p["position"]
    assert px == x and pz == z, (obj, p)
    assert tl.same_height(py, want_h + obj.get("offset", 0.0)), (obj, p, want_h)
    n = p["normal"]
    assert abs(math.sqrt(sum(c * c for c in n)) - 1.0) <= 1e-12, p
    assert n[1] > 0, p
    want_n = tl.face_normal(grid, x, z)
    assert vclose(n, want_n, 1e-12), (obj, n, want_n)
    assert p["slope_deg"] == pytest.approx(slope_of(want_n), abs=1e-9), (obj, p)
    assert p["slope_deg"] == pytest.approx(math.degrees(math.acos(min(1.0, n[1]))), abs=1e-6), (obj, p)
    q = p["rotation"]
    if obj.get("align") == "normal":
        assert abs(math.sqrt(sum(c * c for c in q)) - 1.0) <= 1e-12, p
        assert vclose(tl.quat_rotate(q, (0.0, 1.0, 0.0)), n, 1e-12), (obj, q, n)
    else:
        assert q == [0, 0, 0, 1], p


@pytest.mark.parametrize("name", ["rand", "adtri", "alt", "tiled", "holes"])
def test_place_radius0_matches_oracle(api, terrains, name):
    g = terrains[name]
    rng = random.Random("place-" + name)
    pts = edge_points(g) + [p for p in inside_points(g, 300, rng) if g.height(*p) is not None]
    objects = []
    for k, (x, z) in enumerate(pts):
        o = {"id": k, "x": x, "z": z}
        if k % 3:
            o["offset"] = rng.choice([0.0, 2.0, -1.25, rng.uniform(-50, 50)])
        if k % 4 == 1:
            o["align"] = "normal"
        elif k % 4 == 2:
            o["align"] = "up"
        objects.append(o)
    got = place(api, name, objects)
    for o, p in zip(objects, got):
        assert p["id"] == o["id"]
        check_placed(g, o, p)


def test_place_on_hill_flat_ground_and_slopes(hill):
    g, a = hill
    objects = [{"id": "flat", "x": -19.5, "z": 19.25, "align": "normal"},  # far from the hill: flat 0
               {"id": "peak", "x": 0.0, "z": 0.0, "align": "normal", "offset": 2.0},
               {"id": "flank", "x": 5.3, "z": -2.7, "align": "normal"}]
    got = place(a, "hill", objects)
    for o, p in zip(objects, got):
        check_placed(g, o, p)
    assert got[0]["normal"] == [0, 1, 0] and got[0]["slope_deg"] == 0 and got[0]["rotation"] == [0, 0, 0, 1]
    assert got[1]["position"][1] == g.value(20, 20) + 2.0
    assert got[2]["slope_deg"] > 10


def test_place_id_is_echoed_for_any_json_value(api, terrains):
    ids = ["tree-17", "", "ü→🌲 \"quoted\" \\ \n", 17, -3, 0, 2.5, 1e300, 12345678901234567890, True, False,
           None, [], [1, "two", {"three": 3}], {}, {"a": {"b": [None, 1.5]}}]
    objects = [{"id": i, "x": 0.0, "z": 0.0} for i in ids] + [{"x": 0.0, "z": 0.0}]
    got = place(api, "rand", objects)
    for i, p in zip(ids, got):
        assert p["id"] == i and type(p["id"]) is type(i), (i, p)
    assert "id" in got[-1] and got[-1]["id"] is None
    # Failed placements echo the id too.
    got = place(api, "rand", [{"id": {"k": [1]}, "x": 1e6, "z": 0}])
    assert got == [{"id": {"k": [1]}, "ok": False, "reason": "out_of_bounds"}]


def test_place_failures_in_one_batch(api, terrains):
    g = terrains["holes"]
    b = g.bounds()
    hole_x, hole_z = g.sample_xz(4, 4)  # the no-data sample
    # A steep face: its slope from the oracle, then a limit just below and just above it.
    x, z = g.sample_xz(2, 2)
    x, z = x + 0.3 * g.dx, z - 0.2 * g.dz
    slope = slope_of(tl.face_normal(g, x, z))
    assert slope > 5
    objects = [
        {"id": "ok", "x": x, "z": z},
        {"id": "steep", "x": x, "z": z, "max_slope_deg": slope - 0.5},
        {"id": "oob-east", "x": b["max_x"] + 0.01, "z": 0.0},
        {"id": "oob-far", "x": -1e6, "z": 1e6},
        {"id": "hole", "x": hole_x + 0.1, "z": hole_z - 0.2},
        {"id": "just-ok", "x": x, "z": z, "max_slope_deg": slope + 0.5},
        {"id": "corner-hole", "x": b["min_x"], "z": b["max_z"]},  # sample (0, 0) is no-data
        {"id": "flat-limit", "x": x, "z": z, "max_slope_deg": 0},
    ]
    got = place(api, "holes", objects)
    assert [p["id"] for p in got] == [o["id"] for o in objects]
    check_placed(g, objects[0], got[0])
    assert got[1] == {"id": "steep", "ok": False, "reason": "too_steep"}
    assert got[2] == {"id": "oob-east", "ok": False, "reason": "out_of_bounds"}
    assert got[3] == {"id": "oob-far", "ok": False, "reason": "out_of_bounds"}
    assert got[4] == {"id": "hole", "ok": False, "reason": "no_data"}
    check_placed(g, objects[5], got[5])
    assert got[6] == {"id": "corner-hole", "ok": False, "reason": "no_data"}
    assert got[7] == {"id": "flat-limit", "ok": False, "reason": "too_steep"}


def test_place_huge_coordinates_do_not_fail_the_batch(api, terrains):
    """API.md: batch routes never fail for one bad point. 1e308 is a finite JSON
    number far outside the terrain: that object is out_of_bounds, the rest placed."""
    g = terrains["rand"]
    objects = [{"id": 0, "x": 0.0, "z": 0.0}, {"id": 1, "x": 1e308, "z": 0.0}, {"id": 2, "x": 0.0, "z": -1e300},
               {"id": 3, "x": 1e300, "z": 1e300, "radius": 1.0}, {"id": 4, "x": 1.0, "z": 1.0}]
    r = api.post("/v1/terrains/rand/place", json={"objects": objects})
    assert r.status_code == 200, r.text[:300]
    got = r.json()["placements"]
    check_placed(g, objects[0], got[0])
    for p, o in zip(got[1:4], objects[1:4]):
        assert p == {"id": o["id"], "ok": False, "reason": "out_of_bounds"}, p
    check_placed(g, objects[4], got[4])


# ------------------------------------------------------------------ place: radius > 0


def test_place_request_of_many_large_discs_is_413_and_fewer_are_placed(tmp_path_factory):
    """Each disc is bounded (kMaxDiscCells); the discs of one request are too, together."""
    rng = random.Random(31)
    g = tl.random_grid("discs", 1101, 1101, rng, "f32le", lo=0, hi=50, dx=1.0, dz=1.0)
    tl.write_terrain(tmp_path_factory.mktemp("discs"), g)
    server = tl.Server([g.manifest_path])
    try:
        api = Api(server)
        disc = {"x": 0.0, "z": 0.0, "radius": 450.0}  # 900 x 900 cells: 810 000
        r = api.post("/v1/terrains/discs/place", json={"objects": [disc] * 21})  # 17 M cells in all
        assert r.status_code == 413, r.text[:300]
        assert r.json()["error"]["code"] == "too_many_points"
        assert "cells in all" in r.json()["error"]["message"]
        # (20 of them, 16.2 M cells, are within; placing them takes seconds, longer under the
        # sanitizers, so two are placed here.)
        r = api.post("/v1/terrains/discs/place", json={"objects": [disc] * 2})
        assert r.status_code == 200, r.text[:300]
        assert all(p["ok"] for p in r.json()["placements"])
        # A disc past the limit of one disc is refused as such (400), not counted toward the request's.
        huge = {"x": 0.0, "z": 0.0, "radius": 540.0}  # 1080 x 1080 cells: past 1 048 576
        r = api.post("/v1/terrains/discs/place", json={"objects": [huge] * 17})
        assert r.status_code == 400, r.text[:300]
        assert r.json()["error"]["code"] == "invalid_parameter" and "radius" in r.json()["error"]["message"]
        # The first such disc is named.
        small = {"x": 0.0, "z": 0.0, "radius": 5.0}
        r = api.post("/v1/terrains/discs/place", json={"objects": [small, small, huge, huge]})
        assert r.status_code == 400, r.text[:300]
        assert r.json()["error"]["message"].startswith("objects[2].radius covers more than 1048576 cells"), r.text
        # Discs that leave the terrain do no work and do not count.
        far = {"x": 0.0, "z": 0.0, "radius": 1e300}
        r = api.post("/v1/terrains/discs/place", json={"objects": [far] * 1000})
        assert r.status_code == 200, r.text[:300]
        assert {p["reason"] for p in r.json()["placements"]} == {"out_of_bounds"}
        api.session.close()
    finally:
        server.cleanup()


def test_raycast_request_that_may_walk_too_many_cells_is_413():
    """A ray walks at most rows + cols cells; the rays of one request are bounded together."""
    rng = random.Random(32)
    g = tl.random_grid("rays", 1001, 1001, rng, "f32le", lo=0, hi=50, dx=1.0, dz=1.0)
    folder = Path(tempfile.mkdtemp(prefix="rays-"))
    try:
        tl.write_terrain(folder, g)
        server = tl.Server([g.manifest_path])
        try:
            api = Api(server)
            across = {"origin": [-600.0, 25.0, 0.5], "direction": [1, 0, 0]}  # inside the height range: 1000 cells
            r = api.post("/v1/terrains/rays/raycast", json={"rays": [across] * 70_000})  # 70 M cells
            assert r.status_code == 413, r.text[:300]
            assert r.json()["error"]["code"] == "too_many_points"
            assert "cells in all" in r.json()["error"]["message"]
            down = {"origin": [0.5, 100.0, 0.5], "direction": [0, -1, 0]}  # one cell each
            r = api.post("/v1/terrains/rays/raycast", json={"rays": [down] * 7_000})
            assert r.status_code == 200, r.text[:300]
            assert all(h["hit"] for h in r.json()["hits"])
            short = dict(across, max_distance=110.0)  # 10 cells of the grid each: the same many pass
            r = api.post("/v1/terrains/rays/raycast", json={"rays": [short] * 70_000})
            assert r.status_code == 200, r.text[:300]
            api.session.close()
        finally:
            server.cleanup()
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def test_place_tiny_disc_on_the_edge_tolerance_or_a_grid_line_is_the_centre_height(api, terrains):
    """A disc too small to reach a face still has ground: the centre's (JSON stays finite)."""
    g = terrains["rand"]
    b = api.get("/v1/terrains/rand").json()["bounds"]
    cell = g.dx
    objects = [{"x": b["min_x"] - 0.4e-9 * cell, "z": b["min_z"] - 0.4e-9 * cell, "radius": 1e-12},
               {"x": b["min_x"] + 3 * cell, "z": (b["min_z"] + b["max_z"]) / 2, "radius": 5e-324},
               {"x": -5e-324, "z": 1e-9, "radius": 5e-324}]
    r = api.post("/v1/terrains/rand/place", json={"objects": objects})
    assert r.status_code == 200, r.text[:300]
    for o, p in zip(objects, r.json()["placements"]):
        h = api.get("/v1/terrains/rand/height", params={"x": repr(o["x"]), "z": repr(o["z"])})
        if h.status_code != 200:
            assert not p["ok"], p
            continue
        assert p["ok"], p
        height = h.json()["height"]
        # Height snaps to grid lines within 1e-9 cells and the disc's faces do not: equal to that.
        assert p["position"][1] == p["ground_max"], p
        assert p["ground_min"] - 1e-6 <= height <= p["ground_max"] + 1e-6, (o, p, height)
        assert p["ground_max"] - p["ground_min"] < 1e-6, p


def disc_extremes(grid, x, z, r, rim_samples):
    """Heights over the disc by dense sampling (every vertex inside, the rim, random interior
    points) and a rigorous bound on how far the true extremes can lie beyond them."""
    rng = random.Random(f"{x},{z},{r}")
    pts = [(x + r * math.cos(2 * math.pi * k / rim_samples), z + r * math.sin(2 * math.pi * k / rim_samples))
           for k in range(rim_samples)]
    pts += [(x + rr * math.cos(a), z + rr * math.sin(a))
            for rr, a in ((r * math.sqrt(rng.random()), rng.uniform(0, 2 * math.pi)) for _ in range(500))]
    pts.append((x, z))
    lip = 0.0
    for i in range(grid.rows):
        for j in range(grid.cols):
            vx, vz = grid.sample_xz(i, j)
            if math.hypot(vx - x, vz - z) <= r:
                pts.append((vx, vz))
            if i < grid.rows - 1 and j < grid.cols - 1 and abs(vx + 0.5 * grid.dx - x) <= r + grid.dx \
                    and abs(vz - 0.5 * grid.dz - z) <= r + grid.dz:
                for tri in tl.cell_faces(grid, i, j):
                    if tri is not None:
                        lip = max(lip, tl.face_gradient(tri))
    hs = [grid.height(px, pz) for px, pz in pts]
    hs = [h for h in hs if h is not None]
    # A piecewise-linear surface takes its extremes over a disc at a vertex inside it or on
    # the rim; every rim point is within pi*r/rim_samples of a rim sample.
    return min(hs), max(hs), lip * math.pi * r / rim_samples


@pytest.mark.parametrize("name,radius", [("hill", 4.0), ("hill", 0.3), ("rand", 3.1), ("adtri", 1.7),
                                         ("alt", 1.1), ("tiled", 2.5)])
def test_place_radius_is_the_highest_ground_under_the_disc(api, terrains, hill, name, radius):
    g, a = hill if name == "hill" else (terrains[name], api)
    rng = random.Random(f"disc-{name}-{radius}")
    centres = inside_points(g, 8, rng, margin=radius + 0.01)
    if name == "hill":
        centres += [(0.0, 0.0), (radius * 0.5, -radius * 0.25), (-12.0, 3.0)]
    objects = [{"id": k, "x": x, "z": z, "radius": radius, "offset": 1.5, "align": "normal"}
               for k, (x, z) in enumerate(centres)]
    got = place(a, name, objects)
    for o, p in zip(objects, got):
        assert p["ok"] is True, (o, p)
        assert set(p) == {"id", "ok", "position", "normal", "slope_deg", "rotation", "ground_min", "ground_max"}
        lo, hi, slack = disc_extremes(g, o["x"], o["z"], radius, 20000 if name != "hill" else 4000)
        eps = 1e-9 * max(1.0, abs(hi))
        centre_h = g.height(o["x"], o["z"])
        assert p["ground_min"] <= centre_h + eps and p["ground_max"] >= centre_h - eps
        assert hi - eps <= p["ground_max"] <= hi + slack + eps, (o, p["ground_max"], hi, slack)
        assert lo - slack - eps <= p["ground_min"] <= lo + eps, (o, p["ground_min"], lo, slack)
        assert p["position"][1] == p["ground_max"] + 1.5
        assert p["position"][0] == o["x"] and p["position"][2] == o["z"]
        # Normal, slope and rotation are still those of the face under the centre.
        assert vclose(p["normal"], tl.face_normal(g, o["x"], o["z"]), 1e-12)
        assert vclose(tl.quat_rotate(p["rotation"], (0, 1, 0)), p["normal"], 1e-12)
    if name == "hill":
        # On the peak the highest ground under the disc is the peak sample itself.
        peak = next(p for o, p in zip(objects, got) if (o["x"], o["z"]) == (0.0, 0.0))
        assert peak["ground_max"] == g.value(20, 20)


def test_place_radius_disc_leaving_the_terrain_or_touching_a_hole(api, terrains, hill):
    g, a = hill
    b = g.bounds()
    got = place(a, "hill", [{"id": "in", "x": b["max_x"] - 2.0, "z": 0.0, "radius": 2.0},
                            {"id": "out", "x": b["max_x"] - 2.0, "z": 0.0, "radius": 2.01}])
    assert got[0]["ok"] is True and got[0]["ground_min"] == 0 and got[0]["ground_max"] >= 0
    assert got[1] == {"id": "out", "ok": False, "reason": "out_of_bounds"}
    h = terrains["holes"]
    x, z = h.sample_xz(4, 4)
    # A centre with data, two cells from the hole; a disc reaching into the hole's faces.
    cx, cz = x - 1.6 * h.dx, z + 0.1
    assert h.height(cx, cz) is not None
    got = place(api, "holes", [{"id": 1, "x": cx, "z": cz, "radius": 0.2}, {"id": 2, "x": cx, "z": cz, "radius": 1.0}])
    assert got[0]["ok"] is True, got
    assert got[1] == {"id": 2, "ok": False, "reason": "no_data"}


# ------------------------------------------------------------------ place: errors


@pytest.mark.parametrize("body,code", [
    ({"objects": [{"x": 0, "z": 0, "colour": "red"}]}, "invalid_parameter"),
    ({"objects": [{"x": 0, "z": 0}], "extra": 1}, "invalid_parameter"),
    ({"objects": [{"x": 0, "z": 0, "align": "sideways"}]}, "invalid_parameter"),
    ({"objects": [{"x": 0, "z": 0, "align": 1}]}, "invalid_parameter"),
    ({"objects": [{"x": 0, "z": 0, "radius": -1}]}, "invalid_parameter"),
    ({"objects": [{"x": 0, "z": 0, "max_slope_deg": 100}]}, "invalid_parameter"),
    ({"objects": [{"x": 0, "z": 0, "max_slope_deg": -1}]}, "invalid_parameter"),
    ({"objects": [{"x": "0", "z": 0}]}, "invalid_parameter"),
    ({"objects": [{"x": 0, "z": 0, "offset": "2"}]}, "invalid_parameter"),
    ({"objects": [[0, 0]]}, "invalid_parameter"),
    ({"objects": {"x": 0, "z": 0}}, "invalid_parameter"),
    ({"objects": [{"z": 0}]}, "missing_parameter"),
    ({"objects": [{"x": 0}]}, "missing_parameter"),
    ({"objects": [{"x": 0, "z": 0}, {"id": 2, "z": 1}]}, "missing_parameter"),
    ({}, "missing_parameter"),
])
def test_place_bad_body(api, body, code):
    assert_error(api.post("/v1/terrains/rand/place", json=body), 400, code)


@pytest.mark.parametrize("route", ["place", "profile", "raycast"])
@pytest.mark.parametrize("text", ["{", '{"objects": [', '{"objects": [{"x": NaN, "z": 0}]}', "", "nope"])
def test_geometry_invalid_json(api, route, text):
    r = api.post(f"/v1/terrains/rand/{route}", data=text.encode(), headers={"Content-Type": "application/json"})
    assert_error(r, 400, "invalid_json")


@pytest.mark.parametrize("route,body", [
    ("place", {"objects": [{"x": 0, "z": 0}]}),
    ("profile", {"path": [[0, 0], [1, 1]], "samples": 2}),
    ("raycast", {"rays": [{"origin": [0, 1e4, 0], "direction": [0, -1, 0]}]}),
])
def test_geometry_routes_media_type_and_unknown_terrain(api, route, body):
    r = api.post(f"/v1/terrains/rand/{route}", data=json.dumps(body).encode(), headers={"Content-Type": "text/plain"})
    assert_error(r, 415, "unsupported_media_type")
    assert_error(api.post(f"/v1/terrains/nosuch/{route}", json=body), 404, "unknown_terrain")
    r = api.get(f"/v1/terrains/rand/{route}")
    assert_error(r, 405, "method_not_allowed")


def test_place_too_many_objects(limits_api):
    ok = limits_api.post("/v1/terrains/rand/place", json={"objects": [{"x": 0, "z": 0}] * LIMIT_POINTS})
    assert ok.status_code == 200, ok.text[:300]
    assert len(ok.json()["placements"]) == LIMIT_POINTS
    r = limits_api.post("/v1/terrains/rand/place", json={"objects": [{"x": 0, "z": 0}] * (LIMIT_POINTS + 1)})
    assert_error(r, 413, "too_many_points")


# ------------------------------------------------------------------ profile


def polyline_length(path):
    return [0.0] + list(_accumulate(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(path, path[1:])))


def _accumulate(xs):
    total = 0.0
    for v in xs:
        total += v
        yield total


def check_profile_common(grid, path, samples):
    assert samples, "no samples"
    for s in samples:
        assert set(s) == {"x", "z", "distance", "height", "kind"}, s
        assert s["kind"] in ("sample", "vertex", "cell_edge"), s
    dists = [s["distance"] for s in samples]
    assert all(a < b for a, b in zip(dists, dists[1:])), "distances must increase"
    starts = polyline_length(path)
    total = starts[-1]
    # Every path vertex is a sample, at the Euclidean path length.
    for (vx, vz), d in zip(path, starts):
        hits = [s for s in samples if s["x"] == vx and s["z"] == vz and s["kind"] == "vertex"]
        assert hits, f"vertex {(vx, vz)} missing"
        assert close(hits[0]["distance"], d, 1e-12), (hits[0], d)
    assert samples[0]["distance"] == 0 and close(samples[-1]["distance"], total, 1e-12)
    for s in samples:
        px, pz = tl.path_point_at(path, s["distance"])
        assert abs(px - s["x"]) <= 1e-9 * max(1, total) and abs(pz - s["z"]) <= 1e-9 * max(1, total), (s, px, pz)
        assert tl.same_height(s["height"], grid.height(s["x"], s["z"])), (s, grid.height(s["x"], s["z"]))
    return starts


@pytest.mark.parametrize("name", ["rand", "alt", "holes"])
def test_profile_spacing(api, terrains, name):
    g = terrains[name]
    b = g.bounds()
    path = [[b["min_x"] + 0.3, b["max_z"] - 0.7], [0.4, 0.1], [b["max_x"] - 0.2, 0.3 * b["min_z"]],
            [b["max_x"] + 3 * g.dx, b["min_z"] - 2 * g.dz]]  # the last leg leaves the terrain
    spacing = 0.37 * g.dx
    samples = profile(api, name, {"path": path, "spacing": spacing})
    starts = check_profile_common(g, path, samples)
    assert {s["kind"] for s in samples} == {"sample", "vertex"}
    total = starts[-1]
    dists = [s["distance"] for s in samples]
    assert all(b - a <= spacing * (1 + 1e-12) for a, b in zip(dists, dists[1:]))
    spaced = [s["distance"] for s in samples if s["kind"] == "sample"]
    want = [k * spacing for k in range(int(total / spacing) + 1)]
    # Spaced samples stand every `spacing` from the start (a vertex may replace one it meets).
    assert all(abs(d / spacing - round(d / spacing)) < 1e-9 for d in spaced)
    assert len(spaced) >= len(want) - len(path) and len(spaced) <= len(want)
    assert any(s["height"] is None for s in samples) and any(s["height"] is not None for s in samples)


@pytest.mark.parametrize("n", [2, 3, 17, 250])
def test_profile_samples(api, terrains, n):
    g = terrains["tiled"]
    path = [[-20.0, 10.0], [5.5, -3.25], [30.0, 9.0]]
    samples = profile(api, "tiled", {"path": path, "samples": n})
    starts = check_profile_common(g, path, samples)
    total = starts[-1]
    step = total / (n - 1)
    # n evenly spaced samples over the whole path (first and last at the end vertices)...
    for k in range(n):
        assert any(abs(s["distance"] - k * step) <= 1e-9 * total for s in samples), k
    # ...plus the interior vertex, unless it coincides with one of them.
    assert len(samples) in (n, n + 1)
    assert samples[0]["kind"] == "vertex" and samples[-1]["kind"] == "vertex"


@pytest.mark.parametrize("name", ["rand", "adtri", "alt", "tiled", "gap"])
def test_profile_exact_is_piecewise_linear_between_samples(api, terrains, name):
    g = terrains[name]
    b = g.bounds()
    rng = random.Random("exact-" + name)
    path = [[b["min_x"], b["max_z"] - 0.31 * g.dz], [0.123, -0.456]]
    path += [list(p) for p in inside_points(g, 3, rng)]
    path.append([b["max_x"], b["min_z"]])
    path.append([b["max_x"], b["max_z"]])  # along the east edge
    samples = profile(api, name, {"path": path, "spacing": 5 * max(g.dx, g.dz), "exact": True})
    check_profile_common(g, path, samples)
    assert "cell_edge" in {s["kind"] for s in samples}
    # Every cell_edge sample lies on a grid line or on the cell's own diagonal.
    for s in samples:
        if s["kind"] != "cell_edge":
            continue
        c = (s["x"] + 0.5 * g.width) / g.dx
        d = (s["z"] - 0.5 * g.depth) / -g.dz
        on_grid = min(abs(c - round(c)), abs(d - round(d))) < 1e-9
        row, col = min(math.floor(d), g.rows - 2), min(math.floor(c), g.cols - 2)
        on_diag = (abs((c - col) + (d - row) - 1) < 1e-9) if tl.cell_uses_bc(g, row, col) else \
            abs((c - col) - (d - row)) < 1e-9
        assert on_grid or on_diag, s
    # Between consecutive samples the surface is linear: random points on the path agree
    # with linear interpolation of the two samples' heights.
    checked = 0
    for s0, s1 in zip(samples, samples[1:]):
        if s0["height"] is None or s1["height"] is None:
            continue
        for _ in range(4):
            u = rng.random()
            x, z = s0["x"] + u * (s1["x"] - s0["x"]), s0["z"] + u * (s1["z"] - s0["z"])
            want = g.height(x, z)
            if want is None:  # inside a hole face whose edges have data
                continue
            lerp = s0["height"] + u * (s1["height"] - s0["height"])
            assert abs(want - lerp) <= 1e-9 * max(1.0, abs(want)), (s0, s1, u, want, lerp)
            checked += 1
    assert checked > 100


def test_profile_without_exact_is_not_piecewise_linear(api, terrains):
    """The check above has teeth: with coarse spacing, interpolation between samples is wrong."""
    g = terrains["rand"]
    path = [[-20.0, -15.0], [25.0, 17.0]]
    samples = profile(api, "rand", {"path": path, "spacing": 3 * g.dx})
    worst = 0.0
    for s0, s1 in zip(samples, samples[1:]):
        mx, mz = 0.5 * (s0["x"] + s1["x"]), 0.5 * (s0["z"] + s1["z"])
        worst = max(worst, abs(g.height(mx, mz) - 0.5 * (s0["height"] + s1["height"])))
    assert worst > 1.0


@pytest.mark.parametrize("body,code", [
    ({"path": [[0, 0]], "spacing": 1}, "invalid_parameter"),
    ({"path": [], "samples": 3}, "invalid_parameter"),
    ({"path": [[0, 0], [1, 1]], "spacing": 1, "samples": 3}, "invalid_parameter"),
    ({"path": [[0, 0], [1, 1]]}, "missing_parameter"),
    ({"path": [[0, 0], [1, 1]], "samples": 1}, "invalid_parameter"),
    ({"path": [[0, 0], [1, 1]], "samples": 2.5}, "invalid_parameter"),
    ({"path": [[0, 0], [1, 1]], "samples": "3"}, "invalid_parameter"),
    ({"path": [[0, 0], [1, 1]], "spacing": 0}, "invalid_parameter"),
    ({"path": [[0, 0], [1, 1]], "spacing": -1}, "invalid_parameter"),
    ({"path": [[0, 0], [1, 1]], "spacing": 1, "exact": "yes"}, "invalid_parameter"),
    ({"path": [[0, 0], [1]], "spacing": 1}, "invalid_parameter"),
    ({"path": [[0, 0], [1, "a"]], "spacing": 1}, "invalid_parameter"),
    ({"path": [[0, 0], [1, 1]], "spacing": 1, "step": 1}, "invalid_parameter"),
    ({"spacing": 1}, "missing_parameter"),
])
def test_profile_bad_body(api, body, code):
    assert_error(api.post("/v1/terrains/rand/profile", json=body), 400, code)


def test_profile_too_many_samples(limits_api, terrains):
    path = [[-10.0, 0.0], [10.0, 0.0]]
    assert_error(limits_api.post("/v1/terrains/rand/profile", json={"path": path, "samples": LIMIT_POINTS + 1}),
                 413, "too_many_points")
    assert_error(limits_api.post("/v1/terrains/rand/profile", json={"path": path, "spacing": 20.0 / 5000}),
                 413, "too_many_points")
    assert_error(limits_api.post("/v1/terrains/rand/profile", json={"path": [[0, 0]] * (LIMIT_POINTS + 1), "samples": 2}),
                 413, "too_many_points")
    ok = limits_api.post("/v1/terrains/rand/profile", json={"path": path, "samples": 500})
    assert ok.status_code == 200 and len(ok.json()["samples"]) == 500


def test_profile_samples_at_the_limit(limits_api):
    """samples == --max-points on a 2-point path answers exactly that many samples (the end
    vertices are the first and last sample), so it is within the limit."""
    r = limits_api.post("/v1/terrains/rand/profile", json={"path": [[-10.0, 0.0], [10.0, 0.0]], "samples": LIMIT_POINTS})
    assert r.status_code == 200, r.text[:300]
    assert len(r.json()["samples"]) == LIMIT_POINTS


# ------------------------------------------------------------------ raycast


def check_hit(h, origin, direction, want_distance, tol=1e-9):
    assert h["hit"] is True, h
    assert set(h) == {"hit", "position", "distance", "normal"}, h
    length = math.sqrt(sum(c * c for c in direction))
    assert close(h["distance"], want_distance, tol), (h, want_distance)
    want_pos = [origin[k] + h["distance"] * direction[k] / length for k in range(3)]
    assert vclose(h["position"], want_pos, tol), (h, want_pos)
    n = h["normal"]
    assert abs(math.sqrt(sum(c * c for c in n)) - 1) <= 1e-12 and n[1] > 0, h


def test_raycast_vertical_rays(api, terrains):
    g = terrains["rand"]
    lo, hi = g.height_range()
    rng = random.Random(5)
    pts = [p for p in inside_points(g, 60, rng) if g.height(*p) is not None]
    top, bottom = hi + 50.0, lo - 50.0
    rays = []
    for x, z in pts:
        rays += [{"origin": [x, top, z], "direction": [0, -1, 0]},
                 {"origin": [x, bottom, z], "direction": [0, 1, 0]},
                 {"origin": [x, top, z], "direction": [0, 1, 0]},      # up from above: nothing
                 {"origin": [x, bottom, z], "direction": [0, -1, 0]},  # down from below: nothing
                 {"origin": [x, top, z], "direction": [0, -7.5, 0]}]   # not unit: world units
    hits = raycast(api, "rand", rays)
    for k, (x, z) in enumerate(pts):
        h = g.height(x, z)
        down, up, miss1, miss2, scaled = hits[5 * k:5 * k + 5]
        check_hit(down, [x, top, z], [0, -1, 0], top - h)
        assert close(down["position"][1], h, 1e-12)
        assert vclose(down["normal"], tl.face_normal(g, x, z), 1e-9)
        check_hit(up, [x, bottom, z], [0, 1, 0], h - bottom)
        assert close(up["position"][1], h, 1e-12)
        assert miss1 == {"hit": False} and miss2 == {"hit": False}
        check_hit(scaled, [x, top, z], [0, -7.5, 0], top - h)


def test_raycast_max_distance(api, terrains):
    g = terrains["rand"]
    x, z = 1.3, -2.2
    h = g.height(x, z)
    top = h + 10.0
    rays = [{"origin": [x, top, z], "direction": [0, -1, 0], "max_distance": 9.999},
            {"origin": [x, top, z], "direction": [0, -1, 0], "max_distance": 10.001},
            # max_distance is in world units, not in multiples of the direction
            {"origin": [x, top, z], "direction": [0, -4, 0], "max_distance": 9.999},
            {"origin": [x, top, z], "direction": [0, -4, 0], "max_distance": 10.001},
            {"origin": [x, top, z], "direction": [0, -0.25, 0], "max_distance": 10.001},
            {"origin": [x, top, z], "direction": [0, -1, 0], "max_distance": None}]
    hits = raycast(api, "rand", rays)
    assert hits[0] == {"hit": False} and hits[2] == {"hit": False}
    for k in (1, 3, 4, 5):
        check_hit(hits[k], rays[k]["origin"], rays[k]["direction"], 10.0)


def test_raycast_line_of_sight(hill):
    g, a = hill

    def sight(p, q):
        d = [q[k] - p[k] for k in range(3)]
        return {"origin": p, "direction": d, "max_distance": math.sqrt(sum(c * c for c in d))}

    clear = sight([-15.0, 31.0, -3.0], [16.0, 32.0, 2.0])      # over the peak
    blocked = sight([-15.0, 2.0, 0.5], [15.0, 2.5, -0.5])      # through the hill
    beside = sight([-15.0, 0.5, 18.0], [15.0, 0.5, 18.0])      # over flat ground, away from the hill
    ground = sight([-15.0, 0.5, 18.0], [15.0, -0.5, 18.0])     # the target is under the ground
    hits = raycast(a, "hill", [clear, blocked, beside, ground])
    assert hits[0] == {"hit": False}
    assert hits[1]["hit"] is True and hits[1]["distance"] < blocked["max_distance"]
    hx, hy, hz = hits[1]["position"]
    assert hx < 0 and abs(hy - g.height(hx, hz)) < 1e-9  # the near flank
    assert hits[2] == {"hit": False}
    assert hits[3]["hit"] is True and hits[3]["distance"] == pytest.approx(ground["max_distance"] / 2, rel=1e-9)
    assert hits[3]["normal"] == [0, 1, 0]


@pytest.mark.parametrize("name", ["adtri", "alt", "holes", "hill-small"])
def test_raycast_slanted_rays_match_brute_force(api, terrains, tmp_path_factory, name):
    if name == "hill-small":
        g = tl.gaussian_hill_grid("hillsmall", 15, 13, peak=8.0, sigma=3.0, spacing=0.8, triangulation="bc")
        tl.write_terrain(tmp_path_factory.mktemp("hs") / "hs", g)
        server = tl.Server([g.manifest_path])
        a = Api(server)
        tname = "hillsmall"
    else:
        g, a, tname, server = terrains[name], api, name, None
    try:
        faces = tl.all_faces(g)
        lo, hi = g.height_range()
        b = g.bounds()
        rng = random.Random("rays-" + name)
        rays = []
        for k in range(80):
            ox = rng.uniform(b["min_x"] - 3 * g.dx, b["max_x"] + 3 * g.dx)
            oz = rng.uniform(b["min_z"] - 3 * g.dz, b["max_z"] + 3 * g.dz)
            oy = rng.uniform(hi, hi + (hi - lo)) if k % 5 else rng.uniform(lo, hi)
            tx, tz = rng.uniform(b["min_x"], b["max_x"]), rng.uniform(b["min_z"], b["max_z"])
            ty = rng.uniform(lo - 0.2 * (hi - lo), hi)
            scale = rng.choice([1.0, 0.01, 3.7, 250.0])
            d = [(tx - ox) * scale, (ty - oy) * scale, (tz - oz) * scale]
            if k % 7 == 3:
                d = [d[0], -d[1], d[2]]  # some go up
            ray = {"origin": [ox, oy, oz], "direction": d}
            if k % 6 == 5:
                ray["max_distance"] = rng.uniform(0.1, 1.0) * math.dist((ox, oy, oz), (tx, ty, tz))
            rays.append(ray)
        hits = raycast(a, tname, rays)
        n_hit = 0
        for ray, h in zip(rays, hits):
            want = tl.brute_raycast(faces, ray["origin"], ray["direction"], ray.get("max_distance", math.inf))
            if want is None:
                assert h == {"hit": False}, (ray, h)
                continue
            n_hit += 1
            dist, pos, tri = want
            check_hit(h, ray["origin"], ray["direction"], dist, tol=1e-9)
            assert vclose(h["position"], list(pos), 1e-9), (ray, h, pos)
            assert vclose(h["normal"], tl.triangle_normal(tri), 1e-9), (ray, h, tl.triangle_normal(tri))
        assert n_hit >= 20
    finally:
        if server is not None:
            a.session.close()
            server.cleanup()


@pytest.mark.parametrize("ray,code", [
    ({"origin": [0, 10, 0], "direction": [0, 0, 0]}, "invalid_parameter"),
    ({"origin": [0, 10], "direction": [0, -1, 0]}, "invalid_parameter"),
    ({"origin": [0, 10, 0, 1], "direction": [0, -1, 0]}, "invalid_parameter"),
    ({"origin": [0, 10, 0], "direction": [0, -1, 0], "max_distance": 0}, "invalid_parameter"),
    ({"origin": [0, 10, 0], "direction": [0, -1, 0], "max_distance": -5}, "invalid_parameter"),
    ({"origin": [0, 10, 0], "direction": [0, "-1", 0]}, "invalid_parameter"),
    ({"origin": [0, 10, 0], "direction": [0, -1, 0], "length": 5}, "invalid_parameter"),
    ({"origin": [0, 10, 0]}, "missing_parameter"),
    ({"direction": [0, -1, 0]}, "missing_parameter"),
])
def test_raycast_bad_ray(api, ray, code):
    assert_error(api.post("/v1/terrains/rand/raycast", json={"rays": [ray]}), 400, code)


def test_raycast_bad_body(api, limits_api):
    assert_error(api.post("/v1/terrains/rand/raycast", json={}), 400, "missing_parameter")
    assert_error(api.post("/v1/terrains/rand/raycast", json={"rays": 3}), 400, "invalid_parameter")
    assert_error(api.post("/v1/terrains/rand/raycast", json={"rays": [[0, 1, 0]]}), 400, "invalid_parameter")
    ray = {"origin": [0, 1e4, 0], "direction": [0, -1, 0]}
    assert_error(limits_api.post("/v1/terrains/rand/raycast", json={"rays": [ray] * (LIMIT_POINTS + 1)}),
                 413, "too_many_points")
    ok = limits_api.post("/v1/terrains/rand/raycast", json={"rays": [ray] * LIMIT_POINTS})
    assert ok.status_code == 200 and len(ok.json()["hits"]) == LIMIT_POINTS


def test_profile_spacing_at_the_limit(limits_api, terrains):
    """The limit reached through spacing (profile.cc): floor(length / spacing) + 1 spaced
    samples, merged with the path's vertices. Spacing 1/16 and lengths that are multiples of it
    keep every quotient exact. 999 spacings: 1000 samples, the end vertex being the last one
    (200). 1000 spacings: 1001 spaced samples (413 before sampling). 999.5 spacings: 1000 spaced
    samples plus the end vertex between two of them, 1001 in the answer (413 after merging)."""
    g = terrains["rand"]
    spacing = 1.0 / 16
    b = g.bounds()

    def path(n_spacings):
        length = n_spacings * spacing
        x0 = -0.5 * length
        assert b["min_x"] <= x0 and x0 + length <= b["max_x"]
        return [[x0, 0.3], [x0 + length, 0.3]]

    r = limits_api.post("/v1/terrains/rand/profile", json={"path": path(999), "spacing": spacing})
    assert r.status_code == 200, r.text[:300]
    samples = r.json()["samples"]
    assert len(samples) == LIMIT_POINTS
    assert [s["distance"] for s in samples] == [k * spacing for k in range(LIMIT_POINTS)]
    x0 = path(999)[0][0]
    for s in samples[::97] + samples[-1:]:
        assert s["x"] == x0 + s["distance"] and s["z"] == 0.3, s
        assert s["height"] == g.height(s["x"], s["z"]), s
    # The plan's check (the spaced samples alone: 1001, the end vertex merging with the last),
    # then the merged answer's.
    for n, said in ((1000, "the profile would have at least 1001 samples"), (999.5, "the profile has 1001 samples")):
        msg = assert_error(limits_api.post("/v1/terrains/rand/profile", json={"path": path(n), "spacing": spacing}),
                           413, "too_many_points")
        assert said in msg and f"more than the limit of {LIMIT_POINTS}" in msg, (n, msg)
