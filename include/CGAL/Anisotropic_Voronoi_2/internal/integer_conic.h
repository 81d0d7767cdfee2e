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

/// Scratch integers for content(): it runs for every conic, and fresh ones would cost two
/// allocations each time.
struct Content_scratch {
  mpz_t g, t;
  Content_scratch() { mpz_init(g); mpz_init(t); }
  ~Content_scratch() { mpz_clear(g); mpz_clear(t); }
  Content_scratch(const Content_scratch&) = delete;
  Content_scratch& operator=(const Content_scratch&) = delete;
};

/// The gcd of the integers, 0 if all are zero, valid until the next call in this thread: the
/// power of two they share, times the gcd of their quotients by it, which is odd, taken from
/// the one that is odd (conic coefficients from sites with dyadic coordinates carry high
/// powers of two in all but a few): mostly 1 after one more.
inline mpz_srcptr content(const Integer_conic_coefficients& z) {
  static thread_local Content_scratch s;
  int first = -1;
  mp_bitcnt_t twos = 0;
  for (int i = 0; i < 6; ++i)
    if (mpz_sgn(z[i].mpz()) != 0 && (first < 0 || mpz_scan1(z[i].mpz(), 0) < twos)) {
      first = i;
      twos = mpz_scan1(z[i].mpz(), 0);
    }
  mpz_set_ui(s.g, 0);
  if (first < 0) return s.g;
  mpz_tdiv_q_2exp(s.g, z[first].mpz(), twos);
  mpz_abs(s.g, s.g);
  for (int i = 0; i < 6 && mpz_cmp_ui(s.g, 1) != 0; ++i) {
    if (i == first || mpz_sgn(z[i].mpz()) == 0) continue;
    mpz_tdiv_q_2exp(s.t, z[i].mpz(), twos);
    mpz_gcd(s.g, s.g, s.t);
  }
  mpz_mul_2exp(s.g, s.g, twos);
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
  Gmpz t;
  for (int i = 0; i < 6; ++i) {
    mpz_divexact(t.mpz(), r.d.mpz(), mpq_denref(q[i].mpq()));
    mpz_mul(r.p[i].mpz(), mpq_numref(q[i].mpq()), t.mpz());
  }
  return r;
}

/// Multiplies the rationals by the lcm of their denominators and divides by the gcd of the
/// resulting numerators: the same curve always gives the same integers (the arrangement
/// kernels cache curve analyses by polynomial).
inline Integer_conic_coefficients primitive_integer_coefficients(const std::array<Gmpq, 6>& q) {
  return primitive(scaled_integer_conic(q).p);
}

/// The primitive integer coefficients of u - v, a positive multiple of it:
/// (u.p v.d - v.p u.d) / gcd(u.d, v.d), made primitive.
inline Integer_conic_coefficients primitive_difference(const Scaled_integer_conic& u,
                                                       const Scaled_integer_conic& v) {
  Gmpz g, mu, mv;
  mpz_gcd(g.mpz(), u.d.mpz(), v.d.mpz());
  mpz_divexact(mu.mpz(), v.d.mpz(), g.mpz());
  mpz_divexact(mv.mpz(), u.d.mpz(), g.mpz());
  // (for powers of two, as from doubles, one of the multipliers is 1)
  const bool unit_u = mpz_cmp_ui(mu.mpz(), 1) == 0, unit_v = mpz_cmp_ui(mv.mpz(), 1) == 0;
  Integer_conic_coefficients r;
  for (int i = 0; i < 6; ++i) {
    if (unit_u) mpz_set(r[i].mpz(), u.p[i].mpz());
    else mpz_mul(r[i].mpz(), u.p[i].mpz(), mu.mpz());
    if (unit_v) mpz_sub(r[i].mpz(), r[i].mpz(), v.p[i].mpz());
    else mpz_submul(r[i].mpz(), v.p[i].mpz(), mv.mpz());
  }
  return primitive(r);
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
template <class FT>
Scaled_integer_conic scaled_integer_conic(const std::array<FT, 6>& c) {
  return scaled_integer_conic(to_gmpq(c));
}

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
