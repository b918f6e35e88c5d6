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
target_include_directories(inkfin_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(inkfin_support PUBLIC Threads::Threads PRIVATE inkfin_format)
