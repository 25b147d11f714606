#!/usr/bin/env bash
# The HTTP benchmark of terrain-server, side by side in one run with
#   - baseline-server: cpp-httplib answering a fixed body, tuned as terrain-server is
#     (the ceiling of the HTTP library on this machine), and
#   - Valhalla's /height (pyvalhalla's valhalla_service) over the same DEM.
#
#   bench/http/run.sh            # whole run, about 16 minutes on 2 cores
#
# Single-point GET: wrk (Lua scripts in this folder, random in-bounds points) at
# 1, 16 and 64 connections, ours and the baseline interleaved, then Valhalla.
# Batches: batch-load POSTs JSON and binary batches of 100, 1k, 100k, 1M points to
# ours, then the same bytes to the baseline; Valhalla gets shape batches of 100, 1k.
# Every measurement is repeated RUNS times; the summary gives medians, and ratios
# taken run by run. Raw output and the summary land in OUT_DIR.
#
# Environment (defaults): RUNS=4 (even: each server goes first equally often)
# DURATION=10 (s per wrk run) BATCH_DURATION=5 SETTLE=2 (s of quiet before each run)
# CONNS="1 16 64" THREADS=64 (both servers' worker pools; terrain-server's default)
# BATCH_SIZES="100 1000 100000 1000000" (CONNS or BATCH_SIZES empty: that part is skipped)
# VALHALLA=1 VALHALLA_SIZES="100 1000"
# VALHALLA_CONCURRENCY=$(nproc) BUILD_DIR=build OUT_DIR=/tmp/terrain-http-bench/DATE
# VALHALLA_WORK=/tmp/terrain-bench-valhalla (venv, .hgt tile, config: never in the repo)
#
# Needs: wrk (Debian package, installed here if missing), python3, the project's
# build dependencies (scripts/install-deps.sh), and for Valhalla CPython 3.12 (pyenv)
# with PyPI reachable. Servers listen on 127.0.0.1 only, on free ports.
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/../.." && pwd)
HERE=$ROOT/bench/http
BUILD=${BUILD_DIR:-$ROOT/build}
OUT=${OUT_DIR:-/tmp/terrain-http-bench/$(date +%Y%m%d-%H%M%S)}
RUNS=${RUNS:-4}
DURATION=${DURATION:-10}
BATCH_DURATION=${BATCH_DURATION:-5}
CONNS=${CONNS-"1 16 64"}  # empty: no single-point runs
THREADS=${THREADS:-64}
BATCH_SIZES=${BATCH_SIZES-"100 1000 100000 1000000"}  # empty: no batches
VALHALLA=${VALHALLA:-1}
VALHALLA_SIZES=${VALHALLA_SIZES:-"100 1000"}
SETTLE=${SETTLE:-2}  # s of quiet before each measurement
VALHALLA_CONCURRENCY=${VALHALLA_CONCURRENCY:-$(nproc)}
VALHALLA_WORK=${VALHALLA_WORK:-/tmp/terrain-bench-valhalla}
# terrain "demo" (data/demo: the Jacksboro DEM) in local x/z, and the same DEM's
# sample centres in lon/lat for Valhalla (shared/data/README.md).
OURS_BOUNDS="-14304,14304,-14800,14800"
GEO_BOUNDS="-84.41333333,-84.07833333,36.44666667,36.7325"

mkdir -p "$OUT"
RESULTS=$OUT/results.txt
: > "$RESULTS"
log() { echo "[$(date +%H:%M:%S)] $*" >&2; }

# --- tools -------------------------------------------------------------------
command -v wrk >/dev/null || "$ROOT/scripts/install-deps.sh" wrk >&2
if [ ! -f "$BUILD/build.ninja" ]; then
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release >&2
fi
log "building terrain-server baseline-server batch-load in $BUILD"
for attempt in 1 2 3 4 5; do
  if ninja -C "$BUILD" terrain-server baseline-server batch-load >&2; then break; fi
  [ "$attempt" = 5 ] && { echo "run.sh: build failed" >&2; exit 1; }
  log "build failed (another build in the same folder?), retrying in 20 s"; sleep 20
done
# Copies: another build in the same folder may replace the binaries during the run.
mkdir -p "$OUT/bin"
cp "$BUILD/bin/terrain-server" "$BUILD/bin/baseline-server" "$BUILD/bin/batch-load" "$OUT/bin/"
BIN=$OUT/bin

# --- machine -----------------------------------------------------------------
{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "cpu: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores online"
  echo "kernel: $(uname -sr)"
  echo "wrk: $(wrk -v 2>&1 | head -1 | cut -d' ' -f1-2)"
  echo "cpp-httplib: $(pkg-config --modversion cpp-httplib)"
  echo "git: $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null)$(git -C "$ROOT" diff --quiet 2>/dev/null || echo ' (work tree modified)')"
  echo "load before: $(uptime | sed 's/.*load average/load average/')"
} > "$OUT/machine.txt"
cat "$OUT/machine.txt" >&2

# --- servers -----------------------------------------------------------------
PIDS=()
cleanup() {
  for pid in "${PIDS[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${PIDS[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
  done
}
trap cleanup EXIT

# start_server NAME CMD... : starts it, waits for "listening on http://H:P", sets PORT.
start_server() {
  local name=$1; shift
  "$@" > "$OUT/$name.stdout" 2> "$OUT/$name.stderr" &
  PIDS+=($!)
  for _ in $(seq 300); do
    PORT=$(sed -n '1s#^listening on http://[^:]*:\([0-9]*\)$#\1#p' "$OUT/$name.stdout")
    [ -n "$PORT" ] && return 0
    kill -0 "${PIDS[-1]}" 2>/dev/null || break
    sleep 0.1
  done
  echo "run.sh: $name did not start; stderr:" >&2; cat "$OUT/$name.stderr" >&2; exit 1
}

start_ours() {
  start_server ours "$BIN/terrain-server" --port 0 --threads "$THREADS" --no-access-log
  OURS=$PORT OURS_PID=${PIDS[-1]}
}
start_baseline() {
  start_server baseline "$BIN/baseline-server" --port 0 --threads "$THREADS"
  BASE=$PORT BASE_PID=${PIDS[-1]}
}
# A server that died (or that something else on the machine stopped) is restarted,
# and the restart is noted in the summary.
ensure_alive() {
  if ! kill -0 "$OURS_PID" 2>/dev/null; then
    echo "terrain-server (pid $OURS_PID) was gone at $(date +%H:%M:%S): $(tail -1 "$OUT/ours.stderr")" >> "$OUT/restarts.txt"
    start_ours; log "restarted terrain-server on $OURS"
  fi
  if ! kill -0 "$BASE_PID" 2>/dev/null; then
    echo "baseline-server (pid $BASE_PID) was gone at $(date +%H:%M:%S)" >> "$OUT/restarts.txt"
    start_baseline; log "restarted baseline-server on $BASE"
  fi
}
start_ours
start_baseline
log "terrain-server on $OURS, baseline-server on $BASE"

VH=""
if [ "$VALHALLA" = 1 ]; then
  VH_PORT=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  if VH_SETUP=$("$HERE/valhalla/setup.sh" "$VH_PORT" "$VALHALLA_WORK" 2> "$OUT/valhalla-setup.log"); then
    VH_SERVICE=$(sed -n 1p <<< "$VH_SETUP"); VH_CONFIG=$(sed -n 2p <<< "$VH_SETUP")
    # prime_server logs every request to stdout: dropped, as our access log is.
    "$VH_SERVICE" "$VH_CONFIG" "$VALHALLA_CONCURRENCY" > /dev/null 2> "$OUT/valhalla.stderr" &
    PIDS+=($!)
    for _ in $(seq 100); do
      if curl -sf -X POST "http://127.0.0.1:$VH_PORT/height" -d '{"shape":[{"lat":36.6,"lon":-84.25}]}' \
           > "$OUT/valhalla-check.json" 2>/dev/null; then VH=$VH_PORT; break; fi
      sleep 0.2
    done
    if [ -z "$VH" ]; then
      echo "valhalla_service did not answer on $VH_PORT" > "$OUT/valhalla-error.txt"
    elif grep -q null "$OUT/valhalla-check.json"; then
      echo "valhalla_service answered null heights: $(cat "$OUT/valhalla-check.json")" > "$OUT/valhalla-error.txt"; VH=""
    else
      log "valhalla_service on $VH_PORT ($VALHALLA_CONCURRENCY workers): $(cat "$OUT/valhalla-check.json")"
    fi
  else
    { echo "valhalla setup failed:"; tail -20 "$OUT/valhalla-setup.log"; } > "$OUT/valhalla-error.txt"
  fi
  if [ -f "$OUT/valhalla-error.txt" ]; then cat "$OUT/valhalla-error.txt" >&2; log "going on without Valhalla"; fi
fi

# Same-answer check: ours answers in-bounds points, and does not compress JSON.
curl -sf "http://127.0.0.1:$OURS/v1/terrains/demo/height?x=100.5&z=-200.25" > "$OUT/ours-check.json"
curl -s -o /dev/null -D "$OUT/ours-gzip-check.txt" -H 'Accept-Encoding: gzip, deflate, br' \
  -H 'Content-Type: application/json' -d '{"points":[[0,0],[1,1],[2,2],[3,3],[4,4],[5,5],[6,6],[7,7]]}' \
  "http://127.0.0.1:$OURS/v1/terrains/demo/heights"

# --- single points -----------------------------------------------------------
export BENCH_HTTP_DIR=$HERE
# point RUN SERVER CONNS PORT SCRIPT BOUNDS
point() {
  local run=$1 server=$2 c=$3 port=$4 script=$5 bounds=$6
  local t=2; [ "$c" -lt 2 ] && t=1  # wrk needs connections >= threads
  local label="point:$server:c$c:$run"
  ensure_alive
  sleep "$SETTLE"  # let the previous run's server drain its work (Valhalla's queue) first
  BENCH_LABEL=$label BENCH_BOUNDS=$bounds wrk -t"$t" -c"$c" -d"${DURATION}s" --latency -s "$HERE/$script" \
    "http://127.0.0.1:$port" > "$OUT/wrk-$server-c$c-r$run.txt" 2>&1 || true
  grep '^RESULT' "$OUT/wrk-$server-c$c-r$run.txt" | tee -a "$RESULTS" >&2 || log "wrk failed: $label"
}

for run in $(seq "$RUNS"); do
  log "single points, run $run of $RUNS; $(uptime | sed 's/.*load average/load average/')"
  echo "# run $run $(uptime)" >> "$RESULTS"
  for c in $CONNS; do
    # Alternate who goes first, so drift in the machine's load falls on both.
    if [ $((run % 2)) = 1 ]; then order="ours baseline"; else order="baseline ours"; fi
    for s in $order; do
      ensure_alive
      if [ "$s" = ours ]; then point "$run" ours "$c" "$OURS" point_get.lua "$OURS_BOUNDS"
      else point "$run" baseline "$c" "$BASE" point_get.lua "$OURS_BOUNDS"; fi
    done
    if [ -n "$VH" ]; then point "$run" valhalla "$c" "$VH" valhalla_point.lua "$GEO_BOUNDS"; fi
  done
done

# --- batches -----------------------------------------------------------------
# batch RUN SERVER FORMAT N PORT [ARGS...]
batch() {
  local run=$1 server=$2 format=$3 n=$4 port=$5; shift 5
  local c=2; [ "$n" -le 1000 ] && c=4
  sleep "$SETTLE"
  "$BIN/batch-load" --port "$port" --format "$format" --points "$n" --connections "$c" \
    --duration "$BATCH_DURATION" --seed "$run" --label "batch-$format:$server:$n:$run" "$@" \
    2>> "$OUT/batch-load.stderr" | tee -a "$RESULTS" >&2 || log "batch-load failed: $server $format $n"
}

for run in $(seq "$RUNS"); do
  log "batches, run $run of $RUNS; $(uptime | sed 's/.*load average/load average/')"
  echo "# run $run $(uptime)" >> "$RESULTS"
  for n in $BATCH_SIZES; do
    for f in json binary; do
      ensure_alive
      batch "$run" ours "$f" "$n" "$OURS" --bounds "$OURS_BOUNDS"
      batch "$run" baseline "$f" "$n" "$BASE" --bounds "$OURS_BOUNDS" --probe-port "$OURS"
    done
  done
  if [ -n "$VH" ]; then
    for n in $VALHALLA_SIZES; do
      batch "$run" valhalla valhalla "$n" "$VH" --path /height --bounds "$GEO_BOUNDS"
    done
  fi
done

echo "load after: $(uptime | sed 's/.*load average/load average/')" >> "$OUT/machine.txt"
{
  echo "terrain-server threads: $THREADS, baseline-server threads: $THREADS, valhalla_service workers: $VALHALLA_CONCURRENCY"
  echo "wrk: -t2 (-t1 at 1 connection), ${DURATION} s a run; batch-load: ${BATCH_DURATION} s a run; $RUNS runs"
  echo "ours answers: $(cat "$OUT/ours-check.json")"
  echo "ours Content-Encoding to Accept-Encoding gzip/br: $(grep -i '^content-encoding' "$OUT/ours-gzip-check.txt" | tr -d '\r' || true)"
  if [ -n "$VH" ]; then echo "valhalla answers: $(cat "$OUT/valhalla-check.json")"; fi
  if [ -f "$OUT/restarts.txt" ]; then echo "server restarts:"; cat "$OUT/restarts.txt"; fi
  if [ -f "$OUT/valhalla-error.txt" ]; then echo "valhalla: NOT MEASURED: $(head -3 "$OUT/valhalla-error.txt")"; fi
} >> "$OUT/machine.txt"
python3 "$HERE/summarize.py" "$RESULTS" "$OUT/machine.txt" | tee "$OUT/summary.md"
log "raw output and summary in $OUT"
