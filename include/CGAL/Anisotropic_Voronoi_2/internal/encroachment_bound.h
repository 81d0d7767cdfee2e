// A necessary condition for encroachment (Section 9) in floating point, which lets a mesher
// skip the exact test for the many sites that lie far from a subsegment.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_ENCROACHMENT_BOUND_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_ENCROACHMENT_BOUND_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

/// A site in doubles: its point, and the square roots of the extreme eigenvalues of its
/// metric, which bound d(p) / |p - site| from below and above.
struct Site_reach {
  double x, y, low, high;
};

/// The reach of a site (the smaller eigenvalue as det / lambda_max, which does not cancel).
template <class Site>
Site_reach site_reach(const Site& s) {
  const double a = CGAL::to_double(s.metric.m11()), b = CGAL::to_double(s.metric.m12()),
               c = CGAL::to_double(s.metric.m22());
  const double high = 0.5 * (a + c) + std::hypot(0.5 * (a - c), b);
  return {CGAL::to_double(s.point.x()), CGAL::to_double(s.point.y()),
          std::sqrt(CGAL::to_double(s.metric.determinant()) / high), std::sqrt(high)};
}

/*!
 * False only if w cannot encroach upon the segment ab. A point z of ab that w is nearer than
 * a and b has
 *   low_w |w - z| <= d_w(z) < min(d_a(z), d_b(z)) <= max over t of min(t A, (1 - t) B) = A B / (A + B)
 * with A = high_a |ab| and B = high_b |ab|. Lengths get a slack far above their rounding
 * (64 ulps of the largest coordinate), the rest a factor 1e-6.
 */
inline bool may_encroach(const Site_reach& w, const Site_reach& a, const Site_reach& b) {
  const double ex = b.x - a.x, ey = b.y - a.y, l2 = ex * ex + ey * ey;
  const double t = l2 > 0 ? (std::min)(1.0, (std::max)(0.0, ((w.x - a.x) * ex + (w.y - a.y) * ey) / l2)) : 0;
  const double slack = 64 * std::numeric_limits<double>::epsilon() *
                       (std::max)({std::abs(w.x), std::abs(w.y), std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)});
  const double dist = std::hypot(w.x - a.x - t * ex, w.y - a.y - t * ey) - slack, length = std::sqrt(l2) + slack;
  if (!(dist > 0)) return true;
  const double A = a.high * length, B = b.high * length;
  return !(w.low * dist * (1 - 1e-6) > (1 + 1e-6) * A * B / (A + B));
}

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
