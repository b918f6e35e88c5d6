# A project of someone else's: finds the installed package, links both libraries and bakes its
# models at build time (tests/install/install_test.sh drives it).
cmake_minimum_required(VERSION 3.20)
project(inkfin_consumer LANGUAGES CXX)

find_package(inkfin 0.1 REQUIRED)

add_executable(consumer_info info.cpp)
target_compile_features(consumer_info PRIVATE cxx_std_17)
target_link_libraries(consumer_info PRIVATE inkfin::format inkfin::render)

inkfin_bake(consumer_models
  SOURCES ${MODELS_DIR}/spot.obj ${MODELS_DIR}/tetrahedron.gltf
  OPTIONS --field --marks 300
  OUTPUT_DIRECTORY baked)
