# The format library: standard library (and POSIX) only, so the runtime can link it freely.
add_library(inkfin_format STATIC
  errors.cpp
  xxh64.cpp
  read.cpp
  validate.cpp
  validate_layout.cpp
  validate_vertices.cpp
  validate_topology.cpp
  validate_metadata.cpp
  validate_surface.cpp
  json_text.cpp
  write.cpp
  write_file.cpp
  atomic_file.cpp
  output_path.cpp
  huge_pages.cpp
  mapped_file.cpp
  verify_hashes.cpp
  thread_count.cpp
)
target_include_directories(inkfin_format PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(inkfin_format PUBLIC Threads::Threads)
