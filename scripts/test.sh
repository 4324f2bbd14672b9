#!/usr/bin/env bash
# Installs what the tests need, builds, and runs the whole test suite under CTest, then the
# fast part of it under ASan + UBSan and the bounded fuzz runs (docs/errors.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
(cd build && ctest --output-on-failure -j"$(nproc)")
scripts/test_sanitize.sh
scripts/test_fuzz.sh
