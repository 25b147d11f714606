"""terrain-client against a real terrain-server: every command, errors, chunking, bench."""
from __future__ import annotations

import contextlib
import json
import random
import socket
import struct

import pytest

from conftest import run

DEMO = ["--terrain", "demo"]
COMMANDS = ["height", "heights", "place", "profile", "raycast", "info", "terrains", "bench"]


def one_line_error(r, *needles):
    assert r.rc != 0, r
    lines = r.err.strip("\n").split("\n")
    assert len(lines) == 1, r
    assert lines[0].startswith("terrain-client: "), r
    for n in needles:
        assert n in lines[0], r
    return lines[0]


@contextlib.contextmanager
def unlistened_port():
    """A loopback port bound by a socket that never listens, held for the block: a connect to it
    is refused (ECONNREFUSED) every time, and no other process can take the port meanwhile (a
    port found free, closed and used later could be listened on by then)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        yield s.getsockname()[1]


def height_of(server, terrain, **q):
    r = server.get(f"/v1/terrains/{terrain}/height", params=q)
    return r.json()["height"] if r.status_code == 200 else None


# ---- help and usage ----

def test_main_help():
    r = run("--help")
    assert r.rc == 0 and "usage: terrain-client" in r.out
    for c in COMMANDS:
        assert f"  {c}" in r.out


@pytest.mark.parametrize("command", COMMANDS)
def test_command_help(command):
    for args in ([command, "--help"], ["help", command], ["--help", command]):
        r = run(*args)
        assert r.rc == 0, r
        assert r.out.startswith("usage: terrain-client"), r
        assert command in r.out.split("\n")[0]


def test_usage_errors():
    one_line_error(run("frobnicate"), "unknown command")
    r = run("height", "1", "2", "--bogus")
    assert r.rc == 2 and "unknown option --bogus" in r.err
    r = run("--server", "http://127.0.0.1:1", "height", "abc", "2")
    assert r.rc == 2 and "X must be a number" in r.err
    r = run("--server", "http://127.0.0.1:1", "height", "1")
    assert r.rc == 2
    r = run()
    assert r.rc == 2 and "usage:" in r.err


# ---- bad server URL ----

def test_no_server_listening():
    with unlistened_port() as port:
        with pytest.raises(ConnectionRefusedError):  # what "no server" means here, checked
            socket.create_connection(("127.0.0.1", port), timeout=5).close()
        url = f"http://127.0.0.1:{port}"
        for args in (["info"], ["height", "0", "0"], ["terrains"], ["bench", "--duration", "1"]):
            one_line_error(run("--server", url, *DEMO, *args), "cannot connect to " + url)


def test_malformed_server_url():
    for url in ("127.0.0.1:8080", "ftp://127.0.0.1", "http://", "http://127.0.0.1:99999", "http://h:port"):
        r = run("--server", url, "info")
        assert r.rc == 2, (url, r)
        assert len(r.err.strip().split("\n")) == 1 and "--server" in r.err, (url, r)


def test_unknown_host():
    one_line_error(run("--server", "http://no-such-host.invalid:8080", "info"), "cannot connect")


def test_not_a_terrain_server(server):
    # A route of the server that is not the API root: GET /healthz/v1/terrains is a 404 not_found.
    r = run("--server", server.url + "/healthz", "info")
    one_line_error(r, "404")


# ---- terrain selection ----

def test_several_terrains_need_terrain(server):
    one_line_error(run("--server", server.url, "info"), "several terrains", "demo", "jacksboro", "--terrain")


def test_only_terrain_is_default(demo_only, server):
    r = run("--server", demo_only.url, "height", "1000", "-2500")
    assert r.rc == 0, r
    assert float(r.out) == height_of(server, "demo", x=1000, z=-2500)


def test_unknown_terrain_passes_server_message(server):
    expected = server.get("/v1/terrains/nope").json()["error"]["message"]
    line = one_line_error(run("--server", server.url, "--terrain", "nope", "info"), "unknown_terrain")
    assert line.endswith(expected)


def test_terrains(server):
    r = run("--server", server.url, "terrains")
    assert r.rc == 0 and r.out.split() == ["demo", "jacksboro"]
    r = run("--server", server.url, "terrains", "--format", "json")
    assert json.loads(r.out) == server.get("/v1/terrains").json()


def test_info(server):
    r = run("--server", server.url, *DEMO, "info")
    assert r.rc == 0, r
    assert json.loads(r.out) == server.get("/v1/terrains/demo").json()


# ---- height ----

def test_height(server):
    r = run("--server", server.url, *DEMO, "height", "1000", "-2500")
    assert r.rc == 0, r
    assert r.out == "740.7309994558318\n"
    r = run("--server", server.url, *DEMO, "height", "1000", "-2500", "--format", "json")
    assert json.loads(r.out) == server.get("/v1/terrains/demo/height?x=1000&z=-2500").json()
    r = run("--server", server.url, *DEMO, "--format", "csv", "height", "1000", "-2500")
    assert r.out == "x,z,height\n1000,-2500,740.7309994558318\n"


def test_height_lat_lon(server):
    r = run("--server", server.url, "--terrain", "jacksboro", "--lat-lon", "height", "36.6", "-84.2")
    assert r.rc == 0, r
    assert float(r.out) == height_of(server, "jacksboro", lat=36.6, lon=-84.2)


def test_height_server_errors(server):
    expected = server.get("/v1/terrains/demo/height?x=1e9&z=0").json()["error"]["message"]
    line = one_line_error(run("--server", server.url, *DEMO, "height", "1e9", "0"), "404 out_of_bounds")
    assert line.endswith(expected)
    # lat/lon on a terrain that is not geo-referenced: the server's 400.
    expected = server.get("/v1/terrains/demo/height?lat=1&lon=2").json()["error"]["message"]
    line = one_line_error(run("--server", server.url, *DEMO, "--lat-lon", "height", "1", "2"), "400")
    assert line.endswith(expected)


# ---- heights ----

def test_heights_csv_stdin(server):
    r = run("--server", server.url, *DEMO, "heights", "-", input="x,z\n0,0\n1000,-2500\n99999,0\n")
    assert r.rc == 0, r
    assert r.out == "x,z,height\n0,0,553\n1000,-2500,740.7309994558318\n99999,0,\n"


def test_heights_json_file_and_json_out(server, tmp_path):
    pts = [[0, 0], [1000, -2500], [99999, 0], [-14304, 14800]]
    f = tmp_path / "p.json"
    f.write_text(json.dumps({"points": pts}))
    r = run("--server", server.url, *DEMO, "heights", str(f), "--format", "json")
    assert r.rc == 0, r
    assert json.loads(r.out) == server.post("/v1/terrains/demo/heights", json={"points": pts}).json()
    r = run("--server", server.url, *DEMO, "heights", str(f))
    lines = r.out.splitlines()
    assert lines[0] == "x,z,height" and len(lines) == 5 and lines[3] == "99999,0,"


def test_heights_csv_columns_any_order(server):
    r = run("--server", server.url, *DEMO, "heights", "-", input="id,z,x\r\na,-2500,1000\r\n\r\nb,0,0\r\n")
    assert r.rc == 0, r
    assert r.out == "x,z,height\n1000,-2500,740.7309994558318\n0,0,553\n"


def test_heights_lat_lon(server, tmp_path):
    rng = random.Random(3)
    pts = [(rng.uniform(36.45, 36.73), rng.uniform(-84.41, -84.08)) for _ in range(50)] + [(0.0, 0.0)]
    csv = "lat,lon\n" + "".join(f"{a!r},{b!r}\n" for a, b in pts)
    r = run("--server", server.url, "--terrain", "jacksboro", "heights", "-", input=csv)
    assert r.rc == 0, r
    lines = r.out.splitlines()
    assert lines[0] == "lat,lon,height" and len(lines) == len(pts) + 1
    for (lat, lon), line in zip(pts, lines[1:]):
        a, b, h = line.split(",")
        assert float(a) == lat and float(b) == lon
        expected = height_of(server, "jacksboro", lat=lat, lon=lon)
        assert (h == "" and expected is None) or float(h) == expected
    # The same points as JSON objects.
    f = tmp_path / "ll.json"
    f.write_text(json.dumps({"points": [{"lat": a, "lon": b} for a, b in pts]}))
    r2 = run("--server", server.url, "--terrain", "jacksboro", "heights", str(f))
    assert r2.out == r.out


def test_heights_bad_input(server, tmp_path):
    one_line_error(run("--server", server.url, *DEMO, "heights", "-", input="x,z\n1,2\n3,abc\n"),
                   "standard input line 3", "abc")
    one_line_error(run("--server", server.url, *DEMO, "heights", "-", input="a,b\n1,2\n"), "header")
    one_line_error(run("--server", server.url, *DEMO, "heights", "-", input='{"points": [[1, 2], [3]]}'), "point 1")
    one_line_error(run("--server", server.url, *DEMO, "heights", "-", input='{"points": [[1, 2]'), "not valid JSON")
    one_line_error(run("--server", server.url, *DEMO, "heights", str(tmp_path / "missing.csv")), "cannot open")
    # lat/lon points on a terrain that is not geo-referenced: the server's message.
    line = one_line_error(run("--server", server.url, *DEMO, "heights", "-", input="lat,lon\n1,2\n"), "400")
    assert "not geo-referenced" in line


def test_heights_million_round_trip(server, tmp_path):
    """1M points through the binary route (4 chunks of 250k), checked against single GETs."""
    rng = random.Random(1)
    n = 1_000_000
    pts = [(rng.uniform(-14400, 14400), rng.uniform(-14900, 14900)) for _ in range(n)]
    f = tmp_path / "million.csv"
    with f.open("w") as out:
        out.write("x,z\n")
        out.writelines(f"{x!r},{z!r}\n" for x, z in pts)
    r = run("--server", server.url, *DEMO, "--verbose", "heights", str(f))
    assert r.rc == 0, r
    posts = [line for line in r.err.splitlines() if "POST" in line]
    assert len(posts) == 4 and all("application/octet-stream 4000000 bytes -> 200" in p for p in posts), r.err
    lines = r.out.splitlines()
    assert lines[0] == "x,z,height" and len(lines) == n + 1
    sample = rng.sample(range(n), 300) + [0, n - 1]
    out_of_bounds = 0
    for i in sample:
        x, z = pts[i]
        a, b, h = lines[i + 1].split(",")
        assert float(a) == x and float(b) == z
        expected = height_of(server, "demo", x=repr(x), z=repr(z))
        if expected is None:
            out_of_bounds += 1
            assert h == "", (i, lines[i + 1])
        else:
            assert float(h) == expected, (i, lines[i + 1], expected)
    assert 0 < out_of_bounds < len(sample)  # both kinds were checked
    # The JSON output of the same run: null where the CSV is empty.
    r = run("--server", server.url, *DEMO, "heights", str(f), "--format", "json")
    hs = json.loads(r.out)["heights"]
    assert len(hs) == n
    for i in sample:
        h = lines[i + 1].split(",")[2]
        assert (hs[i] is None) == (h == "") and (hs[i] is None or hs[i] == float(h))


def test_chunking_at_the_limit(limited, server):
    """--max-points 1000: exactly 1000 a chunk passes; past it, 413 halves the chunk."""
    rng = random.Random(2)
    pts = [(rng.uniform(-14304, 14304), rng.uniform(-14800, 14800)) for _ in range(5000)]
    csv = "x,z\n" + "".join(f"{x!r},{z!r}\n" for x, z in pts)
    resp = limited.post("/v1/terrains/demo/heights", data=b"".join(struct.pack("<2d", *p) for p in pts[:1000]),
                        headers={"Content-Type": "application/octet-stream"})
    assert resp.status_code == 200
    expected = struct.unpack("<1000d", resp.content)

    r = run("--server", limited.url, *DEMO, "--verbose", "--chunk", "1000", "heights", "-", input=csv)
    assert r.rc == 0, r
    posts = [line for line in r.err.splitlines() if "POST" in line]
    assert len(posts) == 5 and all("16000 bytes -> 200" in p for p in posts), r.err
    good = r.out
    assert [float(line.split(",")[2]) for line in good.splitlines()[1:1001]] == list(expected)

    r = run("--server", limited.url, *DEMO, "--verbose", "--chunk", "1001", "heights", "-", input=csv)
    assert r.rc == 0, r
    assert r.out == good
    assert "413 too_many_points" in r.err and "chunks of 500 points" in r.err

    # The default chunk (250k) halves down under the limit; the answer is the same.
    r = run("--server", limited.url, *DEMO, "heights", "-", input=csv)
    assert r.rc == 0 and r.out == good
    # ... and matches the unlimited server.
    assert run("--server", server.url, *DEMO, "heights", "-", input=csv).out == good

    # lat/lon points go as JSON objects, chunked the same way.
    ll = [(rng.uniform(36.45, 36.73), rng.uniform(-84.41, -84.08)) for _ in range(2100)]
    llcsv = "lat,lon\n" + "".join(f"{a!r},{b!r}\n" for a, b in ll)
    r = run("--server", limited.url, "--terrain", "jacksboro", "--verbose", "heights", "-", input=llcsv)
    assert r.rc == 0, r
    assert "413 too_many_points" in r.err
    assert r.out == run("--server", server.url, "--terrain", "jacksboro", "heights", "-", input=llcsv).out
    assert len(r.out.splitlines()) == 2101


# ---- place, profile, raycast ----

@pytest.mark.parametrize("route,body", [
    ("place", {"objects": [{"id": "tree-17", "x": 10.5, "z": -3.0, "offset": 2.0, "align": "normal"},
                           {"id": 2, "x": 1e6, "z": 0}, {"id": "r", "x": 0, "z": 0, "radius": 50}]}),
    ("profile", {"path": [[0, 0], [1000, -2500], [2000, 0]], "spacing": 100}),
    ("raycast", {"rays": [{"origin": [0, 2000, 0], "direction": [0, -1, 0]},
                          {"origin": [0, 2000, 0], "direction": [0, 1, 0]}]}),
])
def test_json_routes(server, tmp_path, route, body):
    f = tmp_path / f"{route}.json"
    f.write_text(json.dumps(body))
    r = run("--server", server.url, *DEMO, route, str(f))
    assert r.rc == 0, r
    assert json.loads(r.out) == server.post(f"/v1/terrains/demo/{route}", json=body).json()
    r = run("--server", server.url, *DEMO, route, "-", input=json.dumps(body))
    assert r.rc == 0 and json.loads(r.out) == server.post(f"/v1/terrains/demo/{route}", json=body).json()


@pytest.mark.parametrize("route,body", [
    ("place", {"objects": 5}), ("profile", {"path": [[0, 0]], "spacing": -1}), ("raycast", {"rays": [{}]})])
def test_json_routes_server_errors(server, route, body):
    resp = server.post(f"/v1/terrains/demo/{route}", json=body)
    assert resp.status_code == 400
    err = resp.json()["error"]
    line = one_line_error(run("--server", server.url, *DEMO, route, "-", input=json.dumps(body)),
                          f"400 {err['code']}")
    assert line.endswith(err["message"].split("\n")[0])


def test_json_routes_bad_file(server):
    one_line_error(run("--server", server.url, *DEMO, "place", "-", input="{nope"), "not valid JSON")


# ---- bench ----

@pytest.mark.parametrize("engine", ["epoll", "httplib"])
def test_bench_requests_json(server, engine):
    r = run("--server", server.url, *DEMO, "bench", "--requests", "3000", "--connections", "4", "--json", "--quiet",
            "--engine", engine)
    assert r.rc == 0, r
    j = json.loads(r.out)
    assert j["requests"] == 3000 and j["ok"] == 3000 and j["errors"] == 0 and j["errors_by_status"] == {}
    assert j["terrain"] == "demo" and j["connections"] == 4 and j["engine"] == engine
    lat = j["latency_ms"]
    assert 0 < lat["p50"] <= lat["p90"] <= lat["p99"] <= lat["p99.9"] <= lat["max"]
    assert j["requests_per_s"] > 0 and j["points_per_s"] == pytest.approx(j["requests_per_s"])


def test_bench_duration_mix_table(server):
    r = run("--server", server.url, *DEMO, "bench", "--duration", "2.5", "--connections", "3",
            "--batch-ratio", "0.3", "--points", "500")
    assert r.rc == 0, r
    progress = [line for line in r.err.splitlines() if line.startswith("bench:")]
    assert len(progress) >= 2, r.err  # stderr is not a tty: one line a second
    for word in ("req/s", "points/s", "p50", "p90", "p99", "p99.9", "max", "single", "batch", "errors     none"):
        assert word in r.out, r.out
    r = run("--server", server.url, "--terrain", "jacksboro", "bench", "--duration", "1", "--lat-lon",
            "--batch-ratio", "0.5", "--points", "100", "--json", "--quiet")
    assert r.rc == 0, r
    j = json.loads(r.out)
    assert j["errors"] == 0 and j["batch"]["ok"] > 0 and j["single"]["ok"] > 0
    assert j["points_per_s"] > j["requests_per_s"]


@pytest.mark.parametrize("engine", ["epoll", "httplib"])
def test_bench_errors_by_status(limited, engine):
    # Batches past --max-points: every batch is a 413, counted by status; exit status 1.
    r = run("--server", limited.url, *DEMO, "bench", "--requests", "200", "--batch-ratio", "0.5",
            "--points", "2000", "--json", "--quiet", "--engine", engine)
    assert r.rc == 1, r
    j = json.loads(r.out)
    assert j["errors_by_status"]["413"] == j["batch"]["requests"] > 0
    assert j["single"]["ok"] == j["single"]["requests"] > 0
    one_line_error(r, "requests failed", "413 too_many_points")
