"""Independent oracles for two things the other suites only check against the server itself:

- Layouts: `rows_run` south and north, with the bc, ad and alternating triangulations, over
  odd and even numbers of cell rows, in one file and in tiles. The terrain is written by
  terrain_testlib (a north-running file holds its rows south first, tile rows reversed) and
  every batch height must equal the Python oracle's, bit for bit (or within
  terrain_testlib.TOLERANCE). The alternating triangulation counts a cell's row in the
  manifest's own row direction (server/core/surface.h): with rows running north the cell
  between north-first sample rows r and r + 1 is the manifest's cell row rows-2-r. That flips
  the parity only when the number of cell rows is even, so both counts are tested.
- PNG tiles: data/demo's 16-bit greyscale PNG tiles decoded here with zlib and struct only
  (filters 0-4 undone by hand), stitched by data/demo/terrain.json's layout, encoded by its
  scale/offset/normalize, and the server's answers (single GETs and a JSON batch) compared
  with the oracle on that grid.
"""
from __future__ import annotations

import json
import math
import random
import struct
import zlib

import pytest
import requests

import terrain_testlib as tl

TRIANGULATIONS = ("bc", "ad", "alternating")
ROWS_RUN = ("south", "north")
# (label, rows, cols, tile_size, tile_rows, tile_cols): single files with an odd (11) and an even
# (10) number of cell rows, and tiled worlds with 9 (3 tiles of 4) and 12 (3 tiles of 5) cell rows.
LAYOUTS = (
    ("file-oddrows", 12, 9, 0, 1, 1),
    ("file-evenrows", 11, 9, 0, 1, 1),
    ("tiles-oddrows", 10, 7, 4, 3, 2),
    ("tiles-evenrows", 13, 9, 5, 3, 2),
)
CASES = [(tri, run, layout) for tri in TRIANGULATIONS for run in ROWS_RUN for layout in LAYOUTS]


def case_id(case):
    tri, run, layout = case
    return f"{tri}-{run}-{layout[0]}"


def make_grid(tri, run, layout, rng):
    label, rows, cols, size, trows, tcols = layout
    name = f"{tri}-{run}-{label}"
    g = tl.random_grid(name, rows, cols, rng, "f32le", dx=1.25, dz=0.75, triangulation=tri)
    g.rows_run = run
    if size:
        g.tile_size, g.tile_rows, g.tile_cols = size, trows, tcols
    return g


@pytest.fixture(scope="module")
def layouts(tmp_path_factory):
    """Every layout case written to disk and served by one server: ({name: Grid}, Api-like url)."""
    root = tmp_path_factory.mktemp("layouts")
    rng = random.Random(6061)
    grids = {}
    for case in CASES:
        g = make_grid(*case, rng)
        tl.write_terrain(root / g.name, g)
        grids[case_id(case)] = g
    server = tl.Server([g.manifest_path for g in grids.values()])
    try:
        yield grids, server
    finally:
        server.cleanup()


def query_points(g: tl.Grid, rng: random.Random):
    """Random points over the bounds (and a little past them), plus samples, edges and diagonals."""
    return tl.random_points(g, 1500, rng, margin_cells=0.2) + tl.special_points(g)


def post_binary(server, name, points):
    r = requests.post(f"{server.url}/v1/terrains/{name}/heights", data=tl.pack_points(points),
                      headers={"Content-Type": "application/octet-stream", "Connection": "close"},
                      timeout=(5, 60))
    assert r.status_code == 200, r.text[:300]
    got = tl.unpack_heights(r.content)
    assert len(got) == len(points)
    return got


def post_json(server, name, points):
    r = requests.post(f"{server.url}/v1/terrains/{name}/heights", json={"points": [list(p) for p in points]},
                      headers={"Connection": "close"}, timeout=(5, 60))
    assert r.status_code == 200, r.text[:300]
    got = r.json()["heights"]
    assert len(got) == len(points)
    return got


def mismatches(points, got, want, limit=10):
    return [(p, h, w) for p, h, w in zip(points, got, want) if not tl.same_height(h, w)][:limit]


def variant(g: tl.Grid, **changes) -> tl.Grid:
    return tl.Grid(**{**g.__dict__, **changes})


def in_cells(g: tl.Grid, points):
    """The points strictly inside a cell (not on a grid line or a diagonal of either kind)."""
    out = []
    for x, z in points:
        cell = g.locate(x, z)
        if cell is None:
            continue
        _, _, s, t = cell
        if 1e-6 < s < 1 - 1e-6 and 1e-6 < t < 1 - 1e-6 and abs(s + t - 1) > 1e-6 and abs(s - t) > 1e-6:
            out.append((x, z))
    return out


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_batch_heights_match_the_oracle(layouts, case):
    grids, server = layouts
    g = grids[case_id(case)]
    rng = random.Random(case_id(case))
    points = query_points(g, rng)
    want = [g.height(x, z) for x, z in points]
    assert sum(w is not None for w in want) > 1000, "the points must mostly be on the terrain"

    got = post_binary(server, g.name, points)
    bad = mismatches(points, got, want)
    assert not bad, f"{g.name}: {len(bad)}+ binary batch heights differ from the oracle: {bad}"

    some = points[::7]
    got_json = post_json(server, g.name, some)
    bad = mismatches(some, got_json, [g.height(x, z) for x, z in some])
    assert not bad, f"{g.name}: JSON batch heights differ from the oracle: {bad}"


@pytest.mark.parametrize("case", [c for c in CASES if c[2][0] == "file-oddrows"], ids=case_id)
def test_single_heights_match_the_oracle(layouts, case):
    """The single-point route (the scalar path, not the batch kernel) on the same worlds."""
    grids, server = layouts
    g = grids[case_id(case)]
    rng = random.Random("single-" + case_id(case))
    with tl.KeepAliveSession() as s:
        for x, z in tl.random_points(g, 60, rng):
            r = s.get(f"{server.url}/v1/terrains/{g.name}/height", params={"x": repr(x), "z": repr(z)},
                      timeout=(5, 30))
            assert r.status_code == 200, r.text[:300]
            assert tl.same_height(r.json()["height"], g.height(x, z)), (x, z, r.text, g.height(x, z))


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_the_oracle_tells_the_layouts_apart(layouts, case):
    """What makes the comparison above able to fail: at interior points the oracle of this world
    differs from the oracle of the same file read with its rows the other way up, and from the
    other triangulations; for alternating with an even number of cell rows, also from the parity
    counted north-first instead of in the manifest's direction."""
    grids, _ = layouts
    g = grids[case_id(case)]
    pts = in_cells(g, tl.random_points(g, 400, random.Random("apart-" + case_id(case))))
    assert len(pts) > 300
    want = [g.height(x, z) for x, z in pts]

    def differing(other):
        return sum(not tl.same_height(other.height(x, z), w) for (x, z), w in zip(pts, want))

    # The same bytes with rows_run read the other way: the world upside down.
    flipped_raw = [v for i in reversed(range(g.rows)) for v in g.raw[i * g.cols:(i + 1) * g.cols]]
    other_run = "south" if g.rows_run == "north" else "north"
    assert differing(variant(g, raw=flipped_raw, rows_run=other_run)) > len(pts) // 2
    for tri in TRIANGULATIONS:
        if tri != g.triangulation:
            assert differing(variant(g, triangulation=tri)) > len(pts) // 5, tri
    if g.triangulation == "alternating":
        other_parity = differing(variant(g, rows_run=other_run))
        if (g.rows - 1) % 2 == 0:
            assert other_parity > len(pts) // 2, "an even number of cell rows flips the parity"
        else:
            assert other_parity == 0, "an odd number of cell rows keeps the parity"


def test_north_file_is_stored_south_first(layouts):
    """The writer really reverses the rows: a north-running file's first row is the oracle's
    southern-most row, so the server cannot pass by ignoring rows_run."""
    grids, _ = layouts
    g = grids[case_id(("bc", "north", LAYOUTS[0]))]
    data = open(g.manifest_path.replace("terrain.json", "height.raw"), "rb").read()
    first_row = list(struct.unpack("<%df" % g.cols, data[:4 * g.cols]))
    assert first_row == g.raw[(g.rows - 1) * g.cols:]
    assert first_row != g.raw[:g.cols]
    manifest = json.loads(open(g.manifest_path).read())
    assert manifest["rows_run"] == "north" and manifest["triangulation"] == "bc"


# --------------------------------------------------------------------------
# PNG tiles, decoded here

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
CHANNELS = {0: 1, 2: 3, 4: 2, 6: 4}  # colour type -> samples a pixel (no palettes)


def decode_png(data: bytes):
    """(width, height, bit depth, first-channel samples row by row) of a non-interlaced
    greyscale or truecolour PNG of 8 or 16 bits a sample, with zlib and struct only."""
    assert data[:8] == PNG_SIGNATURE, "not a PNG"
    at, idat, header = 8, b"", None
    while at < len(data):
        length, ctype = struct.unpack(">I4s", data[at:at + 8])
        chunk = data[at + 8:at + 8 + length]
        crc, = struct.unpack(">I", data[at + 8 + length:at + 12 + length])
        assert zlib.crc32(ctype + chunk) == crc, f"bad CRC in {ctype}"
        if ctype == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif ctype == b"IDAT":
            idat += chunk
        elif ctype == b"IEND":
            break
        at += 12 + length
    width, height, depth, colour, compression, filter_method, interlace = header
    assert depth in (8, 16) and colour in CHANNELS, (depth, colour)
    assert compression == 0 and filter_method == 0 and interlace == 0, header
    bpp = CHANNELS[colour] * depth // 8  # bytes a pixel: the filters' left neighbour distance
    stride = width * bpp
    raw = zlib.decompress(idat)
    assert len(raw) == height * (stride + 1), (len(raw), height, stride)
    prev = bytearray(stride)
    samples = []
    for r in range(height):
        f = raw[r * (stride + 1)]
        line = bytearray(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)])
        if f == 1:  # Sub
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif f == 2:  # Up
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif f == 3:  # Average
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + (a + prev[i]) // 2) & 255
        elif f == 4:  # Paeth
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        else:
            assert f == 0, f"unknown filter type {f} in row {r}"
        for px in range(width):
            o = px * bpp
            samples.append(line[o] << 8 | line[o + 1] if depth == 16 else line[o])
        prev = line
    return width, height, depth, samples


def png_world(folder) -> tl.Grid:
    """The oracle's Grid of a tiled PNG manifest (tiles.pattern, the default centre origin)."""
    m = json.loads((folder / "terrain.json").read_text())
    tiles = m["tiles"]
    n, trows, tcols, step = tiles["size"], tiles["rows"], tiles["cols"], tiles["size"] - 1
    rows, cols = trows * step + 1, tcols * step + 1
    north = m.get("rows_run", "south") == "north"
    assert m.get("origin", "center") == "center", "the oracle places the grid centred"
    world = [None] * (rows * cols)
    depths = set()
    for mr in range(trows):
        for c in range(tcols):
            path = folder / tiles["pattern"].replace("{row}", str(mr)).replace("{col}", str(c))
            w, h, depth, samples = decode_png(path.read_bytes())
            assert (w, h) == (n, n), (path, w, h)
            depths.add(depth)
            r = trows - 1 - mr if north else mr  # tile row from the north
            for i in range(n):
                src = (n - 1 - i) if north else i
                for j in range(n):
                    k = (r * step + i) * cols + c * step + j
                    v = samples[src * n + j]
                    # Tiles share their edge samples: a seam must agree (the server refuses otherwise).
                    assert world[k] is None or world[k] == v, (path, i, j, world[k], v)
                    world[k] = v
    assert None not in world and len(depths) == 1
    spacing = m["cell_spacing"]
    dx, dz = (spacing, spacing) if isinstance(spacing, (int, float)) else spacing
    height = m.get("height", {})
    return tl.Grid(name=m["name"], rows=rows, cols=cols, raw=world, raw_type="u16le" if 16 in depths else "u8",
                   dx=float(dx), dz=float(dz), scale=float(height.get("scale", 1.0)),
                   offset=float(height.get("offset", 0.0)), normalize=height.get("normalize", True),
                   nodata=height.get("nodata"), triangulation=m.get("triangulation", "bc"),
                   rows_run="north" if north else "south")


def encode_png(width, height, depth, samples, filters) -> bytes:
    """A greyscale PNG of `samples` (row by row), row r filtered with filters[r % len(filters)]:
    the decoder above and the server's (libpng, through OpenImageIO) must both undo it."""
    bpp = depth // 8
    stride = width * bpp

    def row_bytes(r):
        vals = samples[r * width:(r + 1) * width]
        return bytes(b for v in vals for b in ((v >> 8, v & 255) if depth == 16 else (v,)))

    out, prev = bytearray(), bytes(stride)
    for r in range(height):
        line = row_bytes(r)
        f = filters[r % len(filters)]
        enc = bytearray(stride)
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 0:
                pred = 0
            elif f == 1:
                pred = a
            elif f == 2:
                pred = b
            elif f == 3:
                pred = (a + b) // 2
            else:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else b if pb <= pc else c
            enc[i] = (line[i] - pred) & 255
        out += bytes([f]) + enc
        prev = line

    def chunk(ctype, body):
        return struct.pack(">I", len(body)) + ctype + body + struct.pack(">I", zlib.crc32(ctype + body))

    return (PNG_SIGNATURE + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(bytes(out), 6)) + chunk(b"IEND", b""))


def write_png_terrain(folder, g: tl.Grid, depth: int):
    """g as tiles of greyscale PNGs (tiles.pattern), every filter type used in every tile."""
    n, step, north = g.tile_size, g.tile_size - 1, g.rows_run == "north"
    (folder / "tiles").mkdir(parents=True)
    for mr in range(g.tile_rows):
        r = g.tile_rows - 1 - mr if north else mr
        for c in range(g.tile_cols):
            rows = [(r * step + i) for i in range(n)]
            if north:
                rows.reverse()
            vals = [g.raw[i * g.cols + c * step + j] for i in rows for j in range(n)]
            filters = [(mr * 2 + c + k) % 5 for k in range(5)]
            (folder / "tiles" / f"r{mr}_c{c}.png").write_bytes(encode_png(n, n, depth, vals, filters))
    (folder / "terrain.json").write_text(json.dumps({
        "name": g.name, "cell_spacing": [g.dx, g.dz], "origin": "center", "rows_run": g.rows_run,
        "triangulation": g.triangulation,
        "height": {"scale": g.scale, "offset": g.offset, "normalize": g.normalize, "nodata": None},
        "tiles": {"size": n, "rows": g.tile_rows, "cols": g.tile_cols, "pattern": "tiles/r{row}_c{col}.png"}}))


@pytest.mark.parametrize("depth,rows_run,tri", [(16, "south", "bc"), (16, "north", "alternating"), (8, "north", "ad")])
def test_png_filters_decode_like_the_server(tmp_path, depth, rows_run, tri):
    """data/demo's PNGs only use filter 0: PNG tiles written here with filters 1-4 (Sub, Up,
    Average, Paeth) in every tile decode, by decode_png, to the samples written, and the server
    (libpng) answers the oracle's heights on them, so neither decoder can be wrong alone."""
    rng = random.Random(f"png-{depth}-{rows_run}")
    rows, cols = 3 * 8 + 1, 2 * 8 + 1
    g = tl.random_grid(f"png{depth}", rows, cols, rng, "u16le" if depth == 16 else "u8", dx=2.0, dz=3.0,
                       scale=400.0, offset=-25.0, normalize=True, triangulation=tri)
    g.rows_run, g.tile_size, g.tile_rows, g.tile_cols = rows_run, 9, 3, 2
    folder = tmp_path / g.name
    write_png_terrain(folder, g, depth)
    decoded = png_world(folder)
    assert decoded.raw == g.raw and (decoded.rows, decoded.cols) == (rows, cols)
    assert decoded.rows_run == rows_run and decoded.raw_type == g.raw_type
    server = tl.Server(["--no-access-log", str(folder)])
    try:
        points = query_points(g, rng)
        got = post_binary(server, g.name, points)
        bad = mismatches(points, got, [g.height(x, z) for x, z in points])
        assert not bad, f"{len(bad)}+ heights of filtered PNG tiles differ from the oracle: {bad}"
    finally:
        server.cleanup()


@pytest.fixture(scope="module")
def demo():
    grid = png_world(tl.REPO / "data" / "demo")
    server = tl.Server(["--no-access-log", str(tl.REPO / "data" / "demo")])
    try:
        yield grid, server
    finally:
        server.cleanup()


def test_demo_png_decodes_to_the_documented_grid(demo):
    """data/README.md: 321 x 385 samples, integer metres 236..1076, x in +-14304, z in +-14800."""
    g, _ = demo
    assert (g.rows, g.cols) == (321, 385)
    lo, hi = g.height_range()
    assert 236 <= lo < hi <= 1076, (lo, hi)
    assert hi - lo > 300, "a real DEM, not a flat or constant decode"
    b = g.bounds()
    assert (b["min_x"], b["max_x"], b["min_z"], b["max_z"]) == (-14304.0, 14304.0, -14800.0, 14800.0)


def test_demo_single_heights_match_the_decoded_pngs(demo):
    g, server = demo
    rng = random.Random(4242)
    b = g.bounds()
    points = [(rng.uniform(b["min_x"], b["max_x"]), rng.uniform(b["min_z"], b["max_z"])) for _ in range(150)]
    # Samples: their heights are the PNG's integers, whatever the interpolation.
    samples = [(rng.randrange(g.rows), rng.randrange(g.cols)) for _ in range(50)]
    points += [g.sample_xz(i, j) for i, j in samples]
    with tl.KeepAliveSession() as s:
        for k, (x, z) in enumerate(points):
            r = s.get(f"{server.url}/v1/terrains/demo/height", params={"x": repr(x), "z": repr(z)},
                      timeout=(5, 30))
            assert r.status_code == 200, r.text[:300]
            got, want = r.json()["height"], g.height(x, z)
            assert want is not None and tl.same_height(got, want), (x, z, got, want)
            if k >= 150:
                i, j = samples[k - 150]
                assert got == g.raw[i * g.cols + j] * g.scale + g.offset, (i, j, got)


def test_demo_json_batch_matches_the_decoded_pngs(demo):
    g, server = demo
    rng = random.Random(777)
    b = g.bounds()
    points = [(rng.uniform(b["min_x"], b["max_x"]), rng.uniform(b["min_z"], b["max_z"])) for _ in range(3000)]
    got = post_json(server, "demo", points)
    want = [g.height(x, z) for x, z in points]
    assert all(w is not None for w in want)
    bad = mismatches(points, got, want)
    assert not bad, f"{len(bad)}+ demo heights differ from the decoded PNGs: {bad}"
    # The comparison can fail: the heights vary, and the neighbouring cell's heights are not these.
    assert len({round(h, 3) for h in got}) > 1000
    shifted = [g.height(x + g.dx, z) for x, z in points]
    assert sum(not tl.same_height(h, s) for h, s in zip(got, shifted) if s is not None) > 2500
