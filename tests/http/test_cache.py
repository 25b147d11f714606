"""--cache-mb: a real server with a tile budget far below its world.

A test-written world of 8 x 8 RAW u16le tiles (129 x 129, about 2 MiB) is
served twice, eagerly (--cache-mb 0) and lazily (--cache-mb 1): the answers
match bit for bit, /metrics shows the cache moving within its budget, and a
tile file deleted or truncated after start answers 503 tile_unavailable for
points on it while other points answer; putting the file back recovers.
"""
from __future__ import annotations

import json
import random
import re
import shutil
import threading

import pytest
import requests

import terrain_testlib as tl
from conftest import Api

TILES, SIZE = 8, 129
BUDGET_MB = 1
TILE_BYTES = SIZE * SIZE * 2


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    root = tmp_path_factory.mktemp("cache_world")
    rng = random.Random(4242)
    n = TILES * (SIZE - 1) + 1
    grid = tl.random_grid("big", n, n, rng, "u16le", dx=2.0, dz=2.0, scale=500.0)
    grid = tl.Grid(**{**grid.__dict__, "tile_size": SIZE, "tile_rows": TILES, "tile_cols": TILES})
    tl.write_terrain(root / "big", grid)
    return root / "big", grid


def start(folder, *args):
    server = tl.Server([*args, "--no-access-log", str(folder)])
    return server, Api(server)


@pytest.fixture(scope="module")
def servers(world):
    folder, _ = world
    eager, eager_api = start(folder, "--cache-mb", "0")
    lazy, lazy_api = start(folder, "--cache-mb", str(BUDGET_MB))
    yield eager_api, lazy_api
    eager.stop()
    lazy.stop()


def metrics(api) -> dict:
    r = api.get("/metrics")
    assert r.status_code == 200
    out = {}
    for line in r.text.splitlines():
        if line and not line.startswith("#"):
            name, value = line.rsplit(" ", 1)
            out[name] = float(value)
    return out


def point_in_tile(grid, tr, tc, di=40, dj=50):
    x, z = grid.sample_xz(tr * (SIZE - 1) + di, tc * (SIZE - 1) + dj)
    return x + 0.3, z - 0.7


def test_lazy_answers_equal_eager(servers, world):
    eager, lazy = servers
    _, grid = world
    rng = random.Random(7)
    before = metrics(lazy)
    for _ in range(6):
        pts = tl.random_points(grid, 4000, rng, margin_cells=2)
        body = tl.pack_points(pts)
        hdr = {"Content-Type": "application/octet-stream"}
        a = eager.post("/v1/terrains/big/heights", data=body, headers=hdr)
        b = lazy.post("/v1/terrains/big/heights", data=body, headers=hdr)
        assert a.status_code == b.status_code == 200, b.text
        assert a.content == b.content
        # The JSON form too.
        js = {"points": [list(p) for p in pts[:500]]}
        a = eager.post("/v1/terrains/big/heights", json=js)
        b = lazy.post("/v1/terrains/big/heights", json=js)
        assert a.status_code == b.status_code == 200
        assert a.json() == b.json()
    for x, z in tl.random_points(grid, 50, rng):
        a = eager.get("/v1/terrains/big/height", params={"x": x, "z": z})
        b = lazy.get("/v1/terrains/big/height", params={"x": x, "z": z})
        assert a.status_code == b.status_code
        assert a.json() == b.json()
    after = metrics(lazy)
    assert after["terrain_tile_cache_misses_total"] > before["terrain_tile_cache_misses_total"]
    assert after["terrain_tile_cache_hits_total"] > before["terrain_tile_cache_hits_total"]
    assert after["terrain_tile_cache_evictions_total"] > 0
    assert after["terrain_tile_cache_budget_bytes"] == BUDGET_MB << 20
    assert after["terrain_tile_cache_bytes_resident"] <= (BUDGET_MB << 20) + TILE_BYTES
    assert after['terrain_tile_bytes_resident{terrain="big"}'] == after["terrain_tile_cache_bytes_resident"]
    assert after["terrain_tile_load_seconds_count"] == after["terrain_tile_cache_misses_total"]
    assert after["terrain_tile_load_seconds_sum"] > 0
    assert after["terrain_tile_cache_load_failures_total"] == 0
    # The eager server reports an idle cache.
    e = metrics(eager)
    assert e["terrain_tile_cache_misses_total"] == 0 and e["terrain_tile_cache_budget_bytes"] == 0


def test_geometry_routes_match(servers, world):
    eager, lazy = servers
    _, grid = world
    x, z = point_in_tile(grid, 2, 5)
    for path, body in [
        ("/v1/terrains/big/place", {"objects": [{"x": x, "z": z, "radius": 9.0}, {"x": x + 400, "z": z}]}),
        ("/v1/terrains/big/profile", {"path": [[x, z], [x + 300, z - 250]], "samples": 64}),
        ("/v1/terrains/big/raycast", {"rays": [{"origin": [x, 2000.0, z], "direction": [0.3, -1.0, 0.2]}]}),
    ]:
        a = eager.post(path, json=body)
        b = lazy.post(path, json=body)
        assert a.status_code == b.status_code == 200, (path, b.text)
        assert a.json() == b.json(), path


def test_broken_tile_answers_503_and_recovers(world, tmp_path):
    folder, grid = world
    # A private copy of the world: this test breaks files.
    copy = tmp_path / "big"
    shutil.copytree(folder, copy)
    eager, eager_api = start(folder, "--cache-mb", "0")
    server, api = start(copy, "--cache-mb", str(BUDGET_MB))
    try:
        # Deleted after start, before it was ever loaded.
        victim = copy / "tiles" / "r3_c4.raw"
        saved = victim.read_bytes()
        victim.unlink()
        x, z = point_in_tile(grid, 3, 4)
        r = api.get("/v1/terrains/big/height", params={"x": x, "z": z})
        assert r.status_code == 503, r.text
        err = r.json()["error"]
        assert err["code"] == "tile_unavailable"
        assert "r3_c4.raw" in err["message"]
        # Other points still answer.
        ox, oz = point_in_tile(grid, 0, 0)
        r = api.get("/v1/terrains/big/height", params={"x": ox, "z": oz})
        assert r.status_code == 200
        # A batch touching the broken tile fails as a whole (binary and JSON).
        r = api.post("/v1/terrains/big/heights", json={"points": [[ox, oz], [x, z]]})
        assert r.status_code == 503 and r.json()["error"]["code"] == "tile_unavailable"
        r = api.post("/v1/terrains/big/heights", data=tl.pack_points([(ox, oz), (x, z)]),
                     headers={"Content-Type": "application/octet-stream"})
        assert r.status_code == 503
        r = api.post("/v1/terrains/big/place", json={"objects": [{"x": ox, "z": oz}, {"x": x, "z": z}]})
        assert r.status_code == 503 and r.json()["error"]["code"] == "tile_unavailable"
        assert metrics(api)["terrain_tile_cache_load_failures_total"] >= 4
        # Truncated (never loaded, so never mapped): also 503, naming the file.
        other = copy / "tiles" / "r6_c1.raw"
        other_saved = other.read_bytes()
        other.write_bytes(other_saved[:1000])
        tx, tz = point_in_tile(grid, 6, 1)
        r = api.get("/v1/terrains/big/height", params={"x": tx, "z": tz})
        assert r.status_code == 503 and "r6_c1.raw" in r.json()["error"]["message"]
        # Put both back: the next requests load them (failed loads are not cached).
        victim.write_bytes(saved)
        other.write_bytes(other_saved)
        for px, pz in [(x, z), (tx, tz)]:
            r = api.get("/v1/terrains/big/height", params={"x": px, "z": pz})
            want = eager_api.get("/v1/terrains/big/height", params={"x": px, "z": pz})
            assert r.status_code == 200, r.text
            assert r.json() == want.json()
        # The server stayed up and logged the failures with the file.
        assert api.get("/healthz").status_code == 200
        log = server.stderr()
        assert re.search(r"tile load failed .*r3_c4\.raw", log), log
    finally:
        server.stop()
        eager.stop()


def test_start_validates_without_decoding(world, tmp_path):
    folder, _ = world
    copy = tmp_path / "big"
    shutil.copytree(folder, copy)
    (copy / "tiles" / "r1_c1.raw").write_bytes(b"\0" * 100)
    with pytest.raises(tl.ServerStartError):
        tl.Server(["--cache-mb", "1", str(copy)])


def test_every_route_answers_503_for_a_broken_tile(world, tmp_path):
    """Not only heights/place: profile, raycast, mesh, hillshade and the compat
    routes (in their own error forms) say 503 instead of a hole, and recover."""
    folder, grid = world
    copy = tmp_path / "geobig"
    shutil.copytree(folder, copy)
    # The same samples as a geographic terrain: 0.001 degree cells, sample
    # (0, 0) at lon 10, lat 46 (rows run south).
    manifest = json.loads((copy / "terrain.json").read_text())
    manifest.update(name="geobig", cell_spacing=0.001, origin={"x": 10.0, "z": 46.0}, geo={"type": "geographic"})
    (copy / "terrain.json").write_text(json.dumps(manifest))
    server, api = start(copy, "--cache-mb", str(BUDGET_MB))
    try:
        victim = copy / "tiles" / "r3_c4.raw"
        saved = victim.read_bytes()
        victim.unlink()
        i, j = 3 * (SIZE - 1) + 40, 4 * (SIZE - 1) + 50  # inside tile (3, 4)
        lon, lat = 10.0 + j * 0.001, 46.0 - i * 0.001
        lon0, lat0 = 10.0005, 45.9995  # inside tile (0, 0)
        cell = 0.001
        requests_ = [
            ("GET", f"/v1/terrains/geobig/height?lat={lat}&lon={lon}", None),
            ("POST", "/v1/terrains/geobig/profile", {"path": [[lon - 5 * cell, lat], [lon + 5 * cell, lat]],
                                                     "samples": 5}),
            ("POST", "/v1/terrains/geobig/raycast",
             {"rays": [{"origin": [lon, 10_000.0, lat], "direction": [0, -1, 0]}]}),
            ("GET", f"/v1/terrains/geobig/mesh?bbox={lon - 2 * cell},{lat - 2 * cell},{lon + 2 * cell},"
                    f"{lat + 2 * cell}", None),
            ("GET", "/v1/terrains/geobig/hillshade.png?width=64&height=64", None),
        ]
        for method, path, body in requests_:
            r = api.request(method, path, json=body)
            assert r.status_code == 503, (path, r.status_code, r.text[:200])
            err = r.json()["error"]
            assert err["code"] == "tile_unavailable" and "r3_c4.raw" in err["message"], (path, err)
        r = api.get("/v1/geobig", params={"locations": f"{lat0},{lon0}|{lat},{lon}"})
        assert r.status_code == 503, r.text
        assert r.json()["status"] == "SERVER_ERROR" and "r3_c4.raw" in r.json()["error"]
        r = api.post("/api/v1/lookup", json={"locations": [{"latitude": lat, "longitude": lon}]})
        assert r.status_code == 503, r.text
        assert "r3_c4.raw" in r.json()["error"]
        # Points elsewhere still answer on the compat routes.
        r = api.get("/v1/geobig", params={"locations": f"{lat0},{lon0}"})
        assert r.status_code == 200 and r.json()["results"][0]["elevation"] is not None, r.text
        # The file back: every route answers again.
        victim.write_bytes(saved)
        for method, path, body in requests_:
            r = api.request(method, path, json=body)
            assert r.status_code == 200, (path, r.status_code, r.text[:200])
        r = api.get("/v1/geobig", params={"locations": f"{lat},{lon}"})
        assert r.status_code == 200 and r.json()["results"][0]["elevation"] is not None
    finally:
        server.stop()


@pytest.mark.skipif(tl.server_is_sanitized(), reason="RSS includes sanitizer shadow memory and quarantine")
# u16le rows running south is the in-memory layout: memory-mapped. u16be, or
# rows running north, is decoded into memory.
@pytest.mark.parametrize("raw_type,rows_run", [("u16le", "south"), ("u16be", "south"), ("u16le", "north")])
def test_resident_memory_stays_within_the_budget(tmp_path, raw_type, rows_run):
    """The process's resident set, not only the cache's own accounting: a
    76 MB world (144 tiles) read through an 8 MiB budget by 4 client threads
    at once (random points: nearly every point a miss, ~25 000 loads and
    evictions; and sweeps that touch every page of every tile)
    answers bit for bit as the eager server does, and the lazy server grows by
    about the budget while the eager one holds the world (so the measure sees
    tile memory at all). Stated overhead: 2 tiles in flight + 12 MiB."""
    import numpy as np

    tiles, size, budget_mb = 12, 513, 8
    step = size - 1
    n = tiles * step + 1
    i, j = np.meshgrid(np.arange(n, dtype=np.int64), np.arange(n, dtype=np.int64), indexing="ij")
    world = ((i * 7 + j * 13 + (i * j) % 97) % 60000).astype(np.uint16)  # shared edges agree by construction
    folder = tmp_path / f"{raw_type}-{rows_run}"
    (folder / "tiles").mkdir(parents=True)
    dtype = "<u2" if raw_type == "u16le" else ">u2"
    for r in range(tiles):
        for c in range(tiles):
            block = world[r * step:r * step + size, c * step:c * step + size]
            (folder / "tiles" / f"r{r}_c{c}.raw").write_bytes(block.astype(dtype).tobytes())
    tile_bytes = size * size * 2
    world_bytes = tiles * tiles * tile_bytes
    (folder / "terrain.json").write_text(json.dumps({
        "name": "huge", "cell_spacing": 1.0, "origin": {"x": 0, "z": 0}, "rows_run": rows_run,
        "height": {"normalize": False},
        "tiles": {"size": size, "rows": tiles, "cols": tiles, "pattern": "tiles/r{row}_c{col}.raw"},
        "raw": {"type": raw_type}}))
    hdr = {"Content-Type": "application/octet-stream"}
    # z = row (rows running north) or -row (south). Sweeps: two points in every 4 KiB page of every tile.
    zs = 1.0 if rows_run == "north" else -1.0
    sweep = tl.pack_points([(tc * step + 0.5 + (k % 7), zs * (tr * step + i_ + 0.25))
                            for tr in range(tiles) for tc in range(tiles) for k, i_ in enumerate(range(0, step, 2))])
    rng = np.random.default_rng(17)
    randoms = [(rng.uniform(0, n - 1, size=(1_500, 2)) * [1.0, zs]).astype("<f8").tobytes() for _ in range(8)]

    def run(*args):
        """(RSS after one point, RSS after the load, the answers to `randoms`) of one server."""
        server, api = start(folder, "--threads", "4", *args)
        try:
            assert api.post("/v1/terrains/huge/heights", data=tl.pack_points([(1.0, 1.0)]), headers=hdr).ok
            base = tl.resident_kib(server.proc.pid) * 1024
            answers, errors = [None] * len(randoms), []

            def client(k):
                try:
                    with requests.Session() as s:
                        for rep in range(2):
                            r = s.post(f"{server.url}/v1/terrains/huge/heights", data=randoms[k], headers=hdr,
                                       timeout=60)
                            assert r.status_code == 200, r.text[:200]
                            answers[k] = r.content
                            if k % 2 == rep % 2:
                                assert s.post(f"{server.url}/v1/terrains/huge/heights", data=sweep, headers=hdr,
                                              timeout=60).status_code == 200
                except Exception as e:  # noqa: BLE001
                    errors.append(e)

            threads = [threading.Thread(target=client, args=(k,)) for k in range(len(randoms))]
            for t in threads[:4]:
                t.start()
            for t in threads[:4]:
                t.join()
            for t in threads[4:]:
                t.start()
            for t in threads[4:]:
                t.join()
            assert not errors, errors[:3]
            return base, tl.resident_kib(server.proc.pid) * 1024, answers
        finally:
            server.stop()

    lazy_base, lazy, lazy_answers = run("--cache-mb", str(budget_mb))
    _, eager, eager_answers = run("--cache-mb", "0")
    print(f"{raw_type} rows {rows_run}: world {world_bytes >> 20} MiB; lazy {lazy_base >> 20} -> {lazy >> 20} MiB, "
          f"eager {eager >> 20} MiB")
    assert lazy_answers == eager_answers  # bit for bit, 12 000 random points
    assert eager - lazy_base > world_bytes * 0.6, "the eager server holds no more: the measure misses tiles"
    assert lazy - lazy_base < (budget_mb << 20) + 2 * tile_bytes + (12 << 20), \
        f"the lazy server grew {(lazy - lazy_base) >> 20} MiB with a {budget_mb} MiB budget"

