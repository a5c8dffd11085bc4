# A program of one's own against the installed engine (docs/install.md; built by
# tests/install/install_test.sh with CMAKE_PREFIX_PATH set to the installation).
cmake_minimum_required(VERSION 3.22)
project(peak_lap_belt LANGUAGES CXX)
find_package(hsri3d 0.1 REQUIRED)
add_executable(peak_lap_belt main.cpp)
target_compile_features(peak_lap_belt PRIVATE cxx_std_20)
target_link_libraries(peak_lap_belt PRIVATE hsri3d::engine)
