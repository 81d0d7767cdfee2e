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

/// a x^2 + b xy + c y^2 + d x + e y + f over a box, in interval arithmetic.
template <class Coefficients>
Interval evaluate(const Coefficients& f, const Interval_box& b) {
  return interval(f[0]) * square(b.x) + interval(f[1]) * b.x * b.y + interval(f[2]) * square(b.y) +
         interval(f[3]) * b.x + interval(f[4]) * b.y + interval(f[5]);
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
