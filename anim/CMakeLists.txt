# The CPU pose evaluator (pose.h): a baked file's clips evaluated into skin matrices and morph
# weights, and the mesh posed with them. The format library and GLM (header-only) only, so
# the tools and the runtime can both link it.
find_package(glm REQUIRED)
add_library(inkfin_anim STATIC
  rig.cpp
  sampler.cpp
  skeleton.cpp
  pose_mesh.cpp
)
# "anim/pose.h" from the project's root (the runtime), "pose.h" within; a static library exported
# with the renderer, which links it privately: no installed headers.
target_include_directories(inkfin_anim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                              $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(inkfin_anim PUBLIC inkfin_format glm::glm)
set_target_properties(inkfin_anim PROPERTIES POSITION_INDEPENDENT_CODE ON)
