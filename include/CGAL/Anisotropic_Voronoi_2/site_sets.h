// Reproducible site sets for tests, benchmarks and examples: random sites with random metrics,
// and mesh-like jittered grids with a smooth metric whose sizes follow the spacing.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_SITE_SETS_H
#define CGAL_ANISOTROPIC_VORONOI_2_SITE_SETS_H

#include <CGAL/Anisotropic_metric_2.h>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <random>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {

namespace internal {
inline double round_to_grid(double v) { return std::round(v * 1048576) / 1048576; } // 2^-20

template <class K>
Anisotropic_metric_2<K> rotated_metric(double l1, double l2, double t) {
  const double c = std::cos(t), s = std::sin(t);
  return Anisotropic_metric_2<K>::from_doubles(round_to_grid(c * c * l1 + s * s * l2),
                                               round_to_grid(c * s * (l1 - l2)),
                                               round_to_grid(s * s * l1 + c * c * l2));
}
} // namespace internal

/// n sites uniform in the unit square; metric eigenvalues in [1,10] x [1, max_ratio].
template <class K>
std::vector<Anisotropic_site_2<K>> random_sites(int n, unsigned seed, double max_ratio) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Anisotropic_site_2<K>> s;
  for (int i = 0; i < n; ++i) {
    const double l2 = 1 + 9 * U(rng), l1 = l2 * (1 + (max_ratio - 1) * U(rng));
    const double x = internal::round_to_grid(U(rng)), y = internal::round_to_grid(U(rng));
    s.emplace_back(typename K::Point_2(x, y), internal::rotated_metric<K>(l1, l2, M_PI * U(rng)));
  }
  return s;
}

/// The metric of jittered_grid_sites(), with sizes that follow the grid's spacing 1/k.
enum class Grid_metric {
  turning,   ///< M = R(t) diag(1/h1^2, 1/h2^2) R(t)^T, h1 = 1.5 (1 + x/2) / k, h2 = h1 / 3, t = 90 deg * x
  isotropic, ///< M = I / h^2, h = 1.5 / k: every bisector a line, the diagram Euclidean
  constant   ///< h1 = 2 / k, h2 = h1 / 3 at 30 deg everywhere: lines, an affine image of Euclidean
};

/// About n sites on a jittered k x k grid of the unit square (k = round(sqrt n)), with a
/// metric whose sizes follow the spacing (by default the direction turns across the square).
/// Row-major order.
template <class K>
std::vector<Anisotropic_site_2<K>> jittered_grid_sites(int n, unsigned seed,
                                                       Grid_metric metric = Grid_metric::turning) {
  const int k = std::max(1, int(std::lround(std::sqrt(double(n)))));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  std::vector<Anisotropic_site_2<K>> s;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const double x = internal::round_to_grid((i + 0.5 + U(rng)) / k),
                   y = internal::round_to_grid((j + 0.5 + U(rng)) / k);
      double h1 = 1.5 * (1 + x / 2) / k, h2 = h1 / 3, t = M_PI / 2 * x;
      if (metric == Grid_metric::isotropic) h1 = h2 = 1.5 / k, t = 0;
      if (metric == Grid_metric::constant) h1 = 2.0 / k, h2 = h1 / 3, t = M_PI / 6;
      s.emplace_back(typename K::Point_2(x, y), internal::rotated_metric<K>(1 / (h1 * h1), 1 / (h2 * h2), t));
    }
  return s;
}

/// Shuffles the sites, or puts them in Morton (Z) order of their double coordinates.
template <class K>
void reorder_sites(std::vector<Anisotropic_site_2<K>>& s, bool spatial, unsigned seed) {
  if (!spatial) {
    std::shuffle(s.begin(), s.end(), std::mt19937(seed));
    return;
  }
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& v : s) {
    const double x = CGAL::to_double(v.point.x()), y = CGAL::to_double(v.point.y());
    x0 = std::min(x0, x); x1 = std::max(x1, x); y0 = std::min(y0, y); y1 = std::max(y1, y);
  }
  auto key = [&](const Anisotropic_site_2<K>& v) {
    const auto q = [](double t) { return std::uint32_t(std::min(65535.0, std::max(0.0, t * 65535))); };
    const std::uint32_t a = q((CGAL::to_double(v.point.x()) - x0) / std::max(1e-300, x1 - x0)),
                        b = q((CGAL::to_double(v.point.y()) - y0) / std::max(1e-300, y1 - y0));
    std::uint64_t k = 0;
    for (int i = 0; i < 16; ++i) k |= std::uint64_t((a >> i) & 1) << (2 * i) | std::uint64_t((b >> i) & 1) << (2 * i + 1);
    return k;
  };
  std::stable_sort(s.begin(), s.end(), [&](const Anisotropic_site_2<K>& u, const Anisotropic_site_2<K>& v) {
    return key(u) < key(v);
  });
}

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
