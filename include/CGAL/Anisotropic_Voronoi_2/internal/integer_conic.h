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
inline std::array<Gmpz, 6> primitive_integer_coefficients(const std::array<Gmpq, 6>& q) {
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

template <class FT>
std::array<Gmpz, 6> primitive_integer_coefficients(const std::array<FT, 6>& c) {
  return primitive_integer_coefficients(std::array<Gmpq, 6>{
      {to_gmpq(c[0]), to_gmpq(c[1]), to_gmpq(c[2]), to_gmpq(c[3]), to_gmpq(c[4]), to_gmpq(c[5])}});
}

} // namespace internal
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
