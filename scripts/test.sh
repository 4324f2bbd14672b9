#!/usr/bin/env bash
# Installs what the tests need, builds, and runs the test suite: the unit and CLI tests
# under CTest, then the installed package (install to a prefix, a downstream CMake project,
# the Python example and the pytest suite; tests/install/run.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
(cd build && ctest --output-on-failure -j"$(nproc)")
tests/install/run.sh build
