cmake_minimum_required(VERSION 3.22)
project(hzdhlip VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "HZD gait generation and H-LIP stabilised walking for point-foot bipeds")

# Release by default when built on its own: the optimiser and the simulation are far too
# slow in Debug. A parent project (add_subdirectory) keeps its own choice.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

option(HZDHLIP_BUILD_TESTS "Build the unit tests" ${PROJECT_IS_TOP_LEVEL})
option(HZDHLIP_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(HZDHLIP_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(HZDHLIP_BUILD_TOOL "Build the hzdhlip command-line tool" ON)
option(HZDHLIP_BUILD_PYTHON "Build the Python module (pybind11)" ${PROJECT_IS_TOP_LEVEL})
option(HZDHLIP_INSTALL "Generate the install rules" ${PROJECT_IS_TOP_LEVEL})
option(HZDHLIP_SHARED "Build shared libraries (OFF: static)" ON)
option(HZDHLIP_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)

if(HZDHLIP_SANITIZE)
  # Directory-wide: every target of this project (libraries, tool, tests, fuzzers).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(HZDHLIP_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/hzdhlip)
set(HZDHLIP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/hzdhlip)
if(HZDHLIP_SHARED)
  set(HZDHLIP_LIBRARY_TYPE SHARED)
  set(HZDHLIP_STATIC OFF)
else()
  set(HZDHLIP_LIBRARY_TYPE STATIC)
  set(HZDHLIP_STATIC ON)
endif()

set(HZDHLIP_DEPS_PRIVATE ON)
set(HZDHLIP_DEPS_VIZ ON)
include(cmake/hzdhlipDependencies.cmake)

# The build tree mirrors the install layout (lib/, share/hzdhlip/) so that a library finds
# the bundled data at the same place relative to itself in both (util/files.cpp).
set(HZDHLIP_BUILD_LIBDIR ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR})
if(NOT EXISTS ${PROJECT_BINARY_DIR}/${HZDHLIP_INSTALL_DATADIR})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data ${PROJECT_BINARY_DIR}/${HZDHLIP_INSTALL_DATADIR} SYMBOLIC)
endif()
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/hzdhlip/version.hpp @ONLY)

# One library per dependency layer, each the sources of whole folders of src/hzdhlip/
# (a new file joins its folder's library). hzdhlip_add_library(NAME FOLDERS...).
function(hzdhlip_add_library name)
  set(sources)
  set_property(GLOBAL APPEND PROPERTY HZDHLIP_LIBRARY_FOLDERS ${ARGN})
  foreach(folder ${ARGN})
    file(GLOB folder_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/hzdhlip/${folder}/*.cpp)
    list(APPEND sources ${folder_sources})
  endforeach()
  add_library(hzdhlip_${name} ${HZDHLIP_LIBRARY_TYPE} ${sources})
  add_library(hzdhlip::${name} ALIAS hzdhlip_${name})
  target_compile_features(hzdhlip_${name} PUBLIC cxx_std_20)
  target_include_directories(hzdhlip_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(hzdhlip_${name} PRIVATE -Wall -Wextra)
  set_target_properties(hzdhlip_${name} PROPERTIES
    EXPORT_NAME ${name}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    POSITION_INDEPENDENT_CODE ON
    LIBRARY_OUTPUT_DIRECTORY ${HZDHLIP_BUILD_LIBDIR}
    ARCHIVE_OUTPUT_DIRECTORY ${HZDHLIP_BUILD_LIBDIR}
    INSTALL_RPATH "$ORIGIN")
endfunction()

# core: model, dynamics, H-LIP, gaits and blending, controller, estimation.
hzdhlip_add_library(core util model dynamics hlip gait control estimation)
target_link_libraries(hzdhlip_core PUBLIC hzdhlip::mujoco Eigen3::Eigen yaml-cpp
                      PRIVATE nlohmann_json::nlohmann_json spdlog::spdlog ${CMAKE_DL_LIBS})
# Where the bundled data is relative to the library file (static: to the executable).
if(HZDHLIP_SHARED)
  file(RELATIVE_PATH HZDHLIP_DATA_RELATIVE /${CMAKE_INSTALL_LIBDIR} /${HZDHLIP_INSTALL_DATADIR})
else()
  file(RELATIVE_PATH HZDHLIP_DATA_RELATIVE /${CMAKE_INSTALL_BINDIR} /${HZDHLIP_INSTALL_DATADIR})
endif()
set_property(SOURCE src/hzdhlip/util/files.cpp APPEND PROPERTY
             COMPILE_DEFINITIONS HZDHLIP_DATA_RELATIVE="${HZDHLIP_DATA_RELATIVE}")

# hzd: HZD gait optimisation by direct collocation (IPOPT, included by its headers).
hzdhlip_add_library(hzd hzd)
target_link_libraries(hzdhlip_hzd PUBLIC hzdhlip::core PkgConfig::IPOPT)

# sim: the MuJoCo closed loop, terrain, perturbations, sweeps.
hzdhlip_add_library(sim sim terrain perturb eval)
target_link_libraries(hzdhlip_sim PUBLIC hzdhlip::core
                      PRIVATE nlohmann_json::nlohmann_json spdlog::spdlog)

# viz: plots, rendering and video; MuJoCo's renderer needs a GL context from GLFW
# (MuJoCo loads libGL itself at run time).
hzdhlip_add_library(viz viz)
target_link_libraries(hzdhlip_viz PUBLIC hzdhlip::core PRIVATE hzdhlip::sim glfw spdlog::spdlog)

# Every folder of src/hzdhlip/ with sources must belong to a library.
get_property(assigned GLOBAL PROPERTY HZDHLIP_LIBRARY_FOLDERS)
file(GLOB folders LIST_DIRECTORIES true RELATIVE ${PROJECT_SOURCE_DIR}/src/hzdhlip ${PROJECT_SOURCE_DIR}/src/hzdhlip/*)
foreach(folder ${folders})
  file(GLOB folder_sources ${PROJECT_SOURCE_DIR}/src/hzdhlip/${folder}/*.cpp)
  if(folder_sources AND NOT folder IN_LIST assigned)
    message(FATAL_ERROR "src/hzdhlip/${folder}/ is in no library: add it to one hzdhlip_add_library() call")
  endif()
endforeach()

set(HZDHLIP_LIBRARIES hzdhlip_core hzdhlip_hzd hzdhlip_sim hzdhlip_viz)
# All four, for the project's own tool, tests and benchmarks (not installed).
add_library(hzdhlip_lib INTERFACE)
target_link_libraries(hzdhlip_lib INTERFACE ${HZDHLIP_LIBRARIES}
                      nlohmann_json::nlohmann_json spdlog::spdlog)

# The command-line tool: each app/cmd_*.cpp registers one subcommand.
if(HZDHLIP_BUILD_TOOL)
  find_package(CLI11 REQUIRED)
  file(GLOB HZDHLIP_APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
  add_executable(hzdhlip ${HZDHLIP_APP_SOURCES})
  target_link_libraries(hzdhlip PRIVATE hzdhlip_lib CLI11::CLI11 glfw)
  target_compile_definitions(hzdhlip PRIVATE HZDHLIP_HAVE_GLFW=1)
  target_compile_options(hzdhlip PRIVATE -Wall -Wextra)
  file(RELATIVE_PATH rpath /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
  set_target_properties(hzdhlip PROPERTIES INSTALL_RPATH "$ORIGIN/${rpath}")
endif()

if(HZDHLIP_BUILD_TESTS)
  if(NOT HZDHLIP_BUILD_TOOL)
    message(FATAL_ERROR "HZDHLIP_BUILD_TESTS needs HZDHLIP_BUILD_TOOL (the CLI tests run the tool)")
  endif()
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE HZDHLIP_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  # tests/install/ holds downstream projects built against the installed package.
  list(FILTER HZDHLIP_TEST_SOURCES EXCLUDE REGEX "/tests/install/")
  add_executable(hzdhlip_tests ${HZDHLIP_TEST_SOURCES})
  target_link_libraries(hzdhlip_tests PRIVATE hzdhlip_lib GTest::gtest GTest::gtest_main)
  # The tests' own code at -O1: it compiles in about half the time of -O3, and the code under
  # test (the libraries, the tool) keeps the build type's optimisation.
  target_compile_options(hzdhlip_tests PRIVATE -O1)
  target_include_directories(hzdhlip_tests PRIVATE tests)
  target_compile_definitions(hzdhlip_tests PRIVATE
    HZDHLIP_TEST_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/tests/fixtures"
    HZDHLIP_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HZDHLIP_CLI="$<TARGET_FILE:hzdhlip>")
  add_dependencies(hzdhlip_tests hzdhlip)
  include(GoogleTest)
  set(test_env)
  if(NOT HZDHLIP_SHARED)
    set(test_env ENVIRONMENT HZDHLIP_DATA=${PROJECT_SOURCE_DIR}/data)
  endif()
  gtest_discover_tests(hzdhlip_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 ${test_env})
  add_subdirectory(tests/slurm)  # a real single-node Slurm cluster (tests/slurm/CMakeLists.txt)
  # The analysis scripts' tests (pytest on logs with known answers).
  find_package(Python 3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME Scripts.StepToStep
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/scripts)
endif()

# Examples: small programs that use the library directly; each also runs as a test.
if(HZDHLIP_BUILD_EXAMPLES)
  file(GLOB HZDHLIP_EXAMPLES CONFIGURE_DEPENDS examples/*.cpp)
  foreach(example ${HZDHLIP_EXAMPLES})
    get_filename_component(name ${example} NAME_WE)
    add_executable(${name} ${example})
    target_link_libraries(${name} PRIVATE hzdhlip::core hzdhlip::sim)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
    if(HZDHLIP_BUILD_TESTS)
      add_test(NAME Example.${name} COMMAND ${name} 4.0)
    endif()
  endforeach()
endif()

if(HZDHLIP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB HZDHLIP_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  add_executable(hzdhlip_bench ${HZDHLIP_BENCH_SOURCES})
  target_link_libraries(hzdhlip_bench PRIVATE hzdhlip_lib benchmark::benchmark benchmark::benchmark_main)
endif()

if(HZDHLIP_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# What the test command (scripts/test.sh) builds: the tests, the tool and examples they run,
# and the Python module of the install test; not the benchmarks.
if(HZDHLIP_BUILD_TESTS)
  add_custom_target(hzdhlip_suite)
  add_dependencies(hzdhlip_suite hzdhlip_tests hzdhlip)
  foreach(example ${HZDHLIP_EXAMPLES})
    get_filename_component(name ${example} NAME_WE)
    add_dependencies(hzdhlip_suite ${name})
  endforeach()
  if(HZDHLIP_BUILD_PYTHON)
    add_dependencies(hzdhlip_suite hzdhlip_python)
  endif()
endif()

if(HZDHLIP_INSTALL)
  install(TARGETS ${HZDHLIP_LIBRARIES} EXPORT hzdhlipTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY src/hzdhlip DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
  install(FILES ${PROJECT_BINARY_DIR}/include/hzdhlip/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hzdhlip)
  install(DIRECTORY data/ DESTINATION ${HZDHLIP_INSTALL_DATADIR})
  if(HZDHLIP_BUILD_TOOL)
    install(TARGETS hzdhlip RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
  install(FILES LICENSE README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

  # The CMake package: find_package(hzdhlip) -> hzdhlip::core, ::hzd, ::sim, ::viz.
  install(EXPORT hzdhlipTargets NAMESPACE hzdhlip:: DESTINATION ${HZDHLIP_INSTALL_CMAKEDIR})
  configure_package_config_file(cmake/hzdhlipConfig.cmake.in ${PROJECT_BINARY_DIR}/hzdhlipConfig.cmake
    INSTALL_DESTINATION ${HZDHLIP_INSTALL_CMAKEDIR} PATH_VARS HZDHLIP_INSTALL_DATADIR)
  # 0.x: a minor release may change the API.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/hzdhlipConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/hzdhlipConfig.cmake ${PROJECT_BINARY_DIR}/hzdhlipConfigVersion.cmake
                cmake/hzdhlipDependencies.cmake
          DESTINATION ${HZDHLIP_INSTALL_CMAKEDIR})

  # pkg-config (MuJoCo ships no .pc file: -lmujoco and its headers in the default paths).
  if(HZDHLIP_STATIC)
    set(HZDHLIP_PC_REQUIRES_PRIVATE "nlohmann_json spdlog glfw3")
  else()
    set(HZDHLIP_PC_REQUIRES_PRIVATE "")
  endif()
  file(RELATIVE_PATH HZDHLIP_PC_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
  configure_file(cmake/hzdhlip.pc.in ${PROJECT_BINARY_DIR}/hzdhlip.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/hzdhlip.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
