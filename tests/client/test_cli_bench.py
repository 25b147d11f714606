"""terrain-client bench's options and report, and the client's input and usage edge cases, against
a real terrain-server (one of its own, so its /metrics count only these runs)."""
from __future__ import annotations

import json
import re

import pytest

from conftest import DATA, Server, run

DEMO = ["--terrain", "demo"]


@pytest.fixture(scope="module")
def fresh():
    s = Server(str(DATA / "demo"))
    yield s
    s.stop()


def points_served(server):
    """terrain_points_served_total by route, from the server's /metrics."""
    out = {}
    for m in re.finditer(r'^terrain_points_served_total\{route="([^"]+)"\} (\d+)$', server.get("/metrics").text,
                         re.M):
        out[m.group(1)] = int(m.group(2))
    return out


def test_bench_points_alone_sends_batches(fresh):
    """Section 7: bench --points K loads with batches of K points, no --batch-ratio needed."""
    before = points_served(fresh)
    r = run("--server", fresh.url, *DEMO, "bench", "--duration", "0.5", "--connections", "1", "--points", "100",
            "--json", "--quiet")
    assert r.rc == 0, r
    j = json.loads(r.out)
    assert j["batch_ratio"] == 1 and j["points_per_batch"] == 100, j
    assert j["batch"]["ok"] == j["requests"] > 0 and j["single"]["requests"] == 0, j
    assert j["points_per_s"] == pytest.approx(100 * j["requests_per_s"])
    after = points_served(fresh)
    single = after.get("/v1/terrains/{name}/height", 0) - before.get("/v1/terrains/{name}/height", 0)
    batch = after.get("/v1/terrains/{name}/heights", 0) - before.get("/v1/terrains/{name}/heights", 0)
    # The server saw only batches of 100 (one may have finished after the client's clock stopped).
    assert single == 0 and batch % 100 == 0 and batch >= 100 * j["ok"], (before, after, j["ok"])


def test_bench_single_points_unless_points_given(fresh):
    """Without --points, or with an explicit --batch-ratio 0, bench sends single-point GETs only."""
    for extra in ([], ["--points", "100", "--batch-ratio", "0"]):
        r = run("--server", fresh.url, *DEMO, "bench", "--requests", "200", "--connections", "1", "--json", "--quiet",
                *extra)
        assert r.rc == 0, r
        j = json.loads(r.out)
        assert j["batch_ratio"] == 0 and j["single"]["ok"] == 200 and j["batch"]["requests"] == 0, (extra, j)


def test_bench_reports_total_and_ok_rates():
    """With failures, the table gives the rate of all requests and of the ok ones, each labelled; the
    JSON keeps requests_per_s (ok requests) and adds both rates by name."""
    limited = Server(str(DATA / "demo"), "--max-points", "1000")
    try:
        args = ["--server", limited.url, *DEMO, "bench", "--requests", "200", "--connections", "1",
                "--batch-ratio", "0.5", "--points", "2000", "--quiet"]
        r = run(*args)
        assert r.rc == 1, r
        m = re.search(r"^requests +([\d,]+) \(([\d,]+) ok\) +([\d,]+) req/s, ([\d,]+) ok req/s$", r.out, re.M)
        assert m, r.out
        total, ok, total_rate, ok_rate = (int(g.replace(",", "")) for g in m.groups())
        assert total == 200 and 0 < ok < total and total_rate > ok_rate > 0, r.out
        j = json.loads(run(*args, "--json").out)
        assert j["ok_requests_per_s"] == j["requests_per_s"] == pytest.approx(j["ok"] / j["seconds"])
        assert j["total_requests_per_s"] == pytest.approx(j["requests"] / j["seconds"])
        assert j["total_requests_per_s"] > j["ok_requests_per_s"] > 0
    finally:
        limited.stop()


@pytest.mark.parametrize("n,words", [("1", "1 connection (epoll)"), ("2", "2 connections (epoll)")])
def test_bench_connections_plural(fresh, n, words):
    r = run("--server", fresh.url, *DEMO, "bench", "--requests", "50", "--connections", n, "--quiet")
    assert r.rc == 0 and words in r.out, r


def test_heights_csv_with_utf8_bom(fresh):
    """A UTF-8 byte order mark (as spreadsheet exports write) before the header is skipped."""
    r = run("--server", fresh.url, *DEMO, "heights", "-", input="\ufeffx,z\n0,0\n1000,-2500\n")
    assert r.rc == 0, r
    assert r.out == "x,z,height\n0,0,553\n1000,-2500,740.7309994558318\n"
    r = run("--server", fresh.url, *DEMO, "heights", "-", input="\ufeff0,0\n")
    assert r.rc == 0 and r.out == "x,z,height\n0,0,553\n", r
    r = run("--server", fresh.url, *DEMO, "heights", "-", input='\ufeff{"points": [[0, 0]]}')
    assert r.rc == 0 and r.out == "x,z,height\n0,0,553\n", r


def test_format_usage_error_lists_what_is_accepted():
    r = run("height", "1", "2", "--format", "xml")
    assert r.rc == 2, r
    assert '--format is text, csv or json, got "xml"' in r.err, r
