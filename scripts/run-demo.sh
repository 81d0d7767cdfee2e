#!/bin/sh
# Installs what is missing, builds the `avd` tool and computes the exact anisotropic
# Voronoi diagram of the bundled site set: writes out/default.svg and prints a summary.
set -e
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j2 --target avd
mkdir -p out
./build/release/examples/avd data/default_sites.txt --svg out/default.svg "$@"
