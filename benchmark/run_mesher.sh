#!/bin/sh
# Runs the mesher benchmark of benchmark/RESULTS.md (issue 4) in one run, one process at a
# time: the anisotropic mesher, CGAL's Delaunay_mesher_2 on the isotropic case, and FreeFem++
# (adaptmesh, IsMetric=1) and Gmsh (BAMG) on the anisotropic cases with the same metric, every
# mesh measured by the same code (bench_mesher for its own meshes, measure_mesh for the peers').
# Prints one markdown table on stdout; the commands and progress go to stderr. A peer that is
# missing and cannot be installed (apt-get, as root) is skipped. The machine is shared: run it as
#   nice -n 10 benchmark/run_mesher.sh
set -e
cd "$(dirname "$0")/.."
ROOT=$(pwd)

for p in freefem++:FreeFem++ gmsh:gmsh; do
  command -v "${p#*:}" >/dev/null && continue
  if [ "$(id -u)" = 0 ] && DEBIAN_FRONTEND=noninteractive apt-get install -y "${p%%:*}" >/dev/null 2>&1; then
    continue
  fi
  echo "run_mesher.sh: ${p%%:*} is missing and could not be installed: its rows are skipped" >&2
done

cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j1 --target bench_mesher measure_mesh >/dev/null
B=$ROOT/build/release/benchmark/bench_mesher
MM=$ROOT/build/release/benchmark/measure_mesh

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp benchmark/peers/*.edp benchmark/peers/*.idp benchmark/peers/*.geo "$work"
for d in unit_square ugawg_cube_cylinder_z0; do
  awk -v format=freefem -f benchmark/peers/poly2peers.awk data/poly/$d.poly > "$work/$d.idp.tmp"
  mv "$work/$d.idp.tmp" "$work/$d.idp"
  awk -v format=gmsh -f benchmark/peers/poly2peers.awk data/poly/$d.poly > "$work/$d.geo.tmp"
  mv "$work/$d.geo.tmp" "$work/$d.geo"
done

# Keeps the table rows only: CGAL's modular gcd prints "UNLUCKY PRIME !!" on stdout.
rows() {
  echo "\$ $*" >&2
  "$@" > "$work/rows"
  grep '^|' "$work/rows"
}

now() { date +%s.%N; }

# peer NAME DOMAIN METRIC OUTPUT COMMAND...: runs COMMAND in the scratch directory, times it
# (process start to exit) and measures OUTPUT against METRIC and R = 0.58.
peer() {
  name=$1 domain=$2 metric=$3 output=$4
  shift 4
  command -v "$1" >/dev/null || return 0
  echo "\$ (cd $work && $*)" >&2
  rm -f "$work/$output" "$work/peer.row"
  t0=$(now)
  if ! (cd "$work" && "$@" > "$work/peer.log" 2>&1); then
    echo "run_mesher.sh: $name failed on $domain:$metric (log: $(tail -1 "$work/peer.log"))" >&2
    return 0
  fi
  t1=$(now)
  "$MM" --mesher "$name" --domain "$domain" --max-radius 0.58 \
    --seconds "$(awk "BEGIN { printf \"%.2f\", $t1 - $t0 }")" "$work/$output" "$metric" | tee "$work/peer.row"
}

# The ratio "max radius / R" of the last peer row (its 11th field).
peer_ratio() { grep '^|' "$work/peer.row" | tail -1 | awk -F'|' '{ gsub(/ /, "", $11); print $11 }'; }

versions=$(dpkg-query -W -f '${Package} ${Version}, ' freefem++ gmsh libcgal-dev 2>/dev/null || true)
echo "## $(date -u '+%Y-%m-%d %H:%M UTC') on $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); ${versions%, }"
echo
# anisotropic DOMAIN METRIC [OPTION...]: the mesher at R = 0.58 (unit edges in the metric, the
# peers' target), as avmesh does by default (seeded, look-ahead 0.8), without the look-ahead and
# without seeds, then the peers on the same domain and metric.
anisotropic() {
  domain=$1 metric=$2
  shift 2
  rows "$B" "$@" "$domain:$metric:0.58"
  rows "$B" "$@" --look-ahead 0 "$domain:$metric:0.58"
  rows "$B" "$@" --no-seeds "$domain:$metric:0.58"
  peer "FreeFem++ adaptmesh ×5" "$domain" "$metric" freefem.msh FreeFem++ -nw -v 0 "${metric}_$domain.edp"
  # Like for like: FreeFem++ aims at unit edges and exceeds R; with the metric scaled by
  # 1.05 (max radius / R)^2 it (nearly) meets the bound that ours guarantees.
  if [ -s "$work/peer.row" ] && [ "$(awk -v r="$(peer_ratio)" 'BEGIN { print (r > 1) }')" = 1 ]; then
    scale=$(awk -v r="$(peer_ratio)" 'BEGIN { printf "%.2f", 1.05 * r * r }')
    peer "FreeFem++ adaptmesh ×5, metric ×$scale" "$domain" "$metric" freefem.msh \
      FreeFem++ -nw -v 0 "${metric}_$domain.edp" -metric-scale "$scale"
  fi
  peer "Gmsh BAMG" "$domain" "$metric" gmsh.msh gmsh -2 "${metric}_$domain.geo" -o gmsh.msh
}

$B --header
rows "$B" --mesh2 0.1 unit_square
rows "$B" --mesh2 0.01 unit_square
rows "$B" unit_square:identity:0.1
rows "$B" unit_square:identity:0.01
rows "$B" --no-seeds unit_square:identity:0.1
rows "$B" --no-seeds unit_square:identity:0.01
anisotropic unit_square linear
anisotropic unit_square hypshock
anisotropic ugawg_cube_cylinder_z0 polar2 --max-sites 3000
