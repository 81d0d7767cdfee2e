#!/bin/sh
# Remakes the figures of the Anisotropic_Voronoi_2 manual with the avd tool and prints the
# avd summaries (the manual quotes them).
# usage: doc/Anisotropic_Voronoi_2/fig/make_figures.sh [AVD]   (default: build/release/examples/avd)
set -e
fig=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$fig/../../.." && pwd)
avd=${1:-$top/build/release/examples/avd}
[ -x "$avd" ] || { echo "make_figures.sh: no avd at $avd (build the avd target first)" >&2; exit 1; }
cd "$top"
out=doc/Anisotropic_Voronoi_2/fig
"$avd" data/default_sites.txt --svg $out/default_isocontours.svg --isocontours
"$avd" $out/orphan_sites.txt --box -2 -2 2 2 --svg $out/orphans.svg --isocontours
"$avd" $out/dual_sites.txt --box 0 0 1 1 --svg $out/dual.svg --dual
