#!/usr/bin/env bash
# The whole test suite on a fresh Debian machine: installs what is missing, builds, runs ctest.
# Tests that read ../shared/testdata are skipped when it is absent.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh" --tests
"$root/scripts/build.sh" -DINKFIN_BUILD_TESTS=ON -DINKFIN_WERROR=ON
build=${INKFIN_BUILD_DIR:-$root/build}
cd "$build"
ctest --output-on-failure --parallel "$(nproc)" --timeout 600
