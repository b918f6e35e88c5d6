# The CPU pose evaluator (anim/pose.h) against answers worked out by hand, on Rigs and Views built
# in the tests (no bake, no file).
inkfin_add_gtest(test_anim
  SOURCES
    sampler_test.cpp
    skeleton_test.cpp
    pose_mesh_test.cpp
    rig_test.cpp
  LIBS inkfin_anim)
