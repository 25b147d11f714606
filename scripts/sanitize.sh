#!/usr/bin/env bash
# Sanitizer builds and their tests (docs/reliability.md):
#   1. the `asan` preset (AddressSanitizer + UndefinedBehaviorSanitizer, any
#      report fails) into build-asan/, and every ctest test on it: the unit
#      suites and the HTTP tests against the ASan terrain-server;
#   2. the `tsan` preset (ThreadSanitizer) into build-tsan/, building only
#      the concurrency tests: the batch kernel from many threads
#      (SurfaceBatch.*), the connection guard (ConnectionGuard.*: worker pool,
#      waiting room and watchdog) and the HTTP tests, whose server runs that
#      pool under concurrent clients.
# Usage: scripts/sanitize.sh [asan|tsan]...   (default: both)
# SANITIZE_ASAN_TESTS / SANITIZE_TSAN_TESTS: ctest -R regexes to override the
# selections (e.g. SANITIZE_ASAN_TESTS='^Surface' for a quick run).
set -euo pipefail
cd "$(dirname "$0")/.."

# GCC's sanitizer runtimes (normally already there with g++), besides the project's packages.
./scripts/install-deps.sh libasan8 libubsan1 libtsan2
./scripts/python-env.sh   # the venv of the http_python test

jobs=$(nproc)
steps=("$@")
((${#steps[@]})) || steps=(asan tsan)

# The runtime options: every report is fatal, leaks included; the suppression
# files hold third-party reports only, each with its reason.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp"   # third-party leaks only; the file says which
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/fuzz/tsan.supp"

for step in "${steps[@]}"; do
  start=$SECONDS
  case "$step" in
    asan)
      cmake --preset asan >/dev/null
      cmake --build build-asan -j "$jobs"
      ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 600 \
        ${SANITIZE_ASAN_TESTS:+-R "$SANITIZE_ASAN_TESTS"}
      ;;
    tsan)
      cmake --preset tsan >/dev/null
      cmake --build build-tsan -j "$jobs" --target terrain-server surface_batch_test api_connection_guard_test \
        api_points_parser_test api_service_test
      ctest --test-dir build-tsan --output-on-failure -j "$jobs" --timeout 600 \
        -R "${SANITIZE_TSAN_TESTS:-^SurfaceBatch\.|^ConnectionGuard\.|^PointsJsonInParts\.|^ServiceLargeBatch\.|^http_}"
      ;;
    *) echo "unknown step '$step' (asan or tsan)" >&2; exit 2 ;;
  esac
  echo "sanitize.sh: $step passed in $((SECONDS - start)) s"
done
