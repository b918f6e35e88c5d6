# Render tests: the render library called in-process (in_process.h) on Mesa's llvmpipe, and
# inkview run as a program (headless, and in a window under Xvfb) where the program itself is
# what is tested: its errors, its PNG against stored images, and that it draws what the library
# draws. Pictures are checked against geometry.
find_package(PkgConfig REQUIRED)
pkg_check_modules(INKFIN_TEST_STB REQUIRED IMPORTED_TARGET stb)

# Pictures as plain pixels (picture.h) and their shape figures (picture_shapes.h): no GL, so the
# measuring tool and its unit tests build and run without the render library.
add_library(inkfin_test_picture STATIC picture.cpp picture_shapes.cpp)
target_include_directories(inkfin_test_picture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(inkfin_test_picture PUBLIC PkgConfig::INKFIN_TEST_STB)
inkfin_add_gtest(test_picture_shapes SOURCES picture_shapes_test.cpp LIBS inkfin_test_picture)
# measure_shapes: the figures of one model's renders as JSON, for scripts/measure_simplify.sh.
add_executable(measure_shapes measure_shapes.cpp)
target_link_libraries(measure_shapes PRIVATE inkfin_test_picture)

# inkview --dump-strokes files read back (stroke_dump.h) and their coherence figures
# (stroke_metrics.h: texture slide, stroke lifetime, short pieces): no GL and nothing of the
# renderer, a second implementation of scripts/stroke_coherence.py's definitions, which
# test_stroke_metrics holds against the script.
find_package(nlohmann_json 3 REQUIRED)
add_library(inkfin_test_strokes STATIC stroke_dump.cpp stroke_metrics.cpp)
target_include_directories(inkfin_test_strokes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(inkfin_test_strokes PRIVATE nlohmann_json::nlohmann_json)
inkfin_add_gtest(test_stroke_metrics SOURCES stroke_metrics_test.cpp
  LIBS inkfin_test_strokes nlohmann_json::nlohmann_json)

# The meshes made in code (test_meshes.h), for the render tests and write_scan_sphere.
add_library(inkfin_test_meshes STATIC test_meshes.cpp scan_noise.cpp)
target_include_directories(inkfin_test_meshes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(inkfin_test_meshes PUBLIC inkfin_format)
# write_scan_sphere: issue 13's noisy sphere (and the clean one) as OBJ, for scripts/measure_simplify.sh.
add_executable(write_scan_sphere write_scan_sphere.cpp)
target_link_libraries(write_scan_sphere PRIVATE inkfin_test_meshes)
# scripts/measure_simplify.sh on the scan sphere at a small size, so that the script and its
# tools cannot rot; --before-simplify until inkbake has --simplify (issue 13).
add_test(NAME render.measure_simplify_smoke
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/measure_simplify.sh --build ${CMAKE_BINARY_DIR}
          --before-simplify --size 256x256 scan_sphere)
set_tests_properties(render.measure_simplify_smoke PROPERTIES
  PASS_REGULAR_EXPRESSION "scan_sphere +exact +[0-9]+ +[0-9]+ +[0-9]+ +[0-9]+ +1\\.0000 +[01]\\.[0-9]+"
  ${INKFIN_TEST_TMP_PROPERTIES})

inkfin_add_gtest(test_render
  SOURCES
    render_harness.cpp
    in_process.cpp
    program_matches_library_test.cpp
    library_api_test.cpp
    hard_edges_test.cpp
    framing_test.cpp
    sphere_test.cpp
    outline_test.cpp
    outline_segments_test.cpp
    fin_modes_test.cpp
    reference_test.cpp
    window_test.cpp
    window_status_test.cpp
    hash_check_test.cpp
    bad_input_test.cpp
    logic_test.cpp
    clip_playback_test.cpp
    pose_stage_test.cpp
    animation_test.cpp
    animated_sphere_test.cpp
    posed_still_test.cpp
    animated_gltf.cpp
    settings_table_test.cpp
    pass_timer_test.cpp
    settings_panel_test.cpp
    edge_case_test.cpp
    surface_strokes_test.cpp
    stroke_chains_test.cpp
    simplify_test.cpp
    turntable_test.cpp
    marks_test.cpp
    hatch_test.cpp
    inconsistent_windings_test.cpp
    test_meshes_test.cpp
    scan_sphere_test.cpp
    uniform_blocks_test.cpp
  LIBS inkfin_format inkview_app inkfin_test_meshes inkfin_test_picture inkfin_test_strokes)
target_compile_definitions(test_render PRIVATE
  INKFIN_RENDER_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
# The tests run the programs, so building the tests builds them.
add_dependencies(test_render inkview emesh)
if(TARGET inkbake)
  add_dependencies(test_render inkbake)
endif()

# The window tests run inkview under Xvfb (window_test.cpp): a test build without it fails to
# configure, so they are never skipped on a machine that followed the README.
find_program(INKFIN_XVFB_RUN xvfb-run)
if(NOT INKFIN_XVFB_RUN)
  message(FATAL_ERROR "xvfb-run not found (Debian: xvfb, xauth): the window tests need it; "
                      "scripts/install-deps.sh --tests installs it")
endif()

# The turntable tests encode videos with ffmpeg and count their frames with ffprobe (both in
# Debian's ffmpeg): a test build without them fails to configure rather than skip.
find_program(INKFIN_FFPROBE ffprobe)
find_program(INKFIN_FFMPEG ffmpeg)
if(NOT INKFIN_FFPROBE OR NOT INKFIN_FFMPEG)
  message(FATAL_ERROR "ffmpeg or ffprobe not found (Debian: ffmpeg): the turntable tests need them; "
                      "scripts/install-deps.sh --tests installs it")
endif()

# Every shader as the program compiles it (includes resolved), checked by the reference compiler.
# A test build without it fails to configure: the checks are never silently left out.
find_program(INKFIN_GLSLANG_VALIDATOR glslangValidator)
if(NOT INKFIN_GLSLANG_VALIDATOR)
  message(FATAL_ERROR "glslangValidator not found (Debian: glslang-tools): the test build checks every shader "
                      "with it; scripts/install-deps.sh --tests installs it")
endif()
get_property(INKFIN_EXPANDED_SHADERS GLOBAL PROPERTY INKFIN_EXPANDED_SHADERS)
foreach(shader IN LISTS INKFIN_EXPANDED_SHADERS)
  get_filename_component(name ${shader} NAME)
  add_test(NAME glslang.${name} COMMAND ${INKFIN_GLSLANG_VALIDATOR} ${shader})
  set_tests_properties(glslang.${name} PROPERTIES ${INKFIN_TEST_TMP_PROPERTIES})
endforeach()
