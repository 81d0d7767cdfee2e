// Certified boxes around arcs of conics, for the interval filters of the loose diagram.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_ARC_BOUNDS_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_ARC_BOUNDS_H

#include <CGAL/Anisotropic_Voronoi_2/internal/Upward_rounding.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/to_interval.h>
#include <CGAL/Interval_nt.h>

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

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
Interval interval(const FT& v) { return Interval(internal::to_interval(v)); }

/// The coefficients a, b, c, d, e, f of a x^2 + b xy + c y^2 + d x + e y + f, as intervals.
typedef std::array<Interval, 6> Interval_conic;

template <class Coefficients>
Interval_conic interval_conic(const Coefficients& f) {
  Interval_conic r;
  for (int i = 0; i < 6; ++i) r[i] = interval(f[i]);
  return r;
}

/// The conic f over a box, in interval arithmetic, expanded around the box centre (x0, y0) so
/// that the large terms of a small box do not cancel badly:
/// f(x0, y0) + f_x dx + f_y dy + a dx^2 + b dx dy + c dy^2, where |dx| <= hx and |dy| <= hy:
/// the terms odd in dx or dy lie in [-r, r], r = |f_x| hx + |f_y| hy + |b| hx hy, and
/// dx^2, dy^2 in [0, hx^2], [0, hy^2] (as tight as the interval products, with fewer of them).
/// Only while an Upward_rounding is alive (loops hold one for all their evaluations).
inline Interval evaluate_upward(const Interval_conic& f, const Interval_box& b) {
  typedef Fast_interval I;
  const double x0 = (b.x.inf() + b.x.sup()) / 2, y0 = (b.y.inf() + b.y.sup()) / 2;
  const double hx = (std::max)(x0 - b.x.inf(), b.x.sup() - x0),
               hy = (std::max)(y0 - b.y.inf(), b.y.sup() - y0);
  const I X(x0), Y(y0);
  const I A = fast(f[0]), B = fast(f[1]), C = fast(f[2]), D = fast(f[3]), E = fast(f[4]),
          F = fast(f[5]);
  const I AX = A * X, BY = B * Y, CY = C * Y;
  const I P = AX + BY + D, Q = CY + E; // value = P x0 + Q y0 + F
  const I value = P * X + Q * Y + F;
  const I fx = P + AX, fy = B * X + CY + Q;
  auto magnitude = [](const I& v) { return (std::max)(-v.inf(), v.sup()); };
  const double r = magnitude(fx) * hx + magnitude(fy) * hy + magnitude(B) * (hx * hy);
  if (!(r <= std::numeric_limits<double>::max())) return Interval::largest(); // unbounded, NaN
  return safe(value + I(-r, r) + A * I(0, hx * hx) + C * I(0, hy * hy));
}
/// The same, under its own rounding mode.
inline Interval evaluate(const Interval_conic& f, const Interval_box& b) {
  const Upward_rounding upward; // so every double rounds up: upper bounds
  return evaluate_upward(f, b);
}

/*!
 * Whether s g > 0 (s = 1 or -1) at every point of the curve f = 0 in the box b, shown by a
 * member s g + l f of their pencil (equal to s g on the curve) that is positive on all of b.
 * l is chosen, in doubles, to make it positive at the corners: where f and g are nearly
 * affine, as across a long arc of a bisector, one test does what many halvings would.
 * False says nothing. Only while an Upward_rounding is alive.
 */
inline bool pencil_certifies_upward(const Interval_conic& f, const Interval_conic& g, int s,
                                    const Interval_box& b) {
  auto at = [](const Interval_conic& c, double x, double y) { // (a guide: rounding is free)
    auto m = [&c](int i) { return c[i].inf() / 2 + c[i].sup() / 2; };
    return (m(0) * x + m(1) * y + m(3)) * x + (m(2) * y + m(4)) * y + m(5);
  };
  const double inf = std::numeric_limits<double>::infinity();
  double lo = -inf, hi = inf; // s g + l f > 0 at a corner bounds l on one side
  for (double x : {b.x.inf(), b.x.sup()})
    for (double y : {b.y.inf(), b.y.sup()}) {
      const double fv = at(f, x, y), gv = s * at(g, x, y);
      if (fv > 0) lo = (std::max)(lo, -gv / fv);
      else if (fv < 0) hi = (std::min)(hi, -gv / fv);
      else if (!(gv > 0)) return false;
    }
  if (!(lo < hi)) return false;
  const double l = lo == -inf ? (hi == inf ? 0 : hi - 1 - std::abs(hi))
                   : hi == inf ? lo + 1 + std::abs(lo)
                               : lo / 2 + hi / 2;
  if (!std::isfinite(l)) return false;
  Interval_conic h;
  for (int i = 0; i < 6; ++i)
    h[i] = safe(Fast_interval(s) * fast(g[i]) + Fast_interval(l) * fast(f[i]));
  return evaluate_upward(h, b).inf() > 0;
}

/*!
 * Whether g may be negative (or, if `zero`, vanish) at a point of the curve f = 0 in the box
 * b (null f: at a point of b), false only when that is certain. A box of a long arc holds
 * much where the arc is not: b is halved across its longer side, depth first, keeping the
 * halves where f may vanish and g may be negative (vanish), down to `depth` halvings and
 * `budget` boxes in all.
 */
inline bool may_be_on(const Interval_conic* f, const Interval_conic& g, const Interval_box& b,
                      bool zero, int depth, int budget) {
  const Upward_rounding upward; // once for all the evaluations
  boost::container::small_vector<std::pair<Interval_box, int>, 16> todo = {{b, 0}};
  while (!todo.empty()) {
    const Interval_box c = todo.back().first;
    const int level = todo.back().second;
    todo.pop_back();
    const Interval w = evaluate_upward(g, c);
    if (w.inf() > 0 || (zero && w.sup() < 0)) continue;
    if (f) {
      const Interval v = evaluate_upward(*f, c);
      if (v.inf() > 0 || v.sup() < 0) continue;
      if (pencil_certifies_upward(*f, g, 1, c) || (zero && pencil_certifies_upward(*f, g, -1, c)))
        continue;
    }
    if (level == depth || --budget <= 0) return true;
    const bool across_x = c.x.sup() - c.x.inf() >= c.y.sup() - c.y.inf();
    const Interval& side = across_x ? c.x : c.y;
    const double m = side.inf() / 2 + side.sup() / 2;
    if (!(m > side.inf() && m < side.sup())) return true; // too small to halve
    const Interval lo(side.inf(), m), hi(m, side.sup());
    todo.push_back({across_x ? Interval_box{hi, c.y} : Interval_box{c.x, hi}, level + 1});
    todo.push_back({across_x ? Interval_box{lo, c.y} : Interval_box{c.x, lo}, level + 1});
  }
  return false;
}

/// Whether g may be negative at a point of the curve f = 0 in b, as may_be_on().
inline bool may_be_negative_on(const Interval_conic* f, const Interval_conic& g,
                               const Interval_box& b, int depth = 10, int budget = 64) {
  return may_be_on(f, g, b, false, depth, budget);
}

/// Whether g may vanish at a point of the curve f = 0 in b, as may_be_on().
inline bool may_vanish_on(const Interval_conic* f, const Interval_conic& g, const Interval_box& b,
                          int depth, int budget) {
  return may_be_on(f, g, b, true, depth, budget);
}

/*!
 * A box that contains the x-monotone arc of the conic f (exact coefficients, FT; fi the same
 * as intervals) whose ends lie in the boxes p and q. Inside its x-range a non-vertical arc is
 * highest or lowest only where f_x = 2a x + b y + d vanishes. With a != 0, eliminating x gives
 * L y^2 + B y + C = 0, L = 4ac - b^2, B = 4ae - 2bd, C = 4af - d^2, whose roots (with
 * x = -(b y + d) / 2a) are the candidates; a candidate joins the box when its x may be in the
 * arc's x-range. With a = 0, f_x vanishes on the conic only along lines of it, which the
 * arc's ends bound. `vertical` arcs lie between their ends. L, B, C are taken in intervals,
 * exactly only when the interval L does not tell whether the equation is quadratic.
 */
template <class Coefficients>
Interval_box conic_arc_box(const Coefficients& f, const Interval_conic& fi, const Interval_box& p,
                           const Interval_box& q, bool vertical) {
  Interval_box r = p.join(q);
  if (vertical || f[0] == 0) return r;
  typedef Fast_interval I;
  const Upward_rounding upward; // for all the operations
  const I a = fast(fi[0]), b = fast(fi[1]), c = fast(fi[2]), d = fast(fi[3]), e = fast(fi[4]),
          g = fast(fi[5]);
  I L = 4 * a * c - square(b), B = 4 * a * e - 2 * b * d, C = 4 * a * g - square(d);
  if (L.inf() <= 0 && L.sup() >= 0) { // an exact zero converts to [0, 0]
    L = fast(interval(4 * f[0] * f[2] - f[1] * f[1]));
    B = fast(interval(4 * f[0] * f[4] - 2 * f[1] * f[3]));
    C = fast(interval(4 * f[0] * f[5] - f[3] * f[3]));
  }
  const bool linear = L.inf() == 0 && L.sup() == 0;
  std::array<I, 2> ys;
  int n = 0;
  if (!linear) { // a root interval that L or the discriminant straddling 0 makes wide is still safe
    const I disc = square(B) - 4 * L * C;
    if (disc.sup() < 0) return r;
    const I s = sqrt_upward(disc);
    ys[n++] = (-B + s) / (2 * L);
    ys[n++] = (-B - s) / (2 * L);
  } else if (B.inf() != 0 || B.sup() != 0) {
    ys[n++] = -C / B;
  }
  for (int i = 0; i < n; ++i) {
    const I x = -(b * ys[i] + d) / (2 * a);
    if (x.sup() >= r.x.inf() && x.inf() <= r.x.sup()) r = r.join({r.x, safe(ys[i])});
  }
  return r;
}

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
