#!/usr/bin/env bash
# Throughput of one terrain-server replica against replicas behind nginx (docker/nginx/nginx.conf),
# on loopback, with wrk and bench/http/point_get.lua (single-point GETs over 4096 random points).
# No Docker engine needed: the replicas are processes, nginx is Debian's, run as in
# tests/docker/test_nginx_lb.py (a temp prefix, -c a symlink to the real nginx.conf).
#
#   docker/bench-lb.sh                     # RUNS=3 DURATION=10 CONNECTIONS=64 REPLICAS=3
#
# Per run, in this order: one replica direct, one replica behind nginx, REPLICAS replicas behind
# nginx; prints every wrk result and the medians. Installs nginx and wrk (Debian) if missing.
set -euo pipefail
cd "$(dirname "$0")/.."
REPO=$PWD
RUNS=${RUNS:-3}
DURATION=${DURATION:-10}
CONNECTIONS=${CONNECTIONS:-64}
REPLICAS=${REPLICAS:-3}
SERVER=${TERRAIN_SERVER:-$REPO/build/bin/terrain-server}
PATH=$PATH:/usr/sbin:/sbin

need=()
command -v nginx >/dev/null || need+=(nginx)
command -v wrk >/dev/null || need+=(wrk)
if ((${#need[@]})); then
  sudo_cmd=(); [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
[ -x "$SERVER" ] || { echo "no terrain-server at $SERVER (ninja -C build terrain-server)" >&2; exit 1; }

T=$(mktemp -d /tmp/terrain-bench-lb.XXXXXX)
chmod 755 "$T"
pids=()
cleanup() {
  [ -f "$T/nginx.pid" ] && kill -QUIT "$(cat "$T/nginx.pid")" 2>/dev/null || true
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  sleep 0.5
  rm -rf "$T"
}
trap cleanup EXIT

ports=()
for i in $(seq 1 "$REPLICAS"); do
  "$SERVER" --port 0 --threads 128 --no-access-log "$REPO/data" >"$T/r$i.out" 2>"$T/r$i.err" &
  pids+=($!)
  for _ in $(seq 100); do grep -q listening "$T/r$i.out" 2>/dev/null && break; sleep 0.1; done
  ports+=("$(sed -n 's/^listening on http:\/\/127\.0\.0\.1:\([0-9]*\)$/\1/p' "$T/r$i.out")")
done
[ "${#ports[@]}" -eq "$REPLICAS" ] || { echo "replicas did not start" >&2; exit 1; }

# One nginx per configuration (1 replica, REPLICAS replicas), each in its own prefix.
start_nginx() {  # name nreplicas -> prints the port
  local d=$T/$1 n=$2 port
  mkdir -p "$d"; chmod 755 "$d"
  ln -s "$REPO/docker/nginx/nginx.conf" "$d/nginx.conf"
  port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
  echo "listen 127.0.0.1:$port;" >"$d/listen.conf"
  {
    echo "upstream terrain {"
    for p in "${ports[@]:0:$n}"; do echo "    server 127.0.0.1:$p max_fails=1 fail_timeout=2s;"; done
    sed -n '/^\s*keepalive/p' "$REPO/docker/nginx/upstream.conf"
    echo "}"
  } >"$d/upstream.conf"
  nginx -p "$d" -c "$d/nginx.conf" -e stderr -g "pid $d/nginx.pid;" 2>"$d/error.log"
  for _ in $(seq 100); do curl -fs "http://127.0.0.1:$port/healthz" >/dev/null && { echo "$port"; return; }; sleep 0.1; done
  echo "nginx ($1) did not answer on port $port: $(tail -5 "$d/error.log")" >&2
  return 1
}
# Daemonised nginx masters: stopped at exit through their pid files (set before either starts,
# so a failure in between stops the first).
trap 'for d in one group; do [ -f "$T/$d/nginx.pid" ] && kill -QUIT "$(cat "$T/$d/nginx.pid")" 2>/dev/null || true; done; cleanup' EXIT
P1=$(start_nginx one 1)
PN=$(start_nginx group "$REPLICAS")

echo "machine: $(nproc) cores; load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "replicas on ${ports[*]}; nginx(1) on $P1; nginx($REPLICAS) on $PN"
declare -A results
for run in $(seq 1 "$RUNS"); do
  for cfg in direct "nginx-1" "nginx-$REPLICAS"; do
    case $cfg in
      direct) url=http://127.0.0.1:${ports[0]} ;;
      nginx-1) url=http://127.0.0.1:$P1 ;;
      *) url=http://127.0.0.1:$PN ;;
    esac
    out=$(BENCH_HTTP_DIR=$REPO/bench/http wrk -t2 -c"$CONNECTIONS" -d"${DURATION}s" --latency \
          -s "$REPO/bench/http/point_get.lua" "$url/v1/terrains/demo/height")
    rps=$(awk '/^Requests\/sec/{print $2}' <<<"$out")
    p50=$(awk '$1=="50%"{print $2}' <<<"$out")
    p99=$(awk '$1=="99%"{print $2}' <<<"$out")
    errs=$(grep -E "Non-2xx|Socket errors" <<<"$out" | tr '\n' ' ' || true)
    echo "run $run $cfg: $rps req/s p50 $p50 p99 $p99 $errs"
    results[$cfg]+="$rps "
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
for cfg in direct "nginx-1" "nginx-$REPLICAS"; do
  median=$(tr ' ' '\n' <<<"${results[$cfg]}" | grep . | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}')
  echo "median $cfg: $median req/s (runs: ${results[$cfg]})"
done
