# The importers' unit tests (OBJ, PLY, OFF, STL, the dispatcher and the shared pieces), and
# against ../shared/testdata where it exists.
inkfin_add_gtest(test_import
  SOURCES
    obj_test.cpp
    obj_chunks_test.cpp
    ply_test.cpp
    off_test.cpp
    stl_test.cpp
    import_any_test.cpp
    shared_pieces_test.cpp
    testdata_test.cpp
  LIBS inkbake_import inkfin_support)

# Not a test: timings by hand, `import_timing -n 20 FILE...`.
add_executable(import_timing import_timing.cpp)
target_link_libraries(import_timing PRIVATE inkbake_import)
