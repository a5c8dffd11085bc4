# Installation: `cmake --install build --prefix P` (docs/install.md).
#   P/bin/hsri3d                              the program              (component runtime)
#   P/share/hsri3d/report.bundle.js           the reports' front end   (runtime)
#   P/share/hsri3d/examples/a045.deck         the report's sample deck (runtime)
#   P/share/hsri3d/reference/a045/            its printed tables       (runtime)
#   P/share/man/man1/hsri3d*.1                man pages                (runtime, man_pages.cmake)
#   P/lib/libhsri3d_<part>.a                  the engine's parts       (development)
#   P/include/hsri3d/<part>/*.h               their headers            (development)
#   P/lib/cmake/hsri3d/                       find_package(hsri3d)     (development)
# Included at the end of CMakeLists.txt: every part of HSRI3D_PARTS is installed, so a new part
# needs nothing here.
include(CMakePackageConfigHelpers)

set(HSRI3D_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/hsri3d" CACHE PATH
  "Where the CMake package configuration of hsri3d is installed (relative to the prefix)")

# The engine: each part a static library of its own, as in the build tree (a user links
# hsri3d::engine for all of them, or one part and what it uses). Exported names drop the
# hsri3d_ prefix: hsri3d::deck, hsri3d::simulation, ..., hsri3d::engine.
set(HSRI3D_EXPORTED_TARGETS hsri3d_model ${HSRI3D_PART_TARGETS} hsri3d_engine)
foreach(target ${HSRI3D_EXPORTED_TARGETS})
  string(REGEX REPLACE "^hsri3d_" "" exported ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${exported})
  add_library(hsri3d::${exported} ALIAS ${target})
endforeach()
install(TARGETS ${HSRI3D_EXPORTED_TARGETS} EXPORT hsri3d-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/engine/hsri3d DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  COMPONENT development FILES_MATCHING PATTERN "*.h")
install(EXPORT hsri3d-targets NAMESPACE hsri3d:: DESTINATION ${HSRI3D_INSTALL_CMAKEDIR}
  FILE hsri3d-targets.cmake COMPONENT development)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/hsri3dConfig.cmake.in
  ${CMAKE_BINARY_DIR}/hsri3dConfig.cmake INSTALL_DESTINATION ${HSRI3D_INSTALL_CMAKEDIR}
  PATH_VARS HSRI3D_INSTALL_WEB_BUNDLE CMAKE_INSTALL_DATADIR)
# 0.x: a new minor version may change the engine's interface.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/hsri3dConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/hsri3dConfig.cmake ${CMAKE_BINARY_DIR}/hsri3dConfigVersion.cmake
  DESTINATION ${HSRI3D_INSTALL_CMAKEDIR} COMPONENT development)

# The program, the front end its reports embed, and the data a first run needs.
install(TARGETS hsri3d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
get_filename_component(HSRI3D_INSTALL_WEB_DIR ${HSRI3D_INSTALL_WEB_BUNDLE} DIRECTORY)
install(FILES ${HSRI3D_WEB_BUNDLE} DESTINATION ${HSRI3D_INSTALL_WEB_DIR} COMPONENT runtime)
install(FILES ${CMAKE_SOURCE_DIR}/examples/a045.deck
  DESTINATION ${CMAKE_INSTALL_DATADIR}/hsri3d/examples COMPONENT runtime)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/data/reference/a045
  DESTINATION ${CMAKE_INSTALL_DATADIR}/hsri3d/reference COMPONENT runtime)

# The Python module. Its target, hsri3d_python (a Python extension module), is installed here
# when CMakeLists.txt defines it, into HSRI3D_INSTALL_PYTHONDIR (Debian's place for Python 3
# modules, /usr/lib/python3/dist-packages when the prefix is /usr), as component python: its own
# Debian package, python3-hsri3d (package.cmake).
set(HSRI3D_INSTALL_PYTHONDIR "lib/python3/dist-packages" CACHE PATH
  "Where the Python module of hsri3d is installed (relative to the prefix)")
if(TARGET hsri3d_python)
  install(TARGETS hsri3d_python LIBRARY DESTINATION ${HSRI3D_INSTALL_PYTHONDIR} COMPONENT python)
  # Its type stubs beside it (PEP 561: a stub file of the module's name).
  install(FILES ${CMAKE_SOURCE_DIR}/python/hsri3d.pyi DESTINATION ${HSRI3D_INSTALL_PYTHONDIR}
    COMPONENT python)
endif()

# The test: install into a temporary prefix and use it with no source tree in reach. Not in the
# sanitizer build, whose static libraries a program of one's own could not link without its flags.
if(HSRI3D_TESTS AND NOT HSRI3D_SANITIZE)
  add_test(NAME install_prefix COMMAND ${CMAKE_SOURCE_DIR}/tests/install/install_test.sh
    ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/tests/install/consumer)
  set_tests_properties(install_prefix PROPERTIES TIMEOUT 900)
endif()
