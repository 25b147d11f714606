"""The wrk load-test scripts (client/loadtest/*.lua, and bench/http's wrk scripts that build on
their points module) against the real server on data/: each runs for a second, gets answers, and
prints its summary line with no error."""
from __future__ import annotations

import re
import shutil
import subprocess

import pytest

from conftest import ROOT

LOADTEST = ROOT / "client" / "loadtest"
BENCH_HTTP = ROOT / "bench" / "http"

pytestmark = pytest.mark.skipif(shutil.which("wrk") is None,
                                reason="wrk is not installed (scripts/test.sh installs it)")


def wrk(script, url, env=None, cwd=None):
    p = subprocess.run(["wrk", "-t1", "-c2", "-d1s", "--timeout", "5s", "-s", str(script), url],
                       capture_output=True, text=True, timeout=60, env=env, cwd=cwd)
    assert p.returncode == 0, p.stderr
    return p.stdout


@pytest.mark.parametrize("script,env", [
    ("height.lua", {}),
    ("heights_json.lua", {"POINTS": "500"}),
    ("heights_binary.lua", {"POINTS": "5000"}),
    ("place.lua", {"OBJECTS": "50", "RADIUS": "2"}),
    # BOUNDS and TERRAIN honoured: out of these bounds every GET would be a 404.
    ("height.lua", {"TERRAIN": "jacksboro", "BOUNDS": "-84.4,-84.1,36.45,36.73", "SEED": "3"}),
])
def test_loadtest_script_runs_clean(server, script, env):
    out = wrk(LOADTEST / script, server.url, env={"PATH": "/usr/bin:/bin", **env})
    m = re.search(r"requests/s (\d+), p50 [\d.]+ ms, p99 [\d.]+ ms, max [\d.]+ ms, non-2xx (\d+)", out)
    assert m, out
    assert int(m.group(1)) > 0 and int(m.group(2)) == 0, out


def test_loadtest_scripts_ask_the_terrain_named(server):
    """TERRAIN is the terrain asked: an unknown one gets only 404s, counted as non-2xx."""
    out = wrk(LOADTEST / "height.lua", server.url, env={"PATH": "/usr/bin:/bin", "TERRAIN": "nope"})
    m = re.search(r"requests/s (\d+), .*non-2xx (\d+)", out)
    assert m and int(m.group(2)) > 0, out


def test_bench_point_script_uses_the_shared_points(server):
    out = wrk(BENCH_HTTP / "point_get.lua", server.url, cwd=BENCH_HTTP,
              env={"PATH": "/usr/bin:/bin", "BENCH_HTTP_DIR": str(BENCH_HTTP), "BENCH_LABEL": "test"})
    m = re.search(r"RESULT label=test requests=(\d+) .* errors_status=(\d+) errors_timeout=(\d+)", out)
    assert m, out
    assert int(m.group(1)) > 0 and m.group(2) == "0" and m.group(3) == "0", out


def test_bench_valhalla_script_runs(server):
    """valhalla_point.lua speaks Valhalla's /height, which this server does not have: every
    answer is a 404, but the script must run and report (run.sh reads its lines)."""
    out = wrk(BENCH_HTTP / "valhalla_point.lua", server.url, cwd=BENCH_HTTP,
              env={"PATH": "/usr/bin:/bin", "BENCH_HTTP_DIR": str(BENCH_HTTP), "BENCH_LABEL": "v",
                   "BENCH_BOUNDS": "-84.4,-84.1,36.45,36.73"})
    m = re.search(r"RESULT label=v requests=(\d+) .* errors_status=(\d+)", out)
    assert m and "NULLS 0" in out, out
    assert int(m.group(1)) > 0 and int(m.group(2)) == int(m.group(1)), out
