// Site generators shared by the diagram tests: coordinates and metric entries on the 2^-10
// grid, so that the exact computations stay on small rationals.
#ifndef AVD_TEST_SITES_H
#define AVD_TEST_SITES_H

#include <CGAL/Anisotropic_metric_2.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <random>
#include <vector>

namespace avd_test {

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef CGAL::Anisotropic_site_2<K> Site;
typedef CGAL::Anisotropic_metric_2<K> Metric;

inline double r10(double v) { return std::round(v * 1024) / 1024; }

/// R(t) diag(l1, l2) R(t)^T, entries rounded to the 2^-10 grid.
inline Metric metric(double l1, double l2, double t) {
  const double c = std::cos(t), s = std::sin(t);
  return Metric::from_doubles(r10(c * c * l1 + s * s * l2), r10(c * s * (l1 - l2)),
                              r10(s * s * l1 + c * c * l2));
}

/// Random sites in the unit square, eigenvalue ratios up to 1:100.
inline std::vector<Site> random_sites(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Site> s;
  for (int i = 0; i < n; ++i) {
    const double l2 = 1 + 9 * U(rng), l1 = l2 * (1 + 99 * U(rng));
    s.emplace_back(K::Point_2(r10(U(rng)), r10(U(rng))), metric(l1, l2, M_PI * U(rng)));
  }
  return s;
}

/// A k x k jittered grid with a smooth metric whose sizes follow the spacing and whose
/// direction turns by 90 degrees across the square.
inline std::vector<Site> grid_sites(unsigned seed, int k) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  std::vector<Site> s;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const double x = (i + 0.5 + U(rng)) / k, y = (j + 0.5 + U(rng)) / k;
      const double h1 = 1.5 * (1 + x / 2) / k, h2 = h1 / 3;
      s.emplace_back(K::Point_2(r10(x), r10(y)), metric(1 / (h1 * h1), 1 / (h2 * h2), M_PI / 2 * x));
    }
  return s;
}

} // namespace avd_test

#endif
