"""The command line (API.md section 3): flags, manifests, several terrains, the
default data/ sample, graceful stop on SIGTERM / SIGINT."""
from __future__ import annotations

import json
import os
import random
import re
import resource
import shutil
import signal
import socket
import struct
import subprocess
import threading
import time

import urllib.request

import pytest
import requests

import terrain_testlib as tl


def test_help_exits_zero():
    p = tl.run_cli(["--help"])
    assert p.returncode == 0
    assert "usage" in p.stdout.lower() and "--max-points" in p.stdout


@pytest.mark.parametrize("args,needle", [
    (["--bogus"], "--bogus"), (["--port"], "--port"), (["--port", "abc"], "--port"),
    (["--port", "70000"], "--port"), (["--max-points", "0"], "--max-points"), (["--threads", "-1"], "--threads"),
    (["--max-body-mb", "1.5"], "--max-body-mb"), (["-x"], "-x"),
])
def test_bad_flags_exit_nonzero(args, needle):
    p = tl.run_cli(args)
    assert p.returncode != 0
    assert p.stdout == ""
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0], p.stderr


def broken(tmp_path, name, text):
    folder = tmp_path / name
    folder.mkdir()
    (folder / "terrain.json").write_text(text)
    return folder / "terrain.json"


def test_bad_json_manifest_exits_with_one_line(tmp_path):
    path = broken(tmp_path, "badjson", '{"name": "x", "cell_spacing": 1,')
    p = tl.run_cli(["--port", "0", str(path)])
    assert p.returncode != 0
    assert p.stdout == ""
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert str(path) in lines[0]


def test_missing_tile_exits_with_one_line(tmp_path, terrains):
    src = tl.Path(terrains["tiled"].manifest_path).parent
    dst = tmp_path / "tiled"
    shutil.copytree(src, dst)
    (dst / "tiles" / "r1_c0.raw").unlink()
    p = tl.run_cli(["--port", "0", str(dst / "terrain.json")])
    assert p.returncode != 0
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert "r1_c0.raw" in lines[0]


def test_disagreeing_seams_name_both_files(tmp_path, terrains):
    g = terrains["tiled"]
    bad = tl.Grid(**{**g.__dict__})
    tl.write_terrain(tmp_path / "seams", bad)
    # Change the first sample of tile (0, 1): its first column is tile (0, 0)'s last.
    tile = tmp_path / "seams" / "tiles" / "r0_c1.raw"
    data = bytearray(tile.read_bytes())
    data[0:2] = struct.pack("<H", (struct.unpack("<H", data[0:2])[0] + 1) % 65536)
    tile.write_bytes(bytes(data))
    p = tl.run_cli(["--port", "0", str(tmp_path / "seams" / "terrain.json")])
    assert p.returncode != 0
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert "r0_c0.raw" in lines[0] and "r0_c1.raw" in lines[0]


def test_unknown_manifest_key_exits(tmp_path, terrains):
    m = json.loads(tl.Path(terrains["rand"].manifest_path).read_text())
    m["colour"] = "red"
    folder = tmp_path / "unknown"
    shutil.copytree(tl.Path(terrains["rand"].manifest_path).parent, folder)
    (folder / "terrain.json").write_text(json.dumps(m))
    p = tl.run_cli(["--port", "0", str(folder / "terrain.json")])
    assert p.returncode != 0
    assert "colour" in p.stderr and str(folder / "terrain.json") in p.stderr


def test_duplicate_terrain_names_exit(terrains):
    p = tl.run_cli(["--port", "0", terrains["rand"].manifest_path, terrains["rand"].manifest_path])
    assert p.returncode != 0
    assert "rand" in p.stderr


def test_two_manifests_and_a_folder(fresh_server, terrains):
    folder = tl.Path(terrains["holes"].manifest_path).parent
    server = fresh_server(terrains["rand"].manifest_path, terrains["adtri"].manifest_path, folder)
    r = requests.get(server.url + "/v1/terrains", timeout=5)
    assert sorted(m["name"] for m in r.json()["terrains"]) == ["adtri", "holes", "rand"]
    for name in ["rand", "adtri", "holes"]:
        x, z = terrains[name].sample_xz(1, 2)
        r = requests.get(f"{server.url}/v1/terrains/{name}/height", params={"x": x, "z": z}, timeout=5)
        assert r.status_code == 200 and r.json()["height"] == terrains[name].value(1, 2)
    assert requests.get(server.url + "/readyz", timeout=5).json()["terrains"] == 3


def test_no_terrain_serves_the_demo(fresh_server, tmp_path):
    server = tl.Server(["--no-access-log"], cwd=tmp_path)  # not the repo: data/ is found anyway
    try:
        listed = requests.get(server.url + "/v1/terrains", timeout=5).json()["terrains"]
        # Every sample terrain of data/, in name order.
        assert [m["name"] for m in listed] == ["demo", "jacksboro"]
        demo = listed[0]
        assert demo["rows"] == 321 and demo["cols"] == 385
        assert demo["tiles"] == {"size": 65, "rows": 5, "cols": 6}
        r = requests.get(server.url + "/v1/terrains/demo/height", params={"x": 0, "z": 0}, timeout=5)
        assert r.status_code == 200
        assert demo["height"]["min"] <= r.json()["height"] <= demo["height"]["max"]
        jacksboro = listed[1]
        assert jacksboro["geo"]["type"] == "geographic"
        assert (jacksboro["rows"], jacksboro["cols"]) == (344, 403)
    finally:
        server.cleanup()


# ---------------------------------------------------------------- signals


def big_request_head(url_path, n_bytes, host):
    return (f"POST {url_path} HTTP/1.1\r\nHost: {host}\r\nContent-Type: application/octet-stream\r\n"
            f"Content-Length: {n_bytes}\r\nConnection: close\r\n\r\n").encode()


def read_http_response(sock, deadline):
    data = b""
    while True:
        sock.settimeout(max(0.1, deadline - time.monotonic()))
        chunk = sock.recv(1 << 20)
        if not chunk:
            break
        data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    return head.decode(errors="replace"), body


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_signal_lets_requests_in_flight_finish(fresh_server, terrains, sig):
    g = terrains["rand"]
    server = fresh_server("--no-access-log", g.manifest_path)
    n = 1_000_000
    rng = random.Random(5)
    sample = tl.random_points(g, 1000, rng)
    body = tl.pack_points(sample * (n // len(sample)))
    assert len(body) == 16 * n

    # A: on the wire, half its body sent when the signal comes.
    a = socket.create_connection((server.host, server.port), timeout=10)
    a.sendall(big_request_head("/v1/terrains/rand/heights", len(body), server.hostport) + body[: len(body) // 2])
    # B: a second request by another client (requests, from a thread), its headers and the first
    # part of its body sent before the signal and the rest held back until after it.
    b_result = {}
    b_body = body[: 16 * 300_000]
    release_b = threading.Event()

    class HeldBody:
        """A body of known length (so Content-Length, not chunked) whose second half waits."""

        def __init__(self):
            self.at = 0

        def __len__(self):
            return len(b_body) - self.at

        def read(self, n=-1):
            if self.at >= len(b_body) // 2:
                assert release_b.wait(60), "B's body was never released"
            end = len(b_body) if n is None or n < 0 else self.at + n
            if self.at < len(b_body) // 2:
                end = min(end, len(b_body) // 2)
            chunk = b_body[self.at:end]
            self.at += len(chunk)
            return chunk

    def send_b():
        try:
            r = requests.post(server.url + "/v1/terrains/rand/heights", data=HeldBody(),
                              headers={"Content-Type": "application/octet-stream", "Connection": "close"},
                              timeout=(5, 60))
            b_result["r"] = r
        except Exception as e:  # noqa: BLE001
            b_result["e"] = e

    tb = threading.Thread(target=send_b)
    tb.start()
    try:
        # Both in flight (headers parsed, bodies under way) before the signal: the gauge counts
        # A, B and the /metrics request reading it.
        tl.wait_for_metric(server, "terrain_requests_in_progress", lambda v: v >= 3, within=30)
        server.send_signal(sig)
        time.sleep(0.3)
        assert server.proc.poll() is None, "exited with a request in flight"
    finally:
        release_b.set()
    a.sendall(body[len(body) // 2:])
    head, answer = read_http_response(a, time.monotonic() + 30)
    a.close()
    assert head.startswith("HTTP/1.1 200"), head
    assert len(answer) == 8 * n
    want = [g.height(*p) for p in sample]
    got = struct.unpack("<%dd" % len(sample), answer[: 8 * len(sample)])
    assert all(tl.same_height(h, w) for h, w in zip(got, want))
    assert answer[: 8 * len(sample)] == answer[-8 * len(sample):]
    tb.join(timeout=30)
    assert "r" in b_result, b_result
    assert b_result["r"].status_code == 200 and len(b_result["r"].content) == 8 * 300_000

    start = time.monotonic()
    status = server.wait(timeout=10)
    assert status == 0, server.stderr()
    assert time.monotonic() - start < 5
    # Stopped: no more connections.
    with pytest.raises(OSError):
        socket.create_connection((server.host, server.port), timeout=2).close()


def test_sigterm_idle_exits_zero_quickly(fresh_server, terrains):
    server = fresh_server("--no-access-log", terrains["rand"].manifest_path)
    # An idle keep-alive connection must not hold the stop up past a few seconds.
    s = requests.Session()
    assert s.get(server.url + "/healthz", timeout=5).status_code == 200
    start = time.monotonic()
    server.send_signal(signal.SIGTERM)
    assert server.wait(timeout=10) == 0
    assert time.monotonic() - start < 6.5
    s.close()


def test_a_port_in_use_is_refused_not_shared(terrains):
    """A second server on a port another one listens on exits with a clear line (httplib's
    default SO_REUSEPORT let it start and take half the first one's connections)."""
    first = tl.Server([terrains["rand"].manifest_path])
    try:
        p = tl.run_cli(["--port", str(first.port), "--host", first.host, terrains["rand"].manifest_path], timeout=20)
        assert p.returncode != 0, p
        assert p.stdout == ""
        assert "cannot listen" in p.stderr and str(first.port) in p.stderr, p.stderr
    finally:
        first.cleanup()


def test_an_ipv6_host_is_written_in_brackets(terrains):
    """listening on http://[::1]:PORT, a URL a client can use as it is."""
    server = tl.Server(["--host", "::1", terrains["rand"].manifest_path])  # the last --host counts
    try:
        assert server.hostport.startswith("[::1]:"), server.hostport
        with urllib.request.urlopen(f"{server.url}/healthz", timeout=10) as r:
            assert r.status == 200
    finally:
        server.cleanup()


def _tiny_geotiff(path, geo_key_as_double, key_directory=None):
    """A 41 x 31 16-bit GeoTIFF, one strip, geographic, written by hand; the GCS geokey as a
    SHORT (right) or, with geo_key_as_double, pointing into GeoDoubleParams (malformed); or the
    GeoKeyDirectory given."""
    w, h = 41, 31
    data = bytes(2 * w * h)
    tags = [(256, 4, [w]), (257, 4, [h]), (258, 3, [16]), (259, 3, [1]), (262, 3, [1]), (273, 4, [8]),
            (277, 3, [1]), (278, 4, [h]), (279, 4, [len(data)]), (339, 3, [2]),
            (33550, 12, [0.01, 0.01, 0.0]), (33922, 12, [0, 0, 0, -85.0, 37.0, 0])]
    if geo_key_as_double:
        tags += [(34735, 3, [1, 1, 0, 2, 1024, 0, 1, 2, 2048, 34736, 1, 0]), (34736, 12, [4326.0])]
    else:
        tags += [(34735, 3, key_directory or [1, 1, 0, 2, 1024, 0, 1, 2, 2048, 0, 1, 4326])]
    fmt = {3: "H", 4: "I", 12: "d"}
    ifd_off = 8 + len(data)
    extra_off = ifd_off + 2 + 12 * len(tags) + 4
    ifd, extra = struct.pack("<H", len(tags)), b""
    for tag, typ, vals in sorted(tags):
        packed = struct.pack("<" + fmt[typ] * len(vals), *vals)
        if len(packed) <= 4:
            ifd += struct.pack("<HHI", tag, typ, len(vals)) + packed.ljust(4, b"\0")
        else:
            ifd += struct.pack("<HHII", tag, typ, len(vals), extra_off + len(extra))
            extra += packed
    path.write_bytes(b"II*\0" + struct.pack("<I", ifd_off) + data + ifd + b"\0" * 4 + extra)


def test_a_geokey_of_the_wrong_type_is_one_line_not_a_stack_overflow(tmp_path):
    """GTIFKeyGet copies a key's own type: a GCS key stored as a double wrote 8 bytes into a short
    (AddressSanitizer: stack-buffer-overflow). It is now read as absent."""
    good = tmp_path / "good.tif"
    _tiny_geotiff(good, geo_key_as_double=False)
    server = tl.Server([good])
    server.cleanup()
    bad = tmp_path / "bad.tif"
    _tiny_geotiff(bad, geo_key_as_double=True)
    p = tl.run_cli(["--port", "0", bad])
    assert p.returncode == 1, p
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and str(bad) in lines[0], p.stderr


@pytest.mark.parametrize("name", ["tile.png", "tile.tif", "dem.tif"])
def test_a_fifo_named_as_a_file_is_refused_not_waited_on(tmp_path, name):
    """An image library opening a FIFO waits for a writer forever: the server hung at start."""
    fifo = tmp_path / name
    os.mkfifo(fifo)
    if name == "dem.tif":  # a GeoTIFF named on the command line
        args = [fifo]
    else:
        (tmp_path / "terrain.json").write_text(json.dumps({"name": "f", "cell_spacing": 1, "file": name}))
        args = [tmp_path / "terrain.json"]
    for extra in ([], ["--cache-mb", "16"]):
        p = tl.run_cli(["--port", "0", *extra, *args], timeout=20)
        assert p.returncode == 1, p
        lines = p.stderr.strip().splitlines()
        assert len(lines) == 1 and str(fifo) in lines[0] and "not a regular file" in lines[0], p.stderr


@pytest.mark.parametrize("name,shown", [("a\nb.png", "a\\x0ab.png"), ("a\u0000b.png", "a\\x00b.png"),
                                        ("a\u001b[31mb.png", "a\\x1b[31mb.png")])
def test_a_load_error_naming_odd_characters_is_one_printable_line(tmp_path, name, shown):
    """A newline, NUL or terminal escape in a manifest's strings is shown escaped: still one line,
    naming the file (a NUL cut the line short before)."""
    (tmp_path / "terrain.json").write_text(json.dumps({"name": "odd", "cell_spacing": 1, "file": name}))
    p = tl.run_cli(["--port", "0", tmp_path / "terrain.json"])
    assert p.returncode == 1, p
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert shown in lines[0] and "\x1b" not in lines[0], lines[0]


def test_a_tile_claiming_a_huge_size_is_refused_from_its_header(tmp_path):
    """A 262-byte TIFF claiming 60 000 x 60 000 samples in a manifest of 65-sample tiles: refused
    from its header. (Decoding it first took 7 GB and 14 s; under a 2 GB address-space limit it
    failed as "too large to load" instead of naming the size.)"""
    w = h = 60000
    data = bytes(100)
    tags = [(256, 4, [w]), (257, 4, [h]), (258, 3, [16]), (259, 3, [1]), (262, 3, [1]), (273, 4, [8]),
            (277, 3, [1]), (278, 4, [h]), (279, 4, [len(data)]), (339, 3, [1])]
    ifd = struct.pack("<H", len(tags))
    for tag, typ, vals in sorted(tags):
        packed = struct.pack("<" + {3: "H", 4: "I"}[typ] * len(vals), *vals)
        ifd += struct.pack("<HHI", tag, typ, len(vals)) + packed.ljust(4, b"\0")
    (tmp_path / "tiles").mkdir()
    (tmp_path / "tiles" / "r0_c0.tif").write_bytes(b"II*\0" + struct.pack("<I", 8 + len(data)) + data + ifd + bytes(4))
    (tmp_path / "terrain.json").write_text(json.dumps({
        "name": "bomb", "cell_spacing": 1,
        "tiles": {"size": 65, "rows": 1, "cols": 1, "pattern": "tiles/r{row}_c{col}.tif"}}))

    def limit_memory():
        resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))

    p = subprocess.run([tl.server_binary(), "--port", "0", str(tmp_path / "terrain.json")], capture_output=True,
                       text=True, timeout=60, stdin=subprocess.DEVNULL,
                       preexec_fn=None if tl.server_is_sanitized() else limit_memory)
    assert p.returncode == 1, p
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and "tile is 60000 x 60000 samples, expected 65 x 65" in lines[0], p.stderr


def test_a_geographic_grid_past_the_poles_is_refused(tmp_path):
    """x is longitude and z latitude: a grid whose latitudes reach 200 is no place on Earth."""
    rng = random.Random(5)
    g = tl.random_grid("pole", 9, 9, rng, "f32le", dx=1.0, dz=1.0)
    tl.write_terrain(tmp_path / "pole", g, extra={"origin": {"x": 10.0, "z": 200.0}, "geo": {"type": "geographic"}})
    p = tl.run_cli(["--port", "0", g.manifest_path])
    assert p.returncode == 1, p
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and str(g.manifest_path) in lines[0] and "latitudes -90..90" in lines[0], p.stderr
    # The same grid ending at the pole is fine.
    ok = tl.random_grid("polar", 9, 9, rng, "f32le", dx=1.0, dz=1.0)
    tl.write_terrain(tmp_path / "polar", ok, extra={"origin": {"x": 10.0, "z": 90.0}, "geo": {"type": "geographic"}})
    tl.Server([ok.manifest_path]).cleanup()


def test_a_broken_geokey_directory_is_one_line_with_libgeotiffs_reason(tmp_path):
    """libgeotiff printed its reason on a line of its own, and ours said only "cannot read"."""
    bad = tmp_path / "keys.tif"
    _tiny_geotiff(bad, geo_key_as_double=False, key_directory=[1, 1, 0, 2, 1024, 0, 0, 2, 2048, 0, 1, 4326])
    p = tl.run_cli(["--port", "0", bad])
    assert p.returncode == 1, p
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert str(bad) in lines[0] and "cannot read GeoTIFF keys: " in lines[0] and "count=0" in lines[0], p.stderr


def test_access_log_has_one_line_a_request(fresh_server, terrains):
    """METHOD PATH STATUS points=N us=MICROSECONDS on standard error, one line a request; a path
    whose percent-decoding holds a newline or a terminal escape cannot forge or colour a line."""
    server = fresh_server(terrains["rand"].manifest_path)
    with requests.Session() as s:
        assert s.get(server.url + "/v1/terrains/rand/height", params={"x": 0, "z": 0}, timeout=10).status_code == 200
        r = s.post(server.url + "/v1/terrains/rand/heights", json={"points": [[0, 0], [1, 1], [1e9, 0]]}, timeout=10)
        assert r.status_code == 200
        assert s.get(server.url + "/v1/terrains/x%0Aforged%20GET%20/%20200%1B%5B31m", timeout=10).status_code == 404
        # A literal backslash is escaped too, so "\x0a" in a log line always was a control byte.
        assert s.get(server.url + "/nope/%5Cx0a", timeout=10).status_code == 404
        # 600 control bytes: the line is cut at its cap, never past its buffer, and still ends.
        assert s.get(server.url + "/" + "%0A" * 600, timeout=10).status_code == 404
    # A method the library refuses is logged as sent, escaped: here with an ESC and a BEL.
    with socket.create_connection((server.host, server.port), timeout=10) as raw:
        raw.sendall(b"G\x1b]0;x\x07T / HTTP/1.1\r\nHost: t\r\n\r\n")
        assert raw.recv(4096).startswith(b"HTTP/1.1 4")
    server.send_signal(signal.SIGTERM)
    assert server.wait(timeout=10) == 0
    lines = [line for line in server.stderr().splitlines() if " points=" in line]
    assert len(lines) == 6, lines
    assert re.fullmatch(r"GET /v1/terrains/rand/height 200 points=1 us=\d+", lines[0]), lines[0]
    assert re.fullmatch(r"POST /v1/terrains/rand/heights 200 points=3 us=\d+", lines[1]), lines[1]
    assert re.fullmatch(r"GET /v1/terrains/x\\x0aforged GET / 200\\x1b\[31m 404 points=0 us=\d+", lines[2]), lines[2]
    assert re.fullmatch(r"GET /nope/\\x5cx0a 404 points=0 us=\d+", lines[3]), lines[3]
    assert re.fullmatch(r"GET /(\\x0a)+ 404 points=0 us=\d+", lines[4]) and 100 < lines[4].count("\\x0a") < 600, lines[4]
    # (The library did not parse the path of that request, so the log has none.)
    assert re.fullmatch(r"G\\x1b\]0;x\\x07T (/)? 4\d\d points=0 us=\d+", lines[5]), lines[5]
    assert not any(line.startswith("forged") for line in server.stderr().splitlines())
    assert "\x1b" not in server.stderr() and "\x07" not in server.stderr()


def test_no_access_log_writes_no_request_lines(fresh_server, terrains):
    server = fresh_server("--no-access-log", terrains["rand"].manifest_path)
    assert requests.get(server.url + "/v1/terrains/rand/height", params={"x": 0, "z": 0}, timeout=10).status_code == 200
    server.send_signal(signal.SIGTERM)
    assert server.wait(timeout=10) == 0
    assert not [line for line in server.stderr().splitlines() if " points=" in line], server.stderr()
