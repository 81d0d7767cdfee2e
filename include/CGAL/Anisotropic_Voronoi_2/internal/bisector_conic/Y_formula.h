// The y-coordinate of a point as a function of its x: a rational constant, or one branch of a
// conic, y = (u(x) + s sqrt(w(x))) / v(x). Comparisons of such values at one exact x reduce to
// signs of integer polynomials at x (squaring away the square roots), filtered by intervals.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_BISECTOR_CONIC_Y_FORMULA_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_BISECTOR_CONIC_Y_FORMULA_H

#include <CGAL/Anisotropic_Voronoi_2/internal/bisector_conic/Algebraic_x.h>

#include <boost/optional.hpp>

#include <memory>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {
namespace bisector_conic {

/*!
 * A rational constant, or the branch of a conic: for c != 0, y = (-y1 + s sqrt(disc)) / 2c
 * with s = +-1; for c = 0, y = -y0 / y1 (s = 0).
 */
class Y_formula {
public:
  Y_formula() : value_(zero_rational()), interval_(0) {}
  explicit Y_formula(const Rational& y) : value_(y), interval_(to_ia(y)) {}
  Y_formula(std::shared_ptr<const Conic_2> conic, int branch)
    : conic_(std::move(conic)), branch_(branch), value_(zero_rational()) {
    CGAL_precondition(conic_->degree_in_y() == 2 ? (branch_ == 1 || branch_ == -1)
                                                 : conic_->degree_in_y() == 1 && branch_ == 0);
  }

  bool is_constant() const { return !conic_; }
  const Rational& constant() const { return value_; }
  const std::shared_ptr<const Conic_2>& conic() const { return conic_; }
  int branch() const { return branch_; }

  /// The same function of x (so equal values at every x where both are defined).
  bool same_as(const Y_formula& o) const {
    if (is_constant() || o.is_constant()) return is_constant() && o.is_constant() && value_ == o.value_;
    return branch_ == o.branch_ && (conic_ == o.conic_ || *conic_ == *o.conic_);
  }

  /// An enclosure of y over the x-interval (unbounded where the branch has a pole there).
  Interval operator()(const Interval& x) const {
    if (!conic_) return interval_;
    const Upward_rounding upward;
    return safe(upward_at(fast(x)));
  }
  /// The same, while an Upward_rounding is alive (in a loop of enclosures).
  Fast_interval upward_at(const Fast_interval& x) const {
    if (!conic_) return fast(interval_);
    if (branch_ == 0) return -conic_->y0(x) / conic_->y1(x);
    const Fast_interval d = conic_->disc(x);
    const Fast_interval r = d.sup() <= 0 ? Fast_interval(0) : sqrt_upward(d); // clamps at 0 below
    return (-conic_->y1(x) + branch_ * r) / (2 * fast(conic_->interval(2)));
  }

  /// A constant, or a graph (branch 0: c = 0) at a rational x = p / q, as a fraction n / d
  /// of integers (d != 0, not in lowest terms): y = -(a x^2 + d x + f) / (b x + e) times
  /// q^2 / q^2 (q / q for a line), in place in n and d (of their own representations).
  void fraction_at(const Rational& x, Integer& n, Integer& d) const {
    CGAL_precondition(branch_ == 0);
    if (!conic_) {
      n = value_.numerator();
      d = value_.denominator();
      return;
    }
    const std::array<Integer, 6>& k = conic_->coefficients();
    const mpz_srcptr p = mpq_numref(x.mpq()), q = mpq_denref(x.mpq());
    const mpz_ptr rn = n.mpz(), rd = d.mpz();
    if (is_zero(k[0]) && is_zero(k[1])) { // -(d p + f q) / (e q)
      mpz_mul(rn, k[3].mpz(), p);
      mpz_addmul(rn, k[5].mpz(), q);
      mpz_neg(rn, rn);
      mpz_mul(rd, k[4].mpz(), q);
      return;
    }
    mpz_t t;
    mpz_init(t);
    mpz_mul(rn, k[0].mpz(), p); // ((a p + d q) p + f q^2)
    mpz_addmul(rn, k[3].mpz(), q);
    mpz_mul(rn, rn, p);
    mpz_mul(t, q, q);
    mpz_addmul(rn, k[5].mpz(), t);
    mpz_neg(rn, rn);
    mpz_mul(rd, k[1].mpz(), p); // (b p + e q) q
    mpz_addmul(rd, k[4].mpz(), q);
    mpz_mul(rd, rd, q);
    mpz_clear(t);
  }

  /// y = (u + s sqrt(w)) / v.
  void polynomials(Polynomial_1& u, Polynomial_1& v, Polynomial_1& w, int& s) const {
    if (!conic_) {
      u = Polynomial_1(value_.numerator());
      v = Polynomial_1(value_.denominator());
      w = Polynomial_1(0);
      s = 0;
    } else if (branch_ == 0) {
      u = -conic_->y0();
      v = conic_->y1();
      w = Polynomial_1(0);
      s = 0;
    } else {
      u = -conic_->y1();
      v = Polynomial_1(2 * conic_->y2());
      w = conic_->disc();
      s = branch_;
    }
  }

private:
  std::shared_ptr<const Conic_2> conic_;
  int branch_ = 0;
  Rational value_;
  Interval interval_; // of the constant (a rational's enclosure costs a division)
};

/// Exact sign of a + b sqrt(w) at x, where w(x) >= 0.
inline Sign sign_sqrt(const Polynomial_1& a, const Polynomial_1& b, const Polynomial_1& w,
                      const Algebraic_x& x) {
  const Sign sa = sign_at(a, x);
  Sign sb = sign_at(b, x);
  if (sb != ZERO && sign_at(w, x) == ZERO) sb = ZERO;
  if (sb == ZERO) return sa;
  if (sa == ZERO || sa == sb) return sb;
  return sa * sign_at(a * a - b * b * w, x);
}

/// The sign of y1(x) - y2(x) when their enclosures over x's interval are disjoint, else none.
inline boost::optional<Comparison_result> compare_y_filtered(const Y_formula& y1, const Y_formula& y2,
                                                             const Algebraic_x& x) {
  if (Bisector_conic_filter::exact_only()) return boost::none;
  const Upward_rounding upward; // once for both enclosures
  const Interval i1 = y1(x.interval), i2 = y2(x.interval);
  if (i1.sup() < i2.inf()) return SMALLER;
  if (i1.inf() > i2.sup()) return LARGER;
  return boost::none;
}

/// Exact sign of y1(x) - y2(x); both must be defined at x. Interval first.
inline Comparison_result compare_y(const Y_formula& y1, const Y_formula& y2, const Algebraic_x& x) {
  if (y1.same_as(y2)) return EQUAL;
  if (y1.is_constant() && y2.is_constant()) return CGAL::compare(y1.constant(), y2.constant());
  if (const auto r = compare_y_filtered(y1, y2, x)) return *r;
  Bisector_conic_filter::count_failure();
  if (x.rational && y1.branch() == 0 && y2.branch() == 0) { // two fractions (no polynomials)
    Integer n1, d1, n2, d2;
    y1.fraction_at(x.rational_value(), n1, d1);
    y2.fraction_at(x.rational_value(), n2, d2);
    const int s = mpz_sgn(d1.mpz()) * mpz_sgn(d2.mpz());
    mpz_mul(n1.mpz(), n1.mpz(), d2.mpz()); // (n1, n2: their own representations)
    mpz_mul(n2.mpz(), n2.mpz(), d1.mpz());
    return Comparison_result(s * CGAL::sign(mpz_cmp(n1.mpz(), n2.mpz())));
  }
  Polynomial_1 u1, v1, w1, u2, v2, w2;
  int s1, s2;
  y1.polynomials(u1, v1, w1, s1);
  y2.polynomials(u2, v2, w2, s2);
  // (y1 - y2) v1 v2 = P + Q sqrt(w1) + R sqrt(w2)
  const Polynomial_1 p = u1 * v2 - u2 * v1, q = Polynomial_1(Integer(s1)) * v2,
                     r = Polynomial_1(Integer(-s2)) * v1;
  const Sign sx = sign_sqrt(p, q, w1, x);
  const Sign sy = sign_at(w2, x) == ZERO ? ZERO : sign_at(r, x);
  Sign sum;
  if (sy == ZERO) sum = sx;
  else if (sx == ZERO || sx == sy) sum = sy;
  else sum = sx * sign_sqrt(p * p + q * q * w1 - r * r * w2, Polynomial_1(2) * p * q, w1, x);
  return Comparison_result(sum * sign_at(v1, x) * sign_at(v2, x));
}

} // namespace bisector_conic
} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
