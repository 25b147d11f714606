# Sourced by compare.sh and server_cpu.sh. start_server DIR NAME COMMAND...:
# runs COMMAND in the background, its output in DIR/NAME.stdout and .stderr,
# adds its pid to PIDS, and sets PID and PORT from its "listening on" line
# (waits up to 10 s; exits the script if the server does not start).
start_server() {
  local dir=$1 name=$2
  shift 2
  "$@" > "$dir/$name.stdout" 2> "$dir/$name.stderr" &
  PID=$!
  PIDS+=("$PID")
  for _ in $(seq 100); do
    PORT=$(sed -n '1s#^listening on http://[^:]*:\([0-9]*\)$#\1#p' "$dir/$name.stdout")
    [ -n "$PORT" ] && return 0
    sleep 0.1
  done
  echo "$(basename "$0"): $name did not start" >&2; cat "$dir/$name.stderr" >&2; exit 1
}
