# The bake pipeline on polygon soups built in the tests: exact counts, topology, orientation,
# normals, welding, repair of bad data, and the round trip through the file.
inkfin_add_gtest(test_bake
  SOURCES
    soup_builders.cpp
    counts_test.cpp
    topology_test.cpp
    repair_test.cpp
    roundtrip_test.cpp
    subdivide_test.cpp
    field_test.cpp
    seeds_test.cpp
    crease_runs_test.cpp
    corner_normals_test.cpp
    smoothed_normals_test.cpp
  LIBS inkbake_core)
