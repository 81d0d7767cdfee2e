// Exact x-coordinates: roots of integer polynomials isolated in certified double brackets
// (CGAL's univariate algebraic kernel only when intervals cannot isolate them or a
// predicate cannot be decided otherwise), comparisons of them, and the sign of an integer
// polynomial at one of them.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_BISECTOR_CONIC_ALGEBRAIC_X_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_BISECTOR_CONIC_ALGEBRAIC_X_H

#include <CGAL/Anisotropic_Voronoi_2/internal/bisector_conic/Conic_2.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/bisector_conic/Filter_control.h>
#include <CGAL/Algebraic_kernel_d_1.h>

#include <boost/container/small_vector.hpp>
#include <boost/optional.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {
namespace bisector_conic {

typedef CGAL::Algebraic_kernel_d_1<Integer> Algebraic_kernel;
typedef Algebraic_kernel::Algebraic_real_1 Algebraic_real;
static_assert(std::is_same<Algebraic_kernel::Bound, Rational>::value, "rational bounds");

/// Interval coefficients (by increasing degree) of p / 2^k, for the k that brings the
/// largest to [1, 2): the same signs as p, and no overflow of doubles for huge integers.
inline std::vector<Interval> scaled_intervals(const Polynomial_1& p) {
  std::vector<Interval> r;
  if (is_zero(p)) return r;
  r.reserve(p.degree() + 1);
  const long top = max_bit_length(p);
  for (const Integer& z : p) r.push_back(scaled_interval(z, top));
  return r;
}

/// A gcd of two non-zero integer polynomials, up to a constant factor, by the primitive
/// pseudo-remainder sequence: at our degrees (at most 8) several times faster than CGAL's
/// modular gcd, whose set-up per prime dominates there.
inline Polynomial_1 common_factor(Polynomial_1 a, Polynomial_1 b) {
  CGAL_precondition(!is_zero(a) && !is_zero(b));
  if (a.degree() < b.degree()) std::swap(a, b);
  while (b.degree() > 0) {
    Polynomial_1 q, r;
    Integer d;
    Polynomial_1::pseudo_division(a, b, q, r, d);
    if (is_zero(r)) return b;
    a = b;
    r.scalar_div(r.content());
    b = r;
  }
  return Polynomial_1(Integer(1));
}

/// The sign of p at a double, when the interval evaluation certifies it; ZERO otherwise.
inline Sign certified_sign(const std::vector<Interval>& p, double x) {
  const Interval v = evaluate(p, Interval(x));
  return v.inf() > 0 ? POSITIVE : v.sup() < 0 ? NEGATIVE : ZERO;
}

/// An enclosure of a to a relative 2^-40 (absolute 2^-62 near zero), by refining its
/// isolating interval exactly: for users that need it tight, not only certified.
inline Interval refined_enclosure(const Algebraic_real& a) {
  const Rational relative(std::ldexp(1.0, -40)), absolute(std::ldexp(1.0, -62));
  for (int i = 0; i < 200 && a.high() - a.low() > CGAL::abs(a.low()) * relative + absolute; ++i) a.refine();
  return Interval(to_ia(a.low()).inf(), to_ia(a.high()).sup());
}

/*!
 * An exact x with an enclosing double interval. Three representations:
 * - a rational;
 * - a real algebraic number of CGAL's univariate kernel;
 * - a certified simple root of an integer polynomial p: the only root of p in a bracket of
 *   doubles [a, b], where the signs of p at a and b are certified and opposite. Its kernel
 *   number is built only if an exact fallback asks for it.
 */
class Algebraic_x {
  struct Root {
    mutable std::shared_ptr<const Polynomial_1> p; // null until asked for: resultant_y(*f, *g)
    std::shared_ptr<const Conic_2> f, g;
    Sign sign_at_a;
    mutable boost::optional<Algebraic_real> exact; // computed on first use, shared by copies
    // Of f and g, on first use. Seldom asked for: kept apart, since fifteen integers inline
    // would double the size of every root.
    mutable std::unique_ptr<const std::array<Integer, 15>> pencil;
    const std::array<Integer, 15>& pencil_coordinates() const {
      if (!pencil)
        pencil = std::make_unique<const std::array<Integer, 15>>(
            bisector_conic::pencil_coordinates(*f, *g));
      return *pencil;
    }
  };

public:
  Interval interval;
  bool rational; // a rational number, held exactly

  Algebraic_x() : interval(0), rational(true) {}
  explicit Algebraic_x(const Rational& q) : interval(to_ia(q)), rational(true), rational_(q) {}
  /// A double, exactly (its own enclosure).
  explicit Algebraic_x(double d) : interval(d), rational(true) {}
  explicit Algebraic_x(const Algebraic_real& a)
    : rational(a.low() == a.high()), real_(a) {
    if (rational) rational_ = a.low();
    interval = rational ? to_ia(a.low()) : enclose(a);
  }
  /// The root of p in [a, b]; pre: sign(p(a)) = s_a = -sign(p(b)) != 0, and p' != 0 on [a, b].
  Algebraic_x(std::shared_ptr<const Polynomial_1> p, double a, double b, Sign s_a)
    : interval(a, b), rational(false),
      root_(std::make_shared<const Root>(
          Root{std::move(p), nullptr, nullptr, s_a, boost::none, nullptr})) {}
  /// The same, for p = resultant_y(*f, *g), computed only if asked for.
  Algebraic_x(std::shared_ptr<const Conic_2> f, std::shared_ptr<const Conic_2> g, double a,
              double b, Sign s_a)
    : interval(a, b), rational(false),
      root_(std::make_shared<const Root>(
          Root{nullptr, std::move(f), std::move(g), s_a, boost::none, nullptr})) {}

  /// The exact number (for a certified root, the kernel's root of p in its bracket).
  const Algebraic_real& exact() const {
    if (!root_) {
      if (!real_) real_ = Algebraic_real(rational_value());
      return *real_;
    }
    if (!root_->exact) {
      std::vector<std::pair<Algebraic_real, int>> roots;
      Algebraic_kernel::Solve_1()(*certified_polynomial(), std::back_inserter(roots));
      const Rational a(interval.inf()), b(interval.sup());
      for (const auto& z : roots)
        if (z.first.compare(a) == LARGER && z.first.compare(b) == SMALLER) root_->exact = z.first;
      CGAL_assertion(bool(root_->exact));
    }
    return *root_->exact;
  }
  /// pre: rational.
  const Rational& rational_value() const {
    if (!rational_) rational_ = Rational(interval.inf()); // a double: its interval is a point
    return *rational_;
  }
  /// The polynomial of a certified root, or null.
  const Polynomial_1* certified_polynomial() const {
    if (!root_) return nullptr;
    if (!root_->p) root_->p = std::make_shared<const Polynomial_1>(resultant_y(*root_->f, *root_->g));
    return root_->p.get();
  }
  /// Both certified roots of one polynomial (the same, or the resultant of the same curves).
  bool same_polynomial(const Algebraic_x& o) const {
    if (!root_ || !o.root_) return false;
    const Root &a = *root_, &b = *o.root_;
    if (a.p && a.p == b.p) return true;
    auto same = [](const std::shared_ptr<const Conic_2>& u, const std::shared_ptr<const Conic_2>& v) {
      return u == v || *u == *v;
    };
    if (a.f && b.f && ((same(a.f, b.f) && same(a.g, b.g)) || (same(a.f, b.g) && same(a.g, b.f))))
      return true;
    return *certified_polynomial() == *o.certified_polynomial();
  }
  /// Copies of one certified root (the same number, however it was reached).
  bool shares_root(const Algebraic_x& o) const { return root_ && root_ == o.root_; }
  /// The sign of the certified root's polynomial at the bracket's lower end.
  Sign sign_below() const { return root_->sign_at_a; }

  /// The two curves whose resultant this certified root is a simple root of (else null).
  std::pair<const Conic_2*, const Conic_2*> curves() const {
    if (!root_ || !root_->f) return {nullptr, nullptr};
    return {root_->f.get(), root_->g.get()};
  }

  /// Whether both are certified roots of the resultants of two pairs of curves that span one
  /// pencil, all four of degree 2 in y. Their resultants are then proportional (at these
  /// degrees Res(af + bg, cf + dg) = (ad - bc)^2 Res(f, g)), so that the two brackets
  /// isolate simple roots of one polynomial. This is how a Voronoi vertex of sites u, v, w
  /// is reached through two pairs of its three bisectors: the third is the sum of the others.
  bool same_pencil(const Algebraic_x& o) const {
    const auto a = curves(), b = o.curves();
    if (!a.first || !b.first) return false;
    for (const Conic_2* c : {a.first, a.second, b.first, b.second})
      if (c->degree_in_y() != 2) return false;
    return root_->pencil_coordinates() == o.root_->pencil_coordinates();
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
    const std::vector<Interval> p = scaled_intervals(a.polynomial());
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
      if (certified_sign(p, a0) == sl && certified_sign(p, a1) == -sl) return Interval(a0, a1);
    }
    return refined_enclosure(a);
  }

  // A rational number is kept as one: most ends of arcs are (at box sides and rational
  // abscissae), and the kernel's Algebraic_real is costly to make. That is made on demand,
  // and so is the rational of a double (most midpoints between arcs' ends need none).
  mutable boost::optional<Rational> rational_;     // if rational
  mutable boost::optional<Algebraic_real> real_;   // the kernel's number, unless root_ has it
  std::shared_ptr<const Root> root_;
};

// The simple root of v in [a, b] (v(a) of sign sa, v(b) of the other, v' of one sign):
// Newton's iteration in doubles, then a bracket of a few ulps around its result certified by
// interval signs. False if that fails (bisection must do).
inline bool newton_bracket(const std::vector<Interval>& v, const std::vector<Interval>& dv,
                           double a, double b, Sign sa,
                           std::vector<std::tuple<double, double, Sign>>& out) {
  auto horner = [](const std::vector<Interval>& p, double x) {
    double r = 0;
    for (auto it = p.rbegin(); it != p.rend(); ++it) r = r * x + CGAL::to_double(*it);
    return r;
  };
  double r = 0.5 * a + 0.5 * b;
  for (int i = 0; i < 12; ++i) {
    const double step = horner(v, r) / horner(dv, r), next = r - step;
    if (!(next > a && next < b)) break;
    r = next;
    if (std::abs(step) <= 1e-15 * std::abs(r)) break;
  }
  for (double rel = 4e-16; rel < 1e-10; rel *= 16) {
    const double delta = rel * std::abs(r) + 1e-300;
    const double a0 = std::max(a, r - delta), a1 = std::min(b, r + delta);
    if (!(a0 < a1)) continue;
    if ((a0 == a || certified_sign(v, a0) == sa) && (a1 == b || certified_sign(v, a1) == -sa)) {
      out.emplace_back(a0, a1, sa);
      return true;
    }
  }
  return false;
}

/*!
 * Enclosures of p and p' on [a, b] in the centred form at the midpoint m: p(m + t) is the sum
 * of c_k t^k over t in [a - m, b - m], its Taylor coefficients c_k made by Horner's shifts in
 * intervals. Horner's rule on [a, b] itself overestimates by about sum |p_k| |x|^k, which for
 * roots clustered away from 0 (the resultants of thin bisectors) left the bisection below
 * unable to discard or certify pieces until its budget ran out: on polar2 it split 107 million
 * pieces in 185,000 calls, 19,000 of which gave up; with these enclosures 0.3 million, none.
 */
inline void centred_enclosures(const std::vector<Interval>& p, double a, double b, Interval& value,
                               Interval& slope) {
  const Upward_rounding upward;
  const Fast_interval m(0.5 * a + 0.5 * b), t = Fast_interval(a, b) - m;
  boost::container::small_vector<Fast_interval, 8> c; // on the stack: one per piece
  for (const Interval& k : p) c.push_back(fast(k));
  const std::size_t n = c.size() - 1;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = n; j-- > i;) c[j] += m * c[j + 1];
  Fast_interval v(0), d(0);
  for (std::size_t k = n + 1; k-- > 0;) v = v * t + c[k];
  for (std::size_t k = n; k >= 1; --k) d = d * t + double(k) * c[k];
  value = safe(v);
  slope = safe(d);
}

/*!
 * The real roots of p in the double range [lo, hi], each certified simple and alone in a
 * bracket of doubles with certified opposite signs of p at its ends, in increasing order; or
 * false when intervals cannot certify that (a multiple root, roots closer than the double
 * evaluation can separate, a root at an end of the range).
 */
inline bool certified_simple_roots(const std::vector<Interval>& v, double lo, double hi,
                                   std::vector<std::tuple<double, double, Sign>>& out) {
  if (v.size() < 2 || !(lo <= hi)) return false;
  const Upward_rounding upward; // once for all the evaluations
  std::vector<Interval> dv;
  dv.reserve(v.size() - 1);
  for (std::size_t i = 1; i < v.size(); ++i) dv.push_back(double(i) * v[i]);
  struct Piece { double a, b; Sign sa, sb; };
  const Sign slo = certified_sign(v, lo), shi = certified_sign(v, hi);
  if (slo == ZERO || shi == ZERO) return false;
  boost::container::small_vector<Piece, 16> todo = {{lo, hi, slo, shi}};
  for (int budget = 4000; !todo.empty(); --budget) {
    if (budget == 0) return false;
    const Piece j = todo.back();
    todo.pop_back();
    Interval value, slope;
    centred_enclosures(v, j.a, j.b, value, slope);
    if (value.inf() > 0 || value.sup() < 0) continue;
    if (slope.inf() > 0 || slope.sup() < 0) { // monotone: a root iff the signs differ
      if (j.sa == j.sb) continue;
      if (newton_bracket(v, dv, j.a, j.b, j.sa, out)) continue;
      double a = j.a, b = j.b;
      for (;;) { // tighten the bracket while the midpoint's sign is certified
        const double m = 0.5 * a + 0.5 * b;
        if (!(m > a && m < b)) break;
        const Sign s = certified_sign(v, m);
        if (s == ZERO) break;
        (s == j.sa ? a : b) = m;
      }
      out.emplace_back(a, b, j.sa);
      continue;
    }
    double m = 0;
    Sign sm = ZERO;
    for (double t : {0.5, 0.4375, 0.5625, 0.375, 0.625}) { // a split point of certified sign
      m = j.a + t * (j.b - j.a);
      if (m > j.a && m < j.b && (sm = certified_sign(v, m)) != ZERO) break;
    }
    if (sm == ZERO) return false;
    todo.push_back({m, j.b, sm, j.sb}); // the left half is taken first: roots come in order
    todo.push_back({j.a, m, j.sa, sm});
  }
  return true;
}

/*!
 * A certified root x with its bracket narrowed by bisection, the signs taken from its exact
 * polynomial with the coefficients rounded to intervals. A bracket certified from the
 * resultant's interval coefficients stops where they cannot tell the sign, which
 * cancellation can make 1e-5 wide; near a vertical tangent the branches over it then overlap,
 * and only the exact path could tell them apart. The same root (shared representation) with
 * a tighter enclosure; x itself if it is not a certified root, or if the exact polynomial
 * does not confirm the bracket's signs.
 */
inline Algebraic_x narrowed(const Algebraic_x& x) {
  const Polynomial_1* p = x.certified_polynomial();
  if (!p || x.rational) return x;
  const Upward_rounding upward; // once for all the evaluations
  const std::vector<Interval> v = scaled_intervals(*p);
  const Sign below = x.sign_below();
  double a = x.interval.inf(), b = x.interval.sup();
  if (certified_sign(v, a) != below || certified_sign(v, b) != -below) return x;
  for (bool shrunk = true; shrunk;) { // (off the middle when the root is too near it)
    shrunk = false;
    for (double t : {0.5, 0.25, 0.75}) {
      const double m = a + t * (b - a);
      if (!(m > a && m < b)) continue;
      const Sign s = certified_sign(v, m);
      if (s == ZERO) continue;
      (s == below ? a : b) = m;
      shrunk = true;
      break;
    }
  }
  Algebraic_x r = x;
  r.interval = Interval(a, b);
  return r;
}

/*!
 * x with its enclosure tightened to a relative 2^-40, for a point to round (not for filters:
 * it costs bisections): narrowed() first, then, where intervals cannot tell the signs that
 * close (a flat resultant), by exact bisection. The exact root may have been made from a
 * wide bracket, and its own double enclosure then stops early (at 1e-6 on a Voronoi vertex
 * of the cube-cylinder under polar1).
 */
inline Algebraic_x tightened(const Algebraic_x& x) {
  if (x.rational) return x;
  Algebraic_x r = narrowed(x);
  const double w = r.interval.sup() - r.interval.inf();
  if (w > std::ldexp(std::abs(r.interval.inf()), -40) + std::ldexp(1.0, -62))
    r.interval = refined_enclosure(x.exact());
  return r;
}

/// Real roots (sorted) of a non-zero polynomial, with their multiplicities: the kernel's.
inline std::vector<std::pair<Algebraic_x, int>> real_roots(const Polynomial_1& p) {
  std::vector<std::pair<Algebraic_x, int>> r;
  CGAL_precondition(!is_zero(p));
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

Comparison_result compare(const Algebraic_x& a, const Algebraic_x& b);

/// Whether the root of the polynomial enclosed by v in the bracket [a, b] is k, known to be a
/// root too: true only if certain, when v has certified opposite signs at the ends of the
/// hull of [a, b] and k's interval and is monotone there (so that it has one root there).
inline bool is_the_root_in(const std::vector<Interval>& v, double a, double b, const Algebraic_x& k) {
  if (k.interval.sup() < a || k.interval.inf() > b) return false;
  const double lo = (std::min)(a, k.interval.inf()), hi = (std::max)(b, k.interval.sup());
  const Sign s0 = certified_sign(v, lo), s1 = certified_sign(v, hi);
  if (s0 == ZERO || s1 != -s0) return false;
  Interval value, slope;
  centred_enclosures(v, lo, hi, value, slope);
  return slope.inf() > 0 || slope.sup() < 0;
}

/// No root known (for certified_roots).
struct No_known_root {
  const Algebraic_x* operator()(double, double) const { return nullptr; }
};

/// The certified simple roots r with lo <= r <= hi of a polynomial enclosed by v (isolated
/// slightly beyond the range, so that a root at an end is isolated too), each made by
/// make(a, b, sign below), or given by known(a, b): a root in [lo, hi] that is the one in the
/// bracket [a, b], if it knows one (say the x of an end of an arc on the other curve), which
/// saves comparing equal numbers; false if intervals cannot certify them.
template <class Make, class Known = No_known_root>
bool certified_roots(const std::vector<Interval>& v, const Algebraic_x& lo, const Algebraic_x& hi,
                     Make make, std::vector<std::pair<Algebraic_x, int>>& r, Known known = {}) {
  if (Bisector_conic_filter::exact_only()) return false;
  std::vector<std::tuple<double, double, Sign>> brackets;
  brackets.reserve(v.size()); // (at most the degree)
  const double a = lo.interval.inf(), b = hi.interval.sup();
  const double margin = 1e-9 * (std::abs(a) + std::abs(b)) + 1e-300;
  if (!certified_simple_roots(v, a - margin, b + margin, brackets)) return false;
  for (const auto& k : brackets) {
    if (const Algebraic_x* x = known(std::get<0>(k), std::get<1>(k))) {
      r.emplace_back(*x, 1);
      continue;
    }
    const Algebraic_x x = make(std::get<0>(k), std::get<1>(k), std::get<2>(k));
    if (compare(x, lo) != SMALLER && compare(x, hi) != LARGER) r.emplace_back(x, 1);
  }
  return true;
}

/*!
 * The real roots r of a non-zero polynomial with lo <= r <= hi (sorted, with their
 * multiplicities). The interval path isolates them as certified simple roots in doubles,
 * slightly beyond the range so that a root at an end is isolated too; only when that fails
 * does the kernel solve p exactly.
 */
inline std::vector<std::pair<Algebraic_x, int>> real_roots(const Polynomial_1& p,
                                                           const Algebraic_x& lo,
                                                           const Algebraic_x& hi) {
  std::vector<std::pair<Algebraic_x, int>> r;
  CGAL_precondition(!is_zero(p));
  if (p.degree() == 0) return r;
  if (p.degree() > 1) {
    const auto shared = std::make_shared<const Polynomial_1>(p);
    auto make = [&shared](double a, double b, Sign s) { return Algebraic_x(shared, a, b, s); };
    if (certified_roots(scaled_intervals(p), lo, hi, make, r)) return r;
    Bisector_conic_filter::count_failure();
  }
  for (const auto& z : real_roots(p))
    if (compare(z.first, lo) != SMALLER && compare(z.first, hi) != LARGER) r.push_back(z);
  return r;
}

/*!
 * Exact comparison, interval first. Two certified roots with overlapping brackets are
 * equal iff a common factor of their polynomials (the polynomial itself when they share
 * it) changes sign on the overlap, since each bracket holds one simple root; a certified
 * root and a rational compare through the sign of the polynomial at the rational.
 */
inline Comparison_result compare(const Algebraic_x& a, const Algebraic_x& b) {
  if (!Bisector_conic_filter::exact_only()) {
    if (a.interval.sup() < b.interval.inf()) return SMALLER;
    if (a.interval.inf() > b.interval.sup()) return LARGER;
  }
  if (a.rational && b.rational) return CGAL::compare(a.rational_value(), b.rational_value());
  if (a.shares_root(b)) return EQUAL;
  if (!Bisector_conic_filter::exact_only() && a.same_pencil(b)) {
    // One polynomial, one simple root in each bracket: equal if one bracket holds the other,
    // or if the polynomial has certified opposite signs at the ends of their overlap.
    const Interval &i = a.interval, &j = b.interval;
    if ((i.inf() >= j.inf() && i.sup() <= j.sup()) || (j.inf() >= i.inf() && j.sup() <= i.sup()))
      return EQUAL;
    const auto f = a.curves();
    const std::vector<Interval> r = resultant_y_interval(*f.first, *f.second);
    const Sign s0 = certified_sign(r, std::max(i.inf(), j.inf())),
               s1 = certified_sign(r, std::min(i.sup(), j.sup()));
    if (s0 != ZERO && s1 == -s0) return EQUAL;
  }
  const Polynomial_1 *pa = a.certified_polynomial(), *pb = b.certified_polynomial();
  if (pa && b.rational) { // a's bracket meets b: where is b in it?
    const Rational& q = b.rational_value();
    if (q <= Rational(a.interval.inf())) return LARGER;
    if (q >= Rational(a.interval.sup())) return SMALLER;
    const Sign s = sign_at(*pa, q);
    return s == ZERO ? EQUAL : s == a.sign_below() ? LARGER : SMALLER;
  }
  if (a.rational && pb) return Comparison_result(-compare(b, a));
  if (pa && pb) {
    const Rational c0(std::max(a.interval.inf(), b.interval.inf())),
        c1(std::min(a.interval.sup(), b.interval.sup()));
    const Polynomial_1 g = a.same_polynomial(b) ? *pa : common_factor(*pa, *pb);
    if (g.degree() > 0) {
      const Sign s0 = sign_at(g, c0), s1 = sign_at(g, c1);
      if (s0 != ZERO && s1 != ZERO && s0 != s1) return EQUAL;
    }
  }
  Bisector_conic_filter::count_failure();
  return Algebraic_kernel::Compare_1()(a.exact(), b.exact());
}
inline Comparison_result compare(const Algebraic_x& a, const Rational& q) {
  return compare(a, Algebraic_x(q));
}

/// A rational x strictly between a < b.
inline Algebraic_x x_between(const Algebraic_x& a, const Algebraic_x& b) {
  CGAL_precondition(compare(a, b) == SMALLER);
  if (a.interval.sup() < b.interval.inf()) { // a short dyadic in the gap
    const double m = 0.5 * a.interval.sup() + 0.5 * b.interval.inf();
    if (m > a.interval.sup() && m < b.interval.inf()) return Algebraic_x(m);
  }
  // The kernel's Bound_between needs MPFI; refining the isolating intervals is enough.
  const Algebraic_real &x = a.exact(), &y = b.exact();
  while (!(x.high() < y.low())) {
    if (x.high() - x.low() > y.high() - y.low()) x.refine();
    else y.refine();
  }
  return Algebraic_x((x.high() + y.low()) / 2);
}

/// Exact sign of p at x, interval first. At a certified root of q, p vanishes iff
/// gcd(p, q) changes sign on the bracket.
inline Sign sign_at(const Polynomial_1& p, const Algebraic_x& x) {
  if (is_zero(p)) return ZERO;
  if (p.degree() == 0) return CGAL::sign(p[0]);
  if (!Bisector_conic_filter::exact_only()) {
    const Interval v = evaluate(scaled_intervals(p), x.interval);
    if (v.inf() > 0) return POSITIVE;
    if (v.sup() < 0) return NEGATIVE;
  }
  if (x.rational) return sign_at(p, x.rational_value());
  if (const Polynomial_1* q = x.certified_polynomial()) {
    if (*q == p) return ZERO; // x is the root of p that its bracket certifies
    const Polynomial_1 g = common_factor(p, *q);
    if (g.degree() > 0) {
      const Sign s0 = sign_at(g, Rational(x.interval.inf()));
      if (s0 != ZERO && s0 == -sign_at(g, Rational(x.interval.sup()))) return ZERO;
    }
  }
  Bisector_conic_filter::count_failure();
  return Algebraic_kernel::Sign_at_1()(p, x.exact());
}

} // namespace bisector_conic
} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
