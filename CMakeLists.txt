cmake_minimum_required(VERSION 3.20)
project(inkfin VERSION 0.1.0 LANGUAGES C CXX)

# Every option carries the project's prefix.
option(INKFIN_BUILD_TOOLS "Build inkbake and emesh (needs the geometry libraries)" ON)
option(INKFIN_BUILD_RUNTIME "Build inkview (needs GLFW, libepoxy, EGL, GLM)" ON)
option(INKFIN_BUILD_TESTS "Build the test suite" ON)
option(INKFIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(INKFIN_WERROR "Treat warnings as errors" OFF)
option(INKFIN_FUZZ "Build libFuzzer targets (clang; instruments everything with ASan + UBSan)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The command-line contract: programs land in <build dir>/bin/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra)
add_compile_definitions(INKFIN_VERSION="${PROJECT_VERSION}")
if(INKFIN_WERROR)
  add_compile_options(-Werror)
endif()
if(INKFIN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "INKFIN_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(INKFIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
add_subdirectory(format)
add_subdirectory(support)
# The pose evaluator needs GLM, which the format library alone does not: built for the programs.
if(INKFIN_BUILD_TOOLS OR INKFIN_BUILD_RUNTIME)
  add_subdirectory(anim)
endif()

# What the three command lines share (cli/): the --version text and the number checks. The revision comes from a
# source generated at every build and rewritten only when `git describe` changes: a commit
# recompiles one file, not the project (a compile definition would rebuild everything).
find_package(Git QUIET)
set(INKFIN_REVISION_SOURCE ${CMAKE_BINARY_DIR}/generated/revision.cpp)
add_custom_target(inkfin_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${INKFIN_REVISION_SOURCE}
          "-DGIT=${GIT_EXECUTABLE}" -P ${CMAKE_SOURCE_DIR}/cli/write_revision.cmake
  BYPRODUCTS ${INKFIN_REVISION_SOURCE}
  VERBATIM)
add_library(inkfin_cli STATIC cli/version.cpp cli/fail.cpp cli/progress.cpp ${INKFIN_REVISION_SOURCE})
add_dependencies(inkfin_cli inkfin_revision)
target_include_directories(inkfin_cli PUBLIC ${CMAKE_SOURCE_DIR}/cli ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(inkfin_cli PRIVATE inkfin_format)
if(INKFIN_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(INKFIN_BUILD_RUNTIME)
  add_subdirectory(runtime)
endif()
include(cmake/install.cmake)
if(INKFIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(INKFIN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
