# The test suite. Each folder owns its own CMakeLists.txt and registers its tests with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

# ../shared/testdata sits beside the checkout in CI and for developers, not on a user's machine:
# tests that read it skip themselves (GTEST_SKIP) when it is absent.
get_filename_component(INKFIN_TESTDATA_DIR "${CMAKE_SOURCE_DIR}/../shared/testdata" ABSOLUTE)
set(INKFIN_TESTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# Every test runs with TMPDIR set to one folder of the build tree, made empty before the suite
# and checked empty after it (tests.temp_left_empty): a test that leaves a temporary file or
# folder behind fails the run, and tests never write to the machine's own /tmp.
set(INKFIN_TEST_TMPDIR "${CMAKE_BINARY_DIR}/test-tmp")
set(INKFIN_TEST_TMP_PROPERTIES ENVIRONMENT "TMPDIR=${INKFIN_TEST_TMPDIR}" FIXTURES_REQUIRED inkfin_test_tmp)
add_test(NAME tests.temp_prepare COMMAND ${CMAKE_COMMAND}
  -DDIR=${INKFIN_TEST_TMPDIR} -DMODE=prepare -P ${CMAKE_CURRENT_SOURCE_DIR}/test_tmp.cmake)
set_tests_properties(tests.temp_prepare PROPERTIES FIXTURES_SETUP inkfin_test_tmp)
add_test(NAME tests.temp_left_empty COMMAND ${CMAKE_COMMAND}
  -DDIR=${INKFIN_TEST_TMPDIR} -DMODE=check -P ${CMAKE_CURRENT_SOURCE_DIR}/test_tmp.cmake)
set_tests_properties(tests.temp_left_empty PROPERTIES FIXTURES_CLEANUP inkfin_test_tmp)

# inkfin_add_gtest(NAME SOURCES... [LIBS ...] [TEST_PREFIX P]): a GoogleTest executable that knows where the
# test data, the project's own test files and the built programs are.
# Helpers for tests that run the built programs (tests/common/run_command.h).
add_library(inkfin_test_support STATIC common/run_command.cpp common/test_meshes_obj.cpp)
target_compile_definitions(inkfin_test_support PRIVATE INKFIN_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
target_include_directories(inkfin_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)

function(inkfin_add_gtest name)
  cmake_parse_arguments(ARG "" "TEST_PREFIX" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main inkfin_test_support ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${INKFIN_TESTS_DIR}/common)
  target_compile_definitions(${name} PRIVATE
    INKFIN_TESTDATA_DIR="${INKFIN_TESTDATA_DIR}"
    INKFIN_TESTS_DIR="${INKFIN_TESTS_DIR}"
    INKFIN_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  # Test names are unique (CTest's fixtures go wrong on two tests of one name): a second build
  # of the same tests takes a prefix.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${ARG_TEST_PREFIX}"
                       PROPERTIES ${INKFIN_TEST_TMP_PROPERTIES})
endfunction()

add_subdirectory(format)
if(TARGET inkfin_anim)
  add_subdirectory(anim)
endif()
if(INKFIN_BUILD_TOOLS)
  add_subdirectory(import)
  add_subdirectory(gltf)
  add_subdirectory(bake)
  add_subdirectory(cli)
  add_subdirectory(bench)
  add_subdirectory(malformed)
endif()
if(INKFIN_BUILD_RUNTIME AND INKFIN_BUILD_TOOLS)
  add_subdirectory(render)
  add_subdirectory(install)
endif()
