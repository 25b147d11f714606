"""docker/nginx/nginx.conf in front of three terrain-server replicas, on loopback.

No Docker engine runs on the project's machines, so this test runs the parts of the compose
setup that do not need one: Debian's nginx (installed here if it is missing) with the real
docker/nginx/nginx.conf, in front of three real terrain-server processes serving data/.

- nginx runs in the foreground as the user running the test, with a temp prefix (-p). Its -c
  is a symlink, in the temp dir, to docker/nginx/nginx.conf: nginx resolves `include` against
  the directory of the -c path, so the config read is the repository's file, byte for byte,
  while the two files it includes (upstream.conf: the replicas; listen.conf: the port) are the
  ones this test writes next to the symlink.
- Checked: requests spread over the three replicas (each replica's own /metrics); one replica
  SIGKILLed while 8 threads send single GETs and POST batches (JSON and binary) through nginx
  loses no request and every answer is the right one, except an answer the replica was killed
  in the middle of writing (nginx has passed its header on and cannot retry it: allowed only
  in the second after the kill); the replica restarted on the same port gets traffic again.

Every wait is bounded; every process started here is stopped at the end (ctest TIMEOUT 240).
"""
from __future__ import annotations

import json
import os
import random
import re
import select
import shutil
import signal
import struct
import subprocess
import tempfile
import threading
import time
from pathlib import Path

import pytest
import requests

REPO = Path(__file__).resolve().parents[2]
NGINX_CONF = REPO / "docker" / "nginx" / "nginx.conf"
DATA = REPO / "data"
SBIN_PATH = os.environ.get("PATH", "") + ":/usr/sbin:/sbin:/usr/local/sbin"

REPLICAS = 3
LOAD_THREADS = 8
LOAD_SECONDS = 9.0      # the kill happens at 2.5 s, the restart at 5 s
KILL_AT = 2.5
RESTART_AT = 5.0
TERRAIN = "demo"
# Terrain demo (data/README.md): x in [-14304, 14304], z in [-14800, 14800].
BOUNDS = (-14300.0, 14300.0, -14790.0, 14790.0)
HEIGHT_ROUTES = ("/v1/terrains/{name}/height", "/v1/terrains/{name}/heights")


# ---------------------------------------------------------------------------- nginx install

def nginx_binary() -> str | None:
    return shutil.which("nginx", path=SBIN_PATH)


def ensure_nginx() -> str:
    """Debian's nginx, installed with apt-get if it is missing (idempotent: a no-op when there)."""
    found = nginx_binary()
    if found:
        return found
    if os.geteuid() == 0:
        prefix = []
    elif shutil.which("sudo"):
        prefix = ["sudo", "-n"]
    else:
        pytest.fail("nginx is not installed and this user can neither apt-get (not root) nor sudo")
    # sudo resets the environment, so DEBIAN_FRONTEND goes through env(1).
    prefix += ["env", "DEBIAN_FRONTEND=noninteractive"]
    env = None
    had_pid = Path("/run/nginx.pid").exists()
    install = prefix + ["apt-get", "install", "-y", "-qq", "--no-install-recommends", "nginx"]
    if subprocess.run(install, env=env, timeout=150).returncode != 0:
        subprocess.run(prefix + ["apt-get", "update", "-qq"], env=env, timeout=120, check=True)
        subprocess.run(install, env=env, timeout=150, check=True)
    # The package's postinst starts the system nginx (port 80) where policy-rc.d allows it;
    # that daemon is ours (this install started it): stop it, the test runs its own.
    found = nginx_binary()
    if found and not had_pid and Path("/run/nginx.pid").exists():
        subprocess.run(prefix + [found, "-s", "quit"], timeout=20)
    if not found:
        pytest.fail("apt-get install nginx succeeded but no nginx binary was found")
    return found


# ---------------------------------------------------------------------------- processes

def server_binary() -> str:
    path = os.path.abspath(os.environ.get("TERRAIN_SERVER") or str(REPO / "build" / "bin" / "terrain-server"))
    if not os.access(path, os.X_OK):
        pytest.fail(f"terrain-server binary not found at {path}; set TERRAIN_SERVER or build it")
    return path


def read_line(proc: subprocess.Popen, timeout: float) -> str:
    """The first line of proc's stdout, within timeout seconds."""
    deadline = time.monotonic() + timeout
    buf = b""
    fd = proc.stdout.fileno()
    while b"\n" not in buf:
        left = deadline - time.monotonic()
        if left <= 0 or proc.poll() is not None and not select.select([fd], [], [], 0)[0]:
            break
        ready, _, _ = select.select([fd], [], [], min(left, 0.2))
        if ready:
            chunk = os.read(fd, 4096)
            if not chunk:
                break
            buf += chunk
    return buf.decode(errors="replace").split("\n", 1)[0]


class Replica:
    def __init__(self, binary: str, log_dir: Path, index: int):
        self.binary = binary
        self.index = index
        self.log_path = log_dir / f"replica{index}.log"
        self.port = 0
        self.proc: subprocess.Popen | None = None
        self.starts = 0

    def start(self) -> None:
        """Starts it: the first time on a port outside the ephemeral range (see upstream_port), a
        new one if that is taken; after that on the same port again (nginx's upstream names it).
        A bind that fails (EADDRINUSE: "cannot listen") is retried until a deadline."""
        self.starts += 1
        log = open(self.log_path, "ab")
        first = self.port == 0
        deadline = time.monotonic() + 30
        try:
            while True:
                if first:
                    self.port = upstream_port()
                args = [self.binary, "--host", "127.0.0.1", "--port", str(self.port), "--threads", "128",
                        "--no-access-log", str(DATA)]
                log.flush()
                mark = self.log_path.stat().st_size
                self.proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=log, stdin=subprocess.DEVNULL)
                line = read_line(self.proc, 20)
                m = re.match(r"listening on http://127\.0\.0\.1:(\d+)$", line)
                if m and int(m.group(1)) == self.port:
                    return
                self.proc.kill()
                self.proc.wait(timeout=10)
                with open(self.log_path, "rb") as f:
                    f.seek(mark)
                    why = f.read().decode(errors="replace")
                if "cannot listen" not in why or time.monotonic() > deadline:
                    raise RuntimeError(f"replica {self.index} did not start on port {self.port}: {line!r} "
                                       f"{self.log_path.read_text(errors='replace')[-2000:]}")
                time.sleep(0.2)  # the port is busy: another one (first start) or the same one later
        finally:
            log.close()

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def kill(self) -> None:
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait(timeout=10)

    def stop(self) -> None:
        if self.proc and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=10)

    def height_requests(self) -> int:
        """Answered height requests (single and batch), from the replica's own /metrics."""
        text = requests.get(self.url + "/metrics", timeout=5).text
        total = 0
        for line in text.splitlines():
            m = re.match(r'terrain_http_requests_total\{route="([^"]+)",status="\d+"\} (\d+)', line)
            if m and m.group(1) in HEIGHT_ROUTES:
                total += int(m.group(2))
        return total


def upstream_port() -> int:
    """A random loopback port outside the kernel's ephemeral range (ip_local_port_range), not
    bound here: whoever gets it binds it, and retries with another on EADDRINUSE. Outside that
    range no outgoing connection (the load's, nginx's) and no --port 0 server can be given the
    port as its own, so a replica restarted on its port after a kill finds it free (a port in the
    range could meanwhile be the local end of a keep-alive connection for the rest of the test)."""
    try:
        lo, hi = map(int, Path("/proc/sys/net/ipv4/ip_local_port_range").read_text().split())
    except (OSError, ValueError):
        lo, hi = 32768, 60999
    ranges = [r for r in ((max(1024, lo - 12000), lo - 1), (hi + 1, min(65535, hi + 12000))) if r[1] - r[0] >= 1000]
    assert ranges, (lo, hi)
    a, b = random.choice(ranges)
    return random.randint(a, b)


class Group:
    """REPLICAS terrain-servers and one nginx in front of them, all in one temp dir."""

    def __init__(self):
        self.dir = Path(tempfile.mkdtemp(prefix="terrain-nginx-"))
        # nginx's workers run as nobody when the test runs as root: they must reach the temp dirs.
        self.dir.chmod(0o755)
        self.replicas = [Replica(server_binary(), self.dir, i) for i in range(REPLICAS)]
        self.nginx: subprocess.Popen | None = None
        self.nginx_log = self.dir / "nginx.log"
        self.port = 0

    def start(self, nginx: str) -> None:
        for r in self.replicas:
            r.start()
        (self.dir / "nginx.conf").symlink_to(NGINX_CONF)
        servers = "".join(f"    server 127.0.0.1:{r.port} max_fails=1 fail_timeout=2s;\n" for r in self.replicas)
        # The same block as docker/nginx/upstream.conf, with the replicas' loopback ports.
        compose_upstream = (NGINX_CONF.parent / "upstream.conf").read_text()
        block = re.search(r"upstream terrain \{.*?\n\}", compose_upstream, re.S).group(0)
        block = re.sub(r"\n\s*server terrain:8080[^\n]*\n", "\n" + servers, block)
        assert "127.0.0.1" in block and "terrain:8080" not in block, block
        (self.dir / "upstream.conf").write_text("# written by tests/docker/test_nginx_lb.py\n" + block + "\n")
        for attempt in range(5):
            self.port = upstream_port()
            (self.dir / "listen.conf").write_text(f"listen 127.0.0.1:{self.port};\n")
            self.nginx = subprocess.Popen(
                [nginx, "-p", str(self.dir), "-c", str(self.dir / "nginx.conf"), "-e", "stderr",
                 "-g", f"daemon off; master_process on; pid {self.dir / 'nginx.pid'};"],
                stdout=subprocess.DEVNULL, stderr=open(self.nginx_log, "ab"), stdin=subprocess.DEVNULL)
            if self.wait_nginx():
                return
            self.stop_nginx()
        raise RuntimeError("nginx did not start: " + self.nginx_log.read_text(errors="replace")[-3000:])

    def wait_nginx(self, timeout: float = 15) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.nginx.poll() is not None:
                return False
            try:
                if requests.get(self.url + "/nginx-healthz", timeout=2).status_code == 200:
                    return requests.get(self.url + "/healthz", timeout=5).status_code == 200
            except requests.RequestException:
                pass
            time.sleep(0.1)
        return False

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def stop_nginx(self) -> None:
        if self.nginx and self.nginx.poll() is None:
            self.nginx.send_signal(signal.SIGQUIT)   # graceful; the workers exit with the master
            try:
                self.nginx.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.nginx.kill()
                self.nginx.wait(timeout=10)

    def stop(self) -> None:
        self.stop_nginx()
        for r in self.replicas:
            r.stop()
        shutil.rmtree(self.dir, ignore_errors=True)


@pytest.fixture(scope="module")
def group():
    nginx = ensure_nginx()
    g = Group()
    try:
        g.start(nginx)
        yield g
    finally:
        g.stop()


# ---------------------------------------------------------------------------- requests

def random_points(rng: random.Random, n: int) -> list[list[float]]:
    x0, x1, z0, z1 = BOUNDS
    return [[round(rng.uniform(x0, x1), 3), round(rng.uniform(z0, z1), 3)] for _ in range(n)]


@pytest.fixture(scope="module")
def reference(group):
    """Points and their heights, asked of replica 0 directly (not through nginx)."""
    rng = random.Random(20261214)
    points = random_points(rng, 2000)
    r = requests.post(group.replicas[0].url + f"/v1/terrains/{TERRAIN}/heights",
                      json={"points": points}, timeout=30)
    assert r.status_code == 200, r.text
    heights = r.json()["heights"]
    assert len(heights) == len(points) and all(isinstance(h, (int, float)) for h in heights)
    return points, heights


def test_config_is_the_repositorys_file(group):
    """nginx runs docker/nginx/nginx.conf itself (a symlink, not a copy), and it passes nginx -t."""
    assert (group.dir / "nginx.conf").resolve() == NGINX_CONF.resolve()
    out = subprocess.run([nginx_binary(), "-t", "-p", str(group.dir), "-c", str(group.dir / "nginx.conf"),
                          "-e", "stderr", "-g", f"pid {group.dir / 'nginx-t.pid'};"],
                         capture_output=True, text=True, timeout=20)
    assert out.returncode == 0, out.stderr
    text = NGINX_CONF.read_text()
    for directive in ("proxy_next_upstream error timeout http_502 non_idempotent;",
                      "proxy_http_version 1.1;", 'proxy_set_header Connection "";',
                      "include upstream.conf;", "include listen.conf;"):
        assert directive in text, directive
    assert re.search(r"^\s*keepalive \d+;", (group.dir / "upstream.conf").read_text(), re.M)


def test_admin_routes_are_refused_through_nginx(group):
    """The replicas take /admin/reload from loopback callers without a token, and behind an nginx
    on the same host every caller is loopback: nginx answers 403 itself, in the API's error
    shape, and no replica sees the request."""
    for path in ("/admin/reload", "/admin/", "/admin/reload?x=1"):
        r = requests.post(group.url + path, timeout=10)
        assert r.status_code == 403, (path, r.status_code, r.text)
        assert r.headers["Content-Type"].startswith("application/json"), r.headers
        assert r.json()["error"]["code"] == "forbidden", r.text
    # A replica asked directly does reload (so the 403 above is nginx's, not the server's).
    direct = requests.post(group.replicas[0].url + "/admin/reload", timeout=30)
    assert direct.status_code == 200, direct.text


def test_nginx_errors_are_json(group):
    """A body past client_max_body_size (64m, the server's --max-body-mb) is refused by nginx
    itself, as JSON like the server's own 413."""
    body = b"\0" * (64 * 1024 * 1024 + 16)
    r = requests.post(group.url + f"/v1/terrains/{TERRAIN}/heights", data=body,
                      headers={"Content-Type": "application/octet-stream"}, timeout=60)
    assert r.status_code == 413, r.status_code
    assert r.headers["Content-Type"].startswith("application/json"), r.headers
    assert r.json()["error"]["code"] == "body_too_large", r.text


def test_requests_spread_over_replicas(group, reference):
    points, heights = reference
    before = [r.height_requests() for r in group.replicas]
    n = 300
    with requests.Session() as s:
        for i in range(n):
            if i % 3 == 2:
                batch = points[i:i + 50]
                r = s.post(group.url + f"/v1/terrains/{TERRAIN}/heights", json={"points": batch}, timeout=10)
                assert r.status_code == 200, r.text
                assert r.json()["heights"] == heights[i:i + 50]
            else:
                x, z = points[i]
                r = s.get(group.url + f"/v1/terrains/{TERRAIN}/height", params={"x": x, "z": z}, timeout=10)
                assert r.status_code == 200, r.text
                assert r.json()["height"] == heights[i]
    got = [r.height_requests() - b for r, b in zip(group.replicas, before)]
    print("requests per replica:", got)
    assert sum(got) == n, got          # nginx adds no requests of its own and loses none
    for g in got:
        assert g >= n // (2 * REPLICAS), got   # round robin: about n/3 each; at least half that


class Load:
    """LOAD_THREADS threads sending single GETs, JSON batches and binary batches through nginx."""

    def __init__(self, url: str, points, heights):
        self.url = url
        self.points = points
        self.heights = heights
        self.stop = threading.Event()
        self.lock = threading.Lock()
        self.ok = {"get": 0, "json": 0, "binary": 0}
        self.failures: list[str] = []
        # Answers cut short after their header had been passed on (monotonic time, what): the
        # one loss nginx cannot retry (docker/nginx/nginx.conf), allowed only at the kill.
        self.cut: list[tuple[float, str]] = []

    def fail(self, what: str) -> None:
        with self.lock:
            if len(self.failures) < 50:
                self.failures.append(what)
            else:
                self.failures.append("...")

    def worker(self, seed: int) -> None:
        rng = random.Random(seed)
        path = f"/v1/terrains/{TERRAIN}"
        deadline = time.monotonic() + LOAD_SECONDS + 30   # hard bound, whatever happens
        with requests.Session() as s:
            k = 0
            while not self.stop.is_set() and time.monotonic() < deadline:
                k += 1
                kind = "get" if k % 4 else ("json" if k % 8 else "binary")
                i = rng.randrange(len(self.points) - 200)
                try:
                    if kind == "get":
                        x, z = self.points[i]
                        r = s.get(self.url + path + "/height", params={"x": x, "z": z}, timeout=15)
                        good = r.status_code == 200 and r.json()["height"] == self.heights[i]
                    elif kind == "json":
                        r = s.post(self.url + path + "/heights", json={"points": self.points[i:i + 200]},
                                   timeout=15)
                        good = r.status_code == 200 and r.json()["heights"] == self.heights[i:i + 200]
                    else:
                        body = struct.pack("<400d", *[c for p in self.points[i:i + 200] for c in p])
                        r = s.post(self.url + path + "/heights", data=body, timeout=15,
                                   headers={"Content-Type": "application/octet-stream"})
                        good = (r.status_code == 200 and len(r.content) == 1600
                                and list(struct.unpack("<200d", r.content)) == self.heights[i:i + 200])
                    if good:
                        with self.lock:
                            self.ok[kind] += 1
                    else:
                        self.fail(f"{kind} point {i}: HTTP {r.status_code} {r.text[:200]!r}")
                except requests.exceptions.ChunkedEncodingError as e:
                    with self.lock:
                        self.cut.append((time.monotonic(), f"{kind} point {i}: {e}"))
                except Exception as e:   # noqa: BLE001 - every failure counts, whatever its kind
                    self.fail(f"{kind} point {i}: {type(e).__name__}: {e}")


def test_replica_killed_under_load_loses_no_request(group, reference):
    points, heights = reference
    victim = group.replicas[1]
    load = Load(group.url, points, heights)
    threads = [threading.Thread(target=load.worker, args=(1000 + t,), daemon=True) for t in range(LOAD_THREADS)]
    t0 = time.monotonic()
    for t in threads:
        t.start()
    killed_at_ok = restarted_at_ok = None
    try:
        time.sleep(KILL_AT)
        killed_at_ok = sum(load.ok.values())
        killed_at = time.monotonic()
        victim.kill()
        time.sleep(max(0.0, RESTART_AT - (time.monotonic() - t0)))
        victim.start()      # same port again
        restarted_at_ok = sum(load.ok.values())
        time.sleep(max(0.0, LOAD_SECONDS - (time.monotonic() - t0)))
    finally:
        load.stop.set()
        for t in threads:
            t.join(timeout=40)
    assert not any(t.is_alive() for t in threads), "load threads did not stop"
    total = sum(load.ok.values())
    after_restart = victim.height_requests()   # the new process counts from zero
    nginx_log = group.nginx_log.read_text(errors="replace")
    victim_lines = [l for l in nginx_log.splitlines() if f'upstream: "http://127.0.0.1:{victim.port}' in l]
    retried = len(victim_lines)
    for line in victim_lines[:6]:
        print("nginx:", re.sub(r"^\S+ \S+ ", "", line)[:220])
    print(f"load: {load.ok} ok in {LOAD_SECONDS:.0f} s, {len(load.failures)} failed; "
          f"ok before kill {killed_at_ok}, before restart {restarted_at_ok}; "
          f"restarted replica answered {after_restart} height requests; "
          f"nginx logged {retried} failed attempts on the killed replica")
    assert load.failures == [], "\n".join(load.failures[:20])
    # A replica SIGKILLed between writing an answer's header and its body cuts that answer short
    # (seen in 1 of about 17 runs, under ASan); nginx has passed the header on and cannot retry.
    # So cut answers are allowed only in the second after the kill, and at most one a thread.
    print(f"answers cut short: {len(load.cut)}", [what for _, what in load.cut][:3])
    assert all(killed_at <= at <= killed_at + 1.0 for at, _ in load.cut), load.cut
    assert len(load.cut) <= LOAD_THREADS, load.cut
    assert min(load.ok.values()) > 0 and total >= 200, load.ok     # the load really ran
    assert restarted_at_ok - killed_at_ok > 0, "no request succeeded while the replica was down"
    assert retried > 0, "nginx never saw the killed replica fail: the kill was not under load"
    assert after_restart > 0, "the restarted replica got no traffic during the load"


def test_restarted_replica_is_used_again(group, reference):
    points, heights = reference
    before = [r.height_requests() for r in group.replicas]
    n = 300
    with requests.Session() as s:
        for i in range(n):
            x, z = points[i]
            r = s.get(group.url + f"/v1/terrains/{TERRAIN}/height", params={"x": x, "z": z}, timeout=10)
            assert r.status_code == 200 and r.json()["height"] == heights[i], r.text
    got = [r.height_requests() - b for r, b in zip(group.replicas, before)]
    print("requests per replica after the restart:", got)
    assert sum(got) == n, got
    for g in got:
        assert g >= n // (2 * REPLICAS), got
