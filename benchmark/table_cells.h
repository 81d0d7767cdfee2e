// The numbers of the benchmark drivers' markdown rows, written as bench_mesher and
// measure_mesh must both write them (so that RESULTS.md compares meshers by one rule).
#ifndef AVD_BENCHMARK_TABLE_CELLS_H
#define AVD_BENCHMARK_TABLE_CELLS_H

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

inline std::string fixed(double x, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

// Bounds shown rounded the safe way: a minimum angle down, a maximum ratio up (to 0.1 and 0.01),
// so that a printed 20.0 or 1.00 is never a rounded violation (1e-9 absorbs the doubles' error).
inline std::string angle_down(double degrees) { return fixed(std::floor(degrees * 10 + 1e-9) / 10, 1); }
inline std::string ratio_up(double r) { return fixed(std::ceil(r * 100 - 1e-9) / 100, 2); }

#endif
