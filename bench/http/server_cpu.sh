#!/usr/bin/env bash
# The server's own CPU time a point, for terrain-server and the baseline (the
# HTTP library answering the same bytes without parsing), JSON and binary
# batches: user + system time of the server process (/proc/PID/stat) over a
# batch-load run, divided by the points it served. On one machine the client
# takes its share of the cores too, so points/s alone hides how much of the
# machine the server needs; this says it, and from it the link speed that one
# server core fills (bytes a point from batch-load's MB/s).
#
#   bench/http/server_cpu.sh            # ROUNDS=3 DURATION=5 SIZES="1000 100000 1000000"
#
# Environment: ROUNDS, DURATION (s a run), SIZES, FORMATS="json binary",
# BUILD=build (terrain-server, baseline-server and batch-load in $BUILD/bin).
# Both servers serve data/ (terrain "demo") on 127.0.0.1, free ports, 64
# workers, no access log. The baseline answers, for each body, a cached body
# of the size ours answered (batch-load --probe-port), as in run.sh.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BIN=$ROOT/${BUILD:-build}/bin
ROUNDS=${ROUNDS:-3}
DURATION=${DURATION:-5}
SIZES=${SIZES:-"1000 100000 1000000"}
FORMATS=${FORMATS:-"json binary"}
BOUNDS="-14304,14304,-14800,14800"
OUT=$(mktemp -d /tmp/terrain-server-cpu.XXXXXX)
PIDS=()
trap 'for p in "${PIDS[@]}"; do kill -TERM "$p" 2>/dev/null || true; done' EXIT

# shellcheck source=start_server.sh
. "$ROOT/bench/http/start_server.sh"
start_server "$OUT" ours "$BIN/terrain-server" --port 0 --threads 64 --no-access-log "$ROOT/data"; OURS=$PORT; OURS_PID=$PID
start_server "$OUT" baseline "$BIN/baseline-server" --port 0 --threads 64; BASE=$PORT; BASE_PID=$PID
ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }  # utime + stime, in clock ticks
echo "ours pid $OURS_PID, baseline pid $BASE_PID; $(nproc) cores; $(uptime | sed 's/.*load average/load average/')"

for round in $(seq "$ROUNDS"); do
  for n in $SIZES; do
    c=2; [ "$n" -le 1000 ] && c=4
    for f in $FORMATS; do
      for who in ours baseline; do
        if [ "$who" = ours ]; then port=$OURS pid=$OURS_PID probe=(); else port=$BASE pid=$BASE_PID probe=(--probe-port "$OURS"); fi
        before=$(ticks "$pid")
        line=$("$BIN/batch-load" --port "$port" --format "$f" --points "$n" --connections "$c" --duration "$DURATION" \
          --seed "$round" --bounds "$BOUNDS" "${probe[@]}" 2>/dev/null | tail -1)
        after=$(ticks "$pid")
        echo "who=$who $line server_ticks=$((after - before))" | tee -a "$OUT/results.txt" >/dev/null
      done
    done
  done
done

python3 - "$OUT/results.txt" "$(getconf CLK_TCK)" <<'EOF'
import statistics, sys
hz = float(sys.argv[2])
rows = {}
for line in open(sys.argv[1]):
    kv = dict(part.split("=", 1) for part in line.split() if "=" in part)
    points = float(kv["requests"]) * float(kv["points"])
    if points == 0 or kv["errors"] != "0":
        continue
    ns = float(kv["server_ticks"]) / hz * 1e9 / points
    seconds = float(kv["seconds"])
    in_bytes = float(kv["req_mb_per_s"]) * 1e6 * seconds / points
    out_bytes = float(kv["resp_mb_per_s"]) * 1e6 * seconds / points
    rows.setdefault((kv["format"], int(kv["points"]), kv["who"]), []).append((ns, in_bytes, out_bytes))
print("| points | format | server | server CPU a point (ns), runs | median | bytes in / out a point | "
      "points/s a server core | Gbit/s in a server core |")
print("| ---: | --- | --- | --- | ---: | ---: | ---: | ---: |")
for (fmt, n, who), runs in sorted(rows.items(), key=lambda kv: (kv[0][1], kv[0][0], kv[0][2] != "ours")):
    ns = statistics.median(r[0] for r in runs)
    b_in = statistics.median(r[1] for r in runs)
    b_out = statistics.median(r[2] for r in runs)
    per_core = 1e9 / ns
    print(f"| {n:,} | {fmt} | {who} | {' '.join(f'{r[0]:.1f}' for r in runs)} | {ns:.1f} | {b_in:.1f} / {b_out:.1f} | "
          f"{per_core / 1e6:.1f} M | {per_core * b_in * 8 / 1e9:.2f} |")
EOF
echo "raw: $OUT/results.txt"
