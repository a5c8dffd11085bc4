# A program of one's own against the installed engine (docs/install.md; built by
# tests/install/install_test.sh with CMAKE_PREFIX_PATH set to the installation).
cmake_minimum_required(VERSION 3.22)
project(peak_lap_belt LANGUAGES CXX)
find_package(hsri3d 0.1 REQUIRED)
add_executable(peak_lap_belt main.cpp)
target_compile_features(peak_lap_belt PRIVATE cxx_std_20)
target_link_libraries(peak_lap_belt PRIVATE hsri3d::engine)

# Every installed header compiles with what the package brings (the include folders of Eigen,
# fmt, nlohmann_json, cairo and giflib come through hsri3d::engine): one file includes them all.
get_target_property(hsri3d_include hsri3d::model INTERFACE_INCLUDE_DIRECTORIES)
file(GLOB_RECURSE hsri3d_headers RELATIVE ${hsri3d_include} ${hsri3d_include}/hsri3d/*.h)
list(LENGTH hsri3d_headers count)
if(count LESS 50)
  message(FATAL_ERROR "${hsri3d_include}: ${count} headers of hsri3d installed")
endif()
list(TRANSFORM hsri3d_headers REPLACE "(.+)" "#include <\\1>\n")
string(JOIN "" includes ${hsri3d_headers})
file(WRITE ${CMAKE_BINARY_DIR}/installed_headers.cpp "${includes}")
add_library(installed_headers OBJECT ${CMAKE_BINARY_DIR}/installed_headers.cpp)
target_compile_features(installed_headers PRIVATE cxx_std_20)
target_link_libraries(installed_headers PRIVATE hsri3d::engine)
