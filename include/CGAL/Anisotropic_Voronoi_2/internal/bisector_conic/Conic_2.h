// A conic a x^2 + b xy + c y^2 + d x + e y + f with primitive integer coefficients, seen as a
// polynomial in y whose coefficients are polynomials in x, and the resultant of two conics.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_BISECTOR_CONIC_CONIC_2_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_BISECTOR_CONIC_CONIC_2_H

#include <CGAL/Anisotropic_Voronoi_2/internal/Upward_rounding.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/bisector_conic/Filter_control.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/arc_bounds.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/integer_conic.h>
#include <CGAL/Anisotropic_Voronoi_2/internal/to_interval.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Polynomial.h>

#include <boost/optional.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {
namespace bisector_conic {

typedef Gmpz Integer;
typedef Gmpq Rational;
/// One zero for the members that hold a rational in some representations only: copies share
/// its representation, where each default Gmpq would allocate one.
inline const Rational& zero_rational() {
  static const Rational z(0);
  return z;
}
typedef CGAL::Polynomial<Integer> Polynomial_1; // in x
typedef Interval_nt<> Interval;

// Zero and sign tests that allocate nothing: CGAL's is_zero() and is_negative() compare a
// Gmpz, a Gmpq or a polynomial with a temporary zero, which is an allocation each time.
inline bool is_zero(const Integer& z) { return mpz_sgn(z.mpz()) == 0; }
inline bool is_zero(const Rational& q) { return mpq_sgn(q.mpq()) == 0; }
inline bool is_zero(const Polynomial_1& p) { return p.degree() == 0 && is_zero(p[0]); }
inline bool is_negative(const Integer& z) { return mpz_sgn(z.mpz()) < 0; }

inline Interval to_ia(const Integer& z) { return Interval(CGAL::to_interval(z)); }
inline Interval to_ia(const Rational& q) { return Interval(internal::to_interval(q)); }

/// The largest bit length of the integers (0 if all are zero).
template <class Range>
long max_bit_length(const Range& zs) {
  long top = 0;
  for (const Integer& z : zs)
    if (!is_zero(z)) top = std::max(top, long(mpz_sizeinbase(z.mpz(), 2)));
  return top;
}

/// An enclosure of z / 2^(top - 1) for top >= the bit length of z: huge integers do not
/// overflow doubles.
inline Interval scaled_interval(const Integer& z, long top) {
  if (is_zero(z)) return Interval(0);
  long e;
  const double d = mpz_get_d_2exp(&e, z.mpz()); // truncated: |d| <= |z| / 2^e < |d| + ulp
  const double u = std::nextafter(d, d > 0 ? 1.0 : -1.0);
  const long s = e - top + 1;
  if (s < -1000) { // |z| / 2^(top - 1) < 2^s: far below the largest, never decisive
    const double t = std::ldexp(1.0, -1000);
    return Interval(-t, t);
  }
  return Interval(std::ldexp(std::min(d, u), int(s)), std::ldexp(std::max(d, u), int(s)));
}

/// An interval polynomial of degree at most 4 (coefficients by increasing degree), with the
/// ring operations the resultant formula needs: it encloses the polynomial computed from any
/// coefficients inside. For use only while an Upward_rounding is alive (Fast_interval), with
/// the coefficients in place: one resultant makes a dozen of these.
class Interval_polynomial {
public:
  static constexpr std::size_t capacity = 5;
  Interval_polynomial(std::initializer_list<Interval> c) : n_(c.size()) {
    CGAL_precondition(c.size() <= capacity);
    std::transform(c.begin(), c.end(), c_.begin(), [](const Interval& i) { return fast(i); });
  }
  /// The coefficients, less the leading ones that are exactly zero.
  std::vector<Interval> coefficients() const {
    std::size_t n = n_;
    while (n > 0 && c_[n - 1].inf() == 0 && c_[n - 1].sup() == 0) --n;
    std::vector<Interval> r;
    r.reserve(n);
    for (std::size_t i = 0; i < n; ++i) r.push_back(safe(c_[i]));
    return r;
  }

  friend Interval_polynomial operator*(const Interval_polynomial& a, const Interval_polynomial& b) {
    CGAL_precondition(a.n_ > 0 && b.n_ > 0 && a.n_ + b.n_ - 1 <= capacity);
    Interval_polynomial r(a.n_ + b.n_ - 1);
    for (std::size_t i = 0; i < a.n_; ++i)
      for (std::size_t j = 0; j < b.n_; ++j) r.c_[i + j] += a.c_[i] * b.c_[j];
    return r;
  }
  friend Interval_polynomial operator-(const Interval_polynomial& a, const Interval_polynomial& b) {
    Interval_polynomial r(a, b);
    for (std::size_t i = 0; i < b.n_; ++i) r.c_[i] -= b.c_[i];
    return r;
  }
  friend Interval_polynomial operator+(const Interval_polynomial& a, const Interval_polynomial& b) {
    Interval_polynomial r(a, b);
    for (std::size_t i = 0; i < b.n_; ++i) r.c_[i] += b.c_[i];
    return r;
  }

private:
  explicit Interval_polynomial(std::size_t n) : n_(n) { c_.fill(Fast_interval(0)); }
  // a, of the size of the larger of a and b.
  Interval_polynomial(const Interval_polynomial& a, const Interval_polynomial& b)
    : Interval_polynomial((std::max)(a.n_, b.n_)) {
    std::copy(a.c_.begin(), a.c_.begin() + a.n_, c_.begin());
  }
  std::array<Fast_interval, capacity> c_;
  std::size_t n_;
};

/// Interval Horner evaluation (coefficients by increasing degree).
inline Interval evaluate(const std::vector<Interval>& p, const Interval& x) {
  const Upward_rounding upward;
  const Fast_interval fx = fast(x);
  Fast_interval r(0);
  for (auto it = p.rbegin(); it != p.rend(); ++it) r = r * fx + fast(*it);
  return safe(r);
}
inline std::vector<Interval> to_ia(const Polynomial_1& p) {
  std::vector<Interval> r;
  if (is_zero(p)) return r;
  for (int i = 0; i <= p.degree(); ++i) r.push_back(to_ia(p[i]));
  return r;
}
// Horner's rule in integers on p homogenised at x = n/d (d > 0): d^deg p(x), the sum of
// p_i n^i d^(deg-i), with d^deg in dk (in Rational every step would take two gcds).
inline Integer homogeneous_value(const Polynomial_1& p, const Rational& x, Integer& dk) {
  const Integer &n = x.numerator(), &d = x.denominator();
  Integer r = p[p.degree()];
  dk = 1;
  for (int i = p.degree() - 1; i >= 0; --i) {
    dk *= d;
    r = r * n + p[i] * dk;
  }
  return r;
}
inline Rational evaluate(const Polynomial_1& p, const Rational& x) {
  if (is_zero(p)) return Rational(0);
  Integer dk;
  const Integer r = homogeneous_value(p, x, dk);
  return Rational(r, dk);
}
/// The sign of p(x), without canonicalising the rational p(x).
inline Sign sign_at(const Polynomial_1& p, const Rational& x) {
  if (is_zero(p)) return ZERO;
  Integer dk;
  return CGAL::sign(homogeneous_value(p, x, dk));
}

/*!
 * The conic as c y^2 + y1(x) y + y0(x). The coefficients are made primitive with a positive
 * first non-zero one, so that equal curves have equal coefficients (identity of supports).
 * The polynomials and intervals the predicates need are computed once here.
 */
class Conic_2 {
public:
  explicit Conic_2(std::array<Integer, 6> k) : k_(std::move(k)) {
    const mpz_srcptr content = internal::content(k_);
    CGAL_precondition(mpz_sgn(content) != 0);
    int first = 0;
    while (is_zero(k_[first])) ++first;
    const bool negative = is_negative(k_[first]);
    if (negative || mpz_cmp_ui(content, 1) != 0) { // (mostly primitive and positive already)
      Integer g(content);
      if (negative) g = -g;
      for (Integer& z : k_) z /= g;
    }
    // Scaled by a power of two that brings the largest coefficient near 1 (the same curve,
    // and no overflow of doubles for huge coefficients).
    const long top = max_bit_length(k_);
    for (int i = 0; i < 6; ++i) ik_[i] = scaled_interval(k_[i], top);
  }

  const std::array<Integer, 6>& coefficients() const { return k_; }
  const Integer& operator[](int i) const { return k_[i]; }
  /// An enclosure of coefficient i / 2^k, for one k >= 0 common to the six.
  const Interval& interval(int i) const { return ik_[i]; }
  bool operator==(const Conic_2& o) const { return k_ == o.k_; }
  bool operator!=(const Conic_2& o) const { return !(*this == o); }

  /// Whether the curve is a line (a = b = c = 0).
  bool is_line() const { return is_zero(k_[0]) && is_zero(k_[1]) && is_zero(k_[2]); }
  /// 2 if c != 0, 1 if the curve is a graph y = -y0/y1 (c = 0), 0 if only vertical lines.
  int degree_in_y() const {
    if (!is_zero(k_[2])) return 2;
    return is_zero(k_[1]) && is_zero(k_[4]) ? 0 : 1;
  }
  const Integer& y2() const { return k_[2]; }
  /// b x + e and a x^2 + d x + f (on first use: the filters take the intervals).
  const Polynomial_1& y1() const {
    if (!y1_) y1_ = Polynomial_1(k_[4], k_[1]);
    return *y1_;
  }
  const Polynomial_1& y0() const {
    if (!y0_) y0_ = Polynomial_1(k_[5], k_[3], k_[0]);
    return *y0_;
  }
  /// y1^2 - 4 c y0: the branches y = (-y1 +- sqrt(disc)) / 2c exist where it is >= 0.
  const Polynomial_1& disc() const {
    if (!disc_) { // (b^2 - 4ac) x^2 + (2be - 4cd) x + e^2 - 4cf, without polynomial temporaries
      Integer d0, d1, d2, t;
      auto combine = [&t](Integer& r, const Integer& p, const Integer& q, unsigned p_shift,
                          const Integer& u, const Integer& v) { // r = 2^p_shift p q - 4 u v
        mpz_mul(r.mpz(), p.mpz(), q.mpz());
        mpz_mul_2exp(r.mpz(), r.mpz(), p_shift);
        mpz_mul(t.mpz(), u.mpz(), v.mpz());
        mpz_submul_ui(r.mpz(), t.mpz(), 4);
      };
      const std::array<Integer, 6>& k = k_; // a, b, c, d, e, f
      combine(d2, k[1], k[1], 0, k[0], k[2]);
      combine(d1, k[1], k[4], 1, k[2], k[3]);
      combine(d0, k[4], k[4], 0, k[2], k[5]);
      disc_ = Polynomial_1(d0, d1, d2);
    }
    return *disc_;
  }

  Interval y1(const Interval& x) const {
    const Upward_rounding upward;
    return safe(y1(fast(x)));
  }
  Interval y0(const Interval& x) const {
    const Upward_rounding upward;
    return safe(y0(fast(x)));
  }
  Interval disc(const Interval& x) const {
    const Upward_rounding upward;
    return safe(disc(fast(x)));
  }
  Interval value(const Interval& x, const Interval& y) const {
    const Upward_rounding upward;
    const Fast_interval fy = fast(y);
    return safe((fast(ik_[2]) * fy + y1(fast(x))) * fy + y0(fast(x)));
  }
  /// Enclosures over a range of x of disc and of the polynomial on the line y = const (scaled
  /// as interval()), in the Taylor form at the range's middle: tighter than Horner's rule on
  /// a wide range, so that they decide whether a box meets a vertical tangent or a side.
  Interval disc_on(const Interval& x) const {
    const Upward_rounding upward;
    const std::array<Fast_interval, 3> d = disc_coefficients();
    return safe(quadratic_on(d[2], d[1], d[0], x));
  }
  Interval value_on_line(const Interval& x, const Interval& y) const {
    const Upward_rounding upward;
    const Fast_interval fy = fast(y);
    return safe(quadratic_on(fast(ik_[0]), fast(ik_[1]) * fy + fast(ik_[3]),
                             (fast(ik_[2]) * fy + fast(ik_[4])) * fy + fast(ik_[5]), x));
  }
  /// False when the curve is certainly not a pair of lines: disc() = D2 x^2 + D1 x + D0 is not
  /// a square, D1^2 - 4 D0 D2 being certified non-zero (in the scaled intervals).
  bool may_be_line_pair() const {
    const Upward_rounding upward;
    const std::array<Fast_interval, 3> d = disc_coefficients();
    const Interval t = safe(CGAL::square(d[1]) - 4 * d[0] * d[2]);
    return !(t.inf() > 0 || t.sup() < 0);
  }
  /// An enclosure of the polynomial (scaled as interval()) over a box.
  Interval value_on(const Interval_box& b) const { return internal::evaluate(ik_, b); }
  /// The same, while an Upward_rounding is alive.
  Fast_interval y1(const Fast_interval& x) const { return fast(ik_[1]) * x + fast(ik_[4]); }
  Fast_interval y0(const Fast_interval& x) const {
    return (fast(ik_[0]) * x + fast(ik_[3])) * x + fast(ik_[5]);
  }
  Fast_interval disc(const Fast_interval& x) const {
    const Fast_interval t = y1(x);
    return CGAL::square(t) - 4 * fast(ik_[2]) * y0(x); // square: t * t is not >= 0 in intervals
  }
  /// The interval polynomials c, y1 and y0 (scaled as interval()), while an Upward_rounding
  /// is alive.
  Interval_polynomial y2_interval() const { return {ik_[2]}; }
  Interval_polynomial y1_interval() const { return {ik_[4], ik_[1]}; }
  Interval_polynomial y0_interval() const { return {ik_[5], ik_[3], ik_[0]}; }
  /// The conic restricted to the horizontal line y = y0, times the square of y0's denominator.
  Polynomial_1 at_y(const Rational& y) const {
    // (c n + e m) n + f m^2, (b n + d m) m, a m^2 for y = n / m, in place
    const mpz_srcptr n = mpq_numref(y.mpq()), m = mpq_denref(y.mpq());
    Integer c0, c1, c2, m2;
    mpz_mul(m2.mpz(), m, m);
    mpz_mul(c0.mpz(), k_[2].mpz(), n);
    mpz_addmul(c0.mpz(), k_[4].mpz(), m);
    mpz_mul(c0.mpz(), c0.mpz(), n);
    mpz_addmul(c0.mpz(), k_[5].mpz(), m2.mpz());
    mpz_mul(c1.mpz(), k_[1].mpz(), n);
    mpz_addmul(c1.mpz(), k_[3].mpz(), m);
    mpz_mul(c1.mpz(), c1.mpz(), m);
    mpz_mul(c2.mpz(), k_[0].mpz(), m2.mpz());
    return Polynomial_1(c0, c1, c2);
  }
  /// The y-coefficients of the polynomial at a rational x: {y^0, y^1, y^2}.
  std::array<Rational, 3> at_x(const Rational& x) const {
    return {{evaluate(y0(), x), evaluate(y1(), x), Rational(k_[2])}};
  }

private:
  // D0, D1, D2 of disc() (scaled as interval()), while an Upward_rounding is alive.
  std::array<Fast_interval, 3> disc_coefficients() const {
    const Fast_interval a = fast(ik_[0]), b = fast(ik_[1]), c = fast(ik_[2]), d = fast(ik_[3]),
                        e = fast(ik_[4]), f = fast(ik_[5]);
    return {{CGAL::square(e) - 4 * c * f, 2 * b * e - 4 * c * d, CGAL::square(b) - 4 * a * c}};
  }
  // c2 x^2 + c1 x + c0 over x as p(m) + p'(m) t + c2 t^2 with t = x - m (rounding upward).
  static Fast_interval quadratic_on(const Fast_interval& c2, const Fast_interval& c1,
                                    const Fast_interval& c0, const Interval& x) {
    const double m = 0.5 * x.inf() + 0.5 * x.sup();
    const Fast_interval fm(m), t(-(m - x.inf()), x.sup() - m);
    return (c2 * fm + c1) * fm + c0 + (2 * c2 * fm + c1) * t + c2 * CGAL::square(t);
  }

  std::array<Integer, 6> k_;
  std::array<Interval, 6> ik_;
  mutable boost::optional<Polynomial_1> y1_, y0_;
  mutable boost::optional<Polynomial_1> disc_; // on first use: a line never needs it
};

/// Whether h = alpha f + beta g for rationals alpha, beta: then h vanishes wherever f and g do.
/// For any pair i < j with d = f_i g_j - f_j g_i != 0, that holds iff d h = a f + b g with
/// a = h_i g_j - h_j g_i and b = f_i h_j - f_j h_i. Intervals first, on the enclosures that
/// each curve scales by its own power of two (which changes no answer): most candidates fail
/// one of the six equations by far. Exactly in place (GMP operators allocate every result).
inline bool is_combination(const Conic_2& h, const Conic_2& f, const Conic_2& g) {
  if (!Bisector_conic_filter::exact_only()) {
    const Upward_rounding upward;
    auto pair = [](const Conic_2& p, const Conic_2& q, int i, int j) {
      return fast(p.interval(i)) * fast(q.interval(j)) - fast(p.interval(j)) * fast(q.interval(i));
    };
    auto nonzero = [](const Fast_interval& v) { return v.inf() > 0 || v.sup() < 0; };
    bool decided = false;
    for (int i = 0; i < 6 && !decided; ++i)
      for (int j = i + 1; j < 6 && !decided; ++j) {
        const Fast_interval d = pair(f, g, i, j);
        if (!nonzero(d)) continue;
        const Fast_interval a = pair(h, g, i, j), b = pair(f, h, i, j);
        for (int k = 0; k < 6; ++k)
          if (nonzero(d * fast(h.interval(k)) - a * fast(f.interval(k)) - b * fast(g.interval(k))))
            return false;
        decided = true; // undecided by intervals: exactly
      }
  }
  Integer d, a, b, r;
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) {
      mpz_mul(d.mpz(), f[i].mpz(), g[j].mpz());
      mpz_submul(d.mpz(), f[j].mpz(), g[i].mpz());
      if (mpz_sgn(d.mpz()) == 0) continue;
      mpz_mul(a.mpz(), h[i].mpz(), g[j].mpz());
      mpz_submul(a.mpz(), h[j].mpz(), g[i].mpz());
      mpz_mul(b.mpz(), f[i].mpz(), h[j].mpz());
      mpz_submul(b.mpz(), f[j].mpz(), h[i].mpz());
      for (int k = 0; k < 6; ++k) {
        mpz_mul(r.mpz(), d.mpz(), h[k].mpz());
        mpz_submul(r.mpz(), a.mpz(), f[k].mpz());
        mpz_submul(r.mpz(), b.mpz(), g[k].mpz());
        if (mpz_sgn(r.mpz()) != 0) return false;
      }
      return true;
    }
  return h == f; // f and g are the same curve (normalised coefficients)
}

/// The pencil of f and g (distinct curves) by its Pluecker coordinates f_i g_j - f_j g_i, made
/// primitive with a positive first non-zero one: equal for two pairs iff they span one pencil.
inline std::array<Integer, 15> pencil_coordinates(const Conic_2& f, const Conic_2& g) {
  // In place in GMP: Integer's operators allocate a new number for every result.
  std::array<Integer, 15> r;
  Integer content(0);
  for (int i = 0, k = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j, ++k) {
      mpz_mul(r[k].mpz(), f[i].mpz(), g[j].mpz());
      mpz_submul(r[k].mpz(), f[j].mpz(), g[i].mpz());
      mpz_gcd(content.mpz(), content.mpz(), r[k].mpz());
    }
  CGAL_precondition(!is_zero(content));
  for (const Integer& z : r)
    if (!is_zero(z)) {
      if (is_negative(z)) mpz_neg(content.mpz(), content.mpz());
      break;
    }
  for (Integer& z : r) mpz_divexact(z.mpz(), z.mpz(), content.mpz());
  return r;
}

/*!
 * A polynomial in x whose real roots contain the x-coordinates of the common points of f and
 * g (their resultant in y, written out for degrees <= 2 in y; CGAL's generic resultant is an
 * order of magnitude slower). It is zero iff f and g have a common non-vertical component.
 * For a curve without y (vertical lines only) the candidates are its own roots.
 * The formula, for f = f2 y^2 + f1 y + f0 of degree m in y and g of degree n (m, n >= 1),
 * in exact or in interval polynomials:
 */
template <class P>
P resultant_y(int m, int n, const P& f2, const P& f1, const P& f0, const P& g2, const P& g1,
              const P& g0) {
  if (m == 2 && n == 2) {
    const P t = f2 * g0 - g2 * f0;
    return t * t - (f2 * g1 - g2 * f1) * (f1 * g0 - g1 * f0);
  }
  if (m == 1 && n == 1) return f1 * g0 - f0 * g1;
  if (m == 1) return g2 * f0 * f0 - g1 * f0 * f1 + g0 * f1 * f1;
  return f2 * g0 * g0 - f1 * g0 * g1 + f0 * g1 * g1;
}
inline Polynomial_1 resultant_y(const Conic_2& f, const Conic_2& g) {
  const int m = f.degree_in_y(), n = g.degree_in_y();
  if (m == 0) return f.y0();
  if (n == 0) return g.y0();
  if (m == 1 && n == 1) { // f1 g0 - f0 g1 from the coefficients: lines and graphs meet often
    // f1 = b x + e, f0 = a x^2 + d x + f (k[0..5] = a b c d e f); coefficient i of x^i is
    // the sum of the terms u[p] v[q] - u[q] v[p] for the pairs (p, q) of row i.
    static constexpr int pairs[4][2][2] = {
        {{4, 5}, {-1, -1}}, {{1, 5}, {4, 3}}, {{1, 3}, {4, 0}}, {{1, 0}, {-1, -1}}};
    const std::array<Integer, 6>&u = f.coefficients(), &v = g.coefficients();
    std::array<Integer, 4> r; // (of their own representations, written in place)
    for (int i = 0; i < 4; ++i)
      for (const auto& t : pairs[i])
        if (t[0] >= 0) {
          mpz_addmul(r[i].mpz(), u[t[0]].mpz(), v[t[1]].mpz());
          mpz_submul(r[i].mpz(), u[t[1]].mpz(), v[t[0]].mpz());
        }
    return Polynomial_1(r.begin(), r.end());
  }
  return resultant_y(m, n, Polynomial_1(f.y2()), f.y1(), f.y0(), Polynomial_1(g.y2()), g.y1(), g.y0());
}
/// How two lines that are not vertical (f, g: d x + e y + f, e != 0) meet.
enum class Line_pair { crossing, parallel, coincident };
/// Their resultant in y is (e_f d_g - d_f e_g) x + e_f f_g - f_f e_g: where it is not constant,
/// they cross at its root (Cramer's rule), written into x, which must have a representation
/// of its own (a line overlay makes thousands: no integer temporaries).
inline Line_pair crossing_of_lines(const Conic_2& f, const Conic_2& g, Rational& x) {
  CGAL_precondition(f.is_line() && g.is_line() && !is_zero(f[4]) && !is_zero(g[4]));
  const mpz_ptr n = mpq_numref(x.mpq()), d = mpq_denref(x.mpq());
  mpz_mul(d, f[4].mpz(), g[3].mpz());
  mpz_submul(d, f[3].mpz(), g[4].mpz());
  mpz_mul(n, f[5].mpz(), g[4].mpz()); // minus the constant
  mpz_submul(n, f[4].mpz(), g[5].mpz());
  if (mpz_sgn(d) != 0) {
    mpq_canonicalize(x.mpq());
    return Line_pair::crossing;
  }
  const Line_pair r = mpz_sgn(n) == 0 ? Line_pair::coincident : Line_pair::parallel;
  mpq_set_ui(x.mpq(), 0, 1); // (a valid rational again)
  return r;
}
/// An enclosure of resultant_y(f, g) / 2^k for some k, when both have y (else empty),
/// without the leading coefficients that are exactly zero (those of the exact resultant).
inline std::vector<Interval> resultant_y_interval(const Conic_2& f, const Conic_2& g) {
  const int m = f.degree_in_y(), n = g.degree_in_y();
  if (m == 0 || n == 0) return {};
  const Upward_rounding upward; // for all the operations
  return resultant_y(m, n, f.y2_interval(), f.y1_interval(), f.y0_interval(), g.y2_interval(),
                     g.y1_interval(), g.y0_interval())
      .coefficients();
}

} // namespace bisector_conic
} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
