# The package from the outside (install_test.sh): install this build, build a separate project
# against it with Ninja and with Make, and build and run samples/embed from the install.
find_program(INKFIN_MAKE make)
if(NOT INKFIN_MAKE)
  message(FATAL_ERROR "make not found (Debian: make): the install test builds a consumer project with it; "
                      "scripts/install-deps.sh --tests installs it")
endif()
foreach(generator Ninja "Unix Makefiles")
  string(REPLACE " " "_" name "${generator}")
  string(TOLOWER "${name}" name)
  set(extra)
  if(generator STREQUAL "Ninja")
    set(extra --embed)
  endif()
  add_test(NAME install.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   "${generator}" ${extra})
  set_tests_properties(install.${name} PROPERTIES ${INKFIN_TEST_TMP_PROPERTIES} TIMEOUT 600)
endforeach()
