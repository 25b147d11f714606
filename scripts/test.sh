#!/usr/bin/env bash
# Installs what is missing, builds once, and runs every test suite against
# that one build: the C++ unit tests, the HTTP tests (curl and Python against
# the real terrain-server), the clients, the nginx load-balancer test and the
# viewer in headless Chromium, all through ctest; a 20 s soak at full load
# (no failed request, resident memory flat). Then the same suite under
# AddressSanitizer + UndefinedBehaviorSanitizer, the concurrency tests under
# ThreadSanitizer, a short bounded libFuzzer run of every target, and the
# number parser's and writer's tests on a big-endian machine under qemu
# (docs/reliability.md). SKIP_SANITIZERS=1 skips the last three steps.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
# GDAL's tools: the outside reference of tests/http/test_gdal_reference.py; wrk runs the load-test
# scripts in tests/client/test_loadtest.py.
./scripts/install-deps.sh gdal-bin wrk
./scripts/python-env.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 300 "$@"
./scripts/soak.sh "${SOAK_SECONDS:-20}"
if [ "${SKIP_SANITIZERS:-0}" != 1 ]; then
  ./scripts/sanitize.sh asan tsan
  FUZZ_SECONDS="${FUZZ_SECONDS:-15}" ./scripts/fuzz.sh
  ./scripts/bigendian.sh
fi
