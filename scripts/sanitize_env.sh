# The sanitizers' run-time options for the clang tree's binaries (sourced by
# scripts/test_sanitize.sh and scripts/test_fuzz.sh). MuJoCo, Mesa, GLFW and IPOPT are not
# built with the sanitizers; their allocations kept until exit are not ours
# (scripts/sanitize.supp lists them).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_odr_violation=0"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitize.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
