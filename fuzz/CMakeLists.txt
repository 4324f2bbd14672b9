# libFuzzer targets for every file reader and the command line's number parsing: a separate
# build with clang (the main build uses g++), ASan + UBSan on the library and the targets.
#
#   CC=clang-14 CXX=clang++-14 cmake -S fuzz -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build-fuzz -j2
#   scripts/test_fuzz.sh            # builds, seeds the corpora, runs each target for a bounded time
#
# The targets call the readers' public load functions only, so they survive changes inside
# the readers. docs/errors.md says how to run them for longer.
cmake_minimum_required(VERSION 3.22)
project(hzdhlip_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/ needs clang (libFuzzer): CXX=clang++-14 cmake -S fuzz -B build-fuzz")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(HZDHLIP_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)

find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

find_package(glfw3 REQUIRED)

# The library, compiled here with coverage instrumentation for libFuzzer.
file(GLOB_RECURSE HZDHLIP_SOURCES CONFIGURE_DEPENDS ${HZDHLIP_ROOT}/src/hzdhlip/*.cpp)
add_library(hzdhlip_fuzz_lib STATIC ${HZDHLIP_SOURCES})
# Compiled in batches of 8 sources (a unity build): the headers are parsed once a batch, which
# halves this tree's build time (4.6 against about 10 min on 2 cores). A name defined in two
# sources' anonymous namespaces then collides here first: such a helper belongs in util/.
set_target_properties(hzdhlip_fuzz_lib PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_include_directories(hzdhlip_fuzz_lib PUBLIC ${HZDHLIP_ROOT}/src ${MUJOCO_INCLUDE_DIR})
# The bundled data, found as the library finds it: relative to the (static) executable's
# folder, here build-fuzz/ -> the source tree's data/.
file(RELATIVE_PATH HZDHLIP_FUZZ_DATA_RELATIVE ${CMAKE_CURRENT_BINARY_DIR} ${HZDHLIP_ROOT}/data)
target_compile_definitions(hzdhlip_fuzz_lib PUBLIC HZDHLIP_DATA_DIR="${HZDHLIP_ROOT}/data"
                           HZDHLIP_DATA_RELATIVE="${HZDHLIP_FUZZ_DATA_RELATIVE}")
target_compile_options(hzdhlip_fuzz_lib PUBLIC ${SANITIZE} -fsanitize=fuzzer-no-link)
target_link_options(hzdhlip_fuzz_lib PUBLIC ${SANITIZE})
target_link_libraries(hzdhlip_fuzz_lib PUBLIC ${MUJOCO_LIBRARY} Eigen3::Eigen yaml-cpp
                      nlohmann_json::nlohmann_json spdlog::spdlog PkgConfig::IPOPT CLI11::CLI11 glfw)

# One executable per fuzz_*.cpp.
file(GLOB FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${FUZZ_TARGETS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE hzdhlip_fuzz_lib)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# The command-line tool on the same sanitized library, for the CLI and viz tests; its
# version header from the top-level project's version.
file(STRINGS ${HZDHLIP_ROOT}/CMakeLists.txt version_line REGEX "^project\\(hzdhlip VERSION")
string(REGEX MATCH "([0-9]+)\\.([0-9]+)\\.([0-9]+)" PROJECT_VERSION "${version_line}")
set(PROJECT_VERSION_MAJOR ${CMAKE_MATCH_1})
set(PROJECT_VERSION_MINOR ${CMAKE_MATCH_2})
set(PROJECT_VERSION_PATCH ${CMAKE_MATCH_3})
configure_file(${HZDHLIP_ROOT}/cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/hzdhlip/version.hpp @ONLY)
file(GLOB HZDHLIP_APP_SOURCES CONFIGURE_DEPENDS ${HZDHLIP_ROOT}/app/*.cpp)
add_executable(hzdhlip ${HZDHLIP_APP_SOURCES})
target_link_libraries(hzdhlip PRIVATE hzdhlip_fuzz_lib)
target_compile_definitions(hzdhlip PRIVATE HZDHLIP_HAVE_GLFW=1)
target_include_directories(hzdhlip PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
# A unity build as the library: 1.1 against 2.9 min.
set_target_properties(hzdhlip PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)

# The fast part of the test suite on the same sanitized library and tool (scripts/test_sanitize.sh):
# the readers, dynamics, controller, estimator, H-LIP, gait and NLP code, the CLI (the hostile
# input table included) and the plots and renderer, under ASan + UBSan without a second
# sanitized build. Left out: the Slurm cluster test, and the long closed-loop walks and
# IPOPT solves.
find_package(GTest REQUIRED)
file(GLOB_RECURSE SANITIZED_TESTS CONFIGURE_DEPENDS ${HZDHLIP_ROOT}/tests/*.cpp)
list(FILTER SANITIZED_TESTS EXCLUDE REGEX
     "/tests/(slurm|install)/|/test_closed_loop\\.cpp$|/test_command_tracking\\.cpp$|/test_robustness\\.cpp$|/test_ablation\\.cpp$|/test_hzd_solve\\.cpp$")
add_executable(hzdhlip_tests_sanitized ${SANITIZED_TESTS})
target_include_directories(hzdhlip_tests_sanitized PRIVATE ${HZDHLIP_ROOT}/tests)
target_compile_definitions(hzdhlip_tests_sanitized PRIVATE HZDHLIP_TEST_FIXTURES="${HZDHLIP_ROOT}/tests/fixtures"
                           HZDHLIP_CLI="$<TARGET_FILE:hzdhlip>")
target_link_libraries(hzdhlip_tests_sanitized PRIVATE hzdhlip_fuzz_lib GTest::gtest GTest::gtest_main)
add_dependencies(hzdhlip_tests_sanitized hzdhlip)
