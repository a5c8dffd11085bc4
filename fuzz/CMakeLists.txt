# libFuzzer targets (docs/reliability.md), built when HSRI3D_FUZZ is on, with clang, in a build
# folder of their own (scripts/fuzz.sh). The engine parts are compiled with
# -fsanitize=fuzzer-no-link,address,undefined (top CMakeLists.txt); each target links libFuzzer.
#
# One target per reader: fuzz/<name>_fuzz.cpp -> hsri3d_fuzz_<name>. scripts/fuzz.sh lists
# each target's seed files (examples/, tests/fixtures/).
file(GLOB HSRI3D_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
add_custom_target(hsri3d_fuzz_all)
foreach(source ${HSRI3D_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${name})
  add_executable(hsri3d_fuzz_${name} ${source})
  target_link_libraries(hsri3d_fuzz_${name} PRIVATE hsri3d_engine)
  target_link_options(hsri3d_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(hsri3d_fuzz_${name} PRIVATE HSRI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(hsri3d_fuzz_all hsri3d_fuzz_${name})
endforeach()
