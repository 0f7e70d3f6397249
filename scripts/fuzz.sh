#!/usr/bin/env bash
# libFuzzer on every file reader (tests/fuzz): builds the harnesses with clang, ASan and UBSan in
# build-fuzz, runs each for a bounded time on a copy of its seed corpus (tests/fuzz/corpus/<name>,
# never written to), prints executions and the outcome per target and exits non-zero when any
# target found a crash. Run by .ci/run after the sanitizer suite.
#   scripts/fuzz.sh [SECONDS-PER-TARGET [TARGET...]]   default 20 s, every target
# Targets run side by side, one per core. A crashing input is kept as
# build-fuzz/findings/<name>/crash-* (replay: build-fuzz/tests/fuzz/fuzz_<name> FILE).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${1:-20}"
shift || true
all=(hand world poses task policy cycles checkpoint aggregation_checkpoint action goals assets_sim)
targets=("${all[@]}")
[ $# -eq 0 ] || targets=("$@")
dir="${FINGERGAIT_FUZZ_BUILD_DIR:-build-fuzz}"
jobs="${FINGERGAIT_JOBS:-$(nproc)}"

# clang's sanitizer and libFuzzer runtimes are in libclang-rt-14-dev (only recommended by clang).
scripts/install_packages.sh cmake make pkg-config libode-dev libeigen3-dev libcli11-dev \
  nlohmann-json3-dev libtinyxml2-dev libnanoflann-dev zlib1g-dev clang libclang-rt-14-dev \
  libfuzzer-14-dev

# -O1 -g without NDEBUG: the project's FG_ASSERT invariants and Eigen's bounds checks stay on.
cmake -S . -B "$dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFINGERGAIT_MPI=OFF \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DFINGERGAIT_FUZZ=ON -DFINGERGAIT_TESTS=OFF \
  -DFINGERGAIT_VIEWER=OFF
cmake --build "$dir" -j "$jobs" --target fuzz

run_one() {
  local name="$1" work="$dir/fuzz-run/$1" findings="$dir/findings/$1"
  rm -rf "$work" "$findings" && mkdir -p "$work/corpus" "$findings"
  cp tests/fuzz/corpus/"$name"/* "$work/corpus/"
  # -timeout: an input that takes this long is a finding (a hang); the log has the final stats.
  local status=0
  ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}" UBSAN_OPTIONS="print_stacktrace=1" \
    "$dir/tests/fuzz/fuzz_$name" -max_total_time="$seconds" -timeout=30 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$work/corpus" >"$work/log" 2>&1 || status=$?
  echo "$status" >"$work/status"
}

for name in "${targets[@]}"; do
  [ -d "tests/fuzz/corpus/$name" ] || { echo "fuzz.sh: no target $name (${all[*]})" >&2; exit 2; }
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  run_one "$name" &
done
wait

failed=0
printf '%-24s %12s %8s  %s\n' target executions exec/s result
for name in "${targets[@]}"; do
  work="$dir/fuzz-run/$name"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/log" | tail -1)
  status=$(cat "$work/status")
  result="ok"
  if [ "$status" != 0 ]; then
    failed=1
    crash=$(ls "$dir/findings/$name" 2>/dev/null | head -1)
    result="CRASH (exit $status) ${crash:+$dir/findings/$name/$crash}; log: $work/log"
  fi
  printf '%-24s %12s %8s  %s\n' "$name" "${execs:-?}" "${rate:-?}" "$result"
done
if [ "$failed" != 0 ]; then
  for name in "${targets[@]}"; do
    [ "$(cat "$dir/fuzz-run/$name/status")" = 0 ] && continue
    echo "---- $name"
    grep -m1 -A25 -E '^terminate called|^==[0-9]+==ERROR|runtime error|ODE failure|invariant failed' \
      "$dir/fuzz-run/$name/log" || tail -30 "$dir/fuzz-run/$name/log"
  done
fi
exit "$failed"
