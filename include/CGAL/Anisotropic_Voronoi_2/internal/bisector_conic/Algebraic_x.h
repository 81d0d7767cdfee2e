// Exact x-coordinates: real algebraic numbers of CGAL's univariate algebraic kernel, with a
// certified double interval, and the sign of an integer polynomial at one of them (interval
// first, the kernel's exact Sign_at_1 when the interval cannot decide).
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_BISECTOR_CONIC_ALGEBRAIC_X_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_BISECTOR_CONIC_ALGEBRAIC_X_H

#include <CGAL/Anisotropic_Voronoi_2/internal/bisector_conic/Conic_2.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/bisector_conic/Filter_control.h>
#include <CGAL/Algebraic_kernel_d_1.h>

#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {
namespace bisector_conic {

typedef CGAL::Algebraic_kernel_d_1<Integer> Algebraic_kernel;
typedef Algebraic_kernel::Algebraic_real_1 Algebraic_real;
static_assert(std::is_same<Algebraic_kernel::Bound, Rational>::value, "rational bounds");

/// An exact x with an enclosing double interval.
struct Algebraic_x {
  Algebraic_real value;
  Interval interval;
  bool rational; // value.low() == value.high() == the number

  Algebraic_x() : value(0), interval(0), rational(true) {}
  explicit Algebraic_x(const Rational& q) : value(q), interval(to_ia(q)), rational(true) {}
  explicit Algebraic_x(const Algebraic_real& a) : value(a), rational(a.low() == a.high()) {
    interval = rational ? to_ia(a.low()) : enclose(a);
  }

private:
  // A double approximation by plain bisection, certified by interval signs at two nearby
  // doubles inside the kernel's isolating interval (whose polynomial is square-free, so it
  // changes sign exactly once there), widened up to a relative 1e-6 where the double
  // evaluation is coarse. If that fails, the isolating interval refined exactly to a relative
  // width of 2^-40: users of the interval (a mesher rounding a Voronoi vertex) need it tight,
  // not only certified.
  static Interval enclose(const Algebraic_real& a) {
    const Interval l = to_ia(a.low()), u = to_ia(a.high());
    const std::vector<Interval> p = to_ia(a.polynomial());
    const Sign sl = a.polynomial().sign_at(a.low());
    std::vector<double> d;
    for (const Interval& c : p) d.push_back(CGAL::to_double(c));
    double lo = l.sup(), hi = u.inf();
    for (int i = 0; i < 80 && lo < hi; ++i) {
      const double m = 0.5 * lo + 0.5 * hi;
      if (!(m > lo && m < hi)) break;
      double v = 0;
      for (auto it = d.rbegin(); it != d.rend(); ++it) v = v * m + *it;
      if ((v > 0) == (sl == POSITIVE)) lo = m; else hi = m;
    }
    const double m = 0.5 * lo + 0.5 * hi;
    for (double rel = 1e-14; rel < 1e-5; rel *= 100) { // wider, if double evaluation was coarse
      const double delta = rel * (std::abs(m) + 1e-300) + 1e-300, a0 = m - delta, a1 = m + delta;
      if (!(a0 > l.sup() && a1 < u.inf())) break;
      const Interval v0 = evaluate(p, Interval(a0)), v1 = evaluate(p, Interval(a1));
      const Sign s0 = v0.inf() > 0 ? POSITIVE : v0.sup() < 0 ? NEGATIVE : ZERO;
      const Sign s1 = v1.inf() > 0 ? POSITIVE : v1.sup() < 0 ? NEGATIVE : ZERO;
      if (s0 == sl && s1 == -sl) return Interval(a0, a1);
    }
    const Rational relative(std::ldexp(1.0, -40)), absolute(std::ldexp(1.0, -62));
    for (int i = 0; i < 200 && a.high() - a.low() > CGAL::abs(a.low()) * relative + absolute; ++i) a.refine();
    return Interval(to_ia(a.low()).inf(), to_ia(a.high()).sup());
  }
};

/// Real roots (sorted) of a non-zero polynomial, with their multiplicities.
inline std::vector<std::pair<Algebraic_x, int>> real_roots(const Polynomial_1& p) {
  std::vector<std::pair<Algebraic_x, int>> r;
  CGAL_precondition(!CGAL::is_zero(p));
  if (p.degree() == 0) return r;
  if (p.degree() == 1) {
    r.emplace_back(Algebraic_x(Rational(-p[0], p[1])), 1);
    return r;
  }
  std::vector<std::pair<Algebraic_real, int>> roots;
  Algebraic_kernel::Solve_1()(p, std::back_inserter(roots));
  for (const auto& z : roots) r.emplace_back(Algebraic_x(z.first), z.second);
  return r;
}

/// Exact comparison, interval first.
inline Comparison_result compare(const Algebraic_x& a, const Algebraic_x& b) {
  if (!Bisector_conic_filter::exact_only()) {
    if (a.interval.sup() < b.interval.inf()) return SMALLER;
    if (a.interval.inf() > b.interval.sup()) return LARGER;
  }
  if (a.rational && b.rational) return CGAL::compare(a.value.low(), b.value.low());
  Bisector_conic_filter::count_failure();
  return Algebraic_kernel::Compare_1()(a.value, b.value);
}
inline Comparison_result compare(const Algebraic_x& a, const Rational& q) {
  return compare(a, Algebraic_x(q));
}

/// A rational strictly between a < b.
inline Rational rational_between(const Algebraic_x& a, const Algebraic_x& b) {
  CGAL_precondition(compare(a, b) == SMALLER);
  if (a.interval.sup() < b.interval.inf()) { // a short dyadic in the gap
    const double m = 0.5 * a.interval.sup() + 0.5 * b.interval.inf();
    if (m > a.interval.sup() && m < b.interval.inf()) return Rational(m);
  }
  // The kernel's Bound_between needs MPFI; refining the isolating intervals is enough.
  while (!(a.value.high() < b.value.low())) {
    if (a.value.high() - a.value.low() > b.value.high() - b.value.low()) a.value.refine();
    else b.value.refine();
  }
  return (a.value.high() + b.value.low()) / 2;
}

/// Exact sign of p at x, interval first.
inline Sign sign_at(const Polynomial_1& p, const Algebraic_x& x) {
  if (CGAL::is_zero(p)) return ZERO;
  if (p.degree() == 0) return CGAL::sign(p[0]);
  if (x.rational) return CGAL::sign(evaluate(p, x.value.low()));
  if (!Bisector_conic_filter::exact_only()) {
    const Interval v = evaluate(to_ia(p), x.interval);
    if (v.inf() > 0) return POSITIVE;
    if (v.sup() < 0) return NEGATIVE;
  }
  Bisector_conic_filter::count_failure();
  return Algebraic_kernel::Sign_at_1()(p, x.value);
}

} // namespace bisector_conic
} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
