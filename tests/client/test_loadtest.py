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
# jacksboro's bounds (GET /v1/terrains/jacksboro: x -84.41333 to -84.07833, z 36.44667 to 36.7325),
# rounded inwards, as client/loadtest/README.md gives them.
JACKSBORO_BOUNDS = "-84.4133,-84.0784,36.4467,36.7325"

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
    # BOUNDS and TERRAIN honoured: out of these bounds every GET would be a 404 (README's bounds).
    ("height.lua", {"TERRAIN": "jacksboro", "BOUNDS": JACKSBORO_BOUNDS, "SEED": "3"}),
])
def test_loadtest_script_runs_clean(server, script, env):
    out = wrk(LOADTEST / script, server.url, env={"PATH": "/usr/bin:/bin", **env})
    m = re.search(r"requests/s (\d+), p50 [\d.]+ ms, p99 [\d.]+ ms, max [\d.]+ ms, status>399 (\d+)", out)
    assert m, out
    assert int(m.group(1)) > 0 and int(m.group(2)) == 0, out


def test_loadtest_scripts_ask_the_terrain_named(server):
    """TERRAIN is the terrain asked: an unknown one gets only 404s, counted as status > 399."""
    out = wrk(LOADTEST / "height.lua", server.url,
              env={"PATH": "/usr/bin:/bin", "TERRAIN": "nope", "BOUNDS": "-10,10,-10,10"})
    m = re.search(r"requests/s (\d+), .*status>399 (\d+)", out)
    assert m and int(m.group(2)) > 0, out


@pytest.mark.parametrize("script", ["height.lua", "heights_json.lua", "heights_binary.lua", "place.lua"])
def test_loadtest_scripts_need_bounds_for_another_terrain(server, script):
    """TERRAIN other than demo without BOUNDS: wrk stops with a message, instead of sending demo's
    metre bounds to a terrain they are not in (every answer a 404)."""
    p = subprocess.run(["wrk", "-t1", "-c1", "-d1s", "-s", str(LOADTEST / script), server.url],
                       capture_output=True, text=True, timeout=60,
                       env={"PATH": "/usr/bin:/bin", "TERRAIN": "jacksboro", "POINTS": "10", "OBJECTS": "10"})
    assert p.returncode != 0, p.stdout
    assert "TERRAIN=jacksboro needs BOUNDS" in p.stderr, p.stderr
    assert "requests/s" not in p.stdout, p.stdout


def test_readme_commands_run_from_the_repo_root(server):
    """The README's commands name the scripts from the repository root, and run from there (the
    scripts find common.lua next to themselves); the jacksboro bounds it gives are in bounds."""
    readme = (LOADTEST / "README.md").read_text()
    commands = re.findall(r"`((?:[A-Z]+=\S+ )*)wrk -t2 -c\d+ -d10s -s (\S+) http://127\.0\.0\.1:8080`", readme)
    assert commands and all((ROOT / script).is_file() for _, script in commands), commands
    assert len(commands) == 5 and f"BOUNDS={JACKSBORO_BOUNDS}" in readme, commands
    b = server.get("/v1/terrains/jacksboro").json()["bounds"]
    min_x, max_x, min_z, max_z = map(float, JACKSBORO_BOUNDS.split(","))
    assert b["min_x"] <= min_x < max_x <= b["max_x"] and b["min_z"] <= min_z < max_z <= b["max_z"], b
    for assignments, script in commands:
        env = dict(a.split("=", 1) for a in assignments.split())
        env.update({k: "50" for k in ("POINTS", "OBJECTS") if k in env})  # a light second
        out = wrk(script, server.url, env={"PATH": "/usr/bin:/bin", **env}, cwd=ROOT)
        m = re.search(r"requests/s (\d+), .*status>399 (\d+)", out)
        assert m and int(m.group(1)) > 0 and int(m.group(2)) == 0, (script, env, out)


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
