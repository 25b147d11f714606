"""Helpers for the HTTP tests: terrains written on the fly, an independent
height oracle (the seed's formula, ../../shared/seed/README.md, re-written in
Python), and a terrain-server process wrapper.

Everything here is plain Python (struct, random); no numpy.
"""
from __future__ import annotations

import json
import math
import os
import random
import select
import signal
import struct
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import requests

REPO = Path(__file__).resolve().parents[2]

# Cells: a point within this many cells outside the boundary counts as on it
# (API.md section 1).
BOUNDS_EPS_CELLS = 1e-9


def server_binary() -> str:
    path = os.path.abspath(os.environ.get("TERRAIN_SERVER") or str(REPO / "build" / "bin" / "terrain-server"))
    if not os.access(path, os.X_OK):
        raise RuntimeError(f"terrain-server binary not found at {path}; set TERRAIN_SERVER or build it")
    return path


def resident_kib(pid: int) -> int:
    """A process's resident set (VmRSS) in KiB."""
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise AssertionError("no VmRSS")


def server_is_sanitized() -> bool:
    """True for a terrain-server built with ASan or TSan: its resident memory
    then includes shadow memory and ASan's quarantine of freed blocks, so RSS
    checks do not apply."""
    out = subprocess.run(["ldd", server_binary()], capture_output=True, text=True).stdout
    return "libasan" in out or "libtsan" in out


# --------------------------------------------------------------------------
# Terrains


RAW_FORMATS = {"u8": "<B", "u16le": "<H", "u16be": ">H", "i16le": "<h", "i16be": ">h", "f32le": "<f"}
NORMALIZE_MAX = {"u8": 255.0, "u16le": 65535.0, "u16be": 65535.0}


@dataclass
class Grid:
    """The world as the oracle sees it: raw samples, row-major, row 0 north."""

    name: str
    rows: int
    cols: int
    raw: list  # rows*cols stored sample values (as Python numbers, exactly the stored ones)
    raw_type: str = "f32le"
    dx: float = 1.0
    dz: float = 1.0
    scale: float = 1.0
    offset: float = 0.0
    normalize: bool = True
    nodata: float | None = None
    triangulation: str = "bc"
    tile_size: int = 0  # 0: one file
    tile_rows: int = 1
    tile_cols: int = 1
    manifest_path: str = ""
    holes: set = field(default_factory=set)  # (tile_row, tile_col) left out of "files"
    # The manifest's "rows_run": "south" (file row 0 is the north edge) or "north" (file row 0
    # is the south edge). raw, holes and every (row, col) here stay north-first either way;
    # write_terrain flips the file, and only the alternating triangulation's parity depends on
    # it (a cell's row + col is counted in the manifest's own row direction).
    rows_run: str = "south"

    # -- geometry, as the seed computes it
    @property
    def width(self) -> float:
        return (self.cols - 1) * self.dx

    @property
    def depth(self) -> float:
        return (self.rows - 1) * self.dz

    def bounds(self):
        # Sample (0, 0) at (-width/2, +depth/2).
        min_x = -(0.5 * self.width)
        max_z = 0.5 * self.depth
        return {"min_x": min_x, "max_x": min_x + (self.cols - 1) * self.dx,
                "min_z": max_z - (self.rows - 1) * self.dz, "max_z": max_z}

    def sample_xz(self, i: int, j: int):
        b = self.bounds()
        return b["min_x"] + j * self.dx, b["max_z"] - i * self.dz

    def value(self, i: int, j: int):
        """Vertex height of sample (i, j), or None for a no-data sample."""
        r = self.raw[i * self.cols + j]
        if r != r or (self.nodata is not None and r == self.nodata):
            return None
        if self.tile_size and self.holes:
            step = self.tile_size - 1
            # A sample is present if any tile holding it is present.
            trs = {min(i // step, self.tile_rows - 1)} | ({i // step - 1} if i % step == 0 and i > 0 else set())
            tcs = {min(j // step, self.tile_cols - 1)} | ({j // step - 1} if j % step == 0 and j > 0 else set())
            if all((tr, tc) in self.holes for tr in trs for tc in tcs):
                return None
        if self.normalize and self.raw_type in NORMALIZE_MAX:
            return (r / NORMALIZE_MAX[self.raw_type]) * self.scale + self.offset
        return r * self.scale + self.offset

    def locate(self, x: float, z: float):
        """(row, col, s, t) of the cell the seed's rule puts (x, z) in, after
        the grid-line snap (within eps of a line is on it, as the server does,
        so a sample is hit exactly from decimal coordinates); None outside."""
        if not (math.isfinite(x) and math.isfinite(z)):
            return None
        # Step 1: local space -> cell space.
        c = (x + 0.5 * self.width) / self.dx
        d = (z - 0.5 * self.depth) / -self.dz
        if not (math.isfinite(c) and math.isfinite(d)) or abs(c) > 4e18 or abs(d) > 4e18:
            return None
        max_c, max_d = float(self.cols - 1), float(self.rows - 1)
        eps = BOUNDS_EPS_CELLS
        if c < -eps or d < -eps or c > max_c + eps or d > max_d + eps:
            return None
        c = min(max(c, 0.0), max_c)
        d = min(max(d, 0.0), max_d)
        # Closed bounds: the far edge belongs to the last cell.
        row = min(math.floor(d), self.rows - 2)
        col = min(math.floor(c), self.cols - 2)
        s, t = c - col, d - row
        if s < eps:
            s = 0.0
        elif s > 1 - eps:
            col, s = (col + 1, 0.0) if col < self.cols - 2 else (col, 1.0)
        if t < eps:
            t = 0.0
        elif t > 1 - eps:
            row, t = (row + 1, 0.0) if row < self.rows - 2 else (row, 1.0)
        return row, col, s, t

    def face(self, x: float, z: float):
        """(row, col, s, t, bc, upper): the drawn triangle whose height answers
        at (x, z), or None (outside, or only holes there). The seed's triangle
        first; on the boundary of a hole, a drawn neighbour that contains the
        point (same order as the server: the cell's other triangle on its
        diagonal, then the cells west, north, north-west)."""
        cell = self.locate(x, z)
        if cell is None:
            return None
        row, col, s, t = cell
        eps = BOUNDS_EPS_CELLS
        bc = self._uses_bc(row, col)
        upper = s + t <= 1.0 if bc else s >= t
        if self._triangle(row, col, s, t, bc, upper) is not None:
            return row, col, s, t, bc, upper
        on_diag = lambda bc_, s_, t_: abs((s_ + t_ - 1.0) if bc_ else (s_ - t_)) <= eps  # noqa: E731
        if not (s in (0.0, 1.0) or t in (0.0, 1.0) or on_diag(bc, s, t)):
            return None
        cells = [(row, col, s, t)]
        if s == 0 and col > 0:
            cells.append((row, col - 1, 1.0, t))
        if t == 0 and row > 0:
            cells.append((row - 1, col, s, 1.0))
        if s == 0 and t == 0 and row > 0 and col > 0:
            cells.append((row - 1, col - 1, 1.0, 1.0))
        for r, c_, s_, t_ in cells:
            bc_ = self._uses_bc(r, c_)
            up = s_ + t_ <= 1.0 if bc_ else s_ >= t_
            for tri in (True, False):
                if not on_diag(bc_, s_, t_) and tri != up:
                    continue
                if self._triangle(r, c_, s_, t_, bc_, tri) is not None:
                    return r, c_, s_, t_, bc_, tri
        return None

    def height(self, x: float, z: float):
        """The seed's height at (x, z): a float, or None (out of bounds, no data, invalid)."""
        f = self.face(x, z)
        return None if f is None else self._triangle(*f)

    def manifest_cell_row(self, row: int) -> int:
        """The row number the manifest gives the cell whose north edge is (north-first) sample row
        `row`: with rows running north, file row 0 is the south edge, so the cell between
        north-first rows `row` and `row + 1` lies between file rows rows-2-row and rows-1-row."""
        if self.rows_run == "north":
            return (self.rows - 2) - row
        assert self.rows_run == "south", self.rows_run
        return row

    def _uses_bc(self, row, col):
        return self.triangulation == "bc" or (
            self.triangulation == "alternating" and (self.manifest_cell_row(row) + col) % 2 == 0)

    def _triangle(self, row, col, s, t, bc, upper):
        """The seed's step 4 on one triangle of cell (row, col); None if it is a hole."""
        if self.tile_size and self.holes:
            step = self.tile_size - 1
            if (row // step, col // step) in self.holes:
                return None
        A = self.value(row, col)
        B = self.value(row, col + 1)
        C = self.value(row + 1, col)
        D = self.value(row + 1, col + 1)
        if bc:
            if upper:  # ABC
                if A is None or B is None or C is None:
                    return None
                return A + s * (B - A) + t * (C - A)
            if B is None or C is None or D is None:  # DCB
                return None
            return D + (1.0 - s) * (C - D) + (1.0 - t) * (B - D)
        if upper:  # ABD (the A-D diagonal)
            if A is None or B is None or D is None:
                return None
            return A + s * (B - A) + t * (D - B)
        if A is None or C is None or D is None:  # ADC
            return None
        return A + s * (D - C) + t * (C - A)

    def height_range(self):
        vals = [self.value(i, j) for i in range(self.rows) for j in range(self.cols)]
        vals = [v for v in vals if v is not None]
        return min(vals), max(vals)


def _pack(raw_type: str, values) -> bytes:
    fmt = RAW_FORMATS[raw_type]
    return struct.pack(fmt[0] + fmt[1] * len(values), *values)


def write_terrain(folder: Path, grid: Grid, extra: dict | None = None) -> Path:
    """Writes grid as RAW file(s) plus terrain.json into folder; returns the manifest path.

    With grid.rows_run == "north" the files hold the rows south first (each tile's rows and the
    manifest's tile rows both reversed): the world the server loads is still grid's."""
    folder.mkdir(parents=True, exist_ok=True)
    north = grid.rows_run == "north"
    assert grid.rows_run in ("south", "north"), grid.rows_run
    # The samples in file order: row k of `stored` is the manifest's row k.
    if north:
        stored = [v for i in reversed(range(grid.rows)) for v in grid.raw[i * grid.cols:(i + 1) * grid.cols]]
    else:
        stored = grid.raw
    manifest = {
        "name": grid.name,
        "cell_spacing": grid.dx if grid.dx == grid.dz else [grid.dx, grid.dz],
        "origin": "center",
        "rows_run": grid.rows_run,
        "triangulation": grid.triangulation,
        "height": {"scale": grid.scale, "offset": grid.offset, "normalize": grid.normalize,
                   "nodata": grid.nodata},
        "raw": {"type": grid.raw_type},
    }
    if grid.tile_size == 0:
        (folder / "height.raw").write_bytes(_pack(grid.raw_type, stored))
        manifest["file"] = "height.raw"
        if grid.rows != grid.cols:
            manifest["raw"].update(width=grid.cols, height=grid.rows)
    else:
        n, step = grid.tile_size, grid.tile_size - 1
        assert grid.rows == grid.tile_rows * step + 1 and grid.cols == grid.tile_cols * step + 1
        (folder / "tiles").mkdir(exist_ok=True)
        files = []
        for tr in range(grid.tile_rows):  # the manifest's tile row (from the south if north)
            for tc in range(grid.tile_cols):
                vals = [stored[(tr * step + i) * grid.cols + tc * step + j] for i in range(n) for j in range(n)]
                rel = f"tiles/r{tr}_c{tc}.raw"
                (folder / rel).write_bytes(_pack(grid.raw_type, vals))
                if ((grid.tile_rows - 1 - tr) if north else tr, tc) not in grid.holes:
                    files.append({"row": tr, "col": tc, "file": rel})
        tiles = {"size": n, "rows": grid.tile_rows, "cols": grid.tile_cols}
        if grid.holes:
            tiles["files"] = files
        else:
            tiles["pattern"] = "tiles/r{row}_c{col}.raw"
        manifest["tiles"] = tiles
    if extra:
        manifest.update(extra)
    path = folder / "terrain.json"
    path.write_text(json.dumps(manifest, indent=2))
    grid.manifest_path = str(path)
    return path


def f32(v: float) -> float:
    return struct.unpack("<f", struct.pack("<f", v))[0]


def random_grid(name, rows, cols, rng, raw_type="f32le", lo=-100.0, hi=900.0, **kw) -> Grid:
    if raw_type == "f32le":
        raw = [f32(rng.uniform(lo, hi)) for _ in range(rows * cols)]
    elif raw_type == "u8":
        raw = [rng.randrange(256) for _ in range(rows * cols)]
    elif raw_type.startswith("u16"):
        raw = [rng.randrange(65536) for _ in range(rows * cols)]
    else:
        raw = [rng.randrange(-32768, 32768) for _ in range(rows * cols)]
    return Grid(name=name, rows=rows, cols=cols, raw=raw, raw_type=raw_type, **kw)


def random_points(grid: Grid, n: int, rng: random.Random, margin_cells: float = 0.0):
    """n points over the terrain's bounds widened by margin_cells on each side."""
    b = grid.bounds()
    mx, mz = margin_cells * grid.dx, margin_cells * grid.dz
    return [(rng.uniform(b["min_x"] - mx, b["max_x"] + mx), rng.uniform(b["min_z"] - mz, b["max_z"] + mz))
            for _ in range(n)]


def special_points(grid: Grid):
    """Samples, cell edges, diagonals, seams, corners, just inside/outside the bounds."""
    b = grid.bounds()
    pts = []
    for i in range(grid.rows):
        for j in range(grid.cols):
            if (i * 7 + j * 3) % 5 == 0 or i in (0, grid.rows - 1) or j in (0, grid.cols - 1):
                pts.append(grid.sample_xz(i, j))
    for i in range(grid.rows - 1):
        for j in range(0, grid.cols - 1, 3):
            x0, z0 = grid.sample_xz(i, j)
            pts += [(x0 + 0.5 * grid.dx, z0 - 0.5 * grid.dz),  # on the B-C diagonal
                    (x0 + 0.25 * grid.dx, z0 - 0.25 * grid.dz),  # on the A-D diagonal
                    (x0 + 0.5 * grid.dx, z0), (x0, z0 - 0.5 * grid.dz)]
    tiny = 0.5e-9
    for x, z in [(b["min_x"], b["max_z"]), (b["max_x"], b["max_z"]), (b["min_x"], b["min_z"]),
                 (b["max_x"], b["min_z"])]:
        pts += [(x, z), (x + tiny * grid.dx * (1 if x == b["max_x"] else -1), z),
                (x, z + tiny * grid.dz * (1 if z == b["max_z"] else -1))]
    pts += [(b["max_x"] + 1e-6 * grid.dx, 0.0), (b["min_x"] - 1e-6 * grid.dx, 0.0),
            (0.0, b["max_z"] + 1e-6 * grid.dz), (0.0, b["min_z"] - 1e-6 * grid.dz),
            (b["max_x"] + 10 * grid.dx, 0.0), (1e308, 0.0), (0.0, -1e308), (1e300, 1e300)]
    return pts


# --------------------------------------------------------------------------
# Comparing heights

# The oracle performs the same IEEE double operations in the same order as the
# seed's formula, and the server is built without FMA contraction (no -march):
# heights must be bit-for-bit equal. Set TERRAIN_TEST_TOLERANCE=1e-9 to accept
# a relative/absolute difference of that size instead (e.g. for an FMA build).
TOLERANCE = float(os.environ.get("TERRAIN_TEST_TOLERANCE", "0"))


def same_height(got, want) -> bool:
    if want is None:
        return got is None or (isinstance(got, float) and got != got)
    if got is None or got != got:
        return False
    if TOLERANCE == 0:
        return got == want
    return abs(got - want) <= TOLERANCE * max(1.0, abs(want))


def pack_points(points) -> bytes:
    flat = [v for p in points for v in p]
    return struct.pack("<%dd" % len(flat), *flat)


def unpack_heights(body: bytes):
    assert len(body) % 8 == 0, len(body)
    return list(struct.unpack("<%dd" % (len(body) // 8), body))


# --------------------------------------------------------------------------
# The server process

# The server closes a keep-alive connection after 5 s idle (http_server.h keep_alive_timeout_s),
# and a session-wide fixture can sit idle that long while other tests run.
MAX_IDLE_REUSE_S = 2.0


class KeepAliveSession(requests.Session):
    """A requests.Session that opens a new connection instead of reusing one idle for longer
    than MAX_IDLE_REUSE_S.

    A request sent on a keep-alive connection just as the server closes it for idleness meets a
    closed socket ("Remote end closed connection without response"). Every HTTP client has this
    race with every server's idle timeout; our Python client re-sends in that case, requests
    does not (its default is no retries). Retrying would also hide a server that drops a request,
    so these tests avoid the race instead of retrying.
    """

    def __init__(self) -> None:
        super().__init__()
        self._last_used = time.monotonic()

    def request(self, *args, **kwargs):
        if time.monotonic() - self._last_used > MAX_IDLE_REUSE_S:
            self.close()  # drops the pooled connections; the session stays usable
        try:
            return super().request(*args, **kwargs)
        finally:
            self._last_used = time.monotonic()



class ServerStartError(RuntimeError):
    pass


class Server:
    """One terrain-server on 127.0.0.1 with --port 0; stderr goes to a file."""

    def __init__(self, args, start_timeout=30.0, cwd=None, env=None):
        self.args = [server_binary(), "--host", "127.0.0.1", "--port", "0", *map(str, args)]
        self.stderr_file = tempfile.NamedTemporaryFile(prefix="terrain-server-", suffix=".log", delete=False)
        self.proc = subprocess.Popen(self.args, stdout=subprocess.PIPE, stderr=self.stderr_file,
                                     stdin=subprocess.DEVNULL, cwd=cwd,
                                     env=None if env is None else {**os.environ, **env})
        try:
            line = self._first_line(start_timeout)
        except Exception:
            self.stop()
            raise
        prefix = "listening on http://"
        if not line.startswith(prefix):
            self.stop()
            raise ServerStartError(f"unexpected first line {line!r}; stderr: {self.stderr()}")
        self.hostport = line[len(prefix):].strip()
        self.host, port = self.hostport.rsplit(":", 1)
        self.port = int(port)
        self.url = f"http://{self.hostport}"

    def _first_line(self, timeout):
        fd = self.proc.stdout.fileno()
        buf = b""
        deadline = time.monotonic() + timeout
        while b"\n" not in buf:
            left = deadline - time.monotonic()
            if left <= 0:
                raise ServerStartError(f"no 'listening on' line within {timeout}s; stderr: {self.stderr()}")
            ready, _, _ = select.select([fd], [], [], min(left, 0.5))
            if ready:
                chunk = os.read(fd, 4096)
                if not chunk:
                    self.proc.wait(timeout=5)
                    raise ServerStartError(
                        f"server exited ({self.proc.returncode}) before listening; stderr: {self.stderr()}")
                buf += chunk
        return buf.split(b"\n", 1)[0].decode()

    def stderr(self) -> str:
        try:
            with open(self.stderr_file.name, "rb") as f:
                return f.read()[-4000:].decode(errors="replace")
        except OSError:
            return ""

    def send_signal(self, sig):
        self.proc.send_signal(sig)

    def wait(self, timeout):
        return self.proc.wait(timeout=timeout)

    def stop(self, sig=signal.SIGTERM, timeout=10.0):
        """Stops the server (SIGTERM, then SIGKILL after timeout); returns its exit status."""
        if self.proc.poll() is None:
            try:
                self.proc.send_signal(sig)
                self.proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=10)
        if self.proc.stdout:
            self.proc.stdout.close()
        self.stderr_file.close()
        return self.proc.returncode

    def cleanup(self):
        self.stop()
        try:
            os.unlink(self.stderr_file.name)
        except OSError:
            pass


def metric_value(server, name: str) -> float:
    """One unlabelled sample (a line "NAME VALUE") of the server's /metrics, read on a new
    connection: a gauge of requests in progress counts this request itself."""
    text = requests.get(server.url + "/metrics", timeout=(5, 10), headers={"Connection": "close"}).text
    for line in text.splitlines():
        if line.startswith(name + " "):
            return float(line.split()[-1])
    raise AssertionError(f"no metric {name} in /metrics")


def wait_for_metric(server, name: str, ok, within: float = 20.0, every: float = 0.02) -> float:
    """Polls metric `name` until ok(value) holds; returns that value, or fails after `within`
    seconds with the last value seen. A state to poll for, instead of a sleep that assumes it."""
    deadline = time.monotonic() + within
    while True:
        value = metric_value(server, name)
        if ok(value):
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"{name} is still {value} after {within} s")
        time.sleep(every)


def run_cli(args, timeout=30.0, cwd=None):
    """Runs terrain-server to completion (for flag and manifest errors)."""
    return subprocess.run([server_binary(), *map(str, args)], capture_output=True, text=True, timeout=timeout,
                          stdin=subprocess.DEVNULL, cwd=cwd)


# --------------------------------------------------------------------------
# Geometry oracles (place, profile, raycast): the rendered faces of a Grid,
# written from the seed's cell/triangle rule, independent of the server.


def _cell_of(grid: Grid, x: float, z: float):
    """(row, col, s, t) of the cell the seed's rule puts (x, z) in, or None outside."""
    return grid.locate(x, z)


def cell_uses_bc(grid: Grid, row: int, col: int) -> bool:
    return grid._uses_bc(row, col)


def vertex(grid: Grid, i: int, j: int):
    """World position (x, y, z) of sample (i, j), or None for no data."""
    h = grid.value(i, j)
    if h is None:
        return None
    x, z = grid.sample_xz(i, j)
    return (x, h, z)


def cell_faces(grid: Grid, row: int, col: int):
    """The two triangles of a cell as (first, second), each 3 world vertices or None (a hole).
    The first is ABC (bc) or ABD (ad): it owns the diagonal."""
    if grid.tile_size and grid.holes:
        step = grid.tile_size - 1
        if (row // step, col // step) in grid.holes:
            return None, None
    A, B = vertex(grid, row, col), vertex(grid, row, col + 1)
    C, D = vertex(grid, row + 1, col), vertex(grid, row + 1, col + 1)
    if cell_uses_bc(grid, row, col):
        tris = [(A, B, C), (D, C, B)]
    else:
        tris = [(A, B, D), (A, D, C)]
    return tuple(None if any(v is None for v in t) else t for t in tris)


def face_at(grid: Grid, x: float, z: float):
    """The rendered triangle (3 world vertices) whose height the seed's rule gives at (x, z), or None."""
    f = grid.face(x, z)
    if f is None:
        return None
    row, col, _, _, _, upper = f
    first, second = cell_faces(grid, row, col)
    return first if upper else second


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def triangle_normal(tri):
    """Unit normal of a world triangle, oriented so that ny > 0."""
    n = _cross(_sub(tri[1], tri[0]), _sub(tri[2], tri[0]))
    if n[1] < 0:
        n = (-n[0], -n[1], -n[2])
    length = math.sqrt(_dot(n, n))
    return (n[0] / length, n[1] / length, n[2] / length)


def face_normal(grid: Grid, x: float, z: float):
    tri = face_at(grid, x, z)
    return None if tri is None else triangle_normal(tri)


def face_gradient(tri) -> float:
    """|grad h| of the plane of a triangle (rise per horizontal unit)."""
    n = triangle_normal(tri)
    return math.hypot(n[0], n[2]) / n[1]


def all_faces(grid: Grid):
    """Every rendered triangle of the grid that has data, as 3 world vertices."""
    out = []
    for row in range(grid.rows - 1):
        for col in range(grid.cols - 1):
            out += [t for t in cell_faces(grid, row, col) if t is not None]
    return out


def quat_rotate(q, v):
    """Rotates vector v by the unit quaternion q = (x, y, z, w): q v q*."""
    qx, qy, qz, qw = q
    u = (qx, qy, qz)
    uv = _cross(u, v)
    uuv = _cross(u, uv)
    return (v[0] + 2 * (qw * uv[0] + uuv[0]), v[1] + 2 * (qw * uv[1] + uuv[1]), v[2] + 2 * (qw * uv[2] + uuv[2]))


def ray_triangle(origin, direction, tri):
    """Two-sided Moller-Trumbore: the ray parameter t >= 0 of the hit, or None."""
    e1, e2 = _sub(tri[1], tri[0]), _sub(tri[2], tri[0])
    p = _cross(direction, e2)
    det = _dot(e1, p)
    if det == 0:
        return None
    inv = 1.0 / det
    s = _sub(origin, tri[0])
    u = _dot(s, p) * inv
    if u < 0 or u > 1:
        return None
    q = _cross(s, e1)
    v = _dot(direction, q) * inv
    if v < 0 or u + v > 1:
        return None
    t = _dot(e2, q) * inv
    return t if t >= 0 else None


def brute_raycast(faces, origin, direction, max_distance=math.inf):
    """First hit over every triangle: (distance in world units, position, face) or None."""
    length = math.sqrt(_dot(direction, direction))
    best = None
    for tri in faces:
        t = ray_triangle(origin, direction, tri)
        if t is not None and t * length <= max_distance and (best is None or t < best[0]):
            best = (t, tri)
    if best is None:
        return None
    t, tri = best
    pos = tuple(origin[k] + t * direction[k] for k in range(3))
    return t * length, pos, tri


def path_point_at(path, distance: float):
    """The point at `distance` along a polyline of (x, z) vertices."""
    walked = 0.0
    for k, ((x0, z0), (x1, z1)) in enumerate(zip(path, path[1:])):
        seg = math.hypot(x1 - x0, z1 - z0)
        if distance <= walked + seg or k == len(path) - 2:
            u = 0.0 if seg == 0 else min(max((distance - walked) / seg, 0.0), 1.0)
            return x0 + u * (x1 - x0), z0 + u * (z1 - z0)
        walked += seg
    return tuple(path[-1])


def gaussian_hill_grid(name, rows, cols, peak, sigma, spacing=1.0, cutoff=1e-3, **kw) -> Grid:
    """A smooth f32 terrain: one hill of height `peak` at the centre on flat ground at 0
    (exactly 0 where the hill is below cutoff * peak)."""
    raw = []
    for i in range(rows):
        for j in range(cols):
            x = (j - 0.5 * (cols - 1)) * spacing
            z = (0.5 * (rows - 1) - i) * spacing
            v = peak * math.exp(-(x * x + z * z) / (2 * sigma * sigma))
            raw.append(f32(v) if v >= cutoff * peak else 0.0)
    return Grid(name=name, rows=rows, cols=cols, raw=raw, raw_type="f32le", dx=spacing, dz=spacing, **kw)
