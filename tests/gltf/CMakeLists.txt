# The glTF importer's tests: sample models, primitive modes, accessors, the scene graph, and bad
# input (cut, corrupted and malformed files). The tests write small glTF files with nlohmann/json.
find_package(nlohmann_json 3 REQUIRED)

inkfin_add_gtest(test_gltf
  SOURCES
    gltf_test_support.cpp
    gltf_samples_test.cpp
    gltf_modes_test.cpp
    gltf_accessor_test.cpp
    gltf_scene_test.cpp
    gltf_container_test.cpp
    gltf_buffers_test.cpp
    gltf_draco_test.cpp
    gltf_bad_files_test.cpp
  LIBS inkbake_import nlohmann_json::nlohmann_json
)

# Animated glTF through the whole bake into format 1.4 (the bake pipeline and the format).
inkfin_add_gtest(test_gltf_bake
  SOURCES
    gltf_test_support.cpp
    gltf_animation_bake_test.cpp
  LIBS inkbake_core nlohmann_json::nlohmann_json
)

# `emesh export --time` of the animated samples against a pose worked out from the glTF file by
# the test's own reader and glTF 2.0 math (no inkfin code), so it runs the built programs.
inkfin_add_gtest(test_gltf_pose_export
  SOURCES
    independent_gltf_pose.cpp
    gltf_pose_export_test.cpp
  LIBS nlohmann_json::nlohmann_json
)
add_dependencies(test_gltf_pose_export inkbake emesh)
