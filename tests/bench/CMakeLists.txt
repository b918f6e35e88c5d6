# Benchmarks (Google Benchmark). Not part of ctest's timing: numbers are printed, never asserted.
find_package(benchmark REQUIRED)
add_executable(bench_bake bake_bench.cpp)
target_link_libraries(bench_bake PRIVATE inkbake_core inkfin_test_support benchmark::benchmark)

# The floors scripts/bench.py compares against: reading bytes, and tinyobjloader's OBJ parse.
add_executable(bench_floor bench_floor.cpp)
# The smoke run measures against it, so a test build without it fails to configure.
find_package(tinyobjloader QUIET)
if(NOT tinyobjloader_FOUND)
  message(FATAL_ERROR "tinyobjloader not found (Debian: libtinyobjloader-dev): the benchmark's floor needs it; "
                      "scripts/install-deps.sh --tests installs it")
endif()
target_link_libraries(bench_floor PRIVATE tinyobjloader::tinyobjloader)
target_compile_definitions(bench_floor PRIVATE INKFIN_HAVE_TINYOBJLOADER)

# The benchmark command in its small mode, so that it cannot rot (tests/bench/check_bench_smoke.py).
# Debian's python3 first: that is where python3-matplotlib installs.
find_program(INKFIN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(INKFIN_PYTHON3 NAMES python3)
if(NOT INKFIN_PYTHON3)
  message(FATAL_ERROR "python3 not found (Debian: python3): the benchmark's smoke test needs it; "
                      "scripts/install-deps.sh --tests installs it")
endif()
if(TARGET inkview)
  add_test(NAME bench.smoke
    COMMAND ${INKFIN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_smoke.py
            ${CMAKE_SOURCE_DIR}/scripts/bench.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_BINARY_DIR}/bench-smoke)
  set_tests_properties(bench.smoke PROPERTIES TIMEOUT 600 ${INKFIN_TEST_TMP_PROPERTIES})
endif()
