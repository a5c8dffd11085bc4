# The Python module hsri3d (docs/python.md): one extension module made with pybind11, left in
# build/python/ with its type stubs (hsri3d.pyi) so that PYTHONPATH=build/python finds both.
file(GLOB HSRI3D_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
# NO_EXTRAS: no link-time optimization (the engine's parts are not built for it; it only slows the
# link).
pybind11_add_module(hsri3d_python NO_EXTRAS ${HSRI3D_PYTHON_SOURCES})
set_target_properties(hsri3d_python PROPERTIES OUTPUT_NAME hsri3d
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(hsri3d_python PRIVATE hsri3d_engine)
# pybind11's headers are not ours to warn about.
target_include_directories(hsri3d_python SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS})
add_custom_command(TARGET hsri3d_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/hsri3d.pyi
          ${CMAKE_BINARY_DIR}/python/hsri3d.pyi)
