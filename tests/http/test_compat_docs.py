"""The compatibility routes answer the upstream projects' own documented
examples, request for request: terrains are made to hold the documented
elevations at the documented places, the documented requests are sent as
written, and the answers must equal the documented answers as JSON.

Sources (quoted below):
- Open Topo Data README (github.com/ajnisbet/opentopodata, "Usage"):
  curl http://localhost:5000/v1/test-dataset?locations=56,123
- Open-Elevation API docs (docs/api.md of the open-elevation project):
  curl https://api.open-elevation.com/api/v1/lookup?locations=10,10|20,20|41.161758,-8.583933
  and the POST form {"locations": [{"latitude": .., "longitude": ..}, ...]}.
"""
from __future__ import annotations

import json
import struct

import pytest
import requests

import terrain_testlib as tl

OPEN_TOPO_DATA_EXAMPLE = {
    "results": [{"elevation": 815.0, "location": {"lat": 56.0, "lng": 123.0}, "dataset": "test-dataset"}],
    "status": "OK",
}

OPEN_ELEVATION_EXAMPLE = {
    "results": [
        {"longitude": 10.0, "elevation": 515, "latitude": 10.0},
        {"longitude": 20.0, "elevation": 545, "latitude": 20.0},
        {"latitude": 41.161758, "elevation": 117, "longitude": -8.583933},
    ]
}


def flat_geographic_terrain(folder, name, lat, lon, elevation):
    """A 3 x 3 geographic grid of 0.01 degree cells centred on (lat, lon), every sample `elevation`."""
    folder.mkdir(parents=True)
    (folder / "h.raw").write_bytes(struct.pack("<9h", *([elevation] * 9)))
    (folder / "terrain.json").write_text(json.dumps({
        "name": name, "cell_spacing": 0.01, "origin": {"x": lon - 0.01, "z": lat + 0.01}, "rows_run": "south",
        "height": {"normalize": False}, "file": "h.raw", "raw": {"type": "i16le", "width": 3, "height": 3},
        "geo": {"type": "geographic"}}))
    return folder


@pytest.fixture(scope="module")
def docs_server(tmp_path_factory):
    root = tmp_path_factory.mktemp("compat_docs")
    folders = [
        flat_geographic_terrain(root / "otd", "test-dataset", 56.0, 123.0, 815),
        flat_geographic_terrain(root / "oe1", "oe-a", 10.0, 10.0, 515),
        flat_geographic_terrain(root / "oe2", "oe-b", 20.0, 20.0, 545),
        flat_geographic_terrain(root / "oe3", "oe-c", 41.161758, -8.583933, 117),
    ]
    server = tl.Server(["--no-access-log", *folders])
    yield server
    server.cleanup()


def test_open_topo_data_readme_example(docs_server):
    r = requests.get(docs_server.url + "/v1/test-dataset?locations=56,123", timeout=10)
    assert r.status_code == 200, r.text
    assert r.headers["Content-Type"].startswith("application/json")
    assert r.json() == OPEN_TOPO_DATA_EXAMPLE


def test_open_topo_data_readme_example_by_post(docs_server):
    # The API docs' POST form: the same query as a JSON body.
    r = requests.post(docs_server.url + "/v1/test-dataset", json={"locations": "56,123"}, timeout=10)
    assert r.status_code == 200, r.text
    assert r.json() == OPEN_TOPO_DATA_EXAMPLE


def test_open_elevation_docs_get_example(docs_server):
    # As in the docs' curl line, with the | written raw (curl sends it escaped: %7C).
    for query in ["locations=10,10|20,20|41.161758,-8.583933", "locations=10,10%7C20,20%7C41.161758,-8.583933"]:
        r = requests.get(docs_server.url + "/api/v1/lookup?" + query, timeout=10)
        assert r.status_code == 200, r.text
        assert r.json() == OPEN_ELEVATION_EXAMPLE


def test_open_elevation_docs_post_example(docs_server):
    body = {"locations": [{"latitude": 10, "longitude": 10}, {"latitude": 20, "longitude": 20},
                          {"latitude": 41.161758, "longitude": -8.583933}]}
    r = requests.post(docs_server.url + "/api/v1/lookup", json=body, timeout=10)
    assert r.status_code == 200, r.text
    assert r.json() == OPEN_ELEVATION_EXAMPLE


def test_open_elevation_the_first_terrain_covering_a_point_answers_it_even_in_a_hole(tmp_path):
    """API.md 5: "answered by the first geo-referenced terrain, in command-line order, that covers
    it": a hole in the first is null, not the height of a later terrain under it."""
    first = tmp_path / "first"
    first.mkdir()
    # 3 x 3 samples of 0.01 degrees centred on (30, 30); the centre sample is no-data, so the
    # four cells around it are holes at (30, 30).
    (first / "h.raw").write_bytes(struct.pack("<9h", 100, 100, 100, 100, -32768, 100, 100, 100, 100))
    (first / "terrain.json").write_text(json.dumps({
        "name": "first", "cell_spacing": 0.01, "origin": {"x": 29.99, "z": 30.01}, "rows_run": "south",
        "height": {"normalize": False, "nodata": -32768}, "file": "h.raw",
        "raw": {"type": "i16le", "width": 3, "height": 3}, "geo": {"type": "geographic"}}))
    second = tmp_path / "second"
    second.mkdir()
    # 5 x 5 samples of 0.01 degrees centred on (30, 30), every one 700: covers more than the first.
    (second / "h.raw").write_bytes(struct.pack("<25h", *([700] * 25)))
    (second / "terrain.json").write_text(json.dumps({
        "name": "second", "cell_spacing": 0.01, "origin": {"x": 29.98, "z": 30.02}, "rows_run": "south",
        "height": {"normalize": False}, "file": "h.raw", "raw": {"type": "i16le", "width": 5, "height": 5},
        "geo": {"type": "geographic"}}))
    server = tl.Server(["--no-access-log", first, second])
    try:
        query = "locations=30,30|30.008,29.992|30.015,30.015|30.03,30.03"
        r = requests.get(server.url + "/api/v1/lookup?" + query, timeout=10)
        assert r.status_code == 200, r.text
        got = [p["elevation"] for p in r.json()["results"]]
        # In the first's hole: null. Its data (the ABC half of its north-west cell): 100. Only the
        # second covers (30.015, 30.015): 700. Nobody covers (30.03, 30.03): null.
        assert got == [None, 100, 700, None], got
    finally:
        server.cleanup()
