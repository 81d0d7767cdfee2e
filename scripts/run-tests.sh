#!/bin/sh
# Installs what is missing, builds everything (Release with assertions off is NOT used:
# tests run with CGAL's assertions on), runs the whole test suite and the doc build.
set -e
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build/tests -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAVD_BUILD_DOC=ON >/dev/null
cmake --build build/tests -j2
ctest --test-dir build/tests --output-on-failure
