// Floating-point samples along a Voronoi arc: for drawing, and for choosing (never deciding)
// where on an unwedged arc the mesher puts a wedge violator.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_SAMPLE_ARC_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_SAMPLE_ARC_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

typedef std::pair<double, double> Sample_point;

// The root in y of c2 y^2 + (c1 x + c4) y + (c0 x^2 + c3 x + c5) nearest to y_prev, by the
// cancellation-free formula; a slightly negative discriminant (rounding at a vertical tangent)
// counts as zero.
inline double nearest_root(const std::array<double, 6>& c, double x, double y_prev) {
  const double A = c[2], B = c[1] * x + c[4], C = (c[0] * x + c[3]) * x + c[5];
  if (A == 0) return B == 0 ? y_prev : -C / B;
  const double q = -0.5 * (B + std::copysign(std::sqrt((std::max)(0.0, B * B - 4 * A * C)), B));
  const double r1 = q / A, r2 = q != 0 ? C / q : r1;
  return std::abs(r1 - y_prev) <= std::abs(r2 - y_prev) ? r1 : r2;
}

// Samples of the conic c from q (excluded) to the end e (included). An x-monotone arc can only
// become vertical at an end, where y changes like the square root of the distance in x: the x
// steps shrink quadratically towards the end so that the samples stay evenly spread there.
inline std::vector<Sample_point> march(const std::array<double, 6>& c, const Sample_point& q,
                                       const Sample_point& e, int per_half) {
  std::vector<Sample_point> r;
  double y = q.second;
  for (int k = 1; k < per_half; ++k) {
    const double u = 1 - double(k) / per_half;
    const double x = e.first + (q.first - e.first) * u * u;
    y = nearest_root(c, x, y);
    r.push_back({x, y});
  }
  r.push_back(e);
  return r;
}

/*!
 * The curve of h from its source to its target, 2 `per_half` + 1 points. A Voronoi arc lies on
 * the bisector conic of its first two owners; its y at a sampled x is the root of the quadratic
 * nearest the previous sample, marching from an interior point of the arc towards both ends.
 * Box sides, lines and vertical arcs are straight (their two ends).
 */
template <class Diagram>
std::vector<Sample_point> sample_arc(const Diagram& d, typename Diagram::Halfedge_const_handle h,
                                     int per_half = 24) {
  const Sample_point s = d.backend().to_double(h->source()->point()),
                     t = d.backend().to_double(h->target()->point());
  const std::vector<std::size_t> o = d.owners(h);
  if (d.on_box_boundary(h) || o.size() < 2 || d.backend().is_vertical(h->curve())) return {s, t};
  const auto f = typename Diagram::Geom_traits().construct_bisector_coefficients_2_object()(
      d.sites()[o[0]], d.sites()[o[1]]);
  if (f[0] == 0 && f[1] == 0 && f[2] == 0) return {s, t}; // equal metrics: a line
  std::array<double, 6> c;
  for (int i = 0; i < 6; ++i) c[i] = CGAL::to_double(f[i]);
  const Sample_point q = d.backend().to_double(d.backend().interior_point(h->curve()));
  std::vector<Sample_point> r = march(c, q, s, per_half);
  std::reverse(r.begin(), r.end());
  r.push_back(q);
  const std::vector<Sample_point> r2 = march(c, q, t, per_half);
  r.insert(r.end(), r2.begin(), r2.end());
  return r;
}

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
