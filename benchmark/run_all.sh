#!/bin/sh
# Runs every timing quoted in benchmark/RESULTS.md (Release build), one process at a time.
set -e
cd "$(dirname "$0")/.."
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j2 --target bench_diagram avd >/dev/null
B=./build/release/benchmark/bench_diagram
echo "## $(date -u '+%Y-%m-%d %H:%M UTC') on $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo '$ bench_diagram --backend algebraic --input mesh 10 30 100 300 1000'
$B --backend algebraic --input mesh 10 30 100 300 1000
echo '$ bench_diagram --backend algebraic --input random 10 30 100 300'
$B --backend algebraic --input random 10 30 100 300
echo '$ bench_diagram --backend conic --input mesh 9 16'
$B --backend conic --input mesh 9 16
echo '$ bench_diagram --backend conic --input random 5 10'
$B --backend conic --input random 5 10
echo '$ bench_diagram --input mesh --write-sites /tmp/mesh1024.txt 1024; time avd /tmp/mesh1024.txt --box 0 0 1 1'
$B --input mesh --write-sites /tmp/mesh1024.txt 1024
/usr/bin/time -f "avd wall %e s, max RSS %M kB" ./build/release/examples/avd /tmp/mesh1024.txt --box 0 0 1 1
