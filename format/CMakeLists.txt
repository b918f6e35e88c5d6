# The format library: the file contract (reading, writing, validating .emesh), standard library
# (and POSIX) only, so the runtime can link it freely. What a program does around it (signal
# handlers, re-exec for huge pages, INKFIN_THREADS) is in support/, which this never links.
# The library does start threads of its own (std::thread: writing in pieces, validating, hashing),
# because how a section's pieces are hashed in order is part of writing the file; how many is the
# caller's to say (WriteInput::threads, HashCheck's count; 0: one per core).
add_library(inkfin_format STATIC
  errors.cpp
  xxh64.cpp
  read.cpp
  read_animation.cpp
  octahedral.cpp
  validate.cpp
  validate_layout.cpp
  validate_vertices.cpp
  validate_topology.cpp
  validate_metadata.cpp
  validate_surface.cpp
  validate_render.cpp
  validate_animation.cpp
  json_text.cpp
  write.cpp
  write_animation_check.cpp
  write_file.cpp
  atomic_file.cpp
  output_path.cpp
  mapped_file.cpp
  verify_hashes.cpp
)
add_library(inkfin::format ALIAS inkfin_format)
target_compile_features(inkfin_format INTERFACE cxx_std_17)  # emesh.h is C++17
set_target_properties(inkfin_format PROPERTIES EXPORT_NAME format POSITION_INDEPENDENT_CODE ON)
# Installed as <prefix>/include/inkfin/format/: `#include <inkfin/format/emesh.h>`.
target_include_directories(inkfin_format PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)
target_link_libraries(inkfin_format PUBLIC Threads::Threads)
