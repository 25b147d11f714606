"""Mesh export and previews (API.md section 6) against the real server.

The exported meshes are re-read with independent readers written here (the
GLB container and its accessors with struct, the OBJ text line by line) and
checked against the service itself and the seed oracle: every triangle's
vertices lie on the service's heights, each cell is split by the manifest's
triangulation, counter-clockwise seen from +y, and the height of the mesh
triangle under a random point equals GET /height there. Also: coarse steps,
bboxes, the 413 limit, hillshade PNGs of exactly W x H, and the viewer page.
"""
from __future__ import annotations

import json
import math
import random
import struct
import zlib

import pytest

import terrain_testlib as tl
from conftest import LIMIT_POINTS, Api

GLB_MAGIC = 0x46546C67
COMPONENTS = {5126: ("f", 4), 5125: ("I", 4), 5123: ("H", 2), 5121: ("B", 1)}
WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


# --------------------------------------------------------------------------
# Independent readers


def read_glb(data: bytes):
    """(json, positions, normals, triangles, eps): positions absolute (x, y, -z), translation added;
    eps[k] bounds the float32 rounding of axis k (positions are float32 relative to the translation)."""
    magic, version, length = struct.unpack_from("<III", data, 0)
    assert magic == GLB_MAGIC and version == 2 and length == len(data)
    chunks = []
    at = 12
    while at < len(data):
        clen, ctype = struct.unpack_from("<II", data, at)
        assert clen % 4 == 0
        chunks.append((ctype, data[at + 8:at + 8 + clen]))
        at += 8 + clen
    assert at == len(data)
    assert chunks[0][0] == 0x4E4F534A and chunks[1][0] == 0x004E4942
    doc = json.loads(chunks[0][1].decode("utf-8"))
    binary = chunks[1][1]
    assert doc["asset"]["version"] == "2.0"
    assert doc["buffers"][0]["byteLength"] <= len(binary)

    def accessor(i):
        acc = doc["accessors"][i]
        view = doc["bufferViews"][acc["bufferView"]]
        fmt, size = COMPONENTS[acc["componentType"]]
        width = WIDTHS[acc["type"]]
        stride = view.get("byteStride", size * width)
        base = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        assert base + stride * (acc["count"] - 1) + size * width <= view.get("byteOffset", 0) + view["byteLength"]
        return [struct.unpack_from("<" + fmt * width, binary, base + k * stride) for k in range(acc["count"])]

    prim = doc["meshes"][doc["nodes"][0]["mesh"]]["primitives"][0]
    assert prim.get("mode", 4) == 4
    tx, ty, tz = doc["nodes"][0].get("translation", [0, 0, 0])
    rel = accessor(prim["attributes"]["POSITION"])
    acc = doc["accessors"][prim["attributes"]["POSITION"]]
    for k in range(3):  # accessor bounds hold
        assert min(p[k] for p in rel) >= acc["min"][k] and max(p[k] for p in rel) <= acc["max"][k]
    positions = [(p[0] + tx, p[1] + ty, p[2] + tz) for p in rel]
    eps = [2.4e-7 * max(abs(p[k]) for p in rel) + 1e-12 for k in range(3)]
    normals = accessor(prim["attributes"]["NORMAL"])
    flat = [i[0] for i in accessor(prim["indices"])]
    triangles = [tuple(flat[k:k + 3]) for k in range(0, len(flat), 3)]
    return doc, positions, normals, triangles, eps


def read_obj(text: str):
    """(positions, normals, triangles), 0-based."""
    positions, normals, triangles = [], [], []
    for line in text.splitlines():
        parts = line.split()
        if not parts or parts[0].startswith("#"):
            continue
        if parts[0] == "v":
            positions.append(tuple(float(v) for v in parts[1:4]))
        elif parts[0] == "vn":
            normals.append(tuple(float(v) for v in parts[1:4]))
        elif parts[0] == "f":
            refs = [p.split("/") for p in parts[1:]]
            assert len(refs) == 3 and all(r[0] == r[2] for r in refs)
            triangles.append(tuple(int(r[0]) - 1 for r in refs))
    return positions, normals, triangles


def png_size(data: bytes):
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "PNG signature"
    length, ctype = struct.unpack(">I4s", data[8:16])
    assert ctype == b"IHDR" and length == 13
    width, height, depth, colour = struct.unpack(">IIBB", data[16:26])
    return width, height, depth, colour


def png_alpha(data: bytes):
    """The alpha channel of an 8-bit RGBA non-interlaced PNG, row by row."""
    return [row[3::4] for row in png_rgba(data)]


def png_rgba(data: bytes):
    """The pixels of an 8-bit RGBA non-interlaced PNG: one bytes object (R, G, B, A, ...) per row."""
    width, height, depth, colour = png_size(data)
    assert depth == 8 and colour == 6
    at, idat = 8, b""
    while at < len(data):
        length, ctype = struct.unpack(">I4s", data[at:at + 8])
        if ctype == b"IDAT":
            idat += data[at + 8:at + 8 + length]
        at += 12 + length
    raw = zlib.decompress(idat)
    bpp, stride = 4, width * 4
    rows, prev = [], bytearray(stride)
    for r in range(height):
        f = raw[r * (stride + 1)]
        line = bytearray(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return rows


# --------------------------------------------------------------------------
# Geometry helpers


def cross_y(a, b, c):
    e1x, e1z, e2x, e2z = b[0] - a[0], b[2] - a[2], c[0] - a[0], c[2] - a[2]
    return e1z * e2x - e1x * e2z


def mesh_height(positions, triangles, x, z, index=None, eps=None):
    """The height of the triangle holding local (x, z), by barycentric interpolation; None if none.
    With eps (read_glb's), returns (height, tolerance) for float32 positions."""
    X, Z = x, -z
    for tri in (index if index is not None else triangles):
        a, b, c = (positions[v] for v in tri)
        det = (b[0] - a[0]) * (c[2] - a[2]) - (c[0] - a[0]) * (b[2] - a[2])
        u = ((X - a[0]) * (c[2] - a[2]) - (c[0] - a[0]) * (Z - a[2])) / det
        v = ((b[0] - a[0]) * (Z - a[2]) - (X - a[0]) * (b[2] - a[2])) / det
        if u >= -1e-9 and v >= -1e-9 and u + v <= 1 + 1e-9:
            h = a[1] + u * (b[1] - a[1]) + v * (c[1] - a[1])
            if eps is None:
                return h
            # The plane's slopes carry the x/z rounding into the height.
            gx = ((b[1] - a[1]) * (c[2] - a[2]) - (c[1] - a[1]) * (b[2] - a[2])) / det
            gz = ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])) / det
            return h, 2 * (eps[1] + (abs(gx) + abs(gz)) * max(eps[0], eps[2])) + 1e-9 * abs(h)
    return None


def service_heights(api, name, points):
    r = api.post(f"/v1/terrains/{name}/heights", json={"points": [list(p) for p in points]})
    assert r.status_code == 200, r.text
    return r.json()["heights"]


def close(a, b, eps):
    # glb positions are float32 relative to the node's translation: eps from read_glb.
    return abs(a - b) <= eps + 1e-12 * abs(b)


def get_mesh(api, name, fmt="glb", **params):
    q = "&".join(f"{k}={v}" for k, v in {"format": fmt, **params}.items())
    r = api.get(f"/v1/terrains/{name}/mesh?{q}")
    assert r.status_code == 200, r.text
    return r


MESH_TERRAINS = ["rand", "tiled", "holes", "adtri", "alt", "gap"]


@pytest.mark.parametrize("name", MESH_TERRAINS)
def test_glb_triangles_are_the_service_surface(api, terrains, name):
    g = terrains[name]
    r = get_mesh(api, name)
    assert r.headers["Content-Type"] == "model/gltf-binary"
    doc, pos, normals, tris, eps = read_glb(r.content)
    assert len(pos) == g.rows * g.cols == len(normals)

    # One vertex per sample, at the sample's (x, -z).
    for i in range(g.rows):
        for j in range(g.cols):
            x, z = g.sample_xz(i, j)
            p = pos[i * g.cols + j]
            assert close(p[0], x, eps[0]) and close(p[2], -z, eps[2]), (i, j, p, x, z)

    # The cells' triangles: the manifest's diagonal, only where every corner has data.
    want = set()
    for row in range(g.rows - 1):
        for col in range(g.cols - 1):
            first, second = tl.cell_faces(g, row, col)
            a, b = row * g.cols + col, row * g.cols + col + 1
            c, d = a + g.cols, b + g.cols
            corners = [(a, b, c), (d, c, b)] if tl.cell_uses_bc(g, row, col) else [(a, b, d), (a, d, c)]
            for face, ids in zip((first, second), corners):
                if face is not None:
                    want.add(frozenset(ids))
    assert {frozenset(t) for t in tris} == want
    assert len(tris) == len(want)

    # Every triangle: counter-clockwise from +y, its vertices on the service's heights.
    used = sorted({v for t in tris for v in t})
    heights = service_heights(api, name, [(pos[v][0], -pos[v][2]) for v in used])
    by_vertex = dict(zip(used, heights))
    for t in tris:
        assert cross_y(*(pos[v] for v in t)) > 0, f"triangle {t} is clockwise from +y"
        for v in t:
            i, j = divmod(v, g.cols)
            oracle = g.value(i, j)
            assert oracle is not None
            assert close(pos[v][1], oracle, eps[1]), (v, pos[v][1], oracle)
            # The service's height at a vertex comes from the cell floor() picks; it is
            # the vertex's own height whenever that cell's face has data.
            if by_vertex[v] is not None:
                assert close(pos[v][1], by_vertex[v], eps[1]), (v, pos[v][1], by_vertex[v])
    for n in normals:
        assert abs(math.sqrt(sum(c * c for c in n)) - 1) < 1e-5 and n[1] > 0
    assert doc["extras"]["step"] == 1


@pytest.mark.parametrize("name", ["rand", "alt", "holes", "tiled"])
def test_random_points_mesh_height_is_get_height(api, terrains, name):
    g = terrains[name]
    _, pos, _, tris, eps = read_glb(get_mesh(api, name).content)
    # Triangles by cell, so each point looks at two.
    by_cell = {}
    for t in tris:
        i = min(v // g.cols for v in t)
        j = min(v % g.cols for v in t)
        by_cell.setdefault((i, j), []).append(t)
    rng = random.Random(hash(name) & 0xffff)
    checked = 0
    for x, z in tl.random_points(g, 120, rng):
        cell = tl._cell_of(g, x, z)
        if cell is None:
            continue
        found = mesh_height(pos, tris, x, z, by_cell.get(cell[:2], []), eps)
        r = api.get(f"/v1/terrains/{name}/height?x={x!r}&z={z!r}")
        if found is None:
            assert r.status_code == 404 and r.json()["error"]["code"] == "no_data", (x, z, r.text)
            continue
        assert r.status_code == 200, r.text
        h_mesh, tol = found
        assert abs(h_mesh - r.json()["height"]) <= tol, (x, z, h_mesh, tol, r.json())
        checked += 1
    assert checked > 30


@pytest.mark.parametrize("name", ["rand", "adtri", "holes"])
def test_obj_matches_glb_and_is_exact(api, terrains, name):
    g = terrains[name]
    r = get_mesh(api, name, "obj")
    assert r.headers["Content-Type"].startswith("model/obj")
    pos, normals, tris = read_obj(r.text)
    _, gpos, _, gtris, _ = read_glb(get_mesh(api, name).content)
    assert tris == gtris
    assert len(pos) == len(normals) == g.rows * g.cols
    for v, p in enumerate(pos):
        i, j = divmod(v, g.cols)
        x, z = g.sample_xz(i, j)
        assert p[0] == x and p[2] == -z  # exact: OBJ positions are full precision
        h = g.value(i, j)
        if h is not None:
            assert p[1] == h, (i, j, p[1], h)
    rng = random.Random(7)
    pts = tl.random_points(g, 60, rng)
    hs = service_heights(api, name, pts)
    for (x, z), h in zip(pts, hs):
        hm = mesh_height(pos, tris, x, z)
        assert (hm is None) == (h is None), (x, z, hm, h)
        if h is not None:
            assert abs(hm - h) <= 1e-9 * max(1, abs(h)), (x, z, hm, h)


def test_coarse_step_keeps_extent_and_vertices_on_surface(api, terrains):
    g = terrains["rand"]  # 29 x 37
    _, pos, _, tris, eps = read_glb(get_mesh(api, "rand", step=4).content)
    rows = [0, 4, 8, 12, 16, 20, 24, 28]
    cols = [0, 4, 8, 12, 16, 20, 24, 28, 32, 36]
    assert len(pos) == len(rows) * len(cols)
    assert len(tris) == 2 * (len(rows) - 1) * (len(cols) - 1)
    pts = [(pos[v][0], -pos[v][2]) for v in range(len(pos))]
    hs = service_heights(api, "rand", pts)
    for k, (i, j) in enumerate((i, j) for i in rows for j in cols):
        x, z = g.sample_xz(i, j)
        assert close(pos[k][0], x, eps[0]) and close(pos[k][2], -z, eps[2])
        assert close(pos[k][1], g.value(i, j), eps[1]) and close(pos[k][1], hs[k], eps[1])
    # The last row and column are kept when the step does not divide the span.
    _, pos5, _, _, eps5 = read_glb(get_mesh(api, "rand", step=5).content)
    assert len(pos5) == 7 * 9  # rows 0 5 .. 25 28, cols 0 5 .. 35 36
    x_last, z_last = g.sample_xz(g.rows - 1, g.cols - 1)
    assert close(pos5[-1][0], x_last, eps5[0]) and close(pos5[-1][2], -z_last, eps5[2])


def test_bbox_selects_the_cells_it_meets(api, terrains):
    g = terrains["rand"]
    x0, z0 = g.sample_xz(10, 5)
    x1, z1 = g.sample_xz(14, 9)
    # Slightly inside the samples: rounded outwards to the same range.
    bbox = f"{x0 + 0.1 * g.dx},{z1 + 0.1 * g.dz},{x1 - 0.1 * g.dx},{z0 - 0.1 * g.dz}"
    _, pos, _, tris, eps = read_glb(get_mesh(api, "rand", bbox=bbox).content)
    assert len(pos) == 5 * 5 and len(tris) == 32
    assert close(pos[0][0], x0, eps[0]) and close(pos[0][2], -z0, eps[2])
    assert close(pos[-1][0], x1, eps[0]) and close(pos[-1][2], -z1, eps[2])
    b = g.bounds()
    r = api.get(f"/v1/terrains/rand/mesh?bbox={b['max_x'] + 10},0,{b['max_x'] + 20},1")
    assert r.status_code == 400 and r.json()["error"]["code"] == "invalid_parameter"


@pytest.mark.parametrize("query", ["step=0", "step=1.5", "step=x", "format=stl", "bbox=1,2,3", "bbox=3,0,1,1",
                                   "bbox=0,0,nan,1", "size=3", "step=1&step=2"])
def test_mesh_bad_parameters(api, query):
    r = api.get(f"/v1/terrains/rand/mesh?{query}")
    assert r.status_code == 400, (query, r.text)
    assert r.json()["error"]["code"] == "invalid_parameter"


def test_mesh_and_hillshade_limits(limits_api, terrains):
    g = terrains["rand"]
    assert g.rows * g.cols > LIMIT_POINTS
    r = limits_api.get("/v1/terrains/rand/mesh")
    assert r.status_code == 413
    err = r.json()["error"]
    assert err["code"] == "too_many_points" and "step" in err["message"]
    assert limits_api.get("/v1/terrains/rand/mesh?step=2").status_code == 200
    r = limits_api.get("/v1/terrains/rand/hillshade.png?width=40&height=30")
    assert r.status_code == 413 and r.json()["error"]["code"] == "too_many_points"
    assert limits_api.get("/v1/terrains/rand/hillshade.png?width=40&height=25").status_code == 200


def test_unknown_terrain(api):
    for path in ("/v1/terrains/nope/mesh", "/v1/terrains/nope/hillshade.png"):
        r = api.get(path)
        assert r.status_code == 404 and r.json()["error"]["code"] == "unknown_terrain"


@pytest.mark.parametrize("w,h", [(1, 1), (37, 19), (200, 120)])
@pytest.mark.parametrize("color", ["gray", "elevation"])
def test_hillshade_is_exactly_w_by_h(api, w, h, color):
    r = api.get(f"/v1/terrains/tiled/hillshade.png?width={w}&height={h}&color={color}")
    assert r.status_code == 200, r.text
    assert r.headers["Content-Type"] == "image/png"
    assert png_size(r.content) == (w, h, 8, 6)


def test_hillshade_of_a_region_and_transparency(api, terrains):
    g = terrains["rand"]
    b = g.bounds()
    # A bbox reaching past the east edge: the part outside is transparent.
    mid_x = 0.5 * (b["min_x"] + b["max_x"])
    width_x = b["max_x"] - mid_x
    bbox = f"{mid_x},{b['min_z']},{b['max_x'] + width_x},{b['max_z']}"
    r = api.get(f"/v1/terrains/rand/hillshade.png?width=40&height=20&bbox={bbox}")
    assert r.status_code == 200
    alpha = png_alpha(r.content)
    assert len(alpha) == 20 and all(len(row) == 40 for row in alpha)
    assert all(row[5] == 255 for row in alpha) and all(row[35] == 0 for row in alpha)
    # The default height keeps the bbox's aspect.
    r = api.get("/v1/terrains/rand/hillshade.png?width=100")
    w, h, _, _ = png_size(r.content)
    assert w == 100 and h == round(100 * (b["max_z"] - b["min_z"]) / (b["max_x"] - b["min_x"]))


@pytest.mark.parametrize("query", ["width=0", "width=1.5", "height=-3", "color=red", "altitude=91",
                                   "bbox=1,1,0,0", "foo=1"])
def test_hillshade_bad_parameters(api, query):
    r = api.get(f"/v1/terrains/rand/hillshade.png?{query}")
    assert r.status_code == 400, (query, r.text)


def test_viewer_page_and_files(api):
    r = api.get("/")
    assert r.status_code == 200 and r.headers["Content-Type"].startswith("text/html")
    assert "/viewer/viewer.js" in r.text and "/viewer/viewer.css" in r.text
    js = api.get("/viewer/viewer.js")
    assert js.status_code == 200 and js.headers["Content-Type"].startswith("text/javascript")
    css = api.get("/viewer/viewer.css")
    assert css.status_code == 200 and css.headers["Content-Type"].startswith("text/css")
    for bad in ("/viewer/nope.js", "/viewer/../CMakeLists.txt", "/viewer/%2e%2e/README.md", "/viewer/"):
        r = api.get(bad)
        assert r.status_code == 404, bad
    assert api.post("/", data=b"").status_code == 405


def test_openapi_documents_the_viewer_routes(api):
    doc = api.get("/openapi.json").json()
    for path in ("/v1/terrains/{name}/mesh", "/v1/terrains/{name}/hillshade.png", "/", "/viewer/viewer.js",
                 "/viewer/viewer.css"):
        assert "get" in doc["paths"][path], path


# --------------------------------------------------------------------------
# Limits at the exact boundary, the default format, exact normals, shading


def test_mesh_limit_is_exactly_max_points_vertices(fresh_server, terrains):
    """HandleMesh refuses when vertices > --max-points: a bbox of exactly 99 vertices (9 x 11
    samples) answers with all 99; one of 100 (10 x 10) is 413. The same server's hillshade
    counts pixels the same way: 9 x 11 answers, 10 x 10 is 413."""
    g = terrains["rand"]
    server = fresh_server("--max-points", 99, "--no-access-log", g.manifest_path)
    api = Api(server)

    def bbox(r0, c0, rows, cols):
        x0, z0 = g.sample_xz(r0, c0)
        x1, z1 = g.sample_xz(r0 + rows - 1, c0 + cols - 1)
        return f"{x0!r},{z1!r},{x1!r},{z0!r}"  # min_x,min_z,max_x,max_z on the samples themselves

    r = api.get(f"/v1/terrains/rand/mesh?bbox={bbox(3, 4, 9, 11)}")
    assert r.status_code == 200, r.text[:300]
    doc, pos, _, tris, eps = read_glb(r.content)
    assert len(pos) == 99 and len(tris) == 2 * 8 * 10
    assert (doc["extras"]["grid_rows"], doc["extras"]["grid_cols"]) == (9, 11)
    x0, z0 = g.sample_xz(3, 4)
    assert close(pos[0][0], x0, eps[0]) and close(pos[0][2], -z0, eps[2])
    r = api.get(f"/v1/terrains/rand/mesh?bbox={bbox(3, 4, 10, 10)}")
    assert r.status_code == 413, f"a 10 x 10 bbox answers {r.status_code} {r.headers.get('Content-Type')}"
    err = r.json()["error"]
    assert err["code"] == "too_many_points", err
    assert "has 100 vertices, more than this server's limit of 99" in err["message"], err
    # The same rule for the other format.
    assert api.get(f"/v1/terrains/rand/mesh?format=obj&bbox={bbox(3, 4, 9, 11)}").status_code == 200
    assert api.get(f"/v1/terrains/rand/mesh?format=obj&bbox={bbox(3, 4, 10, 10)}").status_code == 413
    ok = api.get("/v1/terrains/rand/hillshade.png?width=11&height=9")
    assert ok.status_code == 200 and png_size(ok.content)[:2] == (11, 9)
    r = api.get("/v1/terrains/rand/hillshade.png?width=10&height=10")
    assert r.status_code == 413 and r.json()["error"]["code"] == "too_many_points", r.text[:300]
    api.session.close()


def test_mesh_default_format_is_glb_of_the_whole_grid(api, terrains):
    """API.md 6: no format, bbox or step is glb, the whole terrain, step 1."""
    g = terrains["rand"]
    r = api.get("/v1/terrains/rand/mesh")
    assert r.status_code == 200, r.text[:300]
    assert r.headers["Content-Type"] == "model/gltf-binary"
    assert struct.unpack_from("<II", r.content, 0) == (GLB_MAGIC, 2)
    doc, pos, normals, tris, eps = read_glb(r.content)
    assert len(pos) == len(normals) == g.rows * g.cols
    assert len(tris) == 2 * (g.rows - 1) * (g.cols - 1)
    assert (doc["extras"]["grid_rows"], doc["extras"]["grid_cols"], doc["extras"]["step"]) == (g.rows, g.cols, 1)
    for v in (0, g.cols - 1, len(pos) - g.cols, len(pos) - 1):
        i, j = divmod(v, g.cols)
        x, z = g.sample_xz(i, j)
        assert close(pos[v][0], x, eps[0]) and close(pos[v][2], -z, eps[2]) and close(pos[v][1], g.value(i, j), eps[1])
    assert r.content == get_mesh(api, "rand", "glb").content


# Planes h = a*x + b*z + 50 on 9 x 7 samples (integer heights, exact in f32); the spacing
# differs in x and z so that a normal computed in cell units (not world units) is wrong.
PLANES = {"tilt": (3.0, -2.0), "facing_nw": (0.5, -0.5), "facing_se": (-0.5, 0.5), "level": (0.0, 0.0),
          "facing_e": (-0.75, 0.0)}
PLANE_DX, PLANE_DZ = 2.0, 0.5


def plane_grid(name, a, b):
    rows, cols = 9, 7
    raw = []
    for i in range(rows):
        for j in range(cols):
            x = (j - 0.5 * (cols - 1)) * PLANE_DX
            z = (0.5 * (rows - 1) - i) * PLANE_DZ
            raw.append(a * x + b * z + 50.0)
    return tl.Grid(name=name.replace("_", "-"), rows=rows, cols=cols, raw=raw, raw_type="f32le", dx=PLANE_DX,
                   dz=PLANE_DZ)


@pytest.fixture(scope="module")
def planes_api(tmp_path_factory):
    root = tmp_path_factory.mktemp("planes")
    grids = {}
    for key, (a, b) in PLANES.items():
        g = plane_grid(key, a, b)
        assert all(v == tl.f32(v) for v in g.raw)
        tl.write_terrain(root / key, g, {"triangulation": "alternating"})
        grids[key] = g
    server = tl.Server(["--no-access-log", *[g.manifest_path for g in grids.values()]])
    a = Api(server)
    yield a, grids
    a.session.close()
    server.cleanup()


def test_vertex_normals_of_a_tilted_plane_are_its_normal_in_gltf_frame(planes_api):
    """h = 3x - 2z + 50 in our frame (x east, z north); glTF's is (X, Y, Z) = (x, h, -z), where
    the plane is Y = 3X + 2Z + 50, whose upward unit normal is (-3, 1, -2) / sqrt(14). Every
    vertex normal (each an area-weighted mean of coplanar faces) must be exactly that, within
    float32 rounding: a normal left in our frame has +2/sqrt(14) in z, one computed in cell
    units (spacing 2 x 0.5) points elsewhere, a flipped one has y < 0."""
    api, grids = planes_api
    a, b = PLANES["tilt"]
    n = (-a, 1.0, b)
    length = math.sqrt(sum(c * c for c in n))
    want = tuple(c / length for c in n)  # (-0.8018, 0.2673, -0.5345)
    g = grids["tilt"]
    _, pos, normals, tris, eps = read_glb(get_mesh(api, "tilt").content)
    assert len(normals) == g.rows * g.cols
    for v, nv in enumerate(normals):
        assert all(abs(nv[k] - want[k]) <= 1e-6 for k in range(3)), (v, nv, want)
    # The faces themselves are counter-clockwise from +y and their geometric normals agree.
    for t in tris:
        p0, p1, p2 = (pos[v] for v in t)
        e1 = [p1[k] - p0[k] for k in range(3)]
        e2 = [p2[k] - p0[k] for k in range(3)]
        c = (e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0])
        lc = math.sqrt(sum(x * x for x in c))
        assert all(abs(c[k] / lc - want[k]) <= 1e-5 for k in range(3)), (t, c, want)
    obj_pos, obj_normals, _ = read_obj(get_mesh(api, "tilt", "obj").text)
    assert len(obj_normals) == len(obj_pos) == g.rows * g.cols
    for v, nv in enumerate(obj_normals):
        assert all(abs(nv[k] - want[k]) <= 1e-6 for k in range(3)), (v, nv, want)


def expected_shade(a, b, azimuth=315.0, altitude=45.0):
    """The gray value of a plane h = a*x + b*z (x east, z north) under the light of
    preview_handlers.cc: direction (sin az cos alt, sin alt, cos az cos alt) in (x, y, z),
    shade = max(0, n . light) with n the unit upward normal (-a, 1, -b) / |..|, 255 * shade rounded."""
    az, alt = math.radians(azimuth), math.radians(altitude)
    light = (math.sin(az) * math.cos(alt), math.sin(alt), math.cos(az) * math.cos(alt))
    n = (-a, 1.0, -b)
    shade = max(0.0, sum(n[k] * light[k] for k in range(3)) / math.sqrt(sum(c * c for c in n)))
    return round(255 * shade)


@pytest.mark.parametrize("name,azimuth,want", [
    ("facing_nw", None, 251),  # toward the default north-west light: (0.25 + 0.7071 + 0.25) / 1.2247
    ("facing_se", None, 43),   # away from it: (-0.25 + 0.7071 - 0.25) / 1.2247
    ("level", None, 180),      # flat: sin(45 degrees)
    ("facing_e", 90, 252),     # lit from the east, n = (0.75, 1, 0) / 1.25: (0.5303 + 0.7071) / 1.25
    ("facing_e", 270, 36),     # the same plane lit from the west: (-0.5303 + 0.7071) / 1.25
])
def test_hillshade_pixels_of_planes(planes_api, name, azimuth, want):
    """Every pixel of a plane's hillshade is the same gray, the value worked out above by hand
    (and by expected_shade from the formula), within 1; opaque."""
    api, grids = planes_api
    a, b = PLANES[name]
    assert abs(expected_shade(a, b, 315.0 if azimuth is None else azimuth) - want) <= 1
    q = "width=16&height=12" + ("" if azimuth is None else f"&azimuth={azimuth}")
    r = api.get(f"/v1/terrains/{grids[name].name}/hillshade.png?{q}")
    assert r.status_code == 200, r.text[:300]
    rows = png_rgba(r.content)
    assert len(rows) == 12 and all(len(row) == 16 * 4 for row in rows)
    off = [(y, x, tuple(row[4 * x:4 * x + 4])) for y, row in enumerate(rows) for x in range(16)
           if not (row[4 * x] == row[4 * x + 1] == row[4 * x + 2] and abs(row[4 * x] - want) <= 1
                   and row[4 * x + 3] == 255)]
    assert not off, f"{len(off)} pixels (row, col, RGBA) are not gray {want} +-1, first: {off[:5]}"


def test_hillshade_slope_toward_the_light_is_brighter(planes_api):
    api, grids = planes_api
    means = {}
    for name in ("facing_nw", "level", "facing_se"):
        rows = png_rgba(api.get(f"/v1/terrains/{grids[name].name}/hillshade.png?width=8&height=8").content)
        means[name] = sum(row[k] for row in rows for k in range(0, len(row), 4)) / 64
    assert means["facing_nw"] > means["level"] + 50 > means["facing_se"] + 100, means
