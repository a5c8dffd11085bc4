cmake_minimum_required(VERSION 3.22)
project(hsri3d VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)  # the installation layout (cmake/install.cmake)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(HSRI3D_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HSRI3D_TESTS "Build the tests" ON)
option(HSRI3D_BENCH "Build the benchmarks" ON)
# libFuzzer targets (fuzz/, docs/reliability.md): needs clang; the engine is compiled with
# coverage instrumentation and ASan+UBSan, each target links libFuzzer's main.
option(HSRI3D_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)

add_compile_options(-Wall -Wextra -Werror)
if(HSRI3D_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HSRI3D_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HSRI3D_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# ISO-MME data sets arrive as zip files (testdata/).
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(GIF REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(SQLite3 REQUIRED)

# The Python module (python/, docs/python.md): built when Python's development files and
# pybind11 are found (Debian's python3-dev, pybind11-dev), into build/python/. Debian's
# python3 is the one with Debian's NumPy and pytest; another python3 first on the PATH (pyenv,
# conda) has none of them, so /usr/bin/python3 is taken unless -DPython3_EXECUTABLE says other.
# Not in the sanitizer and fuzzing builds: Python cannot load a module built with their runtimes.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the Python module")
endif()
set(HSRI3D_PYTHON_DEFAULT OFF)
if(NOT HSRI3D_SANITIZE AND NOT HSRI3D_FUZZ)
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    set(HSRI3D_PYTHON_DEFAULT ON)
  endif()
endif()
option(HSRI3D_PYTHON "Build the Python module hsri3d (pybind11)" ${HSRI3D_PYTHON_DEFAULT})

# The engine: one folder per part of the report's system, each its own static library so that
# a part builds and tests on its own; hsri3d_engine is all of them.
add_library(hsri3d_model INTERFACE)
target_include_directories(hsri3d_model INTERFACE
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/engine> $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hsri3d_model INTERFACE Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(hsri3d_model INTERFACE HSRI3D_VERSION="${PROJECT_VERSION}")

# part -> the parts it uses
set(HSRI3D_DEPS_optional "")
set(HSRI3D_DEPS_deck "mechanics")
set(HSRI3D_DEPS_scenario "deck")
set(HSRI3D_DEPS_mechanics "")
set(HSRI3D_DEPS_integration "")
set(HSRI3D_DEPS_simulation "mechanics;integration")
set(HSRI3D_DEPS_injury "simulation;mechanics")
set(HSRI3D_DEPS_output "simulation;injury;mechanics")
set(HSRI3D_DEPS_query "output;simulation")
set(HSRI3D_DEPS_picture "output;simulation;mechanics;optional")
set(HSRI3D_DEPS_testdata "output;injury;simulation;optional")
set(HSRI3D_DEPS_correlation "testdata;injury")
set(HSRI3D_DEPS_report "picture;injury;output;simulation;deck;mechanics")
set(HSRI3D_DEPS_study "scenario;deck;simulation;injury;output;report;optional")
set(HSRI3D_PARTS optional deck scenario mechanics integration simulation injury output query picture testdata
    correlation report study)
set(HSRI3D_PART_TARGETS "")
foreach(part ${HSRI3D_PARTS})
  file(GLOB part_sources CONFIGURE_DEPENDS engine/hsri3d/${part}/*.cpp)
  if(part_sources)
    add_library(hsri3d_${part} STATIC ${part_sources})
  else()
    add_library(hsri3d_${part} INTERFACE)
  endif()
  list(APPEND HSRI3D_PART_TARGETS hsri3d_${part})
  # The Python module is a shared object: the parts it links are compiled position-independent.
  if(HSRI3D_PYTHON AND part_sources)
    set_target_properties(hsri3d_${part} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()
foreach(part ${HSRI3D_PARTS})
  get_target_property(kind hsri3d_${part} TYPE)
  set(scope PUBLIC)
  if(kind STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  endif()
  target_link_libraries(hsri3d_${part} ${scope} hsri3d_model)
  foreach(dep ${HSRI3D_DEPS_${part}})
    target_link_libraries(hsri3d_${part} ${scope} hsri3d_${dep})
  endforeach()
endforeach()
# The run's hot path (the occupant's right-hand side and the integrators) is compiled with -O3
# in optimized builds whatever the build's own level (scripts/build.sh uses -O2 to build
# faster): it vectorizes the 3-vector and 12 x 12 arithmetic and unrolls the small fixed loops.
# -O3 does not reassociate floating point, so results are the same (docs/performance.md).
foreach(part mechanics integration simulation)
  target_compile_options(hsri3d_${part} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)
endforeach()
# cairo and giflib (pictures), libzip (ISO-MME zip files) and OpenMPI (studies over ranks) are
# opened at their first use, not linked (optional/, docs/performance.md "Seventh round"):
# the build takes their headers and the names of their files. The soname is the library's own
# (objdump), so that the program opens the version it was compiled against.
function(hsri3d_soname out library)
  execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${library} OUTPUT_VARIABLE dump RESULT_VARIABLE rc
                  ERROR_QUIET)
  if(NOT rc EQUAL 0 OR NOT dump MATCHES "SONAME[ \t]+([^ \t\r\n]+)")
    message(FATAL_ERROR "cannot read the soname of ${library} (objdump -p)")
  endif()
  set(${out} ${CMAKE_MATCH_1} PARENT_SCOPE)
endfunction()
# The library file among a package's link libraries whose name begins with `stem`: its soname,
# the folder of the file it names, and the Debian package that has it (dpkg-query; `package`
# where dpkg is not there), for the Depends of the Debian package (cmake/package.cmake).
function(hsri3d_optional_library var stem purpose package)
  set(found "")
  foreach(candidate ${ARGN})
    get_filename_component(file "${candidate}" NAME)
    if(file MATCHES "^${stem}\\.so" AND EXISTS "${candidate}")
      set(found "${candidate}")
      break()
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "no ${stem}.so among ${ARGN}")
  endif()
  hsri3d_soname(soname "${found}")
  get_filename_component(real "${found}" REALPATH)
  get_filename_component(dir "${real}" DIRECTORY)
  execute_process(COMMAND dpkg-query -S "${dir}/${soname}" OUTPUT_VARIABLE owner
                  RESULT_VARIABLE rc ERROR_QUIET)
  if(rc EQUAL 0 AND owner MATCHES "^([^:, ]+)")
    set(package ${CMAKE_MATCH_1})
  endif()
  set(HSRI3D_OPTIONAL_LIBRARIES "${HSRI3D_OPTIONAL_LIBRARIES}inline constexpr LibraryName ${var}{\"${soname}\", \"${dir}/${soname}\", \"${purpose}\", \"${package}\"};\n" PARENT_SCOPE)
  set(HSRI3D_OPTIONAL_PACKAGES ${HSRI3D_OPTIONAL_PACKAGES} ${package} PARENT_SCOPE)
endfunction()
set(HSRI3D_OPTIONAL_LIBRARIES "")
set(HSRI3D_OPTIONAL_PACKAGES "")
hsri3d_optional_library(kCairoLibrary libcairo "pictures and plots" libcairo2 ${CAIRO_LINK_LIBRARIES})
hsri3d_optional_library(kGifLibrary libgif "animated GIFs" libgif7 ${GIF_LIBRARIES})
hsri3d_optional_library(kZipLibrary libzip "ISO-MME zip files" libzip4 ${LIBZIP_LINK_LIBRARIES})
target_include_directories(hsri3d_optional SYSTEM PUBLIC ${CAIRO_INCLUDE_DIRS} ${GIF_INCLUDE_DIRS}
                           ${LIBZIP_INCLUDE_DIRS})
target_compile_options(hsri3d_optional PUBLIC ${CAIRO_CFLAGS_OTHER} ${LIBZIP_CFLAGS_OTHER})
target_link_libraries(hsri3d_optional PUBLIC ${CMAKE_DL_LIBS})
# Scenarios are read with yaml-cpp (Debian's libyaml-cpp-dev).
target_link_libraries(hsri3d_scenario PUBLIC yaml-cpp)
# A study's results database is SQLite (Debian's libsqlite3-dev; docs/studies.md).
target_link_libraries(hsri3d_study PUBLIC SQLite::SQLite3)
# `mpirun -np N hsri3d study run` spreads a study's runs over MPI ranks (OpenMPI from Debian's
# libopenmpi-dev); on when MPI is found, the program runs without it otherwise.
option(HSRI3D_MPI "Build studies over MPI ranks when MPI is found" ON)
set(HSRI3D_STUDY_MPI OFF)  # whether it was found (the installed package's config needs it too)
if(HSRI3D_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C interface only (the C++ bindings are deprecated)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    hsri3d_optional_library(kMpiLibrary libmpi "studies over MPI ranks" libopenmpi3
                            ${MPI_CXX_LIBRARIES})
    target_include_directories(hsri3d_optional SYSTEM PUBLIC ${MPI_CXX_INCLUDE_DIRS})
    target_compile_definitions(hsri3d_optional PUBLIC HSRI3D_HAVE_MPI=1
                               ${MPI_CXX_COMPILE_DEFINITIONS})
    set(HSRI3D_STUDY_MPI ON)
  endif()
endif()
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/hsri3d_optional_libraries.h CONTENT
"#pragma once
// Written by CMakeLists.txt: the optional libraries this build was compiled against.
#include \"hsri3d/optional/shared_library.h\"
namespace hsri3d::optional {
${HSRI3D_OPTIONAL_LIBRARIES}}  // namespace hsri3d::optional
")
add_library(hsri3d_engine INTERFACE)
target_link_libraries(hsri3d_engine INTERFACE ${HSRI3D_PART_TARGETS})

# The HTML report's front end (charts, 3D view) is bundled at build time from web/ (npm);
# the bundle is embedded into the program so that a report needs nothing at view time.
set(HSRI3D_WEB_BUNDLE "${CMAKE_SOURCE_DIR}/web/dist/report.bundle.js" CACHE FILEPATH "Bundled report front end")
# Installed, it lies in <prefix>/share/hsri3d, where an installed program finds it from its own
# folder (report.cpp, docs/install.md).
set(HSRI3D_INSTALL_WEB_BUNDLE "${CMAKE_INSTALL_DATADIR}/hsri3d/report.bundle.js")
file(RELATIVE_PATH HSRI3D_INSTALLED_WEB_BUNDLE_FROM_BIN
  "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${HSRI3D_INSTALL_WEB_BUNDLE}")
configure_file(engine/hsri3d/report/web_bundle_path.h.in ${CMAKE_BINARY_DIR}/generated/hsri3d_web_bundle_path.h @ONLY)

file(GLOB HSRI3D_PROGRAM_SOURCES CONFIGURE_DEPENDS programs/hsri3d/*.cpp)
add_executable(hsri3d ${HSRI3D_PROGRAM_SOURCES})
target_include_directories(hsri3d PRIVATE programs/hsri3d)
target_link_libraries(hsri3d PRIVATE hsri3d_engine CLI11::CLI11)

# The Python module (python/, docs/python.md), linked from the engine's parts.
if(HSRI3D_PYTHON)
  add_subdirectory(python)
endif()

if(HSRI3D_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # A clone stands on its own: no tracked file may read the developers' library beside it.
  add_test(NAME standalone_clone COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-standalone.sh)
  # One test program per engine part: tests/<part>/*.cpp
  file(GLOB HSRI3D_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*)
  foreach(dir ${HSRI3D_TEST_DIRS})
    if(IS_DIRECTORY ${dir})
      get_filename_component(part ${dir} NAME)
      file(GLOB part_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
      if(part_sources AND NOT part STREQUAL "fixtures")
        add_executable(test_${part} ${part_sources})
        target_include_directories(test_${part} PRIVATE tests)
        # tests of one engine part link that part only; the others (regression, cli) link all
        if(TARGET hsri3d_${part})
          target_link_libraries(test_${part} PRIVATE hsri3d_${part} GTest::gtest_main)
        else()
          target_link_libraries(test_${part} PRIVATE hsri3d_engine GTest::gtest_main)
          add_dependencies(test_${part} hsri3d)
        endif()
        target_compile_definitions(test_${part} PRIVATE
          HSRI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
          HSRI3D_REFERENCE_DIR="${CMAKE_SOURCE_DIR}/data/reference/a045"
          HSRI3D_BINARY="$<TARGET_FILE:hsri3d>"
          HSRI3D_BINARY_DIR="${CMAKE_BINARY_DIR}")
        gtest_discover_tests(test_${part} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)
      endif()
    endif()
  endforeach()
  # Every example scenario validates against docs/scenario.schema.json with ajv (npm, installed
  # by scripts/build.sh); skipped without node/ajv unless CI is set.
  add_test(NAME scenario_schema COMMAND ${CMAKE_SOURCE_DIR}/tests/scenario/schema/run_check.sh)
  set_tests_properties(scenario_schema PROPERTIES SKIP_RETURN_CODE 77)
  # The Python module's tests (pytest, tests/python/), one ctest per file. They skip what is
  # missing on a developer's machine (pandas, nbconvert) but fail when CI is set (conftest.py);
  # without the module at all, the test fails when CI is set and skips otherwise (but for the
  # sanitizer and fuzzing builds, which never make it).
  file(GLOB HSRI3D_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/python/test_*.py)
  foreach(test_file ${HSRI3D_PYTHON_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    if(HSRI3D_PYTHON)
      add_test(NAME python_${test_name}
        COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
      set_tests_properties(python_${test_name} PROPERTIES ENVIRONMENT
        "PYTHONPATH=${CMAKE_BINARY_DIR}/python;HSRI3D_SOURCE_DIR=${CMAKE_SOURCE_DIR};HSRI3D_BINARY=$<TARGET_FILE:hsri3d>"
        TIMEOUT 600)
    elseif(NOT HSRI3D_SANITIZE AND NOT HSRI3D_FUZZ)  # those builds never make the module
      add_test(NAME python_${test_name} COMMAND ${CMAKE_SOURCE_DIR}/tests/python/module_missing.sh)
      set_tests_properties(python_${test_name} PROPERTIES SKIP_RETURN_CODE 77)
    endif()
  endforeach()
  # The scenario tests also run the program (convert; runs of decks and of their scenarios).
  if(TARGET test_scenario)
    add_dependencies(test_scenario hsri3d)
  endif()
  # The study tests run the program too (exit codes, kill -9 and resume, shards, MPI).
  if(TARGET test_study)
    add_dependencies(test_study hsri3d)
  endif()
endif()

if(HSRI3D_FUZZ)
  add_subdirectory(fuzz)
endif()

if(HSRI3D_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB HSRI3D_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  if(HSRI3D_BENCH_SOURCES)
    add_executable(hsri3d_bench ${HSRI3D_BENCH_SOURCES})
    target_link_libraries(hsri3d_bench PRIVATE hsri3d_engine benchmark::benchmark)
    target_compile_definitions(hsri3d_bench PRIVATE HSRI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                               HSRI3D_BINARY="$<TARGET_FILE:hsri3d>")
    add_dependencies(hsri3d_bench hsri3d)  # BM_Program* start the program
  endif()
endif()

# Installation (program, engine library and headers, CMake package, front-end bundle, man pages),
# its test, and the Debian package: docs/install.md.
include(cmake/install.cmake)
include(cmake/man_pages.cmake)
include(cmake/package.cmake)
