#!/usr/bin/env python3
"""Static checks of docker/ that need no Docker engine and no cluster.

    python3 docker/validate.py [path/to/terrain-server]

Needs PyYAML (the test venv has it: ctest docker_validate; or Debian's python3-yaml). Checks
that every manifest parses and that the files agree with each other and with the server: ports,
probe paths, labels and selectors, the HPA target and the disruption budget, the non-root uid,
the compose mounts, the nginx includes and its worker/keep-alive sizing against --threads, the
viewer in the image; then starts the real binary with the flags the Dockerfile / compose /
Deployment give it (on a free loopback port) and asks it the probe paths, with the
HEALTHCHECK's own curl command line, and the viewer.
"""
from __future__ import annotations

import json
import os
import re
import shlex
import subprocess
import sys
import time
from pathlib import Path

import yaml

DOCKER = Path(__file__).resolve().parent
REPO = DOCKER.parent
failures: list[str] = []


def check(cond: bool, what: str) -> None:
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def load_all(path: Path) -> list[dict]:
    docs = [d for d in yaml.safe_load_all(path.read_text()) if d is not None]
    check(bool(docs), f"{path.relative_to(REPO)} parses as YAML ({len(docs)} document(s))")
    return docs


# ---------------------------------------------------------------------------- Dockerfile
dockerfile = (DOCKER / "Dockerfile").read_text()
stages = re.findall(r"^FROM (\S+) AS (\w+)", dockerfile, re.M)
check(stages == [("debian:bookworm", "build"), ("debian:bookworm-slim", "runtime")],
      f"Dockerfile stages: {stages}")
check("COPY scripts/install-deps.sh" in dockerfile and "RUN /tmp/install-deps.sh" in dockerfile,
      "build stage installs with scripts/install-deps.sh")
check("--target terrain-server" in dockerfile, "build stage builds terrain-server only")
user = re.findall(r"^USER (\d+)(?::(\d+))?", dockerfile, re.M)
check(bool(user) and user[-1][0] != "0", f"runtime USER is a numeric non-root uid: {user}")
uid = int(user[-1][0]) if user else -1
expose = re.findall(r"^EXPOSE (\d+)", dockerfile, re.M)
check(expose == ["8080"], f"EXPOSE {expose}")
entry = json.loads(re.search(r"^ENTRYPOINT (\[.*\])", dockerfile, re.M).group(1))
cmd = json.loads(re.search(r"^CMD (\[.*\])", dockerfile, re.M).group(1))
check(entry == ["terrain-server", "--host", "0.0.0.0", "--port", "8080"] and cmd == ["/data"],
      f"ENTRYPOINT {entry} CMD {cmd}")
hc = re.search(r"^HEALTHCHECK .*?CMD (\[.*?\])", dockerfile, re.M | re.S)
hc_cmd = json.loads(hc.group(1)) if hc else []
check(bool(hc_cmd) and hc_cmd[0] == "curl" and hc_cmd[-1].endswith(":8080/healthz"),
      f"HEALTHCHECK {hc_cmd}")
check(re.search(r"^\s+curl \\$", dockerfile, re.M) is not None, "curl is installed in the runtime stage")
web_dir = re.search(r"^ENV TERRAIN_WEB_DIR=(\S+)", dockerfile, re.M)
check(web_dir is not None and re.search(rf"^COPY web/dist/ {re.escape(web_dir.group(1))}/?$", dockerfile, re.M) is not None,
      "the runtime stage copies the viewer (web/dist) to $TERRAIN_WEB_DIR")
# Every COPY source of the build context exists and is let through by .dockerignore.
ignore = (REPO / ".dockerignore").read_text().split()
allowed = [p[1:].rstrip("/") for p in ignore if p.startswith("!")]
for src in re.findall(r"^COPY (?!--from)(\S+) ", dockerfile, re.M):
    s = src.rstrip("/")
    check((REPO / s).exists() and any(s == a or s.startswith(a + "/") for a in allowed),
          f"COPY {src}: exists and is in the .dockerignore allow list")

# ---------------------------------------------------------------------------- compose
compose = load_all(DOCKER / "docker-compose.yml")[0]
svc = compose["services"]
terrain, nginx = svc["terrain"], svc["nginx"]
check(terrain["deploy"]["replicas"] >= 2, f"terrain replicas: {terrain['deploy']['replicas']}")
vols = {v["target"]: v for v in terrain["volumes"]}
check(vols.get("/data", {}).get("read_only") is True and (DOCKER / vols["/data"]["source"]).resolve() == REPO / "data",
      "compose mounts data/ read-only at /data")
check(terrain["build"]["dockerfile"] == "docker/Dockerfile" and (DOCKER / terrain["build"]["context"]).resolve() == REPO,
      "compose builds docker/Dockerfile from the repository root")
check("ports" not in terrain and terrain["expose"] == ["8080"], "replicas are reachable only through nginx")
nvols = {v["target"]: v for v in nginx["volumes"]}
conf_dir = nvols.get("/etc/nginx/terrain", {})
check(conf_dir.get("read_only") is True and (DOCKER / conf_dir["source"]).resolve() == DOCKER / "nginx",
      "compose mounts docker/nginx/ read-only at /etc/nginx/terrain")
ncmd = nginx["command"]
check(ncmd[ncmd.index("-c") + 1] == "/etc/nginx/terrain/nginx.conf", "nginx runs -c /etc/nginx/terrain/nginx.conf")
check(nginx["depends_on"]["terrain"]["condition"] == "service_healthy", "nginx waits for healthy replicas")

# ---------------------------------------------------------------------------- nginx
conf = (DOCKER / "nginx" / "nginx.conf").read_text()
for inc in re.findall(r"^\s*include (\S+);", conf, re.M):
    check((DOCKER / "nginx" / inc).exists(), f"nginx.conf includes {inc}: present beside it for compose")
upstream = (DOCKER / "nginx" / "upstream.conf").read_text()
check(re.search(r"server terrain:8080\b", upstream) is not None, "upstream.conf points at the compose service terrain:8080")
check("listen 80;" in (DOCKER / "nginx" / "listen.conf").read_text() and "8080:80" in nginx["ports"],
      "nginx listens on 80, published as 8080")
check(not re.search(r"^\s*pid\s", conf, re.M), "nginx.conf sets no pid (given with -g)")
threads = int(terrain["command"][terrain["command"].index("--threads") + 1])
keepalive = int(re.search(r"keepalive (\d+);", upstream).group(1))
workers_m = re.search(r"^worker_processes (\d+);", conf, re.M)
check(workers_m is not None, "nginx.conf sets a fixed worker_processes (auto counts the host's cores, not the container's)")
workers = int(workers_m.group(1)) if workers_m else 0
# Each worker's idle keep-alive connections hold a replica thread each (all on one replica when
# the others are down), with room for 32 requests in flight beside them. nginx does not cap its
# busy connections to a replica (no max_conns: past it, open-source nginx answers 502 at once),
# so a burst of more concurrent requests still waits for threads.
check(threads >= workers * keepalive + 32,
      f"--threads {threads} >= {workers} nginx workers x upstream keepalive {keepalive} + 32 in flight")
check("http_503" not in conf, "nginx does not retry 503 (tile_unavailable is the same on every replica)")
check(re.search(r'location \^~ /admin/ \{\s*default_type "application/json; charset=utf-8";\s*return 403', conf) is not None,
      "nginx refuses /admin/ (the replicas trust loopback callers)")

# ---------------------------------------------------------------------------- Kubernetes
docs = {}
for name in ("deployment.yaml", "service.yaml", "hpa.yaml", "pdb.yaml"):
    for d in load_all(DOCKER / "k8s" / name):
        docs[d["kind"]] = d
dep, service, hpa = docs.get("Deployment"), docs.get("Service"), docs.get("HorizontalPodAutoscaler")
pdb = docs.get("PodDisruptionBudget")
check(dep is not None and service is not None and hpa is not None and pdb is not None,
      "Deployment, Service, HorizontalPodAutoscaler, PodDisruptionBudget present")
if None in (dep, service, hpa, pdb):
    sys.exit(f"\n{len(failures)} failed")
check("replicas" not in dep["spec"], "the Deployment leaves its replica count to the HPA (kubectl apply would reset it)")
check(dep["apiVersion"] == "apps/v1" and service["apiVersion"] == "v1" and hpa["apiVersion"] == "autoscaling/v2",
      "apiVersions apps/v1, v1, autoscaling/v2")
tmpl = dep["spec"]["template"]
labels = tmpl["metadata"]["labels"]
sel = dep["spec"]["selector"]["matchLabels"]
check(all(labels.get(k) == v for k, v in sel.items()), "Deployment selector matches its pod labels")
check(all(labels.get(k) == v for k, v in service["spec"]["selector"].items()), "Service selector matches the pods")
(container,) = tmpl["spec"]["containers"]
ports = {p["name"]: p["containerPort"] for p in container["ports"]}
check(ports.get("http") == 8080, f"container port http = 8080 (Dockerfile EXPOSE): {ports}")
check(service["spec"]["ports"][0]["targetPort"] in ("http", 8080), "Service targets the http port")
rp, lp = container["readinessProbe"]["httpGet"], container["livenessProbe"]["httpGet"]
check(rp["path"] == "/readyz" and rp["port"] == "http", f"readinessProbe {rp}")
check(lp["path"] == "/healthz" and lp["port"] == "http", f"livenessProbe {lp}")
res = container["resources"]
check({"cpu", "memory"} <= set(res["requests"]) and "memory" in res["limits"], f"resources {res}")
check(tmpl["spec"]["securityContext"]["runAsUser"] == uid and tmpl["spec"]["securityContext"]["runAsNonRoot"],
      f"runAsUser {tmpl['spec']['securityContext']['runAsUser']} = the image's USER {uid}")
tgt = hpa["spec"]["scaleTargetRef"]
check(tgt["kind"] == "Deployment" and tgt["name"] == dep["metadata"]["name"], f"HPA targets the Deployment: {tgt}")
check(hpa["spec"]["minReplicas"] <= hpa["spec"]["maxReplicas"], "HPA min <= max")
check(pdb["apiVersion"] == "policy/v1" and pdb["spec"]["minAvailable"] < hpa["spec"]["minReplicas"]
      and all(labels.get(k) == v for k, v in pdb["spec"]["selector"]["matchLabels"].items()),
      "the PodDisruptionBudget selects the pods and lets a drain evict one of the HPA's minimum")

# ---------------------------------------------------------------------------- the real binary
binary = Path(sys.argv[1] if len(sys.argv) > 1 else REPO / "build" / "bin" / "terrain-server")
if not os.access(binary, os.X_OK):
    check(False, f"terrain-server binary at {binary}")
else:
    # The compose flags, with the Dockerfile's ENTRYPOINT host/port swapped for loopback/free.
    flags = [a for a in terrain["command"] if a != "/data"]
    # The image's ENV, on this tree.
    env = dict(os.environ, TERRAIN_DATA_DIR=str(REPO / "data"), TERRAIN_WEB_DIR=str(REPO / "web" / "dist"))
    proc = subprocess.Popen([str(binary), "--host", "127.0.0.1", "--port", "0", *flags], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        line = proc.stdout.readline().strip()
        m = re.match(r"listening on http://127\.0\.0\.1:(\d+)$", line)
        check(m is not None, f"server starts with the compose flags {flags} and TERRAIN_DATA_DIR: {line!r}")
        if m:
            port = m.group(1)
            health = [a.replace("127.0.0.1:8080", "127.0.0.1:" + port) for a in hc_cmd]
            r = subprocess.run(health, timeout=10)
            check(r.returncode == 0, f"the HEALTHCHECK command succeeds: {shlex.join(health)}")
            r = subprocess.run(["curl", "-fsS", "--max-time", "2", f"http://127.0.0.1:{port}/"],
                               capture_output=True, text=True, timeout=10)
            check(r.returncode == 0 and "<html" in r.stdout.lower(), "the viewer answers at / from $TERRAIN_WEB_DIR")
            for path in (rp["path"], lp["path"]):
                r = subprocess.run(["curl", "-fsS", "--max-time", "2", f"http://127.0.0.1:{port}{path}"],
                                   capture_output=True, text=True, timeout=10)
                check(r.returncode == 0, f"probe {path}: {r.stdout.strip()}")
    finally:
        proc.terminate()
        check(proc.wait(timeout=15) == 0, "SIGTERM stops it with status 0")

print(f"\n{len(failures)} failed" if failures else "\nall checks passed")
sys.exit(1 if failures else 0)
