# The third-party packages hzdhlip's libraries use, found the same way in hzdhlip's own
# build and in a project that find_package(hzdhlip)s the installed one.
#   HZDHLIP_DEPS_PRIVATE: also the packages only the libraries' sources use (needed to
#   link static hzdhlip libraries, not shared ones).
#   HZDHLIP_DEPS_VIZ: also GLFW (the viz library renders through a GLFW context).
include(CMakeFindDependencyMacro)

# MuJoCo: Debian's mujocoConfig.cmake names include paths of packages it does not depend on
# (libqhull_r), so the library is found directly, as the imported target hzdhlip::mujoco.
if(NOT TARGET hzdhlip::mujoco)
  find_path(HZDHLIP_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(HZDHLIP_MUJOCO_LIBRARY mujoco)
  if(NOT HZDHLIP_MUJOCO_INCLUDE_DIR OR NOT HZDHLIP_MUJOCO_LIBRARY)
    message(FATAL_ERROR "hzdhlip: MuJoCo not found (Debian: apt-get install libmujoco-dev)")
  endif()
  add_library(hzdhlip::mujoco UNKNOWN IMPORTED)
  set_target_properties(hzdhlip::mujoco PROPERTIES
    IMPORTED_LOCATION "${HZDHLIP_MUJOCO_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${HZDHLIP_MUJOCO_INCLUDE_DIR}")
endif()

find_dependency(Eigen3 3.4 NO_MODULE)
find_dependency(yaml-cpp)

# IPOPT (the hzd library's public headers include it): through pkg-config.
find_dependency(PkgConfig)
if(NOT TARGET PkgConfig::IPOPT)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endif()

if(HZDHLIP_DEPS_PRIVATE)
  find_dependency(nlohmann_json)
  find_dependency(spdlog)
endif()
if(HZDHLIP_DEPS_VIZ)
  find_dependency(glfw3)
endif()
