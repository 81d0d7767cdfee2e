#!/bin/sh
# Installs what is missing, builds everything and runs the whole test suite; the doc build
# (Doxygen, warnings are errors) is part of the build. Optimised, but without -DNDEBUG, so that
# CGAL's assertions and preconditions stay on in the tests.
set -e
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build/tests -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g0" -DAVD_BUILD_DOC=ON >/dev/null
cmake --build build/tests -j2
ctest --test-dir build/tests --output-on-failure
