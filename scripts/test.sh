#!/usr/bin/env bash
# Installs what the tests need, builds, and runs the test suite: the unit and CLI tests
# under CTest; the installed package (install to a prefix, a downstream CMake project, the
# Python example and the pytest suite; tests/install/run.sh); the bounded fuzz runs
# (docs/errors.md); the fast unit tests under ASan + UBSan (scripts/test_sanitize.sh), in the
# same clang tree as the fuzz targets.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build hzdhlip_suite
(cd build && ctest --output-on-failure -j"$(nproc)")
tests/install/run.sh build
scripts/test_sanitize.sh
scripts/test_fuzz.sh
