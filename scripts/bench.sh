#!/usr/bin/env bash
# The benchmark on a fresh Debian machine: installs what it compares against (tinyobjloader,
# gltfpack, Blender, matplotlib), builds, and runs scripts/bench.py, which prints the Markdown
# tables and writes bench-out/bench.md and bench-out/bench.png. Arguments go to bench.py
# (--small for a quick run, --max-level N for fewer sizes; see scripts/bench.py --help).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh" --bench
# The same configuration as scripts/test.sh, so the two share one build folder.
"$root/scripts/build.sh" -DINKFIN_BUILD_TESTS=ON -DINKFIN_WERROR=ON
build=${INKFIN_BUILD_DIR:-$root/build}
# Every program in the comparison gets huge pages for its large allocations, as inkbake and
# inkview ask for themselves (support/huge_pages.h): the baselines are given the same footing.
export GLIBC_TUNABLES=${GLIBC_TUNABLES:+$GLIBC_TUNABLES:}glibc.malloc.hugetlb=1
exec /usr/bin/python3 "$root/scripts/bench.py" --bin "$build/bin" "$@"
