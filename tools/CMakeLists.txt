# Importers: parse a file into a PolygonSoup, nothing more.
find_package(TinyGLTF REQUIRED)
find_package(draco REQUIRED)
find_package(nlohmann_json REQUIRED)  # the glTF pre-pass reads the JSON before tinygltf does

add_library(inkbake_import STATIC
  import/polygon_soup.cpp
  import/import_any.cpp
  import/format_sniff.cpp
  import/obj.cpp
  import/ply.cpp
  import/off.cpp
  import/stl.cpp
  import/gltf.cpp
  import/gltf_accessor.cpp
  import/gltf_buffer_files.cpp
  import/gltf_container.cpp
  import/gltf_draco.cpp
  import/gltf_geometry.cpp
  import/gltf_json_prepass.cpp
  import/gltf_load.cpp
  import/gltf_primitive.cpp
  import/gltf_rig.cpp
  import/gltf_posed.cpp
  import/gltf_scene.cpp
  import/gltf_transform.cpp
  import/file_bytes.cpp
)
target_include_directories(inkbake_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/import)
find_package(Threads REQUIRED)
target_link_libraries(inkbake_import PUBLIC Threads::Threads inkfin_format
  PRIVATE inkfin_support TinyGLTF::TinyGLTF draco::draco nlohmann_json::nlohmann_json)

# The bake pipeline: weld, subdivide, triangulate, orient, normals, edges, EVOs, curvature and
# direction field, mark seeds, file.
add_library(inkbake_core STATIC
  bake/weld.cpp
  bake/triangulate.cpp
  bake/diagonals.cpp
  bake/normals.cpp
  bake/topology.cpp
  bake/crease_runs.cpp
  bake/crease_candidates.cpp
  bake/corner_normals.cpp
  bake/creases.cpp
  bake/orientation.cpp
  bake/evo.cpp
  bake/subdivide.cpp
  bake/mesh_measures.cpp
  bake/curvature.cpp
  bake/direction_field.cpp
  bake/smoothed_normals.cpp
  bake/poisson_seeds.cpp
  bake/animation_bake.cpp
  bake/bake.cpp
  bake/metadata.cpp
)
target_include_directories(inkbake_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bake)
target_link_libraries(inkbake_core PUBLIC inkbake_import inkfin_format PRIVATE inkfin_support)

# OpenSubdiv 3.5's Debian package ships a CMake config naming static libraries it does not
# install, so find_package(OpenSubdiv) fails: find the shared library and the headers directly.
find_library(INKFIN_OSD_CPU_LIBRARY NAMES osdCPU REQUIRED)
find_path(INKFIN_OSD_INCLUDE_DIR opensubdiv/version.h REQUIRED)
# After find_package(CGAL) a plain find_package(Eigen3) gets CGAL's module without a target:
# ask for the package's own config.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# CHOLMOD (SuiteSparse) factorizes the direction field's system; Debian ships no CMake config
# or pkg-config file for it in bookworm, so the library and header are found directly.
find_library(INKFIN_CHOLMOD_LIBRARY NAMES cholmod REQUIRED)
find_path(INKFIN_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
target_include_directories(inkbake_core SYSTEM PRIVATE ${INKFIN_OSD_INCLUDE_DIR} ${INKFIN_CHOLMOD_INCLUDE_DIR})
target_link_libraries(inkbake_core PRIVATE ${INKFIN_OSD_CPU_LIBRARY} ${INKFIN_CHOLMOD_LIBRARY} Eigen3::Eigen)

find_package(CLI11 CONFIG REQUIRED)

add_executable(inkbake inkbake_main.cpp gltf_buffer_inputs.cpp depfile.cpp)
target_link_libraries(inkbake PRIVATE inkbake_core inkfin_support inkfin_cli CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(emesh emesh_main.cpp emesh_info.cpp emesh_dump.cpp emesh_export.cpp emesh_export_pose.cpp)
target_link_libraries(emesh PRIVATE inkfin_format inkfin_anim inkfin_support inkfin_cli CLI11::CLI11 nlohmann_json::nlohmann_json)
