// Exact conversion of rational conic coefficients to a primitive integer polynomial.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_INTEGER_CONIC_H
#define CGAL_ANISOTROPIC_VORONOI_2_INTERNAL_INTEGER_CONIC_H

#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>
#include <CGAL/Lazy_exact_nt.h>

#include <array>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {

inline const Gmpq& to_gmpq(const Gmpq& q) { return q; }
template <class ET>
Gmpq to_gmpq(const Lazy_exact_nt<ET>& q) { return Gmpq(q.exact()); }

/// Multiplies the rationals by the lcm of their denominators and divides by the gcd of the
/// resulting numerators: the same curve always gives the same integers (the arrangement
/// kernels cache curve analyses by polynomial).
template <class FT>
std::array<Gmpz, 6> primitive_integer_coefficients(const std::array<FT, 6>& c) {
  std::array<Gmpq, 6> q;
  for (int i = 0; i < 6; ++i) q[i] = to_gmpq(c[i]);
  Gmpz l(1), g(0), t;
  for (const Gmpq& x : q) mpz_lcm(l.mpz(), l.mpz(), mpq_denref(x.mpq()));
  std::array<Gmpz, 6> r; // each with its own representation, written in place
  for (int i = 0; i < 6; ++i) {
    mpz_divexact(t.mpz(), l.mpz(), mpq_denref(q[i].mpq()));
    mpz_mul(r[i].mpz(), mpq_numref(q[i].mpq()), t.mpz());
    mpz_gcd(g.mpz(), g.mpz(), r[i].mpz());
  }
  if (g != 0 && g != 1)
    for (Gmpz& x : r) mpz_divexact(x.mpz(), x.mpz(), g.mpz());
  return r;
}

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
