#!/usr/bin/env bash
# Two terrain-server binaries side by side on batch POSTs: the same batch-load
# runs against each in turn, alternating which goes first, ROUNDS times; the
# summary gives each one's median points/s and the median of the run-by-run
# ratios (B / A). For a change's effect, build the old commit in a worktree:
#
#   git worktree add /tmp/old OLD_COMMIT && cmake -S /tmp/old -B /tmp/old/build -G Ninja \
#     -DCMAKE_BUILD_TYPE=Release && ninja -C /tmp/old/build terrain-server
#   bench/http/compare.sh /tmp/old/build/bin/terrain-server build/bin/terrain-server
#
# Environment (defaults): ROUNDS=4 DURATION=4 (s a run) SIZES="1000 100000 1000000"
# FORMATS="json binary" CONNECTIONS (default 4 up to 1000 points, else 2; 1 for one
# client's latency) BATCH_LOAD=build/bin/batch-load SERVER_ARGS (more flags for both
# servers, e.g. "--cache-mb 64" for lazy terrains). Both servers serve data/
# (terrain "demo") on 127.0.0.1, free ports, no access log.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
A=${1:?usage: compare.sh SERVER_A SERVER_B}
B=${2:?usage: compare.sh SERVER_A SERVER_B}
ROUNDS=${ROUNDS:-4}
DURATION=${DURATION:-4}
SIZES=${SIZES:-"1000 100000 1000000"}
FORMATS=${FORMATS:-"json binary"}
LOAD=${BATCH_LOAD:-$ROOT/build/bin/batch-load}
BOUNDS="-14304,14304,-14800,14800"
OUT=$(mktemp -d /tmp/terrain-compare.XXXXXX)
PIDS=()
trap 'for p in "${PIDS[@]}"; do kill -TERM "$p" 2>/dev/null || true; done' EXIT

# shellcheck source=start_server.sh
. "$ROOT/bench/http/start_server.sh"
start() {  # start NAME BINARY: sets PORT
  # shellcheck disable=SC2086 # SERVER_ARGS is a list of flags
  start_server "$OUT" "$1" "$2" --port 0 --no-access-log ${SERVER_ARGS:-} "$ROOT/data"
}
start a "$A"; PORT_A=$PORT
start b "$B"; PORT_B=$PORT
echo "A = $A (port $PORT_A), B = $B (port $PORT_B); $(nproc) cores; $(uptime | sed 's/.*load average/load average/')"

run() {  # run SERVER PORT FORMAT N ROUND
  local c=2; [ "$4" -le 1000 ] && c=4
  c=${CONNECTIONS:-$c}
  "$LOAD" --port "$2" --format "$3" --points "$4" --connections "$c" --duration "$DURATION" \
    --seed "$5" --bounds "$BOUNDS" --label "$1:$3:$4:$5" | tee -a "$OUT/results.txt" >/dev/null
}
for round in $(seq "$ROUNDS"); do
  for n in $SIZES; do
    for f in $FORMATS; do
      if [ $((round % 2)) = 1 ]; then run a "$PORT_A" "$f" "$n" "$round"; run b "$PORT_B" "$f" "$n" "$round"
      else run b "$PORT_B" "$f" "$n" "$round"; run a "$PORT_A" "$f" "$n" "$round"; fi
    done
  done
done

python3 - "$OUT/results.txt" <<'EOF'
import re, statistics, sys
runs = {}
for line in open(sys.argv[1]):
    f = dict(kv.split("=", 1) for kv in line.split() if "=" in kv)
    server, fmt, n, rnd = f["label"].split(":")
    runs[(fmt, int(n), int(rnd), server)] = float(f["points_per_s"])
keys = sorted({(fmt, n) for fmt, n, _, _ in runs}, key=lambda k: (k[1], k[0]))
print("| points | format | A points/s (median) | B points/s (median) | B / A (median of runs) | runs |")
print("| ---: | --- | ---: | ---: | ---: | ---: |")
for fmt, n in keys:
    rounds = sorted({r for f, m, r, _ in runs if (f, m) == (fmt, n)})
    a = [runs[(fmt, n, r, "a")] for r in rounds]
    b = [runs[(fmt, n, r, "b")] for r in rounds]
    ratios = [y / x for x, y in zip(a, b) if x > 0]
    print(f"| {n:,} | {fmt} | {statistics.median(a):,.0f} | {statistics.median(b):,.0f} | "
          f"{statistics.median(ratios):.2f} | {len(rounds)} |")
EOF
echo "raw output in $OUT"
