// Certified boxes around arcs of conics, for the interval filters of the loose diagram.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_ARC_BOUNDS_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_ARC_BOUNDS_H

#include <CGAL/Interval_nt.h>

#include <array>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

typedef Interval_nt<> Interval;

/// An axis-parallel box as two intervals.
struct Interval_box {
  Interval x, y;
  Interval_box join(const Interval_box& o) const {
    return {Interval(std::min(x.inf(), o.x.inf()), std::max(x.sup(), o.x.sup())),
            Interval(std::min(y.inf(), o.y.inf()), std::max(y.sup(), o.y.sup()))};
  }
};

template <class FT>
Interval interval(const FT& v) { return Interval(CGAL::to_interval(v)); }

/// a x^2 + b xy + c y^2 + d x + e y + f over a box, in interval arithmetic, expanded around
/// the box centre (x0, y0) so that the large terms of a small box do not cancel badly:
/// f(x0, y0) + f_x dx + f_y dy + a dx^2 + b dx dy + c dy^2.
template <class Coefficients>
Interval evaluate(const Coefficients& f, const Interval_box& b) {
  const double x0 = (b.x.inf() + b.x.sup()) / 2, y0 = (b.y.inf() + b.y.sup()) / 2;
  const Interval X(x0), Y(y0), dx = b.x - X, dy = b.y - Y;
  const Interval A = interval(f[0]), B = interval(f[1]), C = interval(f[2]), D = interval(f[3]),
                 E = interval(f[4]), F = interval(f[5]);
  const Interval value = A * X * X + B * X * Y + C * Y * Y + D * X + E * Y + F;
  const Interval fx = 2 * A * X + B * Y + D, fy = B * X + 2 * C * Y + E;
  return value + fx * dx + fy * dy + A * square(dx) + B * dx * dy + C * square(dy);
}

/*!
 * A box that contains the x-monotone arc of the conic f (exact coefficients, FT) whose ends lie
 * in the boxes p and q. Inside its x-range a non-vertical arc is highest or lowest only where
 * f_x = 2a x + b y + d vanishes. With a != 0, eliminating x gives
 * (4ac - b^2) y^2 + (4ae - 2bd) y + (4af - d^2) = 0, whose roots (with x = -(b y + d) / 2a)
 * are the candidates; a candidate joins the box when its x may be in the arc's x-range. With
 * a = 0, f_x vanishes on the conic only along lines of it, which the arc's ends bound.
 * `vertical` arcs lie between their ends.
 */
template <class Coefficients>
Interval_box conic_arc_box(const Coefficients& f, const Interval_box& p, const Interval_box& q,
                           bool vertical) {
  typedef typename Coefficients::value_type FT;
  Interval_box r = p.join(q);
  if (vertical || f[0] == 0) return r;
  const FT &a = f[0], &b = f[1], &c = f[2], &d = f[3], &e = f[4], &g = f[5];
  const FT L = 4 * a * c - b * b, B = 4 * a * e - 2 * b * d, C = 4 * a * g - d * d;
  std::array<Interval, 2> ys;
  int n = 0;
  if (L != 0) {
    const FT disc = B * B - 4 * L * C;
    if (disc < 0) return r;
    const Interval s = sqrt(interval(disc));
    ys[n++] = (-interval(B) + s) / interval(2 * L);
    ys[n++] = (-interval(B) - s) / interval(2 * L);
  } else if (B != 0) {
    ys[n++] = -interval(C) / interval(B);
  }
  for (int i = 0; i < n; ++i) {
    const Interval x = -(interval(b) * ys[i] + interval(d)) / interval(2 * a);
    if (x.sup() >= r.x.inf() && x.inf() <= r.x.sup()) r = r.join({r.x, ys[i]});
  }
  return r;
}

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
