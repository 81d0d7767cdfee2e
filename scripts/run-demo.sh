#!/bin/sh
# Installs what is missing, builds the `avmesh` tool and meshes the bundled face domain
# (data/poly/face.poly, from Triangle's distribution) under a constant rotated metric with no
# angle below 20 degrees in the metric: writes out/face.{node,ele,poly,vtu,msh,svg} (the SVG
# shows the anisotropic Voronoi diagram under the mesh, like Figure 1) and prints a summary.
set -e
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j2 --target avmesh
mkdir -p out
./build/release/examples/avmesh data/poly/face.poly --metric const:0.3,0.1,30 --min-angle 20 \
  --output out/face --format node,vtu,msh,svg --svg-diagram "$@"
