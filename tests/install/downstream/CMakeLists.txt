# A project outside hzdhlip that uses the installed package: find_package(hzdhlip) and the
# controller alone (hzdhlip::core: no optimiser, no OpenGL on its link line).
#   cmake -S tests/install/downstream -B build/downstream -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.22)
project(hzdhlip_downstream LANGUAGES CXX)

find_package(hzdhlip 0.1 REQUIRED)
add_executable(walk_core main.cpp)
target_link_libraries(walk_core PRIVATE hzdhlip::core)
