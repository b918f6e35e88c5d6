#!/usr/bin/env bash
# The whole test suite on a fresh Debian machine: installs what is missing, builds, runs ctest.
# Tests that read ../shared/testdata are skipped when it is absent.
#   scripts/test.sh              Release build in build/, warnings as errors
#   scripts/test.sh --sanitize   the same suite built with AddressSanitizer + UBSan in build-asan/
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh" --tests
if [[ "${1:-}" == "--sanitize" ]]; then
  export INKFIN_BUILD_DIR=${INKFIN_BUILD_DIR:-$root/build-asan}
  # Leaks are not what this run hunts (Mesa's llvmpipe keeps a few allocations to exit);
  # out-of-bounds accesses and undefined behaviour abort the test that hits them.
  export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  "$root/scripts/build.sh" -DINKFIN_BUILD_TESTS=ON -DINKFIN_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
else
  "$root/scripts/build.sh" -DINKFIN_BUILD_TESTS=ON -DINKFIN_WERROR=ON
fi
build=${INKFIN_BUILD_DIR:-$root/build}
cd "$build"
ctest --output-on-failure --parallel "$(nproc)" --timeout 900
# The malformed-input table (tests/malformed) that the run just produced.
[[ -f malformed-inputs.md ]] && { echo; cat malformed-inputs.md; }
