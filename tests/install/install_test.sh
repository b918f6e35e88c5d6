#!/usr/bin/env bash
# The package as a user gets it: install the build into a fresh prefix, then build a separate
# project against it (tests/install/consumer) with one generator, and check that
#   - it configures, builds and links inkfin::format and inkfin::render;
#   - inkfin_bake() bakes each model into a valid file (the tetrahedron's counts are known);
#   - a second build does nothing; touching a model, or a glTF's .bin, re-bakes that one only;
#   - samples/embed builds from the install and draws a few frames under Xvfb (--embed).
# Usage: install_test.sh BUILD_DIR SOURCE_DIR GENERATOR [--embed]
set -euo pipefail
build=$1 source=$2 generator=$3 embed=${4:-}
work=$(mktemp -d "${TMPDIR:-/tmp}/inkfin-install.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "install_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" >/dev/null
for f in bin/inkbake bin/emesh bin/inkview include/inkfin/render.h include/inkfin/failure.h \
         include/inkfin/format/emesh.h lib/cmake/inkfin/inkfinConfig.cmake lib/cmake/inkfin/inkfinBake.cmake; do
  [[ -f $work/prefix/$f ]] || fail "the install has no $f"
done

mkdir "$work/models"
cp "$source/samples/spot.obj" "$work/models/"
python3 "$source/tests/install/make_tetrahedron.py" "$work/models"

consumer=$work/consumer
cmake -S "$source/tests/install/consumer" -B "$consumer" -G "$generator" \
      -DCMAKE_PREFIX_PATH="$work/prefix" -DMODELS_DIR="$work/models" >"$work/configure.log" 2>&1 \
  || { cat "$work/configure.log"; fail "the consumer project does not configure"; }

# How many models a build baked (each bake prints "Baking <source>" in either generator).
build_and_count() {
  cmake --build "$consumer" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "the consumer does not build"; }
  grep -c "Baking " "$work/build.log" || true
}
expect_bakes() {  # expect_bakes N WHAT
  local got
  got=$(build_and_count)
  [[ $got == "$1" ]] || { cat "$work/build.log"; fail "$2: $got bakes, expected $1"; }
}

expect_bakes 2 "the first build"
info=$("$consumer/consumer_info" "$consumer/baked/spot.emesh" "$consumer/baked/tetrahedron.emesh")
echo "$info"
grep -q "spot.emesh: valid, .*field yes, marks yes" <<<"$info" || fail "spot did not bake with its field and marks"
grep -q "tetrahedron.emesh: valid, 4 vertices, 4 triangles, 6 edges" <<<"$info" \
  || fail "the tetrahedron's counts are not 4, 4, 6"
"$work/prefix/bin/emesh" validate "$consumer/baked/tetrahedron.emesh" >/dev/null || fail "emesh validate refuses the bake"

expect_bakes 0 "a second build"
sleep 1  # a coarse file clock must see the touch as newer
touch "$work/models/spot.obj"
expect_bakes 1 "after touching spot.obj"
grep -q "Baking .*spot.obj" "$work/build.log" || fail "touching spot.obj re-baked something else"
touch "$work/models/tetrahedron.bin"
expect_bakes 1 "after touching tetrahedron.bin"
grep -q "Baking .*tetrahedron.gltf" "$work/build.log" || fail "touching the .bin did not re-bake its glTF"
expect_bakes 0 "a build after those"

if [[ $embed == --embed ]]; then
  cmake -S "$source/samples/embed" -B "$work/embed" -G "$generator" -DCMAKE_PREFIX_PATH="$work/prefix" \
        >"$work/embed.log" 2>&1 && cmake --build "$work/embed" >>"$work/embed.log" 2>&1 \
    || { cat "$work/embed.log"; fail "samples/embed does not build from the install"; }
  out=$(xvfb-run -a -s "-screen 0 1024x768x24" "$work/embed/inkfin_embed" "$work/embed/spot.emesh" --frames 5)
  echo "$out"
  grep -q "drew .*spot.emesh (5856 triangles)" <<<"$out" || fail "samples/embed did not draw"
fi
echo "install_test: $generator: all checks passed"
