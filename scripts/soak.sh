#!/usr/bin/env bash
# Soak: the server on the sample terrains at full load for SECONDS (default
# 180), with its resident memory sampled every 2 s. Two load clients at once
# (terrain-client bench, the project's own), 64 connections in all, as many
# as the server's default workers (each keep-alive connection holds one):
#   - 48 keep-alive connections on `demo`: single-point GETs and, 10% of the
#     time, binary batches of 100 points;
#   - 16 connections on `jacksboro` by lat/lon: GETs and JSON batches (25%).
# Fails if any request failed or the resident memory at the end exceeds the
# memory after the warm-up (the first 10% of the run) by more than 8 MiB.
# Usage: scripts/soak.sh [SECONDS]   (env: SOAK_SERVER_ARGS extra server flags,
#        SOAK_OUT a folder for the samples and the bench JSON, TERRAIN_BIN the
#        folder of the binaries, default build/bin)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-180}
bin=${TERRAIN_BIN:-build/bin}
out=${SOAK_OUT:-$(mktemp -d /tmp/soak.XXXXXX)}
mkdir -p "$out"
[[ -x $bin/terrain-server && -x $bin/terrain-client ]] || ./scripts/build.sh

# shellcheck disable=SC2086
"$bin/terrain-server" --port 0 --no-access-log ${SOAK_SERVER_ARGS:-} >"$out/server.out" 2>"$out/server.err" &
server_pid=$!
trap 'kill $server_pid 2>/dev/null || true' EXIT
for _ in $(seq 100); do
  grep -q "listening on" "$out/server.out" 2>/dev/null && break
  sleep 0.1
done
url=$(sed -n 's/^listening on //p' "$out/server.out")
[[ -n $url ]] || { echo "soak.sh: server did not start: $(cat "$out/server.err")" >&2; exit 1; }

rss_kib() { awk '/^VmRSS:/ {print $2}' "/proc/$server_pid/status"; }
(
  start=$SECONDS
  while kill -0 "$server_pid" 2>/dev/null; do
    echo "$((SECONDS - start)) $(rss_kib)"
    sleep 2
  done
) >"$out/rss.txt" &
sampler_pid=$!

"$bin/terrain-client" --server "$url" --terrain demo bench --duration "$seconds" --connections 48 \
  --batch-ratio 0.1 --points 100 --json --quiet >"$out/demo.json" &
demo_pid=$!
"$bin/terrain-client" --server "$url" --terrain jacksboro bench --duration "$seconds" --connections 16 \
  --lat-lon --batch-ratio 0.25 --points 50 --json --quiet --threads 1 >"$out/jacksboro.json" &
geo_pid=$!
status=0
wait $demo_pid || status=1
wait $geo_pid || status=1
sleep 2  # one more sample after the load
kill $sampler_pid 2>/dev/null || true
alive=yes
kill -0 "$server_pid" 2>/dev/null || alive=no

python3 - "$out" "$seconds" "$alive" "$status" <<'EOF'
import json, sys
out, seconds, alive, status = sys.argv[1], float(sys.argv[2]), sys.argv[3], int(sys.argv[4])
samples = [tuple(map(int, line.split())) for line in open(f"{out}/rss.txt") if len(line.split()) == 2]
runs = {name: json.load(open(f"{out}/{name}.json")) for name in ("demo", "jacksboro")}
requests = sum(r["requests"] for r in runs.values())
errors = sum(r["errors"] for r in runs.values())
warm = [kib for t, kib in samples if t >= 0.1 * seconds]
warm_kib, end_kib, max_kib = warm[0], samples[-1][1], max(k for _, k in samples)
growth = end_kib - warm_kib
for name, r in runs.items():
    print(f"{name}: {r['requests']} requests in {r['seconds']:.0f} s ({r['requests_per_s']:.0f}/s), "
          f"{r['errors']} errors {r['errors_by_status'] or ''}, p99 {r['latency_ms']['p99']:.2f} ms")
print(f"resident memory: start {samples[0][1]} KiB, after warm-up {warm_kib} KiB, end {end_kib} KiB, "
      f"max {max_kib} KiB ({growth:+d} KiB after warm-up); {len(samples)} samples in {out}/rss.txt")
ok = errors == 0 and status == 0 and alive == "yes" and growth <= 8192
print(f"soak {'passed' if ok else 'FAILED'}: {requests} requests, {errors} errors, server "
      f"{'alive' if alive == 'yes' else 'DEAD'}")
sys.exit(0 if ok else 1)
EOF
