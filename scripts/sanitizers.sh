#!/usr/bin/env bash
# The engine, policy, CLI and viewer built with AddressSanitizer and UndefinedBehaviorSanitizer,
# and their whole test suite run on that build (any report fails the test that raised it),
# the viewer's screenshots under Xvfb included. For those, Mesa's software driver is kept loaded
# so that LeakSanitizer sees what it still references, and scripts/lsan-mesa.supp (which says
# why) covers what Mesa and Xlib never free. Run by .ci/run after the normal suite. It is also
# the build without MPI (FINGERGAIT_MPI=OFF), so the suite is checked to pass there, and
# OpenMPI's own allocations stay out of LeakSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${FINGERGAIT_SANITIZER_BUILD_DIR:-build-asan}"
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFINGERGAIT_MPI=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$dir" -j "$(nproc)"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The tests that draw under Xvfb: the two screenshots and the install tree's.
gl_tests='^(viewer_smoke_.*|install_test)$'
ASAN_OPTIONS=detect_leaks=1 \
  ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" --timeout 900 -E "$gl_tests"
# Those with the driver preloaded (ASan's runtime then no longer comes first, which is
# harmless here: the driver is not instrumented and allocates through the interposed malloc).
driver="/usr/lib/$(gcc -print-multiarch)/dri/swrast_dri.so"
[ -f "$driver" ] || { echo "sanitizers.sh: $driver not found (Debian: libgl1-mesa-dri)" >&2; exit 1; }
LD_PRELOAD="$driver" ASAN_OPTIONS=detect_leaks=1:verify_asan_link_order=0 \
  LSAN_OPTIONS="suppressions=$PWD/scripts/lsan-mesa.supp:print_suppressions=0" \
  ctest --test-dir "$dir" --output-on-failure --timeout 900 -R "$gl_tests" --no-tests=error
