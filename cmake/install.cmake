# `cmake --install BUILD --prefix P`: the three programs, the format and render libraries with
# their headers, and the CMake package (P/lib/cmake/inkfin) that find_package(inkfin) reads.
include(CMakePackageConfigHelpers)

set(INKFIN_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/inkfin)
set(inkfin_installed inkfin_format)
foreach(target inkbake emesh inkview inkfin_render inkfin_anim inkfin_support)
  if(TARGET ${target})
    list(APPEND inkfin_installed ${target})
  endif()
endforeach()
if(TARGET inkfin_render AND NOT TARGET inkfin_support)
  message(FATAL_ERROR "inkfin_render needs inkfin_support")
endif()
install(TARGETS ${inkfin_installed}
  EXPORT inkfinTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The format headers a reader or writer of files needs; the rest of format/ is its own.
install(FILES format/emesh.h format/verify_hashes.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/inkfin/format)
install(FILES include/inkfin/failure.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/inkfin)
if(TARGET inkfin_render)
  install(FILES include/inkfin/render.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/inkfin)
endif()
install(EXPORT inkfinTargets NAMESPACE inkfin:: DESTINATION ${INKFIN_PACKAGE_DIR})

configure_package_config_file(cmake/inkfinConfig.cmake.in ${CMAKE_BINARY_DIR}/inkfinConfig.cmake
  INSTALL_DESTINATION ${INKFIN_PACKAGE_DIR})
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/inkfinConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/inkfinConfig.cmake ${CMAKE_BINARY_DIR}/inkfinConfigVersion.cmake
              cmake/inkfinBake.cmake
        DESTINATION ${INKFIN_PACKAGE_DIR})

# A sanitized build's libraries call the sanitizer runtime: a program linking them from the
# package (the install test's consumer, under scripts/test.sh --sanitize) must link it too.
if(INKFIN_SANITIZE OR INKFIN_FUZZ)
  foreach(target inkfin_format inkfin_render inkfin_anim inkfin_support)
    if(TARGET ${target})
      target_link_options(${target} INTERFACE -fsanitize=address,undefined)
    endif()
  endforeach()
endif()
