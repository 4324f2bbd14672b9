#!/usr/bin/env bash
# Installs what the tests need, builds, and runs the test suite: the unit and CLI tests
# under CTest; the installed package (install to a prefix, a downstream CMake project, the
# Python example and the pytest suite; tests/install/run.sh); the bounded fuzz runs
# (docs/errors.md). The sanitizer run (scripts/test_sanitize.sh) is not part of it yet.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
(cd build && ctest --output-on-failure -j"$(nproc)")
tests/install/run.sh build
scripts/test_fuzz.sh
