# The programs as users run them: exit codes, messages, atomic output, and every mesh of the
# shared test data counted independently.
find_package(nlohmann_json REQUIRED)
inkfin_add_gtest(test_cli
  SOURCES
    independent_count.cpp
    cli_support.cpp
    inkbake_cli_test.cpp
    emesh_cli_test.cpp
    emesh_metadata_cli_test.cpp
    testdata_real_test.cpp
    testdata_bad_test.cpp
    testdata_gltf_test.cpp
    surface_cli_test.cpp
    kill_during_write_test.cpp
    usage_messages_test.cpp
    depfile_test.cpp
    hard_edges_cli_test.cpp
    emesh_export_time_test.cpp
  LIBS nlohmann_json::nlohmann_json inkfin_format)
add_dependencies(test_cli inkbake emesh)
# The git the build's revision came from (empty when there was none), to check --version against.
if(GIT_FOUND)
  target_compile_definitions(test_cli PRIVATE INKFIN_GIT="${GIT_EXECUTABLE}")
else()
  target_compile_definitions(test_cli PRIVATE INKFIN_GIT="")
endif()

# What the three programs may write to: never an input, a device, a FIFO, a socket or a folder;
# symlinks written through; modes kept; "-" as standard output.
inkfin_add_gtest(test_output_safety SOURCES output_safety_test.cpp LIBS inkfin_format)
add_dependencies(test_output_safety inkbake emesh)
if(TARGET inkview)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(INKFIN_OUTPUT_TEST_STB REQUIRED IMPORTED_TARGET stb)
  target_link_libraries(test_output_safety PRIVATE PkgConfig::INKFIN_OUTPUT_TEST_STB)
  target_compile_definitions(test_output_safety PRIVATE INKFIN_TEST_HAVE_INKVIEW=1)
  add_dependencies(test_output_safety inkview)
endif()
