// Enclosing intervals of exact numbers for the filters, without MPFR for rationals.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_TO_INTERVAL_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_TO_INTERVAL_H

#include <CGAL/Gmpq.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <limits>
#include <utility>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

/// An interval around v: CGAL's to_interval().
template <class NT>
std::pair<double, double> to_interval(const NT& v) {
  return CGAL::to_interval(v);
}

/*!
 * An interval around n / d (d > 0, not necessarily in lowest terms), without MPFR (CGAL 5.5
 * rounds a Gmpq through an mpfr_t, whose allocation cost 7% of the isotropic mesher
 * benchmark): mpq_get_d truncates toward zero, so n / d lies between that double and the next
 * one away from zero; the interval is a point when d is a power of two and n has at most 53
 * bits from its first one to its last (then n / d is a double). A power of two d needs no
 * division: mpz_get_d truncates n too, and the scaling by d is exact in the normal range
 * (mpq_get_d's division was most of the wedge report's enclosures of dyadic sites). Values
 * beyond the normal range of doubles go to CGAL's conversion.
 */
inline std::pair<double, double> to_interval(mpz_srcptr n, mpz_srcptr d) {
  if (mpz_sgn(n) == 0) return {0.0, 0.0};
  const mp_bitcnt_t twos = mpz_scan1(d, 0);
  const bool dyadic = twos + 1 == mpz_sizeinbase(d, 2);
  double v;
  if (dyadic && twos < 2000) {
    v = std::ldexp(mpz_get_d(n), -static_cast<int>(twos));
  } else {
    mpq_t q; // (a view of n / d: mpq_get_d does not ask for lowest terms)
    *mpq_numref(q) = *n;
    *mpq_denref(q) = *d;
    v = mpq_get_d(q);
  }
  if (!(std::abs(v) >= 1e-290 && std::abs(v) <= 1e290)) {
    Gmpq r;
    mpq_set_num(r.mpq(), n);
    mpq_set_den(r.mpq(), d);
    mpq_canonicalize(r.mpq());
    return CGAL::to_interval(r);
  }
  if (dyadic && mpz_sizeinbase(n, 2) - mpz_scan1(n, 0) <= 53) return {v, v};
  const double away = std::nextafter(v, v > 0 ? std::numeric_limits<double>::infinity()
                                              : -std::numeric_limits<double>::infinity());
  return v > 0 ? std::make_pair(v, away) : std::make_pair(away, v);
}

/// The same, a point also when n / d is a double though d is not a power of two (n / d not
/// in lowest terms): the truncated quotient v is then exact, v d = n.
inline std::pair<double, double> to_interval_exact(mpz_srcptr n, mpz_srcptr d) {
  const std::pair<double, double> r = to_interval(n, d);
  if (r.first == r.second) return r;
  const double v = std::abs(r.first) < std::abs(r.second) ? r.first : r.second; // (toward zero)
  int e;
  const double m = std::frexp(v, &e); // v = m 2^e, m 2^53 an integer
  mpz_t a, b;
  mpz_init_set_d(a, std::ldexp(m, 53));
  mpz_init(b);
  mpz_mul(a, a, d); // v d 2^(53 - e)
  if (e < 53) mpz_mul_2exp(b, n, 53 - e);
  else mpz_mul_2exp(a, a, e - 53);
  const bool exact = mpz_cmp(a, e < 53 ? b : n) == 0;
  mpz_clear(a);
  mpz_clear(b);
  return exact ? std::make_pair(v, v) : r;
}

/// The same for a Gmpq (a point exactly when q is a double).
inline std::pair<double, double> to_interval(const Gmpq& q) {
  return to_interval(mpq_numref(q.mpq()), mpq_denref(q.mpq()));
}

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
