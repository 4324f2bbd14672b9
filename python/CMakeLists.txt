# The Python module `hzdhlip` (pybind11): the package folder hzdhlip/ with __init__.py and
# the compiled _hzdhlip, at build/python/hzdhlip in the build tree (PYTHONPATH=build/python)
# and installed to HZDHLIP_PYTHON_INSTALL_DIR under the prefix.
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

file(GLOB HZDHLIP_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (it would double the link time for no measurable gain here).
pybind11_add_module(hzdhlip_python MODULE NO_EXTRAS ${HZDHLIP_PYTHON_SOURCES})
target_link_libraries(hzdhlip_python PRIVATE hzdhlip::core hzdhlip::hzd hzdhlip::sim)
target_compile_options(hzdhlip_python PRIVATE -Wall -Wextra)
set(package_dir ${PROJECT_BINARY_DIR}/python/hzdhlip)
set_target_properties(hzdhlip_python PROPERTIES OUTPUT_NAME _hzdhlip LIBRARY_OUTPUT_DIRECTORY ${package_dir})
configure_file(hzdhlip/__init__.py ${package_dir}/__init__.py COPYONLY)

# Debian's python3 reads /usr/lib/python3/dist-packages and, for other prefixes such as
# /usr/local, <prefix>/lib/python3.X/dist-packages.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_dir lib/python3/dist-packages)
else()
  set(default_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(HZDHLIP_PYTHON_INSTALL_DIR ${default_dir} CACHE STRING "Where the Python package goes, relative to the prefix")
if(HZDHLIP_INSTALL)
  file(RELATIVE_PATH rpath /${HZDHLIP_PYTHON_INSTALL_DIR}/hzdhlip /${CMAKE_INSTALL_LIBDIR})
  set_target_properties(hzdhlip_python PROPERTIES INSTALL_RPATH "$ORIGIN/${rpath}")
  install(TARGETS hzdhlip_python LIBRARY DESTINATION ${HZDHLIP_PYTHON_INSTALL_DIR}/hzdhlip)
  install(FILES hzdhlip/__init__.py DESTINATION ${HZDHLIP_PYTHON_INSTALL_DIR}/hzdhlip)
endif()
