"""GeoTIFFs made by GDAL (gdal_translate), read by the server, checked
against GDAL's own answers (gdallocationinfo, gdalinfo, gdaltransform): an
outside reference for the georeference and the value at every sample.

Cases: EPSG:4326 Int16 pixel-is-area with voids; the same grid tagged
pixel-is-point; a WGS84 UTM zone 17N Float32 grid; a UInt16 grid as GDAL
compresses it (deflate with the horizontal predictor, in strips), whole and
then with one strip damaged. At every sample centre the
server's height (by x/z and by lat/lon) must be exactly GDAL's pixel value,
or no_data where GDAL says no-data; the metadata's bounds are GDAL's
sample-centre extent."""
from __future__ import annotations

import json
import random
import shutil
import signal
import struct
import subprocess
import time

import pytest
import requests

import terrain_testlib as tl

GDAL_TOOLS = ["gdal_translate", "gdallocationinfo", "gdalinfo", "gdaltransform"]
NODATA = -32768
ROWS, COLS = 24, 31
DEFLATE_ROWS_PER_STRIP = 4

pytestmark = pytest.mark.skipif(any(shutil.which(t) is None for t in GDAL_TOOLS),
                                reason="GDAL command-line tools missing (scripts/test.sh installs gdal-bin)")


def run(*args, stdin=None):
    p = subprocess.run(args, input=stdin, capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, (args, p.stderr)
    return p.stdout


def write_asc(path, values, xll, yll, cellsize, nodata=None):
    """An Esri ASCII grid (row 0 north, xll/yll the outer lower-left corner)."""
    lines = [f"ncols {COLS}", f"nrows {ROWS}", f"xllcorner {xll!r}", f"yllcorner {yll!r}", f"cellsize {cellsize!r}"]
    if nodata is not None:
        lines.append(f"NODATA_value {nodata}")
    for i in range(ROWS):
        lines.append(" ".join(repr(v) if isinstance(v, float) else str(v) for v in values[i * COLS:(i + 1) * COLS]))
    path.write_text("\n".join(lines) + "\n")


@pytest.fixture(scope="module")
def gdal_terrains(tmp_path_factory):
    root = tmp_path_factory.mktemp("gdal")
    rng = random.Random(99)
    ints = [rng.randrange(200, 1200) for _ in range(ROWS * COLS)]
    for k in (0, 5, 77, 300, ROWS * COLS - 1):
        ints[k] = NODATA
    write_asc(root / "geo.asc", ints, -84.5, 36.5, 1 / 1200, NODATA)
    # Float32 samples written exactly (shortest repr of a float32 value).
    floats = [struct.unpack("<f", struct.pack("<f", rng.uniform(-20.0, 900.0)))[0] for _ in range(ROWS * COLS)]
    write_asc(root / "utm.asc", floats, 700000.0, 4000000.0, 30.0)
    full = [rng.randrange(0, 65536) for _ in range(ROWS * COLS)]
    write_asc(root / "full.asc", full, -84.5, 36.5, 1 / 1200)
    files = {
        "gdal-area": ["-ot", "Int16", "-a_srs", "EPSG:4326", "-a_nodata", str(NODATA), "geo.asc"],
        "gdal-point": ["-ot", "Int16", "-a_srs", "EPSG:4326", "-a_nodata", str(NODATA),
                       "-mo", "AREA_OR_POINT=Point", "geo.asc"],
        "gdal-utm": ["-ot", "Float32", "-a_srs", "EPSG:32617", "utm.asc"],
        "gdal-deflate": ["-ot", "UInt16", "-a_srs", "EPSG:4326", "-co", "COMPRESS=DEFLATE", "-co", "PREDICTOR=2",
                         "-co", f"BLOCKYSIZE={DEFLATE_ROWS_PER_STRIP}", "full.asc"],
    }
    for name, args in files.items():
        src = args[-1]
        run("gdal_translate", "-q", "-of", "GTiff", *args[:-1], str(root / src), str(root / f"{name}.tif"))
    server = tl.Server(["--no-access-log", *[root / f"{n}.tif" for n in files]])
    yield root, server, {"gdal-area": ints, "gdal-point": ints, "gdal-utm": floats, "gdal-deflate": full}
    server.cleanup()


def geo_transform(tif):
    info = json.loads(run("gdalinfo", "-json", str(tif)))
    return info["geoTransform"], info["metadata"].get("", {}).get("AREA_OR_POINT", "Area")


def centres(tif):
    """Sample (i, j) -> its centre in the file's coordinates, from GDAL's geotransform."""
    gt, _ = geo_transform(tif)
    assert gt[2] == 0 and gt[4] == 0
    return {(i, j): (gt[0] + (j + 0.5) * gt[1], gt[3] + (i + 0.5) * gt[5]) for i in range(ROWS) for j in range(COLS)}


def gdal_values(tif, coords, *flags):
    out = run("gdallocationinfo", "-valonly", *flags, str(tif), stdin="".join(f"{x!r} {y!r}\n" for x, y in coords))
    return [float(v) for v in out.split()]


def server_height(server, name, **params):
    r = requests.get(f"{server.url}/v1/terrains/{name}/height", params={k: repr(v) for k, v in params.items()},
                     timeout=10)
    if r.status_code == 404:
        assert r.json()["error"]["code"] == "no_data", r.text
        return None
    assert r.status_code == 200, r.text
    return r.json()["height"]


@pytest.mark.parametrize("name", ["gdal-area", "gdal-point", "gdal-utm", "gdal-deflate"])
def test_every_sample_is_gdals_pixel_value(gdal_terrains, name):
    root, server, grids = gdal_terrains
    tif = root / f"{name}.tif"
    cells = centres(tif)
    coords = [cells[(i, j)] for i in range(ROWS) for j in range(COLS)]
    gdal = gdal_values(tif, coords, "-geoloc")
    stored = grids[name]
    # gdallocationinfo prints 15 significant digits: equal to the stored value to that.
    assert all(abs(g - w) <= 1e-12 * max(1.0, abs(w)) for g, w in zip(gdal, stored)), \
        "GDAL does not read back what was written"
    # By x/z (the file's own coordinates: lon/lat degrees, or UTM metres), the
    # server gives the stored sample exactly; no_data exactly where GDAL's is.
    got = [server_height(server, name, x=x, z=z) for x, z in coords]
    want = [None if v == NODATA else v for v in stored]
    bad = [(k, g, w) for k, (g, w) in enumerate(zip(got, want)) if g != w]
    assert not bad, f"{len(bad)} of {len(got)} samples differ from GDAL (index, server, gdal): {bad[:5]}"


def strip_extents(tif):
    """(offset, byte count) of each strip of a classic little-endian TIFF's first image, read
    from its directory (tags 273 and 279)."""
    data = tif.read_bytes()
    assert data[:4] == b"II*\0", "not a classic little-endian TIFF"
    (ifd,) = struct.unpack_from("<I", data, 4)
    (count,) = struct.unpack_from("<H", data, ifd)
    sizes = {3: ("H", 2), 4: ("I", 4)}
    tags = {}
    for k in range(count):
        tag, kind, n, value = struct.unpack_from("<HHII", data, ifd + 2 + 12 * k)
        if tag in (273, 279):
            fmt, size = sizes[kind]
            at = ifd + 2 + 12 * k + 8 if n * size <= 4 else value
            tags[tag] = struct.unpack_from(f"<{n}{fmt}", data, at)
    return list(zip(tags[273], tags[279]))


def test_a_damaged_deflate_strip_stops_the_start_naming_the_file_and_the_strip(gdal_terrains, tmp_path):
    """OpenImageIO decompresses 16-bit deflate strips itself and dropped zlib's error: a damaged
    strip loaded as whatever it inflated to. The server now refuses the file, in one line."""
    root, _, _ = gdal_terrains
    strips = strip_extents(root / "gdal-deflate.tif")
    assert len(strips) == ROWS // DEFLATE_ROWS_PER_STRIP
    bad = tmp_path / "damaged.tif"
    data = bytearray((root / "gdal-deflate.tif").read_bytes())
    offset, size = strips[3]
    for k in range(offset + size // 2, offset + size // 2 + 8):
        data[k] ^= 0x5A
    bad.write_bytes(bytes(data))
    p = tl.run_cli(["--port", "0", bad])
    assert p.returncode == 1, p
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert str(bad) in lines[0] and f"strip 3 of {len(strips)} " in lines[0], p.stderr


def test_utm_samples_by_lat_lon_are_gdals_too(gdal_terrains):
    root, server, _ = gdal_terrains
    tif = root / "gdal-utm.tif"
    cells = centres(tif)
    coords = [cells[(i, j)] for i in range(0, ROWS, 3) for j in range(0, COLS, 4)]
    # GDAL (PROJ) converts the centres to WGS84 lat/lon; the server (GeographicLib) converts back.
    out = run("gdaltransform", "-s_srs", "EPSG:32617", "-t_srs", "EPSG:4326", "-output_xy",
              stdin="".join(f"{x!r} {y!r}\n" for x, y in coords))
    lonlat = [tuple(map(float, line.split())) for line in out.splitlines()]
    gdal = gdal_values(tif, lonlat, "-wgs84")
    got = [server_height(server, "gdal-utm", lat=lat, lon=lon) for lon, lat in lonlat]
    assert all(abs(g - w) <= 1e-12 * abs(w) for g, w in zip(got, gdal)), list(zip(got, gdal))[:5]
    # and exactly the stored float32 sample (GDAL prints 15 digits only).
    _, _, grids = gdal_terrains
    stored = [grids["gdal-utm"][i * COLS + j] for i in range(0, ROWS, 3) for j in range(0, COLS, 4)]
    assert got == stored


@pytest.mark.parametrize("name", ["gdal-area", "gdal-point", "gdal-utm"])
def test_metadata_bounds_are_gdals_sample_centre_extent(gdal_terrains, name):
    root, server, _ = gdal_terrains
    gt, area_or_point = geo_transform(root / f"{name}.tif")
    assert area_or_point == ("Point" if name == "gdal-point" else "Area")
    meta = requests.get(f"{server.url}/v1/terrains/{name}", timeout=10).json()
    assert (meta["rows"], meta["cols"]) == (ROWS, COLS)
    b = meta["bounds"]
    want = {"min_x": gt[0] + 0.5 * gt[1], "max_x": gt[0] + (COLS - 0.5) * gt[1],
            "max_z": gt[3] + 0.5 * gt[5], "min_z": gt[3] + (ROWS - 0.5) * gt[5]}
    for k, v in want.items():
        assert abs(b[k] - v) <= 1e-9 * max(1.0, abs(v)), (k, b[k], v)


def test_between_samples_the_answer_is_the_triangle_not_gdals_pixel(gdal_terrains):
    """GDAL answers the pixel a point falls in; the server the mesh triangle.
    Off the sample centres they differ, and the server's answer is the seed's
    interpolation of the four samples GDAL reports around the point."""
    root, server, grids = gdal_terrains
    tif = root / "gdal-utm.tif"
    cells = centres(tif)
    i, j = 10, 12
    (x0, z0), (x1, z1) = cells[(i, j)], cells[(i + 1, j + 1)]
    s, t = 0.25, 0.5  # inside the upper triangle ABC of cell (i, j): s + t <= 1
    x, z = x0 + s * (x1 - x0), z0 + t * (z1 - z0)
    A, B, C = gdal_values(tif, [cells[(i, j)], cells[(i, j + 1)], cells[(i + 1, j)]], "-geoloc")
    got = server_height(server, "gdal-utm", x=x, z=z)
    assert got == pytest.approx(A + s * (B - A) + t * (C - A), rel=1e-12)
    assert gdal_values(tif, [(x, z)], "-geoloc")[0] in (A, B, C)


def test_a_geotiff_server_reloads_on_sighup_and_stops_cleanly_on_sigterm(gdal_terrains):
    """OpenImageIO's TIFF decoding starts threads during the load; they must not take the stop
    signals (before the mask was set first, SIGHUP killed such a server, rc 129, and SIGTERM did
    not let requests finish, rc 143)."""
    root, _, _ = gdal_terrains
    server = tl.Server(["--no-access-log", root / "gdal-utm.tif"])
    try:
        server.send_signal(signal.SIGHUP)
        deadline = time.monotonic() + 10
        while "terrains reloaded" not in server.stderr() and time.monotonic() < deadline:
            assert server.proc.poll() is None, f"SIGHUP ended the server ({server.proc.returncode}): {server.stderr()}"
            time.sleep(0.05)
        assert "terrains reloaded" in server.stderr(), server.stderr()
        assert requests.get(server.url + "/healthz", timeout=10).status_code == 200
        assert server.stop(signal.SIGTERM) == 0, server.stderr()
        assert "finishing requests in flight" in server.stderr()
    finally:
        server.cleanup()
