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
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli inkbake emesh)
