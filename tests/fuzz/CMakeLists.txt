# libFuzzer targets, built only with -DINKFIN_FUZZ=ON under clang (scripts/fuzz.sh does that).
# Every library of the tree is instrumented (see the top-level CMakeLists.txt); these link the
# fuzzer's main.
add_executable(fuzz_emesh fuzz_emesh.cpp)
target_link_libraries(fuzz_emesh PRIVATE inkfin_format)
target_link_options(fuzz_emesh PRIVATE -fsanitize=fuzzer)
# The same reader with every hash recomputed after each mutation, so mutations reach the checks
# of the payloads (vertices, edges against triangles, field, seeds, metadata).
add_executable(fuzz_emesh_rehashed fuzz_emesh_rehashed.cpp)
target_link_libraries(fuzz_emesh_rehashed PRIVATE inkfin_format)
target_link_options(fuzz_emesh_rehashed PRIVATE -fsanitize=fuzzer)

# One importer target per input kind: the bytes go to a file with that extension, so the whole
# import path (reading, sniffing, parsing) is what gets fuzzed.
foreach(kind obj ply off stl gltf glb)
  add_executable(fuzz_${kind} fuzz_import.cpp)
  target_compile_definitions(fuzz_${kind} PRIVATE FUZZ_EXTENSION=".${kind}")
  target_link_libraries(fuzz_${kind} PRIVATE inkbake_core)
  target_link_options(fuzz_${kind} PRIVATE -fsanitize=fuzzer)
endforeach()
