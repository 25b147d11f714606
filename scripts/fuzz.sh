#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang, ASan + UBSan) into
# build-fuzz/ and runs each for a bounded time on a copy of its corpus in a
# temp folder, so the repo's fuzz/corpus/ is never written to. Any crash,
# sanitizer report, leak, timeout or out-of-memory fails the script; the
# reproducer is kept in the run's folder and its path printed
# (docs/reliability.md: turn it into tests/unit/fuzz_regression_test.cc).
# Usage: scripts/fuzz.sh [TARGET...]          (default: every target)
# FUZZ_SECONDS: time per target (default 20). FUZZ_JOBS: targets run at once
# (default nproc). FUZZ_KEEP_CORPUS=DIR: keep the grown corpora there.
set -euo pipefail
cd "$(dirname "$0")/.."

# clang and its libFuzzer runtime, Debian's, besides the project's own packages.
./scripts/install-deps.sh clang libclang-rt-14-dev

all_targets=(fuzz_query_number fuzz_points_json fuzz_points_binary fuzz_routes fuzz_manifest fuzz_raw_tile
             fuzz_png_tile fuzz_tiff_tile fuzz_exr_tile)
targets=("$@")
((${#targets[@]})) || targets=("${all_targets[@]}")
seconds=${FUZZ_SECONDS:-20}
parallel=${FUZZ_JOBS:-$(nproc)}

cmake --preset fuzz >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]}"

work=$(mktemp -d /tmp/terrain-fuzz.XXXXXX)
echo "fuzz.sh: ${#targets[@]} targets x ${seconds} s, ${parallel} at a time, in $work"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:allocator_may_return_null=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp"   # third-party leaks only; the file says which

# run_one TARGET [SEEDS]: fuzz on $work/TARGET/corpus, a copy of SEEDS
# (default fuzz/corpus/TARGET); the log is $work/TARGET/log, any reproducer
# $work/TARGET/crash-* (or leak-, timeout-, oom-), and the fuzzer's exit
# status $work/TARGET/status (written here, so a status is never lost to the
# shell's bookkeeping of finished jobs).
run_one() {
  local t=$1 seeds=${2:-fuzz/corpus/$1} dir=$work/$1 dict=() status=0
  mkdir -p "$dir/corpus"
  cp -r "$seeds"/. "$dir/corpus/"
  case "$t" in fuzz_query_number|fuzz_points_json|fuzz_routes|fuzz_manifest) dict=(-dict=fuzz/json.dict) ;; esac
  # -max_len bounds one input (loaders: a few tiles' worth); -timeout a slow
  # input; -rss_limit_mb a run that allocates without bound.
  "build-fuzz/bin/$t" "$dir/corpus" "${dict[@]}" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
    -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1 -artifact_prefix="$dir/" \
    >"$dir/log" 2>&1 || status=$?
  echo "$status" >"$dir/status"
}

# finding TARGET: true if the run left a reproducer or a report in its log.
finding() {
  compgen -G "$work/$1/crash-*" >/dev/null || compgen -G "$work/$1/leak-*" >/dev/null ||
    compgen -G "$work/$1/timeout-*" >/dev/null || compgen -G "$work/$1/oom-*" >/dev/null ||
    grep -q 'ERROR:\|FUZZ_CHECK\|runtime error\|Sanitizer' "$work/$1/log"
}

pids=() failed=() keep_work=0
for t in "${targets[@]}"; do
  while (($(jobs -rp | wc -l) >= parallel)); do sleep 0.2; done
  run_one "$t" & pids+=($!)
done
wait "${pids[@]}" || true
for t in "${targets[@]}"; do
  status=$(cat "$work/$t/status" 2>/dev/null || echo 'none (the run did not finish)')
  if [[ $status =~ ^[0-9]+$ ]] && ((status > 0 && status < 128)) && ! finding "$t" &&
    grep -q 'stat::number_of_executed_units' "$work/$t/log"; then
    # A non-zero exit (not a signal) after a run that printed its final
    # stats, with no reproducer and no report (seen once in CI): say so, keep
    # that run, and run the target once more from its corpus, so that every
    # input it found is tried again; that run must be clean. A real finding,
    # a signal or a cut-off log is never run again.
    echo "fuzz.sh: $t: exit status $status without a finding; its log ends:"
    tail -5 "$work/$t/log" || true
    mv "$work/$t" "$work/$t.first-run"
    run_one "$t" "$work/$t.first-run/corpus"
    status=$(cat "$work/$t/status")
    echo "fuzz.sh: $t: run again: exit status $status (the first run's log: $work/$t.first-run/log)"
    keep_work=1
  fi
  if [ "$status" = 0 ]; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$t/log" | grep -o '[0-9]*$' || echo '?')
    echo "fuzz.sh: $t: ok, $runs executions, corpus $(ls "$work/$t/corpus" | wc -l) inputs"
  else
    failed+=("$t")
    echo "fuzz.sh: $t: FAILED (exit status $status); the reproducer:"
    ls "$work/$t"/crash-* "$work/$t"/leak-* "$work/$t"/timeout-* "$work/$t"/oom-* 2>/dev/null || true
    if grep -q 'ERROR:\|FUZZ_CHECK\|runtime error' "$work/$t/log"; then
      grep -m1 -A40 'ERROR:\|FUZZ_CHECK\|runtime error' "$work/$t/log" | head -60
    else
      tail -40 "$work/$t/log"
    fi
  fi
done
if [ -n "${FUZZ_KEEP_CORPUS:-}" ]; then
  for t in "${targets[@]}"; do mkdir -p "$FUZZ_KEEP_CORPUS/$t" && cp -r "$work/$t/corpus/." "$FUZZ_KEEP_CORPUS/$t/"; done
fi
if ((${#failed[@]})); then
  echo "fuzz.sh: crashes in ${failed[*]} (logs and reproducers in $work)" >&2
  exit 1
fi
if ((keep_work)); then echo "fuzz.sh: the first runs' logs are kept in $work"; else rm -rf "$work"; fi
