# Format library tests, built twice: normally, and with AddressSanitizer + UBSan compiled into
# the library's own sources, so truncation and bit-flip sweeps prove the reader never reads
# outside its buffer.
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

set(FORMAT_TEST_SOURCES
  sample_files.cpp
  xxh64_test.cpp
  roundtrip_test.cpp
  corruption_test.cpp
  version_test.cpp
  golden_test.cpp
  surface_sections_test.cpp
  render_sections_test.cpp
  animation_sections_test.cpp
  smoothed_normals_test.cpp
  mapped_file_test.cpp
  large_file_test.cpp
  rule_mesh.cpp
  validator_rules_test.cpp
  json_text_test.cpp
)
# mapped_file_test reads a file truncated under its map, which needs the programs' SIGBUS guard
# (support/truncation_guard.h): support is linked, and built into the ASan copy too.
inkfin_add_gtest(test_format SOURCES ${FORMAT_TEST_SOURCES} LIBS inkfin_format inkfin_support PkgConfig::XXHASH)

get_target_property(FORMAT_SOURCES inkfin_format SOURCES)
list(TRANSFORM FORMAT_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/../../format/)
get_target_property(SUPPORT_SOURCES inkfin_support SOURCES)
list(TRANSFORM SUPPORT_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/../../support/)
inkfin_add_gtest(test_format_asan SOURCES ${FORMAT_TEST_SOURCES} ${FORMAT_SOURCES} ${SUPPORT_SOURCES}
                 LIBS PkgConfig::XXHASH TEST_PREFIX "asan.")
target_include_directories(test_format_asan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../format
                           ${CMAKE_CURRENT_SOURCE_DIR}/../../support)
if(NOT INKFIN_SANITIZE)
  target_compile_options(test_format_asan PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(test_format_asan PRIVATE -fsanitize=address,undefined)
endif()
