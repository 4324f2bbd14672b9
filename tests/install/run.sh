#!/usr/bin/env bash
# The installed package, as a user gets it: installs BUILD_DIR to a fresh prefix, builds
# the downstream project tests/install/downstream against it with find_package(hzdhlip)
# (hzdhlip::core only; checks that neither IPOPT nor GL is on its link line), runs its
# controller on the installed ADAM data, checks hzdhlip.pc and `hzdhlip --version`, then runs
# the Python example and the pytest suite against the installed Python package.
# Usage: tests/install/run.sh [BUILD_DIR]     (a configured and built tree; default build)
set -euo pipefail
cd "$(dirname "$0")/../.."
src=$PWD
build=$(cd "${1:-build}" && pwd)
prefix=$build/install-test
cache() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
fail() { echo "install test: $*" >&2; exit 1; }

rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
libdir=$prefix/$(cache CMAKE_INSTALL_LIBDIR)
[ -d "$prefix/share/hzdhlip/models/adam" ] || fail "no bundled data in $prefix/share/hzdhlip"
# Nothing the installed libraries and tool carry may point into the build machine's checkout.
if grep -rlF "$src/data" "$libdir" "$prefix/bin" >/dev/null; then fail "an installed file names $src/data"; fi
# Run away from the checkout, with no data override: everything comes from the prefix.
unset HZDHLIP_DATA
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "== hzdhlip --version, hzdhlip.pc =="
"$prefix/bin/hzdhlip" --version | grep -x >/dev/null "hzdhlip $(cache CMAKE_PROJECT_VERSION)" || fail "--version"
export PKG_CONFIG_PATH=$libdir/pkgconfig
pkg-config --modversion hzdhlip | grep -x >/dev/null "$(cache CMAKE_PROJECT_VERSION)" || fail "hzdhlip.pc version"
# The same downstream program, compiled with pkg-config's flags instead of CMake.
# shellcheck disable=SC2046
c++ -std=c++20 -O1 tests/install/downstream/main.cpp $(pkg-config --cflags --libs hzdhlip) -Wl,-rpath,"$libdir" \
  -o "$work/walk_pc"
(cd "$work" && ./walk_pc 1) >/dev/null || fail "the pkg-config build does not run"

echo "== downstream C++ project (find_package(hzdhlip), hzdhlip::core) =="
cmake -S tests/install/downstream -B "$work/downstream" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/downstream" >/dev/null
if grep -E 'ipopt|glfw|libGL|hzdhlip_(hzd|sim|viz)' "$work/downstream/CMakeFiles/walk_core.dir/link.txt" ||
   ldd "$work/downstream/walk_core" | grep -E 'ipopt|glfw|libGL|libOpenGL|hzdhlip_(hzd|sim|viz)'; then
  fail "hzdhlip::core brought the optimiser or GL onto the link line"
fi
ldd "$work/downstream/walk_core" | grep -F "$libdir/libhzdhlip_core.so" >/dev/null || fail "walk_core does not use the installed library"
(cd "$work" && ./downstream/walk_core 3) | tee "$work/walk_core.json"

echo "== Python: the example of docs/python.md and the pytest suite =="
export PYTHONPATH=$prefix/$(cache HZDHLIP_PYTHON_INSTALL_DIR)
export PATH=$prefix/bin:$PATH
export PYTHONDONTWRITEBYTECODE=1
export HZDHLIP_DOWNSTREAM_RESULT=$work/walk_core.json
# The installed module, its installed libraries (they find the data next to themselves).
(cd "$work" && /usr/bin/python3 -c '
import hzdhlip, sys
ok = hzdhlip.__file__.startswith(sys.argv[1]) and str(hzdhlip.data_dir()) == sys.argv[1] + "/share/hzdhlip"
sys.exit(0 if ok else 1)' "$prefix") || fail "python3 does not use the installed hzdhlip and its data"
(cd "$work" && /usr/bin/python3 "$src/python/examples/walk.py")
(cd "$work" && /usr/bin/python3 -m pytest -q -p no:cacheprovider "$src/python/tests")
echo "install test: passed"
