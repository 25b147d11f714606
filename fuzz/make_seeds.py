#!/usr/bin/env python3
"""Writes the seed corpus of every fuzz target into fuzz/corpus/<target>/.

The seeds are small valid (and a few nearly valid) inputs, so each fuzzer
starts from the shapes the code really takes. Rerun after changing an input
format; it only rewrites the seed_* files (regression inputs, crash_* files,
are left alone).

fuzz/corpus/fuzz_other_image_tile/oiio_* are not written here: OpenImageIO 2.4's own writers
made them (5 x 4 ramps of 1 and 3 channels, asked for as uint8, uint16 and float, in every
format among the target's extensions that has a writer), each behind its selector byte; its
handmade_* seeds (DDS and PFM, which have no writer there) were written by hand the same way.
"""
import os
import struct
import zlib

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def write(target, name, data):
    d = os.path.join(ROOT, target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, "seed_" + name), "wb") as f:
        f.write(data)


def png(width, height, bit_depth, colour_type, rows):
    """A PNG: colour_type 0 grey, 2 RGB, 4 grey+alpha, 6 RGBA; rows as bytes."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + r for r in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def tiff(width, height, sample_format, bits, samples, rows_per_strip=None, tile=None):
    """A little-endian classic TIFF of one channel, deflate-compressed: in strips of
    rows_per_strip rows, or in tile x tile tiles (edge tiles padded with zeros).
    sample_format 1 unsigned, 2 signed, 3 float; samples a row-major list."""
    code = {(1, 8): "B", (1, 16): "H", (2, 16): "h", (3, 32): "f"}[(sample_format, bits)]
    size = bits // 8
    def pack(values):
        return struct.pack("<%d%s" % (len(values), code), *values)
    blocks = []
    if tile is None:
        for r in range(0, height, rows_per_strip):
            blocks.append(zlib.compress(pack(samples[r * width:min(height, r + rows_per_strip) * width])))
    else:
        for tr in range(0, height, tile):
            for tc in range(0, width, tile):
                block = [samples[r * width + c] if r < height and c < width else 0
                         for r in range(tr, tr + tile) for c in range(tc, tc + tile)]
                blocks.append(zlib.compress(pack(block)))
    data_at = 8
    offsets, at = [], data_at
    for b in blocks:
        offsets.append(at)
        at += len(b)
    n = len(blocks)
    arrays_at = at                       # offsets, then byte counts, then the directory
    ifd_at = arrays_at + 8 * n
    entries = [(256, 4, 1, width), (257, 4, 1, height), (258, 3, 1, bits), (259, 3, 1, 8), (262, 3, 1, 1),
               (277, 3, 1, 1), (339, 3, 1, sample_format)]
    if tile is None:
        entries += [(273, 4, n, arrays_at if n > 1 else offsets[0]), (278, 4, 1, rows_per_strip),
                    (279, 4, n, arrays_at + 4 * n if n > 1 else len(blocks[0]))]
    else:
        entries += [(322, 4, 1, tile), (323, 4, 1, tile), (324, 4, n, arrays_at if n > 1 else offsets[0]),
                    (325, 4, n, arrays_at + 4 * n if n > 1 else len(blocks[0]))]
    entries.sort()
    ifd = struct.pack("<H", len(entries)) + b"".join(
        struct.pack("<HHII", tag, kind, count, value) if kind == 4 or count > 1 else struct.pack("<HHIHH", tag, kind, count, value, 0)
        for tag, kind, count, value in entries) + struct.pack("<I", 0)
    arrays = struct.pack("<%dI" % n, *offsets) + struct.pack("<%dI" % n, *[len(b) for b in blocks])
    return b"II*\0" + struct.pack("<I", ifd_at) + b"".join(blocks) + arrays + ifd


def exr(width, height, channels, compression=0, tile=None, x0=0, y0=0):
    """A single-part OpenEXR file: channels a list of (name, pixel_type, samples) with
    pixel_type 0 uint32, 1 half, 2 float and samples row-major; in scanlines, or in
    tile x tile tiles (one level). compression 0 none or 2 ZIPS (one scanline a block,
    scanlines only); the data window starts at (x0, y0)."""
    code = {0: "I", 1: "e", 2: "f"}
    channels = sorted(channels)
    def attribute(name, kind, value):
        return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value
    chlist = b"".join(n.encode() + b"\0" + struct.pack("<iB3xii", t, 0, 1, 1) for n, t, _ in channels) + b"\0"
    window = struct.pack("<4i", x0, y0, x0 + width - 1, y0 + height - 1)
    header = (attribute("channels", "chlist", chlist) + attribute("compression", "compression", bytes([compression]))
              + attribute("dataWindow", "box2i", window) + attribute("displayWindow", "box2i", window)
              + attribute("lineOrder", "lineOrder", b"\0") + attribute("pixelAspectRatio", "float", struct.pack("<f", 1))
              + attribute("screenWindowCenter", "v2f", struct.pack("<2f", 0, 0))
              + attribute("screenWindowWidth", "float", struct.pack("<f", 1)))
    if tile is not None:
        header += attribute("tiles", "tiledesc", struct.pack("<IIB", tile, tile, 0))
    header += b"\0"

    def block(rows, cols):  # the pixels of these rows and columns, a row at a time, channel by channel
        return b"".join(struct.pack("<%d%s" % (len(cols), code[t]), *[s[r * width + c] for c in cols])
                        for r in rows for _, t, s in channels)

    def zips(raw):  # OpenEXR's ZIP: bytes split into even and odd halves, deltas, then zlib
        split = raw[0::2] + raw[1::2]
        deltas = bytes([split[0]] + [(split[i] - split[i - 1] + 384) & 0xFF for i in range(1, len(split))]) if split else b""
        packed = zlib.compress(deltas)
        return packed if len(packed) < len(raw) else raw

    chunks = []
    if tile is None:
        for r in range(height):
            data = block([r], range(width))
            data = zips(data) if compression == 2 else data
            chunks.append(struct.pack("<ii", y0 + r, len(data)) + data)
    else:
        for tr in range(0, height, tile):
            for tc in range(0, width, tile):
                data = block(range(tr, min(height, tr + tile)), range(tc, min(width, tc + tile)))
                chunks.append(struct.pack("<5i", tc // tile, tr // tile, 0, 0, len(data)) + data)
    version = struct.pack("<I", 2 | (0x200 if tile is not None else 0))
    start = 8 + len(header) + 8 * len(chunks)
    offsets, at = [], start
    for c in chunks:
        offsets.append(at)
        at += len(c)
    return b"v/1\x01" + version + header + struct.pack("<%dQ" % len(chunks), *offsets) + b"".join(chunks)


# --- fuzz_query_number: a number, or a decoded query string --------------------------------------
for i, q in enumerate([
    "x=1000&z=-2500", "x=-5&z=5", "x=1e1&z=-0.5E-1", "lat=36.05&lon=-83.95", "x=1&x=2", "x=0&y=0",
    "locations=36.05,-83.95|36.0,-84.0", "locations=36.05,-83.95&interpolation=bilinear&nodata_value=null",
    "locations=enc:_p~iF~ps|U_ulLnnqC_mqNvxq`@", "locations=36.1,-84&interpolation=nearest&nodata_value=-9999",
    "-0", "1.7976931348623157e308", "4.9e-324", "123456789012345678901234567890", "0.1", "2.5e-8",
    "9007199254740993", "1e23",
    # near the ends of the double range, written the long way (1e307 and 1e-306)
    "1" + "0" * 308 + "e-1", "0." + "0" * 305 + "1",
]):
    write("fuzz_query_number", f"{i:02d}", q)

# --- fuzz_points_json: the batch body -------------------------------------------------------------
for i, b in enumerate([
    '{"points": [[0, 0], [1000, -2500], [99999, 0]]}',
    '{"points": [[-5, 5], [11, 0], [1e308, 0], [10, -10]]}',
    '{"points": [{"lat": 36.05, "lon": -83.95}, {"lon": -84, "lat": 36.1}]}',
    '{"points": []}', '{"p\\u006fints": [[1.5,-2.25e1]]}', ' {\n\t"points" : [ [ 0 , 0 ] ] } ',
    '{"points": [[0,0]}', '{"points": [[0,0,0]]}', '{"points": [{"lat": 1}]}', '{}',
    # Long runs of compact pairs, which the separator bitmap reads (it needs 80 bytes past a pair).
    '{"points":[' + ",".join(f"[{x * 7.125 - 80:.3f},{-x * 3.5:.2f}]" for x in range(24)) + "]}",
    '{"points":[' + ",".join(f"[{x},-0.{x}]" for x in range(30)) + ",[1e3,0],[-0,0]]}",
    # Doubles printed in full, as json.dumps writes computed positions (the two-window vector read).
    '{"points": [' + ", ".join(f"[{repr(x * 1234.5678901234567 - 8000)}, {repr(-x / 3)}]" for x in range(24)) + "]}",
]):
    write("fuzz_points_json", f"{i:02d}", b)

# --- fuzz_points_binary: N (x, z) little-endian float64 pairs -------------------------------------
write("fuzz_points_binary", "00", struct.pack("<4d", -5, 5, 10, -10))
write("fuzz_points_binary", "01", struct.pack("<6d", 0, 0, 1e308, 0, float("nan"), float("inf")))
write("fuzz_points_binary", "02", struct.pack("<2d", 19.999999999, -20.0) + b"\x00" * 3)

# --- fuzz_routes: route byte + body (fuzz_routes.cc's kRoutes order) -------------------------------
routes = {
    0: ['{"points": [[-5, 5], [11, 0]]}'],
    1: ['{"objects": [{"id": "tree", "x": 0, "z": 0}, {"id": 2, "x": 5, "z": -5, "offset": 1.5, "align": "normal", '
        '"radius": 3, "max_slope_deg": 30}]}', '{"objects": [{"x": 0, "z": 0, "radius": 1e300}]}'],
    2: ['{"path": [[-20, 20], [20, -20]], "spacing": 2.5}', '{"path": [[0, 0], [5, 5], [0, 10]], "samples": 7}',
        '{"path": [[-20, 0], [20, 0]], "exact": true}'],
    3: ['{"rays": [{"origin": [0, 1e4, 0], "direction": [0, -1, 0]}, '
        '{"origin": [-30, 5, -30], "direction": [1, -0.01, 1], "max_distance": 100}]}'],
    5: ['{"objects": [{"lat": 36.05, "lon": -83.95, "radius": 10}]}'],
    6: ['{"path": [{"lat": 36.1, "lon": -84.0}, {"lat": 36.0, "lon": -83.9}], "spacing": 500}'],
    8: ['{"locations": "36.05,-83.95|36.0,-84.0", "interpolation": "bilinear", "nodata_value": null}',
        '{"locations": [[36.05, -83.95]], "interpolation": "nearest"}'],
    10: ['{"locations": [{"latitude": 36.05, "longitude": -83.95}, {"latitude": 0, "longitude": 0}]}'],
}
n = 0
for route, bodies in routes.items():
    for b in bodies:
        write("fuzz_routes", f"{n:02d}", bytes([route]) + b.encode())
        n += 1

# --- fuzz_manifest: terrain.json --------------------------------------------------------------------
for i, m in enumerate([
    '{"name": "island", "cell_spacing": 2.0, "triangulation": "bc", "height": {"scale": 120.0, "offset": -20.0, '
    '"normalize": true, "nodata": null}, "tiles": {"size": 257, "rows": 2, "cols": 2, "pattern": "tiles/r{row}_c{col}.png"}}',
    '{"name": "demo", "cell_spacing": [74.5, 92.5], "origin": "center", "rows_run": "south", "triangulation": "ad", '
    '"tiles": {"size": 65, "rows": 5, "cols": 6, "pattern": "tiles/r{row}_c{col}.png"}}',
    '{"name": "jacksboro", "cell_spacing": 0.0008333333333333334, "origin": {"x": -84.41, "z": 36.73}, '
    '"file": "elevation.raw", "raw": {"type": "i16le", "width": 403, "height": 344}, "geo": {"type": "geographic"}}',
    '{"name": "book", "cell_spacing": 1, "file": "h.raw", "raw": {"type": "u8"}, "height": {"scale": 50, "normalize": true}}',
    '{"name": "e", "cell_spacing": 1, "file": "h.png", "geo": {"type": "enu", "lat": 46.5, "lon": 7.9, "height": 500}}',
    '{"name": "u", "cell_spacing": 30, "file": "h.tif", "rows_run": "north", "triangulation": "alternating", '
    '"geo": {"type": "utm", "zone": 32, "north": true}}',
    '{"name": "holes", "cell_spacing": 1, "tiles": {"size": 3, "rows": 2, "cols": 2, "files": '
    '[{"row": 0, "col": 0, "path": "a.png"}, {"row": 1, "col": 1, "path": "b.png"}]}}',
    '{"name": "x", // comment\n "cell_spacing": 1, "file": "h.png"}',
]):
    write("fuzz_manifest", f"{i:02d}", m)

# --- fuzz_raw_tile: format byte, width-1, height-1, file bytes --------------------------------------
write("fuzz_raw_tile", "00_u8_square", bytes([0x00, 0, 0]) + bytes(range(9)))
write("fuzz_raw_tile", "01_u16le_wh", bytes([0x31, 3, 1]) + struct.pack("<8H", *range(0, 8000, 1000)))
write("fuzz_raw_tile", "02_u16be_flip", bytes([0x0A, 0, 0]) + struct.pack(">4H", 1, 2, 3, 65535))
write("fuzz_raw_tile", "03_i16le_w", bytes([0x13, 2, 0]) + struct.pack("<6h", -1, 0, 1, -32768, 32767, 5))
write("fuzz_raw_tile", "04_i16be_h", bytes([0x24, 0, 1]) + struct.pack(">4h", -5, 5, 10, -10))
write("fuzz_raw_tile", "05_f32", bytes([0x05, 0, 0]) + struct.pack("<9f", 0, 1.5, float("nan"), -2, 3, 4, 5, 6, 1e30))

# --- fuzz_png_tile: PNG files ---------------------------------------------------------------------
write("fuzz_png_tile", "00_grey8_3x3.png", png(3, 3, 8, 0, [bytes([0, 10, 20]), bytes([30, 40, 50]), bytes([60, 70, 80])]))
write("fuzz_png_tile", "01_grey16_4x2.png", png(4, 2, 16, 0, [struct.pack(">4H", 0, 1, 65535, 300), struct.pack(">4H", 7, 8, 9, 10)]))
write("fuzz_png_tile", "02_rgba8_2x2.png", png(2, 2, 8, 6, [bytes([1, 2, 3, 0, 4, 5, 6, 128]), bytes([7, 8, 9, 255, 10, 11, 12, 1])]))
write("fuzz_png_tile", "03_grey_alpha16_2x2.png", png(2, 2, 16, 4, [struct.pack(">4H", 1, 0, 2, 65535), struct.pack(">4H", 3, 9, 4, 9)]))
write("fuzz_png_tile", "04_truncated.png", png(3, 3, 8, 0, [bytes(3)] * 3)[:40])
# --- fuzz_tiff_tile: deflate TIFF files (what CheckDeflateStreams reads) ----------------------------
ramp = [(r * 7 + c * 3) % 256 for r in range(9) for c in range(10)]
write("fuzz_tiff_tile", "00_u8_strips.tif", tiff(10, 9, 1, 8, ramp, rows_per_strip=4))
write("fuzz_tiff_tile", "01_u16_strips.tif", tiff(10, 9, 1, 16, [v * 250 for v in ramp], rows_per_strip=2))
write("fuzz_tiff_tile", "02_i16_one_strip.tif", tiff(10, 9, 2, 16, [v - 128 for v in ramp], rows_per_strip=9))
write("fuzz_tiff_tile", "03_f32_tiles.tif", tiff(10, 9, 3, 32, [v / 4 for v in ramp], tile=16))
write("fuzz_tiff_tile", "04_u16_tiles.tif", tiff(20, 18, 1, 16, [(r * 31 + c) % 65536 for r in range(18) for c in range(20)], tile=16))
damaged = bytearray(tiff(10, 9, 1, 16, [v * 250 for v in ramp], rows_per_strip=2))
damaged[30] ^= 0x5A  # inside the first strip's stream
write("fuzz_tiff_tile", "05_u16_damaged_strip.tif", bytes(damaged))

# --- fuzz_exr_tile: OpenEXR files --------------------------------------------------------------------
write("fuzz_exr_tile", "00_float_scanlines.exr", exr(10, 9, [("Y", 2, [v / 4 for v in ramp])]))
write("fuzz_exr_tile", "01_half_zips.exr", exr(10, 9, [("Y", 1, [v / 8 for v in ramp])], compression=2))
write("fuzz_exr_tile", "02_float_and_uint_window.exr",
      exr(6, 5, [("A", 2, [v * 1.5 for v in range(30)]), ("Z", 0, list(range(30)))], x0=-3, y0=7))
write("fuzz_exr_tile", "03_float_tiles.exr", exr(10, 9, [("Y", 2, [v - 50.5 for v in ramp])], tile=4))
write("fuzz_exr_tile", "04_truncated.exr", exr(10, 9, [("Y", 2, [v / 4 for v in ramp])])[:200])
print("seeds written under", ROOT)
