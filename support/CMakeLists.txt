# What the programs share that is not the file contract: how a process sets itself up (the
# huge-page re-exec, the SIGBUS truncation guard), how many threads it may use (INKFIN_THREADS),
# and the bake's threading helpers. It uses format (the guard watches emesh::MappedFile maps
# through the hook format offers); format never uses it.
add_library(inkfin_support STATIC
  huge_pages.cpp
  truncation_guard.cpp
  thread_count.cpp
  parallel.cpp
)
# Installed only as a part of the render library's link (its headers are not), so that a static
# inkfin::render links anywhere.
set_target_properties(inkfin_support PROPERTIES EXPORT_NAME support POSITION_INDEPENDENT_CODE ON)
target_include_directories(inkfin_support PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
find_package(Threads REQUIRED)
target_link_libraries(inkfin_support PUBLIC Threads::Threads PRIVATE inkfin_format)
