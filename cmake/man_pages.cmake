# A man page for the program and one for each subcommand (hsri3d.1, hsri3d-run.1, ...), made by
# help2man from their --help at build time and installed with the program (docs/install.md).
# The subcommands are the programs/hsri3d/cmd_<name>.cpp files; the install test checks that
# every subcommand `hsri3d --help` lists has its page.
# Not in the sanitizer build: its pages would be the same, and its program's leak checker may end
# `--help` with an error.
if(HSRI3D_SANITIZE)
  return()
endif()
find_program(HSRI3D_HELP2MAN help2man)
if(NOT HSRI3D_HELP2MAN)
  message(WARNING "help2man not found (Debian package help2man): no man pages are made or "
                  "installed; scripts/install-dependencies.sh installs it")
  return()
endif()

set(HSRI3D_MAN_DIR ${CMAKE_BINARY_DIR}/man)
set(HSRI3D_MAN_PAGES "")
set(subcommands "")
foreach(source ${HSRI3D_PROGRAM_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^cmd_(.+)$")
    list(APPEND subcommands ${CMAKE_MATCH_1})
  endif()
endforeach()
string(REPLACE ";" "," subcommand_list "${subcommands}")
foreach(subcommand "" ${subcommands})
  if(subcommand STREQUAL "")
    set(page ${HSRI3D_MAN_DIR}/hsri3d.1)
  else()
    set(page ${HSRI3D_MAN_DIR}/hsri3d-${subcommand}.1)
  endif()
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${HSRI3D_HELP2MAN} -DPROGRAM=$<TARGET_FILE:hsri3d>
            -DSUBCOMMAND=${subcommand} -DVERSION=${PROJECT_VERSION} -DOUTPUT=${page}
            -DSUBCOMMANDS=${subcommand_list} -P ${CMAKE_SOURCE_DIR}/cmake/help2man.cmake
    DEPENDS hsri3d ${CMAKE_SOURCE_DIR}/cmake/help2man.cmake
    COMMENT "Man page ${page}" VERBATIM)
  list(APPEND HSRI3D_MAN_PAGES ${page})
endforeach()
add_custom_target(hsri3d_man_pages ALL DEPENDS ${HSRI3D_MAN_PAGES})
install(FILES ${HSRI3D_MAN_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
