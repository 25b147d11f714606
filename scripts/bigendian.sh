#!/usr/bin/env bash
# The byte-order branches of the JSON number parser (a byte swap before the
# eight-digit steps) and of the shortest-double writer (std::to_chars there)
# never run on x86-64. This builds their unit tests for s390x, a big-endian
# machine, with Debian's cross compiler and GoogleTest's own sources, and runs
# them under qemu's user-mode emulator. The server itself is little-endian
# only (the binary batch protocol asserts it at compile time), so only these
# two files are portable, and only they are built.
# Usage: scripts/bigendian.sh   (about a minute; output in build-s390x/)
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh g++-s390x-linux-gnu qemu-user googletest

out=build-s390x
mkdir -p "$out"
gtest=/usr/src/googletest/googletest
cxx=(s390x-linux-gnu-g++ -std=c++20 -O2 -pthread -I"$gtest/include" -I"$gtest" -Iserver -Itests)

# GoogleTest's objects are kept between runs; ours are always rebuilt (seconds).
pids=()
for src in "$gtest/src/gtest-all.cc" "$gtest/src/gtest_main.cc" server/api/json_number.cc \
           server/api/shortest_double.cc tests/unit/api_json_number_test.cc tests/unit/api_shortest_double_test.cc; do
  obj="$out/$(basename "$src" .cc).o"
  [[ $src == "$gtest"/* && -s $obj ]] && continue
  "${cxx[@]}" -c "$src" -o "$obj" &
  pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid"; done
"${cxx[@]}" -o "$out/api_json_number_test" "$out/api_json_number_test.o" "$out/json_number.o" \
  "$out/shortest_double.o" "$out/gtest-all.o" "$out/gtest_main.o"
"${cxx[@]}" -o "$out/api_shortest_double_test" "$out/api_shortest_double_test.o" "$out/shortest_double.o" \
  "$out/gtest-all.o" "$out/gtest_main.o"

for test in api_json_number_test api_shortest_double_test; do
  echo "bigendian.sh: $test on s390x (qemu)"
  qemu-s390x -L /usr/s390x-linux-gnu "$out/$test" --gtest_brief=1
done
echo "bigendian.sh: ok"
