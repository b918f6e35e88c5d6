# A program of your own that draws a baked model with the inkfin renderer, against the installed
# package:
#   cmake -S samples/embed -B build-embed -DCMAKE_PREFIX_PATH=<inkfin's install prefix>
#   cmake --build build-embed && build-embed/inkfin_embed build-embed/spot.emesh
cmake_minimum_required(VERSION 3.20)
project(inkfin_embed LANGUAGES CXX)

find_package(inkfin 0.1 REQUIRED)
find_package(glfw3 3.3 REQUIRED)

add_executable(inkfin_embed main.cpp)
target_compile_features(inkfin_embed PRIVATE cxx_std_17)
target_link_libraries(inkfin_embed PRIVATE inkfin::render glfw)

# The model is baked at build time, next to the program; touching spot.obj bakes it again.
inkfin_bake(inkfin_embed_models SOURCES ../spot.obj OPTIONS --field --marks 3000)
