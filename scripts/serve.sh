#!/usr/bin/env bash
# Installs what is missing, builds, and starts terrain-server on the sample
# terrain in data/ (http://127.0.0.1:8080 unless flags say otherwise; every
# argument is passed to terrain-server).
set -euo pipefail
# Paths given relative to where this was run still name the same files after the cd.
args=()
for arg in "$@"; do
  if [ -e "$arg" ]; then args+=("$(realpath "$arg")"); else args+=("$arg"); fi
done
cd "$(dirname "$0")/.."
./scripts/build.sh
exec ./build/bin/terrain-server "${args[@]}"
