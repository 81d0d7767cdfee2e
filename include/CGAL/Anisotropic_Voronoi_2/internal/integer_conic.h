// Exact conversion of rational conic coefficients to integer ones, and differences of conics
// in integers.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_INTEGER_CONIC_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_INTEGER_CONIC_H

#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>
#include <CGAL/Lazy_exact_nt.h>

#include <algorithm>
#include <array>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

inline const Gmpq& to_gmpq(const Gmpq& q) { return q; }
template <class ET>
Gmpq to_gmpq(const Lazy_exact_nt<ET>& q) { return Gmpq(q.exact()); }

/// Integer coefficients of a conic (a, b, c, d, e, f of a x^2 + b xy + c y^2 + d x + e y + f).
typedef std::array<Gmpz, 6> Integer_conic_coefficients;

/// The gcd of the six integers at z[0..5], 0 if all are zero, into g (t is scratch): the
/// power of two they share, times the gcd of their quotients by it, which is odd, taken from
/// the one that is odd (conic coefficients from sites with dyadic coordinates carry high
/// powers of two in all but a few): mostly 1 after one more.
inline void content(const mpz_srcptr* z, mpz_ptr g, mpz_ptr t) {
  int first = -1;
  mp_bitcnt_t twos = 0;
  for (int i = 0; i < 6; ++i)
    if (mpz_sgn(z[i]) != 0 && (first < 0 || mpz_scan1(z[i], 0) < twos)) {
      first = i;
      twos = mpz_scan1(z[i], 0);
    }
  mpz_set_ui(g, 0);
  if (first < 0) return;
  mpz_tdiv_q_2exp(g, z[first], twos);
  mpz_abs(g, g);
  for (int i = 0; i < 6 && mpz_cmp_ui(g, 1) != 0; ++i) {
    if (i == first || mpz_sgn(z[i]) == 0) continue;
    mpz_tdiv_q_2exp(t, z[i], twos);
    mpz_gcd(g, g, t);
  }
  mpz_mul_2exp(g, g, twos);
}

/// Scratch integers, per thread, for the functions below: they run for every conic, and fresh
/// ones would cost allocations each time.
struct Integer_scratch {
  mpz_t g, t, mu, mv, z[6];
  Integer_scratch() {
    for (mpz_ptr v : {g, t, mu, mv}) mpz_init(v);
    for (mpz_ptr v : z) mpz_init(v);
  }
  ~Integer_scratch() {
    for (mpz_ptr v : {g, t, mu, mv}) mpz_clear(v);
    for (mpz_ptr v : z) mpz_clear(v);
  }
  Integer_scratch(const Integer_scratch&) = delete;
  Integer_scratch& operator=(const Integer_scratch&) = delete;
  static Integer_scratch& get() {
    static thread_local Integer_scratch s;
    return s;
  }
};

/// The gcd of the integers, 0 if all are zero, valid until the next call in this thread.
inline mpz_srcptr content(const Integer_conic_coefficients& z) {
  Integer_scratch& s = Integer_scratch::get();
  const mpz_srcptr zs[6] = {z[0].mpz(), z[1].mpz(), z[2].mpz(), z[3].mpz(), z[4].mpz(), z[5].mpz()};
  content(zs, s.g, s.t);
  return s.g;
}

/// The integers divided by their gcd, which is positive: the signs stay.
inline Integer_conic_coefficients primitive(const Integer_conic_coefficients& z) {
  const mpz_srcptr g = content(z);
  if (mpz_cmp_ui(g, 1) <= 0) return z;
  Integer_conic_coefficients r; // each with its own representation, written in place
  for (int i = 0; i < 6; ++i) mpz_divexact(r[i].mpz(), z[i].mpz(), g);
  return r;
}

/// r = q l, for a multiple l of q's denominator.
inline void scale_to_integer(mpz_ptr r, const Gmpq& q, mpz_srcptr l) {
  mpz_divexact(r, l, mpq_denref(q.mpq()));
  mpz_mul(r, r, mpq_numref(q.mpq()));
}

/// Rational conic coefficients as p / d, with integers p and d > 0 (the lcm of the
/// denominators): the difference of two such conics needs no rational arithmetic.
struct Scaled_integer_conic {
  Integer_conic_coefficients p;
  Gmpz d;
};

inline Scaled_integer_conic scaled_integer_conic(const std::array<Gmpq, 6>& q) {
  Scaled_integer_conic r; // each Gmpz with its own representation, written in place
  mpz_set_ui(r.d.mpz(), 1);
  for (const Gmpq& x : q) mpz_lcm(r.d.mpz(), r.d.mpz(), mpq_denref(x.mpq()));
  for (int i = 0; i < 6; ++i) scale_to_integer(r.p[i].mpz(), q[i], r.d.mpz());
  return r;
}

/// The metric [m11 m12; m12 m22] as N / D: D the lcm of the denominators, N in integers.
inline void scaled_metric(const Gmpq& m11, const Gmpq& m12, const Gmpq& m22, mpz_ptr D,
                          mpz_ptr N11, mpz_ptr N12, mpz_ptr N22) {
  mpz_lcm(D, mpq_denref(m11.mpq()), mpq_denref(m12.mpq()));
  mpz_lcm(D, D, mpq_denref(m22.mpq()));
  scale_to_integer(N11, m11, D);
  scale_to_integer(N12, m12, D);
  scale_to_integer(N22, m22, D);
}

/*!
 * The squared distance d^2(x) = (x - w)^T M (x - w) of a site w with metric
 * M = [m11 m12; m12 m22], scaled to integers without rational arithmetic: with M = N / D and
 * w = (X, Y) / W (D and W the lcms of their denominators) and G = N (X, Y),
 * D W^2 d^2 = W^2 (N11 x^2 + 2 N12 xy + N22 y^2) - 2 W (G_x x + G_y y) + G_x X + G_y Y.
 */
inline Scaled_integer_conic scaled_squared_distance(const Gmpq& m11, const Gmpq& m12,
                                                    const Gmpq& m22, const Gmpq& wx,
                                                    const Gmpq& wy) {
  Integer_scratch& s = Integer_scratch::get();
  mpz_ptr D = s.g, W = s.t, N11 = s.z[0], N12 = s.z[1], N22 = s.z[2], X = s.z[3], Y = s.z[4];
  scaled_metric(m11, m12, m22, D, N11, N12, N22);
  mpz_lcm(W, mpq_denref(wx.mpq()), mpq_denref(wy.mpq()));
  scale_to_integer(X, wx, W);
  scale_to_integer(Y, wy, W);
  Scaled_integer_conic r; // each Gmpz with its own representation, written in place
  mpz_ptr Gx = s.mu, Gy = s.mv, W2 = s.z[5];
  mpz_mul(Gx, N11, X);
  mpz_addmul(Gx, N12, Y);
  mpz_mul(Gy, N12, X);
  mpz_addmul(Gy, N22, Y);
  mpz_mul(W2, W, W);
  mpz_mul(r.p[0].mpz(), N11, W2);
  mpz_mul(r.p[1].mpz(), N12, W2);
  mpz_mul_2exp(r.p[1].mpz(), r.p[1].mpz(), 1);
  mpz_mul(r.p[2].mpz(), N22, W2);
  mpz_mul(r.p[3].mpz(), Gx, W);
  mpz_mul_si(r.p[3].mpz(), r.p[3].mpz(), -2);
  mpz_mul(r.p[4].mpz(), Gy, W);
  mpz_mul_si(r.p[4].mpz(), r.p[4].mpz(), -2);
  mpz_mul(r.p[5].mpz(), Gx, X);
  mpz_addmul(r.p[5].mpz(), Gy, Y);
  mpz_mul(r.d.mpz(), D, W2);
  return r;
}

/*!
 * The linear form (q - v)^T M (w - v) in q of Definition 2 (site v with metric
 * M = [m11 m12; m12 m22], towards w) as the integers (a, b, c) of a positive multiple
 * a x + b y + c, without rational arithmetic: with M = N / D and v, w = (V, W) / P (D and P
 * the lcms of their denominators), g = N (W - V) = D P M (w - v), and D P^2 times the form is
 * P g^T q - g^T V.
 */
inline std::array<Gmpz, 3> scaled_wedge_form(const Gmpq& m11, const Gmpq& m12, const Gmpq& m22,
                                             const Gmpq& vx, const Gmpq& vy, const Gmpq& wx,
                                             const Gmpq& wy) {
  Integer_scratch& s = Integer_scratch::get();
  mpz_ptr D = s.g, P = s.t, N11 = s.z[0], N12 = s.z[1], N22 = s.z[2], Vx = s.z[3], Vy = s.z[4];
  scaled_metric(m11, m12, m22, D, N11, N12, N22);
  mpz_lcm(P, mpq_denref(vx.mpq()), mpq_denref(vy.mpq()));
  mpz_lcm(P, P, mpq_denref(wx.mpq()));
  mpz_lcm(P, P, mpq_denref(wy.mpq()));
  scale_to_integer(Vx, vx, P);
  scale_to_integer(Vy, vy, P);
  mpz_ptr Ex = s.mu, Ey = s.mv, Gx = s.z[5], Gy = s.g; // (D is no longer needed)
  scale_to_integer(Ex, wx, P);
  mpz_sub(Ex, Ex, Vx);
  scale_to_integer(Ey, wy, P);
  mpz_sub(Ey, Ey, Vy);
  mpz_mul(Gx, N11, Ex);
  mpz_addmul(Gx, N12, Ey);
  mpz_mul(Gy, N12, Ex);
  mpz_addmul(Gy, N22, Ey);
  std::array<Gmpz, 3> r; // each with its own representation, written in place
  mpz_mul(r[0].mpz(), P, Gx);
  mpz_mul(r[1].mpz(), P, Gy);
  mpz_mul(r[2].mpz(), Gx, Vx);
  mpz_addmul(r[2].mpz(), Gy, Vy);
  mpz_neg(r[2].mpz(), r[2].mpz());
  return r;
}

/// Multiplies the rationals by the lcm of their denominators and divides by the gcd of the
/// resulting numerators: the same curve always gives the same integers (the arrangement
/// kernels cache curve analyses by polynomial).
inline Integer_conic_coefficients primitive_integer_coefficients(const std::array<Gmpq, 6>& q) {
  return primitive(scaled_integer_conic(q).p);
}

/// The primitive integer coefficients of u - v, a positive multiple of it:
/// (u.p v.d - v.p u.d) / gcd(u.d, v.d), made primitive. With `sign`, the multiple's sign is
/// the one that makes the first non-zero coefficient positive, and *sign tells which it is:
/// the form that Conic_2 keeps, which then shares the integers instead of negating them.
inline Integer_conic_coefficients primitive_difference(const Scaled_integer_conic& u,
                                                       const Scaled_integer_conic& v,
                                                       Sign* sign = nullptr) {
  Integer_scratch& s = Integer_scratch::get(); // (the result's integers are the only new ones)
  mpz_gcd(s.g, u.d.mpz(), v.d.mpz());
  mpz_divexact(s.mu, v.d.mpz(), s.g);
  mpz_divexact(s.mv, u.d.mpz(), s.g);
  // (for powers of two, as from doubles, one of the multipliers is 1)
  const bool unit_u = mpz_cmp_ui(s.mu, 1) == 0, unit_v = mpz_cmp_ui(s.mv, 1) == 0;
  for (int i = 0; i < 6; ++i) {
    if (unit_u) mpz_set(s.z[i], u.p[i].mpz());
    else mpz_mul(s.z[i], u.p[i].mpz(), s.mu);
    if (unit_v) mpz_sub(s.z[i], s.z[i], v.p[i].mpz());
    else mpz_submul(s.z[i], v.p[i].mpz(), s.mv);
  }
  const mpz_srcptr zs[6] = {s.z[0], s.z[1], s.z[2], s.z[3], s.z[4], s.z[5]};
  content(zs, s.g, s.t);
  if (sign) {
    *sign = POSITIVE;
    for (mpz_srcptr z : zs)
      if (mpz_sgn(z) != 0) {
        if (mpz_sgn(z) < 0) {
          *sign = NEGATIVE;
          mpz_neg(s.g, s.g); // (the content is > 0 unless all are zero)
        }
        break;
      }
  }
  // The zeros share one representation (a bisector of sites with one metric is a line:
  // half of them are zero); the others get their own, written in place.
  static const Gmpz zero(0);
  auto coefficient = [&s](int i) {
    if (mpz_sgn(s.z[i]) == 0) return zero;
    Gmpz r;
    if (mpz_cmp_ui(s.g, 1) == 0) mpz_set(r.mpz(), s.z[i]);
    else if (mpz_cmp_si(s.g, -1) == 0) mpz_neg(r.mpz(), s.z[i]);
    else mpz_divexact(r.mpz(), s.z[i], s.g);
    return r;
  };
  return {{coefficient(0), coefficient(1), coefficient(2), coefficient(3), coefficient(4),
           coefficient(5)}};
}

template <class FT>
std::array<Gmpq, 6> to_gmpq(const std::array<FT, 6>& c) {
  return {{to_gmpq(c[0]), to_gmpq(c[1]), to_gmpq(c[2]), to_gmpq(c[3]), to_gmpq(c[4]),
           to_gmpq(c[5])}};
}
template <class FT>
Integer_conic_coefficients primitive_integer_coefficients(const std::array<FT, 6>& c) {
  return primitive_integer_coefficients(to_gmpq(c));
}

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
