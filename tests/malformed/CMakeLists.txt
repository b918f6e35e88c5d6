# Malformed inputs of every kind and format, each run in its own process; prints the table of
# outcomes and writes it to <build>/malformed-inputs.md.
find_package(nlohmann_json 3 REQUIRED)

inkfin_add_gtest(test_malformed
  SOURCES
    malformed_cases.cpp
    malformed_inputs_test.cpp
    ${INKFIN_TESTS_DIR}/gltf/gltf_test_support.cpp
    ${INKFIN_TESTS_DIR}/format/sample_files.cpp
  LIBS inkbake_core inkbake_import inkfin_format nlohmann_json::nlohmann_json
)
target_include_directories(test_malformed PRIVATE ${INKFIN_TESTS_DIR}/gltf ${INKFIN_TESTS_DIR}/format)
target_compile_definitions(test_malformed PRIVATE INKFIN_MALFORMED_REPORT="${CMAKE_BINARY_DIR}/malformed-inputs.md")
