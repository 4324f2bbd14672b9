cmake_minimum_required(VERSION 3.22)
project(hzdhlip VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the optimiser and the simulation are far too slow in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HZDHLIP_BUILD_TESTS "Build the unit tests" ON)
option(HZDHLIP_BUILD_BENCHMARKS "Build the benchmarks" ON)

# AddressSanitizer + UndefinedBehaviorSanitizer on everything built here (scripts/test_sanitize.sh
# builds RelWithDebInfo with it in build-asan/). Any UB report aborts the program.
option(HZDHLIP_SANITIZE "ASan+UBSan" OFF)
if(HZDHLIP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Debian's mujocoConfig.cmake names include paths of packages it does not depend on
# (libqhull_r), so the library is found directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(hzdhlip_mujoco INTERFACE)
target_include_directories(hzdhlip_mujoco INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(hzdhlip_mujoco INTERFACE ${MUJOCO_LIBRARY})
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

# Data shipped with the project (models, gait library, scenarios).
set(HZDHLIP_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# The library: every source under src/, one folder per layer (see README).
file(GLOB_RECURSE HZDHLIP_SOURCES CONFIGURE_DEPENDS src/hzdhlip/*.cpp)
add_library(hzdhlip_lib ${HZDHLIP_SOURCES})
target_include_directories(hzdhlip_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(hzdhlip_lib PUBLIC HZDHLIP_DATA_DIR="${HZDHLIP_DATA_DIR}")
target_compile_options(hzdhlip_lib PRIVATE -Wall -Wextra)
target_link_libraries(hzdhlip_lib PUBLIC hzdhlip_mujoco Eigen3::Eigen yaml-cpp
                      nlohmann_json::nlohmann_json spdlog::spdlog PkgConfig::IPOPT)
# viz/ renders offscreen with MuJoCo's renderer, which needs a GL context from GLFW
# (MuJoCo loads libGL itself at run time).
find_package(glfw3 REQUIRED)
target_link_libraries(hzdhlip_lib PUBLIC glfw)
set_target_properties(hzdhlip_lib PROPERTIES OUTPUT_NAME hzdhlip)

# The command-line tool: each app/cmd_*.cpp registers one subcommand.
file(GLOB HZDHLIP_APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
add_executable(hzdhlip ${HZDHLIP_APP_SOURCES})
target_link_libraries(hzdhlip PRIVATE hzdhlip_lib CLI11::CLI11)
target_compile_options(hzdhlip PRIVATE -Wall -Wextra)
find_package(glfw3 QUIET)
if(glfw3_FOUND)
  target_link_libraries(hzdhlip PRIVATE glfw)
  target_compile_definitions(hzdhlip PRIVATE HZDHLIP_HAVE_GLFW=1)
endif()

if(HZDHLIP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE HZDHLIP_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  add_executable(hzdhlip_tests ${HZDHLIP_TEST_SOURCES})
  target_link_libraries(hzdhlip_tests PRIVATE hzdhlip_lib GTest::gtest GTest::gtest_main)
  target_include_directories(hzdhlip_tests PRIVATE tests)
  target_compile_definitions(hzdhlip_tests PRIVATE
    HZDHLIP_TEST_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/tests/fixtures"
    HZDHLIP_CLI="$<TARGET_FILE:hzdhlip>")
  add_dependencies(hzdhlip_tests hzdhlip)
  include(GoogleTest)
  gtest_discover_tests(hzdhlip_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()

# Examples: small programs that use the library directly; each also runs as a test.
file(GLOB HZDHLIP_EXAMPLES CONFIGURE_DEPENDS examples/*.cpp)
foreach(example ${HZDHLIP_EXAMPLES})
  get_filename_component(name ${example} NAME_WE)
  add_executable(${name} ${example})
  target_link_libraries(${name} PRIVATE hzdhlip_lib)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
  if(HZDHLIP_BUILD_TESTS)
    add_test(NAME Example.${name} COMMAND ${name} 4.0)
  endif()
endforeach()

if(HZDHLIP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB HZDHLIP_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  add_executable(hzdhlip_bench ${HZDHLIP_BENCH_SOURCES})
  target_link_libraries(hzdhlip_bench PRIVATE hzdhlip_lib benchmark::benchmark benchmark::benchmark_main)
endif()
