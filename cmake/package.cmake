# The Debian packages: `cpack -G DEB` in the build folder (docs/install.md).
#   hsri3d       the program, the reports' front end, the sample deck, man pages (runtime)
#   hsri3d-dev   the engine's static libraries, headers and CMake package (development)
# The runtime package's Depends come from dpkg-shlibdeps (the libraries the program links: fmt,
# yaml-cpp, SQLite, libstdc++) and the packages of the libraries it opens at their first use
# (cairo, giflib, libzip, OpenMPI: HSRI3D_OPTIONAL_PACKAGES, CMakeLists.txt); the development package names the -dev packages whose headers
# the engine's headers include and whose libraries its parts link.
set(CPACK_PACKAGE_NAME hsri3d)
set(CPACK_PACKAGE_VENDOR "hsri3d")
# Whoever builds the package names themselves: -DHSRI3D_PACKAGE_MAINTAINER="Name <address>".
set(HSRI3D_PACKAGE_MAINTAINER "hsri3d developers" CACHE STRING
  "The Maintainer field of the Debian packages")
set(CPACK_PACKAGE_CONTACT "${HSRI3D_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "HSRI three-dimensional crash victim simulator (report of 1971, re-implemented)")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME hsri3d)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
list(JOIN HSRI3D_OPTIONAL_PACKAGES ", " CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME hsri3d-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
  "hsri3d (= ${PROJECT_VERSION}), libeigen3-dev (>= 3.4), libfmt-dev, nlohmann-json3-dev (>= 3), libcairo2-dev, libgif-dev, libyaml-cpp-dev, libzip-dev, libsqlite3-dev, pkg-config")
if(HSRI3D_STUDY_MPI)
  string(APPEND CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS ", libopenmpi-dev")
endif()
if(TARGET hsri3d_python)
  list(APPEND CPACK_COMPONENTS_ALL python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-hsri3d)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "hsri3d (= ${PROJECT_VERSION}), python3")
endif()
include(CPack)

if(HSRI3D_TESTS AND NOT HSRI3D_SANITIZE)
  add_test(NAME debian_package COMMAND ${CMAKE_SOURCE_DIR}/tests/install/package_test.sh
    ${CMAKE_BINARY_DIR})
  set_tests_properties(debian_package PROPERTIES TIMEOUT 600)
endif()
