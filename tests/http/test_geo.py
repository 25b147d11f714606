"""Geo-referenced terrains over HTTP (API.md sections 2 and 4): lat/lon on
every point route (single, batch, place, profile), lat/lon returned beside
x/z, metadata geo.bounds, metres on a geographic grid, and the three frames.

Terrains: the repository's data/jacksboro (geographic, the real USGS DEM of
../shared/data/jacksboro, sample (i, j) at lat 36.7325 - i/1200,
lon -84.41333333333333 + j/1200), data/demo (no geo), and two written here:
an enu terrain and a utm terrain (zone 17) that spans the edge of zone 18.

Independent references, plain Python: WGS84 geodetic -> ECEF -> ENU (the
definition of a local east-north-up frame); the UTM forward series of Karney
(2011) to third order in n, as given on Wikipedia's "Universal Transverse
Mercator coordinate system" page (good to about a millimetre within 3000 km
of the central meridian); Vincenty's inverse formula for geodesic lengths
(0.1 mm for points that are not nearly antipodal).
"""
from __future__ import annotations

import math
import random
import struct
from pathlib import Path

import pytest

import terrain_testlib as tl
from conftest import Api

JSON_CT = "application/json; charset=utf-8"
DEM = Path("/work/shared/data/jacksboro/elevation.i16le")
DEM_ROWS, DEM_COLS = 344, 403
LAT0, LON0 = 36.7325, -84.41333333333333
CELL = 1.0 / 1200.0

# WGS84
A = 6378137.0
F = 1 / 298.257223563
E2 = F * (2 - F)
B = A * (1 - F)


# ---------------------------------------------------------------- references

def ecef(lat, lon, h):
    phi, lam = math.radians(lat), math.radians(lon)
    n = A / math.sqrt(1 - E2 * math.sin(phi) ** 2)
    return ((n + h) * math.cos(phi) * math.cos(lam), (n + h) * math.cos(phi) * math.sin(lam),
            (n * (1 - E2) + h) * math.sin(phi))


def enu(lat0, lon0, h0, lat, lon, h):
    """East, north, up of (lat, lon, h) in the frame tangent at (lat0, lon0, h0)."""
    x0, y0, z0 = ecef(lat0, lon0, h0)
    x, y, z = ecef(lat, lon, h)
    dx, dy, dz = x - x0, y - y0, z - z0
    phi, lam = math.radians(lat0), math.radians(lon0)
    e = -math.sin(lam) * dx + math.cos(lam) * dy
    n = -math.sin(phi) * math.cos(lam) * dx - math.sin(phi) * math.sin(lam) * dy + math.cos(phi) * dz
    u = math.cos(phi) * math.cos(lam) * dx + math.cos(phi) * math.sin(lam) * dy + math.sin(phi) * dz
    return e, n, u


def utm_forward(lat, lon, zone, north=True):
    """UTM easting/northing of (lat, lon) in `zone` (Krueger series to n^3)."""
    k0, e0 = 0.9996, 500000.0
    n0 = 0.0 if north else 10000000.0
    n = F / (2 - F)
    big_a = A / (1 + n) * (1 + n * n / 4 + n ** 4 / 64)
    alpha = [n / 2 - 2 * n * n / 3 + 5 * n ** 3 / 16, 13 * n * n / 48 - 3 * n ** 3 / 5, 61 * n ** 3 / 240]
    phi = math.radians(lat)
    dlam = math.radians(lon - (6 * zone - 183))
    c = 2 * math.sqrt(n) / (1 + n)
    t = math.sinh(math.atanh(math.sin(phi)) - c * math.atanh(c * math.sin(phi)))
    xi = math.atan2(t, math.cos(dlam))
    eta = math.atanh(math.sin(dlam) / math.sqrt(1 + t * t))
    e = e0 + k0 * big_a * (eta + sum(a * math.cos(2 * j * xi) * math.sinh(2 * j * eta)
                                     for j, a in enumerate(alpha, 1)))
    nn = n0 + k0 * big_a * (xi + sum(a * math.sin(2 * j * xi) * math.cosh(2 * j * eta)
                                     for j, a in enumerate(alpha, 1)))
    return e, nn


def vincenty(lat1, lon1, lat2, lon2):
    """Geodesic length on WGS84 (Vincenty's inverse formula)."""
    u1 = math.atan((1 - F) * math.tan(math.radians(lat1)))
    u2 = math.atan((1 - F) * math.tan(math.radians(lat2)))
    lam_l = math.radians(lon2 - lon1)
    lam = lam_l
    for _ in range(200):
        sl, cl = math.sin(lam), math.cos(lam)
        sin_s = math.hypot(math.cos(u2) * sl, math.cos(u1) * math.sin(u2) - math.sin(u1) * math.cos(u2) * cl)
        if sin_s == 0:
            return 0.0
        cos_s = math.sin(u1) * math.sin(u2) + math.cos(u1) * math.cos(u2) * cl
        sigma = math.atan2(sin_s, cos_s)
        sin_a = math.cos(u1) * math.cos(u2) * sl / sin_s
        cos2a = 1 - sin_a * sin_a
        cos2sm = cos_s - 2 * math.sin(u1) * math.sin(u2) / cos2a if cos2a else 0.0
        c = F / 16 * cos2a * (4 + F * (4 - 3 * cos2a))
        prev = lam
        lam = lam_l + (1 - c) * F * sin_a * (sigma + c * sin_s * (cos2sm + c * cos_s * (-1 + 2 * cos2sm ** 2)))
        if abs(lam - prev) < 1e-13:
            break
    u_sq = cos2a * (A * A - B * B) / (B * B)
    ka = 1 + u_sq / 16384 * (4096 + u_sq * (-768 + u_sq * (320 - 175 * u_sq)))
    kb = u_sq / 1024 * (256 + u_sq * (-128 + u_sq * (74 - 47 * u_sq)))
    ds = kb * sin_s * (cos2sm + kb / 4 * (cos_s * (-1 + 2 * cos2sm ** 2)
                                          - kb / 6 * cos2sm * (-3 + 4 * sin_s ** 2) * (-3 + 4 * cos2sm ** 2)))
    return B * ka * (sigma - ds)


def metres_per_degree(lat):
    """(east, north) metres per degree of lon / lat at lat on WGS84."""
    phi = math.radians(lat)
    w = 1 - E2 * math.sin(phi) ** 2
    return (A * math.cos(phi) / math.sqrt(w) * math.pi / 180, A * (1 - E2) / w ** 1.5 * math.pi / 180)


# ---------------------------------------------------------------- fixtures

def dem():
    raw = DEM.read_bytes()
    assert len(raw) == DEM_ROWS * DEM_COLS * 2
    return struct.unpack("<%dh" % (DEM_ROWS * DEM_COLS), raw)


ENU_ORIGIN = (36.59, -84.25, 300.0)
UTM_ZONE = 17
UTM_LAT = 36.5
UTM_EDGE_LON = -78.0  # zone 17's east edge; zone 18 beyond


class Shifted:
    """A terrain_testlib.Grid whose sample (0, 0) is at (ox, oz) instead of centred."""

    def __init__(self, grid, ox, oz):
        self.grid, self.ox, self.oz = grid, ox, oz
        self.cx, self.cz = ox + grid.width / 2, oz - grid.depth / 2

    def height(self, x, z):
        return self.grid.height(x - self.cx, z - self.cz)


@pytest.fixture(scope="module")
def geo(tmp_path_factory):
    root = tmp_path_factory.mktemp("geo")
    rng = random.Random(777)
    enu_grid = tl.random_grid("geo-enu", 33, 33, rng, "f32le", lo=250, hi=900, dx=30.0, dz=30.0)
    tl.write_terrain(root / "enu", enu_grid, extra={"geo": {"type": "enu", "lat": ENU_ORIGIN[0],
                                                              "lon": ENU_ORIGIN[1], "height": ENU_ORIGIN[2]}})
    e_edge, n_mid = utm_forward(UTM_LAT, UTM_EDGE_LON, UTM_ZONE)
    utm_grid = tl.random_grid("geo-utm", 41, 41, rng, "f32le", lo=100, hi=400, dx=100.0, dz=100.0)
    ox, oz = round(e_edge) - 2000.0, round(n_mid) + 2000.0
    tl.write_terrain(root / "utm", utm_grid, extra={"origin": {"x": ox, "z": oz},
                                                    "geo": {"type": "utm", "zone": UTM_ZONE, "north": True}})
    server = tl.Server([tl.REPO / "data" / "jacksboro" / "terrain.json", tl.REPO / "data" / "demo" / "terrain.json",
                        enu_grid.manifest_path, utm_grid.manifest_path])
    api = Api(server)
    yield {"api": api, "enu": enu_grid, "utm": Shifted(utm_grid, ox, oz), "dem": dem()}
    api.session.close()
    server.cleanup()


def get_height(api, name, **params):
    return api.get(f"/v1/terrains/{name}/height", params=params)


def ok_json(r):
    assert r.status_code == 200, r.text[:400]
    assert r.headers["Content-Type"] == JSON_CT
    return r.json()


def assert_error(r, status, code):
    assert r.status_code == status, f"expected {status} {code}, got {r.status_code}: {r.text[:300]}"
    body = r.json()
    assert body["error"]["code"] == code, body
    assert body["error"]["message"].strip()


def sample_latlon(i, j):
    return LAT0 - i / 1200, LON0 + j / 1200


# ---------------------------------------------------------------- jacksboro: single GET

SAMPLES = [(0, 0), (0, 402), (343, 0), (343, 402), (0, 200), (343, 17), (171, 0), (171, 402), (100, 100),
           (250, 333), (55, 377), (342, 401), (1, 1)]


def test_jacksboro_heights_at_sample_centres_are_the_dem_samples(geo):
    api, values = geo["api"], geo["dem"]
    rng = random.Random(3)
    cells = SAMPLES + [(rng.randrange(DEM_ROWS), rng.randrange(DEM_COLS)) for _ in range(40)]
    for i, j in cells:
        lat, lon = sample_latlon(i, j)
        body = ok_json(get_height(api, "jacksboro", lat=repr(lat), lon=repr(lon)))
        assert set(body) == {"x", "z", "height", "lat", "lon"}, body
        want = values[i * DEM_COLS + j]
        assert body["height"] == want, (i, j, body, want)  # exactly the stored sample
        assert body["lat"] == lat and body["lon"] == lon
        assert abs(body["x"] - lon) < 1e-12 and abs(body["z"] - lat) < 1e-12


def test_jacksboro_xz_queries_also_return_lat_lon(geo):
    lat, lon = sample_latlon(120, 240)
    body = ok_json(get_height(geo["api"], "jacksboro", x=repr(lon), z=repr(lat)))
    assert body["height"] == geo["dem"][120 * DEM_COLS + 240]
    assert body["lat"] == lat and body["lon"] == lon


def test_jacksboro_documented_jellico_example(geo):
    # data/README.md: Jellico, Tennessee (36.5872 N, 84.1278 W); inside the DEM.
    body = ok_json(get_height(geo["api"], "jacksboro", lat="36.5872", lon="-84.1278"))
    i, j = (LAT0 - 36.5872) * 1200, (-84.1278 - LON0) * 1200
    near = [geo["dem"][r * DEM_COLS + c] for r in (math.floor(i), math.ceil(i)) for c in (math.floor(j), math.ceil(j))]
    assert min(near) <= body["height"] <= max(near)


@pytest.mark.parametrize("params,status,code", [
    ({"lat": "95", "lon": "-84.2"}, 400, "invalid_parameter"),
    ({"lat": "-90.5", "lon": "-84.2"}, 400, "invalid_parameter"),
    ({"lat": "36.6", "lon": "181"}, 400, "invalid_parameter"),
    ({"lat": "nan", "lon": "-84.2"}, 400, "invalid_parameter"),
    ({"lat": "36.6", "lon": "-84.2", "x": "-84.2"}, 400, "invalid_parameter"),
    ({"lat": "36.6", "lon": "-84.2", "x": "-84.2", "z": "36.6"}, 400, "invalid_parameter"),
    ({"lat": "36.6"}, 400, "missing_parameter"),
    ({"lon": "-84.2"}, 400, "missing_parameter"),
    ({"lat": "0", "lon": "0"}, 404, "out_of_bounds"),
    ({"lat": "36.6", "lon": "-84.5"}, 404, "out_of_bounds"),
    ({"lat": "-36.6", "lon": "95.8"}, 404, "out_of_bounds"),
])
def test_jacksboro_bad_or_far_lat_lon(geo, params, status, code):
    assert_error(get_height(geo["api"], "jacksboro", **params), status, code)


def test_out_of_bounds_message_gives_the_bounds_in_full(geo):
    """The bounds a client should have used, as numbers that read back exactly (not %f's six decimals)."""
    r = get_height(geo["api"], "jacksboro", x="-84.5", z="36.6")
    assert_error(r, 404, "out_of_bounds")
    message = r.json()["error"]["message"]
    assert "(-84.5, 36.6) is outside terrain \"jacksboro\"" in message, message
    assert f"x {LON0!r} to " in message, message


def test_lat_lon_on_a_terrain_without_geo_is_400(geo):
    api = geo["api"]
    assert_error(get_height(api, "demo", lat="36.6", lon="-84.2"), 400, "invalid_parameter")
    r = api.post("/v1/terrains/demo/heights", json={"points": [{"lat": 36.6, "lon": -84.2}]})
    assert_error(r, 400, "invalid_parameter")
    r = api.post("/v1/terrains/demo/place", json={"objects": [{"lat": 36.6, "lon": -84.2}]})
    assert_error(r, 400, "invalid_parameter")
    r = api.post("/v1/terrains/demo/profile", json={"path": [{"lat": 36.6, "lon": -84.2},
                                                             {"lat": 36.61, "lon": -84.2}], "samples": 3})
    assert_error(r, 400, "invalid_parameter")
    # And x/z answers on demo carry no lat/lon.
    assert set(ok_json(get_height(api, "demo", x="0", z="0"))) == {"x", "z", "height"}


# ---------------------------------------------------------------- batch

def test_batch_lat_lon_equals_single_gets(geo):
    api = geo["api"]
    rng = random.Random(11)
    pts = [sample_latlon(i, j) for i, j in SAMPLES]
    pts += [(rng.uniform(36.44, 36.74), rng.uniform(-84.42, -84.07)) for _ in range(30)]
    far = [(0.0, 0.0), (36.6, 95.8), (-36.6, 95.8), (95.0, -84.2), (36.6, -84.5)]
    body = ok_json(api.post("/v1/terrains/jacksboro/heights",
                            json={"points": [{"lat": a, "lon": b} for a, b in pts + far]}))
    heights = body["heights"]
    assert len(heights) == len(pts) + len(far)
    for (lat, lon), h in zip(pts, heights):
        r = get_height(api, "jacksboro", lat=repr(lat), lon=repr(lon))
        if r.status_code == 404:
            assert h is None, (lat, lon, h)
        else:
            assert ok_json(r)["height"] == h, (lat, lon)
    assert heights[len(pts):] == [None] * len(far)
    # At sample centres the batch, like the single GET, gives the stored samples exactly.
    assert heights[:len(SAMPLES)] == [geo["dem"][i * DEM_COLS + j] for i, j in SAMPLES]


# ---------------------------------------------------------------- metadata

def test_jacksboro_metadata_geo_bounds_are_the_sample_centre_extent(geo):
    meta = ok_json(geo["api"].get("/v1/terrains/jacksboro"))
    assert meta["geo"]["type"] == "geographic"
    b = meta["geo"]["bounds"]
    want = {"min_lat": LAT0 - 343 / 1200, "max_lat": LAT0, "min_lon": LON0, "max_lon": LON0 + 402 / 1200}
    for k, v in want.items():
        assert abs(b[k] - v) < 1e-9, (k, b[k], v)
    # The README's pixel-is-area edges are half a cell outside.
    assert abs(b["min_lon"] - (-84.41375 + CELL / 2)) < 1e-9
    assert abs(b["max_lat"] - (36.73291667 - CELL / 2)) < 1e-8
    assert meta["rows"] == DEM_ROWS and meta["cols"] == DEM_COLS


def test_enu_and_utm_metadata_bounds_contain_the_corners(geo):
    api = geo["api"]
    for name in ("geo-enu", "geo-utm"):
        meta = ok_json(api.get(f"/v1/terrains/{name}"))
        gb, b = meta["geo"]["bounds"], meta["bounds"]
        for x in (b["min_x"], b["max_x"]):
            for z in (b["min_z"], b["max_z"]):
                p = ok_json(get_height(api, name, x=repr(x), z=repr(z)))
                assert gb["min_lat"] - 1e-9 <= p["lat"] <= gb["max_lat"] + 1e-9, (name, p, gb)
                assert gb["min_lon"] - 1e-9 <= p["lon"] <= gb["max_lon"] + 1e-9, (name, p, gb)


# ---------------------------------------------------------------- place

def test_place_by_lat_lon_on_jacksboro(geo):
    api, values = geo["api"], geo["dem"]
    lat, lon = sample_latlon(150, 200)
    radius = 250.0
    body = ok_json(api.post("/v1/terrains/jacksboro/place", json={"objects": [
        {"id": "a", "lat": lat, "lon": lon},
        {"id": "r", "lat": lat, "lon": lon, "radius": radius},
        {"id": "far", "lat": 0.0, "lon": 0.0},
        {"id": "edge", "lat": LAT0 - 1 / 1200, "lon": LON0 + 100 / 1200, "radius": radius},
    ]}))
    a, r, far, edge = body["placements"]
    assert a["ok"] and abs(a["lat"] - lat) < 1e-12 and abs(a["lon"] - lon) < 1e-12, a
    assert abs(a["position"][1] - values[150 * DEM_COLS + 200]) <= 1e-6
    assert abs(a["position"][0] - lon) < 1e-12 and abs(a["position"][2] - lat) < 1e-12
    # Slopes of a real DEM in metres are moderate; degrees as metres would be ~90.
    assert a["slope_deg"] < 60
    assert far == {"id": "far", "ok": False, "reason": "out_of_bounds"}
    # 250 m is 2.7 cells north of row 1: the disc leaves the grid.
    assert edge == {"id": "edge", "ok": False, "reason": "out_of_bounds"}
    # The disc, in metres: every sample within radius metres is at most ground_max,
    # and ground_max is reached within radius + one cell diagonal.
    assert r["ok"], r
    sx, sz = metres_per_degree(lat)
    inside, near = [], []
    for i in range(140, 161):
        for j in range(185, 216):
            slat, slon = sample_latlon(i, j)
            d = math.hypot((slon - lon) * sx, (slat - lat) * sz)
            if d <= radius:
                inside.append(values[i * DEM_COLS + j])
            if d <= radius + math.hypot(CELL * sx, CELL * sz):
                near.append(values[i * DEM_COLS + j])
    assert len(inside) > 20
    assert max(inside) <= r["ground_max"] + 1e-9 <= max(near) + 1e-6, (r, max(inside), max(near))
    assert min(near) - 1e-6 <= r["ground_min"] <= min(inside) + 1e-9
    assert r["position"][1] == r["ground_max"]


def test_place_slope_is_the_face_slope_in_metres(geo):
    api, values = geo["api"], geo["dem"]
    # A point in the upper-left (ABC) triangle of cell (200, 300): s = 0.25, t = 0.25.
    i, j = 200, 300
    lat, lon = LAT0 - (i + 0.25) / 1200, LON0 + (j + 0.25) / 1200
    body = ok_json(api.post("/v1/terrains/jacksboro/place", json={"objects": [{"lat": lat, "lon": lon}]}))
    p = body["placements"][0]
    sx, sz = metres_per_degree(lat)
    ha, hb, hc = values[i * DEM_COLS + j], values[i * DEM_COLS + j + 1], values[(i + 1) * DEM_COLS + j]
    gx = (hb - ha) / (CELL * sx)          # rise per metre east
    gz = (ha - hc) / (CELL * sz)          # rise per metre north (row i+1 is south)
    assert abs(p["slope_deg"] - math.degrees(math.atan(math.hypot(gx, gz)))) < 0.01, p
    n = p["normal"]
    ln = math.sqrt(1 + gx * gx + gz * gz)
    assert abs(n[0] + gx / ln) < 1e-4 and abs(n[1] - 1 / ln) < 1e-4 and abs(n[2] + gz / ln) < 1e-4, (n, gx, gz)


def test_raycast_normal_on_a_geographic_grid_is_the_face_normal_in_metres(geo):
    """A ray's normal is in metres as place's is (its grid spacing is in degrees)."""
    api, values = geo["api"], geo["dem"]
    i, j = 200, 300  # the ABC triangle of cell (200, 300), as in the test above
    lat, lon = LAT0 - (i + 0.25) / 1200, LON0 + (j + 0.25) / 1200
    placed = ok_json(api.post("/v1/terrains/jacksboro/place", json={"objects": [{"lat": lat, "lon": lon}]}))
    x, y, z = placed["placements"][0]["position"]
    ray = {"origin": [x, y + 500, z], "direction": [0, -1, 0]}
    hit = ok_json(api.post("/v1/terrains/jacksboro/raycast", json={"rays": [ray]}))["hits"][0]
    assert hit["hit"], hit
    assert abs(hit["position"][1] - y) < 1e-6, (hit, y)
    sx, sz = metres_per_degree(lat)
    ha, hb, hc = values[i * DEM_COLS + j], values[i * DEM_COLS + j + 1], values[(i + 1) * DEM_COLS + j]
    gx, gz = (hb - ha) / (CELL * sx), (ha - hc) / (CELL * sz)
    ln = math.sqrt(1 + gx * gx + gz * gz)
    n = hit["normal"]
    assert abs(n[0] + gx / ln) < 1e-4 and abs(n[1] - 1 / ln) < 1e-4 and abs(n[2] + gz / ln) < 1e-4, (n, gx, gz)
    assert max(abs(a - b) for a, b in zip(n, placed["placements"][0]["normal"])) < 1e-9


def test_place_both_xz_and_lat_lon_is_400(geo):
    r = geo["api"].post("/v1/terrains/jacksboro/place", json={"objects": [{"lat": 36.6, "lon": -84.2, "x": -84.2}]})
    assert_error(r, 400, "invalid_parameter")


# ---------------------------------------------------------------- profile

def test_profile_along_lat_lon_path_has_geodesic_distances(geo):
    api = geo["api"]
    path = [(36.70, -84.40), (36.60, -84.25), (36.65, -84.10)]
    spacing = 500.0
    body = ok_json(api.post("/v1/terrains/jacksboro/profile",
                            json={"path": [{"lat": a, "lon": b} for a, b in path], "spacing": spacing}))
    samples = body["samples"]
    d = [s["distance"] for s in samples]
    assert all(b > a for a, b in zip(d, d[1:]))
    legs = [vincenty(*path[k], *path[k + 1]) for k in range(len(path) - 1)]
    starts = [0.0, legs[0], legs[0] + legs[1]]
    vertices = [s for s in samples if s.get("kind") == "vertex"]
    assert len(vertices) == 3
    for v, (lat, lon), want in zip(vertices, path, starts):
        assert v["lat"] == lat and v["lon"] == lon
        assert abs(v["distance"] - want) < 1e-3, (v, want)
        assert v["height"] == ok_json(get_height(api, "jacksboro", lat=repr(lat), lon=repr(lon)))["height"]
    # The great-circle sanity bound of the brief: within 0.5 %.
    r_mean = (2 * A + B) / 3
    for k, leg in enumerate(legs):
        (p1, l1), (p2, l2) = path[k], path[k + 1]
        gc = r_mean * 2 * math.asin(math.sqrt(math.sin(math.radians(p2 - p1) / 2) ** 2 + math.cos(math.radians(p1))
                                              * math.cos(math.radians(p2)) * math.sin(math.radians(l2 - l1) / 2) ** 2))
        assert abs(leg - gc) / gc < 0.005
    # Spaced samples at k * spacing, on the geodesic: Vincenty from the leg's start.
    spaced = [s for s in samples if s.get("kind") != "vertex"]
    assert len(spaced) == math.floor(starts[-1] / spacing) + 1 - 1  # k = 0 is the first vertex
    for k, s in enumerate(spaced, 1):
        assert abs(s["distance"] - k * spacing) < 1e-6, s
        leg = 0 if s["distance"] < starts[1] else 1
        assert abs(vincenty(*path[leg], s["lat"], s["lon"]) - (s["distance"] - starts[leg])) < 1e-3, s
        assert abs(s["x"] - s["lon"]) < 1e-12 and abs(s["z"] - s["lat"]) < 1e-12
        h = ok_json(get_height(api, "jacksboro", lat=repr(s["lat"]), lon=repr(s["lon"])))["height"]
        assert abs(s["height"] - h) < 1e-9


def test_profile_lat_lon_samples_form_and_errors(geo):
    api = geo["api"]
    path = [{"lat": 36.70, "lon": -84.40}, {"lat": 36.50, "lon": -84.10}]
    body = ok_json(api.post("/v1/terrains/jacksboro/profile", json={"path": path, "samples": 11}))
    s = body["samples"]
    assert len(s) == 11
    total = vincenty(36.70, -84.40, 36.50, -84.10)
    assert abs(s[-1]["distance"] - total) < 1e-3
    for k, x in enumerate(s):
        assert abs(x["distance"] - k * total / 10) < 1e-6
    for bad in ({"path": path, "samples": 11, "exact": True}, {"path": path, "spacing": 100, "exact": True}):
        assert_error(api.post("/v1/terrains/jacksboro/profile", json=bad), 400, "invalid_parameter")
    assert_error(api.post("/v1/terrains/jacksboro/profile",
                          json={"path": [{"lat": 95, "lon": -84.4}, {"lat": 36.5, "lon": -84.1}], "samples": 3}),
                 400, "invalid_parameter")
    # A path that leaves the terrain: null heights there, still 200.
    body = ok_json(api.post("/v1/terrains/jacksboro/profile",
                            json={"path": [{"lat": 36.6, "lon": -84.2}, {"lat": 36.6, "lon": -83.9}], "samples": 5}))
    assert body["samples"][0]["height"] is not None and body["samples"][-1]["height"] is None


# ---------------------------------------------------------------- enu terrain

def test_enu_lat_lon_is_the_local_east_north_at_the_frame_height(geo):
    api, grid = geo["api"], geo["enu"]
    lat0, lon0, h0 = ENU_ORIGIN
    rng = random.Random(5)
    for _ in range(25):
        lat, lon = lat0 + rng.uniform(-0.004, 0.004), lon0 + rng.uniform(-0.005, 0.005)
        e, n, _ = enu(lat0, lon0, h0, lat, lon, h0)
        r = get_height(api, "geo-enu", lat=repr(lat), lon=repr(lon))
        want = grid.height(e, n)
        if want is None:
            assert_error(r, 404, "out_of_bounds")
            continue
        body = ok_json(r)
        assert abs(body["x"] - e) < 1e-3 and abs(body["z"] - n) < 1e-3, (body, e, n)
        assert body["lat"] == lat and body["lon"] == lon
        assert abs(body["height"] - grid.height(body["x"], body["z"])) < 1e-9
        # The same point as x/z: the same height, and lat/lon back.
        back = ok_json(get_height(api, "geo-enu", x=repr(body["x"]), z=repr(body["z"])))
        assert back["height"] == body["height"]
        assert abs(back["lat"] - lat) < 1e-9 and abs(back["lon"] - lon) < 1e-9


def far_side_alias(e_want, n_want):
    """The lat/lon on the far side of the globe (near the origin's antipode)
    whose LocalCartesian east/north at the frame's height are (e_want, n_want):
    the tangent-plane projection folds there (Newton's method)."""
    lat0, lon0, h0 = ENU_ORIGIN
    lat, lon = -lat0, lon0 + 180
    for _ in range(30):
        e, n, _ = enu(lat0, lon0, h0, lat, lon, h0)
        d = 1e-6
        e1, n1, _ = enu(lat0, lon0, h0, lat + d, lon, h0)
        e2, n2, _ = enu(lat0, lon0, h0, lat, lon + d, h0)
        a, b, c, dd = (e1 - e) / d, (e2 - e) / d, (n1 - n) / d, (n2 - n) / d
        det = a * dd - b * c
        lat -= (dd * (e - e_want) - b * (n - n_want)) / det
        lon -= (-c * (e - e_want) + a * (n - n_want)) / det
    e, n, u = enu(lat0, lon0, h0, lat, lon, h0)
    assert abs(e - e_want) < 1e-3 and abs(n - n_want) < 1e-3 and u < -1e7
    return lat, lon


def test_enu_far_points_are_out_of_bounds_never_a_height(geo):
    api = geo["api"]
    lat0, lon0, _ = ENU_ORIGIN
    for lat, lon in [(-lat0, lon0 + 180), (0.0, 0.0), (lat0, lon0 + 90)]:
        assert_error(get_height(api, "geo-enu", lat=repr(lat), lon=repr(lon)), 404, "out_of_bounds")
    # Points on the far side of the globe whose tangent-plane east/north fall
    # on the terrain (its centre, and near a corner): 12 700 km below the
    # plane, they are not on it and must not get its heights.
    for e, n in [(0.0, 0.0), (-400.0, 350.0)]:
        lat, lon = far_side_alias(e, n)
        r = get_height(api, "geo-enu", lat=repr(lat), lon=repr(lon))
        assert r.status_code == 404, (f"({lat}, {lon}), on the far side of the globe, answered "
                                      f"{r.status_code} {r.text[:200]}: the height of local ({e}, {n})")
        body = ok_json(api.post("/v1/terrains/geo-enu/heights",
                                json={"points": [{"lat": lat, "lon": lon}, {"lat": lat0, "lon": lon0}]}))
        assert body["heights"][0] is None, body
        assert body["heights"][1] is not None
        p = ok_json(api.post("/v1/terrains/geo-enu/place", json={"objects": [{"lat": lat, "lon": lon}]}))
        assert p["placements"][0] == {"id": None, "ok": False, "reason": "out_of_bounds"}, p


# ---------------------------------------------------------------- utm terrain across a zone edge

def test_utm_lat_lon_in_the_neighbouring_zone_answers_a_height(geo):
    api, t = geo["api"], geo["utm"]
    meta = ok_json(api.get("/v1/terrains/geo-utm"))
    assert meta["geo"]["bounds"]["max_lon"] > UTM_EDGE_LON > meta["geo"]["bounds"]["min_lon"]
    n_zone18 = 0
    for dlat in (-0.012, 0.0, 0.01):
        for lon in (UTM_EDGE_LON - 0.015, UTM_EDGE_LON - 0.001, UTM_EDGE_LON + 0.001, UTM_EDGE_LON + 0.012):
            lat = UTM_LAT + dlat
            e, n = utm_forward(lat, lon, UTM_ZONE)  # zone 17's coordinates even for zone 18 points
            want = t.height(e, n)
            assert want is not None, (lat, lon)
            body = ok_json(get_height(api, "geo-utm", lat=repr(lat), lon=repr(lon)))
            assert abs(body["x"] - e) < 5e-3 and abs(body["z"] - n) < 5e-3, (body, e, n)
            assert abs(body["height"] - t.height(body["x"], body["z"])) < 1e-6
            # The same point as x/z (easting/northing in zone 17): the same height.
            back = ok_json(get_height(api, "geo-utm", x=repr(body["x"]), z=repr(body["z"])))
            assert back["height"] == body["height"]
            assert abs(back["lat"] - lat) < 1e-9 and abs(back["lon"] - lon) < 1e-9
            n_zone18 += lon > UTM_EDGE_LON
    assert n_zone18 == 6
    # Batch and place agree with the single answers.
    pts = [{"lat": UTM_LAT, "lon": UTM_EDGE_LON + 0.005}, {"lat": UTM_LAT, "lon": UTM_EDGE_LON + 100}]
    hs = ok_json(api.post("/v1/terrains/geo-utm/heights", json={"points": pts}))["heights"]
    single = ok_json(get_height(api, "geo-utm", lat=repr(UTM_LAT), lon=repr(UTM_EDGE_LON + 0.005)))
    assert hs == [single["height"], None]
    p = ok_json(api.post("/v1/terrains/geo-utm/place", json={"objects": [dict(pts[0], radius=50)]}))["placements"][0]
    assert p["ok"] and p["ground_max"] >= single["height"]
    assert abs(p["lat"] - UTM_LAT) < 1e-9 and abs(p["lon"] - (UTM_EDGE_LON + 0.005)) < 1e-9


def test_utm_far_points_are_out_of_bounds(geo):
    api = geo["api"]
    for lat, lon in [(UTM_LAT, UTM_EDGE_LON + 100), (UTM_LAT, -180.0), (-UTM_LAT, UTM_EDGE_LON), (0.0, 0.0),
                     (UTM_LAT + 1, UTM_EDGE_LON)]:
        assert_error(get_height(api, "geo-utm", lat=repr(lat), lon=repr(lon)), 404, "out_of_bounds")
