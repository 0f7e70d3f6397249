#!/usr/bin/env bash
# The threaded tests under ThreadSanitizer: the rollout pool and CMA-ES over it (one and two
# threads), online refinement, the pipelined cycle planner, dataset aggregation, the cycle
# library's successor arena filled by two threads and two simulations stepping at once. Only
# those test binaries are built (engine and policy with -fsanitize=thread, RelWithDebInfo, no
# viewer) in build-tsan; any TSan report fails the test that raised it. Run by .ci/run after
# scripts/fuzz.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${FINGERGAIT_TSAN_BUILD_DIR:-build-tsan}"
jobs="${FINGERGAIT_JOBS:-$(nproc)}"
targets=(cycle_optimizer_test online_refinement_test cycle_planner_test aggregation_test
         snapshot_test cycle_library_test)
# The tests of those binaries that run more than one thread (snapshot_test's other tests step
# one simulation).
filter='^(RolloutPool|CycleOptimizer|OnlineRefinement|CyclePlanner|Aggregation)\.|SnapshotTest\.TwoThreads|CycleLibrary\.TwoThreads'
# g++ brings libtsan2; the rest is what the tests build against (setup.sh installs it all).
scripts/install_packages.sh cmake make g++ pkg-config libode-dev libeigen3-dev libcli11-dev \
  nlohmann-json3-dev libtinyxml2-dev libnanoflann-dev zlib1g-dev libgtest-dev
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFINGERGAIT_VIEWER=OFF -DFINGERGAIT_MPI=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread"
cmake --build "$dir" -j "$jobs" --target "${targets[@]}"
# halt_on_error: the first report ends the test binary with TSan's non-zero exit code.
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ${TSAN_OPTIONS:-}" \
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" --timeout 900 --no-tests=error -R "$filter"
