# inkview: the light runtime. It links the format library, GL (through libepoxy), GLFW, EGL,
# GLM and stb only; never a geometry library.
find_package(PkgConfig REQUIRED)
pkg_check_modules(INKFIN_EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(INKFIN_STB REQUIRED IMPORTED_TARGET stb)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

# Dear ImGui for the window's settings panel: Debian's libimgui-dev ships the library (its font
# code needs stb) and the backends' sources, compiled here into the window (nothing vendored).
find_path(INKFIN_IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(INKFIN_IMGUI_LIBRARY imgui REQUIRED)
find_path(INKFIN_IMGUI_BACKENDS_DIR imgui_impl_glfw.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH REQUIRED)

set(INKFIN_SHADER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shaders)
# Every file the program needs at run time is compiled into it, so it runs from any directory.
set(INKFIN_SHADERS
  fill.vert
  fill.frag
  fin_paper.vert
  fin_pulled.vert
  fin_geometry.vert
  fin_geometry.geom
  fin.frag
  paper_expand.comp
  contour_vertex_values.comp
  contour_extract.comp
  contour_stroke.vert
  contour_stroke.frag
  outline_extract.comp
  outline_link.comp
  marks.vert
  marks.frag
  hatch.vert
  hatch.frag
  blend_normals.comp
  pose_vertices.comp
  pose_evos.comp
  coverage.vert
  coverage.frag
  contour_link.comp
  chain_args.comp
  chain_nodes.comp
  chain_rank.comp
  chain_length.comp
  chain_vote.comp
  chain_support.comp
  chain_joints.comp
  chain_final.comp
  chain_stroke.vert
  chain_stroke.frag
  chain_ids.vert
  chain_ids.frag
)
set(INKFIN_SHADER_INCLUDES fin_common.glsl fin_rule.glsl evo_from_edges.glsl surface_functions.glsl contour_segment.glsl simplify.glsl
  uniform_bindings.glsl frame_block.glsl fill_block.glsl hatch_block.glsl fin_block.glsl
  paper_expand_block.glsl contour_block.glsl marks_block.glsl blend_block.glsl pose_block.glsl
  outline_segments_block.glsl
  chain_block.glsl chain_common.glsl chain_structs.glsl chain_jump_buffers.glsl chain_history.glsl chain_match.glsl chain_offsets.glsl)

set(INKFIN_EMBED_INPUTS)
foreach(shader IN LISTS INKFIN_SHADERS)
  list(APPEND INKFIN_EMBED_INPUTS ${INKFIN_SHADER_DIR}/${shader})
endforeach()
set(INKFIN_STROKE_TEXTURE ${CMAKE_CURRENT_SOURCE_DIR}/../samples/ink_stroke.png)
list(APPEND INKFIN_EMBED_INPUTS ${INKFIN_STROKE_TEXTURE})
set(INKFIN_EMBED_DEPENDS ${INKFIN_EMBED_INPUTS})
foreach(include IN LISTS INKFIN_SHADER_INCLUDES)
  list(APPEND INKFIN_EMBED_DEPENDS ${INKFIN_SHADER_DIR}/${include})
endforeach()

# The shaders with their #include lines resolved: what the program compiles, and what the
# glslangValidator tests check (tests/render reads this property).
set(INKFIN_EXPANDED_SHADER_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders)
set(INKFIN_EXPANDED_SHADERS)
foreach(shader IN LISTS INKFIN_SHADERS)
  list(APPEND INKFIN_EXPANDED_SHADERS ${INKFIN_EXPANDED_SHADER_DIR}/${shader})
endforeach()
set_property(GLOBAL PROPERTY INKFIN_EXPANDED_SHADERS ${INKFIN_EXPANDED_SHADERS})

set(INKFIN_EMBEDDED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp)
string(REPLACE ";" "|" INKFIN_EMBED_ARG "${INKFIN_EMBED_INPUTS}")
add_custom_command(
  OUTPUT ${INKFIN_EMBEDDED_CPP} ${INKFIN_EXPANDED_SHADERS}
  COMMAND ${CMAKE_COMMAND}
    -DINPUTS=${INKFIN_EMBED_ARG}
    -DINCLUDE_DIR=${INKFIN_SHADER_DIR}
    -DEXPANDED_DIR=${INKFIN_EXPANDED_SHADER_DIR}
    -DOUTPUT=${INKFIN_EMBEDDED_CPP}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${INKFIN_EMBED_DEPENDS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding shaders and the stroke texture into the render library"
  VERBATIM)

# The renderer as a library (inkfin/render.h): a baked file on the caller's current GL 4.5
# context. It links the format library, GL (through libepoxy), GLM and stb only; no window, no
# command line. Installed with the package (cmake/inkfinConfig.cmake.in) as inkfin::render.
add_library(inkfin_render STATIC
  render.cpp
  notes.cpp
  camera.cpp
  loaded_mesh.cpp
  gpu_mesh.cpp
  gl_check.cpp
  shader_program.cpp
  stroke_texture.cpp
  pass_fill.cpp
  pass_outline.cpp
  fin_rule.cpp
  outline_segments.cpp
  chained_outline.cpp
  pass_contour.cpp
  stroke_chains.cpp
  depth_copy.cpp
  pass_marks.cpp
  pass_hatch.cpp
  frame_drawer.cpp
  pose_stage.cpp
  pass_timer.cpp
  normal_blend.cpp
  coverage_mask.cpp
  edge_smoothed_normals.cpp
  embedded_lookup.cpp
  ${INKFIN_EMBEDDED_CPP}
)
add_library(inkfin::render ALIAS inkfin_render)
set_target_properties(inkfin_render PROPERTIES EXPORT_NAME render POSITION_INDEPENDENT_CODE ON)
target_include_directories(inkfin_render PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  # The runtime's own headers, for inkview and the tests in this build only; shaders/ for the
  # layouts C++ and GLSL share (contour_segment.glsl).
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${INKFIN_SHADER_DIR}>)
# The public header is C++17 (std::optional): a consumer compiles it as such whatever its default.
target_compile_features(inkfin_render INTERFACE cxx_std_17)
target_link_libraries(inkfin_render
  PUBLIC glm::glm
  PRIVATE inkfin_anim inkfin_format inkfin_support PkgConfig::INKFIN_EPOXY PkgConfig::INKFIN_STB)

# The parts of inkview without GL (command line, window controls): unit-tested without a context.
add_library(inkview_logic STATIC
  options.cpp
  settings_table.cpp
  frame_names.cpp
  file_watch.cpp
  window_controls.cpp
  clip_playback.cpp
  clip_choice.cpp
  view_camera.cpp
)
target_link_libraries(inkview_logic PUBLIC inkfin_render glm::glm PRIVATE inkfin_cli CLI11::CLI11)

# inkview's two ways to run (headless, window) and what only they need: contexts, an offscreen
# target, PNG, video (through ffmpeg) and segment output. A library so the render tests can make a context in-process.
add_library(inkview_app STATIC
  context_egl.cpp
  context_glfw.cpp
  framebuffer.cpp
  msaa_limit.cpp
  segment_dump.cpp
  chain_dump.cpp
  png_writer.cpp
  child_process.cpp
  ffmpeg_encoder.cpp
  frame_sequence.cpp
  frame_series.cpp
  drop_bake.cpp
  headless_app.cpp
  window_app.cpp
  settings_panel.cpp
)
target_link_libraries(inkview_app
  PUBLIC inkview_logic inkfin_render inkfin_anim inkfin_format inkfin_support inkfin_cli
  PRIVATE PkgConfig::INKFIN_EPOXY PkgConfig::INKFIN_STB glfw glm::glm)

# The two backends, as their authors wrote them (so not held to our warnings). The GL one finds
# its functions through libepoxy, as the rest of inkview does, instead of its own loader.
add_library(inkview_imgui STATIC
  ${INKFIN_IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
  ${INKFIN_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
target_include_directories(inkview_imgui SYSTEM PUBLIC ${INKFIN_IMGUI_INCLUDE_DIR} ${INKFIN_IMGUI_INCLUDE_DIR}/backends)
target_compile_definitions(inkview_imgui PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(inkview_imgui PRIVATE -w -include epoxy/gl.h)
target_link_libraries(inkview_imgui PUBLIC ${INKFIN_IMGUI_LIBRARY} PkgConfig::INKFIN_STB PRIVATE PkgConfig::INKFIN_EPOXY glfw)
set_target_properties(inkview_imgui PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(inkview_app PRIVATE inkview_imgui)

add_executable(inkview main.cpp)
target_link_libraries(inkview PRIVATE inkview_app)

# Regenerates samples/ink_stroke.png (deterministic; the PNG is committed, so this is only
# built on request: `ninja inkfin_make_ink_stroke`).
add_executable(inkfin_make_ink_stroke EXCLUDE_FROM_ALL tools/make_ink_stroke.cpp)
target_link_libraries(inkfin_make_ink_stroke PRIVATE PkgConfig::INKFIN_STB)
