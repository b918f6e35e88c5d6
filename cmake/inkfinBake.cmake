# inkfin_bake(<target> SOURCES <model>... [OPTIONS <inkbake option>...] [OUTPUT_DIRECTORY <dir>])
#
# Bakes models into .emesh files at build time: one file per source, named after it
# (models/ogre.gltf -> <dir>/ogre.emesh), made by inkbake with OPTIONS (e.g. --field --marks 3000).
# <target> is a custom target, built by default, that depends on all of them; its
# INKFIN_BAKED_FILES property lists the files. <dir> defaults to the current binary folder;
# a relative one is taken in it.
#
# Dependencies are the files each bake read, as inkbake reports them (--depfile): touching a
# model, or a glTF's .bin, re-bakes that model and nothing else; a new inkbake re-bakes all.
# Works with the Ninja and Makefile generators (CMake 3.20 or newer). A program that loads the
# files should depend on <target> (add_dependencies), so building the program alone bakes them;
# $<TARGET_PROPERTY:<target>,INKFIN_BAKED_FILES> hands their paths to it. Limits that come from
# the generators: Ninja refuses a '#' in an output's name, and re-bakes every time a model whose
# path holds '$', '&' or a quote; with Make, a glTF that stops using a .bin keeps re-baking until
# the build folder is made afresh (CMake keeps old depfile entries).
function(inkfin_bake target)
  cmake_parse_arguments(PARSE_ARGV 1 INKFIN_BAKE "" "OUTPUT_DIRECTORY" "SOURCES;OPTIONS")
  if(INKFIN_BAKE_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "inkfin_bake(${target}): unexpected arguments: ${INKFIN_BAKE_UNPARSED_ARGUMENTS} "
                        "(expected SOURCES, OPTIONS, OUTPUT_DIRECTORY)")
  endif()
  if(NOT INKFIN_BAKE_SOURCES)
    message(FATAL_ERROR "inkfin_bake(${target}): no SOURCES given")
  endif()
  if(NOT TARGET inkfin::inkbake)
    message(FATAL_ERROR "inkfin_bake(${target}): inkfin::inkbake is not defined (find_package(inkfin) first)")
  endif()
  if(CMAKE_VERSION VERSION_LESS 3.20)
    message(FATAL_ERROR "inkfin_bake(${target}) needs CMake 3.20 or newer (DEPFILE with Makefiles)")
  endif()

  set(folder "${CMAKE_CURRENT_BINARY_DIR}")
  if(INKFIN_BAKE_OUTPUT_DIRECTORY)
    get_filename_component(folder "${INKFIN_BAKE_OUTPUT_DIRECTORY}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  file(MAKE_DIRECTORY "${folder}")

  set(outputs)
  foreach(source IN LISTS INKFIN_BAKE_SOURCES)
    get_filename_component(input "${source}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    if(NOT EXISTS "${input}" OR IS_DIRECTORY "${input}")
      message(FATAL_ERROR "inkfin_bake(${target}): ${source}: no such file (looked for ${input})")
    endif()
    get_filename_component(name "${input}" NAME_WLE)
    set(output "${folder}/${name}.emesh")
    # Every inkfin_bake() of the project, so that two calls cannot claim one file either.
    get_property(claimed GLOBAL PROPERTY INKFIN_BAKE_OUTPUTS)
    if(output IN_LIST claimed)
      message(FATAL_ERROR "inkfin_bake(${target}): ${source} would bake to ${output}, which another source "
                          "already bakes to; give one of them its own OUTPUT_DIRECTORY")
    endif()
    set_property(GLOBAL APPEND PROPERTY INKFIN_BAKE_OUTPUTS "${output}")
    list(APPEND outputs "${output}")
    add_custom_command(
      OUTPUT "${output}"
      COMMAND inkfin::inkbake "${input}" -o "${output}" --depfile "${output}.d" ${INKFIN_BAKE_OPTIONS}
      DEPENDS "${input}" "$<TARGET_FILE:inkfin::inkbake>"
      DEPFILE "${output}.d"
      COMMENT "Baking ${source}"
      VERBATIM)
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${outputs})
  set_property(TARGET ${target} PROPERTY INKFIN_BAKED_FILES "${outputs}")
endfunction()
