#!/usr/bin/env bash
# The engine, policy and CLI built with AddressSanitizer and UndefinedBehaviorSanitizer, and
# their whole test suite run on that build (any report fails the test that raised it). The
# viewer is left out: Mesa's own leaks under Xvfb are not ours. Run by .ci/run after the
# normal suite; about 15 min on 2 cores. It is also the build without MPI (FINGERGAIT_MPI=OFF),
# so the suite is checked to pass there, and OpenMPI's own allocations stay out of LeakSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${FINGERGAIT_SANITIZER_BUILD_DIR:-build-asan}"
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFINGERGAIT_VIEWER=OFF -DFINGERGAIT_MPI=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$dir" -j "$(nproc)"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" --timeout 900
