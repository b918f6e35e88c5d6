#!/usr/bin/env bash
# Runs each libFuzzer target for a while, seeded from tests/ and ../shared/testdata.
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET (default 60)] [TARGET ...]
#   targets: emesh emesh_rehashed obj ply off stl gltf glb (default: all)
#   emesh_rehashed recomputes every hash after each mutation, so it fuzzes the checks behind them.
# Exits non-zero when a target finds a crash; the input is left in build-fuzz/artifacts/.
# Turn every crash into a regression test: copy it to tests/fuzz/regressions/<target>/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(emesh emesh_rehashed obj ply off stl gltf glb)

"$root/scripts/install-deps.sh"
missing=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""; [[ $(id -u) -eq 0 ]] || sudo="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build=$root/build-fuzz
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DINKFIN_FUZZ=ON -DINKFIN_BUILD_TESTS=OFF -DINKFIN_BUILD_RUNTIME=OFF >/dev/null
cmake --build "$build" --parallel "$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}")

testdata=$root/../shared/testdata
seed() {  # seed TARGET DIR: copies the seed files for TARGET into DIR
  local target=$1 dir=$2 ext
  mkdir -p "$dir"
  case $target in
    # Valid small files: the golden cube and tests/fuzz/seeds/emesh (boundary, non-manifold,
    # inconsistent edges, FELD and SEED, baked by inkbake; RVTX, RMAP and RTRI, written by
    # tests/format/render_sections_test.cpp; the 1.4 animation sections, written by
    # tests/format/animation_sections_test.cpp).
    emesh|emesh_rehashed) find "$root/tests" -name '*.emesh' -size -64k -exec cp {} "$dir/" \; ;;
    *) ext=$target
       find "$root/samples" "$root/tests" -name "*.$ext" -size -256k -exec cp {} "$dir/" \; 2>/dev/null || true
       [[ -d $testdata ]] && find "$testdata" -name "*.$ext" -size -256k -exec cp {} "$dir/" \; 2>/dev/null || true ;;
  esac
  [[ -d $root/tests/fuzz/regressions/$target ]] && cp "$root/tests/fuzz/regressions/$target/"* "$dir/" 2>/dev/null || true
}

status=0
printf '| target | seconds | executions | result |\n|---|---:|---:|---|\n' > "$build/fuzz-report.md"
for t in "${targets[@]}"; do
  corpus=$build/corpus/$t
  seed "$t" "$corpus"
  mkdir -p "$build/artifacts/$t"
  log=$build/fuzz_$t.log
  if "$build/bin/fuzz_$t" "$corpus" -max_total_time="$seconds" -max_len=65536 -timeout=20 \
       -rss_limit_mb=2048 -artifact_prefix="$build/artifacts/$t/" -print_final_stats=1 >"$log" 2>&1; then
    result=clean
  else
    result="CRASH: see $build/artifacts/$t/"
    status=1
    tail -n 30 "$log"
  fi
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")
  printf '| %s | %s | %s | %s |\n' "$t" "$seconds" "$runs" "$result" | tee -a "$build/fuzz-report.md"
done
echo "fuzz report: $build/fuzz-report.md"
exit $status
