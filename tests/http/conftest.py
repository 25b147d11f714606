"""Fixtures: terrains written into a temp dir, one server per configuration.

The servers are the real terrain-server binary ($TERRAIN_SERVER, else
build/bin/terrain-server) on 127.0.0.1 with --port 0; every one is stopped at
the end of the session (or of the test that started it).
"""
from __future__ import annotations

import random
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

import terrain_testlib as tl  # noqa: E402

# Limits of the "limits" server.
LIMIT_POINTS = 1000
LIMIT_BODY_MB = 1


class Api:
    """A server plus a KeepAliveSession with bounded timeouts."""

    def __init__(self, server: tl.Server):
        self.server = server
        self.url = server.url
        self.session = tl.KeepAliveSession()

    def get(self, path, **kw):
        kw.setdefault("timeout", (5, 30))
        return self.session.get(self.url + path, **kw)

    def post(self, path, **kw):
        kw.setdefault("timeout", (5, 60))
        return self.session.post(self.url + path, **kw)

    def request(self, method, path, **kw):
        kw.setdefault("timeout", (5, 30))
        return self.session.request(method, self.url + path, **kw)


@pytest.fixture(scope="session")
def terrains(tmp_path_factory):
    """The test terrains by name, each a terrain_testlib.Grid (written to disk)."""
    root = tmp_path_factory.mktemp("terrains")
    rng = random.Random(20240611)
    grids = {}

    # Single RAW f32le file, not square (raw.width/height), random heights.
    grids["rand"] = tl.random_grid("rand", 29, 37, rng, "f32le", dx=2.5, dz=2.5)

    # The same world twice: as 2 x 2 u16le tiles sharing edges, and unsplit.
    world = tl.random_grid("tiled", 33, 33, rng, "u16le", dx=3.0, dz=1.5, scale=200.0, offset=-50.0)
    grids["tiled"] = tl.Grid(**{**world.__dict__, "tile_size": 17, "tile_rows": 2, "tile_cols": 2})
    grids["unsplit"] = tl.Grid(**{**world.__dict__, "name": "unsplit"})

    # u8 with no-data samples (value 0 is no-data; a few placed by hand).
    holes = tl.random_grid("holes", 9, 9, rng, "u8", normalize=False, scale=1.0, nodata=0)
    holes.raw = [v if v != 0 else 1 for v in holes.raw]
    for i, j in [(4, 4), (0, 0), (8, 8), (2, 6)]:
        holes.raw[i * 9 + j] = 0
    grids["holes"] = holes

    # The A-D diagonal and the alternating one.
    grids["adtri"] = tl.random_grid("adtri", 17, 17, rng, "f32le", dx=1.0, dz=1.0, triangulation="ad")
    grids["alt"] = tl.random_grid("alt", 13, 15, rng, "i16le", dx=0.75, dz=0.75, triangulation="alternating",
                                  scale=0.1, offset=5.0)

    # 2 x 2 tiles with one tile left out of "files": a hole.
    gap = tl.random_grid("gap", 9, 9, rng, "u16le", dx=1.0, dz=1.0, normalize=False)
    grids["gap"] = tl.Grid(**{**gap.__dict__, "tile_size": 5, "tile_rows": 2, "tile_cols": 2,
                              "holes": {(1, 0)}})

    for name, g in grids.items():
        tl.write_terrain(root / name, g)
    return grids


@pytest.fixture(scope="session")
def main_server(terrains):
    server = tl.Server([g.manifest_path for g in terrains.values()])
    yield server
    server.cleanup()


@pytest.fixture(scope="session")
def api(main_server):
    a = Api(main_server)
    yield a
    a.session.close()


@pytest.fixture(scope="session")
def limits_api(terrains):
    server = tl.Server(["--max-points", LIMIT_POINTS, "--max-body-mb", LIMIT_BODY_MB,
                        terrains["rand"].manifest_path])
    a = Api(server)
    yield a
    a.session.close()
    server.cleanup()


@pytest.fixture
def fresh_server(terrains):
    """Starts servers for one test (signals, timeouts) and stops them after it."""
    started = []

    def start(*args):
        s = tl.Server(list(args))
        started.append(s)
        return s

    yield start
    for s in started:
        s.cleanup()
